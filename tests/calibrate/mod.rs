//! Integration tests of the `calibrate` stage.

mod cli;
mod damping;
mod direction;
mod fit_grid;
mod gauges;
mod measured;
mod nominal;
mod pontoon;
