//! Integration tests of the `statistics` stage.

mod current_excitation;
mod drag;
mod drag_strips;
mod irregular_bridge;
mod mirror;
mod pontoon_timedomain;
mod spectral;
