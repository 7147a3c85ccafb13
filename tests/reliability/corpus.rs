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
