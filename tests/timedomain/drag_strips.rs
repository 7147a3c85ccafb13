//! The time domain with drag strips (src/hydro/drag.rs) against the frequency domain: the same
//! elements, the same linearised coefficients, deterministic amplitudes over exactly one repeat
//! period, so the realised wave variance is exact and the standard deviations must agree to the
//! model differences (modal reduction, radiation fit, frequency grids), as for the point element.

use crate::support::common;

use floatbridge::frequency::response;
use floatbridge::hydro::PontoonHydro;
use floatbridge::statistics::sea_response::{self, DragOptions};
use floatbridge::timedomain::bridge::driver::{RunConfig, simulate};
use floatbridge::timedomain::bridge::loads::{BridgeLoads, DragModel};
use floatbridge::timedomain::bridge::reduced::{ReducedBridge, ReductionOptions, stiffness_only};
use floatbridge::timedomain::bridge::synthesis::{SynthesisOptions, WaveRecord};
use floatbridge::timedomain::core::signal::series_stats;
use floatbridge::waves::SeaStates;

#[test]
fn linearised_strip_drag_matches_the_frequency_domain() {
    let bridge = common::default_bridge(&["pontoon_type.drag.distribution=\"strips\""]);
    let hydro = PontoonHydro::load(&bridge).unwrap();
    let model = ReducedBridge::build(&bridge, &hydro, &ReductionOptions::default()).unwrap();
    assert!(model.drag.len() > 8 * 20, "{} drag elements", model.drag.len());
    let seas = SeaStates::load(common::default_model_path().parent().unwrap().join("seastates.toml")).unwrap();
    let sea = seas.case("532").unwrap();
    let resp = stiffness_only(&response::standard_set(&bridge));
    let omegas = sea_response::omega_grid(&bridge);
    let fd = sea_response::analyse(&bridge, &hydro, &resp, sea, &omegas, 0.0, &DragOptions::default()).unwrap();
    let period = 16384.0 * 0.1;
    let cfg = RunConfig { duration: period, output_dt: 0.1, ..Default::default() };
    let synth = SynthesisOptions { length: period, seed: 7, ..Default::default() };
    let waves = WaveRecord::irregular(&model, &bridge, &hydro, sea, &synth).unwrap();
    let drag = DragModel::Linearised(fd.drag.elements.clone());
    let mut loads = BridgeLoads::new(&model, &waves, drag, model.mean_current(Some(sea))).unwrap();
    let sim = simulate(&model, &mut loads, &model.response_matrix(&resp), &cfg, None).unwrap();
    let big = fd.stats.iter().map(|s| s.std).fold(0.0, f64::max);
    let mut worst = (0.0f64, String::new());
    for (r, s) in fd.stats.iter().enumerate() {
        if s.std <= 1e-6 * big {
            continue;
        }
        let td = series_stats(sim.values.column(r).as_slice(), sim.sample_dt).unwrap().std;
        let d = (td / s.std - 1.0).abs();
        if d > worst.0 {
            worst = (d, format!("{} {}", resp[r].quantity.name(), resp[r].position));
        }
    }
    eprintln!(
        "strips, linearised drag, one repeat period: largest |TD/FD − 1| = {:.2} % ({})",
        100.0 * worst.0,
        worst.1
    );
    assert!(worst.0 < 0.03, "{worst:?}");
}
