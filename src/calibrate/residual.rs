//! Residuals and error summaries.
//!
//! Weighted residual of one observation (measured d ± σ, model m):
//! * amplitudes (period, std, RAO), log scale: r = ln((m + ε)/(d + ε)) / (σ/(d + ε)), with ε the
//!   instrument's absolute accuracy floor ([`super::measured::instrument_floor`]; 0 except for
//!   shear forces, rotations, displacements). For d ≫ ε this is ln(m/d)/(σ/d), the relative error
//!   in units of the relative uncertainty; a response far below the instrument accuracy (the
//!   paper's QZG at Pos3) gives a bounded residual instead of ln 0.
//! * signed static values: r = (m − d)/σ.
//!
//! Unweighted log error (for the error summaries): e = ln((m + ε)/(d + ε)) for amplitudes; for
//! static values ln(m/d) when m and d have the same sign, otherwise ±ln(1 + |m − d|/|d|).

use super::measured::Observation;
use serde::Serialize;

/// Weighted residual r (see the module doc).
pub fn weighted(o: &Observation, model: f64) -> f64 {
    if o.kind.log_scale() {
        let eps = o.floor();
        let d = o.value + eps;
        ((model.max(0.0) + eps).max(f64::MIN_POSITIVE) / d).ln() / (o.uncertainty / d)
    } else {
        (model - o.value) / o.uncertainty
    }
}

/// Unweighted log error e (see the module doc).
pub fn log_error(o: &Observation, model: f64) -> f64 {
    if o.kind.log_scale() {
        let eps = o.floor();
        ((model.max(0.0) + eps).max(f64::MIN_POSITIVE) / (o.value + eps)).ln()
    } else if model * o.value > 0.0 {
        (model / o.value).ln()
    } else {
        let rel = (model - o.value).abs() / o.value.abs().max(f64::MIN_POSITIVE);
        (model - o.value).signum() * rel.ln_1p()
    }
}

/// Error summary of a set of observations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ErrorSummary {
    /// √(mean e²) of the log errors.
    pub rms_log: f64,
    /// Median |e|.
    pub median_abs_log: f64,
    /// Fraction of observations with |m/d − 1| ≤ 10 % (with the accuracy floor ε, i.e.
    /// |(m + ε)/(d + ε) − 1| ≤ 0.1, for amplitudes).
    pub within_10pct: f64,
    /// Number of observations.
    pub n: usize,
    /// Σ r² of the weighted residuals.
    pub chi2: f64,
}

impl ErrorSummary {
    /// Summary over the observations where `mask` is true.
    pub fn of(obs: &[Observation], model: &[f64], mask: &[bool]) -> ErrorSummary {
        let pairs: Vec<(&Observation, f64)> =
            obs.iter().zip(model).zip(mask).filter(|(_, m)| **m).map(|((o, v), _)| (o, *v)).collect();
        let n = pairs.len();
        if n == 0 {
            return ErrorSummary { rms_log: 0.0, median_abs_log: 0.0, within_10pct: 0.0, n: 0, chi2: 0.0 };
        }
        let e: Vec<f64> = pairs.iter().map(|(o, v)| log_error(o, *v)).collect();
        let mut abs: Vec<f64> = e.iter().map(|x| x.abs()).collect();
        abs.sort_by(f64::total_cmp);
        let median = if n % 2 == 1 { abs[n / 2] } else { 0.5 * (abs[n / 2 - 1] + abs[n / 2]) };
        let within = pairs
            .iter()
            .filter(|(o, v)| {
                let eps = if o.kind.log_scale() { o.floor() } else { 0.0 };
                ((v + eps) / (o.value + eps) - 1.0).abs() <= 0.1
            })
            .count();
        ErrorSummary {
            rms_log: (e.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt(),
            median_abs_log: median,
            within_10pct: within as f64 / n as f64,
            n,
            chi2: pairs.iter().map(|(o, v)| weighted(o, *v).powi(2)).sum(),
        }
    }
}

/// Upper-tail probability P(χ²_k > x) (Wilson–Hilferty normal approximation; k ≥ 1).
pub fn chi2_upper_tail(x: f64, k: usize) -> f64 {
    let k = k.max(1) as f64;
    let z = ((x / k).cbrt() - (1.0 - 2.0 / (9.0 * k))) / (2.0 / (9.0 * k)).sqrt();
    0.5 * libm::erfc(z / std::f64::consts::SQRT_2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calibrate::measured::Kind;
    use crate::frequency::response::Quantity;

    fn obs(kind: Kind, q: Quantity, value: f64, unc: f64) -> Observation {
        Observation {
            kind,
            case: "532".into(),
            response: Some(q),
            position: "Pos1".into(),
            label: String::new(),
            direction_deg: Some(-90.0),
            period_s: None,
            value,
            uncertainty: unc,
            unit: q.unit().into(),
            source: "t".into(),
        }
    }

    #[test]
    fn log_residual_reduces_to_relative_error_without_floor() {
        let o = obs(Kind::Std, Quantity::MYG, 1.0e4, 500.0);
        let r = weighted(&o, 1.1e4);
        assert!((r - (1.1f64).ln() / 0.05).abs() < 1e-12);
        assert_eq!(weighted(&o, 1.0e4), 0.0);
        // Symmetric in the log: a factor 2 up or down gives opposite residuals.
        assert!((weighted(&o, 2.0e4) + weighted(&o, 0.5e4)).abs() < 1e-9);
    }

    #[test]
    fn floor_bounds_residual_of_a_vanishing_response() {
        let o = obs(Kind::Std, Quantity::QZG, 171.0, 66.0);
        let r0 = weighted(&o, 0.0);
        // (0 + 65)/(171 + 65): bounded, of the order of the linear error −171/66.
        assert!((r0 - (65.0f64 / 236.0).ln() * 236.0 / 66.0).abs() < 1e-12);
        assert!(r0 > -6.0 && r0 < -2.0);
    }

    #[test]
    fn summary_counts_and_tail_probability() {
        let o = vec![obs(Kind::Std, Quantity::MYG, 100.0, 5.0), obs(Kind::Std, Quantity::MYG, 100.0, 5.0)];
        let s = ErrorSummary::of(&o, &[105.0, 150.0], &[true, true]);
        assert_eq!(s.n, 2);
        assert_eq!(s.within_10pct, 0.5);
        assert!((s.median_abs_log - 0.5 * ((1.05f64).ln() + (1.5f64).ln())).abs() < 1e-12);
        // Median of χ²_k is ≈ k(1 − 2/(9k))³.
        assert!((chi2_upper_tail(9.342, 10) - 0.5).abs() < 0.01);
        assert!(chi2_upper_tail(40.0, 10) < 1e-4);
    }
}
