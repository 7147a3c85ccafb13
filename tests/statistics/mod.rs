//! Integration tests of the `statistics` stage.

mod drag;
mod drag_strips;
mod irregular_bridge;
mod pontoon_timedomain;
mod spectral;
