//! Drawing a [`Figure`] with the plotters SVG backend.
//!
//! Layout works in pixels. Text sizes are the rendered SVG font sizes; plotters divides its
//! font size by 1.24 when writing SVG, so styles are built with [`font`]. Text widths are
//! estimated as 0.6 em per character (generous for sans-serif), which is all an SVG layout can
//! know without fonts.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::{Axis, RangeRule, Ticks};
use super::geom::{Rect, clip_polygon, clip_polyline, segment_hits};
use super::heatmap::{colorbar_png, svg_image};
use super::{Figure, HeatMap, Legend, Panel, PanelKind, Series, Style, palette_color};

/// Why rendering failed.
pub(crate) enum Failure {
    /// Panel `panel` (row-major index) has an invalid fixed range.
    Range { panel: usize, message: String },
    /// The plotters backend reported an error.
    Backend(String),
}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for Failure {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        Failure::Backend(e.to_string())
    }
}

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type Coord = Cartesian2d<TickedRange, TickedRange>;

const FIGURE_TITLE_PX: f64 = 16.0;
const PANEL_TITLE_PX: f64 = 12.0;
const AXIS_LABEL_PX: f64 = 11.0;
const TICK_PX: f64 = 10.0;
const LEGEND_PX: f64 = 10.0;
const CHAR_EM: f64 = 0.6;
const TICK_MARK: i32 = 4;
/// Distance from the axis line to tick labels (plotters uses twice the tick length).
const LABEL_DIST: f64 = 2.0 * TICK_MARK as f64;
const LINE_WIDTH: u32 = 2;
const MARKER_RADIUS: i32 = 3;
const BAND_ALPHA: f64 = 0.25;
const SWATCH_W: i32 = 22;
const COLORBAR_GAP: i32 = 6;
const COLORBAR_W: i32 = 10;

/// A plotters text style whose SVG font size is `px`.
fn font(px: f64) -> TextStyle<'static> {
    ("sans-serif", px * 1.24).into_font().color(&BLACK)
}

/// Estimated rendered width of `text` at font size `px`.
fn text_width(text: &str, px: f64) -> f64 {
    text.chars().count() as f64 * px * CHAR_EM
}

/// `text` shortened with an ellipsis so that it is at most `max_w` pixels wide at size `px`.
fn fit_text(text: &str, px: f64, max_w: f64) -> String {
    if text_width(text, px) <= max_w {
        return text.to_string();
    }
    let keep = ((max_w / (px * CHAR_EM)).floor() as usize).saturating_sub(1);
    let mut s: String = text.chars().take(keep).collect();
    s.push('…');
    s
}

fn rgb(index: usize) -> RGBColor {
    let (r, g, b) = palette_color(index);
    RGBColor(r, g, b)
}

/// A linear plot-space axis whose grid lines are exactly our precomputed ticks.
#[derive(Clone)]
struct TickedRange {
    lo: f64,
    hi: f64,
    major: Vec<f64>,
    minor: Vec<f64>,
}

impl TickedRange {
    fn new(axis: &Axis, ticks: &Ticks) -> Self {
        TickedRange {
            lo: axis.lo,
            hi: axis.hi,
            major: ticks.major.iter().map(|t| t.0).collect(),
            minor: ticks.minor.clone(),
        }
    }
}

impl Ranged for TickedRange {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, (p0, p1): (i32, i32)) -> i32 {
        let t = (v - self.lo) / (self.hi - self.lo);
        (p0 as f64 + t * (p1 - p0) as f64).round() as i32
    }

    /// Major ticks for labels and bold grid lines, minor ticks for light grid lines.
    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() { self.minor.clone() } else { self.major.clone() }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

/// Renders the whole figure to an SVG string.
pub(crate) fn render_svg(fig: &Figure) -> Result<String, Failure> {
    let (pw, ph) = fig.panel_size;
    let width = pw * fig.cols as u32;
    let title_h = if fig.title.is_empty() { 0 } else { (FIGURE_TITLE_PX * 2.0) as u32 };
    let entries = match fig.legend {
        Legend::Shared => shared_entries(&fig.panels),
        _ => Vec::new(),
    };
    let legend_rows = flow_legend(&entries, width as f64 - 20.0);
    let legend_h = if legend_rows.is_empty() { 0 } else { (legend_rows.len() as f64 * legend_row_h() + 8.0) as u32 };
    let height = title_h + legend_h + ph * fig.rows as u32;

    let mut svg = String::new();
    let mut images = Vec::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        if !fig.title.is_empty() {
            let style = font(FIGURE_TITLE_PX).pos(Pos::new(HPos::Center, VPos::Center));
            let title = fit_text(&fig.title, FIGURE_TITLE_PX, width as f64 - 10.0);
            root.draw(&Text::new(title, ((width / 2) as i32, (title_h / 2) as i32), style))?;
        }
        draw_legend_rows(&root, &legend_rows, title_h as i32 + 4, width as i32)?;
        let (_, grid) = root.split_vertically(title_h + legend_h);
        for (index, (cell, panel)) in grid.split_evenly((fig.rows, fig.cols)).iter().zip(&fig.panels).enumerate() {
            if !panel.is_blank() {
                draw_panel(cell, panel, index, fig.legend == Legend::PerPanel, &mut images)?;
            }
        }
        root.present()?;
    }
    Ok(insert_images(svg, &images))
}

/// Width of a heat map's colour bar with its tick labels \[px\].
fn colorbar_width(map: &HeatMap) -> f64 {
    let (lo, hi) = map.value_range();
    let ticks = Axis { log: false, lo, hi }.ticks(5);
    let widest = ticks.major.iter().map(|(_, s)| text_width(s, TICK_PX)).fold(0.0, f64::max);
    COLORBAR_GAP as f64 + COLORBAR_W as f64 + 3.0 + widest + 2.0
}

/// The text that marks where image `n` goes; plotters cannot embed images without the `image`
/// crate, so a placeholder is drawn in order and swapped for the `<image>` element afterwards.
fn placeholder(n: usize) -> String {
    format!("FLOATBRIDGEIMAGE{n}X")
}

/// Replaces each placeholder's `<text>` element by its image element.
fn insert_images(mut svg: String, images: &[String]) -> String {
    for (n, image) in images.iter().enumerate() {
        let token = placeholder(n);
        let Some(at) = svg.find(&token) else { continue };
        let (Some(start), Some(end)) = (svg[..at].rfind("<text"), svg[at..].find("</text>")) else { continue };
        svg.replace_range(start..at + end + "</text>".len(), image);
    }
    svg
}

/// Queues the map's image over the plot area and draws the colour bar right of it.
fn draw_heat_map(
    cell: &Area,
    map: &HeatMap,
    plot: &(Range<i32>, Range<i32>),
    images: &mut Vec<String>,
) -> Result<(), Failure> {
    let base = cell.get_base_pixel();
    let (xs, ys) = plot;
    let (w, h) = (xs.end - xs.start, ys.end - ys.start);
    let mark = |images: &mut Vec<String>, png: Vec<u8>, at: (i32, i32), size: (i32, i32)| -> Result<(), Failure> {
        cell.draw(&Text::new(placeholder(images.len()), (at.0 - base.0, at.1 - base.1), font(1.0)))?;
        images.push(svg_image(&png, at, size));
        Ok(())
    };
    mark(images, map.png().map_err(Failure::Backend)?, (xs.start, ys.start), (w, h))?;
    let bx = xs.end + COLORBAR_GAP;
    mark(images, colorbar_png().map_err(Failure::Backend)?, (bx, ys.start), (COLORBAR_W, h))?;
    let rel = |x: i32, y: i32| (x - base.0, y - base.1);
    let frame = [rel(bx, ys.start), rel(bx + COLORBAR_W, ys.end - 1)];
    cell.draw(&plotters::element::Rectangle::new(frame, BLACK.mix(0.6).stroke_width(1)))?;
    let (lo, hi) = map.value_range();
    let style = font(TICK_PX).pos(Pos::new(HPos::Left, VPos::Center));
    let ticks = Axis { log: false, lo, hi }.ticks(5);
    for (v, label) in ticks.major {
        if !(lo..=hi).contains(&v) {
            continue;
        }
        let py = ys.end - 1 - ((v - lo) / (hi - lo) * (h - 1) as f64).round() as i32;
        let tick = [rel(bx + COLORBAR_W, py), rel(bx + COLORBAR_W + 2, py)];
        cell.draw(&PathElement::new(tick, BLACK.stroke_width(1)))?;
        cell.draw(&Text::new(label, rel(bx + COLORBAR_W + 3, py), style.clone()))?;
    }
    Ok(())
}

/// Pixel layout of one panel, decided before plotters builds the chart.
struct Layout {
    x: Axis,
    y: Axis,
    x_ticks: Ticks,
    y_ticks: Ticks,
    x_area: u32,
    y_area: u32,
    right_margin: u32,
    categories: Option<CategoryLabels>,
}

/// Category labels of a bar panel, drawn by us below the axis.
struct CategoryLabels {
    labels: Vec<String>,
    px: f64,
    rotated: bool,
}

const MARGIN: u32 = 4;

fn caption_h(panel: &Panel) -> f64 {
    if panel.title.is_empty() { 0.0 } else { PANEL_TITLE_PX + 2.0 * (PANEL_TITLE_PX / 2.0).min(5.0) }
}

/// The data-fitted (or fixed) axes of panel number `index`.
fn fit_axes(panel: &Panel, index: usize) -> Result<(Axis, Axis), Failure> {
    if let PanelKind::HeatMap(map) = &panel.kind {
        let ok = |(lo, hi): (f64, f64)| lo.is_finite() && hi.is_finite() && lo < hi;
        if !ok(map.x) || !ok(map.y) || map.nx == 0 || map.ny == 0 || map.values.len() != map.nx * map.ny {
            let message = format!("heat map extents {:?} × {:?} or grid {}×{} invalid", map.x, map.y, map.nx, map.ny);
            return Err(Failure::Range { panel: index, message });
        }
        return Ok((Axis { log: false, lo: map.x.0, hi: map.x.1 }, Axis { log: false, lo: map.y.0, hi: map.y.1 }));
    }
    let range_err = |axis: &str, m: String| Failure::Range { panel: index, message: format!("{axis} axis: {m}") };
    let x = match &panel.kind {
        PanelKind::Xy => {
            let markers_only = panel.series.iter().all(|s| s.style == Style::Markers);
            let rule = RangeRule { margin: if markers_only { 0.04 } else { 0.0 }, include_zero: false };
            let xs = panel.series.iter().flat_map(|s| all_points(s).map(|p| p.0));
            Axis::fit(xs, panel.x_log, panel.x_range, rule).map_err(|m| range_err("x", m))?
        }
        PanelKind::Bars { categories } => Axis { log: false, lo: -0.5, hi: categories.len().max(1) as f64 - 0.5 },
        PanelKind::HeatMap(_) => unreachable!("handled above"),
    };
    let bars = matches!(panel.kind, PanelKind::Bars { .. });
    let ys = panel.series.iter().flat_map(|s| all_points(s).map(|p| p.1));
    let y_rule = RangeRule { margin: 0.05, include_zero: bars };
    let y = Axis::fit(ys, panel.y_log, panel.y_range, y_rule).map_err(|m| range_err("y", m))?;
    Ok((x, y))
}

fn plan_panel(panel: &Panel, index: usize, (pw, ph): (u32, u32), legend: Option<&[Entry]>) -> Result<Layout, Failure> {
    let (x, y) = fit_axes(panel, index)?;
    let categories = match &panel.kind {
        PanelKind::Bars { categories } => Some(categories),
        PanelKind::Xy | PanelKind::HeatMap(_) => None,
    };
    let bar_w = match &panel.kind {
        PanelKind::HeatMap(map) => colorbar_width(map),
        _ => 0.0,
    };
    let bars = categories.is_some();

    let (pw, ph) = (pw as f64, ph as f64);
    let desc_h = |label: &str| if label.is_empty() { 0.0 } else { AXIS_LABEL_PX * 1.3 };
    let tick_row_h = LABEL_DIST + TICK_PX * 1.2;
    // Bar labels need the plot width, which needs the y ticks; plan with a provisional height.
    let plain_x_area = tick_row_h + desc_h(&panel.x_label) + 2.0;
    let guess_x_area = if bars { plain_x_area.max(0.3 * ph) } else { plain_x_area };
    let provisional_plot_h = ph - caption_h(panel) - 2.0 * MARGIN as f64 - guess_x_area;
    let y_area_for = |ticks: &Ticks| {
        let widest = ticks.major.iter().map(|(_, s)| text_width(s, TICK_PX)).fold(0.0, f64::max);
        widest + LABEL_DIST + 4.0 + desc_h(&panel.y_label)
    };
    let y_ticks = y.ticks(max_y_ticks(provisional_plot_h));
    let y_area = y_area_for(&y_ticks);
    let plot_w = (pw - y_area - 2.0 * MARGIN as f64 - 8.0 - bar_w).max(20.0);

    let (x_ticks, cat, x_area) = match categories {
        None => {
            let ticks = fit_x_ticks(&x, plot_w);
            (ticks, None, plain_x_area)
        }
        Some(cats) => {
            let (labels, area_h) = plan_categories(cats, plot_w, ph, desc_h(&panel.x_label));
            let ticks = Ticks { major: (0..cats.len()).map(|i| (i as f64, String::new())).collect(), minor: vec![] };
            (ticks, Some(labels), area_h)
        }
    };
    let plot_h = ph - caption_h(panel) - 2.0 * MARGIN as f64 - x_area;
    let y = match legend {
        Some(entries) if panel.y_range.is_none() => with_legend_headroom(panel, &x, y, entries, (plot_w, plot_h)),
        _ => y,
    };
    let y_ticks = y.ticks(max_y_ticks(plot_h));
    let y_area = y_area_for(&y_ticks).max(y_area);
    let last_x_label = x_ticks.major.last().map_or(0.0, |(_, s)| text_width(s, TICK_PX));
    Ok(Layout {
        x,
        y,
        x_ticks,
        y_ticks,
        x_area: x_area.ceil() as u32,
        y_area: y_area.ceil() as u32,
        right_margin: ((last_x_label / 2.0 + 2.0).max(8.0) + bar_w).ceil() as u32,
        categories: cat,
    })
}

/// Raises the top of an automatic y range until the legend fits in a plot corner without
/// covering data (at most doubling the span); `(w, h)` is the estimated plot size in pixels.
fn with_legend_headroom(panel: &Panel, x: &Axis, y: Axis, entries: &[Entry], (w, h): (f64, f64)) -> Axis {
    let (_, lh) = legend_box_size(entries);
    let plot = (0..w as i32, 0..h as i32);
    let clip = Rect { x0: x.lo, x1: x.hi, y0: y.lo, y1: y.hi };
    let to_px = |(px, py): (f64, f64)| ((px - x.lo) / (x.hi - x.lo) * w, (y.hi - py) / (y.hi - y.lo) * h);
    let occupied: Vec<Segment> =
        occupied_segments(panel, x, &y, &clip).into_iter().map(|(a, b)| (to_px(a), to_px(b))).collect();
    if legend_corner(&occupied, &plot, legend_box_size(entries)).1 == 0 {
        return y;
    }
    let f = ((lh as f64 + 12.0) / h).min(0.5);
    Axis { hi: y.lo + (y.hi - y.lo) / (1.0 - f), ..y }
}

fn max_y_ticks(plot_h: f64) -> usize {
    ((plot_h / (TICK_PX * 3.0)).floor() as usize).clamp(2, 10)
}

/// The densest tick set whose labels fit along `plot_w` with room between them.
fn fit_x_ticks(x: &Axis, plot_w: f64) -> Ticks {
    let start = ((plot_w / 45.0).floor() as usize).clamp(2, 12);
    let mut ticks = x.ticks(start);
    for n in (2..=start).rev() {
        ticks = x.ticks(n);
        let needed: f64 = ticks.major.iter().map(|(_, s)| text_width(s, TICK_PX) + 12.0).sum();
        if needed <= plot_w * 0.9 {
            break;
        }
    }
    ticks
}

/// Category label size, orientation and truncation; returns the labels and the x label area height.
fn plan_categories(cats: &[String], plot_w: f64, ph: f64, desc_h: f64) -> (CategoryLabels, f64) {
    let slot = plot_w / cats.len().max(1) as f64;
    let px = if slot < TICK_PX * 1.3 { (slot / 1.3).max(6.0) } else { TICK_PX };
    let widest = cats.iter().map(|c| text_width(c, px)).fold(0.0, f64::max);
    let rotated = widest > slot * 0.9;
    let (labels, extent) = if rotated {
        let max_w = (0.4 * ph - LABEL_DIST - desc_h).max(20.0);
        let labels: Vec<String> = cats.iter().map(|c| fit_text(c, px, max_w)).collect();
        let extent = labels.iter().map(|c| text_width(c, px)).fold(0.0, f64::max);
        (labels, extent)
    } else {
        (cats.to_vec(), px * 1.2)
    };
    let area = LABEL_DIST + extent + 4.0 + desc_h + 2.0;
    (CategoryLabels { labels, px, rotated }, area)
}

/// Every (x, y) of a series, including the lower edge of a band.
fn all_points(s: &Series) -> impl Iterator<Item = (f64, f64)> + '_ {
    let lower: &[(f64, f64)] = match &s.style {
        Style::Band { lower } => lower,
        _ => &[],
    };
    s.points.iter().chain(lower).copied()
}

fn draw_panel(
    cell: &Area,
    panel: &Panel,
    index: usize,
    with_legend: bool,
    images: &mut Vec<String>,
) -> Result<(), Failure> {
    let entries = if with_legend { panel_entries(panel) } else { Vec::new() };
    let legend = (!entries.is_empty()).then_some(entries.as_slice());
    let layout = plan_panel(panel, index, cell.dim_in_pixel(), legend)?;
    let Layout { x, y, x_ticks, y_ticks, .. } = &layout;
    let mut builder = ChartBuilder::on(cell);
    builder
        .margin(MARGIN)
        .margin_right(layout.right_margin)
        .x_label_area_size(layout.x_area)
        .y_label_area_size(layout.y_area);
    if !panel.title.is_empty() {
        let w = cell.dim_in_pixel().0 as f64 - 8.0;
        builder.caption(fit_text(&panel.title, PANEL_TITLE_PX, w), font(PANEL_TITLE_PX));
    }
    let mut chart = builder.build_cartesian_2d(TickedRange::new(x, x_ticks), TickedRange::new(y, y_ticks))?;

    let x_fmt = |v: &f64| tick_label(x_ticks, *v);
    let y_fmt = |v: &f64| tick_label(y_ticks, *v);
    let mut mesh = chart.configure_mesh();
    mesh.set_all_tick_mark_size(TICK_MARK)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style(font(TICK_PX))
        .axis_desc_style(font(AXIS_LABEL_PX))
        .bold_line_style(BLACK.mix(0.15))
        .light_line_style(BLACK.mix(0.06));
    if !panel.x_label.is_empty() {
        mesh.x_desc(panel.x_label.as_str());
    }
    if !panel.y_label.is_empty() {
        mesh.y_desc(panel.y_label.as_str());
    }
    if layout.categories.is_some() {
        mesh.disable_x_mesh();
    }
    mesh.draw()?;

    let clip = Rect { x0: x.lo, x1: x.hi, y0: y.lo, y1: y.hi };
    match &panel.kind {
        PanelKind::Xy => draw_xy_series(&mut chart, panel, x, y, &clip)?,
        PanelKind::Bars { categories } => draw_bars(&mut chart, panel, categories.len(), y)?,
        PanelKind::HeatMap(map) => {
            let plot = chart.plotting_area().get_pixel_range();
            draw_heat_map(cell, map, &plot, images)?;
            draw_xy_series(&mut chart, panel, x, y, &clip)?;
        }
    }
    if let Some(cats) = &layout.categories {
        draw_category_labels(cell, &chart, cats, y.lo)?;
    }
    if let Some(entries) = legend {
        let to_px = |p: (f64, f64)| {
            let (px, py) = chart.backend_coord(&p);
            (px as f64, py as f64)
        };
        let occupied: Vec<Segment> =
            occupied_segments(panel, x, y, &clip).into_iter().map(|(a, b)| (to_px(a), to_px(b))).collect();
        let plot = chart.plotting_area().get_pixel_range();
        let ((cx, cy), _) = legend_corner(&occupied, &plot, legend_box_size(entries));
        let base = cell.get_base_pixel();
        draw_legend_box(cell, entries, (cx - base.0, cy - base.1))?;
    }
    Ok(())
}

/// A line segment (a point if both ends coincide).
type Segment = ((f64, f64), (f64, f64));

/// Plot-space outline of everything drawn in the panel (line pieces, markers, bar edges), used
/// to keep the legend off the data.
fn occupied_segments(panel: &Panel, x: &Axis, y: &Axis, clip: &Rect) -> Vec<Segment> {
    let map = |&(px, py): &(f64, f64)| Some((x.plot_coord(px)?, y.plot_coord(py)?));
    let mut out = Vec::new();
    match &panel.kind {
        PanelKind::Xy | PanelKind::HeatMap(_) => {
            for s in &panel.series {
                let mapped: Vec<Option<(f64, f64)>> = all_points(s).map(|p| map(&p)).collect();
                for piece in clip_polyline(&mapped, clip) {
                    out.extend(piece.windows(2).map(|w| (w[0], w[1])));
                }
                out.extend(mapped.into_iter().flatten().filter(|p| clip.contains(*p)).map(|p| (p, p)));
            }
        }
        PanelKind::Bars { categories } => {
            for b in bars(panel, categories.len(), y) {
                let mid = (b.left + b.right) / 2.0;
                out.push(((b.left, b.top), (b.right, b.top)));
                out.push(((mid, b.base), (mid, b.top)));
            }
        }
    }
    out
}

/// The label of the major tick at plot-space value `v` (plotters hands back our own values).
fn tick_label(ticks: &Ticks, v: f64) -> String {
    ticks
        .major
        .iter()
        .find(|(t, _)| (t - v).abs() <= 1e-9 * (1.0 + t.abs()))
        .map(|(_, s)| s.clone())
        .unwrap_or_default()
}

fn series_color(s: &Series, index: usize) -> RGBColor {
    rgb(s.color.unwrap_or(index))
}

/// Bands first, then lines, then markers, so measurements stay visible on top.
fn draw_xy_series(
    chart: &mut ChartContext<SVGBackend, Coord>,
    panel: &Panel,
    x: &Axis,
    y: &Axis,
    clip: &Rect,
) -> Result<(), Failure> {
    let map = |&(px, py): &(f64, f64)| Some((x.plot_coord(px)?, y.plot_coord(py)?));
    for (i, s) in panel.series.iter().enumerate() {
        if let Style::Band { lower } = &s.style {
            let outline: Vec<(f64, f64)> =
                s.points.iter().filter_map(map).chain(lower.iter().rev().filter_map(map)).collect();
            let visible = clip_polygon(&outline, clip);
            if visible.len() >= 3 {
                chart
                    .draw_series(std::iter::once(Polygon::new(visible, series_color(s, i).mix(BAND_ALPHA).filled())))?;
            }
        }
    }
    for (i, s) in panel.series.iter().enumerate() {
        let style = series_color(s, i).stroke_width(LINE_WIDTH);
        let mapped: Vec<Option<(f64, f64)>> = s.points.iter().map(map).collect();
        match s.style {
            Style::Line | Style::LineMarkers => {
                let pieces = clip_polyline(&mapped, clip);
                chart.draw_series(pieces.into_iter().map(|p| PathElement::new(p, style)))?;
            }
            Style::Dashed => {
                for piece in clip_polyline(&mapped, clip) {
                    chart.draw_series(DashedLineSeries::new(piece, 6, 4, style))?;
                }
            }
            Style::Markers | Style::Band { .. } => {}
        }
    }
    for (i, s) in panel.series.iter().enumerate() {
        if matches!(s.style, Style::Markers | Style::LineMarkers) {
            let fill = series_color(s, i).filled();
            let inside = s.points.iter().filter_map(map).filter(|p| clip.contains(*p));
            chart.draw_series(inside.map(|p| Circle::new(p, MARKER_RADIUS, fill)))?;
        }
    }
    Ok(())
}

/// One bar of a grouped bar chart, in plot space.
struct Bar {
    series: usize,
    left: f64,
    right: f64,
    base: f64,
    top: f64,
}

/// The bars of a bar panel: series `j` of `m` fills the `j`-th sub-slot of the 0.8-wide slot
/// centred on each category; heights are clamped to the y range, invalid points skipped.
fn bars(panel: &Panel, n_categories: usize, y: &Axis) -> Vec<Bar> {
    let width = 0.8 / panel.series.len().max(1) as f64;
    let base = if y.log { y.lo } else { 0.0f64.clamp(y.lo, y.hi) };
    let mut out = Vec::new();
    for (series, s) in panel.series.iter().enumerate() {
        for &(cx, v) in &s.points {
            let valid_category = cx.fract() == 0.0 && cx >= 0.0 && cx < n_categories as f64;
            if let (true, Some(top)) = (valid_category, y.plot_coord(v)) {
                let left = cx - 0.4 + series as f64 * width;
                out.push(Bar { series, left, right: left + width, base, top: top.clamp(y.lo, y.hi) });
            }
        }
    }
    out
}

fn draw_bars(
    chart: &mut ChartContext<SVGBackend, Coord>,
    panel: &Panel,
    n_categories: usize,
    y: &Axis,
) -> Result<(), Failure> {
    let rects = bars(panel, n_categories, y).into_iter().map(|b| {
        let gap = 0.08 * (b.right - b.left);
        let fill = series_color(&panel.series[b.series], b.series).filled();
        Rectangle::new([(b.left + gap, b.base), (b.right - gap, b.top)], fill)
    });
    chart.draw_series(rects)?;
    Ok(())
}

fn draw_category_labels(
    cell: &Area,
    chart: &ChartContext<SVGBackend, Coord>,
    cats: &CategoryLabels,
    y_lo: f64,
) -> Result<(), Failure> {
    let base = cell.get_base_pixel();
    let style = if cats.rotated {
        font(cats.px).transform(FontTransform::Rotate270).pos(Pos::new(HPos::Right, VPos::Center))
    } else {
        font(cats.px).pos(Pos::new(HPos::Center, VPos::Top))
    };
    for (i, label) in cats.labels.iter().enumerate() {
        let (px, py) = chart.backend_coord(&(i as f64, y_lo));
        let at = (px - base.0, py - base.1 + LABEL_DIST as i32);
        cell.draw(&Text::new(label.clone(), at, style.clone()))?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Legends

/// How a legend entry's sample is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Swatch {
    Line,
    Dashed,
    Marker,
    LineMarker,
    Band,
    Bar,
}

#[derive(Debug, Clone, PartialEq)]
struct Entry {
    label: String,
    swatch: Swatch,
    color: usize,
}

fn panel_entries(panel: &Panel) -> Vec<Entry> {
    let bars = matches!(panel.kind, PanelKind::Bars { .. });
    panel
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.label.is_empty())
        .map(|(i, s)| Entry {
            label: s.label.clone(),
            swatch: if bars {
                Swatch::Bar
            } else {
                match s.style {
                    Style::Line => Swatch::Line,
                    Style::Dashed => Swatch::Dashed,
                    Style::Markers => Swatch::Marker,
                    Style::LineMarkers => Swatch::LineMarker,
                    Style::Band { .. } => Swatch::Band,
                }
            },
            color: s.color.unwrap_or(i),
        })
        .collect()
}

/// Distinct entries of all panels, in order of first appearance.
fn shared_entries(panels: &[Panel]) -> Vec<Entry> {
    let mut out: Vec<Entry> = Vec::new();
    for e in panels.iter().flat_map(panel_entries) {
        if !out.contains(&e) {
            out.push(e);
        }
    }
    out
}

fn legend_row_h() -> f64 {
    LEGEND_PX * 1.6
}

fn entry_width(e: &Entry) -> f64 {
    SWATCH_W as f64 + 6.0 + text_width(&e.label, LEGEND_PX)
}

/// Splits entries into rows no wider than `max_w` (entries separated by 16 px).
fn flow_legend(entries: &[Entry], max_w: f64) -> Vec<Vec<Entry>> {
    let mut rows: Vec<Vec<Entry>> = Vec::new();
    let mut w = 0.0;
    for e in entries {
        let ew = entry_width(e) + 16.0;
        match rows.last_mut() {
            Some(row) if w + ew <= max_w => row.push(e.clone()),
            _ => {
                rows.push(vec![e.clone()]);
                w = 0.0;
            }
        }
        w += ew;
    }
    rows
}

/// Draws flowed legend rows centred in a band of width `width` starting at `top`.
fn draw_legend_rows(root: &Area, rows: &[Vec<Entry>], top: i32, width: i32) -> Result<(), Failure> {
    let row_h = legend_row_h();
    for (r, row) in rows.iter().enumerate() {
        let row_w: f64 = row.iter().map(|e| entry_width(e) + 16.0).sum::<f64>() - 16.0;
        let mut x = (width as f64 - row_w) / 2.0;
        let yc = top + (row_h * (r as f64 + 0.5)) as i32;
        for e in row {
            draw_entry(root, e, (x as i32, yc))?;
            x += entry_width(e) + 16.0;
        }
    }
    Ok(())
}

/// Pixel size (w, h) of the framed per-panel legend.
fn legend_box_size(entries: &[Entry]) -> (i32, i32) {
    let w = entries.iter().map(entry_width).fold(0.0, f64::max) + 12.0;
    let h = entries.len() as f64 * legend_row_h() + 6.0;
    (w.ceil() as i32, h.ceil() as i32)
}

/// Top-left corner for a legend of `size` inside the plotting rectangle `plot` (pixels): the
/// corner whose box (plus 3 px) is crossed by the fewest `occupied` pixel-space segments (upper
/// right on a tie), and that count.
fn legend_corner(occupied: &[Segment], plot: &(Range<i32>, Range<i32>), (w, h): (i32, i32)) -> ((i32, i32), usize) {
    let (xr, yr) = plot;
    let (left, right) = (xr.start + 6, xr.end - 6 - w);
    let (top, bottom) = (yr.start + 6, yr.end - 6 - h);
    let covered = |(x0, y0): (i32, i32)| {
        let r = Rect { x0: (x0 - 3) as f64, x1: (x0 + w + 3) as f64, y0: (y0 - 3) as f64, y1: (y0 + h + 3) as f64 };
        occupied.iter().filter(|(a, b)| segment_hits(*a, *b, &r)).count()
    };
    [(right, top), (left, top), (right, bottom), (left, bottom)]
        .into_iter()
        .map(|corner| (corner, covered(corner)))
        .min_by_key(|&(_, n)| n)
        .unwrap_or(((right, top), 0))
}

/// Draws a framed vertical legend with its top-left corner at `(x0, y0)`.
fn draw_legend_box(area: &Area, entries: &[Entry], (x0, y0): (i32, i32)) -> Result<(), Failure> {
    let (w, h) = legend_box_size(entries);
    let frame = [(x0, y0), (x0 + w, y0 + h)];
    area.draw(&Rectangle::new(frame, WHITE.mix(0.85).filled()))?;
    area.draw(&Rectangle::new(frame, BLACK.mix(0.3).stroke_width(1)))?;
    for (i, e) in entries.iter().enumerate() {
        let yc = y0 + 3 + (legend_row_h() * (i as f64 + 0.5)) as i32;
        draw_entry(area, e, (x0 + 6, yc))?;
    }
    Ok(())
}

/// Draws one legend sample and label; `(x, yc)` is the left end of the sample at mid-height.
fn draw_entry(area: &Area, e: &Entry, (x, yc): (i32, i32)) -> Result<(), Failure> {
    let color = rgb(e.color);
    let line = color.stroke_width(LINE_WIDTH);
    let (x1, xm) = (x + SWATCH_W, x + SWATCH_W / 2);
    let half = (LEGEND_PX * 0.4) as i32;
    match e.swatch {
        Swatch::Line | Swatch::LineMarker => area.draw(&PathElement::new(vec![(x, yc), (x1, yc)], line))?,
        Swatch::Dashed => {
            for k in 0..3 {
                let a = x + k * 8;
                area.draw(&PathElement::new(vec![(a, yc), ((a + 5).min(x1), yc)], line))?;
            }
        }
        Swatch::Band => {
            area.draw(&Rectangle::new([(x, yc - half), (x1, yc + half)], color.mix(BAND_ALPHA).filled()))?
        }
        Swatch::Bar => area.draw(&Rectangle::new([(x + 4, yc - half), (x1 - 4, yc + half)], color.filled()))?,
        Swatch::Marker => {}
    }
    if matches!(e.swatch, Swatch::Marker | Swatch::LineMarker) {
        area.draw(&Circle::new((xm, yc), MARKER_RADIUS, color.filled()))?;
    }
    let style = font(LEGEND_PX).pos(Pos::new(HPos::Left, VPos::Center));
    area.draw(&Text::new(e.label.clone(), (x1 + 6, yc), style))?;
    Ok(())
}
