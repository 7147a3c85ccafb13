//! Filon-type quadrature of oscillatory integrals ∫ f(x) cos(t x) dx and ∫ f(x) sin(t x) dx for
//! a piecewise-linear f given at ascending nodes. The interpolant is integrated exactly, so the
//! result carries no aliasing error however large t·Δx is; only the linear interpolation of f
//! contributes an error (O(Δx²·f'')).

/// Which oscillatory factor multiplies f.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Trig {
    Cos,
    Sin,
}

/// Moments over one segment of length h with θ = t·h:
/// (∫₀ʰ cos(ts) ds, ∫₀ʰ (s/h) cos(ts) ds, ∫₀ʰ sin(ts) ds, ∫₀ʰ (s/h) sin(ts) ds),
/// each divided by h. Series for small θ avoid the cancellation of the closed forms.
fn unit_moments(theta: f64) -> [f64; 4] {
    let t2 = theta * theta;
    if theta.abs() < 0.05 {
        let c0 = 1.0 - t2 / 6.0 + t2 * t2 / 120.0 - t2 * t2 * t2 / 5040.0;
        let c1 = 0.5 - t2 / 8.0 + t2 * t2 / 144.0 - t2 * t2 * t2 / 5760.0;
        let s0 = theta * (0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0);
        let s1 = theta * (1.0 / 3.0 - t2 / 30.0 + t2 * t2 / 840.0 - t2 * t2 * t2 / 45360.0);
        [c0, c1, s0, s1]
    } else {
        let (s, c) = theta.sin_cos();
        [s / theta, s / theta + (c - 1.0) / t2, (1.0 - c) / theta, (s - theta * c) / t2]
    }
}

/// Quadrature weights w with ∫_{x₀}^{x_N} f(x) trig(t x) dx = Σ w_j f_j for the piecewise-linear
/// interpolant of f on the ascending `nodes`. Weights are accumulated into `w` (length = nodes).
pub(crate) fn accumulate_weights(nodes: &[f64], t: f64, kind: Trig, w: &mut [f64]) {
    debug_assert_eq!(nodes.len(), w.len());
    for k in 0..nodes.len().saturating_sub(1) {
        let (xa, xb) = (nodes[k], nodes[k + 1]);
        let h = xb - xa;
        let [c0, c1, s0, s1] = unit_moments(t * h);
        // cos(t(xa+s)) = cos(t xa) cos(ts) − sin(t xa) sin(ts); sin(t(xa+s)) = sin cos + cos sin.
        let (sa, ca) = (t * xa).sin_cos();
        // Moments of the two hat functions: (1 − s/h) and s/h.
        let (m_cos_b, m_sin_b) = (c1, s1);
        let (m_cos_a, m_sin_a) = (c0 - c1, s0 - s1);
        let (wa, wb) = match kind {
            Trig::Cos => (ca * m_cos_a - sa * m_sin_a, ca * m_cos_b - sa * m_sin_b),
            Trig::Sin => (sa * m_cos_a + ca * m_sin_a, sa * m_cos_b + ca * m_sin_b),
        };
        w[k] += h * wa;
        w[k + 1] += h * wb;
    }
}

/// ∫ f(x) trig(t x) dx of the piecewise-linear interpolant of `values` at `nodes`.
#[cfg(test)]
pub(crate) fn integrate(nodes: &[f64], values: &[f64], t: f64, kind: Trig) -> f64 {
    let mut w = vec![0.0; nodes.len()];
    accumulate_weights(nodes, t, kind, &mut w);
    w.iter().zip(values).map(|(a, b)| a * b).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_linear_functions_at_any_frequency() {
        // ∫₀² (1 + 3x) cos(t x) dx and sin, closed form, on a coarse non-uniform grid.
        let nodes = [0.0, 0.3, 1.1, 2.0];
        let values: Vec<f64> = nodes.iter().map(|x| 1.0 + 3.0 * x).collect();
        for &t in &[0.0f64, 0.02, 0.7, 13.0, 250.0] {
            let (c_exact, s_exact) = if t == 0.0 {
                (2.0 + 6.0, 0.0)
            } else {
                let (s2, c2) = (2.0 * t).sin_cos();
                // ∫ cos = sin/t; ∫ x cos = x sin/t + cos/t²; ∫ sin = −cos/t; ∫ x sin = −x cos/t + sin/t².
                let c = s2 / t + 3.0 * (2.0 * s2 / t + (c2 - 1.0) / (t * t));
                let s = (1.0 - c2) / t + 3.0 * (-2.0 * c2 / t + s2 / (t * t));
                (c, s)
            };
            let c = integrate(&nodes, &values, t, Trig::Cos);
            let s = integrate(&nodes, &values, t, Trig::Sin);
            assert!((c - c_exact).abs() < 1e-12 * (1.0 + c_exact.abs()), "cos t={t}: {c} vs {c_exact}");
            assert!((s - s_exact).abs() < 1e-12 * (1.0 + s_exact.abs()), "sin t={t}: {s} vs {s_exact}");
        }
    }

    #[test]
    fn series_and_closed_form_agree_at_switch() {
        let a = unit_moments(0.049_999_999);
        let b = unit_moments(0.050_000_001);
        for k in 0..4 {
            assert!((a[k] - b[k]).abs() < 1e-9, "{k}: {} {}", a[k], b[k]);
        }
    }
}
