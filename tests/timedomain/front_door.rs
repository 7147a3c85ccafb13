//! The options of `Analysis::time_domain` that `floatbridge time` passes: the analysed duration
//! of every check (`TimeDomainOptions::duration`) and the progress report.

use floatbridge::Error;
use floatbridge::analysis::{Analysis, ProgressCallback, TimeDomainOptions};
use floatbridge::timedomain::verify::{Drag, RegularWave};
use std::sync::{Arc, Mutex};

const WAVE: RegularWave = RegularWave { period: 8.05, amplitude: 1.0, direction_deg: -90.0, drag: Drag::None };

#[test]
fn the_duration_and_the_progress_report_reach_the_regular_wave_and_decay_checks() {
    let a = Analysis::paper_bridge().unwrap();
    let reports = Arc::new(Mutex::new(Vec::new()));
    let seen = Arc::clone(&reports);
    let mut opts = TimeDomainOptions::default();
    (opts.run.dt, opts.run.lead_in, opts.run.ramp) = (0.02, 50.0, 20.0);
    opts.duration = Some(40.0);
    opts.progress = Some(ProgressCallback::new(move |done, total| seen.lock().unwrap().push((done, total))));
    let td = a.time_domain(&opts).unwrap();
    let c = td.regular_wave(&WAVE).unwrap();
    // 40 s analysed, not the default 20 periods (161 s).
    let span = c.simulation.time.last().unwrap() - c.simulation.time[0];
    assert!((span - 40.0).abs() <= c.simulation.sample_dt + 1e-9, "{span}");
    let last = *reports.lock().unwrap().last().expect("no progress was reported");
    assert_eq!(last.0, last.1, "the last report is not the end of the run");
    assert_eq!(last.1, ((50.0 + 40.0) / 0.02_f64).round() as usize);
    assert_eq!(td.decay("Y2").unwrap().duration, 40.0);
}

#[test]
fn a_bad_duration_is_refused_by_the_regular_wave_and_decay_checks_naming_the_field() {
    let a = Analysis::paper_bridge().unwrap();
    let mut opts = TimeDomainOptions { duration: Some(-5.0), ..Default::default() };
    opts.run.dt = 0.05;
    let td = a.time_domain(&opts).unwrap();
    for e in [td.regular_wave(&WAVE).unwrap_err(), td.decay("Y2").unwrap_err()] {
        assert!(matches!(&e, Error::Usage(m) if m.contains("`run.duration`")), "{e}");
    }
}
