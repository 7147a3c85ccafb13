//! The corpus of the nastiest inputs found (tests/reliability/corpus/): every file goes through
//! its parser, which must return an `Error` naming the file (never panic, hang or allocate
//! without bound). The parser is chosen by the file name: `model_*.toml`, `seastates_*.toml`,
//! `measured_*.csv`, and `args_*.txt` (one `--periods`/`--dirs` range or `--load` spec per line).
//! To add a case, drop a file in the folder.

use floatbridge::calibrate::measured;
use floatbridge::model::{ModelFile, args, limits};
use floatbridge::structure::statics;
use floatbridge::waves::SeaStates;
use std::path::Path;

fn corpus() -> Vec<std::path::PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reliability/corpus");
    let mut v: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    v.sort();
    v
}

#[test]
fn every_corpus_case_is_an_error_naming_its_input() {
    let files = corpus();
    assert!(files.len() >= 10, "corpus missing ({} files)", files.len());
    for path in files {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        if name.starts_with("model_") {
            let text = crate::reliability::fuzz::model_text_with(&text);
            let tmp = crate::support::common::temp_file(&name, &text);
            let e = ModelFile::load(&tmp, &[]).expect_err(&name).to_string();
            assert!(e.contains(&name), "{name}: {e}");
        } else if name.starts_with("seastates_") {
            let e = SeaStates::parse(&text, &path).expect_err(&name).to_string();
            assert!(e.contains(&name), "{name}: {e}");
        } else if name.starts_with("measured_") {
            let e = measured::parse(&text, &name).expect_err(&name).to_string();
            assert!(e.contains(&name), "{name}: {e}");
        } else if name.starts_with("args_") {
            for line in text.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#')) {
                let spec = line.trim();
                assert!(
                    args::parse_range(spec, "--dirs", limits::MAX_DIRECTIONS).is_err(),
                    "{name}: `{spec}` accepted"
                );
                assert!(statics::parse_load(spec).is_err(), "{name}: `{spec}` accepted as a load");
            }
        } else {
            panic!("corpus file {name}: unknown kind (prefix model_, seastates_, measured_ or args_)");
        }
    }
}

#[test]
fn a_huge_wamit_mode_index_is_refused_with_file_and_line() {
    use floatbridge::hydro::{HydroDatabase, WamitConvention};
    let dir = crate::support::hydro::scratch("corpus_wamit_mode");
    let conv = WamitConvention::nondimensional(1.025, 9.81, 1.0);
    let db =
        crate::support::hydro::database(6, &crate::support::hydro::omegas(3, 0.4, 1.6), &[0.0, 180.0], true, false);
    db.write_wamit(&dir.join("p"), &conv).unwrap();
    let path = dir.join("p.1");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let last = lines.len() - 1;
    let toks: Vec<&str> = lines[last].split_whitespace().collect();
    let edited = format!("{} 1000000000 {}", toks[0], toks[2..].join(" "));
    lines[last] = edited;
    std::fs::write(&path, lines.join("\n")).unwrap();
    match HydroDatabase::read_wamit(&dir.join("p"), &conv) {
        Err(floatbridge::Error::Parse { file, line, message }) => {
            assert!(file.ends_with("p.1") && line == last + 1 && message.contains("limit"), "{file}:{line}: {message}");
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}
