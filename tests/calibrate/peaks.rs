//! Peak readings (issue 11 §2.3): the peak and half-power width of an oscillator, the nearest of
//! two overlapping peaks, the model's own peak readings of test 532 against its poles, and the
//! mirror-symmetry parts the modes are read from.

use crate::support::calibrate::{periods, setup};
use floatbridge::calibrate::peaks::{Mirror, Parity, WINDOW, band, read_peak, readings};
use floatbridge::frequency::response::{Quantity, displacement};
use floatbridge::statistics::sea_response::{self, DragOptions};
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

/// The default bridge, its hydrodynamics and the mirror pairs of Pos1–Pos5.
fn mirrored_bridge() -> (Bridge, floatbridge::hydro::PontoonHydro, Mirror, floatbridge::calibrate::evaluate::Setup) {
    let s = setup(&[]);
    let bridge = Bridge::build(&s.load(&[]).expect("model")).expect("bridge");
    let hydro = floatbridge::hydro::PontoonHydro::load(&bridge).expect("hydrodynamics");
    let nodes: Vec<usize> = (1..=5).map(|i| bridge.named_node(&format!("Pos{i}")).expect("position")).collect();
    let mirror = Mirror::of(&bridge, &nodes).expect("Pos1–Pos5 are mirrored about the middle");
    assert_eq!((mirror.pairs.len(), mirror.centre.len()), (2, 1));
    (bridge, hydro, mirror, s)
}

/// Spectra of the mirror probes of `q` and of the plain displacements at Pos1–Pos5.
fn parts_and_whole(
    bridge: &Bridge,
    hydro: &floatbridge::hydro::PontoonHydro,
    mirror: &Mirror,
    sea: &floatbridge::waves::SeaState,
    offset_deg: f64,
    q: Quantity,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let probes = mirror.probes(q);
    let mut responses: Vec<_> = probes.iter().map(|(r, _)| r.clone()).collect();
    let nodes: Vec<usize> = (1..=5).map(|i| bridge.named_node(&format!("Pos{i}")).expect("position")).collect();
    responses.extend(nodes.iter().map(|&n| displacement(q, "", n)));
    let omegas = sea_response::omega_grid(bridge);
    let r = sea_response::analyse(bridge, hydro, &responses, sea, &omegas, offset_deg, &DragOptions::default())
        .expect("sea response");
    let sum = |class: Option<Parity>| -> Vec<f64> {
        (0..omegas.len())
            .map(|k| {
                r.spectra
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| match class {
                        Some(c) => *i < probes.len() && probes[*i].1 == c,
                        None => *i >= probes.len(),
                    })
                    .map(|(_, sp)| sp[k])
                    .sum()
            })
            .collect()
    };
    (sum(Some(Parity::Symmetric)), sum(Some(Parity::Antisymmetric)), sum(None))
}

/// The symmetric and antisymmetric parts sum to the plain sum over Pos1–Pos5 in any sea (the
/// cross-spectra cancel), here a short-crested sea turned 1° off the bridge's axis of symmetry;
/// and a mirror-symmetric bridge in long-crested waves along its axis of symmetry (−90°) has no
/// antisymmetric response at all. (A short-crested sea about −90° has: its oblique components
/// each excite the antisymmetric modes, and their variances add.)
#[test]
fn mirror_parts_sum_to_the_whole_and_a_symmetric_sea_excites_no_antisymmetric_part() {
    let (bridge, hydro, mirror, s) = mirrored_bridge();
    let sea = s.seastates.case("540").expect("short-crested test 540");
    let long_crested = s.seastates.case("532").expect("long-crested test 532");
    for q in [Quantity::YG, Quantity::ZG, Quantity::RXG] {
        let (sym, anti, whole) = parts_and_whole(&bridge, &hydro, &mirror, sea, 1.0, q);
        let top = whole.iter().copied().fold(0.0, f64::max);
        assert!(top > 0.0);
        for k in 0..whole.len() {
            assert!((sym[k] + anti[k] - whole[k]).abs() <= 1e-9 * top, "{q:?} at {k}");
        }
        let anti_top = anti.iter().copied().fold(0.0, f64::max);
        assert!(anti_top > 1e-3 * top, "{q:?}: 1° off the axis excites the antisymmetric part ({anti_top} vs {top})");
        let (sym0, anti0, _) = parts_and_whole(&bridge, &hydro, &mirror, long_crested, 0.0, q);
        let sym_top = sym0.iter().copied().fold(0.0, f64::max);
        let anti_top = anti0.iter().copied().fold(0.0, f64::max);
        assert!(
            anti_top < 1e-12 * sym_top,
            "{q:?}: antisymmetric part {anti_top} in a symmetric sea (symmetric {sym_top})"
        );
    }
}

/// Each labelled mode's shape at Pos1–Pos5 has the mirror parity its half-wave count implies:
/// odd counts symmetric, even counts antisymmetric.
#[test]
fn mode_parity_follows_the_half_wave_count() {
    let (bridge, hydro, mirror, _) = mirrored_bridge();
    let labels = ["Y2", "Z1", "Z2", "Z3", "RX1", "Y3", "RX2"];
    let modes = floatbridge::calibrate::evaluate::modes_for_labels(&bridge, &hydro, 10, true, &labels).expect("modes");
    for label in labels {
        let m = modes.iter().find(|m| m.label == label).expect("mode");
        let q = match m.dominant.name() {
            "Y" => Quantity::YG,
            "Z" => Quantity::ZG,
            _ => Quantity::RXG,
        };
        let expect = if m.half_waves % 2 == 1 { Parity::Symmetric } else { Parity::Antisymmetric };
        let p = mirror.parity_index(|n| displacement(q, "", n).evaluate_static(m.shape.as_slice()));
        assert_eq!(mirror.parity(q, m.shape.as_slice()), expect, "{label}: parity index {p}");
    }
}

/// RX2 is antisymmetric: in test 532 from −90° the sea does not excite it and its reading is its
/// pole, although the whole RXG sum has a maximum inside RX2's band (Y3's torsion, a symmetric
/// mode, nearer Y3's pole than RX2's); 1° off the axis RX2 shows its own peak in its band.
#[test]
fn an_antisymmetric_mode_is_read_from_the_antisymmetric_part() {
    let (bridge, hydro, mirror, s) = mirrored_bridge();
    let sea = s.seastates.case("532").expect("case");
    let obs = periods(&[("RX2", false)]);
    let refs: Vec<_> = obs.iter().collect();
    let modes =
        floatbridge::calibrate::evaluate::modes_for_labels(&bridge, &hydro, 10, true, &["RX2", "Y3"]).expect("modes");
    let pole = |l: &str| std::f64::consts::TAU / modes.iter().find(|m| m.label == l).expect("mode").damped_period;
    let rx2 = modes.iter().find(|m| m.label == "RX2").expect("RX2");
    let at =
        |offset: f64| readings(&bridge, &hydro, sea, 10, offset, &refs, &DragOptions::default()).expect("peaks")[0];
    let p0 = at(0.0);
    assert_eq!(p0.parity, Parity::Antisymmetric);
    assert!(!p0.visible && p0.period == rx2.damped_period, "{p0:?}");
    let (_, _, whole) = parts_and_whole(&bridge, &hydro, &mirror, sea, 0.0, Quantity::RXG);
    let omegas = sea_response::omega_grid(&bridge);
    let wave = sea.spectrum.discretise(&omegas).expect("spectrum");
    let rao: Vec<f64> = whole.iter().zip(&wave).map(|(r, w)| if *w > 1e-12 { r / w } else { 0.0 }).collect();
    let other = read_peak(&omegas, &rao, pole("RX2"), band(rx2.damping_ratio)).expect("a maximum in RX2's band");
    assert!(
        (other.omega / pole("Y3")).ln().abs() < (other.omega / pole("RX2")).ln().abs(),
        "the whole sum's maximum at {} rad/s is nearer Y3 ({}) than RX2 ({})",
        other.omega,
        pole("Y3"),
        pole("RX2")
    );
    let p1 = at(1.0);
    assert!(p1.visible, "{p1:?}");
    assert!((p1.omega / pole("RX2")).ln().abs() <= band(rx2.damping_ratio).ln(), "{p1:?}");
}
