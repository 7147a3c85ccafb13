//! Validation reports against the paper's tables (Markdown), from computed results only.

use crate::error::{Error, Result};
use crate::frequency::modal::Mode;
use crate::frequency::response::Quantity;
use crate::statistics::sea_response::SeaResponse;
use serde::Deserialize;
use std::fmt::Write;
use std::path::Path;

/// Table 5 row: SIMO-RIFLEX periods at f_EI = 1.00 and 1.16 and the measured period.
#[derive(Debug, Clone, Deserialize)]
pub struct Table5Row {
    /// Mode number in the paper's table (1-based).
    pub n: usize,
    /// Mode label with bending stiffness factor f_EI = 1.00, paper's style (`Y2`, `Z1`, `RX1`).
    pub shape_fei100: String,
    /// SIMO-RIFLEX natural period with f_EI = 1.00 \[s\].
    pub period_fei100_s: f64,
    /// Mode label with f_EI = 1.16.
    pub shape_fei116: String,
    /// SIMO-RIFLEX natural period with f_EI = 1.16 \[s\].
    pub period_fei116_s: f64,
    /// Period measured in the model test \[s\], if the mode was identified.
    pub measured_s: Option<f64>,
}

/// Table 6 row: test 532 std, measured and SIMO-RIFLEX at three directions.
#[derive(Debug, Clone, Deserialize)]
pub struct Table6Row {
    /// Test identifier (`532`).
    pub test: String,
    /// Response quantity name, as parsed by [`Quantity::parse`] (`YG`, `MZG`...).
    pub response: String,
    /// Position name (`Pos1`, `End1`...).
    pub position: String,
    /// Unit of the standard deviations (`m`, `deg`, `kN`, `kNm`).
    pub unit: String,
    /// Measured standard deviation.
    pub measured: f64,
    /// SIMO-RIFLEX standard deviation with main wave direction −89.0°.
    pub simo_riflex_m89p0: f64,
    /// SIMO-RIFLEX standard deviation with main wave direction −89.5°.
    pub simo_riflex_m89p5: f64,
    /// SIMO-RIFLEX standard deviation with main wave direction −90.0°.
    pub simo_riflex_m90p0: f64,
}

/// Table 8 row: std / Hs for tests 530 and 533.
#[derive(Debug, Clone, Deserialize)]
pub struct Table8Row {
    /// Response quantity name, as parsed by [`Quantity::parse`].
    pub response: String,
    /// Position name (`Pos1`...).
    pub position: String,
    /// Unit of std / Hs (`m/m`, `deg/m`, `kN/m`, `kNm/m`).
    pub unit: String,
    /// Measured std / Hs in test 530.
    pub measured_530: f64,
    /// Measured std / Hs in test 533.
    pub measured_533: f64,
    /// SIMO-RIFLEX std / Hs for test 530.
    pub simo_riflex_530: f64,
    /// SIMO-RIFLEX std / Hs for test 533.
    pub simo_riflex_533: f64,
}

/// Reads a CSV of rows of type T, naming the file and line on errors.
pub fn read_csv<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<Vec<T>> {
    let file = path.display().to_string();
    let mut rdr = csv::Reader::from_path(path).map_err(|e| Error::input(&file, "(file)", e.to_string()))?;
    rdr.deserialize()
        .enumerate()
        .map(|(i, r)| r.map_err(|e| Error::Parse { file: file.clone(), line: i + 2, message: e.to_string() }))
        .collect()
}

/// Standard deviation of `response` at `position` in a result.
pub fn std_of(r: &SeaResponse, response: &str, position: &str) -> Option<f64> {
    let q = Quantity::parse(response)?;
    r.responses.iter().zip(&r.stats).find(|(x, _)| x.quantity == q && x.position == position).map(|(_, s)| s.std)
}

/// Median of |ln f| over factors (NaN and non-positive values skipped).
pub fn median_abs_ln(factors: &[f64]) -> f64 {
    let mut v: Vec<f64> = factors.iter().filter(|f| f.is_finite() && **f > 0.0).map(|f| f.ln().abs()).collect();
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) }
}

fn mode_by_label<'a>(modes: &'a [Mode], label: &str) -> Option<&'a Mode> {
    modes.iter().find(|m| m.label == label)
}

fn fmt_opt(v: Option<f64>, prec: usize) -> String {
    v.map_or("–".into(), |x| format!("{x:.prec$}"))
}

/// validation/modes.md: our periods (undamped with A(ω_n), damped pole, A∞ only) at f_EI = 1.00
/// and 1.16 against the paper's Table 5, matched by mode label.
pub fn modes_markdown(table: &[Table5Row], fei100: &[Mode], fei116: &[Mode], coupled: &[Mode], header: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{header}");
    let _ = writeln!(
        s,
        "| n | label | SIMO f_EI=1.00 [s] | ours f_EI=1.00: T [s] | T_d [s] | T(A∞) [s] | ζ_pole | ours coupled DB: T_d [s] | SIMO f_EI=1.16 [s] | ours f_EI=1.16: T [s] | T_d [s] | T_peak [s] | measured [s] | ours T_d(1.16)/measured − 1 |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for row in table {
        let a = mode_by_label(fei100, &row.shape_fei100);
        let b = mode_by_label(fei116, &row.shape_fei116);
        let c = mode_by_label(coupled, &row.shape_fei100);
        let diff = match (b, row.measured_s) {
            (Some(m), Some(x)) => format!("{:+.1} %", 100.0 * (m.damped_period / x - 1.0)),
            _ => "–".into(),
        };
        let _ = writeln!(
            s,
            "| {} | {} / {} | {:.2} | {} | {} | {} | {} | {} | {:.2} | {} | {} | {} | {} | {} |",
            row.n,
            row.shape_fei100,
            row.shape_fei116,
            row.period_fei100_s,
            fmt_opt(a.map(|m| m.period), 2),
            fmt_opt(a.map(|m| m.damped_period), 2),
            fmt_opt(a.map(|m| m.period_start), 2),
            fmt_opt(a.map(|m| m.damping_ratio), 3),
            fmt_opt(c.map(|m| m.damped_period), 2),
            row.period_fei116_s,
            fmt_opt(b.map(|m| m.period), 2),
            fmt_opt(b.map(|m| m.damped_period), 2),
            fmt_opt(b.and_then(|m| m.forced_peak_period), 2),
            fmt_opt(row.measured_s, 2),
            diff
        );
    }
    s
}

/// validation/table6.md body: the paper's Table 6 with our values at three directions.
/// `ours` = results at −89.0°, −89.5°, −90.0°.
pub fn table6_markdown(table: &[Table6Row], ours: [&SeaResponse; 3]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| response | position | unit | measured | SIMO −89.0 | SIMO −89.5 | SIMO −90.0 | ours −89.0 | ours −89.5 | ours −90.0 | SIMO factor −89.5 | ours factor −89.0 | ours factor −89.5 | ours factor −90.0 |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut fac: [Vec<f64>; 3] = Default::default();
    let mut simo: [Vec<f64>; 3] = Default::default();
    for r in table {
        let v: Vec<Option<f64>> = ours.iter().map(|o| std_of(o, &r.response, &r.position)).collect();
        let f: Vec<f64> = v.iter().map(|x| x.map_or(f64::NAN, |x| x / r.measured)).collect();
        for k in 0..3 {
            fac[k].push(f[k]);
        }
        for (k, sv) in [r.simo_riflex_m89p0, r.simo_riflex_m89p5, r.simo_riflex_m90p0].iter().enumerate() {
            simo[k].push(sv / r.measured);
        }
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.2} |",
            r.response,
            r.position,
            r.unit,
            r.measured,
            r.simo_riflex_m89p0,
            r.simo_riflex_m89p5,
            r.simo_riflex_m90p0,
            fmt_e(v[0]),
            fmt_e(v[1]),
            fmt_e(v[2]),
            r.simo_riflex_m89p5 / r.measured,
            f[0],
            f[1],
            f[2]
        );
    }
    let _ = writeln!(
        s,
        "| **median \\|ln factor\\|** | | | | {:.3} | {:.3} | {:.3} | | | | | {:.3} | {:.3} | {:.3} |",
        median_abs_ln(&simo[0]),
        median_abs_ln(&simo[1]),
        median_abs_ln(&simo[2]),
        median_abs_ln(&fac[0]),
        median_abs_ln(&fac[1]),
        median_abs_ln(&fac[2])
    );
    s
}

fn fmt_e(v: Option<f64>) -> String {
    v.map_or("–".into(), |x| format!("{x:.3e}"))
}

/// validation table 8 body: std/Hs for tests 530 and 533 (measured Hs of Table 4).
pub fn table8_markdown(table: &[Table8Row], r530: &SeaResponse, hs530: f64, r533: &SeaResponse, hs533: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| response | position | unit | measured 530 | measured 533 | SIMO 530 | SIMO 533 | ours 530 | ours 533 | ours factor 530 | ours factor 533 | SIMO factor 530 | SIMO factor 533 |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let (mut f0, mut f3, mut s0, mut s3) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut inc_exp, mut inc_simo, mut inc_ours) = (Vec::new(), Vec::new(), Vec::new());
    for r in table {
        let a = std_of(r530, &r.response, &r.position).map(|x| x / hs530);
        let b = std_of(r533, &r.response, &r.position).map(|x| x / hs533);
        let fa = a.map_or(f64::NAN, |x| x / r.measured_530);
        let fb = b.map_or(f64::NAN, |x| x / r.measured_533);
        f0.push(fa);
        f3.push(fb);
        s0.push(r.simo_riflex_530 / r.measured_530);
        s3.push(r.simo_riflex_533 / r.measured_533);
        inc_exp.push(r.measured_533 / r.measured_530 - 1.0);
        inc_simo.push(r.simo_riflex_533 / r.simo_riflex_530 - 1.0);
        if let (Some(a), Some(b)) = (a, b) {
            inc_ours.push(b / a - 1.0);
        }
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {} | {} | {:.2} | {:.2} | {:.2} | {:.2} |",
            r.response,
            r.position,
            r.unit,
            r.measured_530,
            r.measured_533,
            r.simo_riflex_530,
            r.simo_riflex_533,
            fmt_e(a),
            fmt_e(b),
            fa,
            fb,
            r.simo_riflex_530 / r.measured_530,
            r.simo_riflex_533 / r.measured_533
        );
    }
    let _ = writeln!(
        s,
        "| **median \\|ln factor\\|** | | | | | | | | | {:.3} | {:.3} | {:.3} | {:.3} |",
        median_abs_ln(&f0),
        median_abs_ln(&f3),
        median_abs_ln(&s0),
        median_abs_ln(&s3)
    );
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let _ = writeln!(
        s,
        "\nAverage increase of the normalised response from test 530 to 533 (effect of the 0.92 m/s current): measured {:+.0} %, SIMO-RIFLEX {:+.0} %, ours {:+.0} %.",
        100.0 * mean(&inc_exp),
        100.0 * mean(&inc_simo),
        100.0 * mean(&inc_ours)
    );
    s
}
