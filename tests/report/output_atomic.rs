//! Atomic writes and CSV tables.

use std::fs;
use std::path::{Path, PathBuf};

use floatbridge::C64;
use floatbridge::report::output::{CsvTable, c64_header, fmt_c64, fmt_f64, write_atomic, write_text_atomic};

/// A fresh, empty directory under the cargo target tmp dir.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("output_atomic").join(name);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> =
        fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    names
}

#[test]
fn creates_missing_parent_directories() {
    let dir = scratch("parents");
    let path = dir.join("a/b/c/out.txt");
    write_text_atomic(&path, "hello\n").unwrap();
    assert_eq!(fs::read_to_string(&path).unwrap(), "hello\n");
    // Only the target is left behind: no temporary file.
    assert_eq!(entries(&dir.join("a/b/c")), ["out.txt"]);
}

#[test]
fn overwrite_replaces_content_completely() {
    let dir = scratch("overwrite");
    let path = dir.join("out.bin");
    write_atomic(&path, &[7u8; 10_000]).unwrap();
    write_atomic(&path, b"short").unwrap();
    assert_eq!(fs::read(&path).unwrap(), b"short");
    assert_eq!(entries(&dir), ["out.bin"]);
}

#[test]
fn failed_write_returns_error_and_leaves_no_temp_file() {
    let dir = scratch("failure");
    let target = dir.join("occupied");
    fs::create_dir(&target).unwrap();
    fs::write(target.join("keep.txt"), "x").unwrap();
    let err = write_text_atomic(&target, "data").unwrap_err();
    // The error names the target path.
    assert!(err.to_string().contains("occupied"), "{err}");
    assert!(matches!(err, floatbridge::Error::Io { .. }));
    assert_eq!(entries(&dir), ["occupied"]);
    assert_eq!(entries(&target), ["keep.txt"]);
}

#[test]
fn parent_that_is_a_file_is_an_error() {
    let dir = scratch("parent_file");
    fs::write(dir.join("file"), "x").unwrap();
    assert!(write_text_atomic(&dir.join("file/out.txt"), "data").is_err());
    assert_eq!(fs::read_to_string(dir.join("file")).unwrap(), "x");
}

#[test]
fn csv_table_round_trips_through_a_csv_reader() {
    let dir = scratch("csv");
    let [re, im] = c64_header("H");
    let mut table = CsvTable::new(["label", "omega_rad_s", re.as_str(), im.as_str()]);
    let rows = [
        ("plain", 0.1, C64::new(1.0 / 3.0, -2.5e-9)),
        ("has, comma", 1e-7, C64::new(f64::MAX, 0.0)),
        ("has \"quotes\"\nand newline", 2.0, C64::new(-0.0, 6.02214076e23)),
    ];
    for (label, w, h) in rows {
        let [hr, hi] = fmt_c64(h);
        table.push_row([label.to_string(), fmt_f64(w), hr, hi]);
    }
    let path = dir.join("t.csv");
    table.write(&path).unwrap();
    assert_eq!(fs::read_to_string(&path).unwrap(), table.to_string());

    let mut reader = csv::Reader::from_path(&path).unwrap();
    assert_eq!(reader.headers().unwrap(), vec!["label", "omega_rad_s", "H_re", "H_im"]);
    let back: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(back.len(), rows.len());
    for (rec, (label, w, h)) in back.iter().zip(rows) {
        assert_eq!(&rec[0], label);
        assert_eq!(rec[1].parse::<f64>().unwrap().to_bits(), w.to_bits());
        assert_eq!(rec[2].parse::<f64>().unwrap().to_bits(), h.re.to_bits());
        assert_eq!(rec[3].parse::<f64>().unwrap().to_bits(), h.im.to_bits());
    }
}

#[test]
#[should_panic(expected = "CSV row has 1 cells but the header has 2 columns")]
fn csv_row_length_must_match_header() {
    let mut t = CsvTable::new(["a", "b"]);
    t.push_row(["only one"]);
}
