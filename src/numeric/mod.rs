//! Numerical building blocks with no physics in them: the block-tridiagonal complex LU of the
//! girder chain ([`blocktri`]), dense complex products and solves ([`dense`]) and the one frequency quadrature rule ([`quadrature`]).

pub mod blocktri;
pub mod dense;
pub mod quadrature;

pub use quadrature::quadrature_weights;
