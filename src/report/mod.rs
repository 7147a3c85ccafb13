//! Reports: result files written atomically ([`output`], on top of [`crate::io::atomic`];
//! temporary files removed on SIGINT/SIGTERM by [`crate::io::interrupt`]), result tables
//! streamed as CSV or Parquet ([`table`], the transfer-function table in [`transfer`], the
//! irregular-sea tables in [`sea_response`]), the SVG plotting layer ([`plot`]), the figures
//! built from results ([`figures`]), the Markdown comparisons with the paper ([`paper`], and
//! test 532 against test 530 in [`test_pairs`]), the
//! result files of the time-domain checks ([`timedomain`]) and the wall-time/peak-memory
//! measurement of a child run ([`measure`]).

pub mod dof_figure;
pub mod figures;
pub mod interaction;
pub use crate::io::interrupt;
pub mod measure;
pub mod output;
pub mod paper;
pub mod plot;
pub mod reproduce;
pub mod schemas;
pub mod sea_response;
pub mod table;
pub mod test_pairs;
pub mod timedomain;
pub mod transfer;
