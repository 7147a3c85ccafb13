//! Integration tests of the `cli` stage.

mod errors;
mod formats;
