//! Uncertainty rules and the conversion of the paper's tables (`validation/paper/`) into the
//! measured-data format.
//!
//! Uncertainty of a measured standard deviation d of response q (one σ, unit of d):
//! σ² = (0.05 d)² + (0.01 d)² [forces and moments] + ε_q² + (δ_T d)², with
//! * 0.05: the lower end of the experiments' stated overall accuracy of 5–10 % (paper §2.2); the
//!   upper part of that range is taken to be the statistical scatter, which is added explicitly:
//! * δ_T: the sampling error of a std estimated from one record of the test's duration (3 h full
//!   scale assumed), √(π∫S²dω / (2T m0²)) from the model's response spectrum of that test
//!   ([`crate::statistics::relative_std_sampling_error`]);
//! * 0.01: force transducers and bending/shear gauges, 0.5–1 % (upper value);
//! * ε_q: absolute instrument floor ([`super::measured::instrument_floor`]): 65 kN shear,
//!   0.08° rotations, 0.4 mm displacements.
//!
//! Natural periods: 1 % for a decay test, 3 % for a period read from an RAO or response-spectrum
//! peak of a 3-hour record (frequency resolution and the breadth of peaks damped by 15–20 %).

use super::evaluate::{Setup, std_analysis};
use super::measured::{Kind, Observation, expected_unit, instrument_floor};
use crate::error::{Error, Result};
use crate::frequency::response::Quantity;
use crate::hydro::PontoonHydro;
use crate::statistics::sea_response::DragOptions;
use crate::structure::Bridge;
use std::collections::HashMap;
use std::path::Path;

/// Relative overall accuracy of the experiments (lower end of the paper's 5–10 %).
pub const OVERALL: f64 = 0.05;
/// Relative accuracy of force transducers and gauges (paper §2.2: 0.5–1 %).
pub const FORCE_RELATIVE: f64 = 0.01;
/// Relative uncertainty of a decay-test period.
pub const DECAY_PERIOD: f64 = 0.01;
/// Relative uncertainty of a period read from an RAO / response-spectrum peak.
pub const PEAK_PERIOD: f64 = 0.03;

/// One-σ uncertainty of a measured std `d` of `q` with relative sampling error `sampling`.
pub fn std_uncertainty(q: Quantity, d: f64, sampling: f64) -> f64 {
    let force = if q.is_force() { FORCE_RELATIVE } else { 0.0 };
    let eps = instrument_floor(q);
    ((OVERALL * d).powi(2) + (force * d).powi(2) + eps * eps + (sampling * d).powi(2)).sqrt()
}

/// Relative sampling error of every std observation (others: 0) from the response spectra of
/// the model `setup` (its own grid, default drag options).
pub fn sampling_errors(setup: &Setup, obs: &[Observation]) -> Result<Vec<f64>> {
    let bridge = Bridge::build(&setup.load(&[])?)?;
    let hydro = PontoonHydro::load(&bridge)?;
    let mut out = vec![0.0; obs.len()];
    let mut groups: HashMap<(String, String), Vec<usize>> = HashMap::new();
    for (i, o) in obs.iter().enumerate().filter(|(_, o)| o.kind == Kind::Std) {
        groups.entry((o.case.clone(), format!("{:?}", o.direction_deg))).or_default().push(i);
    }
    for ((case, _), idx) in groups {
        let sea = setup.seastates.case(&case)?;
        let members: Vec<&Observation> = idx.iter().map(|&i| &obs[i]).collect();
        let offset = members[0].direction_deg.unwrap_or(sea.direction_deg) - sea.direction_deg;
        let r = std_analysis(&bridge, &hydro, sea, offset, &members, &DragOptions::default())?;
        for (k, &i) in idx.iter().enumerate() {
            let e = crate::statistics::relative_std_sampling_error(&r.omegas, &r.spectra[k], sea.duration_s)?;
            out[i] = if e.is_finite() { e } else { 0.0 };
        }
    }
    Ok(out)
}

/// A converted file: name, observations and provenance comments.
#[derive(Debug, Clone)]
pub struct Converted {
    /// File name without directory (e.g. `table5_periods.csv`); the caller chooses the directory.
    pub file_name: String,
    /// The converted observations, with their uncertainties set by the rules above.
    pub observations: Vec<Observation>,
    /// Provenance lines (source table, assumptions), written as `#` comments at the top of the
    /// CSV (without the `# `).
    pub comments: Vec<String>,
}

struct Table {
    file: String,
    header: Vec<String>,
    rows: Vec<(usize, Vec<String>)>,
}

impl Table {
    fn read(path: &Path) -> Result<Table> {
        let file = path.display().to_string();
        let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_path(path).map_err(|e| Error::Parse {
            file: file.clone(),
            line: 0,
            message: e.to_string(),
        })?;
        let header = rdr
            .headers()
            .map_err(|e| Error::Parse { file: file.clone(), line: 1, message: e.to_string() })?
            .iter()
            .map(String::from)
            .collect();
        let mut rows = Vec::new();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| Error::Parse {
                file: file.clone(),
                line: e.position().map_or(0, |p| p.line() as usize),
                message: e.to_string(),
            })?;
            rows.push((rec.position().map_or(0, |p| p.line() as usize), rec.iter().map(String::from).collect()));
        }
        Ok(Table { file, header, rows })
    }

    fn col(&self, name: &str) -> Result<usize> {
        self.header.iter().position(|h| h == name).ok_or_else(|| Error::Parse {
            file: self.file.clone(),
            line: 1,
            message: format!("missing column `{name}`"),
        })
    }

    fn cell<'t>(&self, row: &'t (usize, Vec<String>), name: &str) -> Result<&'t str> {
        Ok(row.1.get(self.col(name)?).map(String::as_str).unwrap_or(""))
    }

    fn number(&self, row: &(usize, Vec<String>), name: &str) -> Result<Option<f64>> {
        let c = self.cell(row, name)?;
        if c.is_empty() {
            return Ok(None);
        }
        c.parse().map(Some).map_err(|_| Error::Parse {
            file: self.file.clone(),
            line: row.0,
            message: format!("`{name}` = `{c}` is not a number"),
        })
    }

    fn quantity(&self, row: &(usize, Vec<String>)) -> Result<Quantity> {
        let c = self.cell(row, "response")?;
        Quantity::parse(c).ok_or_else(|| Error::Parse {
            file: self.file.clone(),
            line: row.0,
            message: format!("unknown response `{c}`"),
        })
    }
}

/// A measured natural period with relative uncertainty `rel`.
fn period(case: &str, label: &str, value: f64, rel: f64, source: String) -> Observation {
    Observation {
        kind: Kind::Period,
        case: case.into(),
        response: None,
        position: String::new(),
        label: label.into(),
        direction_deg: None,
        period_s: None,
        value,
        uncertainty: rel * value,
        unit: expected_unit(Kind::Period, None),
        source,
    }
}

/// A measured std of test `case` at the paper's declared direction −90°.
fn std_obs(case: &str, q: Quantity, position: &str, value: f64, uncertainty: f64, source: String) -> Observation {
    Observation {
        kind: Kind::Std,
        case: case.into(),
        response: Some(q),
        position: position.into(),
        label: String::new(),
        direction_deg: Some(-90.0),
        period_s: None,
        value,
        uncertainty,
        unit: expected_unit(Kind::Std, Some(q)),
        source,
    }
}

/// Table 5: measured natural periods (labels of the f_EI = 1.16 column, whose row order follows
/// the measured periods); Y2 from a decay test (the paper's footnote compares it with a numerical
/// decay test), the others from RAO / response-spectrum peaks of test 532 (paper §4.1).
/// Returns (measured, SIMO-RIFLEX f_EI = 1.16 as reference values).
fn table5(dir: &Path) -> Result<(Vec<Observation>, Vec<Observation>)> {
    let t = Table::read(&dir.join("table5_modes.csv"))?;
    let (mut meas, mut refs) = (Vec::new(), Vec::new());
    for row in &t.rows {
        let Some(v) = t.number(row, "measured_s")? else { continue };
        let label = t.cell(row, "shape_fei116")?;
        let decay = label == "Y2";
        let (case, rel) = if decay { ("", DECAY_PERIOD) } else { ("532", PEAK_PERIOD) };
        let src = format!("{}:{}", t.file, row.0);
        meas.push(period(case, label, v, rel, src.clone()));
        if let Some(m) = t.number(row, "period_fei116_s")? {
            refs.push(period(case, label, m, rel, src));
        }
    }
    Ok((meas, refs))
}

/// Table 6: test 532 standard deviations at the declared −90°; reference: SIMO-RIFLEX at −89.5°.
fn table6(dir: &Path) -> Result<(Vec<Observation>, Vec<Observation>)> {
    let t = Table::read(&dir.join("table6_test532_std.csv"))?;
    let (mut meas, mut refs) = (Vec::new(), Vec::new());
    for row in &t.rows {
        let q = t.quantity(row)?;
        let pos = t.cell(row, "position")?;
        let case = t.cell(row, "test")?;
        let src = format!("{}:{}", t.file, row.0);
        if let Some(v) = t.number(row, "measured")? {
            meas.push(std_obs(case, q, pos, v, 0.0, src.clone()));
        }
        if let Some(m) = t.number(row, "simo_riflex_m89p5")? {
            refs.push(std_obs(case, q, pos, m, 1.0, src));
        }
    }
    Ok((meas, refs))
}

/// Table 8: tests 530 and 533 std per measured Hs, multiplied back by the measured Hs of Table 4
/// (so `value` is an absolute std in the response's unit); reference: SIMO-RIFLEX (−89.5°).
fn table8(dir: &Path) -> Result<(Vec<Observation>, Vec<Observation>)> {
    let t4 = Table::read(&dir.join("table4_seastates.csv"))?;
    let mut hs: HashMap<String, f64> = HashMap::new();
    for row in &t4.rows {
        if let Some(h) = t4.number(row, "hs_m")? {
            hs.insert(t4.cell(row, "test")?.to_string(), h);
        }
    }
    let t = Table::read(&dir.join("table8_std_per_hs_530_533.csv"))?;
    let (mut meas, mut refs) = (Vec::new(), Vec::new());
    for case in ["530", "533"] {
        let h = *hs.get(case).ok_or_else(|| Error::Parse {
            file: t4.file.clone(),
            line: 0,
            message: format!("no Hs for test {case}"),
        })?;
        for row in &t.rows {
            let q = t.quantity(row)?;
            let pos = t.cell(row, "position")?;
            let src = format!("{}:{}", t.file, row.0);
            if let Some(v) = t.number(row, &format!("measured_{case}"))? {
                meas.push(std_obs(case, q, pos, v * h, 0.0, src.clone()));
            }
            if let Some(m) = t.number(row, &format!("simo_riflex_{case}"))? {
                refs.push(std_obs(case, q, pos, m * h, 1.0, src));
            }
        }
    }
    Ok((meas, refs))
}

/// Converts the paper's Tables 5, 6 and 8 from `data_dir`; the std uncertainties include the
/// sampling error from the model `setup` (normally the default model). Returns the measured
/// files and, last, the paper's own SIMO-RIFLEX values as a reference file in the same format.
pub fn convert_paper_data(data_dir: &Path, setup: &Setup) -> Result<Vec<Converted>> {
    let (p, p_ref) = table5(data_dir)?;
    let (mut s6, s6_ref) = table6(data_dir)?;
    let (mut s8, s8_ref) = table8(data_dir)?;
    for set in [&mut s6, &mut s8] {
        let samp = sampling_errors(setup, set)?;
        for (o, e) in set.iter_mut().zip(samp) {
            let q = o.response.unwrap_or(Quantity::YG);
            o.uncertainty = std_uncertainty(q, o.value, e);
        }
    }
    let cwd = std::env::current_dir().unwrap_or_default();
    let model = setup.model_path.strip_prefix(&cwd).unwrap_or(&setup.model_path).display().to_string();
    let common = |what: &str| {
        vec![format!(
            "{what} Converted by `floatbridge calibrate --convert-paper-data` from validation/paper (Viuff et al. 2020); see README.md."
        )]
    };
    let std_note = format!(
        "uncertainty = sqrt((5 % d)^2 + (1 % d, forces)^2 + floor^2 + (sampling d)^2); floor 65 kN shear, 0.08 deg rotation, 0.4 mm displacement; sampling = 3-h std sampling error from the response spectra of {model}"
    );
    let mut c5 = common("Paper Table 5: measured natural periods.");
    c5.push("Y2 from a decay test (1 %); the others from RAO / response-spectrum peaks of test 532 (3 %). Labels of the f_EI = 1.16 column.".into());
    let mut c6 = common("Paper Table 6: test 532 standard deviations, declared direction -90 deg.");
    c6.push(std_note.clone());
    let mut c8 = common(
        "Paper Table 8 (tests 530, 533): std per Hs multiplied back by the measured Hs of Table 4 (530: 1.04 m, 533: 0.96 m), so values are absolute stds.",
    );
    c8.push(std_note);
    let mut refs = p_ref;
    refs.extend(s6_ref);
    refs.extend(s8_ref);
    let c_ref = common(
        "The paper's own SIMO-RIFLEX results as reference values (not measurements): Table 5 f_EI = 1.16, Table 6 at -89.5 deg, Table 8 (-89.5 deg) times the measured Hs. The uncertainty column is a placeholder.",
    );
    Ok(vec![
        Converted { file_name: "table5_periods.csv".into(), observations: p, comments: c5 },
        Converted { file_name: "table6_test532_std.csv".into(), observations: s6, comments: c6 },
        Converted { file_name: "table8_tests530_533_std.csv".into(), observations: s8, comments: c8 },
        Converted { file_name: "paper_model_simo_riflex.csv".into(), observations: refs, comments: c_ref },
    ])
}

/// Default one-σ uncertainty of a synthetic observation with exact value `v`, following the
/// rules above: std with a typical 2 % sampling error, periods 1 % (decay, empty `case`) or 3 %,
/// static values √((0.4 mm)² + (1 % v)²) (displacements) or √(0.08² + (1 % v)²) (rotations),
/// RAO amplitudes 5 %.
pub fn default_uncertainty(o: &Observation, v: f64) -> f64 {
    match (o.kind, o.response) {
        (Kind::Std, Some(q)) => std_uncertainty(q, v, 0.02),
        (Kind::Period, _) => v * if o.case.is_empty() { DECAY_PERIOD } else { PEAK_PERIOD },
        (Kind::Static, Some(q)) => (instrument_floor(q).powi(2) + (0.01 * v).powi(2)).sqrt(),
        _ => OVERALL * v.abs(),
    }
}

/// "Measured" data from a model variant: the observations of `template` (only their kind, case,
/// response, position, label, direction and period are used) evaluated by the input model of
/// `setup` with the extra overrides `variant`, uncertainties from `uncertainty(observation,
/// exact value)`, and seeded Gaussian noise of that size (log-normal for amplitudes, additive for
/// static values). For identification tests and identifiability studies.
pub fn synthesize(
    setup: &Setup,
    template: &[Observation],
    variant: &[String],
    seed: u64,
    uncertainty: &dyn Fn(&Observation, f64) -> f64,
) -> Result<Vec<Observation>> {
    use rand::{RngExt, SeedableRng};
    let grid = super::evaluate::Grid { overrides: variant.to_vec(), drag: DragOptions::default() };
    let ev = super::evaluate::Evaluator::new(setup, &[], template, grid)?;
    let exact = ev.evaluate(&Vec::new(), &vec![true; ev.groups.len()])?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut normal = move || {
        // Box–Muller from two uniforms in (0, 1].
        let (u1, u2): (f64, f64) = (1.0 - rng.random::<f64>(), rng.random::<f64>());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    };
    Ok(template
        .iter()
        .zip(exact)
        .map(|(o, v)| {
            let s = uncertainty(o, v);
            let z = normal();
            // Noise in the residual's own scale (log of value + floor for amplitudes), so the exact
            // model's weighted residual is −z.
            let (value, unc) = if o.kind.log_scale() {
                let eps = Observation { value: v, ..o.clone() }.floor();
                let d = ((v + eps) * (z * s / (v + eps)).exp() - eps).max(1e-6 * v);
                (d, s * (d + eps) / (v + eps))
            } else {
                (v + z * s, s)
            };
            Observation { value, uncertainty: unc, unit: expected_unit(o.kind, o.response), ..o.clone() }
        })
        .collect())
}
