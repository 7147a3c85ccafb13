//! Constant modal damping ratio (`damping.structural_ratio`): each damped structural mode comes
//! out with exactly the ratio set, the modes stay uncoupled, modes above the count get none, the
//! fast (Woodbury) solve equals the dense solve, and bad settings are named errors.

use crate::support::common;
use floatbridge::C64;
use floatbridge::frequency::solve::{System, Workspace};
use floatbridge::hydro::PontoonHydro;
use floatbridge::model::ModelFile;
use floatbridge::numeric::eigen::generalized_symmetric;
use nalgebra::{DMatrix, DVector};

const MODAL: [&str; 4] = [
    "damping.mass_coefficient=0",
    "damping.stiffness_coefficient=0",
    "damping.structural_ratio=0.02",
    "damping.structural_modes=30",
];

#[test]
fn each_damped_structural_mode_has_the_ratio_set() {
    let bridge = common::default_bridge(&MODAL);
    let md = bridge.matrices.modal_damping.as_ref().expect("modal damping built");
    assert_eq!(md.n_modes(), 30);
    // The structural modes computed independently here (free DOFs, K = elastic + restoring).
    let free: Vec<usize> = (0..bridge.n_dof()).filter(|d| !bridge.fixed.contains(d)).collect();
    let pick = |a: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
    let (k, m) = (pick(&bridge.matrices.stiffness().to_dense()), pick(&bridge.matrices.mass.to_dense()));
    let c = pick(&bridge.matrices.damping_dense());
    let (lam, phi) = generalized_symmetric(&k, &m).unwrap();
    let first = lam.iter().position(|&l| l > 0.0).unwrap();
    let ratio = |n: usize| {
        let p = phi.column(n);
        (p.transpose() * &c * p)[0] / (2.0 * lam[n].sqrt() * (p.transpose() * &m * p)[0])
    };
    for n in first..first + 30 {
        assert!((ratio(n) - 0.02).abs() < 1e-6, "mode {n}: ratio {}", ratio(n));
    }
    // Above the count: no structural damping; between modes: no coupling.
    assert!(ratio(first + 30).abs() < 1e-6, "{}", ratio(first + 30));
    let cross = (phi.column(first).transpose() * &c * phi.column(first + 1))[0];
    assert!(cross.abs() < 1e-6 * 2.0 * 0.02 * lam[first + 1].sqrt(), "{cross}");
}

#[test]
fn the_fast_solve_with_modal_damping_equals_the_dense_solve() {
    let bridge = common::default_bridge(&MODAL);
    let hydro = PontoonHydro::load(&bridge).unwrap();
    let sys = System { bridge: &bridge, hydro: &hydro, responses: &[], extra_damping: None };
    let omega = 0.6;
    let sol = sys.solve_frequency_in(&mut Workspace::default(), omega).unwrap();
    let np6 = sol.pontoon.nrows();
    let f = DVector::<C64>::from_fn(np6, |r, _| C64::new(1.0 + (r % 7) as f64, 0.3 * (r % 3) as f64) * 1e3);
    let fast = &sol.pontoon * &f;
    let dense = sys.solve_dense(omega, &f).unwrap();
    let dofs: Vec<usize> = hydro.nodes.iter().flat_map(|&n| (0..6).map(move |r| 6 * n + r)).collect();
    let dense_p = DVector::from_iterator(np6, dofs.iter().map(|&d| dense[d]));
    assert!((&fast - &dense_p).norm() < 1e-8 * dense_p.norm(), "{} vs {}", (&fast - &dense_p).norm(), dense_p.norm());
    // And the damping matters: without it the response differs.
    let plain = common::default_bridge(&MODAL[..2]);
    let sys0 = System { bridge: &plain, hydro: &hydro, responses: &[], extra_damping: None };
    let u0 = &sys0.solve_frequency_in(&mut Workspace::default(), omega).unwrap().pontoon * &f;
    assert!((&u0 - &fast).norm() > 1e-6 * fast.norm());
}

#[test]
fn bad_modal_damping_settings_are_named_errors() {
    let load = |ov: &[&str]| {
        let ov: Vec<String> = ov.iter().map(|s| s.to_string()).collect();
        ModelFile::load(&common::default_model_path(), &ov).unwrap_err().to_string()
    };
    let e = load(&["damping.structural_ratio=0.02"]);
    assert!(e.contains("damping.structural_ratio") && e.contains("Rayleigh"), "{e}");
    let e = load(&[MODAL[0], MODAL[1], "damping.structural_ratio=1.5"]);
    assert!(e.contains("damping.structural_ratio"), "{e}");
    let e = load(&[MODAL[0], MODAL[1], "damping.structural_ratio=nan"]);
    assert!(e.contains("damping.structural_ratio"), "{e}");
    let e = load(&["damping.structural_modes=10"]);
    assert!(e.contains("damping.structural_modes"), "{e}");
    let e = load(&[MODAL[0], MODAL[1], MODAL[2], "damping.structural_modes=0"]);
    assert!(e.contains("damping.structural_modes"), "{e}");
}
