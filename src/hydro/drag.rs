//! Where the pontoons' viscous drag acts: the Morison elements of paper Eq. 5, each a point on
//! the hull with coefficients c_j = ½ρ C_j A_j (j = X_P, Y_P, Z_P) on the relative velocity
//! there, shared by the frequency-domain linearisation (`statistics::sea_response`) and the
//! time domain (`timedomain::bridge`).
//!
//! Two distributions ([`DragDistribution`]):
//! - **Point**: one element per pontoon at the centre of buoyancy, as in the paper. It has no
//!   moment arm, so the heave drag C_z = 5 on the 886 m² bottom gives no roll or pitch damping
//!   and the horizontal drag no yaw damping.
//! - **Strips**: the heave drag spread over the flat bottom (keel level) in cells of the
//!   stadium-shaped water plane, the surge drag over strips along the long side (the face
//!   normal to X_P, uniform in Y_P) and the sway drag over strips across the width (uniform in
//!   X_P), both at mid-draft. Each element's relative velocity includes the rotation (u + θ̇ × r)
//!   and the wave kinematics at its own point, so roll, pitch and yaw get the drag damping of
//!   their lever arms. The reference areas are shared exactly (Σ cells = A_j).
//!
//! A cell's point is not its centroid but the point with the cell's own second moments
//! (x_c = sign(x̄)·√⟨x²⟩, same for y): the lever arm that gives the strip integral ∫ r² dA of
//! the cell exactly, so a rigid rotation's linear damping does not depend on the cell count.
//! With C_j per unit area constant the linearised damping of the strips reduces for a pure
//! translation to that of the point element, except for the depth of the water kinematics.
//!
//! `analysis.drag_scale` multiplies every coefficient and `analysis.bottom_drag_scale` the
//! heave one (the bottom's edge separation).

use crate::frames::rotation_z;
use crate::model::DragDistribution;
use crate::structure::{Bridge, PontoonDragData, rigid};
use nalgebra::{Matrix3, Matrix6, Vector3};

/// One Morison drag element on a pontoon.
#[derive(Debug, Clone)]
pub struct DragElement {
    /// Index of its pontoon in [`Bridge::pontoons`].
    pub pontoon: usize,
    /// Node DOFs (girder frame) → motion of the element's point in pontoon axes (rows 0..3:
    /// the translation at the point).
    pub link: Matrix6<f64>,
    /// ½ρ C_j A_j of the element along X_P, Y_P, Z_P (drag scales applied) [kN·s²/m²].
    pub coeff: [f64; 3],
    /// Pontoon frame: columns X_P, Y_P, Z_P in global axes.
    pub frame: Matrix3<f64>,
    /// The element's point in global axes \[m\].
    pub point: Vector3<f64>,
}

/// A drag element in pontoon axes: offset from the water-plane centre \[m\] and its share of
/// each reference area \[m²\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullElement {
    /// Offset (x along X_P, y along Y_P, z up) from the water-plane centre \[m\].
    pub offset: Vector3<f64>,
    /// Area along X_P, Y_P, Z_P carried by this element \[m²\].
    pub area: [f64; 3],
}

/// Drag elements of every pontoon of `bridge`, pontoon by pontoon.
pub fn drag_elements(bridge: &Bridge) -> Vec<DragElement> {
    let m = bridge.model();
    let (rho, a) = (m.environment.rho, &m.analysis);
    let t = &m.pontoon_type;
    let mut out = Vec::new();
    for (i, p) in bridge.pontoons.iter().enumerate() {
        let frame = rotation_z(p.heading);
        let nd = &bridge.nodes[p.node];
        let scale = [a.drag_scale, a.drag_scale, a.drag_scale * a.bottom_drag_scale];
        for h in hull_elements(&p.drag, t.draft, t.cob_below_waterline) {
            let point = p.reference + frame * h.offset;
            let link = rigid::link(&nd.frame, &frame, &(point - nd.position));
            let coeff = std::array::from_fn(|j| 0.5 * rho * p.drag.cd[j] * h.area[j] * scale[j]);
            out.push(DragElement { pontoon: i, link, coeff, frame, point });
        }
    }
    out
}

/// The elements of one pontoon in pontoon axes for its drag data, draft \[m\] and centre of
/// buoyancy depth \[m\] (the point element's depth).
pub fn hull_elements(d: &PontoonDragData, draft: f64, cob_below_waterline: f64) -> Vec<HullElement> {
    match (d.distribution, d.plan) {
        (DragDistribution::Strips, Some([width, length])) => strips(d, width, length, draft),
        _ => vec![HullElement { offset: Vector3::new(0.0, 0.0, -cob_below_waterline), area: d.area }],
    }
}

/// Bottom cells, long-side strips and short-side strips (see the module doc).
fn strips(d: &PontoonDragData, width: f64, length: f64, draft: f64) -> Vec<HullElement> {
    let [nx, ny] = d.cells;
    let mut out = bottom_cells(width, length, nx, ny, d.area[2], -draft);
    for y in strip_points(length, ny) {
        out.push(HullElement { offset: Vector3::new(0.0, y, -0.5 * draft), area: [d.area[0] / ny as f64, 0.0, 0.0] });
    }
    for x in strip_points(width, nx) {
        out.push(HullElement { offset: Vector3::new(x, 0.0, -0.5 * draft), area: [0.0, d.area[1] / nx as f64, 0.0] });
    }
    out
}

/// n equal strips over [−L/2, L/2]: each strip's point at sign(centre)·√⟨s²⟩ over the strip.
fn strip_points(len: f64, n: usize) -> Vec<f64> {
    let h = len / n as f64;
    (0..n)
        .map(|i| {
            let (a, b) = (-0.5 * len + i as f64 * h, -0.5 * len + (i + 1) as f64 * h);
            let rms = ((b.powi(3) - a.powi(3)) / (3.0 * h)).sqrt();
            rms * (a + b).signum()
        })
        .collect()
}

/// Sub-samples per cell side for the stadium's area fraction and second moments.
const SUB: usize = 16;

/// Cells of the stadium-shaped bottom (rectangle of the width with half circles of diameter
/// `width` on the short sides), nx across the width × ny along the length, at height z; the
/// areas scaled so their sum is `area` exactly. Cells wholly outside the stadium are dropped.
fn bottom_cells(width: f64, length: f64, nx: usize, ny: usize, area: f64, z: f64) -> Vec<HullElement> {
    let (hx, hy) = (width / nx as f64, length / ny as f64);
    let (r, half_flat) = (0.5 * width, 0.5 * (length - width));
    let inside = |x: f64, y: f64| {
        let dy = (y.abs() - half_flat).max(0.0);
        x * x + dy * dy <= r * r
    };
    let mut cells = Vec::new();
    for i in 0..nx {
        for j in 0..ny {
            let (x0, y0) = (-0.5 * width + i as f64 * hx, -0.5 * length + j as f64 * hy);
            let (mut n, mut sxx, mut syy, mut sx, mut sy) = (0usize, 0.0, 0.0, 0.0, 0.0);
            for a in 0..SUB {
                for b in 0..SUB {
                    let x = x0 + (a as f64 + 0.5) * hx / SUB as f64;
                    let y = y0 + (b as f64 + 0.5) * hy / SUB as f64;
                    if inside(x, y) {
                        n += 1;
                        (sx, sy, sxx, syy) = (sx + x, sy + y, sxx + x * x, syy + y * y);
                    }
                }
            }
            if n == 0 {
                continue;
            }
            let k = n as f64;
            let x = (sxx / k).sqrt() * sign_or_zero(sx);
            let y = (syy / k).sqrt() * sign_or_zero(sy);
            cells.push((Vector3::new(x, y, z), k * hx * hy / (SUB * SUB) as f64));
        }
    }
    let total: f64 = cells.iter().map(|c| c.1).sum();
    cells.into_iter().map(|(o, a)| HullElement { offset: o, area: [0.0, 0.0, area * a / total] }).collect()
}

/// sign(v), with 0 for |v| below round-off (a cell centred on an axis has its point on it).
fn sign_or_zero(v: f64) -> f64 {
    if v.abs() < 1e-9 { 0.0 } else { v.signum() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data(cells: [usize; 2]) -> PontoonDragData {
        PontoonDragData {
            cd: [0.5, 1.0, 5.0],
            area: [116.1, 56.76, 886.1],
            distribution: DragDistribution::Strips,
            plan: Some([22.0, 45.0]),
            cells,
        }
    }

    #[test]
    fn strips_share_the_reference_areas_exactly() {
        let e = hull_elements(&data([3, 6]), 2.58, 1.29);
        for j in 0..3 {
            let s: f64 = e.iter().map(|h| h.area[j]).sum();
            assert!((s - data([3, 6]).area[j]).abs() < 1e-9 * s, "axis {j}: {s}");
        }
    }

    #[test]
    fn second_moment_of_the_bottom_is_the_stadiums() {
        // ∫ y² dA of the stadium (rectangle 22 × 23 plus a circle of radius 11 split at ±11.5).
        let (w, l) = (22.0f64, 45.0f64);
        let (r, a) = (0.5 * w, 0.5 * (l - w));
        let rect = w * (2.0 * a).powi(3) / 12.0;
        let circle = std::f64::consts::PI * r.powi(4) / 4.0
            + std::f64::consts::PI * r * r * a * a
            + 2.0 * 2.0 * a * (4.0 * r / (3.0 * std::f64::consts::PI)) * std::f64::consts::PI * r * r / 2.0;
        let area = w * 2.0 * a + std::f64::consts::PI * r * r;
        for cells in [[2, 4], [3, 6], [8, 16]] {
            let e = hull_elements(&data(cells), 2.58, 1.29);
            let iyy: f64 = e.iter().map(|h| h.area[2] * h.offset.y * h.offset.y).sum::<f64>() * area / 886.1;
            assert!((iyy - (rect + circle)).abs() < 0.01 * (rect + circle), "{cells:?}: {iyy} vs {}", rect + circle);
        }
    }

    #[test]
    fn point_distribution_is_one_element_at_the_centre_of_buoyancy() {
        let mut d = data([3, 6]);
        d.distribution = DragDistribution::Point;
        let e = hull_elements(&d, 2.58, 1.29);
        assert_eq!(e.len(), 1);
        assert_eq!(e[0].offset, Vector3::new(0.0, 0.0, -1.29));
        assert_eq!(e[0].area, d.area);
    }
}
