//! Reports: result files written atomically ([`output`]), the SVG plotting layer ([`plot`]), the
//! figures built from results ([`figures`]) and the Markdown comparisons with the paper
//! ([`paper`]).

pub mod figures;
pub mod interaction;
pub mod output;
pub mod paper;
pub mod plot;
