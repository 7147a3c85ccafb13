//! Time domain: Cummins' equation (paper Eq. 1) integrated by Newmark-β, with the radiation
//! memory represented by fitted state-space models.
//!
//! Three rooms. [`core`] works on generic inputs (no dependence on the FE model or the hydrodynamic
//! reader); [`bridge`] builds the reduced bridge from the FE model and the pontoon databases,
//! synthesises the wave loads and drives the simulation; [`verify`] compares simulations with the
//! frequency domain (regular wave vs RAO, sea state vs spectral analysis, decay vs modal analysis).
//!
//! Pipeline of [`core`]:
//! 1. [`RadiationData`]: A(ω), B(ω) (and A∞ if known) of the n_b body DOFs.
//! 2. [`retardation_functions`] → k(t) (paper Eq. 2, e^{+iωt} convention) and
//!    [`kramers_kronig`] → consistency per term and A∞ when not given.
//! 3. [`RadiationModel::fit`] → stable rational fits of K_ij(iω) = B_ij + iω(A_ij − A∞_ij),
//!    discretised to a [`MemoryStepper`] in O(states) per step; for a coupled multi-body
//!    database [`RadiationModel::fit_matrix`] instead fits the whole matrix K(iω) with common
//!    poles ([`core::matrixfit`], data from
//!    [`fitdata::prepare_coupled`](crate::timedomain::bridge::fitdata::prepare_coupled)),
//!    O(states × n_b) per step.
//! 4. [`Simulator`] (Newmark-β, effective matrix factorised once) with body map, loads
//!    ([`BodyLoads`]), ramp and sampled responses; [`decay_test`] for natural period and damping.
//!
//! Units: kN, t, m, s, rad inside. Complex amplitudes multiply e^{+iωt}.

pub mod bridge;
pub mod core;
pub mod verify;

pub use self::core::{
    Bodies, BodyLoads, DecayEstimate, FitOptions, HarmonicLoad, KernelFit, KkCheck, KkTerm, MatrixFitError,
    MatrixFitOptions, MatrixMemory, MemoryStepper, NewmarkParams, NoLoads, Output, RadiationData, RadiationModel,
    Retardation, RetardationOptions, RunOptions, Simulator, State, StructuralSystem, Tail, decay_test, estimate_decay,
    kramers_kronig, ramp, retardation_functions,
};
