//! Integration tests of the `hydro` stage.

mod interaction;
mod interpolation;
mod pontoon;
mod transform;
mod wamit_errors;
mod wamit_roundtrip;
