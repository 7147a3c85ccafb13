//! The rows of issue 15's table: each bad command line gives a clear error (exit code 2) before
//! any computation, and a closed stdout ends the process quietly.

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn scratch(name: &str) -> std::path::PathBuf {
    crate::support::hydro::scratch(&format!("reliability_cli_{name}"))
}

/// Runs the binary; returns (exit code, stderr, seconds).
fn run(args: &[&str]) -> (i32, String, f64) {
    let t = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_floatbridge")).args(args).output().expect("binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!stderr.contains("panicked"), "panic on {args:?}: {stderr}");
    (out.status.code().unwrap_or(-1), stderr, t.elapsed().as_secs_f64())
}

#[track_caller]
fn refused(args: &[&str], words: &[&str]) {
    let (code, err, secs) = run(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{args:?}: `{err}` lacks `{w}`");
    }
    // Refused up front: no analysis ran (the default model's solve alone takes longer).
    assert!(secs < 5.0, "{args:?} took {secs:.1} s");
}

#[test]
fn non_finite_directions_are_refused_and_nothing_is_written() {
    let out = scratch("dir");
    let o = out.display().to_string();
    refused(&["rao", "--dir", "inf", "--out", &o], &["--dir", "finite"]);
    refused(&["rao", "--dir", "nan", "--out", &o], &["--dir", "finite"]);
    refused(&["matrices", "--omega", "0.8", "--dir", "nan", "--out", &o], &["--dir"]);
    refused(&["stats", "--case", "532", "--dir-offset", "nan", "--out", &o], &["--dir-offset"]);
    assert!(!out.join("rao.csv").exists());
}

#[test]
fn directions_beyond_one_turn_are_refused() {
    let o = scratch("turn").display().to_string();
    refused(&["rao", "--dirs", "0:720:90", "--out", &o], &["--dir", "[-360, 360]", "450"]);
    refused(&["stats", "--case", "532", "--dir-offset", "400", "--out", &o], &["--dir-offset", "400"]);
    refused(
        &["stats", "--case", "532", "--set", "analysis.direction_offset=1e308", "--out", &o],
        &["analysis.direction_offset", "[-360, 360]"],
    );
    refused(&["time", "--regular-period", "6", "--dir", "1e9", "--out", &o], &["--dir", "1e9"]);
}

/// A sea the analysis grid cannot see (Tp typed as 0.69 s for 6.89 s, or 69 s) would be
/// rescaled to its Hs on the grid and analysed as another sea; it is refused, naming the field.
#[test]
fn a_spectrum_off_the_analysis_grid_is_refused_naming_its_field() {
    let dir = scratch("offgrid");
    let o = dir.join("out").display().to_string();
    let paper = std::fs::read_to_string(floatbridge::analysis::paper_seastates_path()).unwrap();
    for (tp, share) in [("0.69", "only 0.000 %"), ("69", "only 45.2")] {
        let text = paper.replace("tp = 6.89", &format!("tp = {tp}"));
        assert_ne!(text, paper);
        let file = dir.join(format!("seas_{tp}.toml"));
        std::fs::write(&file, text).unwrap();
        let f = file.display().to_string();
        refused(&["stats", "--case", "532", "--seastates", &f, "--out", &o], &[&f, "case.532.tp", share, "50 %"]);
    }
    assert!(!dir.join("out").join("stats.csv").exists());
}

#[test]
fn an_existing_file_as_output_directory_is_refused_before_the_analysis() {
    let dir = scratch("outfile");
    let file = dir.join("taken");
    std::fs::write(&file, "x").unwrap();
    let f = file.display().to_string();
    refused(&["modes", "--out", &f], &["taken", "not a directory"]);
    refused(&["rao", "--dir", "-90", "--out", &f], &["not a directory"]);
    refused(&["stats", "--case", "532", "--out", &f], &["not a directory"]);
    refused(&["sweep", "--case", "532", "--out", &f], &["not a directory"]);
    refused(&["static", "--load", "Pos3:FZ=-1", "--out", &f], &["not a directory"]);
    refused(&["time", "--case", "532", "--out", &f], &["not a directory"]);
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
}

#[test]
fn huge_sizes_are_refused_with_the_limit_named() {
    let o = scratch("huge").display().to_string();
    refused(
        &["stats", "--case", "532", "--set", "analysis.n_omega=1000000000", "--out", &o],
        &["analysis.n_omega", "limit"],
    );
    refused(&["time", "--case", "532", "--duration", "1e12", "--out", &o], &["--duration", "limit"]);
    refused(&["time", "--regular-period", "1e12", "--out", &o], &["limit"]);
    refused(&["sweep", "--case", "532", "--dirs", "-1e9:1e9:0.1", "--out", &o], &["--dirs", "limit of 3601"]);
    refused(&["rao", "--dir", "-90", "--periods", "3:16:1e-9", "--out", &o], &["--periods", "limit"]);
    refused(&["modes", "--n", "1000000", "--out", &o], &["--n", "limit"]);
    refused(&["modes", "--set", "girder.element_length=1e-6", "--out", &o], &["girder.element_length", "limit"]);
    refused(&["static", "--load", "s=nan:FZ=1", "--out", &o], &["s=nan", "arc position"]);
    refused(&["static", "--load", "s=1e9:FZ=1", "--out", &o], &["s=1e9", "outside the girder"]);
    refused(&["static", "--load", "Pos3:FZ=1e308", "--out", &o], &["Pos3:FZ=1e308", "1e12"]);
    refused(&["bench", "--n-omega", "1000000000", "--n-dir", "1"], &["--n-omega", "limit of 10000"]);
    refused(&["bench", "--n-omega", "10000", "--n-dir", "3601"], &["--n-omega × --n-dir", "limit"]);
    refused(&["bench", "--repeat", "1000000000000"], &["--repeat", "limit of 100"]);
    // 64 × 64 drag strips per pontoon: the wave record of the time domain would hold 1.2e10
    // values; refused before the reduced model is built.
    refused(
        &[
            "time",
            "--case",
            "532",
            "--set",
            "pontoon_type.drag.distribution=\"strips\"",
            "--set",
            "pontoon_type.drag.cells=[64, 64]",
            "--out",
            &o,
        ],
        &["pontoon_type.drag.cells", "limit"],
    );
    refused(
        &["stats", "--case", "532", "--set", "pontoon_type.drag.cells=[0, 6]", "--out", &o],
        &["pontoon_type.drag.cells.0"],
    );
    refused(
        &[
            "stats",
            "--case",
            "532",
            "--set",
            "pontoon_type.drag.distribution=\"strips\"",
            "--set",
            "pontoon_type.drag.plan=[0, 45]",
            "--out",
            &o,
        ],
        &["pontoon_type.drag.plan.0"],
    );
}

#[test]
fn a_closed_stdout_ends_the_run_quietly() {
    // `floatbridge layout | head -0`: the reader is gone before the first line is printed. The
    // read end is closed before the child is spawned: with `Stdio::piped()` and the parent's
    // copy dropped afterwards, a child that another test thread forks at that moment holds a
    // copy of the read end until it execs, and a short output then fits into the pipe unread
    // (exit 0 instead of SIGPIPE: seen under load).
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let mut child = Command::new(env!("CARGO_BIN_EXE_floatbridge"))
        .args(["layout"])
        .stdout(Stdio::from(writer))
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(t.elapsed() < Duration::from_secs(60), "no exit after the pipe closed");
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    assert!(!err.contains("panicked") && !err.contains("failed printing"), "{err}");
    // Ended by SIGPIPE, silently, like any Unix filter (a panic would exit with 101).
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(status.signal(), Some(libc_sigpipe()), "{status:?}: {err}");
}

fn libc_sigpipe() -> i32 {
    13
}
