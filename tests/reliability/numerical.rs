//! No NaN result: a singular or ill-conditioned system is a named numerical error, found by the
//! pivot check of the block LU (`floatbridge::numeric::blocktri::MAX_PIVOT_CONDITION`).

use floatbridge::numeric::blocktri::{BlockLu, BlockTridiag, MAX_PIVOT_CONDITION};
use floatbridge::{C64, Error};
use nalgebra::{DMatrix, Matrix6};

/// A free-free chain of `n` nodes joined by springs k (no support, no ground spring unless
/// `ground` > 0 at node 0): K of a girder with its end springs and supports removed.
fn chain(n: usize, k: f64, ground: f64) -> BlockTridiag<f64> {
    let mut a = BlockTridiag::<f64>::zeros(n);
    let kb = Matrix6::<f64>::from_diagonal_element(k);
    for i in 0..n - 1 {
        a.diag[i] += kb;
        a.diag[i + 1] += kb;
        a.upper[i] -= kb;
        a.lower[i] -= kb;
    }
    a.diag[0] += Matrix6::from_diagonal_element(ground);
    a
}

fn identity_mass(n: usize) -> BlockTridiag<f64> {
    let mut m = BlockTridiag::<f64>::zeros(n);
    for d in &mut m.diag {
        *d = Matrix6::identity();
    }
    m
}

fn system(k: &BlockTridiag<f64>, m: &BlockTridiag<f64>, omega: f64, zeta_k: f64) -> BlockTridiag<C64> {
    BlockTridiag::<C64>::combine(&[(k, C64::new(1.0, omega * zeta_k)), (m, C64::new(-omega * omega, 0.0))])
}

#[track_caller]
fn numerical_error(r: floatbridge::Result<BlockLu<C64>>, words: &[&str]) {
    match r {
        Err(Error::Numerical(m)) => {
            for w in words {
                assert!(m.contains(w), "`{m}` lacks `{w}`");
            }
        }
        Err(e) => panic!("expected a numerical error, got {e}"),
        Ok(lu) => panic!("singular system accepted (pivot condition {:.2e})", lu.pivot_condition()),
    }
}

#[test]
fn free_free_structure_at_zero_frequency_is_a_named_error() {
    let (k, m) = (chain(8, 1e6, 0.0), identity_mass(8));
    // ω = 0 exactly: the rigid-body motion makes the last pivot block exactly singular.
    numerical_error(BlockLu::factor(&system(&k, &m, 0.0, 0.0)), &["singular pivot block", "node 7"]);
    // ω → 0: not exactly singular, but the pivot keeps only ~1e-14 of the stiffness scale.
    numerical_error(BlockLu::factor(&system(&k, &m, 1e-5, 0.0)), &["ill-conditioned", "node 7", "condition"]);
    // At a real frequency the same structure is fine (inertia carries the load).
    let lu = BlockLu::factor(&system(&k, &m, 0.5, 0.0)).unwrap();
    assert!(lu.pivot_condition() < MAX_PIVOT_CONDITION);
}

#[test]
fn undamped_resonance_on_the_grid_is_a_named_error_and_damping_cures_it() {
    let (k, m) = (chain(6, 1e6, 3e5), identity_mass(6));
    let dense = k.to_dense();
    let lam = nalgebra::SymmetricEigen::new(dense.clone()).eigenvalues.min();
    let omega = lam.sqrt();
    numerical_error(BlockLu::factor(&system(&k, &m, omega, 0.0)), &["ill-conditioned", "undamped resonance"]);
    // With 1 % stiffness-proportional damping at that frequency the solve is well posed and
    // matches the dense solve.
    let s = system(&k, &m, omega, 0.02 / omega);
    let lu = BlockLu::factor(&s).unwrap();
    let b = DMatrix::<C64>::from_fn(36, 1, |r, _| C64::new(1.0 + r as f64, 0.0));
    let mut x = b.clone();
    lu.solve_in_place(&mut x);
    assert!(x.iter().all(|v| v.re.is_finite() && v.im.is_finite()));
    assert!((s.to_dense() * &x - &b).norm() < 1e-8 * b.norm());
}
