//! Integration tests of the `calibrate` stage.

mod cli;
mod committed;
mod conflicts;
mod current;
mod curvature;
mod damping;
mod direction;
mod drag;
mod end_torsion;
mod fit_grid;
mod gauges;
mod layout;
mod measured;
mod nominal;
mod pairs;
mod peaks;
mod pontoon;
mod quasi;
