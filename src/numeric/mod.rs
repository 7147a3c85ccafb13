//! Numerical building blocks with no physics in them: the block-tridiagonal complex LU of the
//! girder chain ([`blocktri`]), a complex matrix product with a fixed summation order
//! ([`cgemm`]), the dense products and solves of the interaction ([`dense`]), the choice of SIMD
//! build and why it changes no result ([`simd`]), and the one frequency quadrature rule
//! ([`quadrature`]).

pub mod blocktri;
pub mod cgemm;
pub mod dense;
pub mod quadrature;
pub mod simd;

pub use quadrature::quadrature_weights;
