//! Integration tests of the `frequency` stage.

mod solve_frequency;
