//! Time-domain model of the bridge: modal reduction, pontoon bodies with fitted radiation memory,
//! Morison drag at the pontoons' centres of buoyancy, and the simulation driver.
//!
//! Reduction. The constrained structure (free DOFs) is projected on the lowest modes Φ of
//! K φ = ω² (M + A∞) φ (mass-normalised, so Φᵀ(M + A∞)Φ = I): all modes with ω ≤ `omega_max`
//! or a given number, plus (by default) static correction vectors, the truncated modes'
//! quasi-static response to unit loads at the pontoon nodes (all loads act there), without which
//! the axial force and in-plane moments converge very slowly with the number of modes. A∞ is the
//! one of the memory fit ([`super::fitdata`]). The reduced [`StructuralSystem`] carries ΦᵀMΦ
//! (structural mass without A∞: the simulator adds Bᵀ A∞ B), ΦᵀKΦ (K elastic + hydrostatic and
//! dead-load restoring) and the Rayleigh damping ΦᵀCΦ.
//!
//! Bodies. Each pontoon is a body with the 6 DOFs of its hydrodynamic reference point (waterline
//! centre) in pontoon axes, b = G u_node with G the pontoon's rigid link, so the body map is
//! B = diag(G) Φ_pontoon-nodes. Radiation data and excitation come from [`PontoonHydro`] (node
//! DOFs, incl. added-mass scaling and, with `hydrodynamics.interaction`, the coupled database)
//! and are transformed back to body axes, A_b = G⁻ᵀ A_node G⁻¹ and f_b = G⁻ᵀ f_node, where the
//! database's sparsity (surge–pitch, sway–roll couplings) keeps the number of memory kernels low.
//!
//! Coupled database (`hydrodynamics.interaction`): the radiation data are prepared by
//! [`fitdata::prepare_coupled`] and fitted as one matrix with common poles
//! ([`RadiationModel::fit_matrix`], options [`ReductionOptions::matrix_fit`]); the per-kernel fit
//! is used for single-body databases only.
//!
//! Drag (paper Eq. 5, same definitions as [`crate::statistics::sea_response`]): per pontoon and pontoon axis
//! j = x, y, z, f_j = ½ρ C_j A_j u_r|u_r| at the centre of buoyancy, u_r = r(t)(U_j + u_w,j) − v_j
//! with the current U, the incident-wave particle velocity u_w (intrinsic frequency, wave number
//! in current) and the pontoon velocity v there; r(t) the load ramp. The linearised variant uses
//! the frequency domain's converged damping b_j and mean force F̄_j: f_j = r F̄_j + b_j (r u_w,j − v_j).
//!
//! Responses are sampled as linear combinations of the displacements: a [`Response`]'s stiffness
//! coefficients k (section forces from the element stiffness; the frequency-domain section force
//! also contains the element inertia and Rayleigh damping forces, see [`stiffness_only`]).

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, SMatrix, Vector3};

use super::fitdata::{self, FitData, FitDataOptions};
use crate::C64;
use crate::error::{Error, Result};
use crate::frequency::response::Response;
use crate::hydro::PontoonHydro;
use crate::numeric::eigen::generalized_symmetric;
use crate::structure::Bridge;
use crate::timedomain::core::matrixfit::{MatrixFitError, MatrixFitOptions};
use crate::timedomain::core::newmark::{Bodies, NewmarkParams, Simulator, StructuralSystem};
use crate::timedomain::core::statespace::{FitOptions, RadiationModel};
use crate::waves::SeaState;

/// Options of the modal reduction and the radiation fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReductionOptions {
    /// Keep every mode with ω ≤ this [rad/s] (default 9: three times the top of the wave band).
    pub omega_max: f64,
    /// Keep exactly this many modes instead (overrides `omega_max`).
    pub n_modes: Option<usize>,
    /// Add static correction vectors: the quasi-static response of the truncated modes to unit
    /// loads at the pontoon-node DOFs (where all wave, radiation and drag loads act), as Ritz
    /// vectors orthogonal to the kept modes. Makes stiff, quasi-statically responding parts
    /// (axial force, in-plane bending) converge with few modes.
    pub static_correction: bool,
    /// Sampling, A∞ and continuation of the radiation data for the fit.
    pub fit_data: FitDataOptions,
    /// Radiation kernel fit (default: target 0.3 %, at most 12 states per kernel).
    pub fit: FitOptions,
    /// Common-pole matrix fit, used instead of `fit` with a coupled database.
    pub matrix_fit: MatrixFitOptions,
}

impl Default for ReductionOptions {
    fn default() -> Self {
        Self {
            omega_max: 9.0,
            n_modes: None,
            static_correction: true,
            fit_data: FitDataOptions::default(),
            fit: FitOptions { target_error: 3e-3, max_order: 12, ..FitOptions::default() },
            matrix_fit: MatrixFitOptions::default(),
        }
    }
}

/// Drag element on a pontoon (see [`crate::hydro::drag`]).
#[derive(Debug, Clone)]
pub struct DragPoint {
    /// Index of its pontoon (body).
    pub pontoon: usize,
    /// Velocity of the element's point (pontoon axes x, y, z) per body-DOF velocity (6,
    /// pontoon axes) [m/s].
    pub velocity_map: SMatrix<f64, 3, 6>,
    /// ½ρ C_j A_j per pontoon axis (model drag scale applied) [kN·s²/m²].
    pub coeff: [f64; 3],
    /// The element's point in global axes \[m\].
    pub point: Vector3<f64>,
    /// Pontoon frame: columns X_P, Y_P, Z_P in global axes.
    pub frame: Matrix3<f64>,
}

/// The reduced time-domain model of a bridge.
#[derive(Debug, Clone)]
pub struct ReducedBridge {
    /// Basis Φ over all bridge DOFs (n_dof × N), zero at constrained DOFs.
    pub basis: DMatrix<f64>,
    /// Natural frequencies with A∞ of the basis vectors [rad/s]: the modes ascending, then the
    /// Ritz frequencies of the static correction vectors, ascending.
    pub omegas: Vec<f64>,
    /// Number of eigenmodes (the first columns of the basis); the rest are static correction.
    pub n_eigenmodes: usize,
    /// Reduced structural system (mass without A∞).
    pub system: StructuralSystem,
    /// Pontoon bodies: map (6P × N) and radiation model in body axes.
    pub bodies: Bodies,
    /// Drag elements, pontoon by pontoon.
    pub drag: Vec<DragPoint>,
    /// The radiation data that were fitted (body axes) and their Kramers–Kronig check.
    pub fit_data: FitData,
    /// (M + A∞) Φ over all DOFs, to project full-DOF shapes: q = Φᵀ(M + A∞) φ.
    projector: DMatrix<f64>,
    /// G⁻ᵀ per pontoon: node-DOF forces → body forces.
    force_transform: Vec<Matrix6<f64>>,
}

/// Pontoon-node DOF indices, pontoon by pontoon (6 each).
fn pontoon_dofs(hydro: &PontoonHydro) -> Vec<usize> {
    hydro.nodes.iter().flat_map(|&n| (0..6).map(move |r| 6 * n + r)).collect()
}

/// Block-diagonal 6P × 6P matrix from per-pontoon 6 × 6 blocks.
fn block_diag(blocks: &[Matrix6<f64>]) -> DMatrix<f64> {
    let mut t = DMatrix::zeros(6 * blocks.len(), 6 * blocks.len());
    for (p, b) in blocks.iter().enumerate() {
        t.view_mut((6 * p, 6 * p), (6, 6)).copy_from(b);
    }
    t
}

/// The pontoons' rigid links G (node DOFs → body DOFs), their inverses and G⁻ᵀ.
struct Links {
    link: Vec<Matrix6<f64>>,
    inverse: Vec<Matrix6<f64>>,
    force_transform: Vec<Matrix6<f64>>,
}

impl Links {
    fn new(bridge: &Bridge) -> Result<Self> {
        let link: Vec<Matrix6<f64>> = bridge.pontoons.iter().map(|p| p.link).collect();
        let inverse: Vec<Matrix6<f64>> = link
            .iter()
            .map(|g| g.try_inverse().ok_or_else(|| Error::Numerical("singular pontoon link".into())))
            .collect::<Result<_>>()?;
        let force_transform = inverse.iter().map(|g| g.transpose()).collect();
        Ok(Self { link, inverse, force_transform })
    }
}

impl ReducedBridge {
    /// Builds the reduced model: modes with A∞, radiation data in body axes and their fit.
    pub fn build(bridge: &Bridge, hydro: &PontoonHydro, opts: &ReductionOptions) -> Result<Self> {
        let links = Links::new(bridge)?;
        let transform = block_diag(&links.force_transform);
        let (fit_data, radiation) = if hydro.is_coupled() {
            // The frequencies at which the inter-pontoon terms are exact: the coupled database's
            // grid, or a 0.01 rad/s grid for the scattering model (computed at any ω).
            let knots = hydro
                .interaction_knots(0.01)
                .ok_or_else(|| Error::input("model", "hydrodynamics.interaction", "no interaction model"))?;
            let fit_data = fitdata::prepare_coupled(hydro, &transform, &knots, &opts.fit_data)?;
            let a_inf = prepared_a_inf(&fit_data)?;
            let band = fit_data.omega_data_max;
            let radiation = RadiationModel::fit_matrix(&fit_data.data, &a_inf, band, &knots, &opts.matrix_fit)?;
            (fit_data, radiation)
        } else {
            let fit_data = fitdata::prepare(hydro, &transform, &opts.fit_data)?;
            let a_inf = prepared_a_inf(&fit_data)?;
            let radiation = RadiationModel::fit(&fit_data.data, &a_inf, &opts.fit)?;
            (fit_data, radiation)
        };
        Self::assemble(bridge, hydro, opts, links, fit_data, radiation)
    }

    /// The same hydrodynamics (fit data and radiation model) on a new basis (`opts.omega_max`,
    /// `n_modes`, `static_correction`; the fit options are not used): for truncation studies.
    pub fn with_basis(&self, bridge: &Bridge, hydro: &PontoonHydro, opts: &ReductionOptions) -> Result<Self> {
        Self::assemble(bridge, hydro, opts, Links::new(bridge)?, self.fit_data.clone(), self.radiation().clone())
    }

    fn assemble(
        bridge: &Bridge,
        hydro: &PontoonHydro,
        opts: &ReductionOptions,
        links: Links,
        fit_data: FitData,
        radiation: RadiationModel,
    ) -> Result<Self> {
        if !(opts.omega_max.is_finite() && opts.omega_max > 0.0) {
            return Err(Error::input("reduction options", "omega_max", "must be > 0"));
        }
        // Node DOFs: A_node = diag(G)ᵀ A_b diag(G).
        let g = block_diag(&links.link);
        let dofs = pontoon_dofs(hydro);
        let basis = ReducedBasis::new(bridge, &dofs, &(g.transpose() * radiation.a_inf() * &g), opts)?;
        let phi = &basis.vectors;
        // Projected and symmetrised: rounding asymmetry of order 1e-16 would otherwise couple
        // (nearly) degenerate vectors of the symmetric bridge non-conservatively.
        let project = |x: &DMatrix<f64>| {
            let p = phi.transpose() * x * phi;
            (&p + p.transpose()) * 0.5
        };
        let system = StructuralSystem {
            mass: project(&bridge.matrices.mass.to_dense()),
            damping: project(&bridge.matrices.damping_dense()),
            stiffness: project(&basis.stiffness),
        };
        let map = &g * DMatrix::from_fn(dofs.len(), phi.ncols(), |r, j| phi[(dofs[r], j)]);
        Ok(Self {
            projector: &basis.mass_inf * phi,
            basis: basis.vectors,
            omegas: basis.omegas,
            n_eigenmodes: basis.n_eigenmodes,
            system,
            bodies: Bodies { map, radiation: Some(radiation) },
            drag: drag_points(bridge, &links.inverse),
            fit_data,
            force_transform: links.force_transform,
        })
    }

    /// Number of pontoon bodies P.
    pub fn n_pontoons(&self) -> usize {
        self.bodies.map.nrows() / 6
    }

    /// Number of reduced coordinates N.
    pub fn n_modes(&self) -> usize {
        self.basis.ncols()
    }

    /// The fitted radiation model.
    pub fn radiation(&self) -> &RadiationModel {
        self.bodies.radiation.as_ref().expect("built with a radiation model")
    }

    /// Reduced coordinates of a full-DOF shape: q = Φᵀ(M + A∞)φ (exact for φ in the basis).
    pub fn project(&self, shape: &DVector<f64>) -> Result<DVector<f64>> {
        if shape.len() != self.basis.nrows() {
            return Err(Error::input("shape", "length", format!("must have {} entries", self.basis.nrows())));
        }
        Ok(self.projector.transpose() * shape)
    }

    /// Response matrix R Φ (n_r × N) from the responses' stiffness coefficients.
    pub fn response_matrix(&self, responses: &[Response]) -> DMatrix<f64> {
        let mut r = DMatrix::zeros(responses.len(), self.n_modes());
        for (i, resp) in responses.iter().enumerate() {
            for t in &resp.terms {
                for j in 0..self.n_modes() {
                    r[(i, j)] += t.k * self.basis[(t.dof, j)];
                }
            }
        }
        r
    }

    /// Body forces (pontoon axes) from node-DOF forces of the pontoon nodes (6P).
    pub fn body_forces(&self, f_node: &DVector<C64>) -> Vec<C64> {
        let mut out = vec![C64::new(0.0, 0.0); f_node.len()];
        for (p, t) in self.force_transform.iter().enumerate() {
            for r in 0..6 {
                out[6 * p + r] = (0..6).map(|c| f_node[6 * p + c] * t[(r, c)]).sum();
            }
        }
        out
    }

    /// A Newmark simulator of the reduced model.
    pub fn simulator(&self, dt: f64, params: NewmarkParams) -> Result<Simulator> {
        Simulator::new(&self.system, Some(&self.bodies), dt, params)
    }

    /// Mean current along the pontoon axes at every drag point [m/s] (zero without current).
    pub fn mean_current(&self, sea: Option<&SeaState>) -> Vec<[f64; 3]> {
        self.drag.iter().map(|d| crate::statistics::sea_response::current_in_axes(sea, &d.frame)).collect()
    }
}

/// A∞ of prepared fit data (always set by [`fitdata`]).
fn prepared_a_inf(d: &FitData) -> Result<DMatrix<f64>> {
    d.data.a_inf().cloned().ok_or_else(|| Error::Numerical("fit data prepared without A∞".into()))
}

/// Accuracy figures of the radiation memory of a [`ReducedBridge`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadiationSummary {
    /// Number of fitted memory kernels K_ij (terms not skipped as negligible).
    pub kernels: usize,
    /// Total number of memory states over all kernels (or of the matrix model).
    pub states: usize,
    /// Largest normalised fit error ‖K_fit − K‖/‖K‖ of a kernel over all fitted frequencies.
    pub max_fit_error: f64,
    /// The same over the database band only.
    pub max_fit_error_band: f64,
    /// Passivity measure of [`RadiationModel::passivity`] over the database band and the
    /// continuation, with the frequency of the minimum [rad/s].
    pub passivity: (f64, f64),
    /// Largest Kramers–Kronig relative error of a diagonal term (in-band data).
    pub kk_max_rel_error: f64,
    /// Largest |A∞_database − A∞_used| / A∞_used over the diagonal (0 without database A∞).
    pub a_inf_database_difference: f64,
    /// Last database frequency Ω [rad/s].
    pub omega_data_max: f64,
    /// Last fitted frequency, end of the continuation [rad/s].
    pub omega_fit_max: f64,
    /// Common-pole matrix model (coupled database): matrix-norm errors over the database band
    /// and over all fitted frequencies, number of poles.
    pub matrix: Option<MatrixSummary>,
}

/// Accuracy of a common-pole matrix memory model ([`matrixfit`](crate::timedomain::core::matrixfit)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatrixSummary {
    /// Number of common poles (a complex pair counts once).
    pub poles: usize,
    /// Errors over the database band.
    pub band: MatrixFitError,
    /// Errors over all fitted frequencies (band and continuation).
    pub all: MatrixFitError,
    /// The target of [`MatrixFitOptions::target_error`] (on `band.matrix`).
    pub target: f64,
}

impl ReducedBridge {
    /// Fit accuracy, passivity and Kramers–Kronig consistency of the radiation memory.
    pub fn radiation_summary(&self) -> RadiationSummary {
        let rad = self.radiation();
        let d = &self.fit_data;
        let omega = d.data.omega();
        let band = omega.iter().filter(|w| **w <= d.omega_data_max * (1.0 + 1e-12)).count();
        let a_inf = rad.a_inf();
        let max_fit_error_band = rad
            .kernels()
            .iter()
            .map(|k| {
                let s = d.data.kernel_samples(k.i, k.j, a_inf[(k.i, k.j)]);
                let num: f64 = (0..band).map(|q| (k.transfer(omega[q]) - s[q]).norm_sqr()).sum();
                let den: f64 = s[..band].iter().map(|z| z.norm_sqr()).sum();
                if den > 0.0 { (num / den).sqrt() } else { 0.0 }
            })
            .fold(0.0, f64::max);
        let n = a_inf.nrows();
        let kk_max_rel_error = (0..n).map(|i| d.kramers_kronig.term(i, i).rel_error).fold(0.0, f64::max);
        let a_inf_database_difference = d.a_inf_database.as_ref().map_or(0.0, |db| {
            (0..n)
                .filter(|&i| a_inf[(i, i)] != 0.0)
                .map(|i| ((db[(i, i)] - a_inf[(i, i)]) / a_inf[(i, i)]).abs())
                .fold(0.0, f64::max)
        });
        RadiationSummary {
            kernels: rad.kernels().len(),
            states: rad.n_states(),
            max_fit_error: rad.max_fit_error(),
            max_fit_error_band,
            passivity: rad.passivity(omega),
            kk_max_rel_error,
            a_inf_database_difference,
            omega_data_max: d.omega_data_max,
            omega_fit_max: *omega.last().expect("non-empty"),
            matrix: rad.matrix().map(|m| MatrixSummary {
                poles: m.n_poles(),
                band: m.errors(&d.data, a_inf, 0..band),
                all: m.errors(&d.data, a_inf, 0..omega.len()),
                target: m.target_error(),
            }),
        }
    }
}

/// Drag elements of the pontoons ([`crate::hydro::drag::drag_elements`], the frequency
/// domain's): velocity maps from the body DOFs of each element's pontoon.
fn drag_points(bridge: &Bridge, link_inverse: &[Matrix6<f64>]) -> Vec<DragPoint> {
    crate::hydro::drag::drag_elements(bridge)
        .into_iter()
        .map(|e| {
            let to_point = e.link * link_inverse[e.pontoon];
            let velocity_map = to_point.fixed_view::<3, 6>(0, 0).into_owned();
            DragPoint { pontoon: e.pontoon, velocity_map, coeff: e.coeff, point: e.point, frame: e.frame }
        })
        .collect()
}

/// Copies of `responses` without their inertia and damping coefficients (m = c = 0): the
/// displacement-only responses the time domain samples, for like-for-like comparisons.
pub fn stiffness_only(responses: &[Response]) -> Vec<Response> {
    responses
        .iter()
        .map(|r| {
            let mut r = r.clone();
            r.terms.iter_mut().for_each(|t| {
                t.m = 0.0;
                t.c = 0.0;
            });
            r
        })
        .collect()
}

/// Modes (and static correction vectors) of the constrained bridge with A∞ at the pontoons.
struct ReducedBasis {
    /// Over all DOFs (n_dof × N), zero at constrained DOFs.
    vectors: DMatrix<f64>,
    omegas: Vec<f64>,
    n_eigenmodes: usize,
    /// Dense M + A∞ and K (symmetrised) over all DOFs.
    mass_inf: DMatrix<f64>,
    stiffness: DMatrix<f64>,
}

impl ReducedBasis {
    /// `a_inf_node`: A∞ (6P × 6P) at the pontoon-node DOFs `dofs`.
    fn new(bridge: &Bridge, dofs: &[usize], a_inf_node: &DMatrix<f64>, opts: &ReductionOptions) -> Result<Self> {
        let n = bridge.n_dof();
        let free: Vec<usize> = (0..n).filter(|d| !bridge.fixed.contains(d)).collect();
        let pick = |m: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |i, j| m[(free[i], free[j])]);
        let k = bridge.matrices.stiffness().to_dense();
        let stiffness = (&k + k.transpose()) * 0.5;
        let mut mass_inf = bridge.matrices.mass.to_dense();
        for (r, &dr) in dofs.iter().enumerate() {
            for (c, &dc) in dofs.iter().enumerate() {
                mass_inf[(dr, dc)] += a_inf_node[(r, c)];
            }
        }
        let (k_free, m_free) = (pick(&stiffness), pick(&mass_inf));
        let (lam, phi) = generalized_symmetric(&k_free, &m_free)?;
        let n_keep = match opts.n_modes {
            Some(k) => k.min(lam.len()),
            None => lam.iter().filter(|l| l.max(0.0).sqrt() <= opts.omega_max).count(),
        };
        if n_keep == 0 {
            return Err(Error::input("reduction options", "modes", "no mode below omega_max"));
        }
        let mut free_vectors = phi.columns(0, n_keep).into_owned();
        let mut omegas: Vec<f64> = lam[..n_keep].iter().map(|l| l.max(0.0).sqrt()).collect();
        if opts.static_correction && n_keep < lam.len() {
            let loaded: Vec<usize> = dofs.iter().filter_map(|d| free.binary_search(d).ok()).collect();
            let (extra, w) = static_correction(&phi, &lam, n_keep, &loaded, &k_free, &m_free)?;
            free_vectors = DMatrix::from_fn(free.len(), n_keep + extra.ncols(), |i, j| {
                if j < n_keep { free_vectors[(i, j)] } else { extra[(i, j - n_keep)] }
            });
            omegas.extend(w);
        }
        let mut vectors = DMatrix::zeros(n, free_vectors.ncols());
        for (i, &d) in free.iter().enumerate() {
            vectors.row_mut(d).copy_from(&free_vectors.row(i));
        }
        Ok(Self { vectors, omegas, n_eigenmodes: n_keep, mass_inf, stiffness })
    }
}

/// Static correction vectors for unit loads at the free DOFs `loaded`: the truncated modes'
/// quasi-static response S = Σ_{j ≥ n_keep} φ_j φ_jᵀ P / λ_j (M-orthogonal to the kept modes),
/// made M-orthonormal (directions with a negligible mass norm dropped) and turned into Ritz
/// vectors (K diagonal). Returns the vectors and their Ritz frequencies [rad/s].
fn static_correction(
    phi: &DMatrix<f64>,
    lam: &[f64],
    n_keep: usize,
    loaded: &[usize],
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, Vec<f64>)> {
    let n = phi.nrows();
    let trunc = phi.columns(n_keep, n - n_keep);
    let inv: Vec<f64> = lam[n_keep..].iter().map(|l| if *l > 0.0 { 1.0 / l } else { 0.0 }).collect();
    let pt = DMatrix::from_fn(n - n_keep, loaded.len(), |j, c| trunc[(loaded[c], j)] * inv[j]);
    let s = trunc * pt;
    let gram = s.transpose() * m * &s;
    let eig = nalgebra::SymmetricEigen::new((&gram + gram.transpose()) * 0.5);
    let top = eig.eigenvalues.iter().copied().fold(0.0, f64::max);
    let keep: Vec<usize> = (0..gram.nrows()).filter(|&i| eig.eigenvalues[i] > 1e-10 * top).collect();
    let w = DMatrix::from_fn(n, keep.len(), |r, c| {
        let i = keep[c];
        (0..s.ncols()).map(|q| s[(r, q)] * eig.eigenvectors[(q, i)]).sum::<f64>() / eig.eigenvalues[i].sqrt()
    });
    let kw = w.transpose() * k * &w;
    let ritz = nalgebra::SymmetricEigen::new((&kw + kw.transpose()) * 0.5);
    let mut order: Vec<usize> = (0..keep.len()).collect();
    order.sort_by(|&a, &b| ritz.eigenvalues[a].total_cmp(&ritz.eigenvalues[b]));
    let q = DMatrix::from_fn(keep.len(), keep.len(), |r, c| ritz.eigenvectors[(r, order[c])]);
    let omegas = order.iter().map(|&i| ritz.eigenvalues[i].max(0.0).sqrt()).collect();
    if !q.iter().all(|v| v.is_finite()) {
        return Err(Error::Numerical("static correction vectors are not finite".into()));
    }
    Ok((w * q, omegas))
}
