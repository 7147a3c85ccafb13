//! A calibrated model as a named list of overrides of a model file (`calibrated.toml` beside the
//! model, e.g. `inputs/calibrated.toml`): what `floatbridge calibrate` chose, copied from a run's
//! `report.json` (`calibrated_overrides`) with its source, so that `reproduce` can write the
//! calibrated model's blind predictions without running the calibration.
//!
//! Format (TOML): `name` (text naming the run), `source` (where the overrides come from) and
//! `overrides` (a list of `KEY=VALUE` strings in the `--set` syntax, applied after the command
//! line's own).

use crate::error::{Error, Result};
use std::path::Path;

/// Most overrides a calibrated model may carry (the library has fewer effects than this).
pub const MAX_OVERRIDES: usize = 64;

/// A calibrated model: overrides of the model file and where they come from.
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibratedModel {
    /// Name of the calibration run.
    pub name: String,
    /// Where the overrides come from.
    pub source: String,
    /// `KEY=VALUE` overrides of the model file.
    pub overrides: Vec<String>,
}

impl CalibratedModel {
    /// Reads `path`; `Ok(None)` if the file does not exist.
    pub fn load(path: &Path) -> Result<Option<CalibratedModel>> {
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(Error::io(path, e)),
        };
        let file = path.display().to_string();
        let m: CalibratedModel = toml::from_str(&text)
            .map_err(|e: toml::de::Error| Error::input(&file, "(syntax)", e.message().to_string()))?;
        if m.name.trim().is_empty() {
            return Err(Error::input(&file, "name", "must not be empty"));
        }
        if m.overrides.len() > MAX_OVERRIDES {
            return Err(Error::input(&file, "overrides", format!("at most {MAX_OVERRIDES} overrides")));
        }
        for (i, o) in m.overrides.iter().enumerate() {
            if !o.contains('=') {
                return Err(Error::input(&file, format!("overrides.{i}"), format!("`{o}` is not KEY=VALUE")));
            }
        }
        Ok(Some(m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(name: &str, text: &str) -> std::path::PathBuf {
        let p = std::env::temp_dir().join(format!("floatbridge_calibrated_{}_{name}.toml", std::process::id()));
        std::fs::write(&p, text).expect("temp file");
        p
    }

    #[test]
    fn the_shipped_file_loads_and_a_missing_one_is_none() {
        let shipped = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/calibrated.toml"));
        let m = CalibratedModel::load(shipped).expect("valid").expect("present");
        assert!(!m.overrides.is_empty() && m.overrides.iter().all(|o| o.contains('=')));
        assert_eq!(
            CalibratedModel::load(&std::env::temp_dir().join("no_such_floatbridge_file.toml")).expect("ok"),
            None
        );
    }

    #[test]
    fn bad_files_name_the_field() {
        let bad = write("bad", "name = \"x\"\nsource = \"y\"\noverrides = [\"analysis.drag_scale\"]\n");
        let e = CalibratedModel::load(&bad).expect_err("no =");
        assert!(e.is_user_error() && e.to_string().contains("overrides.0"), "{e}");
        let unknown = write("unknown", "name = \"x\"\nsource = \"y\"\noverrides = []\nextra = 1\n");
        assert!(CalibratedModel::load(&unknown).expect_err("unknown key").is_user_error());
        let empty = write("empty", "name = \" \"\nsource = \"y\"\noverrides = []\n");
        assert!(CalibratedModel::load(&empty).expect_err("empty name").to_string().contains("name"));
        for p in [bad, unknown, empty] {
            let _ = std::fs::remove_file(p);
        }
    }
}
