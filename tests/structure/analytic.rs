//! The structural model against closed-form beam results.

use crate::support::common;

use floatbridge::frequency::modal::{self, Dominant, HydroAttachment, ModalOptions};
use floatbridge::model::ModelFile;
use floatbridge::numeric::blocktri::BlockTridiag;
use floatbridge::structure::Bridge;
use floatbridge::structure::beam::{self, Section};
use nalgebra::DMatrix;
use std::f64::consts::PI;

fn modes_of(text: &str, n: usize) -> Vec<modal::Mode> {
    let path = common::temp_file("beam.toml", text);
    let bridge = Bridge::build(&ModelFile::load(&path, &[]).unwrap()).unwrap();
    let np = bridge.pontoons.len();
    let zero = move |_w: f64| Ok((DMatrix::zeros(6 * np, 6 * np), DMatrix::zeros(6 * np, 6 * np)));
    let att = HydroAttachment {
        nodes: bridge.pontoons.iter().map(|p| p.node).collect(),
        radiation: &zero,
        a_inf: Some(DMatrix::zeros(6 * np, 6 * np)),
    };
    modal::analyse(&bridge, &att, &ModalOptions { n_modes: n, frequency_dependent: false, ..Default::default() })
        .unwrap()
}

fn omegas_of(modes: &[modal::Mode], d: Dominant) -> Vec<f64> {
    let mut w: Vec<f64> = modes.iter().filter(|m| m.dominant == d).map(|m| m.omega).collect();
    w.sort_by(f64::total_cmp);
    w
}

#[test]
fn simply_supported_beam_bending_frequencies() {
    let (l, ei_y, ei_z, m): (f64, f64, f64, f64) = (100.0, 4.0e6, 9.0e6, 2.0);
    let modes = modes_of(&common::beam_model(l, 2.0, 0.0, ""), 12);
    let vert = omegas_of(&modes, Dominant::Z);
    let horiz = omegas_of(&modes, Dominant::Y);
    for n in 1..=3 {
        let kn = n as f64 * PI / l;
        let wz = kn * kn * (ei_y / m).sqrt();
        let wy = kn * kn * (ei_z / m).sqrt();
        assert!((vert[n - 1] / wz - 1.0).abs() < 2e-3, "vertical mode {n}: {} vs {}", vert[n - 1], wz);
        assert!((horiz[n - 1] / wy - 1.0).abs() < 2e-3, "horizontal mode {n}: {} vs {}", horiz[n - 1], wy);
    }
    // Labels count half waves.
    let z1 = modes.iter().find(|m| m.dominant == Dominant::Z && (m.omega - vert[0]).abs() < 1e-9).unwrap();
    assert_eq!(z1.label, "Z1");
    let z2 = modes.iter().find(|m| m.dominant == Dominant::Z && (m.omega - vert[1]).abs() < 1e-9).unwrap();
    assert_eq!(z2.label, "Z2");
}

#[test]
fn clamped_beam_and_torsion_frequencies() {
    let (l, ei_y, m, gj, ip): (f64, f64, f64, f64, f64) = (100.0, 4.0e6, 2.0, 5.0e5, 3.0);
    let modes = modes_of(&common::beam_model(l, 2.0, 1.0e12, ""), 12);
    let vert = omegas_of(&modes, Dominant::Z);
    let w1 = (4.730_040_7 / l).powi(2) * (ei_y / m).sqrt();
    assert!((vert[0] / w1 - 1.0).abs() < 2e-3, "clamped Z1 {} vs {}", vert[0], w1);
    // Torsion fixed at both ends: ω_n = nπ/L √(GJ/I_p).
    let tors = omegas_of(&modes, Dominant::RX);
    let wt = PI / l * (gj / ip).sqrt();
    assert!((tors[0] / wt - 1.0).abs() < 2e-3, "torsion {} vs {}", tors[0], wt);
}

#[test]
fn cantilever_frequencies_from_direct_assembly() {
    let (l, n_el) = (50.0, 25);
    let sec = Section { mass: 2.0, torsional_inertia: 3.0, ea: 1.0e9, ei_y: 4.0e6, ei_z: 9.0e6, gj: 5.0e5 };
    let le = l / n_el as f64;
    let mut k = BlockTridiag::<f64>::zeros(n_el + 1);
    let mut mm = BlockTridiag::<f64>::zeros(n_el + 1);
    for e in 0..n_el {
        k.add_element(e, &beam::stiffness(&sec, le));
        mm.add_element(e, &beam::mass(&sec, le));
    }
    let (kd, md) = (k.to_dense(), mm.to_dense());
    let free: Vec<usize> = (6..kd.nrows()).collect();
    let pick = |a: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
    let (lam, _) = floatbridge::numeric::eigen::generalized_symmetric(&pick(&kd), &pick(&md)).unwrap();
    let w: Vec<f64> = lam.iter().map(|x| x.sqrt()).collect();
    let close = |target: f64| w.iter().any(|&x| (x / target - 1.0).abs() < 2e-3);
    for beta_l in [1.875_104_07, 4.694_091_13] {
        assert!(close((beta_l / l).powi(2) * (sec.ei_y / sec.mass).sqrt()), "weak-axis cantilever mode βL = {beta_l}");
        assert!(
            close((beta_l / l).powi(2) * (sec.ei_z / sec.mass).sqrt()),
            "strong-axis cantilever mode βL = {beta_l}"
        );
    }
    assert!(close(PI / (2.0 * l) * (sec.gj / sec.torsional_inertia).sqrt()), "torsional cantilever mode");
    assert!(close(PI / (2.0 * l) * (sec.ea / sec.mass).sqrt()), "axial cantilever mode");
}

#[test]
fn beam_on_elastic_supports_matches_winkler_foundation() {
    // 41 supports of stiffness k every 5 m on a simply supported 200 m beam: foundation modulus k/a.
    let (l, a, k, ei_y, m): (f64, f64, f64, f64, f64) = (200.0, 5.0, 2000.0, 4.0e6, 2.0);
    let mut extra = String::new();
    let mut s = -l / 2.0 + a;
    let mut i = 0;
    while s < l / 2.0 - 1e-9 {
        extra += &format!("[[pontoons]]\nname = \"S{i}\"\ns = {s}\nheave_stiffness = {k}\n");
        s += a;
        i += 1;
    }
    let modes = modes_of(&common::beam_model(l, 2.5, 0.0, &extra), 10);
    let vert = omegas_of(&modes, Dominant::Z);
    for n in 1..=3 {
        let kn = n as f64 * PI / l;
        let w = ((ei_y * kn.powi(4) + k / a) / m).sqrt();
        assert!((vert[n - 1] / w - 1.0).abs() < 0.01, "mode {n}: {} vs Winkler {}", vert[n - 1], w);
    }
}
