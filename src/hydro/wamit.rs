//! Reader and writer of the WAMIT numeric output files `.1` (added mass and damping), `.3`
//! (excitation, diffraction method) and `.hst` (hydrostatic restoring).
//!
//! Line formats (whitespace separated, Fortran `D` exponents accepted; blank lines and lines
//! starting with `#`, `%` or `!` are skipped):
//! - `.1`: `PER I J Ā(I,J) B̄(I,J)`; at the limits only `PER I J Ā(I,J)` (a fifth column there is
//!   ignored).
//! - `.3`: `PER BETA I |X̄| arg(X̄) Re(X̄) Im(X̄)` with BETA in degrees; Re and Im are used.
//! - `.hst`: `I J C̄(I,J)`.
//!
//! First column: the period T = 2π/ω \[s\] (WAMIT default, IPEROUT = 1) or, as an option, ω
//! \[rad/s\] itself. The limits use WAMIT's codes in either case: a negative value (WAMIT writes
//! −1) is the zero frequency (infinite period), 0 the infinite frequency (zero period). (HAMS
//! files written with a frequency column use the reverse codes; they are not supported.)
//! Limit rows in a `.3` file are ignored: X(0) follows from the hydrostatics, X(∞) = 0.
//!
//! Modes: I, J = 6(b − 1) + dof for body b (multi-body files have 6N modes); the number of modes
//! is 6·⌈max index / 6⌉ over the files. WAMIT omits terms that vanish by symmetry: a term or
//! mode absent at every frequency is zero. A term present at some frequency but absent at
//! another, or a heading missing at some period, is an error.
//!
//! Non-dimensional convention (WAMIT, length scale L = ULEN, dof d = (I − 1) mod 6 + 1):
//! A = Ā ρ L^k, B = B̄ ρ ω L^k with k = 3 (both d ≤ 3), 4 (one rotational), 5 (both rotational);
//! X = X̄ ρ g a L^m per wave amplitude a = 1 m, m = 2 (d ≤ 3), 3 (d ≥ 4);
//! C = C̄ ρ g L^k with k = 2 + [d_I ≥ 4] + [d_J ≥ 4] (2 for C33, 3 for C34, C35, 4 for C44, ...).
//! With ρ in t/m³ and g in m/s² the results are in t, kN, m, s. The dimensional option reads the
//! values as they are, already in t, kN, m, s (B itself, not B/ω).

use std::collections::{BTreeSet, HashMap};
use std::f64::consts::TAU;
use std::ffi::OsString;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use nalgebra::DMatrix;

use super::database::{ExcitationTable, HydroData, HydroDatabase, RadiationPoint};
use crate::C64;
use crate::error::{Error, Result};

/// Meaning of the first column of `.1` and `.3` files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FirstColumn {
    /// Wave period T \[s\] (WAMIT default, IPEROUT = 1).
    Period,
    /// Angular frequency ω \[rad/s\] (IPEROUT = 2).
    AngularFrequency,
}

/// Scaling of the values in the files.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Scaling {
    /// WAMIT non-dimensional values, made dimensional with the factors in the module doc.
    NonDimensional {
        /// Water density ρ \[t/m³\].
        rho: f64,
        /// Acceleration of gravity g \[m/s²\].
        g: f64,
        /// WAMIT length scale L = ULEN \[m\].
        ulen: f64,
    },
    /// Values already in t, kN, m, s.
    Dimensional,
}

/// How to interpret (or write) a set of WAMIT files.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WamitConvention {
    /// Non-dimensional (with ρ, g, ULEN) or dimensional values.
    pub scaling: Scaling,
    /// Whether the first column of `.1` and `.3` files is the period or ω.
    pub first_column: FirstColumn,
}

impl WamitConvention {
    /// WAMIT's own convention: non-dimensional values, period in the first column.
    pub fn nondimensional(rho: f64, g: f64, ulen: f64) -> Self {
        WamitConvention { scaling: Scaling::NonDimensional { rho, g, ulen }, first_column: FirstColumn::Period }
    }

    /// Dimensional values (t, kN, m, s), period in the first column.
    pub fn dimensional() -> Self {
        WamitConvention { scaling: Scaling::Dimensional, first_column: FirstColumn::Period }
    }

    /// The same convention with another first column.
    pub fn with_first_column(self, first_column: FirstColumn) -> Self {
        WamitConvention { first_column, ..self }
    }

    fn validate(&self) -> Result<()> {
        if let Scaling::NonDimensional { rho, g, ulen } = self.scaling {
            for (v, name) in [(rho, "rho"), (g, "g"), (ulen, "ulen")] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(Error::input("WAMIT convention", name, format!("{v} must be finite and > 0")));
                }
            }
        }
        Ok(())
    }

    /// Factor from Ā to A for modes `i`, `j` (0-based); B additionally scales with ω.
    fn radiation_scale(&self, i: usize, j: usize) -> f64 {
        match self.scaling {
            Scaling::NonDimensional { rho, ulen, .. } => rho * ulen.powi(3 + rot(i) + rot(j)),
            Scaling::Dimensional => 1.0,
        }
    }

    /// Factor from X̄ to X (per metre of wave amplitude) for mode `i`.
    fn excitation_scale(&self, i: usize) -> f64 {
        match self.scaling {
            Scaling::NonDimensional { rho, g, ulen } => rho * g * ulen.powi(2 + rot(i)),
            Scaling::Dimensional => 1.0,
        }
    }

    /// Factor from C̄ to C for modes `i`, `j`.
    fn hydrostatic_scale(&self, i: usize, j: usize) -> f64 {
        match self.scaling {
            Scaling::NonDimensional { rho, g, ulen } => rho * g * ulen.powi(2 + rot(i) + rot(j)),
            Scaling::Dimensional => 1.0,
        }
    }

    /// B̄ = B / (this · A-scale): ω for the non-dimensional convention, 1 otherwise.
    fn damping_omega_factor(&self, omega: f64) -> f64 {
        match self.scaling {
            Scaling::NonDimensional { .. } => omega,
            Scaling::Dimensional => 1.0,
        }
    }

    fn decode(&self, v: f64) -> Freq {
        if v < 0.0 {
            Freq::Zero
        } else if v == 0.0 {
            Freq::Infinite
        } else {
            match self.first_column {
                FirstColumn::Period => Freq::Finite(TAU / v),
                FirstColumn::AngularFrequency => Freq::Finite(v),
            }
        }
    }

    fn encode(&self, f: Freq) -> f64 {
        match f {
            Freq::Zero => -1.0,
            Freq::Infinite => 0.0,
            Freq::Finite(w) => match self.first_column {
                FirstColumn::Period => TAU / w,
                FirstColumn::AngularFrequency => w,
            },
        }
    }
}

/// 1 for a rotational dof of mode `i` (0-based, 6 modes per body), 0 for a translation.
fn rot(i: usize) -> i32 {
    i32::from(i % 6 >= 3)
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Freq {
    Zero,
    Infinite,
    Finite(f64),
}

impl Freq {
    fn describe(self) -> String {
        match self {
            Freq::Zero => "the zero-frequency row".into(),
            Freq::Infinite => "the infinite-frequency row".into(),
            Freq::Finite(w) => format!("frequency {w:.6} rad/s (period {:.6} s)", TAU / w),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Line parsing
// ---------------------------------------------------------------------------------------------

/// The data lines of a file: (1-based line number, tokens).
fn data_lines(text: &str) -> impl Iterator<Item = (usize, Vec<&str>)> {
    text.lines().enumerate().filter_map(|(k, l)| {
        let t = l.trim();
        let skip = t.is_empty() || t.starts_with('#') || t.starts_with('%') || t.starts_with('!');
        (!skip).then(|| (k + 1, t.split_whitespace().collect()))
    })
}

fn parse_error(file: &str, line: usize, message: String) -> Error {
    Error::Parse { file: file.to_string(), line, message }
}

fn number(file: &str, line: usize, tok: &str, what: &str) -> Result<f64> {
    let v: f64 = tok
        .replace(['D', 'd'], "E")
        .parse()
        .map_err(|_| parse_error(file, line, format!("{what}: `{tok}` is not a number")))?;
    if !v.is_finite() {
        return Err(parse_error(file, line, format!("{what}: `{tok}` is not finite")));
    }
    Ok(v)
}

fn mode(file: &str, line: usize, tok: &str, what: &str) -> Result<usize> {
    use crate::model::limits::MAX_WAMIT_MODES;
    match tok.parse::<usize>() {
        Ok(m) if (1..=MAX_WAMIT_MODES).contains(&m) => Ok(m - 1),
        Ok(m) if m > MAX_WAMIT_MODES => Err(parse_error(
            file,
            line,
            format!("{what}: mode index {m} exceeds the limit of {MAX_WAMIT_MODES} (floatbridge::model::limits)"),
        )),
        _ => Err(parse_error(file, line, format!("{what}: `{tok}` is not a mode index >= 1"))),
    }
}

fn expect_columns(file: &str, line: usize, toks: &[&str], allowed: &[usize], layout: &str) -> Result<()> {
    if allowed.contains(&toks.len()) {
        Ok(())
    } else {
        Err(parse_error(file, line, format!("expected `{layout}`, found {} columns", toks.len())))
    }
}

/// Map key for grouping rows by their first column (exact value; every negative code is the zero
/// frequency, 0 and -0 the infinite one).
fn freq_key(freq: Freq, first: f64) -> u64 {
    match freq {
        Freq::Zero => u64::MAX,
        Freq::Infinite => u64::MAX - 1,
        Freq::Finite(_) => first.to_bits(),
    }
}

fn key(v: f64) -> u64 {
    v.to_bits()
}

/// Rows of one frequency in a `.1` file.
struct Group1 {
    freq: Freq,
    first_line: usize,
    /// (i, j) → (Ā, B̄) as read (B̄ = 0 at the limits).
    terms: HashMap<(usize, usize), (f64, f64)>,
}

fn parse_1(text: &str, file: &str, conv: &WamitConvention) -> Result<(Vec<Group1>, usize)> {
    let mut groups: Vec<Group1> = Vec::new();
    let mut index: HashMap<u64, usize> = HashMap::new();
    let mut max_mode = 0;
    for (line, toks) in data_lines(text) {
        expect_columns(file, line, &toks, &[4, 5], "PER I J A B")?;
        let first = number(file, line, toks[0], "first column")?;
        let freq = conv.decode(first);
        let i = mode(file, line, toks[1], "I")?;
        let j = mode(file, line, toks[2], "J")?;
        let a = number(file, line, toks[3], "added mass")?;
        let b = match (freq, toks.get(4)) {
            (Freq::Finite(_), Some(t)) => number(file, line, t, "damping")?,
            (Freq::Finite(_), None) => {
                return Err(parse_error(file, line, "missing damping column (PER I J A B)".into()));
            }
            _ => 0.0,
        };
        let k = freq_key(freq, first);
        let g = *index.entry(k).or_insert_with(|| {
            groups.push(Group1 { freq, first_line: line, terms: HashMap::new() });
            groups.len() - 1
        });
        if groups[g].terms.insert((i, j), (a, b)).is_some() {
            return Err(parse_error(
                file,
                line,
                format!("term ({},{}) given twice for {}", i + 1, j + 1, freq.describe()),
            ));
        }
        max_mode = max_mode.max(i + 1).max(j + 1);
    }
    if groups.is_empty() {
        return Err(parse_error(file, 1, "no data lines".into()));
    }
    // Every frequency must carry the same set of terms.
    let all: BTreeSet<(usize, usize)> = groups.iter().flat_map(|g| g.terms.keys().copied()).collect();
    for g in &groups {
        if let Some((i, j)) = all.iter().find(|t| !g.terms.contains_key(t)) {
            return Err(parse_error(
                file,
                g.first_line,
                format!(
                    "term ({},{}) is missing for {} (present for other frequencies)",
                    i + 1,
                    j + 1,
                    g.freq.describe()
                ),
            ));
        }
    }
    Ok((groups, max_mode))
}

/// Rows of one period in a `.3` file.
struct Group3 {
    omega: f64,
    first_line: usize,
    /// heading key → (heading \[deg\], mode → X̄).
    headings: HashMap<u64, (f64, HashMap<usize, C64>)>,
}

fn parse_3(text: &str, file: &str, conv: &WamitConvention) -> Result<(Vec<Group3>, usize)> {
    let mut groups: Vec<Group3> = Vec::new();
    let mut index: HashMap<u64, usize> = HashMap::new();
    let mut max_mode = 0;
    for (line, toks) in data_lines(text) {
        expect_columns(file, line, &toks, &[7], "PER BETA I MOD PHA RE IM")?;
        let first = number(file, line, toks[0], "first column")?;
        let beta = number(file, line, toks[1], "heading")?;
        let i = mode(file, line, toks[2], "I")?;
        for (t, what) in [(toks[3], "modulus"), (toks[4], "phase")] {
            number(file, line, t, what)?;
        }
        let x = C64::new(number(file, line, toks[5], "real part")?, number(file, line, toks[6], "imaginary part")?);
        max_mode = max_mode.max(i + 1);
        let Freq::Finite(omega) = conv.decode(first) else {
            continue;
        };
        let g = *index.entry(key(first)).or_insert_with(|| {
            groups.push(Group3 { omega, first_line: line, headings: HashMap::new() });
            groups.len() - 1
        });
        let modes = &mut groups[g].headings.entry(key(beta)).or_insert_with(|| (beta, HashMap::new())).1;
        if modes.insert(i, x).is_some() {
            return Err(parse_error(
                file,
                line,
                format!("mode {} at heading {beta}° given twice for {}", i + 1, Freq::Finite(omega).describe()),
            ));
        }
    }
    if groups.is_empty() {
        return Err(parse_error(file, 1, "no finite-frequency data lines".into()));
    }
    check_complete_3(&groups, file)?;
    Ok((groups, max_mode))
}

/// Every period must have every heading, and every heading every mode.
fn check_complete_3(groups: &[Group3], file: &str) -> Result<()> {
    let headings: BTreeSet<u64> = groups.iter().flat_map(|g| g.headings.keys().copied()).collect();
    let modes: BTreeSet<usize> =
        groups.iter().flat_map(|g| g.headings.values().flat_map(|h| h.1.keys().copied())).collect();
    for g in groups {
        let describe = Freq::Finite(g.omega).describe();
        if let Some(h) = headings.iter().find(|h| !g.headings.contains_key(h)) {
            return Err(parse_error(
                file,
                g.first_line,
                format!("heading {}° is missing for {describe} (present for other periods)", f64::from_bits(*h)),
            ));
        }
        for (beta, m) in g.headings.values() {
            if let Some(i) = modes.iter().find(|i| !m.contains_key(i)) {
                return Err(parse_error(
                    file,
                    g.first_line,
                    format!("mode {} is missing at heading {beta}° for {describe}", i + 1),
                ));
            }
        }
    }
    Ok(())
}

/// Hydrostatic terms (i, j) → C̄ as read.
type HstTerms = HashMap<(usize, usize), f64>;

fn parse_hst(text: &str, file: &str) -> Result<(HstTerms, usize)> {
    let mut terms = HashMap::new();
    let mut max_mode = 0;
    for (line, toks) in data_lines(text) {
        expect_columns(file, line, &toks, &[3], "I J C")?;
        let i = mode(file, line, toks[0], "I")?;
        let j = mode(file, line, toks[1], "J")?;
        let c = number(file, line, toks[2], "restoring coefficient")?;
        if terms.insert((i, j), c).is_some() {
            return Err(parse_error(file, line, format!("term ({},{}) given twice", i + 1, j + 1)));
        }
        max_mode = max_mode.max(i + 1).max(j + 1);
    }
    if terms.is_empty() {
        return Err(parse_error(file, 1, "no data lines".into()));
    }
    Ok((terms, max_mode))
}

// ---------------------------------------------------------------------------------------------
// Assembly into dimensional data
// ---------------------------------------------------------------------------------------------

type Radiation = (Vec<RadiationPoint>, Option<DMatrix<f64>>, Option<DMatrix<f64>>);

fn assemble_1(groups: Vec<Group1>, n: usize, conv: &WamitConvention) -> Radiation {
    let mut points = Vec::new();
    let (mut zero, mut inf) = (None, None);
    for g in groups {
        let value = |f: &dyn Fn(&(f64, f64)) -> f64, scale: &dyn Fn(usize, usize) -> f64| {
            DMatrix::from_fn(n, n, |i, j| g.terms.get(&(i, j)).map_or(0.0, |t| f(t) * scale(i, j)))
        };
        let added_mass = value(&|t| t.0, &|i, j| conv.radiation_scale(i, j));
        match g.freq {
            Freq::Zero => zero = Some(added_mass),
            Freq::Infinite => inf = Some(added_mass),
            Freq::Finite(omega) => {
                let wf = conv.damping_omega_factor(omega);
                let damping = value(&|t| t.1, &|i, j| conv.radiation_scale(i, j) * wf);
                points.push(RadiationPoint { omega, added_mass, damping });
            }
        }
    }
    (points, zero, inf)
}

/// Excitation table from the `.3` groups. Headings equal modulo 360° (e.g. 0° and 360°) are
/// merged after checking that their values agree.
fn assemble_3(groups: &[Group3], n: usize, conv: &WamitConvention, file: &str) -> Result<ExcitationTable> {
    let mut headings: Vec<(u64, f64)> = groups[0].headings.iter().map(|(k, v)| (*k, v.0)).collect();
    headings.sort_by(|a, b| a.1.total_cmp(&b.1));
    let get =
        |g: &Group3, h: u64, m: usize| g.headings[&h].1.get(&m).copied().unwrap_or_default() * conv.excitation_scale(m);
    // Keep the first of headings that coincide on the circle.
    let wrapped = |deg: f64| super::interp::wrap_angle(deg.to_radians());
    let mut kept: Vec<(u64, f64)> = Vec::new();
    for &(h, deg) in &headings {
        let same = kept.iter().find(|(_, d)| {
            let diff = (wrapped(*d) - wrapped(deg)).abs();
            diff.min(TAU - diff) < 1e-9
        });
        match same {
            None => kept.push((h, deg)),
            Some(&(k, d)) => {
                let scale = groups.iter().flat_map(|g| (0..n).map(move |m| get(g, k, m).norm())).fold(0.0, f64::max);
                let worst = groups
                    .iter()
                    .flat_map(|g| (0..n).map(move |m| (get(g, k, m) - get(g, h, m)).norm()))
                    .fold(0.0, f64::max);
                if worst > 1e-4 * scale {
                    return Err(Error::input(
                        file,
                        "heading",
                        format!("headings {d}° and {deg}° are the same direction but their excitation differs"),
                    ));
                }
            }
        }
    }
    let mut values = Vec::with_capacity(groups.len() * kept.len() * n);
    for g in groups {
        for &(h, _) in &kept {
            values.extend((0..n).map(|m| get(g, h, m)));
        }
    }
    let omegas = groups.iter().map(|g| g.omega).collect();
    let betas = kept.iter().map(|k| k.1.to_radians()).collect();
    ExcitationTable::new(omegas, betas, n, values).map_err(|e| relabel(e, file))
}

fn assemble_hst(terms: &HstTerms, n: usize, conv: &WamitConvention) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |i, j| terms.get(&(i, j)).map_or(0.0, |c| c * conv.hydrostatic_scale(i, j)))
}

/// Puts the file name on an in-memory data error.
fn relabel(e: Error, file: &str) -> Error {
    match e {
        Error::Input { field, message, .. } => Error::Input { file: file.to_string(), field, message },
        other => other,
    }
}

/// `stem` + `.ext` (appended, so a stem containing dots is kept whole).
pub fn with_suffix(stem: &Path, ext: &str) -> PathBuf {
    let mut s = OsString::from(stem.as_os_str());
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::io(path, e))
}

impl HydroDatabase {
    /// Reads `stem.1`, `stem.3` and, if it exists, `stem.hst`, interpreted with `conv`.
    pub fn read_wamit(stem: &Path, conv: &WamitConvention) -> Result<Self> {
        conv.validate()?;
        let (p1, p3, ph) = (with_suffix(stem, "1"), with_suffix(stem, "3"), with_suffix(stem, "hst"));
        let (f1, f3, fh) = (p1.display().to_string(), p3.display().to_string(), ph.display().to_string());
        let (g1, m1) = parse_1(&read_text(&p1)?, &f1, conv)?;
        let (g3, m3) = parse_3(&read_text(&p3)?, &f3, conv)?;
        let hst = if ph.exists() { Some(parse_hst(&read_text(&ph)?, &fh)?) } else { None };
        let max_mode = m1.max(m3).max(hst.as_ref().map_or(0, |h| h.1));
        let n = 6 * max_mode.div_ceil(6);
        let (radiation, added_mass_zero, added_mass_inf) = assemble_1(g1, n, conv);
        let excitation = assemble_3(&g3, n, conv, &f3)?;
        let hydrostatics = hst.map(|(t, _)| assemble_hst(&t, n, conv));
        let data = HydroData { radiation, added_mass_zero, added_mass_inf, excitation, hydrostatics };
        HydroDatabase::new(stem.display().to_string(), data).map_err(|e| relabel(e, &f1))
    }

    /// Writes `stem.1`, `stem.3` and (when the hydrostatics are known) `stem.hst` in the
    /// convention `conv`, with every term (zeros included) and 10 significant digits. Rows:
    /// zero frequency, infinite frequency, then ascending ω.
    pub fn write_wamit(&self, stem: &Path, conv: &WamitConvention) -> Result<()> {
        conv.validate()?;
        let write = |ext: &str, text: String| {
            let path = with_suffix(stem, ext);
            crate::io::atomic::write_text_atomic(&path, &text)
        };
        write("1", self.format_1(conv))?;
        write("3", self.format_3(conv))?;
        if let Some(c) = self.hydrostatics() {
            write("hst", format_hst(c, conv))?;
        }
        Ok(())
    }

    fn format_1(&self, conv: &WamitConvention) -> String {
        let n = self.n_modes();
        let mut s = String::new();
        let limits = [(Freq::Zero, self.a_zero()), (Freq::Infinite, self.a_inf())];
        for (freq, a) in limits.iter().filter_map(|(f, a)| a.map(|a| (*f, a))) {
            for (i, j) in square(n) {
                let a = a[(i, j)] / conv.radiation_scale(i, j);
                let _ = writeln!(s, "{} {:5} {:5} {}", e(conv.encode(freq)), i + 1, j + 1, e(a));
            }
        }
        for p in self.radiation_points() {
            let first = e(conv.encode(Freq::Finite(p.omega)));
            let wf = conv.damping_omega_factor(p.omega);
            for (i, j) in square(n) {
                let scale = conv.radiation_scale(i, j);
                let (a, b) = (p.added_mass[(i, j)] / scale, p.damping[(i, j)] / (scale * wf));
                let _ = writeln!(s, "{first} {:5} {:5} {} {}", i + 1, j + 1, e(a), e(b));
            }
        }
        s
    }

    fn format_3(&self, conv: &WamitConvention) -> String {
        let t = self.excitation_table();
        let mut s = String::new();
        for (iw, &w) in t.omegas().iter().enumerate() {
            let first = e(conv.encode(Freq::Finite(w)));
            for (ib, beta) in t.headings().iter().enumerate() {
                for (m, x) in t.value(iw, ib).iter().enumerate() {
                    let x = x / conv.excitation_scale(m);
                    let (modulus, phase) = (x.norm(), x.im.atan2(x.re).to_degrees());
                    let _ = writeln!(
                        s,
                        "{first} {:>16.10} {:5} {} {:>16.10} {} {}",
                        beta.to_degrees(),
                        m + 1,
                        e(modulus),
                        phase,
                        e(x.re),
                        e(x.im)
                    );
                }
            }
        }
        s
    }
}

fn format_hst(c: &DMatrix<f64>, conv: &WamitConvention) -> String {
    let mut s = String::new();
    for (i, j) in square(c.nrows()) {
        let _ = writeln!(s, "{:5} {:5} {}", i + 1, j + 1, e(c[(i, j)] / conv.hydrostatic_scale(i, j)));
    }
    s
}

fn square(n: usize) -> impl Iterator<Item = (usize, usize)> {
    (0..n).flat_map(move |i| (0..n).map(move |j| (i, j)))
}

/// Fortran-like scientific notation with 10 significant digits, e.g. ` 1.234567890E+02`.
fn e(x: f64) -> String {
    let s = format!("{x:.9E}");
    match s.split_once('E') {
        Some((mant, exp)) => {
            let exp: i32 = exp.parse().unwrap_or(0);
            format!("{mant:>12}E{exp:+03}")
        }
        None => s,
    }
}
