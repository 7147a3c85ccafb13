//! The time-domain model with the coupled 8-pontoon database (hydrodynamic interaction).

use std::sync::OnceLock;
use std::time::Instant;

use floatbridge::fem::Bridge;
use floatbridge::model::ModelFile;
use floatbridge::solve::PontoonHydro;
use floatbridge::timedomain::bridge::{ReducedBridge, ReductionOptions};

struct Fixture {
    bridge: Bridge,
    hydro: PontoonHydro,
    model: ReducedBridge,
}

fn overrides() -> Vec<String> {
    vec!["hydrodynamics.interaction=true".into(), "analysis.omega_range=[0.2, 2.0]".into()]
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let root = env!("CARGO_MANIFEST_DIR");
        let file = ModelFile::load(std::path::Path::new(&format!("{root}/inputs/bridge.toml")), &overrides()).unwrap();
        let bridge = Bridge::build(&file).unwrap();
        let hydro = PontoonHydro::load(&bridge).unwrap();
        let t = Instant::now();
        let model = ReducedBridge::build(&bridge, &hydro, &ReductionOptions::default()).unwrap();
        println!("coupled model build {:.1} s", t.elapsed().as_secs_f64());
        Fixture { bridge, hydro, model }
    })
}

#[test]
fn explore() {
    let f = fixture();
    let s = f.model.radiation_summary();
    println!("{s:#?}");
    let m = f.model.radiation().matrix().unwrap();
    println!("ls error {:.3e}, poles {}, states {}", m.ls_error(), m.n_poles(), m.n_states());
    for (p, r) in m.poles() {
        print!("({:.3},{:.3};{r}) ", p.re, p.im);
    }
    println!();
}

#[test]
fn diagnose() {
    let f = fixture();
    let d = &f.model.fit_data.data;
    let a_inf = f.model.radiation().a_inf();
    let m = f.model.radiation().matrix().unwrap();
    let n = d.n_dof();
    let scale: Vec<f64> = (0..n).map(|i| 1.0 / d.kernel_samples(i, i, a_inf[(i, i)]).iter().map(|z| z.norm()).fold(0.0, f64::max).sqrt()).collect();
    let mut worst = (0.0, 0);
    for (k, &w) in d.omega().iter().enumerate() {
        let fit = m.transfer(w);
        let (a, b) = (&d.added_mass()[k], &d.damping()[k]);
        let mut e = [0.0f64; 2];
        let mut dof = [0.0f64; 6];
        let mut same = [0.0f64; 4];
        for j in 0..n {
            for i in 0..n {
                let z = floatbridge::C64::new(b[(i, j)], w * (a[(i, j)] - a_inf[(i, j)])) * scale[i] * scale[j];
                let dd = (fit[(i, j)] * scale[i] * scale[j] - z).norm_sqr();
                e[0] += z.norm_sqr();
                e[1] += dd;
                dof[i % 6] += dd;
                let sb = if i / 6 == j / 6 { 0 } else { 2 };
                let r = fit[(i, j)] * scale[i] * scale[j] - z;
                same[sb] += r.re * r.re;
                same[sb + 1] += r.im * r.im;
            }
        }
        if k % 5 == 0 || w > 1.9 {
            println!("w {w:.3} |K| {:.3} |dK| {:.3} per dof {:?} same-body re/im, other re/im {:?}", e[0].sqrt(), e[1].sqrt(), dof.map(|x| (x.sqrt() * 1000.0).round() / 1000.0), same.map(|x| (x.sqrt() * 1000.0).round() / 1000.0));
        }
        if e[1] > worst.0 { worst = (e[1], k); }
    }
}

#[test]
fn sweep() {
    let f = fixture();
    let d = &f.model.fit_data;
    let a_inf = f.model.radiation().a_inf();
    let nb = d.data.omega().iter().filter(|w| **w <= d.omega_data_max * 1.000001).count();
    let dense: Vec<f64> = (1..=300).map(|k| 0.02 * k as f64).collect();
    // passivity of the data themselves
    let n = d.data.n_dof();
    let peak: Vec<f64> = (0..n).map(|i| d.data.damping().iter().map(|b| b[(i, i)].abs()).fold(0.0, f64::max)).collect();
    let mut worst = (0.0, 0.0);
    for (k, w) in d.data.omega().iter().enumerate() {
        let b = &d.data.damping()[k];
        let l = nalgebra::DMatrix::from_fn(n, n, |i, j| b[(i, j)] / (peak[i] * peak[j]).sqrt()).symmetric_eigenvalues().min();
        if l < worst.0 { worst = (l, *w); }
    }
    println!("data passivity {worst:?}");
    for (pairs, delta) in [(30, 0.02), (40, 0.02)] {
        let it = 12;
        let t = Instant::now();
        let o = floatbridge::timedomain::MatrixFitOptions { pole_pairs: pairs, iterations: it, min_pole_damping: delta, ..Default::default() };
        let r = floatbridge::timedomain::RadiationModel::fit_matrix(&d.data, a_inf, d.omega_data_max, &o).unwrap();
        let m = r.matrix().unwrap();
        let e = m.errors(&d.data, a_inf, 0..nb);
        println!("pairs {pairs} delta {delta}: ls {:.4} band {:.4} block {:.4} {:?} states {} passivity {:?} {:.1} s", m.ls_error(), e.matrix, e.block, e.block_pair, m.n_states(), r.passivity(&dense), t.elapsed().as_secs_f64());
    }
}
