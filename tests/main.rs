//! All integration tests in one binary (linking once), one module per stage of the analysis.

mod support;

mod calibrate;
mod cli;
mod frequency;
mod hydro;
mod reliability;
mod report;
mod statistics;
mod structure;
mod timedomain;
mod waves;
