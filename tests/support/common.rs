//! Shared helpers for the integration tests.

use floatbridge::model::ModelFile;
use floatbridge::structure::Bridge;
use floatbridge::structure::statics::{self, LoadPoint, StaticLoad, StaticSolution};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Path of the default model.
pub fn default_model_path() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/bridge.toml"))
}

/// Loads the default model with overrides.
pub fn default_model(overrides: &[&str]) -> ModelFile {
    let ov: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    ModelFile::load(&default_model_path(), &ov).expect("default model loads")
}

pub fn default_bridge(overrides: &[&str]) -> Bridge {
    Bridge::build(&default_model(overrides)).expect("default bridge builds")
}

/// Static solution of `b` under one load `value` (kN or kN·m) on DOF component `comp` at the
/// named position `at`.
pub fn static_solve(b: &Bridge, at: &str, comp: usize, value: f64) -> StaticSolution {
    let f = statics::load_vector(b, &[StaticLoad { point: LoadPoint::Named(at.into()), component: comp, value }])
        .expect("load vector");
    statics::solve(b, &f).expect("static solution")
}

/// Writes `text` to a fresh temporary file and returns its path.
pub fn temp_file(name: &str, text: &str) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "floatbridge-test-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A straight (very large radius) uniform beam model with pinned ends (translations and torsion
/// fixed, end rotational springs `spring` kNm/deg), no pontoons, unless `extra` adds some.
pub fn beam_model(length: f64, element: f64, spring: f64, extra: &str) -> String {
    format!(
        r#"
[environment]
rho = 1.025
g = 9.81
depth = "deep"
[girder]
radius = 1.0e9
arc_length = {length}
z = 0.0
curvature_centre = "negative_y"
element_length = {element}
f_ei = 1.0
[[girder.sections]]
s_from = {lo}
s_to = {hi}
mass = 2.0
torsional_inertia = 3.0
ea = 1.0e9
ei_weak = 4.0e6
ei_strong = 9.0e6
gj = 5.0e5
[ends]
spring_y = {spring}
spring_z = {spring}
f_bc = 1.0
[damping]
mass_coefficient = 0.0
stiffness_coefficient = 0.0
[pontoon_type]
hydro = "none"
mass = 1e-9
inertia = [1e-9, 1e-9, 1e-9]
cog_above_keel = 0.0
draft = 1e-9
displacement = 1e-9
cob_below_waterline = 0.0
heave_stiffness = 1.0
roll_stiffness = 1e-9
pitch_stiffness = 1e-9
[pontoon_type.drag]
cd = [0.0, 0.0, 0.0]
area = [0.0, 0.0, 0.0]
{extra}
[[positions]]
name = "Mid"
s = 0.0
"#,
        lo = -length / 2.0,
        hi = length / 2.0
    )
}

/// The reduced bridge without structural damping and its infinite-frequency added mass in reduced
/// coordinates, Bᵀ A∞ B symmetrised: the ingredients of the time-domain energy checks.
pub fn undamped_reduced(
    m: &floatbridge::timedomain::bridge::reduced::ReducedBridge,
) -> (floatbridge::timedomain::StructuralSystem, nalgebra::DMatrix<f64>) {
    let n = m.n_modes();
    let sys = floatbridge::timedomain::StructuralSystem { damping: nalgebra::DMatrix::zeros(n, n), ..m.system.clone() };
    let added = m.bodies.map.transpose() * m.radiation().a_inf() * &m.bodies.map;
    (sys, (&added + added.transpose()) * 0.5)
}

/// Mechanical energy ½ vᵀ(M + A)v + ½ uᵀKu of a reduced state [kJ].
pub fn reduced_energy(
    sys: &floatbridge::timedomain::StructuralSystem,
    added: &nalgebra::DMatrix<f64>,
    u: &nalgebra::DVector<f64>,
    v: &nalgebra::DVector<f64>,
) -> f64 {
    0.5 * v.dot(&((&sys.mass + added) * v)) + 0.5 * u.dot(&(&sys.stiffness * u))
}

/// Largest relative difference of std over responses that are not ~zero by symmetry (below
/// 1e-3 of their type's largest), and where.
pub fn max_rel_std_diff(
    a: &floatbridge::statistics::sea_response::SeaResponse,
    b: &floatbridge::statistics::sea_response::SeaResponse,
) -> (f64, String) {
    let mut worst = (0.0, String::new());
    for (i, r) in a.responses.iter().enumerate() {
        let scale = a
            .responses
            .iter()
            .zip(&a.stats)
            .filter(|(x, _)| x.quantity == r.quantity)
            .fold(0.0f64, |m, (_, s)| m.max(s.std));
        if a.stats[i].std < 1e-3 * scale {
            continue;
        }
        let d = (a.stats[i].std / b.stats[i].std - 1.0).abs();
        if d > worst.0 {
            worst = (d, format!("{} {}", r.quantity.name(), r.position));
        }
    }
    worst
}
