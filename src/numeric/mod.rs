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
//! ([`eigen`]). Until December 2026 faer did those eigenproblems, with a copy `DMatrix` →
//! `faer::Mat` each way. Measured on the 2-core EPYC (loaded by two other builds, ratios from one
//! run, `floatbridge modes`): with nalgebra and the per-mode full-size confirmation done by one
//! shifted LU and inverse iteration instead of a full eigen solve, 2.7–3.1 s against faer's
//! 4.9–6.5 s; `modes --a-inf-only` (the calibration loop's path, no confirmation) 1.9–2.3 s
//! against 1.6–2.6 s. nalgebra's generic code has no run-time dispatch, so its results are the
//! same bits on every CPU. The complex products are neither library's: [`cgemm`] fixes the
//! summation order that general GEMMs do not (see its module doc).

pub mod blocktri;
pub mod cgemm;
pub mod dense;
pub mod eigen;
pub mod quadrature;
pub mod simd;

pub use quadrature::quadrature_weights;
