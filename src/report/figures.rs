//! The figures people look at, built from results: RAOs in the paper's Fig. 6 layout, response
//! spectra in the style of its Fig. 7, direction sweeps and mode shapes.

use crate::frequency::modal::Mode;
use crate::frequency::response::{Quantity, Response};
use crate::frequency::solve::DirectionalTransfer;
use crate::report::plot::{Figure, Legend, Panel, Series};
use crate::statistics::sea_response::SeaResponse;
use crate::structure::Bridge;
use std::f64::consts::PI;

/// A measured RAO point for overlays: quantity, position, direction [deg], period [s], amplitude.
#[derive(Debug, Clone, PartialEq)]
pub struct RaoPoint {
    pub quantity: Quantity,
    pub position: String,
    pub direction_deg: f64,
    pub period_s: f64,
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

/// RAO amplitude against period: rows = response types, columns = positions; one line per
/// direction, measured points as markers of the same colour.
pub fn rao_figure(responses: &[Response], rao: &DirectionalTransfer, measured: &[RaoPoint]) -> Figure {
    let mut cols: Vec<String> = Vec::new();
    for r in responses {
        if !cols.contains(&r.position) {
            cols.push(r.position.clone());
        }
    }
    let mut fig = Figure::new("Response amplitude operators", RAO_ROWS.len(), cols.len());
    fig.legend = Legend::Shared;
    fig.panel_size = (260, 170);
    for (ri, q) in RAO_ROWS.iter().enumerate() {
        for (ci, pos) in cols.iter().enumerate() {
            let Some(idx) = responses.iter().position(|r| r.quantity == *q && &r.position == pos) else { continue };
            let mut panel = Panel::xy(format!("{} {}", q.name(), pos), "T [s]", unit_per_m(*q));
            for (j, th) in rao.directions.iter().enumerate() {
                let pts: Vec<(f64, f64)> =
                    rao.omegas.iter().zip(&rao.values).map(|(w, v)| (2.0 * PI / w, v[(idx, j)].norm())).collect();
                let deg = th.to_degrees();
                panel = panel.with_series(Series::line(format!("θ = {deg:.1}°"), pts).with_color(j));
                let mp: Vec<(f64, f64)> = measured
                    .iter()
                    .filter(|m| m.quantity == *q && &m.position == pos && (m.direction_deg - deg).abs() < 0.05)
                    .map(|m| (m.period_s, m.amplitude))
                    .collect();
                if !mp.is_empty() {
                    panel = panel.with_series(Series::markers(format!("measured θ = {deg:.1}°"), mp).with_color(j));
                }
            }
            if let Some(p) = fig.panel_mut(ri, ci) {
                *p = panel;
            }
        }
    }
    fig
}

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
            panel = panel.with_series(Series::line(r.position.clone(), pts).with_color(c));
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
