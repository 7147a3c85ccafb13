//! Sea-state file: the shipped inputs/seastates.toml against the paper's Table 4, and validation.

use std::path::{Path, PathBuf};

use floatbridge::Error;
use floatbridge::waves::{SeaStates, Spectrum};

fn shipped() -> SeaStates {
    SeaStates::load(Path::new(env!("CARGO_MANIFEST_DIR")).join("inputs/seastates.toml")).unwrap()
}

#[test]
fn shipped_file_reproduces_table4() {
    let sea = shipped();
    let table = Path::new(env!("CARGO_MANIFEST_DIR")).join("validation/paper/table4_seastates.csv");
    let text = std::fs::read_to_string(&table).expect("validation/paper/table4_seastates.csv is in the repository");
    let mut n = 0;
    for line in text.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let f: Vec<&str> = line.split(',').collect();
        let num = |i: usize| f[i].parse::<f64>().unwrap();
        let case = sea.case(f[0]).unwrap();
        match case.spectrum {
            Spectrum::Jonswap { hs, tp, gamma } => {
                assert_eq!((hs, tp, gamma), (num(3), num(4), num(5)), "case {}", f[0])
            }
            _ => panic!("case {} should be JONSWAP", f[0]),
        }
        assert_eq!(case.direction_deg, num(1));
        assert_eq!(case.current.map_or(0.0, |c| c.speed_m_s), num(2));
        if let Some(c) = case.current {
            assert_eq!(c.direction_deg, case.direction_deg, "following current assumed");
        }
        match f.get(6).map(|s| s.trim()).filter(|s| !s.is_empty()) {
            Some(s) => {
                let spec = case.spreading.unwrap();
                // s from Table 4; the number of directions is our convergence choice (≥ the paper's 101).
                assert_eq!(spec.s, s.parse::<f64>().unwrap());
                assert!(spec.n_directions >= 101 && spec.n_directions % 2 == 1, "{}", spec.n_directions);
                assert_eq!(case.directions(0.0).len(), spec.n_directions);
            }
            None => {
                assert!(case.spreading.is_none());
                assert_eq!(case.directions(0.5).len(), 1);
                assert!((case.directions(0.5)[0].theta - (case.direction_deg + 0.5).to_radians()).abs() < 1e-15);
            }
        }
        assert_eq!(case.duration_s, 10800.0);
        assert!((case.hs() - num(3)).abs() < 1e-15);
        n += 1;
    }
    assert_eq!(n, 6);
    assert_eq!(sea.iter().count(), 6);
}

fn parse(text: &str) -> Result<SeaStates, Error> {
    SeaStates::parse(text, Path::new("test/seastates.toml"))
}

fn input_field(text: &str) -> String {
    match parse(text) {
        Err(Error::Input { file, field, .. }) => {
            assert_eq!(file, "test/seastates.toml");
            field
        }
        other => panic!("expected an input error, got {other:?}"),
    }
}

const GOOD: &str = "[case.1]\nhs = 1.0\ntp = 5.0\ngamma = 3.3\ndirection_deg = -90.0\n";

#[test]
fn invalid_values_name_the_field() {
    assert!(parse(GOOD).is_ok());
    assert_eq!(input_field(&GOOD.replace("hs = 1.0", "hs = -1.0")), "case.1.hs");
    assert_eq!(input_field(&GOOD.replace("hs = 1.0", "hs = nan")), "case.1.hs");
    assert_eq!(input_field(&GOOD.replace("tp = 5.0", "tp = 0.0")), "case.1.tp");
    assert_eq!(input_field(&GOOD.replace("gamma = 3.3", "gamma = 0.5")), "case.1.gamma");
    assert_eq!(input_field(&GOOD.replace("direction_deg = -90.0", "direction_deg = inf")), "case.1.direction_deg");
    assert_eq!(input_field(&GOOD.replace("hs = 1.0", "hs = 101.0")), "case.1.hs");
    assert_eq!(input_field(&GOOD.replace("direction_deg = -90.0", "direction_deg = 361.0")), "case.1.direction_deg");
    assert!(parse(&GOOD.replace("direction_deg = -90.0", "direction_deg = -360.0")).is_ok());
    assert_eq!(input_field(&format!("{GOOD}duration_s = 0.0\n")), "case.1.duration_s");
    assert_eq!(input_field(&GOOD.replace("gamma = 3.3\n", "")), "case.1.gamma");
    assert_eq!(input_field(&format!("{GOOD}spectrum_csv = \"x.csv\"\n")), "case.1.spectrum_csv");
    let current = |speed: &str| format!("{GOOD}[case.1.current]\nspeed_m_s = {speed}\ndirection_deg = 0.0\n");
    assert!(parse(&current("0.92")).is_ok());
    assert_eq!(input_field(&current("-0.1")), "case.1.current.speed_m_s");
    let current_dir = format!("{GOOD}[case.1.current]\nspeed_m_s = 0.5\ndirection_deg = 1e6\n");
    assert_eq!(input_field(&current_dir), "case.1.current.direction_deg");
    let spreading = |s: &str, n: &str| format!("{GOOD}[case.1.spreading]\ns = {s}\nn_directions = {n}\n");
    assert_eq!(parse(&spreading("2.0", "51")).unwrap().case("1").unwrap().directions(0.0).len(), 51);
    assert_eq!(input_field(&spreading("0.0", "51")), "case.1.spreading.s");
    assert_eq!(input_field(&spreading("2.0", "0")), "case.1.spreading.n_directions");
    let default_n = format!("{GOOD}[case.1.spreading]\ns = 2.0\n");
    assert_eq!(parse(&default_n).unwrap().case("1").unwrap().spreading.unwrap().n_directions, 101);
    assert_eq!(input_field("case = {}\n"), "case");
    assert!(matches!(parse(GOOD).unwrap().case("999"), Err(Error::Input { field, .. }) if field == "case.999"));
}

#[test]
fn unknown_keys_and_syntax_errors_name_the_line() {
    let line_of = |text: &str| match parse(text) {
        Err(Error::Parse { line, message, .. }) => (line, message),
        other => panic!("expected a parse error, got {other:?}"),
    };
    let (line, msg) = line_of(&GOOD.replace("gamma = 3.3", "gama = 3.3"));
    assert_eq!(line, 4, "{msg}");
    assert!(msg.contains("gama"), "{msg}");
    let (line, msg) = line_of(&format!("{GOOD}[case.1.current]\nspeed = 1.0\n"));
    assert_eq!(line, 7, "{msg}");
    let (line, _) = line_of("[case.1]\nhs = = 1\n");
    assert_eq!(line, 2);
    let (_, msg) = line_of(&GOOD.replace("direction_deg = -90.0\n", ""));
    assert!(msg.contains("direction_deg"), "{msg}");
    assert!(matches!(SeaStates::load("/nonexistent/seastates.toml"), Err(Error::Io { .. })));
}

#[test]
fn tabulated_spectrum_path_is_relative_to_the_toml_file() {
    let dir: PathBuf = std::env::temp_dir().join(format!("floatbridge_waves_seastate_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("measured.csv"), "omega_rad_s,density\n0.5,0.0\n1.0,0.08\n1.5,0.0\n").unwrap();
    let toml = "[case.m]\nspectrum_csv = \"measured.csv\"\ndirection_deg = 0.0\n";
    std::fs::write(dir.join("sea.toml"), toml).unwrap();
    let sea = SeaStates::load(dir.join("sea.toml")).unwrap();
    let case = sea.case("m").unwrap();
    // Triangle of area 0.04 m²: Hs = 4√0.04 = 0.8 m.
    assert!((case.hs() - 0.8).abs() < 1e-12);
    assert_eq!(case.spectrum_csv.as_deref(), Some(dir.join("measured.csv").as_path()));
    std::fs::write(dir.join("bad.toml"), "[case.m]\nspectrum_csv = \"missing.csv\"\ndirection_deg = 0.0\n").unwrap();
    assert!(matches!(SeaStates::load(dir.join("bad.toml")), Err(Error::Io { .. })));
}

/// The discretised sea keeps the exact Hs when the grid holds most of its energy, and is refused
/// (naming the file and the peak period) when the grid holds less than half of it: the rescaling
/// to Hs would then make a different sea.
#[test]
fn a_sea_is_discretised_only_on_a_grid_that_holds_most_of_its_energy() {
    use floatbridge::waves::seastate::MIN_CAPTURED_FRACTION;
    let seas = parse(GOOD).unwrap();
    let sea = seas.case("1").unwrap();
    let grid = |lo: f64, hi: f64| -> Vec<f64> { (0..400).map(|i| lo + (hi - lo) * i as f64 / 399.0).collect() };
    let trapezoid =
        |w: &[f64], s: &[f64]| -> f64 { (1..w.len()).map(|i| 0.5 * (w[i] - w[i - 1]) * (s[i] + s[i - 1])).sum() };
    // Tp = 5 s: ωp = 1.257 rad/s. The whole spectrum, and its upper half only, are accepted.
    for (lo, hi) in [(0.1, 4.0), (1.257, 6.0)] {
        let w = grid(lo, hi);
        let fraction = sea.spectrum.captured_fraction(&w).unwrap();
        assert!(fraction >= MIN_CAPTURED_FRACTION, "{lo}..{hi}: {fraction}");
        let m0 = trapezoid(&w, &sea.discretise(&w).unwrap());
        assert!((4.0 * m0.sqrt() - 1.0).abs() < 1e-12, "Hs on {lo}..{hi}: {}", 4.0 * m0.sqrt());
    }
    // Above 1.6 rad/s lies less than half of the energy, below 0.9 rad/s almost none.
    for (lo, hi) in [(1.6, 6.0), (0.1, 0.9)] {
        let w = grid(lo, hi);
        assert!(sea.spectrum.captured_fraction(&w).unwrap() < MIN_CAPTURED_FRACTION);
        match sea.discretise(&w) {
            Err(Error::Input { file, field, message }) => {
                assert_eq!((file.as_str(), field.as_str()), ("test/seastates.toml", "case.1.tp"));
                assert!(message.contains("peak period 5 s"), "{message}");
            }
            other => panic!("{lo}..{hi}: expected an input error, got {other:?}"),
        }
    }
}
