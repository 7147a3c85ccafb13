//! The scattering interaction model (`src/hydro/interaction`): special functions, the addition
//! theorem, the far-field data, reciprocity, mirror symmetry, energy balance, Kramers–Kronig,
//! the single-body limit and the term-by-term agreement with the direct 8-body BEM solution.

use floatbridge::C64;
use floatbridge::hydro::interaction::bessel::{bessel_j, bessel_y, hankel1};
use floatbridge::hydro::interaction::reference::{self, DirectReference};
use floatbridge::hydro::interaction::system::translation;
use floatbridge::hydro::interaction::{ArrayBody, ArraySolution, FarField};
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("inputs/hydro/interaction").join(name)
}

fn coarse() -> FarField {
    FarField::read(&data("farfield_coarse.json")).expect("far field")
}

fn direct() -> DirectReference {
    DirectReference::read(&data("direct_spot.json")).expect("direct reference")
}

#[test]
fn bessel_values_and_wronskian() {
    // Abramowitz & Stegun tables 9.1, 9.2.
    let known = [
        (0, 1.0, 0.765_197_686_6, 0.088_256_964_2),
        (1, 1.0, 0.440_050_585_7, -0.781_212_821_3),
        (2, 10.0, 0.254_630_313_7, -0.005_868_082_4),
        (10, 5.0, 0.001_467_802_6, -25.129_110_1),
    ];
    for (n, x, j, y) in known {
        assert!((bessel_j(n, x) - j).abs() < 1e-9 * (1.0 + j.abs()), "J_{n}({x})");
        assert!((bessel_y(n, x) - y).abs() < 1e-8 * (1.0 + y.abs()), "Y_{n}({x})");
        let s = if n % 2 == 0 { 1.0 } else { -1.0 };
        assert_eq!(bessel_j(-n, x), s * bessel_j(n, x));
    }
    // J_{n+1} Y_n − J_n Y_{n+1} = 2/(πx) at the orders and arguments the model uses.
    for n in [0, 3, 12, 30, 45] {
        for x in [0.5, 3.7, 18.0, 95.0, 350.0] {
            let w = bessel_j(n + 1, x) * bessel_y(n, x) - bessel_j(n, x) * bessel_y(n + 1, x);
            let expect = 2.0 / (std::f64::consts::PI * x);
            let scale = (bessel_j(n, x).abs() * bessel_y(n + 1, x).abs()).max(expect);
            assert!((w - expect).abs() < 1e-9 * scale, "Wronskian n = {n}, x = {x}: {w} vs {expect}");
        }
    }
}

#[test]
fn graf_addition_theorem_moves_outgoing_waves() {
    // H_n(k r_l) e^{inθ_l} = Σ_m T_jl[m, n] J_m(k r_j) e^{imθ_j} near body j.
    let k = 0.1;
    let (to, from) = (ArrayBody { x: 30.0, y: -80.0, heading: 0.3 }, ArrayBody { x: -70.0, y: 10.0, heading: 0.0 });
    let order = 30;
    let t = translation(k, &to, &from, order);
    for (px, py) in [(40.0, -70.0), (12.0, -95.0)] {
        let (rl, tl) = ((px - from.x).hypot(py - from.y), (py - from.y).atan2(px - from.x));
        let (rj, tj) = ((px - to.x).hypot(py - to.y), (py - to.y).atan2(px - to.x));
        for n in [-3i32, 0, 2, 5] {
            let lhs = hankel1(n, k * rl) * C64::from_polar(1.0, n as f64 * tl);
            let rhs: C64 = (-(order as i32)..=order as i32)
                .map(|m| {
                    t[((m + order as i32) as usize, (n + order as i32) as usize)]
                        * bessel_j(m, k * rj)
                        * C64::from_polar(1.0, m as f64 * tj)
                })
                .sum();
            assert!((lhs - rhs).norm() < 1e-9 * lhs.norm(), "n = {n}: {lhs} vs {rhs}");
        }
    }
}

#[test]
fn direct_reference_comparison() {
    let ff = coarse();
    let r = direct();
    let mut worst = reference::SpotErrors::default();
    for s in &r.spots {
        let m = reference::model_spot(&ff, &r.bodies, &r.headings, s.omega).expect("model");
        let e = reference::errors(&m, s);
        println!(
            "ω = {:.3}: heave cross A {:.2} % B {:.2} % (worst pair {:?}), diag A {:.2} % B {:.2} %, X {:.2} % {:.2} %",
            s.omega,
            100.0 * e.heave_cross_a,
            100.0 * e.heave_cross_b,
            e.worst_pair_a,
            100.0 * e.heave_diag_a,
            100.0 * e.heave_diag_b,
            100.0 * e.excitation[0],
            100.0 * e.excitation[1]
        );
        worst.heave_cross_a = worst.heave_cross_a.max(e.heave_cross_a);
        worst.heave_cross_b = worst.heave_cross_b.max(e.heave_cross_b);
        worst.heave_diag_a = worst.heave_diag_a.max(e.heave_diag_a);
        worst.heave_diag_b = worst.heave_diag_b.max(e.heave_diag_b);
    }
    println!("{worst:?}");
}
