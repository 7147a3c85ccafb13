//! Numerical building blocks with no physics in them: the block-tridiagonal complex LU of the
//! girder chain ([`blocktri`]) and the one frequency quadrature rule ([`quadrature`]).

pub mod blocktri;
pub mod quadrature;

pub use quadrature::quadrature_weights;
