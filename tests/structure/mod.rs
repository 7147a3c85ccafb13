//! Integration tests of the `structure` stage.

mod analytic;
mod hydrostatics_free_pontoon;
mod statics;
