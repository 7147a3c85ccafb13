//! Checks of the committed single-pontoon database `inputs/hydro/pontoon/pontoon.{1,3,hst}`
//! (Capytaine, see that directory's README) against the paper's Table 2 and against exact
//! properties of linear potential flow: the Haskind (energy) relation, the double symmetry of
//! the stadium-shaped pontoon, and the low-frequency excitation (heave, horizontal, and surge to pitch as the
//! force that makes the displaced water follow a long wave; yaw vanishes to this order).
//!
//! These tests fail (they do not skip) when the data files are absent.

use std::f64::consts::{PI, TAU};
use std::path::{Path, PathBuf};

use floatbridge::C64;
use floatbridge::hydro::{HydroDatabase, PontoonProps, WamitConvention};
use floatbridge::waves::{Depth, wave_number};
use nalgebra::{DMatrix, DVector};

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
    assert!(d <= rel, "{what}: {value:.5e} vs {reference:.5e} ({:.3} %)", 100.0 * d);
}

#[test]
fn hydrostatics_match_paper_table_2() {
    let db = database();
    let c = db.hydrostatics().expect("pontoon.hst");
    within(c[(2, 2)], 8.92e3, 0.01, "heave stiffness [kN/m]");
    // The 45 m length lies along the pontoon Y axis, so roll (about X) is the large one.
    within(c[(3, 3)], 1.25e6, 0.01, "roll water-plane stiffness [kN·m/rad]");
    within(c[(4, 4)], 3.21e5, 0.01, "pitch water-plane stiffness [kN·m/rad]");
    let p = props();
    within(p.heave_stiffness(), c[(2, 2)], 1e-5, "props ρgA_wp vs .hst C33");
    within(p.roll_stiffness(), c[(3, 3)], 1e-5, "props ρgI_xx vs .hst C44");
    within(p.pitch_stiffness(), c[(4, 4)], 1e-5, "props ρgI_yy vs .hst C55");
    within(p.displacement_t, 2.35e3, 0.01, "displacement [t]");
    within(p.displacement_t, p.rho * p.volume_m3, 1e-6, "displacement = ρ V");
}

/// Mode parities of a body symmetric about the xz plane (y → −y) and the yz plane (x → −x):
/// +1 symmetric, −1 antisymmetric (rotations are pseudo-vectors).
const PARITY_Y: [f64; 6] = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0];
const PARITY_X: [f64; 6] = [-1.0, 1.0, 1.0, 1.0, -1.0, -1.0];

/// Every A(ω) and B(ω) of the database with a label; A(0) and A(∞) included.
fn radiation_matrices(db: &HydroDatabase) -> Vec<(String, f64, &DMatrix<f64>)> {
    let mut mats = Vec::new();
    for p in db.radiation_points() {
        mats.push((format!("A({:.3})", p.omega), p.omega, &p.added_mass));
        mats.push((format!("B({:.3})", p.omega), p.omega, &p.damping));
    }
    mats.extend(db.a_zero().map(|a| ("A(0)".to_string(), 0.0, a)));
    mats.extend(db.a_inf().map(|a| ("A(inf)".to_string(), f64::INFINITY, a)));
    mats
}

/// sqrt(|M_ii M_jj|): the natural scale of a coupling term.
fn coupling_scale(m: &DMatrix<f64>, i: usize, j: usize) -> f64 {
    (m[(i, i)] * m[(j, j)]).abs().sqrt().max(1e-12 * m.amax())
}

#[test]
fn radiation_matrices_have_the_double_symmetry() {
    // Terms coupling modes of opposite parity under either reflection vanish: only the diagonal,
    // surge-pitch (1,5)/(5,1) and sway-roll (2,4)/(4,2) remain.
    let db = database();
    let mats = radiation_matrices(&db);
    assert!(mats.len() >= 2 * 80 + 2, "expected ≥ 80 frequencies and both limits");
    for (name, _, m) in &mats {
        for i in 0..6 {
            for j in 0..6 {
                if PARITY_X[i] * PARITY_X[j] < 0.0 || PARITY_Y[i] * PARITY_Y[j] < 0.0 {
                    let v = m[(i, j)];
                    let ok = v.abs() <= 1e-6 * coupling_scale(m, i, j);
                    assert!(ok, "{name} ({},{}) = {v} must vanish by symmetry", i + 1, j + 1);
                }
            }
        }
    }
    // The allowed couplings are really there (coefficients are about the water-plane centre).
    let p = db.radiation(0.6).unwrap();
    for (i, j) in [(0, 4), (1, 3)] {
        for m in [&p.added_mass, &p.damping] {
            assert!(m[(i, j)].abs() > 0.05 * coupling_scale(m, i, j), "({},{}) coupling", i + 1, j + 1);
        }
    }
}

#[test]
fn radiation_matrices_are_reciprocal_where_the_mesh_is_converged() {
    // Potential-flow reciprocity M_ij = M_ji holds up to the BEM discretisation error: within
    // 0.5 % (A) and 1.5 % (B) of sqrt(M_ii M_jj) up to 1.5 rad/s (T ≥ 4.2 s, the paper's range).
    // Above 2 rad/s the raw data lose it (README: up to 2 % for A; B15 vs B51 far worse at
    // 3 rad/s, where pitch damping is tiny).
    let db = database();
    for (name, w, m) in radiation_matrices(&db) {
        if w > 1.5 {
            continue;
        }
        let tol = if name.starts_with('A') { 5e-3 } else { 1.5e-2 };
        for i in 0..6 {
            for j in 0..i {
                let d = (m[(i, j)] - m[(j, i)]).abs() / coupling_scale(m, i, j);
                assert!(d <= tol, "{name} ({},{}) vs ({},{}): {d:.2e}", i + 1, j + 1, j + 1, i + 1);
            }
        }
    }
}

#[test]
fn excitation_has_the_double_symmetry() {
    // Reflection y → −y maps the heading β to −β, x → −x maps β to π − β; mode j picks up its
    // parity: X_j(−β) = P_y[j] X_j(β), X_j(π − β) = P_x[j] X_j(β) (phase reference at the
    // origin, which lies on both symmetry planes).
    let db = database();
    let t = db.excitation_table();
    let hs = t.headings();
    assert!(t.covers_full_circle() && hs.len() >= 24, "headings every 15° or finer");
    let find = |b: f64| {
        let b = b.rem_euclid(TAU);
        let same = |h: &f64| (h - b).abs() < 1e-6 || (h - b).abs() > TAU - 1e-6;
        hs.iter().position(same).expect("mirrored heading in the table")
    };
    for (iw, w) in t.omegas().iter().enumerate() {
        let peak = |m: usize| (0..hs.len()).map(|ib| t.value(iw, ib)[m].norm()).fold(0.0, f64::max);
        let heave = peak(2);
        for (ib, &b) in hs.iter().enumerate() {
            let (x, xy, xx) = (t.value(iw, ib), t.value(iw, find(-b)), t.value(iw, find(PI - b)));
            for m in 0..6 {
                let tol = 1e-5 * peak(m).max(1e-6 * heave);
                let (dy, dx) = ((xy[m] - x[m] * PARITY_Y[m]).norm(), (xx[m] - x[m] * PARITY_X[m]).norm());
                assert!(dy <= tol, "ω {w} β {b}: X{}(−β) off by {dy:.2e}", m + 1);
                assert!(dx <= tol, "ω {w} β {b}: X{}(π−β) off by {dx:.2e}", m + 1);
            }
        }
    }
}

#[test]
fn low_frequency_heave_excitation_tends_to_the_hydrostatic_force() {
    // Long waves: X3 → ρ g A_wp − ω² (ρ∇ + A33(0)) (Froude–Krylov with the pressure decay over
    // the draft, plus the diffraction force A33 × fluid acceleration). At the lowest frequency,
    // 0.1 rad/s, the ω² term is still 1.6 % of ρ g A_wp: compare with the expansion within
    // 0.5 % (it also holds the 0.1–0.2 % water-plane deficit of the chord mesh), and with the
    // limit itself within 2 %.
    let db = database();
    let p = props();
    let t = db.excitation_table();
    let rga = p.rho * p.g * p.waterplane_area_m2;
    let a33 = db.a_zero().expect("zero-frequency added mass")[(2, 2)];
    assert!((t.omegas()[0] / 0.1 - 1.0).abs() < 1e-6, "lowest frequency {}", t.omegas()[0]);
    for iw in 0..2 {
        let w = t.omegas()[iw];
        let expansion = rga - w * w * (p.displacement_t + a33);
        for ib in 0..t.headings().len() {
            let x3 = t.value(iw, ib)[2];
            within(x3.norm(), expansion, 0.005, "|X3| vs long-wave expansion");
            if iw == 0 {
                within(x3.norm(), rga, 0.02, "|X3| at the lowest frequency vs ρ g A_wp");
            }
            assert!(x3.arg().abs() < 0.01, "heave force in phase with the crest: {}", x3.arg());
        }
    }
    // The database's own ω → 0 limit is exactly C33 (from the hydrostatics).
    let x0 = db.excitation(0.0, 1.0).unwrap();
    within(x0[2].re, rga, 1e-6, "X3(0)");
}

#[test]
fn low_frequency_horizontal_excitation_is_the_taylor_inertia_force() {
    // Long waves: the horizontal force is the inertia force of the displaced water plus the added
    // mass on the fluid acceleration (G. I. Taylor), X_x → ω² (ρ∇ + A11(0)) |cos β| and
    // X_y → ω² (ρ∇ + A22(0)) |sin β|, a quarter period from the crest; corrections are of order
    // (kL)², 0.2 % at 0.1 rad/s (L = 45 m). This checks the surge and sway excitation, which
    // set the horizontal response, against a limit that does not come from the BEM's own
    // diffraction solution (the Haskind check uses it). Within 1 % (the mesh's volume is 0.2 %
    // below the analytic one).
    let db = database();
    let p = props();
    let t = db.excitation_table();
    let a0 = db.a_zero().expect("zero-frequency added mass");
    let w = t.omegas()[0];
    assert!((w / 0.1 - 1.0).abs() < 1e-6, "lowest frequency {w}");
    for (ib, &b) in t.headings().iter().enumerate() {
        let x = t.value(0, ib);
        for (m, arm) in [(0, b.cos().abs()), (1, b.sin().abs())] {
            if arm < 0.2 {
                continue;
            }
            let taylor = w * w * (p.displacement_t + a0[(m, m)]) * arm;
            within(x[m].norm(), taylor, 0.01, "|X| vs the long-wave inertia force");
            assert!(x[m].arg().cos().abs() < 0.01, "β {b}: X{} a quarter period from the crest: {}", m + 1, x[m].arg());
        }
    }
}

#[test]
fn low_frequency_excitation_is_the_force_that_makes_the_displaced_water_follow_the_wave() {
    // Long waves (kL ≪ 1; yaw is O((kL)²) for this doubly symmetric hull and is not checked):
    // a body that moved with the water would not disturb it, so the
    // excitation is the force that makes the displaced water, with the added mass, follow the
    // wave: X = [C_w − ω² (M_w + A(ω))] ξ + O((kL)²). ξ is the water's motion at the pontoon
    // per unit amplitude: heave 1, horizontal displacement i k̂ times e^{kz} averaged over the
    // draft, roll and pitch the surface slopes ik sin β and −ik cos β. C_w is the water plane's
    // stiffness (ρg A_wp, ρg I_xx, ρg I_yy: the buoyancy's lever cancels the displaced water's
    // weight) and M_w the displaced water's rigid-body mass matrix about the water-plane centre
    // (mass and centre of buoyancy from the properties file; rotary inertia of a prism of the
    // draft, the walls being vertical). The heave and horizontal tests above
    // are its diagonal terms; this one also checks the roll and pitch moments, i.e. the
    // moments' reference point and the sway–roll coupling A24 (about −5.3e3 t·m, 4 % of the
    // roll moment), which set the girder's torsional excitation. Every DOF and heading wherever
    // the prediction exceeds 5 % of that DOF's largest, within 1 % (the mesh's volume is 0.2 %
    // below the analytic one), at the lowest two frequencies.
    let db = database();
    let p = props();
    let t = db.excitation_table();
    let (rho, g, draft) = (p.rho, p.g, p.draft_m);
    let (awp, ixx, iyy) = (p.waterplane_area_m2, p.ixx_wp_m4, p.iyy_wp_m4);
    let (m, z_b) = (p.displacement_t, p.z_cob_m);
    let mut c_w = DMatrix::<f64>::zeros(6, 6);
    c_w[(2, 2)] = rho * g * awp;
    c_w[(3, 3)] = rho * g * ixx;
    c_w[(4, 4)] = rho * g * iyy;
    let zz = rho * awp * draft.powi(3) / 3.0;
    let mut m_w = DMatrix::<f64>::zeros(6, 6);
    for j in 0..3 {
        m_w[(j, j)] = m;
    }
    (m_w[(1, 3)], m_w[(3, 1)], m_w[(0, 4)], m_w[(4, 0)]) = (-m * z_b, -m * z_b, m * z_b, m * z_b);
    m_w[(3, 3)] = rho * draft * ixx + zz;
    m_w[(4, 4)] = rho * draft * iyy + zz;
    m_w[(5, 5)] = rho * draft * (ixx + iyy);
    for iw in 0..2 {
        let w = t.omegas()[iw];
        assert!(w < 0.151, "lowest frequencies {w}");
        let k = wave_number(w, Depth::Deep, g).unwrap();
        let ez = (1.0 - (-k * draft).exp()) / (k * draft);
        let a = db.added_mass(w).unwrap();
        let dynamic = (&c_w - (&m_w + &a) * (w * w)).map(C64::from);
        let predicted: Vec<Vec<C64>> = t
            .headings()
            .iter()
            .map(|&b| {
                let i = C64::i();
                let xi = DVector::from_vec(vec![
                    i * b.cos() * ez,
                    i * b.sin() * ez,
                    C64::from(1.0),
                    i * k * b.sin(),
                    -i * k * b.cos(),
                    C64::from(0.0),
                ]);
                (&dynamic * xi).as_slice().to_vec()
            })
            .collect();
        let largest: Vec<f64> = (0..6).map(|j| predicted.iter().map(|x| x[j].norm()).fold(0.0, f64::max)).collect();
        for (ib, pred) in predicted.iter().enumerate() {
            let x = t.value(iw, ib);
            for j in 0..5 {
                if pred[j].norm() < 0.05 * largest[j] {
                    continue;
                }
                // The files' time convention may be e^{+iωt}: then every value is conjugated.
                let d = (x[j] - pred[j]).norm().min((x[j] - pred[j].conj()).norm()) / pred[j].norm();
                assert!(
                    d <= 0.01,
                    "ω {w}, β {:.3}: X{} = {:.5e} vs {:.5e} ({:.2} %)",
                    t.headings()[ib],
                    j + 1,
                    x[j],
                    pred[j],
                    100.0 * d
                );
            }
        }
    }
}

/// Deep-water Haskind (energy) relation: B_jj(ω) = k / (8π ρ g c_g) ∫₀^{2π} |X_j(β)|² dβ with
/// c_g = g / (2ω), i.e. B_jj = k ω / (4π ρ g²) ∫ |X_j|² dβ (Newman 1962; X per unit amplitude),
/// integrated with the periodic trapezoid rule over the tabulated headings.
#[test]
fn haskind_relation_holds_for_all_modes() {
    // Within 5 % up to 1.8 rad/s (T ≥ 3.5 s) and 1.5 % up to 1.5 rad/s (T ≥ 4.2 s), wherever
    // B_jj exceeds 2 % of its peak. Above 1.9 rad/s (λ < 17 m) the BEM data drift (heave and
    // roll up to 5–7 % at 2 rad/s, more near 3 rad/s; see the data README): not tested.
    let db = database();
    let p = props();
    let t = db.excitation_table();
    let nb = t.headings().len();
    let dbeta = TAU / nb as f64;
    for (k, h) in t.headings().iter().enumerate() {
        assert!((h - k as f64 * dbeta).abs() < 1e-6, "uniform headings needed");
    }
    let peak: Vec<f64> =
        (0..6).map(|j| db.radiation_points().iter().map(|r| r.damping[(j, j)]).fold(0.0, f64::max)).collect();
    let mut checked = [0usize; 6];
    let mut worst = [0.0f64; 6];
    for (iw, &w) in t.omegas().iter().enumerate().filter(|(_, w)| **w <= 1.8 + 1e-6) {
        let k = wave_number(w, Depth::Deep, p.g).unwrap();
        let b = db.damping(w).unwrap();
        for j in 0..6 {
            if b[(j, j)] < 0.02 * peak[j] {
                continue;
            }
            let integral: f64 = (0..nb).map(|ib| t.value(iw, ib)[j].norm_sqr()).sum::<f64>() * dbeta;
            let haskind = k * w / (4.0 * PI * p.rho * p.g * p.g) * integral;
            let d = (haskind / b[(j, j)] - 1.0).abs();
            let tol = if w <= 1.5 + 1e-6 { 0.015 } else { 0.05 };
            assert!(d <= tol, "mode {}: ω {w}: Haskind {haskind:.5e} vs B {:.5e}", j + 1, b[(j, j)]);
            worst[j] = worst[j].max(d);
            checked[j] += 1;
        }
    }
    eprintln!("Haskind: worst relative deviation per mode {worst:.4?} over {checked:?} frequencies");
    assert!(checked.iter().all(|&c| c >= 40), "too few frequencies checked: {checked:?}");
}
