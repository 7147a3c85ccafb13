//! Reports: result files written atomically ([`output`]; temporary files removed on SIGINT/SIGTERM
//! by [`interrupt`]), the SVG plotting layer ([`plot`]), the figures built from results
//! ([`figures`]), the Markdown comparisons with the paper ([`paper`]) and the result files of the
//! time-domain checks ([`timedomain`]).

pub mod figures;
pub mod interaction;
pub mod interrupt;
pub mod output;
pub mod paper;
pub mod plot;
pub mod timedomain;
