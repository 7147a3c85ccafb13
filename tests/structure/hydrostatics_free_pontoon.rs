//! One free-floating pontoon: the model's restoring (water plane + weight and buoyancy through
//! their offsets) equals the classic hydrostatic result about any node height, and its heave and
//! roll periods follow from the classic formulas.

use crate::support::common;

use floatbridge::hydro::{HydroDatabase, WamitConvention};
use floatbridge::numeric::eigen::generalized_symmetric;
use floatbridge::structure::rigid::{body_mass, dead_load_stiffness, link, to_node};
use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3};
use std::f64::consts::PI;

struct Pontoon {
    mass: f64,
    inertia: [f64; 3],
    z_g: f64,
    z_b: f64,
    c_wp: Matrix6<f64>,
}

fn pontoon() -> Pontoon {
    let m = common::default_model(&[]).model;
    let t = m.pontoon_type;
    let mut c = Matrix6::zeros();
    c[(2, 2)] = t.heave_stiffness;
    c[(3, 3)] = t.roll_stiffness;
    c[(4, 4)] = t.pitch_stiffness;
    // Free floating: weight equals buoyancy (the pontoon carries its displacement as its own mass).
    Pontoon {
        mass: t.displacement,
        inertia: t.inertia,
        z_g: t.cog_above_keel - t.draft,
        z_b: -t.cob_below_waterline,
        c_wp: c,
    }
}

/// Mass and restoring of the pontoon referred to a node at height `zn` above its waterline centre.
fn at_node(p: &Pontoon, zn: f64, g: f64) -> (Matrix6<f64>, Matrix6<f64>) {
    let i3 = Matrix3::identity();
    let node = Vector3::new(0.0, 0.0, zn);
    let g_cog = link(&i3, &i3, &(Vector3::new(0.0, 0.0, p.z_g) - node));
    let g_wl = link(&i3, &i3, &(-node));
    let m = to_node(&g_cog, &body_mass(p.mass, p.inertia));
    let k = to_node(&g_wl, &p.c_wp)
        + dead_load_stiffness(-p.mass * g, &Vector3::new(0.0, 0.0, p.z_g - zn))
        + dead_load_stiffness(p.mass * g, &Vector3::new(0.0, 0.0, p.z_b - zn));
    (m, k)
}

#[test]
fn total_restoring_equals_classic_hydrostatics_at_any_reference() {
    let p = pontoon();
    let g = 9.81;
    let w = p.mass * g;
    for zn in [0.0, 8.8, -3.0] {
        let (_, k) = at_node(&p, zn, g);
        // Classic: C33 = ρgA_wp, C44 = ρgI_xx + ρg∇(z_B − z_G), C55 likewise; nothing else.
        let mut classic = p.c_wp;
        classic[(3, 3)] += w * (p.z_b - p.z_g);
        classic[(4, 4)] += w * (p.z_b - p.z_g);
        if zn != 0.0 {
            // About a node off the waterline the heave–roll/pitch terms stay zero (vertical offset).
            assert!(k[(2, 3)].abs() < 1e-9 && k[(2, 4)].abs() < 1e-9);
        }
        assert!((k - classic).norm() < 1e-6 * classic.norm(), "node at {zn} m:\n{k}\nclassic:\n{classic}");
    }
}

#[test]
fn heave_and_roll_periods_follow_the_classic_formulas() {
    let p = pontoon();
    let g = 9.81;
    let stem = common::default_model_path().parent().unwrap().join("hydro/pontoon/pontoon");
    let db = HydroDatabase::read_wamit(&stem, &WamitConvention::nondimensional(1.025, g, 1.0)).unwrap();
    let sym = |x: DMatrix<f64>| Matrix6::from_fn(|i, j| 0.5 * (x[(i, j)] + x[(j, i)]));
    let zn = 8.8;
    let (m_node, k_node) = at_node(&p, zn, g);
    let g_wl = link(&Matrix3::identity(), &Matrix3::identity(), &Vector3::new(0.0, 0.0, -zn));
    // Heave: ω² = C33 / (m + A33(ω)), iterated; roll: the sway–roll pair has no sway stiffness, so
    // ω² = C44 / (M44 − M24²/M22) with M = body mass + added mass about the waterline centre.
    let classic = |omega: f64| {
        let a = sym(db.added_mass(omega).unwrap());
        let mb = to_node(
            &link(&Matrix3::identity(), &Matrix3::identity(), &Vector3::new(0.0, 0.0, p.z_g)),
            &body_mass(p.mass, p.inertia),
        ) + a;
        let heave = (p.c_wp[(2, 2)] / mb[(2, 2)]).sqrt();
        let c44 = p.c_wp[(3, 3)] + p.mass * g * (p.z_b - p.z_g);
        let roll = (c44 / (mb[(3, 3)] - mb[(1, 3)] * mb[(1, 3)] / mb[(1, 1)])).sqrt();
        (heave, roll)
    };
    for which in 0..2 {
        let mut w = 1.0;
        let mut model_w = 0.0;
        for _ in 0..100 {
            let a_node = to_node(&g_wl, &sym(db.added_mass(w).unwrap()));
            let mt = DMatrix::from_fn(6, 6, |i, j| m_node[(i, j)] + a_node[(i, j)]);
            // Regularise the three rigid modes without stiffness (surge, sway, yaw) with a tiny spring.
            let mut kt = DMatrix::from_fn(6, 6, |i, j| k_node[(i, j)]);
            for d in [0, 1, 5] {
                kt[(d, d)] += 1e-6;
            }
            let (lam, vecs) = generalized_symmetric(&kt, &mt).unwrap();
            let comp = if which == 0 { 2 } else { 3 };
            let j = (0..6).max_by(|&a, &b| vecs[(comp, a)].abs().total_cmp(&vecs[(comp, b)].abs())).unwrap();
            let new = lam[j].sqrt();
            if (new - w).abs() < 1e-10 {
                model_w = new;
                break;
            }
            w = new;
        }
        let (h, r) = classic(model_w);
        let expect = if which == 0 { h } else { r };
        assert!((model_w / expect - 1.0).abs() < 1e-6, "mode {which}: model {model_w} vs classic {expect}");
        let t = 2.0 * PI / model_w;
        assert!(t > 3.0 && t < 12.0, "period {t} s");
        eprintln!("free pontoon {}: T = {:.3} s", if which == 0 { "heave" } else { "roll" }, t);
    }
}
