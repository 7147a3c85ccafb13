//! Frequency-dependent radiation data of one or several coupled floating bodies, as plain arrays
//! (the time-domain core does not depend on the hydrodynamic database reader).

use nalgebra::DMatrix;

use crate::C64;
use crate::error::{Error, Result};

/// Added mass A(ω) and potential damping B(ω) on an ascending frequency grid, for n_b body DOFs
/// (6 per body: surge, sway, heave, roll, pitch, yaw at the body's hydrodynamic reference point).
/// Units: ω [rad/s]; A [t, t·m, t·m²]; B [kN·s/m, kN·s, kN·m·s] per DOF pair.
#[derive(Debug, Clone)]
pub struct RadiationData {
    omega: Vec<f64>,
    added_mass: Vec<DMatrix<f64>>,
    damping: Vec<DMatrix<f64>>,
    a_inf: Option<DMatrix<f64>>,
}

const SOURCE: &str = "radiation data";

impl RadiationData {
    /// Validates and stores the data: ω strictly ascending, positive and finite, at least four
    /// frequencies, one square n_b×n_b matrix of each kind per frequency, all entries finite.
    /// `a_inf` is the infinite-frequency added mass if known (else estimated by Kramers–Kronig).
    pub fn new(
        omega: Vec<f64>,
        added_mass: Vec<DMatrix<f64>>,
        damping: Vec<DMatrix<f64>>,
        a_inf: Option<DMatrix<f64>>,
    ) -> Result<Self> {
        if omega.len() < 4 {
            return Err(Error::input(SOURCE, "omega", "at least 4 frequencies are needed"));
        }
        if !omega.iter().all(|w| w.is_finite() && *w > 0.0) {
            return Err(Error::input(SOURCE, "omega", "frequencies must be finite and > 0"));
        }
        if omega.windows(2).any(|p| p[1] <= p[0]) {
            return Err(Error::input(SOURCE, "omega", "frequencies must be strictly ascending"));
        }
        if added_mass.len() != omega.len() || damping.len() != omega.len() {
            return Err(Error::input(SOURCE, "added_mass/damping", "one matrix per frequency is required"));
        }
        let n = added_mass[0].nrows();
        if n == 0 {
            return Err(Error::input(SOURCE, "added_mass", "matrices must not be empty"));
        }
        let ok = |m: &DMatrix<f64>| m.nrows() == n && m.ncols() == n && m.iter().all(|v| v.is_finite());
        if !added_mass.iter().all(ok) {
            return Err(Error::input(SOURCE, "added_mass", format!("all matrices must be finite {n}x{n}")));
        }
        if !damping.iter().all(ok) {
            return Err(Error::input(SOURCE, "damping", format!("all matrices must be finite {n}x{n}")));
        }
        if a_inf.as_ref().is_some_and(|a| !ok(a)) {
            return Err(Error::input(SOURCE, "a_inf", format!("must be a finite {n}x{n} matrix")));
        }
        Ok(Self { omega, added_mass, damping, a_inf })
    }

    /// Number of body DOFs n_b.
    pub fn n_dof(&self) -> usize {
        self.added_mass[0].nrows()
    }

    /// Frequency grid ω [rad/s].
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    /// Added mass A(ω_k).
    pub fn added_mass(&self) -> &[DMatrix<f64>] {
        &self.added_mass
    }

    /// Potential damping B(ω_k).
    pub fn damping(&self) -> &[DMatrix<f64>] {
        &self.damping
    }

    /// Infinite-frequency added mass, when given.
    pub fn a_inf(&self) -> Option<&DMatrix<f64>> {
        self.a_inf.as_ref()
    }

    /// Samples of the memory-kernel transfer function of term (i, j),
    /// K_ij(iω_k) = B_ij(ω_k) + iω_k (A_ij(ω_k) − A∞_ij) (e^{+iωt} convention).
    pub fn kernel_samples(&self, i: usize, j: usize, a_inf_ij: f64) -> Vec<C64> {
        self.omega
            .iter()
            .zip(self.added_mass.iter().zip(&self.damping))
            .map(|(&w, (a, b))| C64::new(b[(i, j)], w * (a[(i, j)] - a_inf_ij)))
            .collect()
    }
}
