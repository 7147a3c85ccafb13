//! Integration tests of the `structure` stage.

mod analytic;
mod end_support;
mod hydrostatics_free_pontoon;
mod statics;
