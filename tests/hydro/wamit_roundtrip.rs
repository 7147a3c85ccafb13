//! WAMIT reader/writer: round trips and the non-dimensional convention on a hand-written file.

use crate::support::hydro as s;
use floatbridge::C64;
use floatbridge::hydro::{FirstColumn, HydroDatabase, WamitConvention};

const RHO: f64 = 1.025;
const G: f64 = 9.81;

fn assert_same(a: &HydroDatabase, b: &HydroDatabase, tol: f64) {
    assert_eq!(a.n_modes(), b.n_modes());
    let (ra, rb) = (a.radiation_points(), b.radiation_points());
    assert_eq!(ra.len(), rb.len());
    for (p, q) in ra.iter().zip(rb) {
        assert!((p.omega - q.omega).abs() < tol * q.omega);
        assert!(s::rel_diff(&p.added_mass, &q.added_mass) < tol);
        assert!(s::rel_diff(&p.damping, &q.damping) < tol);
    }
    for (x, y) in [(a.a_zero(), b.a_zero()), (a.a_inf(), b.a_inf()), (a.hydrostatics(), b.hydrostatics())] {
        assert_eq!(x.is_some(), y.is_some());
        if let (Some(x), Some(y)) = (x, y) {
            assert!(s::rel_diff(x, y) < tol);
        }
    }
    let (ta, tb) = (a.excitation_table(), b.excitation_table());
    assert_eq!(ta.headings().len(), tb.headings().len());
    for (h, k) in ta.headings().iter().zip(tb.headings()) {
        assert!((h - k).abs() < 1e-9);
    }
    let scale = (0..tb.omegas().len())
        .flat_map(|i| (0..tb.headings().len()).flat_map(move |j| tb.value(i, j).iter().map(|z| z.norm())))
        .fold(0.0, f64::max);
    for i in 0..tb.omegas().len() {
        for j in 0..tb.headings().len() {
            for (x, y) in ta.value(i, j).iter().zip(tb.value(i, j)) {
                assert!((x - y).norm() < tol * scale);
            }
        }
    }
}

#[test]
fn nondimensional_period_files_round_trip_with_limits_and_asymmetric_term() {
    let db = s::database(6, &s::omegas(12, 0.2, 2.5), &s::headings_deg(15.0, 360.0), true, true);
    let a = db.radiation_points()[3].added_mass.clone();
    assert!((a[(0, 4)] - a[(4, 0)]).abs() > 30.0, "the synthetic A15 and A51 must differ");
    let dir = s::scratch("hydro_roundtrip_nd");
    let stem = dir.join("body");
    // A non-unit length scale exercises every exponent of the convention.
    let conv = WamitConvention::nondimensional(RHO, G, 2.5);
    db.write_wamit(&stem, &conv).unwrap();
    let back = HydroDatabase::read_wamit(&stem, &conv).unwrap();
    assert_same(&back, &db, 1e-8);
    // Reading with the wrong length scale must not round-trip (the scaling is really applied).
    let wrong = HydroDatabase::read_wamit(&stem, &WamitConvention::nondimensional(RHO, G, 1.0)).unwrap();
    assert!(s::rel_diff(&wrong.radiation_points()[0].added_mass, &db.radiation_points()[0].added_mass) > 0.5);
}

#[test]
fn dimensional_frequency_column_multibody_round_trip() {
    // Eight bodies (48 modes, as the coupled bridge database), headings on a half circle, no
    // limits, no hydrostatics.
    let betas: Vec<f64> = (0..=12).map(|k| (15.0 * k as f64).to_radians()).collect();
    let db = s::database(48, &s::omegas(5, 0.3, 1.8), &betas, false, false);
    let dir = s::scratch("hydro_roundtrip_dim");
    let stem = dir.join("group.v2");
    let conv = WamitConvention::dimensional().with_first_column(FirstColumn::AngularFrequency);
    db.write_wamit(&stem, &conv).unwrap();
    assert!(dir.join("group.v2.1").exists() && !dir.join("group.v2.hst").exists());
    let back = HydroDatabase::read_wamit(&stem, &conv).unwrap();
    assert_same(&back, &db, 1e-8);
    assert!(!back.excitation_table().covers_full_circle());
}

/// Hand-written WAMIT files with known non-dimensional values: the dimensional results follow
/// the manual's exponents. Also: limits with A only, terms omitted by symmetry are zero, a mode
/// index of body 2 gives 12 modes, comments and Fortran exponents are accepted.
#[test]
fn hand_written_files_follow_the_wamit_convention() {
    let dir = s::scratch("hydro_hand");
    let stem = dir.join("h");
    let t = std::f64::consts::TAU; // period 2π s → ω = 1 rad/s
    let f1 = format!(
        "# comment line\n\
         -1.0 1 1 0.5\n\
          0.0 1 1 0.25\n\
          {t} 1 1 2.0 3.0\n\
          {t} 1 5 4.0 5.0\n\
          {t} 5 1 4.5 5.5\n\
          {t} 4 4 6.0 7.0D0\n\
          {t} 8 8 1.0 1.0\n\
         -1.0 1 5 0.1\n -1.0 5 1 0.1\n -1.0 4 4 0.1\n -1.0 8 8 0.1\n\
          0.0 1 5 0.2\n 0.0 5 1 0.2\n 0.0 4 4 0.2\n 0.0 8 8 0.2\n"
    );
    let f3 = format!(
        "{t} 0.0 1 1.0 0.0 1.0 0.0\n{t} 0.0 4 2.0 90.0 0.0 2.0\n\
         {t} 90.0 1 1.0 0.0 0.5 -0.25\n{t} 90.0 4 2.0 90.0 0.0 3.0\n"
    );
    let fh = "3 3 1.5\n3 5 0.5\n5 3 0.5\n4 4 2.0\n";
    for (ext, text) in [("1", f1.as_str()), ("3", f3.as_str()), ("hst", fh)] {
        std::fs::write(dir.join(format!("h.{ext}")), text).unwrap();
    }
    let l: f64 = 2.0;
    let db = HydroDatabase::read_wamit(&stem, &WamitConvention::nondimensional(RHO, G, l)).unwrap();
    assert_eq!(db.n_modes(), 12);
    let p = &db.radiation_points()[0];
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
    assert!(close(p.omega, 1.0));
    assert!(close(p.added_mass[(0, 0)], 2.0 * RHO * l.powi(3)));
    assert!(close(p.damping[(0, 0)], 3.0 * RHO * 1.0 * l.powi(3)));
    assert!(close(p.added_mass[(0, 4)], 4.0 * RHO * l.powi(4)));
    assert!(close(p.added_mass[(4, 0)], 4.5 * RHO * l.powi(4)));
    assert!(close(p.damping[(4, 0)], 5.5 * RHO * l.powi(4)));
    assert!(close(p.damping[(3, 3)], 7.0 * RHO * l.powi(5)));
    assert!(close(p.added_mass[(7, 7)], RHO * l.powi(3)), "mode 8 = sway of body 2");
    assert_eq!(p.added_mass[(1, 1)], 0.0, "omitted term is zero");
    let (a0, ainf) = (db.a_zero().unwrap(), db.a_inf().unwrap());
    assert!(close(a0[(0, 0)], 0.5 * RHO * l.powi(3)), "PER = -1 is the zero frequency");
    assert!(close(ainf[(0, 0)], 0.25 * RHO * l.powi(3)), "PER = 0 is the infinite frequency");
    let c = db.hydrostatics().unwrap();
    assert!(close(c[(2, 2)], 1.5 * RHO * G * l.powi(2)));
    assert!(close(c[(2, 4)], 0.5 * RHO * G * l.powi(3)));
    assert!(close(c[(3, 3)], 2.0 * RHO * G * l.powi(4)));
    let x = db.excitation(1.0, 0.0).unwrap();
    assert!((x[0] - C64::new(RHO * G * l * l, 0.0)).norm() < 1e-9);
    assert!((x[3] - C64::new(0.0, 2.0 * RHO * G * l.powi(3))).norm() < 1e-9);
    let x = db.excitation(1.0, std::f64::consts::FRAC_PI_2).unwrap();
    assert!((x[0] - C64::new(0.5, -0.25) * RHO * G * l * l).norm() < 1e-9);
    // The same files read as angular frequency: ω = 2π rad/s.
    let conv = WamitConvention::nondimensional(RHO, G, l).with_first_column(FirstColumn::AngularFrequency);
    let dbw = HydroDatabase::read_wamit(&stem, &conv).unwrap();
    let p = &dbw.radiation_points()[0];
    assert!(close(p.omega, t));
    assert!(close(p.damping[(0, 0)], 3.0 * RHO * t * l.powi(3)));
}

#[test]
fn duplicate_heading_modulo_360_is_merged() {
    let dir = s::scratch("hydro_dup360");
    let stem = dir.join("d");
    std::fs::write(dir.join("d.1"), "6.0 1 1 1.0 1.0\n").unwrap();
    let x3 = "6.0 0.0 1 1.0 0.0 1.0 0.0\n6.0 180.0 1 1.0 0.0 -1.0 0.0\n6.0 360.0 1 1.0 0.0 1.0 0.0\n";
    std::fs::write(dir.join("d.3"), x3).unwrap();
    let db = HydroDatabase::read_wamit(&stem, &WamitConvention::dimensional()).unwrap();
    assert_eq!(db.excitation_table().headings().len(), 2);
    assert!(db.excitation_table().covers_full_circle());
    // Disagreeing values for 0° and 360° are an error naming the file.
    std::fs::write(dir.join("d.3"), x3.replace("360.0 1 1.0 0.0 1.0", "360.0 1 1.0 0.0 2.0")).unwrap();
    let err = HydroDatabase::read_wamit(&stem, &WamitConvention::dimensional()).unwrap_err();
    assert!(err.to_string().contains("d.3") && err.to_string().contains("360"), "{err}");
}
