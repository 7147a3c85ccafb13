//! Nothing lost: a run killed by SIGINT or SIGTERM mid-analysis leaves the previous complete file
//! (or none) under each final name and no temporary file behind.

use std::process::Command;
use std::time::{Duration, Instant};

fn files(dir: &std::path::Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| r.map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect())
        .unwrap_or_default();
    v.sort();
    v
}

#[test]
fn killed_runs_leave_whole_files_and_no_temporaries() {
    let dir = crate::support::hydro::scratch("reliability_interrupt");
    let o = dir.display().to_string();
    // A complete previous result, which an interrupted run must not damage.
    let ok = Command::new(env!("CARGO_BIN_EXE_floatbridge"))
        .args(["rao", "--dir", "-90", "--periods", "6:8:0.5", "--out", &o])
        .output()
        .unwrap();
    assert!(ok.status.success(), "{}", String::from_utf8_lossy(&ok.stderr));
    let before = std::fs::read(dir.join("rao.csv")).unwrap();
    // Kill after increasing delays, so that some kills land while the files are written.
    for (i, delay_ms) in [50u64, 150, 300, 500, 800, 1200].iter().enumerate() {
        let sig = if i % 2 == 0 { "INT" } else { "TERM" };
        let mut child = Command::new(env!("CARGO_BIN_EXE_floatbridge"))
            .args(["rao", "--dir", "-90", "--dir", "-60", "--periods", "3:16:0.01", "--dofs", "all", "--out", &o])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(*delay_ms));
        let _ = Command::new("kill").args([format!("-{sig}"), child.id().to_string()]).status();
        let t = Instant::now();
        while child.try_wait().unwrap().is_none() {
            assert!(t.elapsed() < Duration::from_secs(120), "child did not end after SIG{sig}");
            std::thread::sleep(Duration::from_millis(20));
        }
        let names = files(&dir);
        assert!(names.iter().all(|n| !n.ends_with(".tmp")), "temporary file left after SIG{sig}: {names:?}");
        // rao.csv is either the previous complete file or a complete new one (header + rows,
        // ending with a newline).
        let now = std::fs::read(dir.join("rao.csv")).unwrap();
        assert!(now == before || now.ends_with(b"\n") && now.len() > before.len(), "partial rao.csv after SIG{sig}");
        for name in names.iter().filter(|n| n.ends_with(".csv")) {
            let text = std::fs::read_to_string(dir.join(name)).unwrap();
            let cols = text.lines().next().unwrap().split(',').count();
            assert!(text.ends_with('\n') && text.lines().all(|l| l.split(',').count() == cols), "partial {name}");
        }
    }
}
