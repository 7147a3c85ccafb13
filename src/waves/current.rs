//! Waves on a uniform current, seen by a FIXED structure, and linear wave particle velocities.
//!
//! # What is modelled
//! * The earth-fixed angular frequency ω is the one the wave maker generates, the fixed wave gauges
//!   measure (Table 4's Tp) and the fixed bridge feels: for a fixed structure the encounter frequency
//!   equals ω and the wave spectrum S(ω) is used unchanged.
//! * The wave number follows from the Doppler-shifted dispersion relation
//!   (ω − k U cos(θ − θc))² = g k tanh(k h) ([`wave_number_in_current`]); the intrinsic frequency
//!   σ = ω − k U cos(θ − θc) is the frequency seen by an observer drifting with the current.
//!   A following current lengthens the waves (smaller k), an opposing one shortens them.
//! * The changed k changes the phase of the incident wave between pontoons (paper Eq. 3 with the
//!   current k) and the orbital velocities: [`particle_velocity`] takes σ and k, so the orbital
//!   amplitude is σ·a·(depth function); the mean current itself adds U to the water velocity.
//!
//! # What is not modelled
//! * Radiation (added mass, potential damping) and the first-order excitation transfer functions
//!   are those computed without current. The forward-speed diffraction solution that Wadam used for
//!   the paper's tests 533/534 is not reproduced. By default
//!   (`analysis.current_excitation_at_intrinsic`) the no-current excitation transfer function is
//!   evaluated at the intrinsic frequency σ (the frequency whose still-water wave number equals the
//!   current wave number k), keeping ω as the time frequency, the zero-speed seakeeping practice:
//!   the incident wave's pressure depends on k alone, so the Froude–Krylov force is exact, and the
//!   diffraction sees the right wave length along the pontoon; the forward-speed terms of the body
//!   boundary condition are left out. With the option off the excitation is taken at ω.
//! * No wave–current refraction, no change of the spectrum by wave action conservation (Tp, Hs are
//!   measured in the current), no second-order (drift) effects.
//!
//! The paper's small-current criterion (§3.4) uses the encounter frequency
//! ω_e = ω0 + ω0² U cos β / g ([`encounter_frequency`]); in deep water it is exact when ω0 is the
//! intrinsic frequency σ and ω_e the earth-fixed ω.

use crate::C64;
use crate::error::{Error, Result};
use crate::waves::{Depth, wave_number};

/// A uniform current: speed [m/s] and the direction it flows TOWARDS \[deg\], counter-clockwise
/// from global +X (same convention as the wave direction).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Current {
    /// Current speed U ≥ 0 [m/s].
    pub speed_m_s: f64,
    /// Direction the current flows towards \[deg\].
    pub direction_deg: f64,
}

impl Current {
    /// Current velocity component along the wave propagation direction θ \[rad\]: U cos(θ − θc) [m/s].
    pub fn along(&self, theta: f64) -> f64 {
        self.speed_m_s * (theta - self.direction_deg.to_radians()).cos()
    }

    /// Horizontal current velocity (x, y) [m/s] in global axes.
    pub fn velocity(&self) -> [f64; 2] {
        let t = self.direction_deg.to_radians();
        [self.speed_m_s * t.cos(), self.speed_m_s * t.sin()]
    }
}

/// Wave number k [rad/m] of a wave of earth-fixed frequency ω [rad/s] propagating in direction θ on
/// a current whose component along θ is `u_along` = U cos(θ − θc) [m/s]: the root of
/// (ω − k u_along)² = g k tanh(k h) with intrinsic frequency σ = ω − k u_along > 0.
///
/// The root is found by Newton's method safeguarded by bisection on f(k) = √(g k tanh kh) + k u − ω,
/// bracketed between 0 and the still-water k0 for a following current (unique root), and between k0
/// and the maximum of f for an opposing current (the smaller of the two roots, the one connected to
/// U = 0). If the maximum of f is negative the current blocks the wave (deep water: |u| ≥ g/(4ω);
/// finite depth: also whenever |u| ≥ √(g h)) and an [`Error::Numerical`] naming ω and u is returned.
pub fn wave_number_in_current(omega: f64, u_along: f64, depth: Depth, g: f64) -> Result<f64> {
    if !u_along.is_finite() {
        return Err(Error::Numerical(format!("wave_number_in_current: current {u_along} is not finite")));
    }
    let k0 = wave_number(omega, depth, g)?;
    if u_along == 0.0 || omega == 0.0 {
        return Ok(k0);
    }
    let f = |k: f64| intrinsic_from_k(k, depth, g) + k * u_along - omega;
    let (lo, hi) = if u_along > 0.0 {
        (0.0, k0)
    } else {
        let k_peak = group_velocity_root(-u_along, depth, g).ok_or_else(|| blocking(omega, u_along))?;
        if f(k_peak) < 0.0 {
            return Err(blocking(omega, u_along));
        }
        (k0, k_peak)
    };
    let df = |k: f64| group_velocity(k, depth, g) + u_along;
    safeguarded_newton(f, df, lo, hi).ok_or_else(|| {
        Error::Numerical(format!("wave_number_in_current: no convergence for omega {omega}, current {u_along}"))
    })
}

/// Intrinsic frequency σ = ω − k·u_along [rad/s] (frequency relative to the moving water).
pub fn intrinsic_frequency(omega: f64, k: f64, u_along: f64) -> f64 {
    omega - k * u_along
}

/// Paper §3.4 encounter frequency ω_e = ω0 + ω0² U cos β / g [rad/s], β = angle between current
/// and wave propagation direction \[rad\] (β = 0: following current). For a fixed structure ω0 is
/// the intrinsic frequency σ and ω_e the earth-fixed ω; in deep water the formula is then exact
/// (k = σ²/g). Used for reporting the paper's small-current criterion U ω_e / g ≤ 1/4.
pub fn encounter_frequency(omega0: f64, speed: f64, beta: f64, g: f64) -> f64 {
    omega0 + omega0 * omega0 * speed * beta.cos() / g
}

/// Complex water particle velocity amplitudes [u_x, u_y, u_z] [m/s] per metre of wave amplitude at
/// the point (x, y, z) \[m\] (z ≤ 0 upwards from the mean water level, z ≥ −h), for the incident wave
/// η = Re{exp(i(ωt − k x cosθ − k y sinθ))} of wave number k [rad/m] in direction θ \[rad\].
/// `sigma` is the intrinsic frequency [rad/s] (= ω without current; see [`intrinsic_frequency`]).
///
/// Linear theory: u_h = σ · cosh(k(z+h))/sinh(kh) · η̂ · (cosθ, sinθ), u_z = i σ · sinh(k(z+h))/sinh(kh) · η̂,
/// with η̂ = exp(−i k (x cosθ + y sinθ)); deep water: both depth functions are e^{kz}. The mean
/// current is not included. For z > 0 the expressions are continued analytically (no stretching).
pub fn particle_velocity(sigma: f64, k: f64, theta: f64, x: f64, y: f64, z: f64, depth: Depth) -> [C64; 3] {
    let (horizontal, vertical) = depth_functions(k, z, depth);
    let eta = C64::from_polar(1.0, -k * (x * theta.cos() + y * theta.sin()));
    let uh = eta * (sigma * horizontal);
    [uh * theta.cos(), uh * theta.sin(), C64::i() * eta * (sigma * vertical)]
}

/// (cosh(k(z+h))/sinh(kh), sinh(k(z+h))/sinh(kh)) written with decaying exponentials only
/// (k = 0 in finite depth, i.e. ω = 0, gives 0: there is no wave).
fn depth_functions(k: f64, z: f64, depth: Depth) -> (f64, f64) {
    let decay = (k * z).exp();
    match depth {
        Depth::Deep => (decay, decay),
        Depth::Finite(_) if k <= 0.0 => (0.0, 0.0),
        Depth::Finite(h) => {
            let bottom = (-2.0 * k * (z + h)).exp();
            let scale = decay / (1.0 - (-2.0 * k * h).exp());
            (scale * (1.0 + bottom), scale * (1.0 - bottom))
        }
    }
}

/// √(g k tanh(kh)) [rad/s].
fn intrinsic_from_k(k: f64, depth: Depth, g: f64) -> f64 {
    match depth {
        Depth::Deep => (g * k).sqrt(),
        Depth::Finite(h) => (g * k * (k * h).tanh()).sqrt(),
    }
}

/// Intrinsic group velocity dσ/dk [m/s] (√(g h) at k = 0 in finite depth).
fn group_velocity(k: f64, depth: Depth, g: f64) -> f64 {
    match depth {
        Depth::Deep => 0.5 * (g / k).sqrt(),
        Depth::Finite(h) if k * h < 1e-8 => (g * h).sqrt(),
        Depth::Finite(h) => {
            let kh = k * h;
            let c = (g * kh.tanh() / k).sqrt();
            0.5 * c * (1.0 + 2.0 * kh / (2.0 * kh).sinh().max(f64::MIN_POSITIVE))
        }
    }
}

/// Wave number where the intrinsic group velocity equals `speed` > 0 (the maximum of f for an
/// opposing current); `None` if the group velocity never reaches it (finite depth, speed ≥ √(gh)).
fn group_velocity_root(speed: f64, depth: Depth, g: f64) -> Option<f64> {
    match depth {
        Depth::Deep => Some(g / (4.0 * speed * speed)),
        Depth::Finite(h) => {
            if speed >= (g * h).sqrt() {
                return None;
            }
            // Group velocity decreases monotonically from √(gh); bracket then bisect.
            let mut hi = g / (4.0 * speed * speed);
            while group_velocity(hi, depth, g) > speed {
                hi *= 2.0;
            }
            let mut lo = 0.0;
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if group_velocity(mid, depth, g) > speed {
                    lo = mid
                } else {
                    hi = mid
                }
                if hi - lo <= 1e-15 * hi {
                    break;
                }
            }
            Some(0.5 * (lo + hi))
        }
    }
}

/// Newton iteration kept inside [lo, hi] with f(lo) ≤ 0 ≤ f(hi), f increasing: falls back to
/// bisection whenever a Newton step leaves the bracket.
fn safeguarded_newton(f: impl Fn(f64) -> f64, df: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> Option<f64> {
    let mut k = 0.5 * (lo + hi);
    for _ in 0..200 {
        let value = f(k);
        if value == 0.0 {
            return Some(k);
        }
        if value < 0.0 {
            lo = k
        } else {
            hi = k
        }
        let slope = df(k);
        let newton = k - value / slope;
        let next = if slope > 0.0 && newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        if (next - k).abs() <= 1e-14 * next.abs() || hi - lo <= 1e-15 * hi {
            return Some(next);
        }
        k = next;
    }
    None
}

fn blocking(omega: f64, u_along: f64) -> Error {
    Error::Numerical(format!(
        "wave blocking: omega {omega} rad/s cannot propagate against a current component of {u_along} m/s"
    ))
}
