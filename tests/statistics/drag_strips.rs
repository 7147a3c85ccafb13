//! Drag spread over the hull (`pontoon_type.drag.distribution = "strips"`, src/hydro/drag.rs)
//! against the paper's point element: the limit of a vanishing plan gives the point element
//! back, the result converges with the number of strips, and the moment arms damp the torsion
//! (roll of the pontoons) that the point element cannot damp.

use crate::support::common;

use floatbridge::frequency::response::{self, Quantity};
use floatbridge::hydro::PontoonHydro;
use floatbridge::hydro::drag::drag_elements;
use floatbridge::statistics::sea_response::{self, DragOptions, SeaResponse};
use floatbridge::waves::SeaStates;

const STRIPS: &str = "pontoon_type.drag.distribution=\"strips\"";

fn analyse(overrides: &[&str], case: &str) -> SeaResponse {
    let b = common::default_bridge(overrides);
    let h = PontoonHydro::load(&b).unwrap();
    let seas = SeaStates::load(common::default_model_path().parent().unwrap().join("seastates.toml")).unwrap();
    let sea = seas.case(case).unwrap();
    let a = &b.model().analysis;
    let n = 120;
    let omegas: Vec<f64> =
        (0..n).map(|i| a.omega_range[0] + (a.omega_range[1] - a.omega_range[0]) * i as f64 / (n - 1) as f64).collect();
    let r =
        sea_response::analyse(&b, &h, &response::standard_set(&b), sea, &omegas, 0.0, &DragOptions::default()).unwrap();
    assert!(r.drag.converged);
    r
}

fn std_of(r: &SeaResponse, q: Quantity, pos: &str) -> f64 {
    r.stats[response::find(&r.responses, q, pos).unwrap().0].std
}

/// Strips on a pontoon of vanishing plan (0.02 m × 0.04 m) sit on its vertical axis. With the
/// centre of buoyancy moved to the keel, where the bottom cells are, and only the heave drag on,
/// every element sees the point element's kinematics and their shares add up to its area: the
/// sea-state statistics agree to the drag linearisation's tolerance.
#[test]
fn a_vanishing_plan_gives_the_point_element_back() {
    let common_set = ["pontoon_type.cob_below_waterline=2.58", "pontoon_type.drag.cd=[0.0, 0.0, 5.0]"];
    let point = analyse(&common_set, "532");
    let mut with = common_set.to_vec();
    with.extend([STRIPS, "pontoon_type.drag.plan=[0.02, 0.04]"]);
    let strips = analyse(&with, "532");
    let (d, at) = common::max_rel_std_diff(&strips, &point);
    eprintln!("vanishing plan: largest std difference {:.2e} ({at})", d);
    assert!(d < 2e-4, "{d} at {at}");
}

/// The strip solution converges: against 12 × 24 cells, 3 × 6 differs by at most 2 % in any std
/// and 6 × 12 by at most a third of that (the cells carry their exact second moments, so what
/// remains is the variation of the relative velocity over a cell).
#[test]
fn strips_converge_with_their_number() {
    let coarse = analyse(&[STRIPS], "532");
    let mid = analyse(&[STRIPS, "pontoon_type.drag.cells=[6, 12]"], "532");
    let fine = analyse(&[STRIPS, "pontoon_type.drag.cells=[12, 24]"], "532");
    let (d1, at1) = common::max_rel_std_diff(&coarse, &fine);
    let (d2, at2) = common::max_rel_std_diff(&mid, &fine);
    eprintln!("against 12 × 24 strips: 3 × 6 {:.3} % ({at1}), 6 × 12 {:.3} % ({at2})", 100.0 * d1, 100.0 * d2);
    assert!(d1 < 0.02, "{d1} at {at1}");
    assert!(d2 < d1 / 3.0, "{d2} at {at2} against {d1}");
}

/// The heave drag with moment arms damps the pontoons' roll, hence the girder torsion (RXG)
/// that the point element leaves undamped: on the pure heave drag (horizontal coefficients
/// zero) torsion at the middle falls by more than 3 %. (The vertical displacement falls too, by
/// a different mechanism: in beam sea the waves run along the 45 m pontoon, so the drag
/// excitation b·w_water averages over phases across the cells while the damping does not.)
#[test]
fn moment_arms_damp_the_torsion() {
    let heave_only = "pontoon_type.drag.cd=[0.0, 0.0, 5.0]";
    let point = analyse(&[heave_only], "532");
    let strips = analyse(&[heave_only, STRIPS], "532");
    let rx = std_of(&strips, Quantity::RXG, "Pos3") / std_of(&point, Quantity::RXG, "Pos3");
    let z = std_of(&strips, Quantity::ZG, "Pos3") / std_of(&point, Quantity::ZG, "Pos3");
    eprintln!("strips / point, heave drag only: RXG Pos3 {rx:.4}, ZG Pos3 {z:.4}");
    assert!(rx < 0.97, "torsion not damped: {rx}");
}

/// The damping the strips give a rigid rotation is their coefficient sum weighted by the lever
/// arm squared: for the roll of one pontoon (rotation about X_P) the bottom cells' ∑ c y² equals
/// ½ρC_z times the stadium's second moment of area ∫ y² dA (exact by construction), and the
/// elements of one pontoon add up to its reference areas.
#[test]
fn strip_coefficients_carry_the_areas_and_second_moments() {
    let b = common::default_bridge(&[STRIPS]);
    let els = drag_elements(&b);
    let m = b.model();
    let p0: Vec<_> = els.iter().filter(|e| e.pontoon == 0).collect();
    assert_eq!(els.len(), 8 * p0.len());
    let rho = m.environment.rho;
    for j in 0..3 {
        let c: f64 = p0.iter().map(|e| e.coeff[j]).sum();
        let want = 0.5 * rho * m.pontoon_type.drag.cd[j] * m.pontoon_type.drag.area[j];
        assert!((c - want).abs() < 1e-9 * want, "axis {j}: {c} vs {want}");
    }
    let p = &b.pontoons[0];
    let frame = floatbridge::frames::rotation_z(p.heading);
    let iyy: f64 = p0.iter().map(|e| e.coeff[2] * (frame.transpose() * (e.point - p.reference)).y.powi(2)).sum();
    let (w, l) = (22.0f64, 45.0f64);
    let (r, a) = (0.5 * w, 0.5 * (l - w));
    let pi = std::f64::consts::PI;
    let second_moment =
        w * (2.0 * a).powi(3) / 12.0 + pi * r.powi(4) / 4.0 + pi * r * r * a * a + 8.0 / 3.0 * a * r.powi(3);
    let want = 0.5 * rho * m.pontoon_type.drag.cd[2] * second_moment * m.pontoon_type.drag.area[2]
        / (w * 2.0 * a + pi * r * r);
    eprintln!("∑ c y² = {iyy:.4e}, ½ρC_z ∫y²dA = {want:.4e}");
    assert!((iyy / want - 1.0).abs() < 0.01, "{iyy} vs {want}");
}
