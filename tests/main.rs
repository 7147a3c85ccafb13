//! All integration tests in one binary (linking once), one module per stage of the analysis.

mod support;

mod structure;
mod hydro;
mod waves;
mod frequency;
mod statistics;
mod timedomain;
mod calibrate;
mod report;
mod cli;
