//! Statistical (equivalent) linearisation of quadratic drag f = c·u|u| for a Gaussian relative
//! velocity u with mean μ and standard deviation σ (z = μ/σ, Φ, φ the standard normal cdf, pdf):
//!
//! * mean force E\[f\] = c[(μ² + σ²)(2Φ(z) − 1) + 2μσφ(z)]            ([`mean_signed_square`])
//! * linear coefficient b = E[∂f/∂u] = 2c E|u|,
//!   E|u| = σ√(2/π) e^{−z²/2} + μ(2Φ(z) − 1)                        ([`mean_abs`])
//!
//! so f ≈ E\[f\] + b (u − μ). b also equals E[f·(u − μ)]/σ² (Stein's lemma: the least-squares
//! optimal linear fit) and ∂E\[f\]/∂μ. μ = 0 gives b = √(8/π) σ c; σ → 0 gives b = 2c|μ|,
//! E\[f\] = cμ|μ| (handled without NaN).
//!
//! Paper Eq. 5 per pontoon axis j: c_j = ½ ρ C_j A_j with the relative velocity component u_j
//! (water minus pontoon) in pontoon axes; see [`PontoonDrag`].

use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// E[u|u|] for u ~ N(μ, σ²) [m²/s² for velocities].
pub fn mean_signed_square(mean: f64, std: f64) -> f64 {
    if std <= 0.0 {
        return mean * mean.abs();
    }
    let z = mean / std;
    (mean * mean + std * std) * libm::erf(z * FRAC_1_SQRT_2) + 2.0 * mean * std * normal_pdf(z)
}

/// E|u| for u ~ N(μ, σ²) (folded-normal mean) [m/s for velocities].
pub fn mean_abs(mean: f64, std: f64) -> f64 {
    if std <= 0.0 {
        return mean.abs();
    }
    let z = mean / std;
    std * (2.0 / PI).sqrt() * (-0.5 * z * z).exp() + mean * libm::erf(z * FRAC_1_SQRT_2)
}

/// Result of linearising f = c·u|u| about a Gaussian u ~ N(μ, σ²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearisedDrag {
    /// Mean force E\[f\] \[kN\] (a static load).
    pub mean_force: f64,
    /// Equivalent linear damping b = E[∂f/∂u] [kN·s/m], multiplying the velocity fluctuation u − μ.
    pub damping: f64,
}

/// Linearises f = c·u|u| (c [kN·s²/m²]) for relative velocity mean `mean` [m/s] and standard
/// deviation `std` [m/s] (std ≤ 0 is the deterministic limit; NaN propagates).
pub fn linearise_drag(c: f64, mean: f64, std: f64) -> LinearisedDrag {
    LinearisedDrag { mean_force: c * mean_signed_square(mean, std), damping: 2.0 * c * mean_abs(mean, std) }
}

/// Drag coefficients and reference areas of one pontoon in pontoon axes (X_P along the girder
/// tangent, Y_P perpendicular to it, Z_P up), paper Eq. 5 and §3.2.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PontoonDrag {
    /// Drag coefficients (C_x, C_y, C_z) [-].
    pub cd: [f64; 3],
    /// Reference areas (A_x, A_y, A_z) \[m²\] normal to each axis.
    pub area_m2: [f64; 3],
}

impl PontoonDrag {
    /// Areas of a stadium-shaped pontoon (a rectangle with two half circles on its short sides),
    /// with `length` \[m\] along Y_P, `width` \[m\] along X_P and `draft` \[m\]:
    /// A_x = length·draft (flow along X_P meets the long side), A_y = width·draft,
    /// A_z = water-plane area (length − width)·width + π width²/4.
    pub fn stadium(cd: [f64; 3], length: f64, width: f64, draft: f64) -> Self {
        let waterplane = (length - width) * width + PI * width * width / 4.0;
        PontoonDrag { cd, area_m2: [length * draft, width * draft, waterplane] }
    }

    /// c_j = ½ ρ C_j A_j [kN·s²/m²] for water density `rho` [t/m³].
    pub fn coefficients(&self, rho: f64) -> [f64; 3] {
        std::array::from_fn(|j| 0.5 * rho * self.cd[j] * self.area_m2[j])
    }
}

impl Default for PontoonDrag {
    /// The paper's pontoon: C = (0.5, 1.0, 5.0) (§3.2); 45 m long along Y_P (Table 2's roll
    /// water-plane stiffness, ∝ ∫y² dA, is the larger one), 22 m wide, draft 2.58 m:
    /// A = (116.1, 56.76, 886.1) m².
    fn default() -> Self {
        PontoonDrag::stadium([0.5, 1.0, 5.0], 45.0, 22.0, 2.58)
    }
}

fn normal_pdf(z: f64) -> f64 {
    (-0.5 * z * z).exp() / (2.0 * PI).sqrt()
}
