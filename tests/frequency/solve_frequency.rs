//! Frequency-domain solver checks on the reference bridge: quasi-static limit, reciprocity,
//! power balance, mirror symmetry at beam sea, and agreement of the fast and reference paths.

use crate::support::common;

use floatbridge::C64;
use floatbridge::frequency::response::{self, Quantity};
use floatbridge::frequency::solve::{self, IncidentExcitation, System};
use floatbridge::hydro::PontoonHydro;
use floatbridge::structure::Bridge;
use floatbridge::structure::statics;
use nalgebra::DVector;

fn setup(overrides: &[&str]) -> (Bridge, PontoonHydro) {
    let b = common::default_bridge(overrides);
    let h = PontoonHydro::load(&b).unwrap();
    (b, h)
}

fn excitation(b: &Bridge, h: &PontoonHydro, omega: f64, theta_deg: f64) -> DVector<C64> {
    let env = &b.model().environment;
    let k = floatbridge::waves::wave_number(omega, env.depth, env.g).unwrap();
    h.excitation(omega, theta_deg.to_radians(), k).unwrap()
}

/// Full-DOF force vector from a pontoon force vector.
fn spread(b: &Bridge, h: &PontoonHydro, fp: &DVector<C64>) -> DVector<C64> {
    let mut f = DVector::zeros(b.n_dof());
    for (i, &n) in h.nodes.iter().enumerate() {
        for r in 0..6 {
            f[6 * n + r] = fp[6 * i + r];
        }
    }
    f
}

#[test]
fn low_frequency_limit_is_the_static_solution() {
    let (b, h) = setup(&[]);
    let resp = response::standard_set(&b);
    let sys = System { bridge: &b, hydro: &h, responses: &resp, extra_damping: None };
    let omega = 0.002;
    let fp = excitation(&b, &h, omega, -90.0);
    let u = sys.solve_vector(omega, &spread(&b, &h, &fp)).unwrap();
    // Static solution under the zero-frequency excitation (ρ g A_wp heave at every pontoon).
    let f0 = excitation(&b, &h, 0.0, -90.0);
    assert!(f0.iter().all(|v| v.im.abs() < 1e-9 * f0.norm()), "zero-frequency excitation is real");
    let f0r = spread(&b, &h, &f0).map(|v| v.re);
    let st = statics::solve(&b, &f0r).unwrap();
    let stat: Vec<f64> = resp.iter().map(|r| r.evaluate_static(st.displacement.as_slice())).collect();
    for (r, s) in resp.iter().zip(&stat) {
        // Scale: the largest static value of the same quantity anywhere.
        let scale =
            resp.iter().zip(&stat).filter(|(q, _)| q.quantity == r.quantity).fold(0.0f64, |m, (_, v)| m.max(v.abs()));
        // Quantities that vanish statically (horizontal ones) only pick up the O(ω) wave drift of
        // the very long wave: an absolute floor per unit.
        let floor = match r.unit() {
            "m" => 1e-4,
            "deg" => 1e-3,
            _ => 1.0,
        };
        let dyn_v = r.evaluate(u.as_slice(), omega);
        assert!(
            (dyn_v - s).norm() < 1e-2 * scale + floor,
            "{} {}: {} vs static {}",
            r.quantity.name(),
            r.position,
            dyn_v,
            s
        );
    }
    // The bridge follows a very long wave: 1 m heave in the middle per metre of amplitude.
    let n3 = b.named_node("Pos3").unwrap();
    assert!((st.displacement[6 * n3 + 2] - 1.0).abs() < 0.02, "ZG Pos3 {}", st.displacement[6 * n3 + 2]);
}

#[test]
fn response_is_reciprocal() {
    for ov in [&[][..], &["hydrodynamics.interaction=true"][..]] {
        let (b, h) = setup(ov);
        let sys = System { bridge: &b, hydro: &h, responses: &[], extra_damping: None };
        let (na, nb) = (b.named_node("Pos2").unwrap(), b.named_node("Pos4").unwrap());
        let (a, bb) = (6 * na + 2, 6 * nb + 3);
        for omega in [0.5, 0.9, 1.4] {
            let mut fa = DVector::zeros(b.n_dof());
            fa[a] = C64::new(1.0, 0.0);
            let mut fb = DVector::zeros(b.n_dof());
            fb[bb] = C64::new(1.0, 0.0);
            let ua = sys.solve_vector(omega, &fa).unwrap();
            let ub = sys.solve_vector(omega, &fb).unwrap();
            let (x, y) = (ua[bb], ub[a]);
            assert!(x.norm() > 1e-12, "coupled pair");
            assert!((x - y).norm() < 1e-8 * x.norm(), "ω {omega} {ov:?}: {x} vs {y}");
        }
    }
}

#[test]
fn power_input_equals_dissipation() {
    let (b, h) = setup(&[]);
    let sys = System { bridge: &b, hydro: &h, responses: &[], extra_damping: None };
    for (omega, th) in [(0.6, -90.0), (1.0, -67.5), (1.3, -89.5)] {
        let fp = excitation(&b, &h, omega, th);
        let f = spread(&b, &h, &fp);
        let u = sys.solve_vector(omega, &f).unwrap();
        let v = u.map(|x| x * C64::new(0.0, omega));
        let p_in = 0.5 * f.iter().zip(v.iter()).map(|(fi, vi)| (fi.conj() * vi).re).sum::<f64>();
        let c = &b.matrices.damping;
        let (ure, uim) = (u.map(|x| x.re), u.map(|x| x.im));
        let p_struct = 0.5 * omega * omega * (ure.dot(&c.mul_vec(&ure)) + uim.dot(&c.mul_vec(&uim)));
        let bm = h.radiation(omega).unwrap().damping;
        let up = DVector::from_iterator(
            6 * h.nodes.len(),
            h.nodes.iter().flat_map(|&n| (0..6).map(move |r| 6 * n + r)).map(|d| u[d]),
        );
        let upr = up.map(|x| x.re);
        let upi = up.map(|x| x.im);
        let p_rad = 0.5 * omega * omega * (upr.dot(&(&bm * &upr)) + upi.dot(&(&bm * &upi)));
        assert!(p_in > 0.0);
        assert!(
            (p_in - p_struct - p_rad).abs() < 1e-8 * p_in,
            "ω {omega}: in {p_in}, dissipated {} + {}",
            p_struct,
            p_rad
        );
        assert!(p_rad > p_struct, "radiation damping dominates");
    }
}

#[test]
fn beam_sea_response_is_mirror_symmetric_and_does_not_excite_y2() {
    let (b, _) = setup(&[]);
    let resp = response::standard_set(&b);
    let periods = [5.0, 7.0, 9.8, 12.0];
    let rao = solve::raos(&b, &resp, &periods, &[-90.0, -89.5]).unwrap();
    let idx = |q, p| response::find(&resp, q, p).unwrap().0;
    for q in [Quantity::YG, Quantity::ZG, Quantity::RXG] {
        let (i1, i5) = (idx(q, "Pos1"), idx(q, "Pos5"));
        for vals in &rao.values {
            let (a, c) = (vals[(i1, 0)], vals[(i5, 0)]);
            // The BEM excitation is mirror-symmetric to ≈ 1e-5 (its discretisation), the structure exactly.
            assert!((a - c).norm() <= 1e-5 * a.norm().max(c.norm()), "{} at −90°: Pos1 {a} Pos5 {c}", q.name());
        }
    }
    // Y2 (first horizontal, antisymmetric, T ≈ 9.8 s) shows as YG(Pos1) ≠ YG(Pos5) only off beam sea.
    let (i1, i5) = (idx(Quantity::YG, "Pos1"), idx(Quantity::YG, "Pos5"));
    let k = rao.omegas.iter().position(|w| (2.0 * std::f64::consts::PI / w - 9.8).abs() < 1e-9).unwrap();
    let anti = |j: usize| {
        (rao.values[k][(i1, j)] - rao.values[k][(i5, j)]).norm()
            / (rao.values[k][(i1, j)] + rao.values[k][(i5, j)]).norm()
    };
    assert!(anti(0) < 1e-5, "−90°: antisymmetric part {}", anti(0));
    assert!(anti(1) > 0.5, "−89.5°: Y2 must be excited, antisymmetric part {}", anti(1));
}

#[test]
fn fast_path_matches_dense_sequential_and_single_direction() {
    for ov in [&[][..], &["hydrodynamics.interaction=true"][..]] {
        let (b, h) = setup(ov);
        let resp = response::standard_set(&b);
        let sys = System { bridge: &b, hydro: &h, responses: &resp, extra_damping: None };
        let omegas = [0.45, 0.8, 1.2, 1.6];
        let dirs: Vec<f64> = (0..181).map(|i| (-180.0 + 2.0 * i as f64).to_radians()).collect();
        let env = &b.model().environment;
        let exc = IncidentExcitation::new(&h, &dirs, env.depth, env.g).unwrap();
        let par = sys.solve(&omegas, true).unwrap().for_directions(&exc).unwrap();
        let seq = sys.solve(&omegas, false).unwrap().for_directions(&exc).unwrap();
        let j = 45; // −90°
        let one = sys
            .solve(&omegas, true)
            .unwrap()
            .for_directions(&IncidentExcitation::new(&h, &dirs[j..j + 1], env.depth, env.g).unwrap())
            .unwrap();
        // A kept result of another shape is resized and overwritten: the same values as a fresh one.
        let mut kept = one.clone();
        sys.solve(&omegas, true).unwrap().for_directions_into(&exc, &mut kept).unwrap();
        assert_eq!(kept.values, par.values);
        assert_eq!(kept.directions, par.directions);
        for (k, &w) in omegas.iter().enumerate() {
            let fp = excitation(&b, &h, w, dirs[j].to_degrees());
            let u = sys.solve_dense(w, &fp).unwrap();
            for (r, rs) in resp.iter().enumerate() {
                let dense = rs.evaluate(u.as_slice(), w);
                let fast = par.values[k][(r, j)];
                // Relative to the largest value of the same quantity (some vanish by symmetry).
                let scale = resp
                    .iter()
                    .enumerate()
                    .filter(|(_, q)| q.quantity == rs.quantity)
                    .fold(0.0f64, |m, (i, _)| m.max(par.values[k][(i, j)].norm()));
                let tol = 1e-9 * scale;
                assert!(
                    (fast - dense).norm() < tol,
                    "{ov:?} ω {w} {} {}: fast {fast} dense {dense}",
                    rs.quantity.name(),
                    rs.position
                );
                assert!((seq.values[k][(r, j)] - fast).norm() < tol);
                assert!((one.values[k][(r, 0)] - fast).norm() < tol);
            }
        }
    }
}
