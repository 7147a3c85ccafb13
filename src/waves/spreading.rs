//! Directional spreading of short-crested seas, paper Eq. 4:
//! D(θ) = Γ(s/2 + 1) / (√π Γ(s/2 + 1/2)) · cos^s(θ − θ0) for |θ − θ0| ≤ π/2, zero otherwise,
//! so that ∫ D dθ = 1. Angles in radians; D in 1/rad.

use std::f64::consts::PI;

use crate::error::{Error, Result};

/// One discrete wave direction θ \[rad\] (propagation, counter-clockwise from +X) and its share of
/// the wave energy (the weights of a direction set sum to 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionWeight {
    /// Propagation direction \[rad\].
    pub theta: f64,
    /// Energy fraction [-].
    pub weight: f64,
}

/// Directional spreading model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spreading {
    /// All energy in the main direction θ0.
    LongCrested,
    /// cos^s spreading of paper Eq. 4 with exponent s > 0. Construct with [`Spreading::cos_power`].
    CosPower {
        /// Spreading exponent s [-].
        s: f64,
    },
}

impl Spreading {
    /// Validated cos^s spreading, s > 0 and finite.
    pub fn cos_power(s: f64) -> Result<Self> {
        if s.is_finite() && s > 0.0 {
            Ok(Spreading::CosPower { s })
        } else {
            Err(Error::Numerical(format!("spreading exponent s = {s} must be finite and > 0")))
        }
    }

    /// Continuous density D [1/rad] at offset Δ = θ − θ0 \[rad\] (any real Δ; wrapped to (−π, π]).
    /// For [`Spreading::LongCrested`] this is a Dirac delta and 0 is returned.
    pub fn density(&self, delta: f64) -> f64 {
        match *self {
            Spreading::LongCrested => 0.0,
            Spreading::CosPower { s } => {
                let c = delta.rem_euclid(2.0 * PI);
                let c = if c > PI { c - 2.0 * PI } else { c };
                if c.abs() >= 0.5 * PI {
                    return 0.0;
                }
                normalisation(s) * c.cos().powf(s)
            }
        }
    }

    /// `n` directions equally spaced over the half circle θ0 − π/2 … θ0 + π/2 at the MIDPOINTS of
    /// n equal sectors (θ_i = θ0 − π/2 + (i + ½)π/n, so an odd n contains θ0 itself and no
    /// direction sits at the zero-weight ends), with weights D(θ_i)Δθ renormalised to sum to
    /// exactly 1 (computed in the log domain, so huge s cannot underflow to 0/0).
    /// `n <= 1` or [`Spreading::LongCrested`] gives the single direction θ0 with weight 1.
    pub fn discretise(&self, theta0: f64, n: usize) -> Vec<DirectionWeight> {
        let s = match *self {
            Spreading::CosPower { s } if n > 1 => s,
            _ => return vec![DirectionWeight { theta: theta0, weight: 1.0 }],
        };
        let dtheta = PI / n as f64;
        let offsets: Vec<f64> = (0..n).map(|i| -0.5 * PI + (i as f64 + 0.5) * dtheta).collect();
        let log_w: Vec<f64> = offsets.iter().map(|d| s * d.cos().ln()).collect();
        let max = log_w.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let raw: Vec<f64> = log_w.iter().map(|l| (l - max).exp()).collect();
        let total: f64 = raw.iter().sum();
        offsets.iter().zip(raw).map(|(d, w)| DirectionWeight { theta: theta0 + d, weight: w / total }).collect()
    }
}

/// Γ(s/2 + 1) / (√π Γ(s/2 + 1/2)), via ln Γ so that large s does not overflow.
fn normalisation(s: f64) -> f64 {
    (libm::lgamma(0.5 * s + 1.0) - libm::lgamma(0.5 * s + 0.5)).exp() / PI.sqrt()
}
