//! `floatbridge time` from the command line: named errors with exit code 2 on bad input, and
//! the output files of a short irregular-sea run in the documented formats.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_floatbridge")).arg("time").args(args).output().expect("binary runs")
}

fn out_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("timedomain_bridge_cli").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Exit code 2 and a message naming the problem.
fn assert_user_error(args: &[&str], needle: &str) {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(stderr.contains(needle), "{args:?}: expected `{needle}` in `{stderr}`");
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
}

#[test]
fn bad_input_is_a_named_error_with_exit_code_2() {
    let dir = out_dir("errors");
    let d = dir.to_str().unwrap();
    assert_user_error(&["--out", d], "exactly one of --case, --regular-period and --decay");
    assert_user_error(&["--case", "999", "--out", d], "case.999");
    assert_user_error(&["--case", "532", "--duration", "-5", "--out", d], "--duration");
    assert_user_error(&["--case", "532", "--dt", "0", "--out", d], "--dt");
    assert_user_error(&["--case", "532", "--series", "XX:Pos3", "--out", d], "unknown quantity `XX`");
    assert_user_error(&["--case", "532", "--series", "Pos9", "--out", d], "--series: response selection: field `Pos9`");
    assert_user_error(&["--regular-period", "7", "--drag", "linearised", "--out", d], "linearised needs a sea state");
    assert_user_error(&["--regular-period", "-7", "--out", d], "--regular-period");
    assert_user_error(&["--decay", "Q9", "--omega-max", "3", "--out", d], "unknown mode `Q9`");
    assert!(!dir.join("stats.csv").exists(), "nothing is written on error");
}

fn header(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap().lines().next().unwrap_or_default().to_string()
}

#[test]
fn short_irregular_run_writes_documented_outputs() {
    let dir = out_dir("run532");
    let args = [
        "--case",
        "532",
        "--duration",
        "120",
        "--lead-in",
        "60",
        "--ramp",
        "30",
        "--dt",
        "0.02",
        "--omega-max",
        "3",
        "--out",
        dir.to_str().unwrap(),
    ];
    let out = run(&args);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}\n{}", stdout, String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("steps/s"), "{stdout}");
    assert_eq!(header(&dir.join("stats.csv")), "case,response,position,unit,std,tz_s,expected_max,mean");
    assert_eq!(header(&dir.join("spectra.csv")), "case,response,position,omega_rad_s,density");
    assert_eq!(
        header(&dir.join("compare.csv")),
        "case,response,position,unit,fd_std,fd_std_full,td_std,ratio,sampling_error,z,fd_mean,td_mean,fd_tz_s,td_tz_s"
    );
    assert!(header(&dir.join("series.csv")).starts_with("time_s,eta_m,YG_Pos3_m,ZG_Pos3_m,RXG_Pos3_deg"));
    // One stats row per response of the standard set, all finite, in the `stats` order.
    let stats = std::fs::read_to_string(dir.join("stats.csv")).unwrap();
    let rows: Vec<Vec<&str>> = stats.lines().skip(1).map(|l| l.split(',').collect()).collect();
    let file =
        floatbridge::model::ModelFile::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/bridge.toml")), &[])
            .unwrap();
    let bridge = floatbridge::structure::Bridge::build(&file).unwrap();
    assert_eq!(rows.len(), floatbridge::frequency::response::standard_set(&bridge).len());
    assert_eq!((rows[0][1], rows[0][2], rows[0][3]), ("YG", "Pos1", "m"));
    for r in &rows {
        assert_eq!(r[0], "532");
        assert!(r[4..].iter().all(|v| v.parse::<f64>().is_ok_and(f64::is_finite)), "{r:?}");
    }
    // Output samples every 0.1 s over the 120 s window.
    let series = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    assert_eq!(series.lines().count(), 1 + 1201);
    assert!(std::fs::read_to_string(dir.join("compare.svg")).unwrap().starts_with("<svg"));
}
