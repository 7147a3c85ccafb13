//! Waves: dispersion, spectra, directional spreading, sea states and current.

pub mod dispersion;

pub use dispersion::{wave_number, Depth};
