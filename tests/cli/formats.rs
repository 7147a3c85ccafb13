//! `--format csv|parquet` on every command that writes tables: the Parquet file read back equals
//! the CSV to the last bit, and carries units, table name and provenance.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::Field;

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli_formats").join(name);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `args` twice, with `--format csv` and `--format parquet`, into `<name>/csv` and
/// `<name>/parquet`; returns both directories.
fn run_both(name: &str, args: &[&str]) -> (PathBuf, PathBuf) {
    let base = scratch(name);
    let dirs = (base.join("csv"), base.join("parquet"));
    for (format, dir) in [("csv", &dirs.0), ("parquet", &dirs.1)] {
        let out = Command::new(env!("CARGO_BIN_EXE_floatbridge"))
            .args(args)
            .args(["--format", format, "--out"])
            .arg(dir)
            .output()
            .expect("binary runs");
        assert!(out.status.success(), "{args:?} --format {format}: {}", String::from_utf8_lossy(&out.stderr));
    }
    dirs
}

/// `dirs.1/<stem>.parquet` holds exactly the values of `dirs.0/<stem>.csv`: text equal, floats
/// equal bit for bit, integers equal, a missing value where the CSV has an empty cell or `NaN`.
fn assert_same_table(dirs: &(PathBuf, PathBuf), stem: &str) {
    let csv_path = dirs.0.join(format!("{stem}.csv"));
    let pq_path = dirs.1.join(format!("{stem}.parquet"));
    assert!(!dirs.1.join(format!("{stem}.csv")).exists(), "{stem}: --format parquet wrote a CSV");
    let mut csv = csv::Reader::from_path(&csv_path).unwrap_or_else(|e| panic!("{}: {e}", csv_path.display()));
    let header: Vec<String> = csv.headers().unwrap().iter().map(String::from).collect();
    let records: Vec<csv::StringRecord> = csv.records().map(Result::unwrap).collect();

    let reader = SerializedFileReader::new(fs::File::open(&pq_path).unwrap()).unwrap();
    let meta = reader.metadata().file_metadata();
    let names: Vec<String> = meta.schema_descr().columns().iter().map(|c| c.name().to_string()).collect();
    assert_eq!(names, header, "{stem}: column names");
    let kv = meta.key_value_metadata().cloned().unwrap_or_default();
    let get = |k: &str| kv.iter().find(|e| e.key == k).and_then(|e| e.value.clone()).unwrap_or_default();
    assert_eq!(get("floatbridge.table"), stem);
    assert!(get("floatbridge.units").starts_with('{'), "{stem}: units {}", get("floatbridge.units"));
    assert_eq!(get("floatbridge.model_sha256").len(), 64, "{stem}: provenance");
    assert!(get("floatbridge.command_line").contains("--format parquet"), "{stem}: command line");

    let rows: Vec<_> = reader.get_row_iter(None).unwrap().map(Result::unwrap).collect();
    assert_eq!(rows.len(), records.len(), "{stem}: row count");
    assert!(!rows.is_empty(), "{stem}: empty table");
    for (i, (row, rec)) in rows.iter().zip(&records).enumerate() {
        assert_eq!(row.len(), rec.len(), "{stem}: row {i} length");
        for (c, (_, field)) in row.get_column_iter().enumerate() {
            let cell = &rec[c];
            let same = match field {
                Field::Str(s) => s == cell,
                Field::Double(x) => cell.parse::<f64>().map(f64::to_bits) == Ok(x.to_bits()),
                Field::Long(n) => cell.parse::<i64>() == Ok(*n),
                Field::Null => cell.is_empty() || cell == "NaN",
                other => panic!("{stem}: unexpected parquet field {other:?}"),
            };
            assert!(same, "{stem}: row {i} column {}: parquet {field:?}, csv `{cell}`", header[c]);
        }
    }
}

#[test]
fn stats_parquet_equals_csv() {
    let dirs = run_both("stats", &["stats", "--case", "532"]);
    for stem in ["stats", "spectra"] {
        assert_same_table(&dirs, stem);
    }
}

#[test]
fn static_parquet_equals_csv() {
    let dirs = run_both("static", &["static", "--load", "Pos3:FZ=-6396", "--load", "Pos1:FY=-6101"]);
    assert_same_table(&dirs, "static");
}

#[test]
fn matrices_dof_table_parquet_equals_csv() {
    let dirs = run_both("matrices", &["matrices", "--omega", "0.5"]);
    assert_same_table(&dirs, "dofs");
    assert!(dirs.1.join("M.mtx").is_file(), "the matrices stay Matrix Market files");
}

#[test]
fn time_regular_wave_parquet_equals_csv() {
    let args = [
        "time",
        "--regular-period",
        "7",
        "--duration",
        "20",
        "--lead-in",
        "10",
        "--ramp",
        "5",
        "--omega-max",
        "3",
        "--dt",
        "0.05",
    ];
    let dirs = run_both("time_regular", &args);
    for stem in ["regular", "series", "stats", "spectra", "compare"] {
        assert_same_table(&dirs, stem);
    }
}

#[test]
fn time_decay_parquet_equals_csv() {
    let args = ["time", "--decay", "Y2", "--duration", "60", "--omega-max", "3", "--dt", "0.05"];
    let dirs = run_both("time_decay", &args);
    for stem in ["decay", "decay_summary"] {
        assert_same_table(&dirs, stem);
    }
}

#[test]
fn modes_and_sweep_parquet_equal_csv() {
    let dirs = run_both("modes", &["modes", "--n", "4"]);
    assert_same_table(&dirs, "modes");
    let dirs = run_both("sweep", &["sweep", "--case", "532", "--dirs", "-91:-89:1"]);
    assert_same_table(&dirs, "sweep");
}
