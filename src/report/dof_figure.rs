//! The figure of `rao --dofs all`: every node's six displacement components as period × arc
//! position heat maps (amplitude colour-coded, a colour bar per panel), so the transfer functions
//! of the whole girder can be seen at once and the SVG stays small whatever the node and
//! direction counts.
//!
//! Columns are the components (x, y, z, rx, ry, rz in the node frames). With up to
//! [`MAX_DOF_ROWS`] directions there is one row per direction; beyond, one row of the largest
//! amplitude over all directions (the envelope), its title saying so. Built chunk by chunk while
//! the directions are solved, like [`crate::report::figures::RaoFigureBuilder`].

use crate::frequency::response::{Quantity, Response};
use crate::frequency::solve::DirectionalTransfer;
use crate::report::figures::grid_extent;
use crate::report::plot::{Figure, HeatMap, Legend, Panel};
use std::f64::consts::PI;

/// Up to this many directions the DOF figure has a row per direction; beyond, the envelope.
pub const MAX_DOF_ROWS: usize = 3;

/// The DOF heat maps, filled chunk by chunk.
pub struct DofFigureBuilder {
    /// (arc position \[m\], component 0..6) of each response, `None` if not a node DOF.
    at: Vec<Option<(f64, usize)>>,
    /// Direction \[deg\] of each row (empty: the envelope row).
    rows: Vec<f64>,
    /// maps[row][component].
    maps: Vec<Vec<HeatMap>>,
}

impl DofFigureBuilder {
    /// A figure for the node-DOF `responses` (position `N<i>`; others are skipped) of nodes at
    /// arc positions `node_s` \[m\], for directions `dirs_deg` and `periods` \[s\].
    pub fn new(responses: &[Response], node_s: &[f64], dirs_deg: &[f64], periods: &[f64]) -> Self {
        let at = responses
            .iter()
            .map(|r| {
                let comp = Quantity::ALL[..6].iter().position(|q| *q == r.quantity)?;
                node_s.get(r.node).map(|&s| (s, comp))
            })
            .collect::<Vec<_>>();
        let s: Vec<f64> = at.iter().flatten().map(|a| a.0).collect();
        let (sx, nx) = grid_extent(&s);
        let (ty, ny) = grid_extent(periods);
        let rows: Vec<f64> = if dirs_deg.len() <= MAX_DOF_ROWS { dirs_deg.to_vec() } else { Vec::new() };
        let n_rows = rows.len().max(1);
        let maps = (0..n_rows).map(|_| (0..6).map(|_| HeatMap::empty(sx, ty, nx, ny)).collect()).collect();
        DofFigureBuilder { at, rows, maps }
    }

    /// Adds the directions of `chunk` (rows = the responses given to [`Self::new`]).
    pub fn add(&mut self, chunk: &DirectionalTransfer) {
        let periods: Vec<f64> = chunk.omegas.iter().map(|w| 2.0 * PI / w).collect();
        for (j, th) in chunk.directions.iter().enumerate() {
            let deg = th.to_degrees();
            let row = if self.rows.is_empty() {
                0
            } else {
                match self.rows.iter().position(|d| (d - deg).abs() < 1e-6) {
                    Some(r) => r,
                    None => continue,
                }
            };
            for (k, a) in self.at.iter().enumerate() {
                let Some((s, comp)) = *a else { continue };
                for (i, v) in chunk.values.iter().enumerate() {
                    self.maps[row][comp].add_max(s, periods[i], v[(k, j)].norm());
                }
            }
        }
    }

    /// The figure: rows = directions (or the envelope), columns = the six components.
    pub fn finish(self) -> Figure {
        let n_rows = self.maps.len();
        let mut fig = Figure::new("Transfer functions of every node: amplitude per m of wave", n_rows, 6);
        fig.legend = Legend::Shared;
        fig.panel_size = (300, 220);
        for (r, maps) in self.maps.into_iter().enumerate() {
            let which = match self.rows.get(r) {
                Some(d) => format!("θ = {d:.1}°"),
                None => "max over directions".to_string(),
            };
            for (c, mut m) in maps.into_iter().enumerate() {
                m.fill_empty_lines();
                let q = Quantity::ALL[c];
                let title = format!("{} {which} [{}/m]", q.name(), q.unit());
                if let Some(p) = fig.panel_mut(r, c) {
                    *p = Panel::heat_map(title, "s [m]", "T [s]", m);
                }
            }
        }
        fig
    }
}
