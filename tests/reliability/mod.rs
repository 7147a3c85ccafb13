//! Reliability: every bad input gives an `Error` (never a panic, a hang or a huge allocation),
//! no NaN is written, results are reproducible bit for bit, interrupted runs lose nothing.

mod cli_inputs;
mod corpus;
mod determinism;
mod fuzz;
mod interrupt;
mod modal_damping;
mod modes;
mod numerical;
mod record_size;
