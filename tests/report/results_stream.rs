//! Result tables at scale: Parquet equals CSV to the last bit, streaming equals the in-memory
//! path, a killed run leaves no partial file, peak memory does not grow with the directions.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use floatbridge::frequency::response;
use floatbridge::frequency::solve::{self, DirectionalTransfer, RaoSolver};
use floatbridge::report::measure::run_child;
use floatbridge::report::table::{Format, Provenance, TableWriter};
use floatbridge::report::transfer::{self, TransferTable};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::{Field, Row, RowAccessor};

use crate::support::common;

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("results_stream").join(name);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

const PERIODS: [f64; 4] = [4.0, 6.5, 9.0, 14.0];
const DIRS: [f64; 5] = [-90.0, -67.5, 0.0, 33.3, 180.0];

/// The reduced case: standard responses, four periods, five directions.
fn reduced() -> (Vec<response::Response>, DirectionalTransfer, RaoSolver<'static>) {
    reduced_with(&DIRS)
}

fn reduced_with(dirs: &[f64]) -> (Vec<response::Response>, DirectionalTransfer, RaoSolver<'static>) {
    let bridge = common::default_bridge(&[]);
    let resp = response::standard_set(&bridge);
    let rao = solve::raos(&bridge, &resp, &PERIODS, dirs).unwrap();
    let solver = RaoSolver::new(&bridge, &resp, &PERIODS).unwrap();
    (resp, rao, solver)
}

fn meta() -> floatbridge::report::table::TableMeta {
    transfer::meta("rao", Provenance::of_run(Some(&common::default_model_path())).unwrap())
}

fn field_text(f: &Field) -> String {
    match f {
        Field::Str(s) => s.clone(),
        Field::Double(x) => format!("{:016x}", x.to_bits()),
        other => panic!("unexpected parquet field {other:?}"),
    }
}

#[test]
fn parquet_read_back_equals_csv_to_the_last_bit() {
    let (resp, rao, _) = reduced();
    let dir = scratch("roundtrip");
    let table = TransferTable { responses: &resp, rao: &rao, meta: meta() };
    let n_csv = table.write(&dir.join("rao.csv")).unwrap();
    let n_pq = table.write(&dir.join("rao.parquet")).unwrap();
    assert_eq!(n_csv, n_pq);
    assert_eq!(n_csv as usize, resp.len() * DIRS.len() * PERIODS.len());

    let mut csv = csv::Reader::from_path(dir.join("rao.csv")).unwrap();
    let header: Vec<String> = csv.headers().unwrap().iter().map(String::from).collect();
    let names: Vec<String> = transfer::columns().into_iter().map(|c| c.name).collect();
    assert_eq!(header, names);
    let kinds: Vec<bool> = transfer::columns().iter().map(|c| c.unit.is_empty()).collect();

    let reader = SerializedFileReader::new(fs::File::open(dir.join("rao.parquet")).unwrap()).unwrap();
    let kv = reader.metadata().file_metadata().key_value_metadata().cloned().unwrap_or_default();
    let get = |k: &str| kv.iter().find(|e| e.key == k).and_then(|e| e.value.clone()).unwrap_or_default();
    assert!(get("floatbridge.units").contains("\"period_s\":\"s\""), "{}", get("floatbridge.units"));
    assert!(get("floatbridge.convention.time_dependence").contains("+i omega t"));
    assert!(get("floatbridge.convention.direction").contains("towards"));
    assert_eq!(get("floatbridge.model_sha256").len(), 64);
    assert!(get("floatbridge.program").starts_with("floatbridge "));

    let rows: Vec<Row> = reader.get_row_iter(None).unwrap().map(Result::unwrap).collect();
    let records: Vec<csv::StringRecord> = csv.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), records.len());
    for (i, (row, rec)) in rows.iter().zip(&records).enumerate() {
        for (c, (_, field)) in row.get_column_iter().enumerate() {
            let from_csv = if kinds[c] && !matches!(field, Field::Double(_)) {
                rec[c].to_string()
            } else {
                format!("{:016x}", rec[c].parse::<f64>().unwrap().to_bits())
            };
            assert_eq!(field_text(field), from_csv, "row {i} column {}", names[c]);
        }
    }
}

#[test]
fn streaming_in_chunks_is_identical_to_the_in_memory_path() {
    let dirs: Vec<f64> = (0..11).map(|i| -150.0 + 27.5 * i as f64).collect();
    let (resp, rao, solver) = reduced_with(&dirs);
    let dir = scratch("stream");
    let whole = dir.join("whole.csv");
    TransferTable { responses: &resp, rao: &rao, meta: meta() }.write(&whole).unwrap();
    for chunk in [1, 3, 4, 10] {
        let chunks = RaoSolver::direction_chunks(dirs.len(), chunk);
        assert!(chunks.len() > 1, "chunk {chunk}: {chunks:?}");
        assert!(chunks.iter().all(|r| r.len() >= 2), "{chunks:?}");
        assert_eq!(chunks.iter().map(|r| r.len()).sum::<usize>(), dirs.len());
        for format in [Format::Csv, Format::Parquet] {
            let path = dir.join(format!("chunked{chunk}.{}", format.extension()));
            let mut w = TableWriter::create(&path, format, transfer::columns(), &meta()).unwrap();
            let mut buf = DirectionalTransfer::default();
            for r in &chunks {
                solver.directions_into(&dirs[r.clone()], &mut buf).unwrap();
                transfer::write_rows(&mut w, &resp, &buf).unwrap();
            }
            w.finish().unwrap();
            if format == Format::Csv {
                assert!(fs::read(&path).unwrap() == fs::read(&whole).unwrap(), "chunk {chunk}: CSV differs");
            } else {
                let reader = SerializedFileReader::new(fs::File::open(&path).unwrap()).unwrap();
                let mut csv = csv::Reader::from_path(&whole).unwrap();
                let amp_col = 5;
                for (row, rec) in reader.get_row_iter(None).unwrap().zip(csv.records()) {
                    let v = row.unwrap().get_double(amp_col).unwrap();
                    assert_eq!(v.to_bits(), rec.unwrap()[amp_col].parse::<f64>().unwrap().to_bits());
                }
            }
        }
    }
}

/// Temporary files (`.rao.csv.<pid>.<n>.tmp`) in `dir` and their sizes.
fn temp_files(dir: &Path) -> Vec<(String, u64)> {
    let Ok(rd) = fs::read_dir(dir) else { return Vec::new() };
    rd.filter_map(Result::ok)
        .map(|e| (e.file_name().to_string_lossy().into_owned(), e.metadata().map_or(0, |m| m.len())))
        .filter(|(n, _)| n.ends_with(".tmp"))
        .collect()
}

#[test]
fn a_run_killed_mid_write_leaves_no_file_under_the_final_name() {
    let dir = scratch("killed");
    // 181 directions × 651 periods as CSV: several seconds of writing, killed after the first MB.
    let mut child = Command::new(env!("CARGO_BIN_EXE_floatbridge"))
        .args(["rao", "--dirs", "-180:180:2", "--format", "csv", "--out"])
        .arg(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    let mut seen = false;
    while t0.elapsed() < Duration::from_secs(120) {
        if temp_files(&dir).iter().any(|(_, len)| *len > 1 << 20) {
            seen = true;
            break;
        }
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(seen, "the run ended before a partial table was seen; nothing was tested");
    assert!(!dir.join("rao.csv").exists(), "a partial rao.csv is under the final name");
    assert!(!dir.join("rao.svg").exists());
    let _ = fs::remove_dir_all(&dir);
}

/// Peak RSS [MB] of `rao` with `n` directions over a reduced period grid.
fn peak_mb(n: usize, out: &Path) -> f64 {
    let step = 360.0 / (n - 1) as f64;
    let dirs = format!("-180:180:{step}");
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_floatbridge"));
    cmd.args(["rao", "--dirs", &dirs, "--periods", "3:16:0.05", "--format", "parquet", "--out"]).arg(out);
    let run = run_child(&mut cmd).unwrap();
    assert_eq!(run.code, Some(0), "rao with {n} directions failed");
    run.max_rss_bytes.expect("peak memory is reported on this platform") as f64 / 1e6
}

#[test]
fn peak_memory_does_not_grow_with_the_number_of_directions() {
    let dir = scratch("memory");
    // 261 periods × 45 responses. Both runs are past the fixed-size buffers (a chunk of
    // directions, Parquet row groups in flight, heat-map grids), so the extra 120 directions
    // (1.4 M rows) may cost only what those grids add. The old in-memory text table grew by
    // ~600 bytes a row (3.1 GB for 5.3 M rows), i.e. ~850 MB here; allow 30 bytes a row.
    let few = peak_mb(61, &dir.join("few"));
    let many = peak_mb(181, &dir.join("many"));
    let extra_rows = 120.0 * 261.0 * 45.0;
    let allowed = 30.0 * extra_rows / 1e6;
    println!("peak RSS {few:.0} MB (61 directions), {many:.0} MB (181 directions)");
    assert!(
        many - few < allowed,
        "peak RSS {many:.0} MB with 181 directions against {few:.0} MB with 61 (allowed +{allowed:.0} MB)"
    );
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn heat_map_panels_embed_one_image_each_and_scale_with_the_values() {
    use floatbridge::report::plot::{Figure, HeatMap, Panel};
    // 3 × 2 grid, values rising with the column: the palette index must rise too.
    let mut map = HeatMap::empty((0.0, 3.0), (0.0, 2.0), 3, 2);
    for (ix, x) in [0.5, 1.5, 2.5].into_iter().enumerate() {
        map.add_max(x, 0.5, ix as f64);
        map.add_max(x, 1.5, ix as f64 + 0.5);
    }
    map.add_max(0.5, 0.5, -1.0); // a smaller value does not replace a larger one
    assert_eq!(map.values[0], 0.0);
    let mut fig = Figure::new("heat", 1, 2);
    fig.panels[0] = Panel::heat_map("a", "θ [deg]", "T [s]", map.clone());
    fig.panels[1] = Panel::heat_map("b", "θ [deg]", "T [s]", map);
    let svg = fig.to_svg().unwrap();
    assert!(!svg.contains("FLOATBRIDGEIMAGE"), "a placeholder was left in the SVG");
    // Two heat maps, each with its colour bar.
    assert_eq!(svg.matches("<image ").count(), 4);
    let start = svg.find("base64,").unwrap() + "base64,".len();
    let b64 = &svg[start..start + svg[start..].find('"').unwrap()];
    let png = base64_decode(b64);
    let mut decoder = png::Decoder::new(std::io::Cursor::new(png));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().unwrap();
    let mut px = vec![0u8; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut px).unwrap();
    assert_eq!((info.width, info.height), (3, 2));
    // Top image row = upper grid row (values 0.5, 1.5, 2.5), bottom = 0, 1, 2: indices rise.
    let (top, bottom) = (&px[0..3], &px[3..6]);
    assert!(bottom[0] < bottom[1] && bottom[1] < bottom[2], "{bottom:?}");
    assert!(top[0] > bottom[0] && top[2] == 255, "{top:?}");
}

fn base64_decode(s: &str) -> Vec<u8> {
    use base64::Engine;
    base64::engine::general_purpose::STANDARD.decode(s).unwrap()
}
