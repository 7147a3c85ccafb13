//! Integration tests of the `frequency` stage.

mod pinned_modes;
mod shared_hydro;
mod solve_frequency;
