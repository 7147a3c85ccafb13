//! Integration tests of the `timedomain` stage.

mod bench;
mod bridge;
mod bridge_cli;
mod bridge_signal;
mod coupled;
mod drag_strips;
mod front_door;
mod newmark;
mod radiation;
