//! floatbridge — frequency-domain stochastic response analyser for hydroelastic floating
//! structures.
//!
//! Units throughout: kN, tonne, m, s (so accelerations in m/s², moments in kN·m, mass inertia in
//! tonne·m²). Angles are degrees at every interface (input files, CLI, outputs) and radians inside.
//! Time convention: complex amplitudes multiply e^{+iωt} (WAMIT convention); wave directions are
//! the direction of propagation ("towards"), counter-clockwise from global +X.
//!
//! Data flows one way: model files ([`model`]) → structural and hydrodynamic matrices
//! ([`fem`], [`hydro`]) → transfer functions ([`solve`]) → responses ([`response`]) →
//! statistics ([`stochastic`]) → reports.

pub mod error;
pub mod output;
pub mod plot;
pub mod hydro;
pub mod waves;
pub mod stochastic;
pub mod timedomain;

pub use error::{Error, Result};

/// Complex double used for all frequency-domain quantities.
pub type C64 = num_complex::Complex64;
pub mod model;
pub mod fem;
pub mod statics;
pub mod modal;
pub mod layout;
pub mod response;
pub mod solve;
pub mod irregular;
pub mod figures;
pub mod report;
pub mod calibrate;
