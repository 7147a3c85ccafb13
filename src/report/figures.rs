//! The figures people look at, built from results: RAOs in the paper's Fig. 6 layout (or, beyond
//! [`MAX_LINE_DIRECTIONS`] directions, one period × direction heat map per response), response
//! spectra in the style of its Fig. 7, direction sweeps and mode shapes.
//!
//! Figure sizes stay bounded whatever the size of the result: heat maps are embedded images of
//! at most [`MAX_HEAT_CELLS`] cells a side, and line series of more than [`MAX_LINE_POINTS`]
//! points are thinned to the minimum and maximum of each of that many bins (the envelope a
//! screen can show).

use crate::frequency::modal::Mode;
use crate::frequency::response::{Quantity, Response};
use crate::frequency::solve::DirectionalTransfer;
use crate::report::plot::{Figure, HeatMap, Legend, Panel, Series};
use crate::statistics::sea_response::SeaResponse;
use crate::structure::Bridge;
use std::f64::consts::PI;

/// A measured RAO point for overlays: quantity, position, direction \[deg\], period \[s\], amplitude.
#[derive(Debug, Clone, PartialEq)]
pub struct RaoPoint {
    /// Response quantity.
    pub quantity: Quantity,
    /// Position name (as in the model).
    pub position: String,
    /// Wave direction \[deg\].
    pub direction_deg: f64,
    /// Wave period \[s\].
    pub period_s: f64,
    /// RAO amplitude (unit of the quantity per m).
    pub amplitude: f64,
}

/// Rows of the RAO figure (response types) and its columns (positions).
const RAO_ROWS: [Quantity; 9] = [
    Quantity::YG,
    Quantity::ZG,
    Quantity::RXG,
    Quantity::MYG,
    Quantity::MZG,
    Quantity::QYG,
    Quantity::QZG,
    Quantity::FXG,
    Quantity::MXG,
];

fn unit_per_m(q: Quantity) -> String {
    format!("{}/m", q.unit())
}

/// Up to this many directions the RAO figure has one line per direction (the paper's Fig. 6);
/// beyond, one heat map per response.
pub const MAX_LINE_DIRECTIONS: usize = 6;

/// Largest heat-map grid side (cells are merged, keeping the maximum, beyond it).
pub const MAX_HEAT_CELLS: usize = 360;

/// Largest number of points drawn for one line series.
pub const MAX_LINE_POINTS: usize = 1000;

/// RAO amplitude against period: rows = response types, columns = positions; one line per
/// direction, measured points as markers of the same colour (or heat maps, see
/// [`RaoFigureBuilder`]).
pub fn rao_figure(responses: &[Response], rao: &DirectionalTransfer, measured: &[RaoPoint]) -> Figure {
    let dirs: Vec<f64> = rao.directions.iter().map(|d| d.to_degrees()).collect();
    let periods: Vec<f64> = rao.omegas.iter().map(|w| 2.0 * PI / w).collect();
    let mut b = RaoFigureBuilder::new(responses, &dirs, &periods);
    b.add(rao);
    b.finish(measured)
}

/// The RAO figure built chunk by chunk while the directions are solved: it keeps only what it
/// draws (the lines of a few directions, or fixed-size heat-map grids), so its memory does not
/// grow with the number of directions.
pub struct RaoFigureBuilder {
    cols: Vec<String>,
    /// (row, col, response index, quantity) of each panel.
    slots: Vec<(usize, usize, usize, Quantity)>,
    content: RaoContent,
}

/// One direction's line: (direction \[deg\], (period \[s\], amplitude) points).
type DirectionLine = (f64, Vec<(f64, f64)>);

enum RaoContent {
    /// Per panel: one line per direction.
    Lines(Vec<Vec<DirectionLine>>),
    /// Per panel: amplitude over (direction \[deg\], period \[s\]).
    Heat(Vec<HeatMap>),
}

impl RaoFigureBuilder {
    /// A figure for these responses, directions \[deg\] (with the model's offset, as in the result)
    /// and periods \[s\].
    pub fn new(responses: &[Response], dirs_deg: &[f64], periods: &[f64]) -> Self {
        let mut cols: Vec<String> = Vec::new();
        for r in responses {
            if !cols.contains(&r.position) {
                cols.push(r.position.clone());
            }
        }
        let mut slots = Vec::new();
        for (ri, q) in RAO_ROWS.iter().enumerate() {
            for (ci, pos) in cols.iter().enumerate() {
                if let Some(idx) = responses.iter().position(|r| r.quantity == *q && &r.position == pos) {
                    slots.push((ri, ci, idx, *q));
                }
            }
        }
        let content = if dirs_deg.len() <= MAX_LINE_DIRECTIONS {
            RaoContent::Lines(vec![Vec::new(); slots.len()])
        } else {
            let x = grid_extent(dirs_deg);
            let y = grid_extent(periods);
            RaoContent::Heat(slots.iter().map(|_| HeatMap::empty(x.0, y.0, x.1, y.1)).collect())
        };
        RaoFigureBuilder { cols, slots, content }
    }

    /// Adds the directions of `chunk` (rows = the responses given to [`Self::new`]).
    pub fn add(&mut self, chunk: &DirectionalTransfer) {
        let periods: Vec<f64> = chunk.omegas.iter().map(|w| 2.0 * PI / w).collect();
        match &mut self.content {
            RaoContent::Lines(lines) => {
                for (k, &(_, _, idx, _)) in self.slots.iter().enumerate() {
                    for (j, th) in chunk.directions.iter().enumerate() {
                        let amp = periods.iter().zip(&chunk.values).map(|(t, v)| (*t, v[(idx, j)].norm())).collect();
                        lines[k].push((th.to_degrees(), amp));
                    }
                }
            }
            RaoContent::Heat(maps) => {
                let Some(first) = maps.first() else { return };
                let cells: Vec<Option<(usize, usize)>> = chunk
                    .directions
                    .iter()
                    .flat_map(|th| periods.iter().map(move |t| (th.to_degrees(), *t)))
                    .map(|(d, t)| first.cell_of(d, t))
                    .collect();
                let n_t = periods.len();
                for (map, &(_, _, idx, _)) in maps.iter_mut().zip(&self.slots) {
                    for (i, v) in chunk.values.iter().enumerate() {
                        for j in 0..chunk.directions.len() {
                            if let Some((ix, iy)) = cells[j * n_t + i] {
                                map.add_max_at(ix, iy, v[(idx, j)].norm());
                            }
                        }
                    }
                }
            }
        }
    }

    /// The figure, with measured points overlaid on the line panels.
    pub fn finish(self, measured: &[RaoPoint]) -> Figure {
        let heat = matches!(self.content, RaoContent::Heat(_));
        let title =
            if heat { "Response amplitude operators: amplitude per m of wave" } else { "Response amplitude operators" };
        let mut fig = Figure::new(title, RAO_ROWS.len(), self.cols.len());
        fig.legend = Legend::Shared;
        fig.panel_size = if heat { (300, 200) } else { (260, 170) };
        let panels: Vec<Panel> = match self.content {
            RaoContent::Lines(lines) => self
                .slots
                .iter()
                .zip(lines)
                .map(|(&(_, ci, _, q), l)| line_panel(q, &self.cols[ci], l, measured))
                .collect(),
            RaoContent::Heat(maps) => self
                .slots
                .iter()
                .zip(maps)
                .map(|(&(_, ci, _, q), m)| {
                    let title = format!("{} {} [{}]", q.name(), self.cols[ci], unit_per_m(q));
                    Panel::heat_map(title, "θ [deg]", "T [s]", m)
                })
                .collect(),
        };
        for (&(ri, ci, _, _), panel) in self.slots.iter().zip(panels) {
            if let Some(p) = fig.panel_mut(ri, ci) {
                *p = panel;
            }
        }
        fig
    }
}

/// One line panel of the Fig. 6 layout: a line per direction, measured points as markers.
fn line_panel(q: Quantity, pos: &str, lines: Vec<DirectionLine>, measured: &[RaoPoint]) -> Panel {
    let mut panel = Panel::xy(format!("{} {}", q.name(), pos), "T [s]", unit_per_m(q));
    for (j, (deg, pts)) in lines.into_iter().enumerate() {
        panel = panel.with_series(Series::line(format!("θ = {deg:.1}°"), thin(pts)).with_color(j));
        let mp: Vec<(f64, f64)> = measured
            .iter()
            .filter(|m| m.quantity == q && m.position == pos && (m.direction_deg - deg).abs() < 0.05)
            .map(|m| (m.period_s, m.amplitude))
            .collect();
        if !mp.is_empty() {
            panel = panel.with_series(Series::markers(format!("measured θ = {deg:.1}°"), mp).with_color(j));
        }
    }
    panel
}

/// (extent, cells) of a heat-map axis over these cell-centre values: one cell per distinct value
/// up to [`MAX_HEAT_CELLS`], the extent half a cell beyond the outermost values.
pub(crate) fn grid_extent(values: &[f64]) -> ((f64, f64), usize) {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut sorted: Vec<f64> = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    let n = sorted.len().clamp(1, MAX_HEAT_CELLS);
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        let c = if lo.is_finite() { lo } else { 0.0 };
        return ((c - 0.5, c + 0.5), 1);
    }
    let half = (hi - lo) / (n - 1).max(1) as f64 / 2.0;
    ((lo - half, hi + half), n)
}

/// A line of at most [`MAX_LINE_POINTS`] points: beyond, each of that many bins of consecutive
/// points keeps its minimum and maximum (in drawing order), so peaks survive.
pub fn thin(points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if points.len() <= MAX_LINE_POINTS {
        return points;
    }
    let bins = MAX_LINE_POINTS / 2;
    let size = points.len().div_ceil(bins);
    let mut out = Vec::with_capacity(2 * bins);
    for chunk in points.chunks(size) {
        let lo = chunk.iter().enumerate().min_by(|a, b| a.1.1.total_cmp(&b.1.1)).map_or(0, |p| p.0);
        let hi = chunk.iter().enumerate().max_by(|a, b| a.1.1.total_cmp(&b.1.1)).map_or(0, |p| p.0);
        let (a, b) = (lo.min(hi), lo.max(hi));
        out.push(chunk[a]);
        if b != a {
            out.push(chunk[b]);
        }
    }
    out
}

/// The responses of the paper's Fig. 7 (horizontal response types and torsion where they are
/// most influenced by the wave direction), for [`spectra_figure`].
pub const FIG7_RESPONSES: [(Quantity, &str); 6] = [
    (Quantity::YG, "Pos1"),
    (Quantity::YG, "Pos3"),
    (Quantity::MZG, "Pos1"),
    (Quantity::QYG, "End1"),
    (Quantity::RXG, "Pos3"),
    (Quantity::ZG, "Pos3"),
];

/// Response spectra against period for a set of analyses (one line each), one panel per
/// requested response.
pub fn spectra_figure(title: &str, runs: &[(String, &SeaResponse)], wanted: &[(Quantity, &str)]) -> Figure {
    let cols = 3.min(wanted.len()).max(1);
    let rows = wanted.len().div_ceil(cols).max(1);
    let mut fig = Figure::new(title, rows, cols);
    fig.legend = Legend::Shared;
    for (k, (q, pos)) in wanted.iter().enumerate() {
        let mut panel = Panel::xy(format!("{} {}", q.name(), pos), "ω [rad/s]", format!("S [{}²·s]", q.unit()));
        for (c, (label, run)) in runs.iter().enumerate() {
            if let Some(i) = run.responses.iter().position(|r| r.quantity == *q && r.position == *pos) {
                let pts: Vec<(f64, f64)> = run.omegas.iter().zip(&run.spectra[i]).map(|(w, s)| (*w, *s)).collect();
                panel = panel.with_series(Series::line(label.clone(), pts).with_color(c));
            }
        }
        if let Some(p) = fig.panel_mut(k / cols, k % cols) {
            *p = panel;
        }
    }
    fig
}

/// Standard deviation against main wave direction, one panel per response type, one line per
/// position.
pub fn sweep_figure(title: &str, responses: &[Response], dirs_deg: &[f64], stds: &[Vec<f64>]) -> Figure {
    let mut types: Vec<Quantity> = Vec::new();
    for r in responses {
        if !types.contains(&r.quantity) {
            types.push(r.quantity);
        }
    }
    let cols = 3;
    let mut fig = Figure::new(title, types.len().div_ceil(cols), cols);
    for (k, q) in types.iter().enumerate() {
        let mut panel = Panel::xy(q.name(), "θ [deg]", format!("std [{}]", q.unit()));
        for (c, (i, r)) in responses.iter().enumerate().filter(|(_, r)| r.quantity == *q).enumerate() {
            let pts: Vec<(f64, f64)> = dirs_deg.iter().zip(stds).map(|(d, row)| (*d, row[i])).collect();
            panel = panel.with_series(Series::line(r.position.clone(), thin(pts)).with_color(c));
        }
        if let Some(p) = fig.panel_mut(k / cols, k % cols) {
            *p = panel;
        }
    }
    fig
}

/// Mode shapes along the arc: Y_G, Z_G and R_X (rad × 10 m) of each mode, one panel a mode.
pub fn mode_shapes_figure(bridge: &Bridge, modes: &[Mode]) -> Figure {
    let cols = 4;
    let mut fig = Figure::new("Mode shapes (girder axes, normalised)", modes.len().div_ceil(cols).max(1), cols);
    fig.legend = Legend::Shared;
    for (k, m) in modes.iter().enumerate() {
        let peak = (0..bridge.nodes.len())
            .flat_map(|i| [m.shape[6 * i + 1].abs(), m.shape[6 * i + 2].abs(), 10.0 * m.shape[6 * i + 3].abs()])
            .fold(f64::MIN_POSITIVE, f64::max);
        let comp = |dof: usize, scale: f64| -> Vec<(f64, f64)> {
            bridge.nodes.iter().enumerate().map(|(i, n)| (n.s, scale * m.shape[6 * i + dof] / peak)).collect()
        };
        let panel = Panel::xy(format!("{} {} T = {:.2} s", k + 1, m.label, m.period), "s [m]", "shape")
            .with_series(Series::line("Y_G", comp(1, 1.0)).with_color(0))
            .with_series(Series::line("Z_G", comp(2, 1.0)).with_color(1))
            .with_series(Series::line("R_X × 10 m", comp(3, 10.0)).with_color(2));
        if let Some(p) = fig.panel_mut(k / cols, k % cols) {
            *p = panel;
        }
    }
    fig
}
