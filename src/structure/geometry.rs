//! Girder geometry: a horizontal circular arc, its girder frames and the node layout.
//!
//! Global earth-fixed axes: origin at the middle of the bridge on the mean water level, X along
//! the chord from End 1 to End 2, Z up. The girder frame at arc position `s` has X_G tangent to
//! the arc (towards End 2), Z_G = Z and Y_G = Z_G × X_G.

use crate::frames::rotation_z;
use crate::model::{BridgeModel, CurvatureSide};
use nalgebra::{Matrix3, Vector3};

/// The girder's centre line.
#[derive(Debug, Clone, Copy)]
pub struct Arc {
    /// Horizontal radius \[m\].
    pub radius: f64,
    /// Half the arc length \[m\].
    pub half_length: f64,
    /// Height of the centre line above the mean water level \[m\].
    pub z: f64,
    /// +1 when the centre of curvature is on the negative-Y side, −1 otherwise.
    side: f64,
}

impl Arc {
    /// Arc of the model's girder (radius, half length, height and side of the curvature centre).
    pub fn from_model(m: &BridgeModel) -> Arc {
        let side = match m.girder.curvature_centre {
            CurvatureSide::NegativeY => 1.0,
            CurvatureSide::PositiveY => -1.0,
        };
        Arc { radius: m.girder.radius, half_length: m.half_length(), z: m.girder.z, side }
    }

    /// Point on the centre line at arc position `s` \[m\], global axes.
    pub fn point(&self, s: f64) -> Vector3<f64> {
        let phi = s / self.radius;
        Vector3::new(self.radius * phi.sin(), -self.side * self.radius * (1.0 - phi.cos()), self.z)
    }

    /// Direction of the tangent (X_G) at `s`, as an angle counter-clockwise from global X \[rad\].
    pub fn tangent_angle(&self, s: f64) -> f64 {
        -self.side * s / self.radius
    }

    /// Girder frame at `s`: columns X_G, Y_G, Z_G in global axes.
    pub fn frame(&self, s: f64) -> Matrix3<f64> {
        rotation_z(self.tangent_angle(s))
    }
}

/// Arc positions of the nodes: every forced position (merged when closer than `merge_tol`) plus
/// enough evenly spaced nodes between them that no element exceeds `target` \[m\].
pub fn node_positions(half_length: f64, forced: &[f64], target: f64, merge_tol: f64) -> Vec<f64> {
    let mut pts: Vec<f64> = forced.iter().copied().filter(|s| s.abs() <= half_length).collect();
    pts.push(-half_length);
    pts.push(half_length);
    pts.sort_by(f64::total_cmp);
    let mut key: Vec<f64> = Vec::with_capacity(pts.len());
    for p in pts {
        match key.last() {
            Some(&q) if p - q < merge_tol => {}
            _ => key.push(p),
        }
    }
    // The end points are exact; a forced point merged into an end keeps the end.
    let n_key = key.len();
    key[n_key - 1] = half_length;
    let mut nodes = Vec::new();
    for w in key.windows(2) {
        let n = ((w[1] - w[0]) / target).ceil().max(1.0) as usize;
        for k in 0..n {
            nodes.push(w[0] + (w[1] - w[0]) * k as f64 / n as f64);
        }
    }
    nodes.push(half_length);
    nodes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_geometry_is_consistent() {
        let arc = Arc { radius: 1300.0, half_length: 422.4, z: 8.8, side: 1.0 };
        let p = arc.point(0.0);
        assert!(p.x.abs() < 1e-12 && p.y.abs() < 1e-12);
        // Chord of the whole arc: 2 R sin(L / 2R) = 830 m as the paper states.
        let chord = arc.point(422.4).x - arc.point(-422.4).x;
        assert!((chord - 830.0).abs() < 1.0, "chord {chord}");
        // The tangent is the derivative of the point.
        let h = 1e-4;
        let d = (arc.point(100.0 + h) - arc.point(100.0 - h)) / (2.0 * h);
        let t = arc.frame(100.0).column(0).into_owned();
        assert!((d - t).norm() < 1e-8);
        let f = arc.frame(-300.0);
        assert!((f.transpose() * f - Matrix3::identity()).norm() < 1e-14);
        assert!((f.determinant() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn nodes_include_forced_points_and_respect_target_length() {
        let nodes = node_positions(100.0, &[-33.3, 0.0, 0.0, 12.0, 99.9999999], 10.0, 1e-3);
        for f in [-100.0, -33.3, 0.0, 12.0, 100.0] {
            assert!(nodes.iter().any(|&s| (s - f).abs() < 1e-12), "missing {f}");
        }
        assert!(nodes.windows(2).all(|w| w[1] - w[0] <= 10.0 + 1e-12 && w[1] > w[0]));
    }
}
