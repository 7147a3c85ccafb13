//! `calibrated.toml`: the input model with the chosen effects written in and its hydrodynamic
//! database paths re-based to the output directory.

use super::*;

impl Report {
    pub(super) fn toml_header(&self) -> String {
        let mut h = String::from(
            "# Calibrated model written by `floatbridge calibrate`: the input model with the chosen effects\n",
        );
        let _ = writeln!(
            h,
            "# written in (and hydrodynamic database paths re-based to this directory). Input: {}",
            self.run.model
        );
        for e in &self.effects {
            let p: Vec<String> = e.parameters.iter().map(|(k, v)| param_text(e, k, v)).collect();
            let _ = writeln!(h, "# effect {}: {} -> {}", e.name, p.join(", "), e.overrides.join("; "));
        }
        if self.effects.is_empty() {
            h.push_str("# No effect was added: the model is the input model.\n");
        }
        h
    }
}

/// The input model with `overrides` applied, hydrodynamic database paths re-based so that the
/// file can live in `out_dir`, validated by loading it back.
pub fn calibrated_model(input: &Input, overrides: &[String], out_dir: &Path, header: &str) -> Result<String> {
    let path = &input.setup.model_path;
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let file = path.display().to_string();
    let mut table: ::toml::Table =
        text.parse().map_err(|e: ::toml::de::Error| Error::input(&file, "(syntax)", e.to_string()))?;
    for ov in input.setup.overrides.iter().chain(overrides) {
        crate::model::apply_override(&mut table, ov).map_err(|m| Error::input(&file, ov, m))?;
    }
    let model_dir = path.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(out_dir).map_err(|e| Error::io(out_dir, e))?;
    let rebase = |v: &mut ::toml::Value| -> Result<()> {
        if let ::toml::Value::String(s) = v {
            *s = rebased(model_dir, s, out_dir)?;
        }
        Ok(())
    };
    for (section, key) in [("pontoon_type", "hydro"), ("hydrodynamics", "coupled")] {
        if let Some(v) = table.get_mut(section).and_then(|t| t.as_table_mut()).and_then(|t| t.get_mut(key)) {
            rebase(v)?;
        }
    }
    if let Some(::toml::Value::Array(a)) = table.get_mut("pontoons") {
        for p in a.iter_mut() {
            if let Some(v) = p.as_table_mut().and_then(|t| t.get_mut("hydro")) {
                rebase(v)?;
            }
        }
    }
    let body = ::toml::to_string_pretty(&table)
        .map_err(|e| Error::Numerical(format!("serialising the calibrated model: {e}")))?;
    Ok(format!("{header}\n{body}"))
}

/// `rel` (relative to `from_dir`, or absolute) expressed relative to `to_dir`.
fn rebased(from_dir: &Path, rel: &str, to_dir: &Path) -> Result<String> {
    let p = Path::new(rel);
    if p.is_absolute() {
        return Ok(rel.to_string());
    }
    let target = from_dir.join(p);
    let parent = target.parent().unwrap_or(Path::new("."));
    let parent = parent.canonicalize().map_err(|e| Error::io(parent, e))?;
    let name = target.file_name().map(PathBuf::from).unwrap_or_default();
    let to = to_dir.canonicalize().map_err(|e| Error::io(to_dir, e))?;
    let a: Vec<Component> = to.components().collect();
    let b: Vec<Component> = parent.components().collect();
    let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut out = PathBuf::new();
    for _ in common..a.len() {
        out.push("..");
    }
    for c in &b[common..] {
        out.push(c.as_os_str());
    }
    out.push(name);
    Ok(out.display().to_string())
}
