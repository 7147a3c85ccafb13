//! Integration tests of the `frequency` stage.

mod shared_hydro;
mod solve_frequency;
