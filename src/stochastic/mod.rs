//! Stochastic response mathematics: the frequency quadrature, spectral statistics and statistical
//! linearisation of quadratic drag. One-sided spectra in angular frequency throughout.

pub mod drag;
pub mod quadrature;
pub mod spectral;

pub use drag::{linearise_drag, mean_abs, mean_signed_square, LinearisedDrag, PontoonDrag};
pub use quadrature::quadrature_weights;
pub use spectral::{
    expected_max_asymptotic, expected_max_rayleigh, relative_std_sampling_error, spectral_moment, ResponseStats,
};
