//! Irregular-sea response of the reference bridge: convergence in frequencies and directions,
//! the long-crested limit of the spreading, and the mean drag of the current.

use crate::support::common;

use floatbridge::frequency::response;
use floatbridge::hydro::PontoonHydro;
use floatbridge::statistics::sea_response::{self, DragOptions, SeaResponse};
use floatbridge::structure::Bridge;
use floatbridge::waves::{SeaState, SeaStates, SpreadingSpec};

fn seas() -> SeaStates {
    SeaStates::load(common::default_model_path().parent().unwrap().join("seastates.toml")).unwrap()
}

fn analyse(b: &Bridge, h: &PontoonHydro, sea: &SeaState, n_omega: usize) -> SeaResponse {
    let resp = response::standard_set(b);
    let a = &b.model().analysis;
    let omegas: Vec<f64> = (0..n_omega)
        .map(|i| a.omega_range[0] + (a.omega_range[1] - a.omega_range[0]) * i as f64 / (n_omega - 1) as f64)
        .collect();
    let r = sea_response::analyse(b, h, &resp, sea, &omegas, 0.0, &DragOptions::default()).unwrap();
    assert!(r.drag.converged, "drag linearisation converged");
    r
}

#[test]
fn std_converges_when_frequencies_and_directions_are_doubled() {
    let b = common::default_bridge(&[]);
    let h = PontoonHydro::load(&b).unwrap();
    let mut sea = seas().case("540").unwrap().clone();
    let n_dir = sea.spreading.unwrap().n_directions;
    let base = analyse(&b, &h, &sea, 300);
    let freq = analyse(&b, &h, &sea, 600);
    sea.spreading = Some(SpreadingSpec { s: 2.0, n_directions: 2 * n_dir });
    let dirs = analyse(&b, &h, &sea, 300);
    let (d1, w1) = common::max_rel_std_diff(&base, &freq);
    let (d2, w2) = common::max_rel_std_diff(&base, &dirs);
    eprintln!("doubling frequencies: {:.3} % ({w1}); doubling directions: {:.3} % ({w2})", 100.0 * d1, 100.0 * d2);
    assert!(d1 < 0.01 && d2 < 0.01, "std changed by {:.2} % ({w1}) / {:.2} % ({w2})", 100.0 * d1, 100.0 * d2);
}

#[test]
fn very_narrow_spreading_approaches_the_long_crested_answer() {
    let b = common::default_bridge(&[]);
    let h = PontoonHydro::load(&b).unwrap();
    let long = seas().case("530").unwrap().clone();
    let mut narrow = long.clone();
    narrow.spreading = Some(SpreadingSpec { s: 1.0e6, n_directions: 101 });
    let (a, c) = (analyse(&b, &h, &long, 300), analyse(&b, &h, &narrow, 300));
    let (d, which) = common::max_rel_std_diff(&a, &c);
    assert!(d < 0.02, "long-crested vs s = 1e6: {:.2} % ({which})", 100.0 * d);
    // And a broad spreading differs clearly (it is not a no-op).
    let mut broad = long.clone();
    broad.spreading = Some(SpreadingSpec { s: 2.0, n_directions: 101 });
    let (d2, _) = common::max_rel_std_diff(&a, &analyse(&b, &h, &broad, 300));
    assert!(d2 > 0.1, "s = 2 must change the response ({d2})");
}

#[test]
fn current_gives_a_mean_drag_response_and_more_damping() {
    let b = common::default_bridge(&[]);
    let h = PontoonHydro::load(&b).unwrap();
    let s = seas();
    let with = analyse(&b, &h, s.case("533").unwrap(), 300);
    let mut without_sea = s.case("533").unwrap().clone();
    without_sea.current = None;
    let without = analyse(&b, &h, &without_sea, 300);
    let (i, _) = response::find(&with.responses, floatbridge::frequency::response::Quantity::YG, "Pos3").unwrap();
    // The following current (towards −Y) pushes the middle of the bridge towards −Y_G.
    // (The arch carries a uniform lateral load mostly by axial force: the mean is small.)
    assert!(with.mean[i] < -1e-5, "mean YG Pos3 {}", with.mean[i]);
    assert!(without.mean.iter().all(|m| *m == 0.0));
    // The mean relative velocity raises the linearised drag damping of every pontoon in y.
    for (p, q) in with.drag.elements.iter().zip(&without.drag.elements) {
        assert!(
            p.damping[1] > q.damping[1],
            "sway drag damping with current {} vs without {}",
            p.damping[1],
            q.damping[1]
        );
    }
}
