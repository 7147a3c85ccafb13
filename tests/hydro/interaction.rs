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

/// The bridge's layout (the direct reference's positions and headings).
fn layout() -> Vec<ArrayBody> {
    direct().bodies
}

#[test]
fn far_field_data_conserve_energy() {
    // B_dd = 2ρ Σ|R_dn|²/(ωk) (radiated power) and |I + 2·DTM| unitary (no loss on a fixed body).
    let ff = coarse();
    for &w in ff.omegas().iter().filter(|w| **w <= 1.4) {
        let f = ff.at(w).expect("frame");
        let k = w * w / ff.g;
        for d in 0..6 {
            let flux: f64 = f.radiated.row(d).iter().map(|c| c.norm_sqr()).sum();
            let ratio = 2.0 * ff.rho * flux / (w * k) / f.damping[(d, d)];
            assert!((ratio - 1.0).abs() < 0.02, "ω = {w}, mode {d}: energy ratio {ratio}");
        }
        let s = nalgebra::DMatrix::<C64>::identity(f.n_terms(), f.n_terms()) + &f.dtm * C64::from(2.0);
        let err = (s.adjoint() * &s - nalgebra::DMatrix::<C64>::identity(f.n_terms(), f.n_terms())).norm();
        assert!(err < 0.1, "ω = {w}: |SᴴS − I| = {err}");
    }
}

#[test]
fn reciprocity_and_mirror_symmetry() {
    let (ff, bodies) = (coarse(), layout());
    for w in [0.63, 0.81, 1.13] {
        let sol = ArraySolution::new(ff.at(w).unwrap(), ff.g, &bodies).unwrap();
        let (a, b) = sol.radiation();
        let h = |i: usize| 6 * i + 2;
        let scale_a = a[(h(3), h(3))].abs().max(ff.at(w).unwrap().added_mass[(2, 2)]);
        let scale_b = ff.at(w).unwrap().damping[(2, 2)];
        for i in 0..8 {
            for j in 0..8 {
                // A_ij = A_ji (heave, the terms that matter), within 1 % of the diagonal scale.
                assert!((a[(h(i), h(j))] - a[(h(j), h(i))]).abs() < 0.01 * scale_a, "A ω = {w} ({i}, {j})");
                assert!((b[(h(i), h(j))] - b[(h(j), h(i))]).abs() < 0.01 * scale_b, "B ω = {w} ({i}, {j})");
                // Mirror image about x = 0: pontoon p ↔ 9 − p has the same heave terms.
                let (mi, mj) = (7 - i, 7 - j);
                assert!((a[(h(i), h(j))] - a[(h(mi), h(mj))]).abs() < 1e-3 * scale_a, "mirror A ω = {w}");
                assert!((b[(h(i), h(j))] - b[(h(mi), h(mj))]).abs() < 1e-3 * scale_b, "mirror B ω = {w}");
            }
        }
        // The interaction is not small: neighbours couple by ≥ 5 % of the diagonal in heave.
        let nb = (0..7).map(|i| (a[(h(i), h(i + 1))] / scale_a).abs().max((b[(h(i), h(i + 1))] / scale_b).abs()));
        assert!(nb.fold(0.0, f64::max) > 0.05, "ω = {w}: neighbour coupling unexpectedly weak");
    }
}

#[test]
fn array_energy_balance() {
    // B_ij = kω/(4πρg²) ∫ Re(X_i X_j*) dθ for the whole array (heave block): the radiation and
    // the diffraction parts of the model agree with each other.
    let (ff, bodies) = (coarse(), layout());
    for w in [0.65, 0.93, 1.21] {
        let sol = ArraySolution::new(ff.at(w).unwrap(), ff.g, &bodies).unwrap();
        let (_, db) = sol.radiation();
        let iso = ff.at(w).unwrap().damping;
        let n_dir = 2880;
        let thetas: Vec<f64> = (0..n_dir).map(|i| std::f64::consts::TAU * i as f64 / n_dir as f64).collect();
        let xi = sol.excitation_interaction(&thetas);
        // Total excitation per direction: isolated part + interaction part.
        let x: Vec<Vec<C64>> = thetas
            .iter()
            .enumerate()
            .map(|(t, &th)| {
                let (iso_x, _) = sol.excitation(th);
                (0..8).map(|i| iso_x[6 * i + 2] + xi[(6 * i + 2, t)]).collect()
            })
            .collect();
        let k = w * w / ff.g;
        let c = k * w / (4.0 * std::f64::consts::PI * ff.rho * ff.g * ff.g) * std::f64::consts::TAU / n_dir as f64;
        let h = |i: usize| 6 * i + 2;
        let mut worst: f64 = 0.0;
        for i in 0..8 {
            for j in 0..8 {
                let from_x = c * x.iter().map(|xt| (xt[i] * xt[j].conj()).re).sum::<f64>();
                let from_r = db[(h(i), h(j))] + if i == j { iso[(2, 2)] } else { 0.0 };
                worst = worst.max((from_x - from_r).abs() / iso[(2, 2)]);
            }
        }
        println!("ω = {w}: worst heave energy-balance error {:.2} % of the diagonal", 100.0 * worst);
        assert!(worst < 0.03, "ω = {w}: energy balance off by {:.2} % of B33", 100.0 * worst);
    }
}

#[test]
fn single_body_limit() {
    // Far apart, each body is the isolated one: the change of the diagonal blocks (double
    // scattering) vanishes like 1/(kL), the cross blocks like 1/√(kL) (cylindrical spreading).
    let ff = coarse();
    for w in [0.7, 1.2] {
        let f = ff.at(w).unwrap();
        let cross = |l: f64| {
            let pair = [ArrayBody { x: 0.0, y: 0.0, heading: 0.0 }, ArrayBody { x: 0.8 * l, y: 0.6 * l, heading: 0.4 }];
            let sol = ArraySolution::new(f.clone(), ff.g, &pair).unwrap();
            let (a, b) = sol.radiation();
            for d in 0..6 {
                let scale = f.added_mass[(d, d)].abs() + f.damping[(d, d)] / w;
                assert!(a[(d, d)].abs() + b[(d, d)].abs() / w < 2e-3 * scale, "ω = {w}, L = {l}, mode {d}");
            }
            let (iso, int) = sol.excitation(0.3);
            assert!(int.norm() < 0.05 * iso.norm(), "L = {l}: interaction excitation {} vs {}", int.norm(), iso.norm());
            // |F| of the cross block, F = ω²ΔA + iωΔB (the phase turns with kL).
            (a.view((0, 6), (6, 6)) * (w * w)).norm().hypot((b.view((0, 6), (6, 6)) * w).norm())
        };
        let (near, far) = (cross(1.0e5), cross(4.0e5));
        let ratio = near / far;
        assert!((ratio - 2.0).abs() < 0.1, "ω = {w}: cross block decays by {ratio} over 4× the distance");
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
    // Targets of issue 12: heave cross terms within 5 % of the diagonal scale, diagonal within 2 %.
    assert!(worst.heave_cross_a < 0.05 && worst.heave_cross_b < 0.05, "{worst:?}");
    assert!(worst.heave_diag_a < 0.02 && worst.heave_diag_b < 0.02, "{worst:?}");
    assert!(r.spots.len() >= 8, "spot frequencies: {}", r.spots.len());
}

#[test]
fn bridge_with_scattering_interaction() {
    use crate::support::common::default_bridge;
    use floatbridge::hydro::PontoonHydro;
    let bridge = default_bridge(&["hydrodynamics.interaction=scattering"]);
    let (hydro, none) = (PontoonHydro::load(&bridge).unwrap(), PontoonHydro::load(&default_bridge(&[])).unwrap());
    assert!(hydro.is_coupled() && !none.is_coupled());
    for w in [0.5, 0.8, 1.1, 1.5] {
        let (r, r0) = (hydro.radiation(w).unwrap(), none.radiation(w).unwrap());
        let scale = r0.added_mass.norm();
        assert!((&r.added_mass - r.added_mass.transpose()).norm() < 1e-9 * scale, "A symmetric at ω = {w}");
        assert!((&r.damping - r.damping.transpose()).norm() < 1e-9 * r0.damping.norm(), "B symmetric at ω = {w}");
        let off = r.added_mass.view((0, 6), (6, 6)).norm() + r.damping.view((0, 6), (6, 6)).norm();
        assert!(off > 1e-3 * scale, "ω = {w}: no inter-pontoon block");
        // Passive: the coupled damping matrix is positive semi-definite (radiated power ≥ 0).
        let eig = nalgebra::SymmetricEigen::new(r.damping.clone()).eigenvalues;
        assert!(eig.min() > -1e-3 * eig.max(), "ω = {w}: B has eigenvalue {}", eig.min());
    }
    // Above the taper the isolated database is recovered exactly.
    let (r, r0) = (hydro.radiation(2.5).unwrap(), none.radiation(2.5).unwrap());
    assert_eq!(r.added_mass, r0.added_mass);
    // The excitation changes (interaction) but stays of the same order.
    let (k, th) = (0.8f64.powi(2) / 9.81, -std::f64::consts::FRAC_PI_2);
    let (x, x0) = (hydro.excitation(0.8, th, k).unwrap(), none.excitation(0.8, th, k).unwrap());
    let rel = (&x - &x0).norm() / x0.norm();
    assert!(rel > 1e-3 && rel < 1.0, "relative excitation change {rel}");
    // The modal analysis (Cholesky of M + A(ω)) works and finds the vertical modes.
    let modes = floatbridge::frequency::modal::analyse_bridge(&bridge, 12, true).expect("modes with interaction");
    assert!(modes.iter().any(|m| m.label == "Z1") && modes.iter().all(|m| m.period.is_finite() && m.period > 0.0));
}

#[test]
fn kramers_kronig_heave_block() {
    // ΔA(ω) = (2/π) PV∫ ΔB(ν)/(ν² − ω²) dν (ΔA∞ = 0: the interaction vanishes at ω → ∞), with
    // the data's range 0.1–2.5 rad/s; the singularity subtracted and integrated analytically.
    let (ff, bodies) = (coarse(), layout());
    let (lo, hi) = ff.omega_range();
    let n = ((hi - lo) / 0.0025).round() as usize;
    let nu: Vec<f64> = (0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).collect();
    let h = |i: usize| 6 * i + 2;
    let heave = |w: f64| {
        let (a, b) = ArraySolution::new(ff.at(w).unwrap(), ff.g, &bodies).unwrap().radiation();
        let pick = |m: &nalgebra::DMatrix<f64>| nalgebra::DMatrix::from_fn(8, 8, |i, j| m[(h(i), h(j))]);
        (pick(&a), pick(&b))
    };
    let bs: Vec<nalgebra::DMatrix<f64>> = nu.iter().map(|&w| heave(w).1).collect();
    for w in [0.7013, 1.0013, 1.2987] {
        let (a_model, b_w) = heave(w);
        let pv = ((hi - w) * (lo + w) / ((hi + w) * (w - lo))).abs().ln() / (2.0 * w);
        let mut a_kk = &b_w * pv;
        for (k, (&v, b)) in nu.iter().zip(&bs).enumerate() {
            let wt = if k == 0 || k == n { 0.5 } else { 1.0 } * (hi - lo) / n as f64;
            a_kk += (b - &b_w) * (wt / (v * v - w * w));
        }
        a_kk *= 2.0 / std::f64::consts::PI;
        let scale = ff.at(w).unwrap().added_mass[(2, 2)];
        let worst = (&a_kk - &a_model).iter().fold(0.0f64, |m, d| m.max(d.abs())) / scale;
        println!("ω = {w}: worst Kramers–Kronig error of the heave block {:.2} % of A33", 100.0 * worst);
        assert!(worst < 0.02, "ω = {w}: KK error {:.2} % of A33", 100.0 * worst);
    }
}

/// Mesh sensitivity of the far-field data: the isolated pontoon's added mass and damping on the
/// far-field mesh (ds = 1.5 m) against the production database (ds = 0.7 m,
/// `inputs/hydro/pontoon`) in 0.4–1.4 rad/s, the band that carries the sea states' energy. The
/// interaction corrections are computed on the coarse mesh; their mesh error is of the order of
/// this relative difference times the correction itself (≤ 40 % of the diagonal), so a few per
/// cent here is well below the 2 % target on the diagonal. Printed per DOF; asserted for the
/// DOFs the interaction changes most (heave, sway, roll).
#[test]
fn far_field_mesh_against_the_production_database() {
    use floatbridge::hydro::{HydroDatabase, PontoonProps, WamitConvention};
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("inputs/hydro/pontoon");
    let p = PontoonProps::read(&dir.join("pontoon_props.toml")).unwrap();
    let db =
        HydroDatabase::read_wamit(&dir.join("pontoon"), &WamitConvention::nondimensional(p.rho, p.g, 1.0)).unwrap();
    let ff = coarse();
    let mut worst = [(0.0f64, 0.0f64); 6];
    let mut w = 0.4;
    while w <= 1.4 + 1e-9 {
        let (f, r) = (ff.at(w).unwrap(), db.radiation(w).unwrap());
        for d in 0..6 {
            // Far field in kg, N·s/m (SI); the database in t, kN·s/m.
            let a = (f.added_mass[(d, d)] / 1e3 / r.added_mass[(d, d)] - 1.0).abs();
            let b_scale = (0..6).map(|i| r.damping[(i, i)].abs()).fold(0.0, f64::max).max(1e-9);
            let b = ((f.damping[(d, d)] / 1e3 - r.damping[(d, d)]) / r.damping[(d, d)].abs().max(0.05 * b_scale)).abs();
            worst[d] = (worst[d].0.max(a), worst[d].1.max(b));
        }
        w += 0.05;
    }
    for (d, (a, b)) in worst.iter().enumerate() {
        eprintln!("DOF {}: worst |A_coarse/A_fine − 1| {:.2} %, |ΔB|/B {:.2} %", d + 1, 100.0 * a, 100.0 * b);
    }
    for d in [1, 2, 3] {
        assert!(worst[d].0 < 0.04 && worst[d].1 < 0.06, "DOF {}: {:?}", d + 1, worst[d]);
    }
}
