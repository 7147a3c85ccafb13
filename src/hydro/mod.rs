//! Hydrodynamic coefficients of floating bodies: the WAMIT-format database reader/writer
//! ([`wamit`]), the [`HydroDatabase`] with interpolation in frequency and heading
//! ([`database`]), and the transformation to the bridge ([`transform`]).
//!
//! # Conventions (binding for the whole crate)
//! - **Time factor e^{+iωt}** (WAMIT's): a complex amplitude X means Re{X e^{iωt}}. Sources using
//!   e^{−iωt} (Capytaine, NEMOH) must be conjugated before they are written as WAMIT files.
//! - **Wave direction "towards"**: θ is the direction of propagation, counter-clockwise from the
//!   global +X axis; the incident wave is η = Re{a exp(i(ωt − k x cos θ − k y sin θ))}, so a
//!   body at (x, y) sees the crest later than the origin, by the phase factor
//!   exp(−i k (x cos θ + y sin θ)) ([`transform::wave_phase`]).
//! - **Body axes**: origin at the water-plane centre P (on the mean water level), z up; x_b at
//!   heading ψ counter-clockwise from global +X. The relative heading is β = θ − ψ, also
//!   "towards", measured from x_b (WAMIT's BETA).
//! - **Modes** 1..6 = surge, sway, heave (translations of P along x_b, y_b, z), roll, pitch, yaw
//!   (rotations about x_b, y_b, z); body b of a multi-body database owns modes 6(b−1)+1..6b.
//!   A matrix term M[(i, j)] is the force in mode i due to unit motion in mode j.
//! - **Excitation** X(ω, β) per metre of wave amplitude, with the phase relative to the incident
//!   crest at the body-axes origin (at the global origin after [`transform::global_excitation`]).
//! - **Rotation** to global axes: v_global = T v_body with T = blockdiag(R(ψ), R(ψ)); matrices
//!   M_global = T M_body Tᵀ.
//! - **Shift** from P to a structural node N with the rigid offset r = P − N: x_P = T_r x_N,
//!   `T_r = [[I, −[r]×], [0, I]]` (u_P = u_N + θ × r); matrices M_N = T_rᵀ M_P T_r, forces
//!   F_N = T_rᵀ F_P (M_N = M_P + r × F).
//! - **Units**: t, kN, m, s; A [t, t·m, t·m²], B [kN·s/m, kN·s, kN·m·s], C [kN/m, kN, kN·m/rad],
//!   X [kN/m, kN·m/m]; angles in radians in the code, degrees in the files.

pub mod database;
pub mod drag;
pub mod interaction;
mod interp;
pub mod pontoons;
pub mod props;
pub mod transform;
pub mod wamit;

pub use database::{ExcitationAtOmega, ExcitationTable, HeadingWeights, HydroData, HydroDatabase, RadiationPoint};
pub use pontoons::{DirectionPlan, InteractionAtOmega, PontoonExcitation, PontoonHydro, Radiation};
pub use props::PontoonProps;
pub use transform::BodyPose;
pub use wamit::{FirstColumn, Scaling, WamitConvention};
