//! Bad input gives a clear message naming the file and field, exit code 2, and no panic.

use crate::support::common;

use std::process::Command;

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_floatbridge")).args(args).output().expect("binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!stderr.contains("panicked"), "panic on bad input: {stderr}");
    (out.status.code().unwrap_or(-1), stderr)
}

fn model_with(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(common::default_model_path()).unwrap();
    assert!(text.contains(from), "fixture text `{from}` not in the default model");
    // Keep the hydro paths valid: they are relative to the model file's directory.
    let inputs = common::default_model_path().parent().unwrap().display().to_string();
    let text = text.replacen(from, to, 1).replace("\"hydro/", &format!("\"{inputs}/hydro/"));
    common::temp_file("bad.toml", &text).display().to_string()
}

#[test]
fn bad_model_files_are_named_errors_with_exit_code_2() {
    let cases = [
        (model_with("f_ei = 1.0 ", "f_ei = 1.0\nf_eii = 2.0 "), "f_eii"),
        (model_with("mass = 1230.0", "mass = -1230.0"), "pontoon_type.mass"),
        (model_with("s = -398.4   # m, derived (see above)", "s = -500.0"), "pontoons.0.s"),
        (model_with("hydro = \"hydro/pontoon/pontoon\"", "hydro = \"hydro/pontoon/missing\""), "missing"),
        (model_with("rho = 1.025", "rho = nan"), "environment.rho"),
        (model_with("f_bc = 1.0 ", "f_bc = 1.0\nsupport_stiffness = [inf, inf, 0.0] "), "ends.support_stiffness.2"),
        (model_with("f_bc = 1.0 ", "f_bc = 1.0\nspring_x = -5.0 "), "ends.spring_x"),
        // Numbers far beyond any physical value: refused, not overflowed into a singular system.
        (model_with("mass = 462.0", "mass = 1e300"), "point_masses.0.mass"),
        (model_with("f_ei = 1.0 ", "f_ei = 1e300 "), "girder.f_ei"),
        (model_with("z = 8.8 ", "z = 1e300 "), "girder.z"),
        (model_with("z = 1.816", "z = -1e5"), "point_masses.0.z"),
        (model_with("direction_offset = 0.0", "direction_offset = 1e308"), "analysis.direction_offset"),
    ];
    for (path, field) in &cases {
        let (code, err) =
            run(&["modes", "--model", path, "--out", &std::env::temp_dir().join("fb-err").display().to_string()]);
        assert_eq!(code, 2, "exit code for `{field}`: {err}");
        assert!(err.contains(field), "message must name `{field}`: {err}");
        assert!(err.contains("bad.toml") || err.contains("missing"), "message must name the file: {err}");
    }
}

#[test]
fn bad_command_line_values_exit_with_2() {
    let tmp = std::env::temp_dir().join("fb-err2").display().to_string();
    // Periods whose frequency lies outside the hydrodynamic database.
    let (code, err) = run(&["rao", "--dir", "-90", "--periods", "1:2:0.5", "--out", &tmp]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("outside the database"), "{err}");
    let (code, err) = run(&["stats", "--case", "999", "--out", &tmp]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("999"), "{err}");
    let (code, err) = run(&["static", "--load", "Pos9:FZ=1", "--out", &tmp]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("Pos9"), "{err}");
    let (code, err) = run(&["modes", "--set", "girder.f_ei=-1", "--out", &tmp]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("girder.f_ei"), "{err}");
    let (code, err) = run(&["bench", "--n-dir", "0"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--n-dir"), "{err}");
}

/// The library names the option it refuses (`effects list`, `holdout filter`); the CLI names its
/// flag.
#[test]
fn calibrate_option_errors_name_the_flag() {
    let measured = concat!(env!("CARGO_MANIFEST_DIR"), "/validation/measured/table5_periods.csv");
    let out = std::env::temp_dir().join("fb-err-calibrate").display().to_string();
    let (code, err) = run(&["calibrate", "--measured", measured, "--holdout", "colour=red", "--out", &out]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--holdout `colour=red`"), "{err}");
    let (code, err) = run(&["calibrate", "--measured", measured, "--effects", "no_such_effect", "--out", &out]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--effects: unknown or unavailable effect `no_such_effect`"), "{err}");
}
