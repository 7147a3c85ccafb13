//! Statistics of the response in irregular seas: the bridge's response spectra and statistics
//! ([`sea_response`]), spectral statistics and expected maxima ([`spectral`]) and the statistical
//! linearisation of quadratic drag ([`drag`]). One-sided spectra in angular frequency throughout.

pub mod drag;
pub mod sea_response;
pub mod spectral;

pub use drag::{LinearisedDrag, PontoonDrag, linearise_drag, mean_abs, mean_signed_square};
pub use spectral::{
    ResponseStats, expected_max_asymptotic, expected_max_rayleigh, relative_std_sampling_error, spectral_moment,
};
