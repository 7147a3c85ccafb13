//! Mirror symmetry of the whole chain: the bridge whose arc bulges towards −Y, met by waves from
//! the other side (θ = +90°), is the mirror image (y → −y) of the default bridge in its waves
//! (θ = −90°). Every standard deviation must be the same, while the other face of the arc meeting
//! the same waves (θ = −90°) is a different bridge in the sea. This is what makes the
//! `curvature_side` candidate of the calibration library a real alternative and not a relabelling.

use floatbridge::analysis::{Analysis, SeaOptions};

use crate::support::common::default_model_path;

fn stds(overrides: &[&str], offset_deg: f64) -> Vec<(String, f64)> {
    let mut o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    o.push("analysis.n_omega=120".into());
    let a = Analysis::open(&default_model_path(), &o).expect("model");
    let r = a.sea_response("532", &SeaOptions { direction_offset_deg: offset_deg, ..Default::default() }).expect("sea");
    r.responses
        .iter()
        .zip(&r.stats)
        .map(|(resp, s)| (format!("{} {}", resp.quantity.name(), resp.position), s.std))
        .collect()
}

#[test]
fn the_mirrored_bridge_in_mirrored_waves_responds_alike() {
    let nominal = stds(&[], 0.0);
    let mirrored = stds(&["girder.curvature_centre=\"positive_y\""], 180.0);
    let scale = nominal.iter().map(|(_, s)| *s).fold(0.0, f64::max);
    for ((name, a), (_, b)) in nominal.iter().zip(&mirrored) {
        let tol = 1e-6 * a.abs() + 1e-9 * scale;
        assert!((a - b).abs() <= tol, "{name}: {a} vs mirrored {b}");
    }
}

#[test]
fn the_other_face_of_the_arc_meeting_the_waves_is_another_bridge() {
    let nominal = stds(&[], 0.0);
    let flipped = stds(&["girder.curvature_centre=\"positive_y\""], 0.0);
    let changed = nominal.iter().zip(&flipped).filter(|((_, a), (_, b))| (a - b).abs() > 0.05 * a.abs()).count();
    assert!(changed >= nominal.len() / 4, "only {changed} of {} stds change by more than 5 %", nominal.len());
}
