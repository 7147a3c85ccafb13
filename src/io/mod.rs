//! Files below every stage: atomic writes ([`atomic`]) and the removal of their temporary files
//! on SIGINT/SIGTERM ([`interrupt`]). Any stage that writes a file (the hydrodynamic database
//! writer as well as the reports) uses these, so none has to reach up into [`crate::report`].

pub mod atomic;
pub mod interrupt;
