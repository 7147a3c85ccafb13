//! Clear errors: malformed lines (file and line number), missing terms and headings, NaN,
//! frequencies and headings outside the data.

use crate::support::hydro as s;
use floatbridge::Error;
use floatbridge::hydro::{HydroDatabase, WamitConvention};

fn conv() -> WamitConvention {
    WamitConvention::nondimensional(1.025, 9.81, 1.0)
}

/// Writes a synthetic database, lets `edit` change one file's text, and reads it back.
fn read_edited(name: &str, ext: &str, edit: impl Fn(&str) -> String) -> Result<HydroDatabase, Error> {
    let db = s::database(6, &s::omegas(5, 0.4, 1.6), &s::headings_deg(30.0, 360.0), true, true);
    let dir = s::scratch(name);
    let stem = dir.join("p");
    db.write_wamit(&stem, &conv()).unwrap();
    let path = dir.join(format!("p.{ext}"));
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, edit(&text)).unwrap();
    HydroDatabase::read_wamit(&stem, &conv())
}

/// Replaces 0-based line `n` of `text`.
fn replace_line(text: &str, n: usize, with: &str) -> String {
    text.lines().enumerate().map(|(k, l)| if k == n { with } else { l }).collect::<Vec<_>>().join("\n")
}

fn drop_line(text: &str, n: usize) -> String {
    text.lines().enumerate().filter(|(k, _)| *k != n).map(|(_, l)| l).collect::<Vec<_>>().join("\n")
}

#[track_caller]
fn expect_parse(r: Result<HydroDatabase, Error>, ext: &str, line: usize, words: &[&str]) {
    match r {
        Err(Error::Parse { file, line: l, message }) => {
            assert!(file.ends_with(&format!("p.{ext}")), "{file}");
            assert_eq!(l, line, "{message}");
            for w in words {
                assert!(message.contains(w), "`{message}` lacks `{w}`");
            }
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn malformed_lines_name_file_and_line() {
    // Line 80 (1-based) of the .1 file is a finite-frequency row (rows 1-72 are the limits).
    expect_parse(read_edited("e_word", "1", |t| replace_line(t, 79, "6.28 1 x 1.0 2.0")), "1", 80, &["`x`"]);
    expect_parse(read_edited("e_cols", "1", |t| replace_line(t, 79, "6.28 1 1 1.0")), "1", 80, &["damping"]);
    expect_parse(read_edited("e_nan", "1", |t| replace_line(t, 79, "6.28 1 1 NaN 1.0")), "1", 80, &["finite"]);
    expect_parse(read_edited("e_cols3", "3", |t| replace_line(t, 9, "6.28 0.0 1 1.0 0.0 1.0")), "3", 10, &["columns"]);
    expect_parse(read_edited("e_hst", "hst", |t| replace_line(t, 2, "1 3 abc")), "hst", 3, &["`abc`"]);
    expect_parse(read_edited("e_mode0", "1", |t| replace_line(t, 79, "6.28 0 1 1.0 1.0")), "1", 80, &["mode index"]);
}

#[test]
fn duplicate_and_missing_terms_are_reported() {
    // Duplicate: line 74 repeats line 73's term.
    let r = read_edited("e_dup", "1", |t| {
        let l72 = t.lines().nth(72).unwrap().to_string();
        replace_line(t, 73, &l72)
    });
    expect_parse(r, "1", 74, &["twice"]);
    // Missing: drop the (1,5) term of the first finite frequency; the error points to that
    // frequency's first line (line 73).
    let r = read_edited("e_missing", "1", |t| drop_line(t, 72 + 4));
    expect_parse(r, "1", 73, &["(1,5)", "missing"]);
    // A heading missing for one period of the .3 file (12 headings x 6 modes per period).
    let r = read_edited("e_heading", "3", |t| (0..6).fold(t.to_string(), |acc, _| drop_line(&acc, 72 + 6)));
    expect_parse(r, "3", 73, &["heading 30", "missing"]);
    // One mode missing at one heading.
    let r = read_edited("e_mode", "3", |t| drop_line(t, 2));
    expect_parse(r, "3", 1, &["mode 3", "missing"]);
}

#[test]
fn frequencies_outside_the_data_are_out_of_range_with_the_range() {
    let db = s::database(6, &s::omegas(5, 0.4, 1.6), &s::headings_deg(30.0, 360.0), false, false);
    let dir = s::scratch("e_range");
    let stem = dir.join("p");
    db.write_wamit(&stem, &conv()).unwrap();
    let db = HydroDatabase::read_wamit(&stem, &conv()).unwrap();
    for r in [db.added_mass(1.7).map(|_| ()), db.damping(0.3).map(|_| ()), db.added_mass(f64::NAN).map(|_| ())] {
        match r {
            Err(Error::OutOfRange { file, message }) => {
                assert!(file.ends_with("p.1"), "{file}");
                assert!(message.contains("0.4") && message.contains("1.6"), "{message}");
            }
            other => panic!("{other:?}"),
        }
    }
    // Excitation below the data without hydrostatics, and above.
    for w in [0.1, 2.0] {
        match db.excitation(w, 0.0) {
            Err(Error::OutOfRange { file, message }) => {
                assert!(file.ends_with("p.3"), "{file}");
                assert!(message.contains("frequency"), "{message}");
            }
            other => panic!("{other:?}"),
        }
    }
    assert!(db.excitation(1.6, 0.0).is_ok() && db.excitation(0.4, 0.0).is_ok());
}

#[test]
fn headings_outside_a_half_circle_table_are_out_of_range() {
    let betas: Vec<f64> = (0..=6).map(|k| (30.0 * k as f64).to_radians()).collect();
    let db = s::database(6, &s::omegas(4, 0.5, 1.5), &betas, false, false);
    assert!(db.excitation(1.0, 180f64.to_radians()).is_ok());
    assert!(db.excitation(1.0, -1e-12).is_ok(), "tolerance at the arc end");
    match db.excitation(1.0, 200f64.to_radians()) {
        Err(Error::OutOfRange { message, .. }) => assert!(message.contains("200"), "{message}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn missing_files_are_io_errors_with_the_path() {
    let dir = s::scratch("e_nofile");
    let err = HydroDatabase::read_wamit(&dir.join("none"), &conv()).unwrap_err();
    assert!(matches!(&err, Error::Io { path, .. } if path.ends_with("none.1")), "{err}");
    let bad = WamitConvention::nondimensional(0.0, 9.81, 1.0);
    assert!(matches!(HydroDatabase::read_wamit(&dir.join("none"), &bad), Err(Error::Input { .. })));
}
