//! The bridge in the time domain: radiation data of the pontoons prepared for the memory fit
//! ([`fitdata`]), the modally reduced bridge ([`reduced`]), the synthesis of wave loads and
//! kinematics ([`synthesis`]), the loads on the pontoon bodies ([`loads`]) and the simulation
//! driver ([`driver`]). Each file uses only the ones before it in this list.

pub mod driver;
pub mod fitdata;
pub mod loads;
pub mod reduced;
pub mod synthesis;
