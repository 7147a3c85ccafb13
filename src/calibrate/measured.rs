//! Measured observations: one flat CSV format for every kind of measurement.
//!
//! Header (any column order; every column must be present, unused cells empty):
//!
//! `kind,case,response,position,label,direction_deg,period_s,value,uncertainty,unit`
//!
//! | kind | case | response / position | label | direction_deg | period_s | value [unit] |
//! |---|---|---|---|---|---|---|
//! | `period` | test it was read from (empty: decay test) | — | mode label (`Y2`, `Z1`, `RX1`) | — | — | natural period \[s\] |
//! | `std` | test number in the sea-state file | e.g. `YG`, `Pos1` | — | declared main wave direction | — | standard deviation [m, deg, kN, kNm] |
//! | `rao` | test number (optional) | e.g. `ZG`, `Pos3` | — | wave direction | wave period | amplitude per m of wave amplitude [m/m, deg/m, kN/m, kNm/m] |
//! | `static` | load spec, e.g. `Pos3:FZ=-6396` | e.g. `ZG`, `Pos1` | — | — | — | displacement \[m\] or rotation \[deg\] |
//!
//! `uncertainty` is one standard deviation in the unit of `value`. Lines starting with `#` are
//! comments. Directions are the propagation direction ("towards"), counter-clockwise from +X \[deg\].

use crate::error::{Error, Result};
use crate::frequency::response::Quantity;
use std::path::Path;

/// The kind of a measurement, which decides how the model reproduces it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Kind {
    /// Natural period of a labelled mode \[s\].
    Period,
    /// Standard deviation of a response in an irregular-sea test.
    Std,
    /// Regular-wave response amplitude per metre of wave amplitude.
    Rao,
    /// Static displacement or rotation under a point load.
    Static,
}

impl Kind {
    /// The name in the CSV's `kind` column (`period`, `std`, `rao`, `static`).
    pub fn name(&self) -> &'static str {
        match self {
            Kind::Period => "period",
            Kind::Std => "std",
            Kind::Rao => "rao",
            Kind::Static => "static",
        }
    }

    /// The kind named `s` (surrounding whitespace ignored, case-sensitive); `None` if unknown.
    pub fn parse(s: &str) -> Option<Kind> {
        [Kind::Period, Kind::Std, Kind::Rao, Kind::Static].into_iter().find(|k| k.name() == s.trim())
    }

    /// Amplitudes (periods, std, RAO) are compared on a log scale, signed static values linearly.
    pub fn log_scale(&self) -> bool {
        !matches!(self, Kind::Static)
    }
}

/// One measured value with its uncertainty and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Observation {
    /// What was measured; decides which of the other fields are used.
    pub kind: Kind,
    /// Test number, static load spec, or empty.
    pub case: String,
    /// Response quantity (std, rao, static).
    pub response: Option<Quantity>,
    /// Position name (`Pos1`..`Pos5`, `End1`, `End2`).
    pub position: String,
    /// Mode label (period).
    pub label: String,
    /// Declared wave direction \[deg\] (std, rao).
    pub direction_deg: Option<f64>,
    /// Wave period \[s\] (rao).
    pub period_s: Option<f64>,
    /// Measured value in `unit`; > 0 for the log-scale kinds (see [`Kind::log_scale`]).
    pub value: f64,
    /// One standard deviation, unit of `value`.
    pub uncertainty: f64,
    /// Unit of `value` and `uncertainty`; must equal [`expected_unit`] of the kind and response
    /// (e.g. `s`, `m`, `deg/m`, `kN`).
    pub unit: String,
    /// File and line it was read from (for messages).
    pub source: String,
}

impl Observation {
    /// Short identifier, e.g. `std 532 YG Pos1`, `period Y2`.
    pub fn id(&self) -> String {
        let mut parts = vec![self.kind.name().to_string()];
        for s in [&self.case, &self.label] {
            if !s.is_empty() {
                parts.push(s.clone());
            }
        }
        if let Some(q) = self.response {
            parts.push(q.name().to_string());
        }
        if !self.position.is_empty() {
            parts.push(self.position.clone());
        }
        if let Some(t) = self.period_s {
            parts.push(format!("T={t}s"));
        }
        if let (Kind::Rao, Some(d)) = (self.kind, self.direction_deg) {
            parts.push(format!("{d}deg"));
        }
        parts.join(" ")
    }

    /// Absolute accuracy floor ε of the instrument [unit of value]: the log residual is taken of
    /// (value + ε) so that a response much smaller than the instrument accuracy gives a bounded
    /// residual (see [`super::residual`]). 65 kN for shear forces, 0.08° for rotations (paper §2.2,
    /// §4.4), 0 otherwise.
    pub fn floor(&self) -> f64 {
        match (self.kind, self.response) {
            (Kind::Std, Some(q)) => instrument_floor(q),
            _ => 0.0,
        }
    }

    /// Value of a column by name (for holdout filters).
    pub fn field(&self, key: &str) -> Option<String> {
        Some(match key {
            "kind" => self.kind.name().to_string(),
            "case" => self.case.clone(),
            "response" => self.response.map_or(String::new(), |q| q.name().to_string()),
            "position" => self.position.clone(),
            "label" => self.label.clone(),
            "unit" => self.unit.clone(),
            _ => return None,
        })
    }
}

/// Absolute accuracy of the paper's instruments for a response std [unit of the response]:
/// shear-force gauges ≈ 65 kN (§4.3, §4.4), rotations 0.08° (§2.2, from 0.01 mm model scale),
/// displacements 0.01 mm model scale = 0.4 mm full scale (§2.2), forces and moments none (their
/// accuracy is relative, 0.5–1 %).
pub fn instrument_floor(q: Quantity) -> f64 {
    match q {
        Quantity::QYG | Quantity::QZG => 65.0,
        Quantity::RXG | Quantity::RYG | Quantity::RZG => 0.08,
        Quantity::XG | Quantity::YG | Quantity::ZG => 0.0004,
        _ => 0.0,
    }
}

/// The unit a value of this kind and response must carry.
pub fn expected_unit(kind: Kind, q: Option<Quantity>) -> String {
    match (kind, q) {
        (Kind::Period, _) => "s".into(),
        (Kind::Rao, Some(q)) => format!("{}/m", q.unit()),
        (_, Some(q)) => q.unit().into(),
        (_, None) => String::new(),
    }
}

/// Column order written by [`to_csv`].
pub const HEADER: [&str; 10] =
    ["kind", "case", "response", "position", "label", "direction_deg", "period_s", "value", "uncertainty", "unit"];

/// Reads a measured-data CSV. Every error names the file and the line.
pub fn read(path: &Path) -> Result<Vec<Observation>> {
    let text = crate::model::limits::read_text(path)?;
    parse(&text, &path.display().to_string())
}

/// Parses measured-data CSV text; `file` is used in messages.
pub fn parse(text: &str, file: &str) -> Result<Vec<Observation>> {
    let perr = |line: usize, message: String| Error::Parse { file: file.to_string(), line, message };
    let mut rdr =
        csv::ReaderBuilder::new().comment(Some(b'#')).trim(csv::Trim::All).flexible(true).from_reader(text.as_bytes());
    let header = rdr.headers().map_err(|e| perr(1, format!("cannot read the header: {e}")))?.clone();
    let header_line = header.position().map_or(1, |p| p.line() as usize);
    let mut col = [0usize; 10];
    for (k, name) in HEADER.iter().enumerate() {
        col[k] = header.iter().position(|h| h == *name).ok_or_else(|| {
            perr(header_line, format!("missing column `{name}` (header must contain {})", HEADER.join(",")))
        })?;
    }
    if let Some(extra) = header.iter().find(|h| !HEADER.contains(h)) {
        return Err(perr(header_line, format!("unknown column `{extra}`")));
    }
    let mut out = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| perr(e.position().map_or(0, |p| p.line() as usize), e.to_string()))?;
        let line = rec.position().map_or(0, |p| p.line() as usize);
        if rec.len() != header.len() {
            return Err(perr(line, format!("{} cells, the header has {}", rec.len(), header.len())));
        }
        let cell = |k: usize| rec.get(col[k]).unwrap_or("").trim().to_string();
        out.push(parse_row(&cell, file, line).map_err(|m| perr(line, m))?);
    }
    if out.is_empty() {
        return Err(perr(header_line, "no observations".into()));
    }
    Ok(out)
}

fn number(cell: &str, name: &str) -> std::result::Result<Option<f64>, String> {
    if cell.is_empty() {
        return Ok(None);
    }
    let v: f64 = cell.parse().map_err(|_| format!("`{name}` = `{cell}` is not a number"))?;
    if !v.is_finite() {
        return Err(format!("`{name}` = `{cell}` must be finite"));
    }
    Ok(Some(v))
}

fn parse_row(cell: &dyn Fn(usize) -> String, file: &str, line: usize) -> std::result::Result<Observation, String> {
    let kind_s = cell(0);
    let kind =
        Kind::parse(&kind_s).ok_or_else(|| format!("unknown kind `{kind_s}` (expected period, std, rao or static)"))?;
    let resp_s = cell(2);
    let response = if resp_s.is_empty() {
        None
    } else {
        Some(Quantity::parse(&resp_s).ok_or_else(|| format!("unknown response `{resp_s}`"))?)
    };
    let value = number(&cell(7), "value")?.ok_or("`value` is required")?;
    let uncertainty = number(&cell(8), "uncertainty")?.ok_or("`uncertainty` is required")?;
    if uncertainty <= 0.0 {
        return Err(format!("`uncertainty` must be > 0, got {uncertainty}"));
    }
    let obs = Observation {
        kind,
        case: cell(1),
        response,
        position: cell(3),
        label: cell(4),
        direction_deg: number(&cell(5), "direction_deg")?,
        period_s: number(&cell(6), "period_s")?,
        value,
        uncertainty,
        unit: cell(9),
        source: format!("{file}:{line}"),
    };
    check_row(&obs)?;
    Ok(obs)
}

/// Kind-specific required fields, positivity and units.
fn check_row(o: &Observation) -> std::result::Result<(), String> {
    let need = |ok: bool, what: &str| if ok { Ok(()) } else { Err(format!("kind `{}` needs {what}", o.kind.name())) };
    match o.kind {
        Kind::Period => {
            need(!o.label.is_empty(), "a mode `label` such as Y2")?;
            parse_label(&o.label).ok_or_else(|| format!("label `{}` is not of the form Y2, Z1, RX1", o.label))?;
        }
        Kind::Std => {
            need(!o.case.is_empty(), "the test number in `case`")?;
            need(o.response.is_some() && !o.position.is_empty(), "`response` and `position`")?;
            need(o.direction_deg.is_some(), "the declared wave direction `direction_deg`")?;
        }
        Kind::Rao => {
            need(o.response.is_some() && !o.position.is_empty(), "`response` and `position`")?;
            need(o.direction_deg.is_some() && o.period_s.is_some(), "`direction_deg` and `period_s`")?;
            if o.period_s.is_some_and(|t| t <= 0.0) {
                return Err("`period_s` must be > 0".into());
            }
        }
        Kind::Static => {
            need(!o.case.is_empty(), "the load spec in `case`, e.g. Pos3:FZ=-6396")?;
            crate::structure::statics::parse_load(&o.case).map_err(|e| e.to_string())?;
            need(
                o.response.is_some_and(|q| !q.is_force()) && !o.position.is_empty(),
                "a displacement or rotation `response` and `position`",
            )?;
        }
    }
    if let Some(d) = o.direction_deg.filter(|d| !crate::model::args::is_angle(*d)) {
        return Err(format!("`direction_deg` must be an angle in [-360, 360] deg, got {}", crate::error::shown(d)));
    }
    if o.kind.log_scale() && o.value <= 0.0 {
        return Err(format!("`value` must be > 0 for kind `{}`, got {}", o.kind.name(), o.value));
    }
    let unit = expected_unit(o.kind, o.response);
    if o.unit != unit {
        return Err(format!(
            "unit `{}` does not match kind `{}`{}: expected `{unit}`",
            o.unit,
            o.kind.name(),
            o.response.map_or(String::new(), |q| format!(" of {}", q.name()))
        ));
    }
    Ok(())
}

/// Splits a mode label `Y2` / `Z1` / `RX3` into its letter part and half-wave count.
pub fn parse_label(label: &str) -> Option<(&str, usize)> {
    let split = label.find(|c: char| c.is_ascii_digit())?;
    let (dom, n) = label.split_at(split);
    matches!(dom, "Y" | "Z" | "RX").then_some(())?;
    Some((dom, n.parse().ok()?))
}

/// Writes observations in the CSV format, with `comments` as leading `#` lines.
pub fn to_csv(obs: &[Observation], comments: &[String]) -> String {
    let mut t = crate::report::output::CsvTable::new(HEADER);
    let f = |v: Option<f64>| v.map_or(String::new(), crate::report::output::fmt_f64);
    for o in obs {
        t.push_row([
            o.kind.name().to_string(),
            o.case.clone(),
            o.response.map_or(String::new(), |q| q.name().to_string()),
            o.position.clone(),
            o.label.clone(),
            f(o.direction_deg),
            f(o.period_s),
            format_sig(o.value),
            format_sig(o.uncertainty),
            o.unit.clone(),
        ]);
    }
    let mut s: String = comments.iter().map(|c| format!("# {c}\n")).collect();
    s.push_str(&t.to_string());
    s
}

/// Six significant digits (the paper's data carry three; a product with Hs five), exact round
/// trip of that value.
fn format_sig(v: f64) -> String {
    let s = format!("{v:.5e}");
    let back: f64 = s.parse().unwrap_or(v);
    crate::report::output::fmt_f64(back)
}

/// The holdout filter's word for "hold out nothing".
const NONE: &str = "none";

/// A holdout filter: `key=v1|v2` (equal to one of the values) or `key~text` (contains), with
/// key one of kind, case, response, position, label, unit, or `none`, which matches nothing (the
/// final fit on every observation, [`Filter::none`]). Several filters: an observation is held
/// out when any filter matches.
#[derive(Debug, Clone, PartialEq)]
pub struct Filter {
    key: String,
    values: Vec<String>,
    contains: bool,
}

impl Filter {
    /// Parses `KEY=V1|V2` or `KEY~TEXT` (KEY one of kind, case, response, position, label,
    /// unit; values separated by `|`, blanks trimmed); a usage error if `=`/`~` is missing, the
    /// key is unknown or no value is given.
    pub fn parse(spec: &str) -> Result<Filter> {
        if spec.trim().eq_ignore_ascii_case(NONE) {
            return Ok(Filter::none());
        }
        let bad = |m: &str| {
            Error::Usage(format!(
                "holdout filter `{spec}`: {m} (expected KEY=V1|V2 or KEY~TEXT, KEY in kind, case, response, position, label, unit)"
            ))
        };
        let (key, rest, contains) = match (spec.split_once('='), spec.split_once('~')) {
            (Some((k, v)), _) => (k, v, false),
            (None, Some((k, v))) => (k, v, true),
            _ => return Err(bad("missing `=` or `~`")),
        };
        let key = key.trim().to_string();
        if !["kind", "case", "response", "position", "label", "unit"].contains(&key.as_str()) {
            return Err(bad(&format!("unknown key `{key}`")));
        }
        let values: Vec<String> = rest.split('|').map(|v| v.trim().to_string()).filter(|v| !v.is_empty()).collect();
        if values.is_empty() {
            return Err(bad("no value"));
        }
        Ok(Filter { key, values, contains })
    }

    /// The filter that holds out nothing: every observation calibrates the model. The run then
    /// has no held-out error of its own; the splits that do hold data out estimate it.
    pub fn none() -> Filter {
        Filter { key: NONE.into(), values: Vec::new(), contains: false }
    }

    /// True for [`Filter::none`].
    pub fn is_none(&self) -> bool {
        self.key == NONE
    }

    /// True if the observation's field equals one of the values (ASCII case-insensitive) or,
    /// for `~`, contains the text (case-sensitive); never for [`Filter::none`].
    pub fn matches(&self, o: &Observation) -> bool {
        if self.is_none() {
            return false;
        }
        let Some(v) = o.field(&self.key) else { return false };
        self.values.iter().any(|x| if self.contains { v.contains(x.as_str()) } else { v.eq_ignore_ascii_case(x) })
    }

    /// The filter as written.
    pub fn spec(&self) -> String {
        if self.is_none() {
            return NONE.into();
        }
        format!("{}{}{}", self.key, if self.contains { "~" } else { "=" }, self.values.join("|"))
    }
}

/// Default split when no `--holdout` is given: if the std observations come from two or more
/// tests, the highest-numbered test is held out (a whole test predicted from the others);
/// otherwise every fourth observation (file order, starting with the fourth).
pub fn default_holdout(obs: &[Observation]) -> (Vec<bool>, String) {
    let mut cases: Vec<&str> = obs.iter().filter(|o| o.kind == Kind::Std).map(|o| o.case.as_str()).collect();
    cases.sort_by(|a, b| natural_cmp(a, b));
    cases.dedup();
    if cases.len() >= 2 {
        let last = cases[cases.len() - 1].to_string();
        let mask = obs.iter().map(|o| o.kind == Kind::Std && o.case == last).collect();
        return (mask, format!("case={last} (default: the last irregular-wave test is predicted from the others)"));
    }
    let mask = (0..obs.len()).map(|i| i % 4 == 3).collect();
    (mask, "every 4th observation (default: fewer than two irregular-wave tests)".into())
}

/// Numeric order when both strings are numbers, string order otherwise.
fn natural_cmp(a: &str, b: &str) -> std::cmp::Ordering {
    match (a.parse::<f64>(), b.parse::<f64>()) {
        (Ok(x), Ok(y)) => x.total_cmp(&y),
        _ => a.cmp(b),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = "kind,case,response,position,label,direction_deg,period_s,value,uncertainty,unit\n";

    #[test]
    fn reads_every_kind_and_round_trips() {
        let text = format!(
            "{HEAD}# comment\nperiod,,,,Y2,,,9.96,0.1,s\nstd,532,YG,Pos1,,-90,,0.0634,0.004,m\nrao,532,ZG,Pos3,,-90,8.05,0.9,0.05,m/m\nstatic,Pos3:FZ=-6396,ZG,Pos3,,,,-0.55,0.005,m\n"
        );
        let obs = parse(&text, "t.csv").unwrap();
        assert_eq!(obs.len(), 4);
        assert_eq!(obs[1].response, Some(Quantity::YG));
        assert_eq!(obs[1].source, "t.csv:4");
        let back = parse(&to_csv(&obs, &["x".into()]), "u.csv").unwrap();
        for (a, b) in obs.iter().zip(&back) {
            assert_eq!(
                (a.kind, &a.case, a.value, a.uncertainty, &a.unit),
                (b.kind, &b.case, b.value, b.uncertainty, &b.unit)
            );
        }
    }

    #[test]
    fn errors_name_file_and_line() {
        let cases = [
            ("std,532,YG,Pos1,,-90,,0.06,0.004,kN\n", "unit"),
            ("std,532,YG,Pos1,,-90,,0.06,0,m\n", "uncertainty"),
            ("std,532,YG,Pos1,,,,0.06,0.01,m\n", "direction_deg"),
            ("period,,,,W2,,,9.96,0.1,s\n", "label"),
            ("decay,,,,Y2,,,9.96,0.1,s\n", "kind"),
            ("std,532,YG,Pos1,,-90,,abc,0.01,m\n", "not a number"),
        ];
        for (row, word) in cases {
            let text = format!("{HEAD}period,,,,Y2,,,9.96,0.1,s\n{row}");
            let e = parse(&text, "m.csv").unwrap_err().to_string();
            assert!(e.starts_with("m.csv:3:") && e.contains(word), "{e}");
        }
        let e = parse("kind,case\nstd,1\n", "h.csv").unwrap_err().to_string();
        assert!(e.starts_with("h.csv:1:") && e.contains("missing column"), "{e}");
    }

    #[test]
    fn filters_and_default_split() {
        let text = format!(
            "{HEAD}std,530,YG,Pos1,,-90,,0.06,0.004,m\nstd,533,YG,Pos1,,-90,,0.06,0.004,m\nperiod,,,,Y2,,,9.96,0.1,s\n"
        );
        let obs = parse(&text, "f.csv").unwrap();
        let f = Filter::parse("case=533|999").unwrap();
        assert_eq!(obs.iter().map(|o| f.matches(o)).collect::<Vec<_>>(), [false, true, false]);
        assert!(Filter::parse("kind~per").unwrap().matches(&obs[2]));
        assert!(Filter::parse("colour=red").is_err());
        let (mask, _) = default_holdout(&obs);
        assert_eq!(mask, [false, true, false]);
        let none = Filter::parse(" None ").unwrap();
        assert!(none.is_none() && none.spec() == "none" && obs.iter().all(|o| !none.matches(o)));
        assert!(!Filter::parse("case=none").unwrap().is_none());
    }
}
