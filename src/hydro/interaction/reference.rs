//! The direct 8-body BEM reference at spot frequencies (`inputs/hydro/interaction/direct_spot.json`,
//! written by `make_interaction_data.py direct`) and the term-by-term comparison of a coupled
//! model with it.
//!
//! The reference is in Capytaine's convention (e^{−iωt}), SI units, GLOBAL axes per pontoon
//! (translations along global X, Y, Z, rotations about global axes through the pontoon's water-plane
//! centre), modes 6(p−1)+d, excitation phase at the global origin.

use super::farfield::FarField;
use super::system::{ArrayBody, ArraySolution};
use crate::C64;
use crate::error::{Error, Result};
use crate::frames::body_rotation;
use nalgebra::{DMatrix, DVector};
use serde::Deserialize;
use std::path::Path;

#[derive(Deserialize)]
struct RawPosition {
    x: f64,
    y: f64,
    /// Heading [deg].
    h: f64,
}

#[derive(Deserialize)]
struct RawSpot {
    omega: f64,
    #[serde(rename = "A")]
    a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    b: Vec<Vec<f64>>,
    #[serde(rename = "X")]
    x: Vec<Vec<[f64; 2]>>,
}

#[derive(Deserialize)]
struct RawReference {
    positions: Vec<RawPosition>,
    headings_deg: Vec<f64>,
    frequencies: Vec<RawSpot>,
}

/// One spot frequency of the reference (or of a model evaluated in the same form).
#[derive(Debug, Clone)]
pub struct Spot {
    /// Angular frequency ω \[rad/s\] of this spot.
    pub omega: f64,
    /// Array added mass, 6n×6n over the bodies in order \[kg, kg·m, kg·m²\].
    pub added_mass: DMatrix<f64>,
    /// Array radiation damping, 6n×6n over the bodies in order \[N·s/m, N·s, N·m·s\].
    pub damping: DMatrix<f64>,
    /// Excitation per heading (columns in the order of [`DirectReference::headings`]).
    pub excitation: DMatrix<C64>,
}

/// The direct reference.
#[derive(Debug, Clone)]
pub struct DirectReference {
    /// The bodies of the array, in the order of the 6-DOF blocks of each [`Spot`].
    pub bodies: Vec<ArrayBody>,
    /// Wave directions θ \[rad\] of the excitation columns.
    pub headings: Vec<f64>,
    /// The spot frequencies at which the reference is given.
    pub spots: Vec<Spot>,
}

impl DirectReference {
    /// Reads a direct (fully coupled) reference from a JSON file at `path`.
    pub fn read(path: &Path) -> Result<DirectReference> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let raw: RawReference = serde_json::from_str(&text).map_err(|e| Error::Parse {
            file: file.clone(),
            line: e.line(),
            message: e.to_string(),
        })?;
        let bodies: Vec<ArrayBody> =
            raw.positions.iter().map(|p| ArrayBody { x: p.x, y: p.y, heading: p.h.to_radians() }).collect();
        let n = 6 * bodies.len();
        let mat = |v: &[Vec<f64>], f: &str| -> Result<DMatrix<f64>> {
            if v.len() != n || v.iter().any(|r| r.len() != n) {
                return Err(Error::input(&file, f, format!("expected a {n} × {n} matrix")));
            }
            Ok(DMatrix::from_fn(n, n, |i, j| v[i][j]))
        };
        let spots = raw
            .frequencies
            .iter()
            .map(|s| {
                if s.x.len() != raw.headings_deg.len() || s.x.iter().any(|r| r.len() != n) {
                    return Err(Error::input(&file, "X", "one row of 6P values per heading expected"));
                }
                Ok(Spot {
                    omega: s.omega,
                    added_mass: mat(&s.a, "A")?,
                    damping: mat(&s.b, "B")?,
                    excitation: DMatrix::from_fn(n, s.x.len(), |i, h| C64::new(s.x[h][i][0], s.x[h][i][1])),
                })
            })
            .collect::<Result<_>>()?;
        Ok(DirectReference { bodies, headings: raw.headings_deg.iter().map(|d| d.to_radians()).collect(), spots })
    }
}

/// The scattering model in the reference's form (isolated body of the far field's own mesh
/// plus the interaction; global axes; SI; e^{−iωt}) at ω.
pub fn model_spot(ff: &FarField, bodies: &[ArrayBody], headings: &[f64], omega: f64) -> Result<Spot> {
    let frame = ff.at(omega).ok_or_else(|| Error::Numerical(format!("ω = {omega} outside the far field")))?;
    let sol = ArraySolution::new(frame, ff.g, bodies)?;
    let (da, db) = sol.radiation();
    let p = bodies.len();
    let mut a = da;
    let mut b = db;
    for i in 0..p {
        let mut blk = a.fixed_view_mut::<6, 6>(6 * i, 6 * i);
        blk += sol.frame().added_mass;
        let mut blk = b.fixed_view_mut::<6, 6>(6 * i, 6 * i);
        blk += sol.frame().damping;
    }
    let t = global_rotation(bodies);
    let mut x = DMatrix::zeros(6 * p, headings.len());
    for (c, &th) in headings.iter().enumerate() {
        let (iso, int) = sol.excitation(th);
        let tot: DVector<C64> = iso + int;
        x.set_column(c, &(t.map(C64::from) * tot));
    }
    Ok(Spot { omega, added_mass: &t * a * t.transpose(), damping: &t * b * t.transpose(), excitation: x })
}

/// blockdiag(T_p), T_p = diag(R(ψ_p), R(ψ_p)): local pontoon modes → global-axes modes.
pub fn global_rotation(bodies: &[ArrayBody]) -> DMatrix<f64> {
    let p = bodies.len();
    let mut t = DMatrix::zeros(6 * p, 6 * p);
    for (i, b) in bodies.iter().enumerate() {
        t.view_mut((6 * i, 6 * i), (6, 6)).copy_from(&body_rotation(b.heading));
    }
    t
}

/// Errors of a model against the reference at one frequency (fractions).
#[derive(Debug, Clone, Copy, Default)]
pub struct SpotErrors {
    /// Angular frequency ω \[rad/s\] of the compared spot.
    pub omega: f64,
    /// max over pairs i ≠ j of |A33_ij − ref| / √(ref A33_ii · ref A33_jj); the same for B.
    pub heave_cross_a: f64,
    /// As `heave_cross_a`, for the damping B33.
    pub heave_cross_b: f64,
    /// max over i of |A33_ii − ref| / ref A33_ii; the same for B.
    pub heave_diag_a: f64,
    /// As `heave_diag_a`, for the damping B33.
    pub heave_diag_b: f64,
    /// Per heading: max over DOFs of |X − ref| / max over the DOFs of the same kind (forces,
    /// moments) of |ref|.
    pub excitation: [f64; 2],
    /// Where the worst heave cross term of A is (pontoons, 1-based).
    pub worst_pair_a: (usize, usize),
}

/// Compares a model spot with the reference spot.
pub fn errors(model: &Spot, reference: &Spot) -> SpotErrors {
    let n = reference.added_mass.nrows();
    let p = n / 6;
    let h = |i: usize| 6 * i + 2;
    let mut e = SpotErrors { omega: reference.omega, ..Default::default() };
    for i in 0..p {
        for j in 0..p {
            let (ra, rb) = (&reference.added_mass, &reference.damping);
            let da = (model.added_mass[(h(i), h(j))] - ra[(h(i), h(j))]).abs();
            let db = (model.damping[(h(i), h(j))] - rb[(h(i), h(j))]).abs();
            if i == j {
                e.heave_diag_a = e.heave_diag_a.max(da / ra[(h(i), h(i))].abs());
                e.heave_diag_b = e.heave_diag_b.max(db / rb[(h(i), h(i))].abs());
            } else {
                let sa = da / (ra[(h(i), h(i))] * ra[(h(j), h(j))]).sqrt();
                if sa > e.heave_cross_a {
                    e.heave_cross_a = sa;
                    e.worst_pair_a = (i + 1, j + 1);
                }
                e.heave_cross_b = e.heave_cross_b.max(db / (rb[(h(i), h(i))] * rb[(h(j), h(j))]).sqrt());
            }
        }
    }
    for (c, slot) in e.excitation.iter_mut().enumerate().take(reference.excitation.ncols()) {
        let mut worst: f64 = 0.0;
        for kind in [0usize, 3] {
            let rows: Vec<usize> = (0..n).filter(|r| (r % 6) / 3 == kind / 3).collect();
            let scale = rows.iter().map(|&r| reference.excitation[(r, c)].norm()).fold(0.0, f64::max);
            for &r in &rows {
                worst = worst.max((model.excitation[(r, c)] - reference.excitation[(r, c)]).norm() / scale);
            }
        }
        *slot = worst;
    }
    e
}
