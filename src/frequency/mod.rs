//! Frequency domain: transfer functions of the hydroelastic system ([`solve`]), the response
//! quantities in girder axes ([`response`]) and the modal analysis with frequency-dependent added
//! mass ([`modal`]).

pub mod modal;
pub mod poles;
pub mod response;
pub mod solve;
pub mod structural_modal;
