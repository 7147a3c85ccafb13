//! Figures as SVG: a grid of panels with line, marker, band and grouped-bar series, or heat maps
//! (an embedded image with a colour bar, see [`HeatMap`]).
//!
//! A [`Figure`] is plain data (title, a row-major grid of [`Panel`]s, legend mode) rendered by
//! [`Figure::to_svg`] with the pure-Rust `plotters` SVG backend; no fonts are needed because SVG
//! text is laid out by the viewer (label widths are estimated for the layout).
//!
//! * Axis ranges are automatic unless given: they cover every displayable point (NaN and ±inf
//!   are ignored, as are values ≤ 0 on a log axis), a constant series gets a small span and a
//!   panel without data gets a unit range.
//! * Missing points (non-finite, or ≤ 0 on a log axis) break lines and are skipped as markers;
//!   everything is clipped to the axes, so a fixed range may cut through the data.
//! * Colours come from one palette ([`palette_color`]): a series uses `color` if set, otherwise
//!   its index in the panel, so series `i` has the same colour in every panel.
//! * A panel that is [`Panel::is_blank`] is left empty (to fill a grid).
//!
//! ```
//! use floatbridge::report::plot::{Figure, Panel, Series};
//! let mut fig = Figure::new("Demo", 1, 2);
//! fig.panels[0] = Panel::xy("Response", "ω [rad/s]", "|H| [m/m]")
//!     .with_series(Series::line("computed", vec![(0.1, 0.2), (0.5, 1.3), (1.0, 0.4)]))
//!     .with_series(Series::markers("measured", vec![(0.5, 1.1)]));
//! let svg = fig.to_svg().unwrap();
//! assert!(svg.starts_with("<svg"));
//! ```

mod axis;
mod geom;
mod heatmap;
mod render;

pub use heatmap::{HeatMap, viridis};

use std::path::Path;

use crate::error::{Error, Result};
use crate::report::output::write_text_atomic;
use render::Failure;

/// A figure: an optional title above a `rows × cols` grid of equally sized panels.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Figure title (no title band if empty).
    pub title: String,
    /// Number of panel rows.
    pub rows: usize,
    /// Number of panel columns.
    pub cols: usize,
    /// Panels in row-major order; at most `rows * cols`, missing trailing panels are blank.
    pub panels: Vec<Panel>,
    /// Size of one panel in pixels (width, height).
    pub panel_size: (u32, u32),
    /// Where series labels are listed.
    pub legend: Legend,
}

/// Placement of the series legend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Legend {
    /// A legend box inside every panel that has labelled series, in the plot corner covering
    /// the least data; an automatic y range gets extra headroom if every corner is covered.
    #[default]
    PerPanel,
    /// One legend under the figure title listing every distinct (label, style, colour) once;
    /// suits large grids where all panels show the same series.
    Shared,
    /// No legend.
    Hidden,
}

/// One panel (a set of axes).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Caption above the axes.
    pub title: String,
    /// X-axis description (with units).
    pub x_label: String,
    /// Y-axis description (with units).
    pub y_label: String,
    /// Logarithmic x axis (ignored for bar panels).
    pub x_log: bool,
    /// Logarithmic y axis.
    pub y_log: bool,
    /// Fixed x range in data units; automatic if `None` (ignored for bar panels).
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range in data units; automatic if `None`.
    pub y_range: Option<(f64, f64)>,
    /// Data series. Bands are drawn first, then lines, then markers (bars for a bar panel),
    /// each group in series order.
    pub series: Vec<Series>,
    /// XY axes or a grouped bar chart.
    pub kind: PanelKind,
}

/// What a panel shows.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum PanelKind {
    /// Ordinary x–y axes.
    #[default]
    Xy,
    /// Grouped bar chart: category `i` sits at x = i. In a bar panel each series is one group
    /// member: a point `(i, v)` draws a bar of height `v` for category `i` (x must be an integer
    /// in `0..categories.len()`; other points are ignored). Series styles are ignored.
    Bars {
        /// Category names along the x axis (rotated when they do not fit horizontally).
        categories: Vec<String>,
    },
    /// A heat map filling the axes (whose ranges are the map's extents), with a colour bar on
    /// the right; series are drawn on top of it.
    HeatMap(Box<HeatMap>),
}

/// One data series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label (not listed if empty).
    pub label: String,
    /// Data points (x, y) in data units, in drawing order for lines.
    pub points: Vec<(f64, f64)>,
    /// How the points are drawn.
    pub style: Style,
    /// Palette index ([`palette_color`]); the series' index in its panel if `None`.
    pub color: Option<usize>,
}

/// How a series is drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum Style {
    /// Solid line.
    Line,
    /// Dashed line.
    Dashed,
    /// Circle markers only (e.g. measurements).
    Markers,
    /// Solid line with circle markers.
    LineMarkers,
    /// Shaded band between the series' `points` (upper edge) and `lower` (lower edge), e.g. a
    /// sensitivity range; the two edges may have different x values.
    Band {
        /// Lower edge of the band.
        lower: Vec<(f64, f64)>,
    },
}

impl Figure {
    /// A figure with `rows × cols` blank panels of the default size (360 × 260 px) and
    /// per-panel legends.
    pub fn new(title: impl Into<String>, rows: usize, cols: usize) -> Self {
        Figure {
            title: title.into(),
            rows,
            cols,
            panels: vec![Panel::default(); rows * cols],
            panel_size: (360, 260),
            legend: Legend::PerPanel,
        }
    }

    /// The panel at (`row`, `col`), if the grid has one there.
    pub fn panel_mut(&mut self, row: usize, col: usize) -> Option<&mut Panel> {
        if row >= self.rows || col >= self.cols {
            return None;
        }
        self.panels.get_mut(row * self.cols + col)
    }

    /// Renders the figure as an SVG document.
    ///
    /// Errors ([`Error::Input`], naming the figure title) if the grid is empty, has more panels
    /// than cells, or a panel has an invalid fixed range (not increasing, not finite, or ≤ 0 on
    /// a log axis).
    pub fn to_svg(&self) -> Result<String> {
        self.validate()?;
        render::render_svg(self).map_err(|failure| match failure {
            Failure::Range { panel, message } => self.error(&format!("panels[{panel}]"), message),
            Failure::Backend(message) => Error::Numerical(format!("SVG rendering failed: {message}")),
        })
    }

    /// Renders the figure and writes it to `path` atomically (see
    /// [`crate::report::output::write_atomic`]).
    pub fn write_svg(&self, path: &Path) -> Result<()> {
        write_text_atomic(path, &self.to_svg()?)
    }

    fn validate(&self) -> Result<()> {
        if self.rows == 0 || self.cols == 0 {
            return Err(self.error("rows/cols", format!("grid {}×{} has no cells", self.rows, self.cols)));
        }
        if self.panel_size.0 < 50 || self.panel_size.1 < 50 {
            return Err(self.error("panel_size", format!("{:?} is smaller than 50×50 px", self.panel_size)));
        }
        if self.panels.len() > self.rows * self.cols {
            return Err(self.error(
                "panels",
                format!("{} panels do not fit a {}×{} grid", self.panels.len(), self.rows, self.cols),
            ));
        }
        Ok(())
    }

    fn error(&self, field: &str, message: impl Into<String>) -> Error {
        Error::input(format!("figure \"{}\"", self.title), field, message)
    }
}

impl Panel {
    /// An x–y panel with the given caption and axis descriptions.
    pub fn xy(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        Panel { title: title.into(), x_label: x_label.into(), y_label: y_label.into(), ..Panel::default() }
    }

    /// A grouped bar chart panel over `categories`.
    pub fn bars<S: Into<String>>(
        title: impl Into<String>,
        categories: impl IntoIterator<Item = S>,
        y_label: impl Into<String>,
    ) -> Self {
        Panel {
            title: title.into(),
            y_label: y_label.into(),
            kind: PanelKind::Bars { categories: categories.into_iter().map(Into::into).collect() },
            ..Panel::default()
        }
    }

    /// A heat-map panel (see [`HeatMap`]).
    pub fn heat_map(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        map: HeatMap,
    ) -> Self {
        Panel { kind: PanelKind::HeatMap(Box::new(map)), ..Panel::xy(title, x_label, y_label) }
    }

    /// Adds a series (builder style).
    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// True for a panel with no title, no axis labels and no series: it is left empty.
    pub fn is_blank(&self) -> bool {
        self.title.is_empty()
            && self.x_label.is_empty()
            && self.y_label.is_empty()
            && self.series.is_empty()
            && matches!(self.kind, PanelKind::Xy)
    }
}

impl Series {
    /// A series drawn with `style` in the default colour.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, style: Style) -> Self {
        Series { label: label.into(), points, style, color: None }
    }

    /// A solid line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series::new(label, points, Style::Line)
    }

    /// Circle markers.
    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series::new(label, points, Style::Markers)
    }

    /// A shaded band between `upper` and `lower`.
    pub fn band(label: impl Into<String>, upper: Vec<(f64, f64)>, lower: Vec<(f64, f64)>) -> Self {
        Series::new(label, upper, Style::Band { lower })
    }

    /// Bar heights `values[i]` for categories `i = 0, 1, …` (for [`PanelKind::Bars`]).
    pub fn bars(label: impl Into<String>, values: &[f64]) -> Self {
        let points = values.iter().enumerate().map(|(i, &v)| (i as f64, v)).collect();
        Series::new(label, points, Style::Line)
    }

    /// Sets the palette index (builder style).
    pub fn with_color(mut self, palette_index: usize) -> Self {
        self.color = Some(palette_index);
        self
    }
}

/// The palette shared by all panels (Tableau 10): colour `index % 10` as RGB.
pub fn palette_color(index: usize) -> (u8, u8, u8) {
    const PALETTE: [(u8, u8, u8); 10] = [
        (31, 119, 180),
        (255, 127, 14),
        (44, 160, 44),
        (214, 39, 40),
        (148, 103, 189),
        (140, 86, 75),
        (227, 119, 194),
        (127, 127, 127),
        (188, 189, 34),
        (23, 190, 207),
    ];
    PALETTE[index % PALETTE.len()]
}
