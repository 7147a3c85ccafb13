//! The generic time-domain core: radiation data, retardation functions and Kramers–Kronig
//! checks, rational (vector) fits of the memory and their state-space realisation, the Newmark-β
//! simulator and the decay-test estimator. Nothing here knows the bridge.

pub mod data;
pub mod decay;
pub(crate) mod filon;
pub mod matrixfit;
pub mod newmark;
pub mod retardation;
pub mod signal;
pub mod statespace;
mod vecfit;

pub use data::RadiationData;
pub use decay::{DecayEstimate, decay_test, estimate_decay};
pub use matrixfit::{MatrixFitError, MatrixFitOptions, MatrixMemory};
pub use newmark::{
    Bodies, BodyLoads, HarmonicLoad, NewmarkParams, NoLoads, Output, RunOptions, Simulator, State, StructuralSystem,
    ramp,
};
pub use retardation::{KkCheck, KkTerm, Retardation, RetardationOptions, Tail, kramers_kronig, retardation_functions};
pub use statespace::{FitOptions, KernelFit, MemoryStepper, RadiationModel};
