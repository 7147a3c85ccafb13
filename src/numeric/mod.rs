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
//! the eigenvectors), O(n²) against the O(n³) solve. Replacing either library means moving
//! those eigenproblems to nalgebra's unblocked solvers, or every fixed-size block to faer's
//! heap-allocated matrices; neither was judged cheap (not measured). The complex products are neither: [`cgemm`] fixes the summation order that
//! faer's GEMM does not (see its module doc).

pub mod blocktri;
pub mod cgemm;
pub mod dense;
pub mod quadrature;
pub mod simd;

pub use quadrature::quadrature_weights;
