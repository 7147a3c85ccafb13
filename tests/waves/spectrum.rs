//! JONSWAP and tabulated spectra: moments, peak, exact normalisation, CSV input.

use std::f64::consts::PI;
use std::path::PathBuf;

use floatbridge::Error;
use floatbridge::numeric::quadrature_weights;
use floatbridge::statistics::spectral_moment;
use floatbridge::waves::Spectrum;

fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64).collect()
}

fn raw_m0(spectrum: &Spectrum, omegas: &[f64]) -> f64 {
    let density: Vec<f64> = omegas.iter().map(|w| spectrum.density(*w)).collect();
    spectral_moment(omegas, &density, 0).unwrap()
}

fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("floatbridge_waves_spectrum_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn continuous_jonswap_m0_is_hs2_over_16_within_one_percent() {
    // Grid to Ω = 30 rad/s; the ω⁻⁵ tail beyond it, 1.25 (ωp/Ω)⁴ of m0 (≈ 1e-6), is added.
    let omegas = grid(0.05, 30.0, 200_001);
    let wp = 2.0 * PI / 6.89;
    for (gamma, tol) in [(1.0, 1e-8), (3.3, 0.01), (2.8, 0.01), (3.62, 0.01)] {
        let s = Spectrum::jonswap(1.32, 6.89, gamma).unwrap();
        let tail = (1.0 - 0.287 * f64::ln(gamma)) * 1.25 * (wp / 30.0).powi(4);
        let rel = raw_m0(&s, &omegas) / (1.32f64.powi(2) / 16.0) + tail - 1.0;
        println!("gamma {gamma}: continuous m0 relative error {rel:.2e}");
        assert!(rel.abs() < tol, "gamma {gamma}: relative m0 error {rel}");
    }
}

#[test]
fn discretised_spectrum_integrates_exactly_to_hs2_over_16() {
    let s = Spectrum::jonswap(0.96, 4.74, 3.19).unwrap();
    // Uniform, coarse and strongly non-uniform grids: the normalisation is exact on each.
    let nonuniform: Vec<f64> = (0..60).map(|i| 0.3 + 0.002 * (i as f64).powi(2)).collect();
    for omegas in [grid(0.3, 4.0, 400), grid(0.8, 2.5, 12), nonuniform] {
        let d = s.discretise(&omegas).unwrap();
        let w = quadrature_weights(&omegas).unwrap();
        let m0: f64 = w.iter().zip(&d).map(|(w, s)| w * s).sum();
        assert!((m0 / (0.96f64.powi(2) / 16.0) - 1.0).abs() < 1e-13, "m0 {m0}");
        // The shape is only scaled: S_i / S(ω_i) is one constant, 1/captured_fraction.
        let scale = 1.0 / s.captured_fraction(&omegas).unwrap();
        for (o, di) in omegas.iter().zip(&d) {
            assert!((di - scale * s.density(*o)).abs() <= 1e-12 * di.max(1e-300));
        }
    }
    assert!(s.discretise(&[5.0, 4.0]).is_err());
    assert!(s.discretise(&[1e-3, 2e-3]).is_err(), "no energy on the grid must be an error");
}

#[test]
fn jonswap_peak_is_at_tp_and_gamma_sets_the_peak_ratio() {
    for (tp, gamma) in [(4.81, 3.04), (6.89, 2.8), (5.0, 1.0), (5.0, 7.0)] {
        let s = Spectrum::jonswap(1.0, tp, gamma).unwrap();
        let wp = 2.0 * PI / tp;
        let omegas = grid(0.5 * wp, 2.0 * wp, 300_001);
        let imax = (0..omegas.len()).fold(0, |b, i| if s.density(omegas[i]) > s.density(omegas[b]) { i } else { b });
        assert!((omegas[imax] - wp).abs() <= 1.5 * wp / 200_000.0, "tp {tp}: peak at {}", 2.0 * PI / omegas[imax]);
        // At ωp the JONSWAP / PM ratio is A_γ γ (the enhancement is γ^1 there).
        let pm = Spectrum::jonswap(1.0, tp, 1.0).unwrap();
        let ratio = s.density(wp) / pm.density(wp);
        assert!((ratio - (1.0 - 0.287 * gamma.ln()) * gamma).abs() < 1e-12);
    }
}

#[test]
fn jonswap_sigma_is_007_below_and_009_above_the_peak() {
    // The enhancement exponent r = exp(-(ω-ωp)²/(2σ²ωp²)) at ω = ωp(1 ± σ) equals e^{-1/2}.
    let (tp, gamma) = (5.0, 3.3);
    let wp = 2.0 * PI / tp;
    let s = Spectrum::jonswap(1.0, tp, gamma).unwrap();
    let pm = Spectrum::jonswap(1.0, tp, 1.0).unwrap();
    let a = 1.0 - 0.287 * gamma.ln();
    for (w, _sigma) in [(wp * (1.0 - 0.07), 0.07), (wp * (1.0 + 0.09), 0.09)] {
        let r = (s.density(w) / (a * pm.density(w))).ln() / gamma.ln();
        assert!((r - (-0.5f64).exp()).abs() < 1e-12, "r = {r}");
    }
}

#[test]
fn jonswap_is_finite_and_zero_far_below_the_peak() {
    let s = Spectrum::jonswap(1.0, 5.0, 3.3).unwrap();
    for w in [0.0, -1.0, 1e-300, 1e-10, 0.05] {
        let d = s.density(w);
        assert!((0.0..1e-30).contains(&d), "S({w}) = {d}");
    }
    assert!(Spectrum::jonswap(0.0, 5.0, 3.3).is_err());
    assert!(Spectrum::jonswap(1.0, 5.0, 0.9).is_err());
    assert!(Spectrum::jonswap(1.0, f64::NAN, 3.3).is_err());
}

#[test]
fn tabulated_spectrum_from_csv_round_trip() {
    let jonswap = Spectrum::jonswap(1.64, 4.87, 3.21).unwrap();
    let knots = grid(0.4, 4.0, 181);
    let mut text = String::from("# measured spectrum\nomega_rad_s,density\n");
    for w in &knots {
        text.push_str(&format!("{w:.17e},{:.17e}\n", jonswap.density(*w)));
    }
    let tab = Spectrum::from_csv(temp_file("ok.csv", &text)).unwrap();
    // At the knots the interpolant reproduces the data; between, it is linear; outside, zero.
    for w in &knots {
        assert!((tab.density(*w) - jonswap.density(*w)).abs() <= 1e-15 * jonswap.density(*w).max(1e-300));
    }
    let mid = 0.5 * (knots[50] + knots[51]);
    assert!((tab.density(mid) - 0.5 * (jonswap.density(knots[50]) + jonswap.density(knots[51]))).abs() < 1e-15);
    assert_eq!(tab.density(0.39), 0.0);
    assert_eq!(tab.density(4.01), 0.0);
    // Its Hs and Tp are those of the data it was sampled from.
    assert!((tab.hs() / 1.64 - 1.0).abs() < 0.01, "hs {}", tab.hs());
    assert!((tab.tp() - 4.87).abs() < 0.05, "tp {}", tab.tp());
    // Discretised on another grid it integrates to the table's own m0.
    let d = tab.discretise(&grid(0.1, 5.0, 333)).unwrap();
    let m0 = spectral_moment(&grid(0.1, 5.0, 333), &d, 0).unwrap();
    assert!((m0 / tab.target_m0() - 1.0).abs() < 1e-13);
}

fn parse_error_line(text: &str, name: &str) -> (usize, String) {
    match Spectrum::from_csv(temp_file(name, text)) {
        Err(Error::Parse { file, line, message }) => {
            assert!(file.ends_with(name), "file {file}");
            (line, message)
        }
        other => panic!("{name}: expected a parse error, got {other:?}"),
    }
}

#[test]
fn tabulated_csv_errors_name_file_and_line() {
    let (line, msg) = parse_error_line("omega_rad_s,density\n0.5,0.1\n0.4,0.2\n", "descending.csv");
    assert_eq!(line, 3, "{msg}");
    let (line, msg) = parse_error_line("omega_rad_s,density\n0.5,0.1\n0.6,-0.2\n", "negative.csv");
    assert_eq!(line, 3, "{msg}");
    let (line, msg) = parse_error_line("omega_rad_s,density\n0.5,0.1\n0.6,abc\n0.7,0.1\n", "text.csv");
    assert_eq!(line, 3, "{msg}");
    assert!(msg.contains("density"), "{msg}");
    let (line, msg) = parse_error_line("omega,S\n0.5,0.1\n", "header.csv");
    assert_eq!(line, 1, "{msg}");
    let (line, _) = parse_error_line("omega_rad_s,density\n0.5,0.1\n0.6\n", "short.csv");
    assert_eq!(line, 3);
    assert!(matches!(
        Spectrum::from_csv(temp_file("one.csv", "omega_rad_s,density\n0.5,0.1\n")),
        Err(Error::OutOfRange { .. })
    ));
    assert!(matches!(
        Spectrum::from_csv(temp_file("zero.csv", "omega_rad_s,density\n0.5,0\n0.6,0\n")),
        Err(Error::OutOfRange { .. })
    ));
    assert!(matches!(Spectrum::from_csv("/nonexistent/spectrum.csv"), Err(Error::Io { .. })));
}
