//! Property tests of every parser: mutated and truncated inputs give `Ok` or `Err`, never a
//! panic (proptest fails the case on a panic), a hang or an unbounded allocation (every size is
//! capped by `floatbridge::model::limits`). Case counts are small and fixed so that the whole
//! set runs in a few seconds.

use crate::support::{calibrate as cal, common, hydro as hs};
use floatbridge::calibrate::measured;
use floatbridge::hydro::{HydroDatabase, WamitConvention};
use floatbridge::model::{ModelFile, args, limits};
use floatbridge::structure::statics;
use floatbridge::waves::SeaStates;
use proptest::prelude::*;
use std::path::Path;

/// Values that break naive parsers and physics: non-finite, signed zero, extremes, huge counts.
const NASTY: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "0",
    "-0.0",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    "1e9",
    "1000000000",
    "18446744073709551615",
    "\"\"",
    "\"x\"",
    "[]",
    "[1, 2]",
    "{}",
    "true",
    "1e400",
    "0x10",
    "'",
];

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig { cases, failure_persistence: None, max_shrink_iters: 64, ..ProptestConfig::default() }
}

/// One mutation of a text: truncate, delete a span, duplicate a line, or put a nasty value in
/// place of the number found at or after a position.
#[derive(Debug, Clone)]
enum Mutation {
    Truncate(usize),
    Delete(usize, usize),
    DuplicateLine(usize),
    Replace(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), 1..40usize).prop_map(|(a, n)| Mutation::Delete(a, n)),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), 0..NASTY.len()).prop_map(|(a, v)| Mutation::Replace(a, v)),
    ]
}

fn floor_char(text: &str, mut i: usize) -> usize {
    i = i.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn apply(text: &str, m: &Mutation) -> String {
    let n = text.len().max(1);
    match *m {
        Mutation::Truncate(a) => text[..floor_char(text, a % n)].to_string(),
        Mutation::Delete(a, len) => {
            let s = floor_char(text, a % n);
            let e = floor_char(text, s + len);
            format!("{}{}", &text[..s], &text[e..])
        }
        Mutation::DuplicateLine(a) => {
            let lines: Vec<&str> = text.lines().collect();
            let k = a % lines.len().max(1);
            let mut out: Vec<&str> = lines.clone();
            if let Some(l) = lines.get(k) {
                out.insert(k, l);
            }
            out.join("\n")
        }
        Mutation::Replace(a, v) => {
            let s = floor_char(text, a % n);
            let rest = &text[s..];
            let Some(start) = rest.find(|c: char| c.is_ascii_digit()) else { return text.to_string() };
            let tail = &rest[start..];
            let len = tail
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '-' || c == '+'))
                .unwrap_or(tail.len());
            format!("{}{}{}", &text[..s + start], NASTY[v], &tail[len..])
        }
    }
}

/// The default model with absolute hydro paths (so that a copy elsewhere still finds them).
pub fn model_text() -> String {
    let text = std::fs::read_to_string(common::default_model_path()).unwrap();
    let inputs = common::default_model_path().parent().unwrap().display().to_string();
    text.replace("\"hydro/", &format!("\"{inputs}/hydro/"))
}

/// A corpus model: `@default` lines are replaced by the default model (absolute hydro paths),
/// so that a case can be the default model with one line added or changed after it.
pub fn model_text_with(case: &str) -> String {
    case.lines()
        .map(|l| if l.trim() == "@default" { model_text() } else { l.to_string() })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Loads a model text and, when it validates, builds the bridge: any outcome but a panic.
pub fn load_model(text: &str, overrides: &[String]) -> bool {
    let path = common::temp_file("fuzz.toml", text);
    let ok = match ModelFile::load(&path, overrides) {
        Ok(file) => floatbridge::structure::Bridge::build(&file).is_ok(),
        Err(_) => false,
    };
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
    ok
}

const KEYS: &[&str] = &[
    "analysis.n_omega",
    "analysis.omega_range",
    "analysis.omega_range.0",
    "analysis.direction_offset",
    "analysis.residual_spreading",
    "girder.element_length",
    "girder.radius",
    "girder.arc_length",
    "girder.curvature_centre",
    "girder.sections.0.s_to",
    "girder.sections.9",
    "ends.spring_y",
    "ends.support_stiffness",
    "ends.support_stiffness.2",
    "ends.spring_x",
    "pontoon_type.drag.cells",
    "pontoon_type.drag.plan.0",
    "pontoon_type.drag.distribution",
    "damping.mass_coefficient",
    "pontoons.3.mass",
    "pontoons.3.s",
    "pontoons.99.mass",
    "pontoon_type.inertia.1",
    "point_masses.0.z",
    "hydrodynamics.ulen",
    "environment",
    "environment.depth",
    "positions",
    "",
    "a..b",
];

proptest! {
    #![proptest_config(config(24))]

    #[test]
    fn model_toml_mutations_never_panic(muts in proptest::collection::vec(mutation(), 1..4)) {
        let mut text = model_text();
        for m in &muts {
            text = apply(&text, m);
        }
        load_model(&text, &[]);
    }

    #[test]
    fn set_overrides_never_panic(k in 0..KEYS.len(), v in 0..NASTY.len(), raw in "[ -~]{0,12}") {
        let text = model_text();
        load_model(&text, &[format!("{}={}", KEYS[k], NASTY[v])]);
        load_model(&text, &[raw.clone(), format!("{}={raw}", KEYS[k])]);
    }
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn seastates_mutations_never_panic(muts in proptest::collection::vec(mutation(), 1..4)) {
        let path = common::default_model_path().parent().unwrap().join("seastates.toml");
        let mut text = std::fs::read_to_string(&path).unwrap();
        for m in &muts {
            text = apply(&text, m);
        }
        let _ = SeaStates::parse(&text, &path);
    }

    #[test]
    fn measured_csv_mutations_never_panic(muts in proptest::collection::vec(mutation(), 1..4)) {
        let mut obs = cal::stds("532", -90.0, &[("YG", "Pos1"), ("MZG", "Pos3")]);
        obs.extend(cal::periods(&[("Y2", true), ("Z1", false)]));
        obs.extend(cal::statics(&[("Pos3:FZ=-6396", "ZG", "Pos3")]));
        let mut text = measured::to_csv(&obs, &["# fuzz base".to_string()]);
        for m in &muts {
            text = apply(&text, m);
        }
        let _ = measured::parse(&text, "fuzz.csv");
    }

    #[test]
    fn range_and_load_arguments_never_panic(
        a in 0..NASTY.len(), b in 0..NASTY.len(), c in 0..NASTY.len(), raw in "[-0-9.:=,eEsPFXYZMnaif ]{0,24}",
    ) {
        let spec = format!("{}:{}:{}", NASTY[a], NASTY[b], NASTY[c]);
        for s in [spec.as_str(), raw.as_str()] {
            if let Ok(v) = args::parse_range(s, "--dirs", limits::MAX_DIRECTIONS) {
                prop_assert!(v.len() <= limits::MAX_DIRECTIONS && v.iter().all(|x| x.is_finite()));
            }
            let _ = statics::parse_load(s);
            let _ = statics::parse_load(&format!("Pos3:FZ={}", NASTY[a]));
            let _ = statics::parse_load(&format!("s={}:FY=1", NASTY[b]));
        }
    }
}

fn wamit_base() -> std::path::PathBuf {
    let dir = hs::scratch("fuzz_wamit_base");
    let db = hs::database(6, &hs::omegas(4, 0.4, 1.6), &hs::headings_deg(45.0, 360.0), true, true);
    db.write_wamit(&dir.join("p"), &WamitConvention::nondimensional(1.025, 9.81, 1.0)).unwrap();
    dir
}

fn read_mutated(base: &Path, ext: &str, muts: &[Mutation], case: usize) {
    let dir = hs::scratch(&format!("fuzz_wamit_{ext}_{case}"));
    for e in ["1", "3", "hst"] {
        let text = std::fs::read_to_string(base.join(format!("p.{e}"))).unwrap();
        let text = if e == ext { muts.iter().fold(text, |t, m| apply(&t, m)) } else { text };
        std::fs::write(dir.join(format!("p.{e}")), text).unwrap();
    }
    let _ = HydroDatabase::read_wamit(&dir.join("p"), &WamitConvention::nondimensional(1.025, 9.81, 1.0));
    let _ = std::fs::remove_dir_all(&dir);
}

proptest! {
    #![proptest_config(config(16))]

    #[test]
    fn wamit_mutations_never_panic(ext in 0..3usize, muts in proptest::collection::vec(mutation(), 1..4), case in 0..1_000_000usize) {
        let base = wamit_base();
        read_mutated(&base, ["1", "3", "hst"][ext], &muts, case);
    }
}
