//! Checks of the committed single-pontoon database `inputs/hydro/pontoon/pontoon.{1,3,hst}`
//! (Capytaine, see that directory's README) against the paper's Table 2 and against exact
//! properties of linear potential flow: the Haskind (energy) relation, the double symmetry of
//! the stadium-shaped pontoon, and the low-frequency heave excitation.
//!
//! These tests fail (they do not skip) when the data files are absent.

use std::f64::consts::{PI, TAU};
use std::path::{Path, PathBuf};

use floatbridge::hydro::{HydroDatabase, PontoonProps, WamitConvention};
use floatbridge::waves::{Depth, wave_number};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("inputs/hydro/pontoon")
}

fn props() -> PontoonProps {
    let path = dir().join("pontoon_props.toml");
    PontoonProps::read(&path).unwrap_or_else(|e| panic!("pontoon properties missing or bad: {e}"))
}

/// The database, non-dimensional WAMIT convention with ULEN = 1 m (README of the data).
fn database() -> HydroDatabase {
    let p = props();
    let conv = WamitConvention::nondimensional(p.rho, p.g, 1.0);
    HydroDatabase::read_wamit(&dir().join("pontoon"), &conv)
        .unwrap_or_else(|e| panic!("pontoon database missing or bad: {e}"))
}

#[track_caller]
fn within(value: f64, reference: f64, rel: f64, what: &str) {
    let d = (value / reference - 1.0).abs();
    assert!(
        d <= rel,
        "{what}: {value:.5e} vs {reference:.5e} ({:.3} %)",
        100.0 * d
    );
}

#[test]
fn hydrostatics_match_paper_table_2() {
    let db = database();
    let c = db.hydrostatics().expect("pontoon.hst");
    within(c[(2, 2)], 8.92e3, 0.01, "heave stiffness [kN/m]");
    // The 45 m length lies along the pontoon Y axis, so roll (about X) is the large one.
    within(
        c[(3, 3)],
        1.25e6,
        0.01,
        "roll water-plane stiffness [kN·m/rad]",
    );
    within(
        c[(4, 4)],
        3.21e5,
        0.01,
        "pitch water-plane stiffness [kN·m/rad]",
    );
    let p = props();
    within(
        p.heave_stiffness(),
        c[(2, 2)],
        1e-5,
        "props ρgA_wp vs .hst C33",
    );
    within(
        p.roll_stiffness(),
        c[(3, 3)],
        1e-5,
        "props ρgI_xx vs .hst C44",
    );
    within(
        p.pitch_stiffness(),
        c[(4, 4)],
        1e-5,
        "props ρgI_yy vs .hst C55",
    );
    within(p.displacement_t, 2.35e3, 0.01, "displacement [t]");
    within(
        p.displacement_t,
        p.rho * p.volume_m3,
        1e-6,
        "displacement = ρ V",
    );
}

/// Mode parities of a body symmetric about the xz plane (y → −y) and the yz plane (x → −x):
/// +1 symmetric, −1 antisymmetric (rotations are pseudo-vectors).
const PARITY_Y: [f64; 6] = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0];
const PARITY_X: [f64; 6] = [-1.0, 1.0, 1.0, 1.0, -1.0, -1.0];

#[test]
fn radiation_matrices_have_the_double_symmetry() {
    let db = database();
    let mut mats: Vec<(String, &nalgebra::DMatrix<f64>)> = Vec::new();
    for p in db.radiation_points() {
        mats.push((format!("A({:.3})", p.omega), &p.added_mass));
        mats.push((format!("B({:.3})", p.omega), &p.damping));
    }
    mats.extend(db.a_zero().map(|a| ("A(0)".to_string(), a)));
    mats.extend(db.a_inf().map(|a| ("A(inf)".to_string(), a)));
    assert!(mats.len() > 160, "expected ≥ 80 frequencies");
    let mut coupling_15: f64 = 0.0;
    for (name, m) in &mats {
        for i in 0..6 {
            for j in 0..6 {
                let scale = (m[(i, i)].abs() * m[(j, j)].abs())
                    .sqrt()
                    .max(1e-12 * m.amax());
                // Reciprocity of potential flow: M_ij = M_ji.
                assert!(
                    (m[(i, j)] - m[(j, i)]).abs() <= 1e-3 * scale,
                    "{name} ({i},{j}) not symmetric"
                );
                if PARITY_X[i] * PARITY_X[j] < 0.0 || PARITY_Y[i] * PARITY_Y[j] < 0.0 {
                    assert!(
                        m[(i, j)].abs() <= 1e-4 * scale,
                        "{name} ({},{}) = {} must vanish",
                        i + 1,
                        j + 1,
                        m[(i, j)]
                    );
                }
            }
        }
        coupling_15 = coupling_15.max(m[(0, 4)].abs() / (m[(0, 0)] * m[(4, 4)]).sqrt().max(1e-300));
    }
    // The allowed couplings surge-pitch and sway-roll are really there (about the water plane).
    assert!(
        coupling_15 > 0.01,
        "A15/B15 coupling unexpectedly absent: {coupling_15}"
    );
    let a = &db.radiation_points()[40].added_mass;
    assert!(
        a[(1, 3)].abs() > 0.01 * (a[(1, 1)] * a[(3, 3)]).sqrt(),
        "A24 coupling absent"
    );
}

#[test]
fn excitation_has_the_double_symmetry() {
    // Reflection y → −y maps the heading β to −β, x → −x maps β to π − β; mode j picks up its
    // parity: X_j(−β) = P_y[j] X_j(β), X_j(π − β) = P_x[j] X_j(β) (phase reference at the
    // origin, which lies on both symmetry planes).
    let db = database();
    let t = db.excitation_table();
    let hs = t.headings();
    assert!(
        t.covers_full_circle() && hs.len() >= 24,
        "headings every 15° or finer"
    );
    let find = |b: f64| {
        let b = b.rem_euclid(TAU);
        hs.iter()
            .position(|h| (h - b).abs() < 1e-6 || (h - b).abs() > TAU - 1e-6)
            .expect("mirrored heading in the table")
    };
    for iw in 0..t.omegas().len() {
        let scale: Vec<f64> = (0..6)
            .map(|m| {
                (0..hs.len())
                    .map(|ib| t.value(iw, ib)[m].norm())
                    .fold(0.0, f64::max)
            })
            .collect();
        for (ib, &b) in hs.iter().enumerate() {
            let (x, xy, xx) = (
                t.value(iw, ib),
                t.value(iw, find(-b)),
                t.value(iw, find(PI - b)),
            );
            for m in 0..6 {
                let tol = 1e-4 * scale[m].max(1e-9 * scale[2]);
                assert!(
                    (xy[m] - x[m] * PARITY_Y[m]).norm() <= tol,
                    "ω {} β {b}: X{}(−β)",
                    t.omegas()[iw],
                    m + 1
                );
                assert!(
                    (xx[m] - x[m] * PARITY_X[m]).norm() <= tol,
                    "ω {} β {b}: X{}(π−β)",
                    t.omegas()[iw],
                    m + 1
                );
            }
        }
    }
}

#[test]
fn low_frequency_heave_excitation_tends_to_the_hydrostatic_force() {
    let db = database();
    let p = props();
    let t = db.excitation_table();
    let w = t.omegas()[0];
    assert!(w <= 0.1 + 1e-9, "lowest frequency {w}");
    let rga = p.rho * p.g * p.waterplane_area_m2;
    for ib in 0..t.headings().len() {
        let x3 = t.value(0, ib)[2];
        within(
            x3.norm(),
            rga,
            0.01,
            "|X3| at the lowest frequency vs ρ g A_wp",
        );
        assert!(
            x3.arg().abs() < 0.05,
            "heave force in phase with the crest at low frequency: {}",
            x3.arg()
        );
    }
}

/// Deep-water Haskind (energy) relation: B_jj(ω) = k / (8π ρ g c_g) ∫₀^{2π} |X_j(β)|² dβ with
/// c_g = g / (2ω), i.e. B_jj = k ω / (4π ρ g²) ∫ |X_j|² dβ (Newman 1962; X per unit amplitude).
#[test]
fn haskind_relation_holds_for_surge_sway_heave_roll_pitch() {
    let db = database();
    let p = props();
    let t = db.excitation_table();
    let nb = t.headings().len();
    let dbeta = TAU / nb as f64;
    for (k, h) in t.headings().iter().enumerate() {
        assert!(
            (h - k as f64 * dbeta).abs() < 1e-6,
            "uniform headings needed for the periodic trapezoid rule"
        );
    }
    let peak: Vec<f64> = (0..5)
        .map(|j| {
            db.radiation_points()
                .iter()
                .map(|r| r.damping[(j, j)])
                .fold(0.0, f64::max)
        })
        .collect();
    let mut checked = [0usize; 5];
    let mut worst = [0.0f64; 5];
    for (iw, &w) in t.omegas().iter().enumerate() {
        let k = wave_number(w, Depth::Deep, p.g).unwrap();
        let b = db.damping(w).unwrap();
        for j in 0..5 {
            // Skip where the damping is tiny (relative error meaningless).
            if b[(j, j)] < 0.02 * peak[j] {
                continue;
            }
            let integral: f64 =
                (0..nb).map(|ib| t.value(iw, ib)[j].norm_sqr()).sum::<f64>() * dbeta;
            let haskind = k * w / (4.0 * PI * p.rho * p.g * p.g) * integral;
            let d = (haskind / b[(j, j)] - 1.0).abs();
            worst[j] = worst[j].max(d);
            checked[j] += 1;
            assert!(
                d <= 0.05,
                "mode {}: ω {w}: Haskind {haskind:.5e} vs B {:.5e}",
                j + 1,
                b[(j, j)]
            );
        }
    }
    eprintln!("Haskind worst relative deviation per mode: {worst:?} over {checked:?} frequencies");
    assert!(
        checked.iter().all(|&c| c >= 20),
        "too few frequencies checked: {checked:?}"
    );
}
