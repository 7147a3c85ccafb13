//! The bridge in the time domain: radiation data of the pontoons prepared for the memory fit
//! ([`fitdata`]), the modally reduced bridge and its simulation driver ([`reduced`]), and the
//! synthesis of wave loads and kinematics ([`synthesis`]).

pub mod fitdata;
pub mod reduced;
pub mod synthesis;
