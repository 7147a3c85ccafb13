//! Linear dispersion relation ω² = g k tanh(k h) for deep and finite water depth.

use crate::error::{Error, Result};

/// Water depth: deep water (tanh(kh) = 1) or a finite depth in metres.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Depth {
    /// Infinite depth: k = ω²/g.
    Deep,
    /// Finite depth h > 0 \[m\].
    Finite(f64),
}

/// Wave number k [rad/m] of a free wave of angular frequency `omega` [rad/s] at depth `depth`,
/// solving ω² = g k tanh(k h) by Newton iteration (quadratically convergent from the deep-water
/// or shallow-water guess, whichever is larger).
pub fn wave_number(omega: f64, depth: Depth, g: f64) -> Result<f64> {
    if !(omega.is_finite() && omega >= 0.0 && g.is_finite() && g > 0.0) {
        return Err(Error::Numerical(format!("wave_number: invalid omega {omega} or g {g}")));
    }
    let k_deep = omega * omega / g;
    let h = match depth {
        Depth::Deep => return Ok(k_deep),
        Depth::Finite(h) if h.is_finite() && h > 0.0 => h,
        Depth::Finite(h) => return Err(Error::Numerical(format!("wave_number: depth {h} must be > 0"))),
    };
    if omega == 0.0 {
        return Ok(0.0);
    }
    let mut k = k_deep.max(omega / (g * h).sqrt());
    for _ in 0..100 {
        let t = (k * h).tanh();
        let f = g * k * t - omega * omega;
        let df = g * t + g * k * h * (1.0 - t * t);
        let dk = f / df;
        k -= dk;
        if dk.abs() <= 1e-14 * k {
            return Ok(k);
        }
    }
    Err(Error::Numerical(format!("wave_number: no convergence for omega {omega}, depth {h}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deep_water_limit_and_shallow_limit() {
        let g = 9.81;
        let w = 1.2;
        assert_eq!(wave_number(w, Depth::Deep, g).unwrap(), w * w / g);
        // Deep: h = 1000 m makes tanh(kh) = 1 to machine precision.
        let k = wave_number(w, Depth::Finite(1000.0), g).unwrap();
        assert!((k - w * w / g).abs() < 1e-12);
        // Shallow: k h << 1 gives ω = k sqrt(g h).
        let h = 0.5;
        let w = 0.01;
        let k = wave_number(w, Depth::Finite(h), g).unwrap();
        assert!((w / k - (g * h).sqrt()).abs() / (g * h).sqrt() < 1e-4);
        // The relation itself.
        let k = wave_number(0.8, Depth::Finite(20.0), g).unwrap();
        assert!((g * k * (k * 20.0).tanh() - 0.64).abs() < 1e-12);
    }
}
