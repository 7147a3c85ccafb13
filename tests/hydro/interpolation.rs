//! Interpolation in frequency and heading: exact at the knots, accurate between them, the
//! ω = 0 and ω = ∞ limits, periodic headings.

use std::f64::consts::{PI, TAU};

use crate::support::hydro as s;
use floatbridge::C64;
use floatbridge::hydro::HydroDatabase;
use nalgebra::DMatrix;

fn db_dense(limits: bool, hst: bool) -> HydroDatabase {
    s::database(6, &s::omegas(40, 0.1, 3.0), &s::headings_deg(15.0, 360.0), limits, hst)
}

#[test]
fn knots_are_reproduced_exactly() {
    let db = db_dense(true, true);
    for p in db.radiation_points() {
        let q = db.radiation(p.omega).unwrap();
        assert_eq!(q.added_mass, p.added_mass);
        assert_eq!(q.damping, p.damping);
    }
    let t = db.excitation_table();
    for (iw, &w) in t.omegas().iter().enumerate().step_by(7) {
        for (ib, &b) in t.headings().iter().enumerate() {
            let x = db.excitation(w, b).unwrap();
            for (m, v) in t.value(iw, ib).iter().enumerate() {
                assert!((x[m] - v).norm() <= 1e-12 * v.norm(), "{w} {b} {m}");
            }
        }
    }
}

#[test]
fn between_knots_the_interpolant_follows_smooth_data() {
    // Grid spacing h = 0.074 rad/s. PCHIP is O(h³) on smooth monotone stretches but flattens at a
    // local extremum of the data (slope 0 there), O(h² f''): ~3e-4 at the peak of B near ω = 2.
    let db = db_dense(false, false);
    // Errors relative to each matrix's largest term over the range (B peaks at ω = 2).
    let (scale_a, scale_b) = (s::added_mass(6, 0.1).amax(), s::damping(6, 2.0).amax());
    let mut worst: f64 = 0.0;
    for k in 0..200 {
        let w = 0.1 + 2.9 * (k as f64 + 0.37) / 200.0;
        let p = db.radiation(w).unwrap();
        worst = worst.max((&p.added_mass - s::added_mass(6, w)).amax() / scale_a);
        worst = worst.max((&p.damping - s::damping(6, w)).amax() / scale_b);
    }
    assert!(worst < 5e-4, "worst relative error {worst}");
    // Heading interpolation with 15° spacing, including the 345°–360° wrap interval.
    let mut worst: f64 = 0.0;
    for k in 0..97 {
        let b = TAU * (k as f64 + 0.5) / 96.0;
        let w = 1.3;
        let x = db.excitation(w, b).unwrap();
        for m in 0..6 {
            let exact = s::excitation(m, w, b);
            let amplitude = 100.0 * (1.0 + m as f64) / (1.0 + w);
            worst = worst.max((x[m] - exact).norm() / amplitude);
        }
    }
    // Parabolic slopes: 1.1e-3 of the amplitude (PCHIP slopes would give 1.6e-2 here).
    assert!(worst < 2e-3, "worst relative heading error {worst}");
}

#[test]
fn headings_are_periodic() {
    let db = db_dense(false, false);
    for b in [0.0, 0.3, 6.1, 6.2] {
        let x = db.excitation(0.77, b).unwrap();
        for shift in [TAU, -TAU, 3.0 * TAU] {
            let y = db.excitation(0.77, b + shift).unwrap();
            assert!((&x - &y).norm() < 1e-9 * x.norm());
        }
    }
}

#[test]
fn zero_frequency_limits() {
    let db = db_dense(true, true);
    let a0 = db.a_zero().unwrap().clone();
    assert_eq!(db.added_mass(0.0).unwrap(), a0);
    assert_eq!(db.damping(0.0).unwrap(), DMatrix::zeros(6, 6));
    assert_eq!(db.radiation_omega_range().0, 0.0);
    // Between 0 and the first knot (0.1): A between A(0) and A(0.1), B between 0 and B(0.1).
    let p1 = &db.radiation_points()[0];
    for w in [0.02, 0.05, 0.09] {
        let p = db.radiation(w).unwrap();
        for (i, j) in [(0, 0), (2, 2), (0, 4), (4, 0)] {
            let (lo, hi) = (a0[(i, j)].min(p1.added_mass[(i, j)]), a0[(i, j)].max(p1.added_mass[(i, j)]));
            assert!(p.added_mass[(i, j)] >= lo - 1e-9 && p.added_mass[(i, j)] <= hi + 1e-9);
        }
        for i in 0..6 {
            assert!(p.damping[(i, i)] >= 0.0 && p.damping[(i, i)] <= p1.damping[(i, i)]);
        }
    }
    // Excitation: X(0) = C · e_heave for every heading: X3 = C33, X5 = C53, the rest 0.
    let c = db.hydrostatics().unwrap();
    for b in [0.0, 1.0, PI] {
        let x = db.excitation(0.0, b).unwrap();
        let expect = [0.0, 0.0, c[(2, 2)], c[(3, 2)], c[(4, 2)], 0.0];
        for m in 0..6 {
            assert!((x[m] - C64::new(expect[m], 0.0)).norm() < 1e-12, "{m}: {}", x[m]);
        }
    }
    assert!(db.excitation(0.05, 0.3).is_ok());
    // Without the limits the same queries are out of range.
    let db = db_dense(false, false);
    assert!(db.added_mass(0.05).is_err() && db.excitation(0.05, 0.0).is_err());
}

#[test]
fn infinite_frequency_gives_a_inf() {
    let db = db_dense(true, true);
    let r = db.radiation(f64::INFINITY).unwrap();
    assert_eq!(&r.added_mass, db.a_inf().unwrap());
    assert_eq!(r.damping, DMatrix::zeros(6, 6));
    assert!(db.added_mass(3.01).is_err(), "no interpolation between the last ω and ∞");
}
