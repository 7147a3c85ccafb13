//! Time-domain core: Cummins' equation (paper Eq. 1) integrated by Newmark-β, with the radiation
//! memory represented by fitted state-space models.
//!
//! Pipeline on generic inputs (no dependence on the FE model or the hydrodynamic reader):
//! 1. [`RadiationData`]: A(ω), B(ω) (and A∞ if known) of the n_b body DOFs.
//! 2. [`retardation_functions`] → k(t) (paper Eq. 2, e^{+iωt} convention) and
//!    [`kramers_kronig`] → consistency per term and A∞ when not given.
//! 3. [`RadiationModel::fit`] → stable rational fits of K_ij(iω) = B_ij + iω(A_ij − A∞_ij),
//!    discretised to a [`MemoryStepper`] in O(states) per step; for a coupled multi-body
//!    database [`RadiationModel::fit_matrix`] instead fits the whole matrix K(iω) with common
//!    poles ([`matrixfit`], data from [`fitdata::prepare_coupled`]), O(states × n_b) per step.
//! 4. [`Simulator`] (Newmark-β, effective matrix factorised once) with body map, loads
//!    ([`BodyLoads`]), ramp and sampled responses; [`decay_test`] for natural period and damping.
//!
//! Units: kN, t, m, s, rad inside. Complex amplitudes multiply e^{+iωt}.

pub mod bridge;
pub mod data;
pub mod decay;
mod filon;
pub mod fitdata;
pub mod matrixfit;
pub mod newmark;
pub mod retardation;
pub mod signal;
pub mod statespace;
pub mod synthesis;
mod vecfit;

pub use data::RadiationData;
pub use decay::{DecayEstimate, decay_test, estimate_decay};
pub use newmark::{
    BodyLoads, Bodies, HarmonicLoad, NewmarkParams, NoLoads, Output, RunOptions, Simulator, State, StructuralSystem,
    ramp,
};
pub use matrixfit::{MatrixFitError, MatrixFitOptions, MatrixMemory};
pub use retardation::{KkCheck, KkTerm, Retardation, RetardationOptions, Tail, kramers_kronig, retardation_functions};
pub use statespace::{FitOptions, KernelFit, MemoryStepper, RadiationModel};
