//! Integration tests of the `waves` stage.

mod current;
mod seastate;
mod spectrum;
mod spreading;
