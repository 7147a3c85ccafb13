//! The committed calibrated model is what the committed calibration chose: the overrides of
//! `inputs/calibrated.toml` are those of run F ("the final fit on every observation") in
//! `validation/calibration.md`, the rule that file's introduction states. Regenerating one without
//! the other fails here.

use floatbridge::model::calibrated::CalibratedModel;
use std::collections::BTreeSet;
use std::path::Path;

/// The overrides column of the "Effects found" table of the run whose heading starts with
/// `heading`, each cell split at `; ` and stripped of its backticks.
fn chosen_overrides(markdown: &str, heading: &str) -> BTreeSet<String> {
    let start = markdown.find(heading).unwrap_or_else(|| panic!("no section `{heading}`"));
    let run = &markdown[start..];
    let end = run[1..].find("\n# ").map_or(run.len(), |i| i + 1);
    let effects = &run[..end][run[..end].find("## Effects found").expect("an Effects found section")..];
    effects
        .lines()
        .skip_while(|l| !l.starts_with("|---"))
        .skip(1)
        .take_while(|l| l.starts_with('|'))
        .flat_map(|l| {
            let last = l.trim_end_matches('|').rsplit('|').next().unwrap_or("").trim().trim_matches('`').to_string();
            last.split("; ").map(|o| o.trim().to_string()).collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn the_committed_calibrated_model_is_run_f_of_the_committed_calibration() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let md = std::fs::read_to_string(root.join("validation/calibration.md")).unwrap();
    let from_run = chosen_overrides(&md, "\n# Run F: the final fit on every observation");
    assert!(!from_run.is_empty(), "run F chose no effect");
    let model = CalibratedModel::load(&root.join("inputs/calibrated.toml")).unwrap().expect("inputs/calibrated.toml");
    let committed: BTreeSet<String> = model.overrides.iter().map(|o| o.trim().to_string()).collect();
    assert_eq!(committed, from_run, "inputs/calibrated.toml against run F of validation/calibration.md");
    assert!(model.name.contains("run F"), "{}", model.name);
}
