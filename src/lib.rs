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
//! [`numeric`] (block-tridiagonal LU, quadrature), [`frames`] (rotations, rigid offsets) and
//! [`io`] (atomic file writes, clean interruption) sit below every stage; [`analysis`] sits above them all.
//!
//! # Front door
//! [`Analysis`] holds a model, its pontoon hydrodynamics and the sea states; each analysis is one
//! method with an option struct:
//!
//! ```
//! use floatbridge::Analysis;
//! use floatbridge::analysis::{ModeOptions, RaoOptions};
//!
//! // The paper's bridge (inputs/bridge.toml) and sea states (Table 4).
//! let bridge = Analysis::paper_bridge()?;
//!
//! // RAOs of the paper's quantities at two periods, beam sea (−90°).
//! let opts = RaoOptions { periods: vec![6.0, 10.0], directions_deg: vec![-90.0], ..Default::default() };
//! let raos = bridge.raos(&opts)?;
//! let sway = raos.responses.iter().position(|r| r.quantity.name() == "YG" && r.position == "Pos3").unwrap();
//! let at_10s = raos.transfer.values[1][(sway, 0)].norm();
//! assert!(at_10s > 0.1, "near the Y2 mode the mid-span sway exceeds 0.1 m per m of wave");
//!
//! // The first natural mode is the horizontal Y2 near 10 s.
//! let modes = bridge.modes(&ModeOptions { n_modes: 3, ..Default::default() })?;
//! assert!((9.0..11.0).contains(&modes[0].damped_period));
//! # Ok::<(), floatbridge::Error>(())
//! ```

#![warn(missing_docs)]

pub mod analysis;
pub mod error;
pub mod frames;
pub mod io;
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

pub use analysis::Analysis;
pub use error::{Error, Result};

/// Complex double used for all frequency-domain quantities.
pub type C64 = num_complex::Complex64;
