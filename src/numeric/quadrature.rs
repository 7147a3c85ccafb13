//! The one frequency quadrature rule used by every spectral integral in the crate.

use crate::error::{Error, Result};

/// Trapezoid weights w_i [rad/s] on a strictly ascending, possibly non-uniform grid ω_0 < … < ω_{n−1}:
/// w_0 = (ω_1 − ω_0)/2, w_i = (ω_{i+1} − ω_{i−1})/2, w_{n−1} = (ω_{n−1} − ω_{n−2})/2,
/// so that ∫ f dω ≈ Σ w_i f(ω_i). Spectral normalisation ([`crate::waves::Spectrum::discretise`])
/// and response moments ([`crate::statistics::spectral_moment`]) both use these weights, which is
/// what makes the discretised wave spectrum integrate exactly to its target m0.
///
/// Errors ([`Error::Numerical`]) if there are fewer than two points, a value is not finite, or the
/// grid is not strictly ascending.
pub fn quadrature_weights(omegas: &[f64]) -> Result<Vec<f64>> {
    if omegas.len() < 2 {
        return Err(Error::Numerical(format!("frequency grid needs at least 2 points, got {}", omegas.len())));
    }
    if let Some(i) = omegas.iter().position(|w| !w.is_finite()) {
        return Err(Error::Numerical(format!("frequency grid: omega[{i}] = {} is not finite", omegas[i])));
    }
    if let Some(i) = omegas.windows(2).position(|p| p[1] <= p[0]) {
        return Err(Error::Numerical(format!(
            "frequency grid not strictly ascending at index {}: {} then {}",
            i + 1,
            omegas[i],
            omegas[i + 1]
        )));
    }
    let n = omegas.len();
    let weights = (0..n)
        .map(|i| {
            let lo = omegas[i.saturating_sub(1)];
            let hi = omegas[(i + 1).min(n - 1)];
            0.5 * (hi - lo)
        })
        .collect();
    Ok(weights)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_is_exact_for_linear_functions_on_non_uniform_grids() {
        let w = [0.1, 0.25, 0.3, 0.8, 2.0];
        let q = quadrature_weights(&w).unwrap();
        let integral: f64 = q.iter().zip(&w).map(|(qi, wi)| qi * (3.0 * wi + 1.0)).sum();
        let exact = 1.5 * (2.0f64.powi(2) - 0.1f64.powi(2)) + (2.0 - 0.1);
        assert!((integral - exact).abs() < 1e-14);
        assert!(quadrature_weights(&[1.0]).is_err());
        assert!(quadrature_weights(&[1.0, 1.0]).is_err());
        assert!(quadrature_weights(&[1.0, f64::NAN]).is_err());
    }
}
