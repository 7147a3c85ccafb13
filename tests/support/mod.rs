//! Fixtures shared by the integration tests: the default model and small analytic models
//! ([`common`]), synthetic hydrodynamic databases ([`hydro`]) and the calibration set-ups
//! ([`calibrate`]).
#![allow(dead_code)]

pub mod calibrate;
pub mod common;
pub mod hydro;
