//! `floatbridge calibrate` end to end: measured CSV in, report.json (issue schema), report.md,
//! errors.svg and a calibrated.toml that the other subcommands run; reader errors name the line.

use crate::support::calibrate::*;
use floatbridge::calibrate::measured;
use floatbridge::model::ModelFile;
use floatbridge::structure::Bridge;
use std::process::Command;

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("floatbridge-calibrate-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_floatbridge"))
}

/// Static deflections ZG at Pos1–Pos5 under a load at Pos1, Pos3 and Pos5 of a girder with
/// f_EI = 1.2 (15 observations, 2 % noise), written as a measured CSV in `dir`.
fn stiffer_girder_statics(dir: &std::path::Path) -> std::path::PathBuf {
    let s = setup(&[]);
    let mut t = Vec::new();
    for at in ["Pos1", "Pos3", "Pos5"] {
        for p in ["Pos1", "Pos2", "Pos3", "Pos4", "Pos5"] {
            t.push((format!("{at}:FZ=-6396"), "ZG", p));
        }
    }
    let refs: Vec<(&str, &str, &str)> = t.iter().map(|(c, r, p)| (c.as_str(), *r, *p)).collect();
    let data = measured(&s, &statics(&refs), &["girder.f_ei=1.2"], 2);
    let csv = dir.join("static.csv");
    std::fs::write(&csv, measured::to_csv(&data, &["synthetic: f_EI = 1.2".into()])).unwrap();
    csv
}

#[test]
fn calibrate_writes_the_report_and_a_runnable_calibrated_model() {
    let dir = temp_dir("run");
    let csv = stiffer_girder_statics(&dir);
    let out = dir.join("out");
    let st = bin()
        .args(["calibrate", "--measured"])
        .arg(&csv)
        .args([
            "--effects",
            "girder_bending_stiffness,end_spring_stiffness",
            "--holdout",
            "case=Pos5:FZ=-6396",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    for f in ["report.json", "report.md", "errors.svg", "calibrated.toml"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    for k in ["effects", "rejected", "error_before", "error_after", "holdout_before", "holdout_after", "observations"] {
        assert!(j.get(k).is_some(), "key {k} missing");
    }
    for k in ["rms_log", "median_abs_log", "within_10pct", "n"] {
        assert!(j["error_before"].get(k).is_some() && j["holdout_after"].get(k).is_some(), "{k}");
    }
    let e = &j["effects"][0];
    assert_eq!(e["name"], "girder_bending_stiffness");
    for k in ["parameters", "uncertainty", "weighted_error_reduction"] {
        assert!(e.get(k).is_some(), "effect key {k}");
    }
    let f_ei = e["parameters"]["f_ei"].as_f64().unwrap();
    let u = e["uncertainty"]["f_ei"].as_f64().unwrap();
    assert!((f_ei - 1.2).abs() < 2.0 * u, "f_ei {f_ei} ± {u}");
    let o = &j["observations"][0];
    for k in ["kind", "case", "response", "position", "measured", "before", "after"] {
        assert!(o.get(k).is_some(), "observation key {k}");
    }
    assert_eq!(j["observations"].as_array().unwrap().len(), 15);
    assert_eq!(j["holdout_before"]["n"], 5);
    // The calibrated model carries the fitted value and loads from its own directory.
    let cal = ModelFile::load(&out.join("calibrated.toml"), &[]).unwrap();
    assert_eq!(cal.model.girder.f_ei, f_ei);
    Bridge::build(&cal).unwrap();
    let st = bin()
        .args(["modes", "--n", "4", "--model"])
        .arg(out.join("calibrated.toml"))
        .arg("--out")
        .arg(dir.join("modes"))
        .output()
        .unwrap();
    assert!(st.status.success(), "modes on calibrated.toml: {}", String::from_utf8_lossy(&st.stderr));
    assert!(std::fs::read_to_string(out.join("errors.svg")).unwrap().starts_with("<svg"));
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("girder_bending_stiffness") && md.contains("held out"));
}

/// `--holdout none`: the final fit on every observation. All 15 calibrate, the report has no
/// held-out error of its own and says so, and the effect is still found; `none` with another
/// filter is a usage error.
#[test]
fn holdout_none_fits_every_observation() {
    let dir = temp_dir("none");
    let csv = stiffer_girder_statics(&dir);
    let run = |holdout: &[&str]| {
        let mut c = bin();
        c.args(["calibrate", "--measured"])
            .arg(&csv)
            .args(["--effects", "girder_bending_stiffness,end_spring_stiffness"]);
        for h in holdout {
            c.args(["--holdout", h]);
        }
        c.arg("--out").arg(dir.join("out")).output().unwrap()
    };
    let st = run(&["none"]);
    assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    assert!(String::from_utf8_lossy(&st.stdout).contains("held out: none"));
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/report.json")).unwrap()).unwrap();
    assert_eq!(j["error_before"]["n"], 15);
    assert_eq!(j["holdout_before"]["n"], 0);
    assert!(j["holdout"].as_str().unwrap().starts_with("none"));
    let f_ei = j["effects"][0]["parameters"]["f_ei"].as_f64().unwrap();
    let u = j["effects"][0]["uncertainty"]["f_ei"].as_f64().unwrap();
    assert!((f_ei - 1.2).abs() < 2.0 * u, "f_ei {f_ei} ± {u}");
    let md = std::fs::read_to_string(dir.join("out/report.md")).unwrap();
    assert!(md.contains("Held out: none") && !md.contains("| held out |"), "{md}");
    let svg = std::fs::read_to_string(dir.join("out/errors.svg")).unwrap();
    assert!(svg.starts_with("<svg") && !svg.contains("held out ("), "one panel: the calibration observations");
    let st = run(&["none", "case=Pos5:FZ=-6396"]);
    assert_eq!(st.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&st.stderr).contains("none"));
}

#[test]
fn a_bad_measured_file_is_a_user_error_naming_the_line() {
    let dir = temp_dir("bad");
    let csv = dir.join("bad.csv");
    std::fs::write(&csv, "kind,case,response,position,label,direction_deg,period_s,value,uncertainty,unit\nperiod,,,,Y2,,,9.96,0.1,s\nstd,532,YG,Pos1,,-90,,0.06,0.004,kN\n").unwrap();
    let st = bin().args(["calibrate", "--measured"]).arg(&csv).arg("--out").arg(dir.join("out")).output().unwrap();
    assert_eq!(st.status.code(), Some(2));
    let err = String::from_utf8_lossy(&st.stderr);
    assert!(err.contains("bad.csv:3:") && err.contains("unit"), "{err}");
    // An unknown test number is reported with the observation's line, before any analysis.
    std::fs::write(&csv, "kind,case,response,position,label,direction_deg,period_s,value,uncertainty,unit\nstd,999,YG,Pos1,,-90,,0.06,0.004,m\n").unwrap();
    let st = bin().args(["calibrate", "--measured"]).arg(&csv).arg("--out").arg(dir.join("out")).output().unwrap();
    assert_eq!(st.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&st.stderr).contains("bad.csv:2"));
}
