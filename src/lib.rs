//! floatbridge — frequency-domain stochastic response analyser for hydroelastic floating
//! structures.
//!
//! Units throughout: kN, tonne, m, s (so accelerations in m/s², moments in kN·m, mass inertia in
//! tonne·m²). Angles are degrees at every interface (input files, CLI, outputs) and radians inside.
//! Time convention: complex amplitudes multiply e^{+iωt} (WAMIT convention); wave directions are
//! the direction of propagation ("towards"), counter-clockwise from global +X.
//!
//! # Stages
//! The modules are the stages of the analysis, each using only the ones before it:
//! 1. [`model`]: model files (TOML) and their validation;
//! 2. [`structure`]: the FE model of the girder with pontoons, statics and the mass balance;
//!    [`hydro`]: the pontoon hydrodynamic databases and their transformation to the bridge;
//!    [`waves`]: dispersion, spectra, spreading, current;
//! 3. [`frequency`]: transfer functions, response quantities, modal analysis;
//! 4. [`statistics`]: response spectra and statistics in irregular seas, drag linearisation;
//! 5. [`timedomain`]: Cummins-equation cross-checks;
//! 6. [`calibrate`]: the loop with measured data;
//! 7. [`report`]: result files, figures and the validation reports.
//!
//! [`numeric`] (block-tridiagonal LU, quadrature) and [`frames`] (rotations, rigid offsets) sit
//! below every stage.

pub mod error;
pub mod frames;
pub mod numeric;

pub mod model;

pub mod hydro;
pub mod structure;
pub mod waves;

pub mod frequency;

pub mod statistics;

pub mod timedomain;

pub mod calibrate;

pub mod report;

pub use error::{Error, Result};

/// Complex double used for all frequency-domain quantities.
pub type C64 = num_complex::Complex64;
