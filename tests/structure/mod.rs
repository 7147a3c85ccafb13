//! Integration tests of the `structure` stage.

mod analytic;
mod end_support;
mod end_torsion;
mod hydrostatics_free_pontoon;
mod statics;
