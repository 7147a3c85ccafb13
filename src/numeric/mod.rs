//! Numerical building blocks with no physics in them: the block-tridiagonal complex LU of the
//! girder chain ([`blocktri`]), a complex matrix product with a fixed summation order
//! ([`cgemm`]), the dense products and solves of the interaction ([`dense`]), the choice of SIMD
//! build and why it changes no result ([`simd`]), the one frequency quadrature rule
//! ([`quadrature`]) and the dense eigenproblems ([`eigen`]).
//!
//! **One dense library: nalgebra.** It holds every matrix of the model: the fixed-size 3 × 3
//! rotations and 6 × 6 / 12 × 12 element, pontoon and rigid-link blocks (stack-allocated
//! `SMatrix`, no heap traffic in the per-frequency loops), the dense `DMatrix` of the FE assembly,
//! the small dense LU of the interaction ([`dense`]) and the eigenproblems of the modal analysis
//! ([`eigen`]). nalgebra's generic code has no run-time dispatch, so its results are the same
//! bits on every CPU. The complex products are neither library's: [`cgemm`] fixes the summation
//! order that general GEMMs do not (see its module doc).
//!
//! Until December 2026 faer did the two large eigenproblems, with a copy `DMatrix` → `faer::Mat`
//! each way. What made one library affordable (measured on the 2-core AMD EPYC VM, one run each,
//! one after the other):
//! - the per-mode full-size confirmation is one shifted LU and inverse iteration
//!   ([`eigen::nearest_generalized_symmetric`]) instead of a full eigen solve;
//! - the damped poles are found by Rayleigh-quotient iteration on the reduced quadratic
//!   eigenproblem ([`eigen::nearest_quadratic`], [`crate::frequency::poles`]), one small complex
//!   LU per step, instead of the real Schur form of the 120 × 120 state matrix at every step of
//!   the frequency iteration; nalgebra's unblocked Schur took 21 % of the calibration loop.
//!
//! `calibrate --measured validation/measured/table5_periods.csv --effects
//! girder_bending_stiffness,pontoon_added_mass`: faer 45.1 s; nalgebra with the Schur poles
//! 80.6 s (× 1.79); nalgebra with the local poles 45.0 s (× 1.00). `floatbridge modes`: 2.03 s
//! (faer) against 1.77 s.

pub mod blocktri;
pub mod cgemm;
pub mod dense;
pub mod eigen;
pub mod quadrature;
pub mod simd;

pub use quadrature::quadrature_weights;
