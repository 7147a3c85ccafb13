//! Numerical building blocks with no physics in them: the block-tridiagonal complex LU of the
//! girder chain ([`blocktri`]), a complex matrix product with a fixed summation order
//! ([`cgemm`]), the dense products and solves of the interaction ([`dense`]), the choice of SIMD
//! build and why it changes no result ([`simd`]), and the one frequency quadrature rule
//! ([`quadrature`]).
//!
//! **nalgebra and faer.** Both are used, each for what it does best, and they never run on the
//! same data in one loop:
//! - nalgebra holds every matrix of the model: the fixed-size 3 × 3 rotations and 6 × 6 / 12 × 12
//!   element, pontoon and rigid-link blocks (stack-allocated `SMatrix`, no heap traffic in the
//!   per-frequency loops), the dense `DMatrix` of the FE assembly, and the small dense LU of the
//!   interaction ([`dense`]);
//! - faer does only the eigenproblems of the modal analysis in [`crate::frequency::modal`]: the
//!   generalised symmetric one of the whole girder (Cholesky of M, triangular solves,
//!   self-adjoint eigensolver) and the general eigenproblem of the frequency-dependent poles,
//!   the two dense O(n³) factorisations of the size of the FE model, where faer's blocked
//!   algorithms are the reason to have it.
//!
//! The copy between them is one `DMatrix` → `faer::Mat` conversion per eigenproblem (and back for
//! the eigenvectors), O(n²) against the O(n³) solve. The complex products are neither: [`cgemm`]
//! fixes the summation order that faer's GEMM does not (see its module doc).
//!
//! **Why not nalgebra alone (measured, December 2026).** A branch moved both eigenproblems to
//! nalgebra (Cholesky + `SymmetricEigen`, real Schur for the poles with eigenvectors by inverse
//! iteration, and the per-mode full-size confirmation by one shifted LU + inverse iteration
//! instead of a full solve). On the 2-core EPYC, timed alternately with the faer build while
//! another job ran: `floatbridge modes` was faster (2.7–3.1 s against 4.9–6.5 s, thanks to the
//! inverse-iteration confirmation), but the calibration loop's path was slower — `calibrate` on
//! the Table 5 periods with two candidate effects took 232 s against 136 s (× 1.7), the time
//! going to nalgebra's unblocked Schur iteration (25 % of a `modes --a-inf-only` profile) and
//! symmetric tridiagonalisation; the integration tests, which run the loop many times, had
//! finished 84 of 223 after about 20 min (the whole binary takes 6–9 min with faer). It was
//! reverted (commit 334af86 keeps it). Periods differed by up to 4e-7 relative (the
//! per-mode iteration's tolerance), and the damped poles of the coupled database by up to
//! 0.2 % (Z1 6.408 → 6.393 s): their fixed-point iteration and pole choice are sensitive to
//! the mode shape at that level, which is worth knowing whichever solver is used.

pub mod blocktri;
pub mod cgemm;
pub mod dense;
pub mod quadrature;
pub mod simd;

pub use quadrature::quadrature_weights;
