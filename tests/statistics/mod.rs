//! Integration tests of the `statistics` stage.

mod drag;
mod drag_strips;
mod irregular_bridge;
mod mirror;
mod pontoon_timedomain;
mod spectral;
