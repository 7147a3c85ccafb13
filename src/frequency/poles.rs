//! Damped poles of the frequency-dependent system in a reduced (Ritz) basis: the eigenvalue λ of
//! the quadratic problem (λ²M(ω) + λC(ω) + K) q = 0 that belongs to a given mode, with the added
//! mass and damping taken at the pole's own damped frequency ω = Im λ (tabulated coefficients
//! cannot be evaluated at a complex frequency), iterated to a fixed point. The damped period is
//! 2π/Im λ and the damping ratio −Re λ/|λ|.
//!
//! Two searches, each solved for its fixed point (see `fixed_point` below):
//! - **local** (used first): at each frequency, Rayleigh-quotient iteration on the quadratic
//!   problem from the undamped mode, (iω, t) ([`crate::numeric::eigen::nearest_quadratic`]): one
//!   complex LU of the reduced size per step;
//! - **global** (the fallback): at each frequency every pole of the first-order state matrix
//!   (real Schur form), and the one whose displacement part best matches the mode.
//!
//! The local pole is accepted when its vector matches the mode (normalised |qᵀt|² ≥
//! [`MIN_MATCH`], t the mode's M-projection). On the single-pontoon database both searches give
//! the same poles (to 5e-9 in the damped period). With the coupled (interaction) database the
//! added mass and damping change fast with frequency, and the plain iteration ω ← Im λ(ω)
//! oscillates without settling (measured, December 2026: Z1 hopping between 4.8 and 6.1 s for
//! 50 steps); the bisection then finds the fixed point. Until December 2026 the 50th iterate was
//! reported as the pole.

use crate::C64;
use crate::error::{Error, Result};
use crate::numeric::eigen;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// Poles whose modulus |λ| lies outside [ω/POLE_BAND, ω·POLE_BAND] of a mode's undamped ω are
/// not candidates for its damped pole in the global search. |λ| is the undamped frequency of a
/// pole for any damping ratio (single degree of freedom); the factor 3 leaves room for the added
/// mass changing with frequency, and the bound only saves computing eigenvectors of far poles.
const POLE_BAND: f64 = 3.0;

/// Smallest normalised match |qᵀt|² / (‖q‖²‖t‖²) at which the local pole is accepted.
pub const MIN_MATCH: f64 = 0.5;

/// Largest number of fixed-point steps on the pole's frequency.
const MAX_STEPS: usize = 50;

/// Reduced mass and damping (M, C) at a frequency ω \[rad/s\].
pub type Coefficients<'a> = dyn Fn(f64) -> Result<(DMatrix<f64>, DMatrix<f64>)> + 'a;

/// (damped period \[s\], damping ratio) of the pole of the mode with undamped frequency `omega`
/// \[rad/s\] and reduced M-projection `target`, for the reduced stiffness `k` and the reduced
/// mass and damping `coefficients(ω)`. An error when neither search finds a fixed point.
pub fn damped_pole(
    omega: f64,
    target: &DVector<f64>,
    k: &DMatrix<f64>,
    coefficients: &Coefficients,
) -> Result<(f64, f64)> {
    let local = local(omega, target, k, coefficients)?;
    let pole = match local {
        Some(l) => l,
        None => global(omega, target, k, coefficients)?.ok_or_else(|| {
            Error::Numerical(format!(
                "the damped pole of the mode at T = {:.3} s has no fixed point ω = Im λ(ω)",
                2.0 * PI / omega
            ))
        })?,
    };
    Ok((2.0 * PI / pole.im, -pole.re / pole.norm()))
}

/// The local search: the pole reached by Rayleigh-quotient iteration from (iω, `target`) at each
/// frequency ω, at its fixed point; `None` when there is none or its vector does not match the
/// mode.
fn local(omega: f64, target: &DVector<f64>, k: &DMatrix<f64>, coefficients: &Coefficients) -> Result<Option<C64>> {
    let start: DVector<C64> = target.map(|x| C64::new(x, 0.0));
    let mut q = start.clone();
    let mut pole = |w: f64| -> Result<C64> {
        let (m, c) = coefficients(w)?;
        let (l, v) = eigen::nearest_quadratic(&m, &c, k, C64::new(0.0, w), &start)?;
        q = v;
        Ok(l)
    };
    let found = match fixed_point(omega, &mut pole) {
        Ok(found) => found,
        Err(Error::Numerical(_)) => return Ok(None),
        Err(e) => return Err(e),
    };
    let fit = projection(&q, target).norm_sqr() / (q.norm_squared() * target.norm_squared()).max(f64::MIN_POSITIVE);
    Ok(found.filter(|_| fit >= MIN_MATCH))
}

/// The global search: at each frequency the pole of the state matrix that best matches the mode,
/// at its fixed point.
fn global(omega: f64, target: &DVector<f64>, k: &DMatrix<f64>, coefficients: &Coefficients) -> Result<Option<C64>> {
    let n = k.nrows();
    let mut pole = |w: f64| -> Result<C64> {
        let (m, c) = coefficients(w)?;
        let minv = m.clone().try_inverse().ok_or_else(|| Error::Numerical("singular reduced mass".into()))?;
        let mut s = DMatrix::<f64>::zeros(2 * n, 2 * n);
        s.view_mut((0, n), (n, n)).copy_from(&DMatrix::identity(n, n));
        s.view_mut((n, 0), (n, n)).copy_from(&(-&minv * k));
        s.view_mut((n, n), (n, n)).copy_from(&(-&minv * &c));
        best_matching_pole(&s, &m, &c, k, omega, target)
    };
    fixed_point(omega, &mut pole)
}

/// The pole at a fixed point ω = Im λ(ω) of a pole map `pole`, started at `omega`: the plain
/// iteration for five steps, then under-relaxed by ½ (at most [`MAX_STEPS`] in all), until ω
/// changes by less than 1e-7 relative; if that does not settle (coefficients that change fast
/// with frequency make the plain map oscillate) or leaves the hydrodynamic database's frequency
/// range, bisection ([`bisect`]). `None` when the pole leaves the upper half plane or no fixed
/// point is found.
fn fixed_point(omega: f64, pole: &mut dyn FnMut(f64) -> Result<C64>) -> Result<Option<C64>> {
    let mut w = omega;
    for step in 1..=MAX_STEPS {
        let l = match pole(w) {
            Err(Error::OutOfRange { .. }) => break,
            r => r?,
        };
        if l.im <= 0.0 {
            return Ok(None);
        }
        if (l.im - w).abs() < 1e-7 * w {
            return Ok(Some(l));
        }
        w += if step <= 5 { l.im - w } else { 0.5 * (l.im - w) };
    }
    bisect(omega, pole)
}

/// Bisection of g(ω) = Im λ(ω) − ω on a bracket found by widening [ω/1.02ᵏ, ω·1.02ᵏ] around
/// `omega` (k ≤ 30 on each side, a side stopping where the database's frequency range ends),
/// to 1e-7 relative. A sign change of g at a jump of the map (the pole followed
/// changes) is not a fixed point: `None` then (|g| must end below 1e-5 ω), and when no bracket is
/// found within the database's frequency range.
fn bisect(omega: f64, pole: &mut dyn FnMut(f64) -> Result<C64>) -> Result<Option<C64>> {
    let mut g = |w: f64| -> Result<Option<(f64, C64)>> {
        match pole(w) {
            Ok(l) => Ok(Some((l.im - w, l))),
            Err(Error::OutOfRange { .. }) => Ok(None),
            Err(e) => Err(e),
        }
    };
    let Some((g0, _)) = g(omega)? else { return Ok(None) };
    let (mut lo, mut hi, mut g_lo, mut g_hi) = (omega, omega, g0, g0);
    // Each side widens until it leaves the database's range (then only the other one does).
    let (mut lo_open, mut hi_open) = (true, true);
    for _ in 0..30 {
        if lo_open && g_lo * g_hi > 0.0 {
            match g(lo / 1.02)? {
                Some((a, _)) => (lo, g_lo) = (lo / 1.02, a),
                None => lo_open = false,
            }
        }
        if hi_open && g_lo * g_hi > 0.0 {
            match g(hi * 1.02)? {
                Some((b, _)) => (hi, g_hi) = (hi * 1.02, b),
                None => hi_open = false,
            }
        }
        if g_lo * g_hi <= 0.0 || !(lo_open || hi_open) {
            break;
        }
    }
    if g_lo * g_hi > 0.0 {
        return Ok(None);
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        let Some((gm, l)) = g(mid)? else { return Ok(None) };
        if hi - lo <= 1e-7 * mid {
            return Ok((gm.abs() <= 1e-5 * mid && l.im > 0.0).then_some(l));
        }
        if gm * g_lo > 0.0 {
            lo = mid;
            g_lo = gm;
        } else {
            hi = mid;
        }
    }
    Ok(None)
}

/// The oscillatory pole of the state matrix `s` (near `omega`, see [`POLE_BAND`]) whose
/// displacement vector, the null vector of λ²M + λC + K, best matches `target`.
fn best_matching_pole(
    s: &DMatrix<f64>,
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
    omega: f64,
    target: &DVector<f64>,
) -> Result<C64> {
    let mut best = None;
    let mut best_score = -1.0;
    for l in eigen::oscillatory_eigenvalues(s)? {
        if l.norm() > POLE_BAND * omega || l.norm() < omega / POLE_BAND {
            continue;
        }
        let pencil = m.map(|x| l * l * x) + c.map(|x| l * x) + k.map(|x| C64::new(x, 0.0));
        let q = eigen::null_vector(&pencil, l.norm_sqr() * m.norm() + l.norm() * c.norm() + k.norm())?;
        let score = projection(&q, target).norm_sqr();
        if score > best_score {
            best_score = score;
            best = Some(l);
        }
    }
    best.ok_or_else(|| Error::Numerical("no oscillatory pole found".into()))
}

/// The projection qᵀt of a pole's displacement vector `q` on the mode's M-projection `t` (the
/// unconjugated product: the match of the two searches).
fn projection(q: &DVector<C64>, t: &DVector<f64>) -> C64 {
    q.iter().zip(t.iter()).map(|(a, b)| a * b).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One degree of freedom, k = 1, light damping, and an added mass that changes fast with
    /// frequency, m(ω) = 1 + ½ tanh(16 (ω − 1)): the map ω ← Im λ(ω) has slope about −4 at its
    /// fixed point ω = 1, so the plain and the half-relaxed iterations oscillate and the
    /// bisection has to find it.
    #[test]
    fn a_fast_changing_added_mass_still_gives_the_fixed_point() {
        let mass = |w: f64| 1.0 + 0.5 * (16.0 * (w - 1.0)).tanh();
        let c = 0.02;
        let coefficients = |w: f64| -> Result<(DMatrix<f64>, DMatrix<f64>)> {
            Ok((DMatrix::from_element(1, 1, mass(w)), DMatrix::from_element(1, 1, c)))
        };
        let k = DMatrix::from_element(1, 1, 1.0);
        let target = DVector::from_element(1, 1.0);
        let (period, zeta) = damped_pole(1.05, &target, &k, &coefficients).unwrap();
        let w = 2.0 * PI / period;
        // The exact pole of m λ² + c λ + k = 0 at the found frequency has Im λ = ω.
        let m = mass(w);
        let im = (k[(0, 0)] / m - (c / (2.0 * m)).powi(2)).sqrt();
        assert!((im - w).abs() < 1e-6 * w, "Im λ {im} vs ω {w}");
        assert!((zeta - c / (2.0 * (k[(0, 0)] * m).sqrt())).abs() < 1e-6);
        // The plain iteration does not settle here: three steps from 1.05 swing ever wider.
        let f = |w: f64| (1.0 / mass(w) - (c / (2.0 * mass(w))).powi(2)).sqrt();
        let (w1, w2, w3) = (f(1.05), f(f(1.05)), f(f(f(1.05))));
        assert!((w3 - w2).abs() > (w2 - w1).abs());
    }

    /// The same system with the hydrodynamic database ending at 1.08 rad/s: the oscillating
    /// iteration leaves the range, and the bracket grows on the side that stays inside it.
    #[test]
    fn the_fixed_point_is_found_when_the_iteration_leaves_the_database() {
        let mass = |w: f64| 1.0 + 0.5 * (16.0 * (w - 1.0)).tanh();
        let coefficients = |w: f64| -> Result<(DMatrix<f64>, DMatrix<f64>)> {
            if w > 1.08 {
                return Err(Error::OutOfRange { file: "test database".into(), message: format!("ω = {w} > 1.08") });
            }
            Ok((DMatrix::from_element(1, 1, mass(w)), DMatrix::from_element(1, 1, 0.02)))
        };
        let k = DMatrix::from_element(1, 1, 1.0);
        let (period, _) = damped_pole(1.05, &DVector::from_element(1, 1.0), &k, &coefficients).unwrap();
        let w = 2.0 * PI / period;
        let im = (1.0 / mass(w) - (0.02 / (2.0 * mass(w))).powi(2)).sqrt();
        assert!((im - w).abs() < 1e-6 * w, "Im λ {im} vs ω {w}");
    }
}
