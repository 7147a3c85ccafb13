//! Peak readings (issue 11 §2.3): the peak and half-power width of an oscillator, the nearest of
//! two overlapping peaks, and the model's own peak readings of test 532 against its poles.

use crate::support::calibrate::{periods, setup};
use floatbridge::calibrate::peaks::{WINDOW, band, read_peak, readings};
use floatbridge::statistics::sea_response::DragOptions;
use floatbridge::structure::Bridge;

/// |H|² of a single-degree-of-freedom oscillator: ω_n = 1, damping ratio ζ.
fn sdof(omegas: &[f64], zeta: f64) -> Vec<f64> {
    omegas.iter().map(|w| 1.0 / ((1.0 - w * w).powi(2) + (2.0 * zeta * w).powi(2))).collect()
}

#[test]
fn peak_and_half_power_width_of_an_oscillator() {
    let omegas: Vec<f64> = (0..400).map(|i| 0.3 + 1.4 * i as f64 / 399.0).collect();
    for zeta in [0.02, 0.05, 0.15] {
        let p = read_peak(&omegas, &sdof(&omegas, zeta), 0.9, WINDOW).expect("peak");
        // Peak of |H|² at ω_n √(1 − 2ζ²); half-power width ≈ 2ζ ω_n for light damping.
        let expect = (1.0 - 2.0 * zeta * zeta).sqrt();
        assert!((p.omega - expect).abs() < 2e-3, "ζ {zeta}: peak {} vs {expect}", p.omega);
        assert!((p.half_power_width / (2.0 * zeta) - 1.0).abs() < 0.1, "ζ {zeta}: width {}", p.half_power_width);
        assert!(p.resolved);
    }
    // A broader peak is identified less precisely.
    let narrow = read_peak(&omegas, &sdof(&omegas, 0.02), 1.0, WINDOW).expect("peak").period_sigma(10800.0);
    let broad = read_peak(&omegas, &sdof(&omegas, 0.15), 1.0, WINDOW).expect("peak").period_sigma(10800.0);
    assert!(broad > 3.0 * narrow, "{broad} vs {narrow}");
}

#[test]
fn nearest_of_two_peaks_and_an_unresolved_side() {
    let omegas: Vec<f64> = (0..600).map(|i| 0.3 + 1.7 * i as f64 / 599.0).collect();
    let a = sdof(&omegas, 0.1);
    let b: Vec<f64> = omegas.iter().map(|w| w / 1.25).collect();
    let b = sdof(&b, 0.1);
    let sum: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x + y).collect();
    let p1 = read_peak(&omegas, &sum, 0.95, WINDOW).expect("first");
    let p2 = read_peak(&omegas, &sum, 1.3, WINDOW).expect("second");
    assert!((p1.omega - 1.0).abs() < 0.05 && (p2.omega - 1.25).abs() < 0.05, "{} {}", p1.omega, p2.omega);
    assert!(!p1.resolved || !p2.resolved);
    assert!(read_peak(&omegas, &vec![1.0; omegas.len()], 1.0, WINDOW).is_none());
}

/// The model's readings of test 532: each peak lies within its half-power width of the labelled
/// mode's damped pole, and the broad vertical peaks carry a larger identification uncertainty
/// than the lightly damped torsion peak.
#[test]
fn model_peaks_of_test_532_sit_near_their_poles() {
    let s = setup(&[]);
    let bridge = Bridge::build(&s.load(&[]).expect("model")).expect("bridge");
    let hydro = floatbridge::hydro::PontoonHydro::load(&bridge).expect("hydrodynamics");
    let obs = periods(&[("Z1", false), ("Z2", false), ("RX1", false), ("Y3", false)]);
    let refs: Vec<_> = obs.iter().collect();
    let peaks =
        readings(&bridge, &hydro, s.seastates.case("532").expect("case"), 10, 0.0, &refs, &DragOptions::default())
            .expect("peaks");
    let modes =
        floatbridge::calibrate::evaluate::modes_for_labels(&bridge, &hydro, 10, true, &["Z1", "Z2", "RX1", "Y3"])
            .expect("modes");
    for (o, p) in obs.iter().zip(&peaks) {
        let m = modes.iter().find(|m| m.label == o.label).expect("mode");
        let w_pole = std::f64::consts::TAU / m.damped_period;
        eprintln!(
            "{}: peak {:.2} s, pole {:.2} s, half-power width {:.3} rad/s, σ {:.2} s, resolved {}",
            o.label,
            p.period,
            m.damped_period,
            p.half_power_width,
            p.period_sigma(10800.0),
            p.resolved
        );
        // A peak is read within the window around its pole; without one, the pole is the reading.
        assert!(
            (p.omega / w_pole).ln().abs() <= 1.25f64.ln() + 1e-9,
            "{}: peak {} vs pole {}",
            o.label,
            p.omega,
            w_pole
        );
        if !p.visible {
            assert_eq!(p.period, m.damped_period);
            assert!((p.half_power_width - 2.0 * m.damping_ratio * w_pole).abs() < 1e-12);
        }
    }
    let rel = |i: usize| peaks[i].period_sigma(10800.0) / peaks[i].period;
    assert!(rel(0) > rel(2), "Z1 σ {} vs RX1 σ {}", rel(0), rel(2));
}

/// A maximum outside a lightly damped mode's band (here 12 % above a pole with ζ = 4 %) is
/// another mode's peak: it is not read as this one's (the reading falls back to the pole).
#[test]
fn a_peak_outside_the_modes_band_is_not_its_peak() {
    let omegas: Vec<f64> = (0..800).map(|i| 0.5 + i as f64 * 0.002).collect();
    let other = sdof(&omegas.iter().map(|w| w / 1.12).collect::<Vec<_>>(), 0.04);
    assert!((band(0.04) - 1.08).abs() < 1e-12 && band(0.2) == WINDOW && band(0.0) == 1.05);
    assert!(read_peak(&omegas, &other, 1.0, band(0.04)).is_none());
    let wide = read_peak(&omegas, &other, 1.0, WINDOW).expect("within the wide window");
    assert!((wide.omega / 1.12 - 1.0).abs() < 0.01, "{}", wide.omega);
}
