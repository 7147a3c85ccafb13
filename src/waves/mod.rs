//! Waves: dispersion, spectra, directional spreading, sea states and current.
//!
//! Conventions: ω [rad/s] is the earth-fixed angular frequency; θ [rad inside, deg in files] is the
//! propagation direction, counter-clockwise from global +X; the incident wave is
//! η = Re{a exp(i(ωt − k x cosθ − k y sinθ))}.

pub mod current;
pub mod dispersion;
pub mod phase;
pub mod seastate;
pub mod spectrum;
pub mod spreading;

pub use crate::numeric::quadrature_weights;
pub use current::{Current, encounter_frequency, intrinsic_frequency, particle_velocity, wave_number_in_current};
pub use dispersion::{Depth, wave_number};
pub use seastate::{SeaState, SeaStates, SpreadingSpec};
pub use spectrum::Spectrum;
pub use spreading::{DirectionWeight, Spreading};
