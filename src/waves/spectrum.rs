//! Wave spectra: the 3-parameter JONSWAP spectrum and user-tabulated (measured) spectra.
//!
//! All densities are one-sided in angular frequency, S(ω) [m²·s/rad], with
//! ∫₀^∞ S dω = m0 = Hs²/16 \[m²\].

use std::path::Path;

use crate::error::{Error, Result};
use crate::numeric::quadrature_weights;

/// Column names a tabulated spectrum CSV must have, in this order.
pub const SPECTRUM_CSV_HEADER: [&str; 2] = ["omega_rad_s", "density"];

/// Largest accepted JONSWAP γ (A_γ = 1 − 0.287 ln γ stays positive; DNV quotes 1 ≤ γ ≤ 7).
pub const MAX_GAMMA: f64 = 20.0;

/// A one-sided wave spectrum S(ω) [m²·s/rad].
#[derive(Debug, Clone, PartialEq)]
pub enum Spectrum {
    /// 3-parameter JONSWAP (DNV-RP-C205 §3.5.5):
    /// S(ω) = A_γ · (5/16) Hs² ωp⁴ ω⁻⁵ exp(−(5/4)(ωp/ω)⁴) · γ^r,
    /// r = exp(−(ω − ωp)² / (2 σ² ωp²)), σ = 0.07 for ω ≤ ωp and 0.09 above, ωp = 2π/Tp,
    /// A_γ = 1 − 0.287 ln γ. γ = 1 is Pierson–Moskowitz. Construct with [`Spectrum::jonswap`].
    Jonswap {
        /// Significant wave height Hs \[m\].
        hs: f64,
        /// Peak period Tp \[s\].
        tp: f64,
        /// Peak enhancement factor γ ≥ 1 [-].
        gamma: f64,
    },
    /// Tabulated density, linearly interpolated between points and zero outside
    /// `[omega[0], omega[last]]`. `omega` strictly ascending, ≥ 0; `density` ≥ 0 with a positive
    /// integral. Construct with [`Spectrum::tabulated`] or [`Spectrum::from_csv`].
    Tabulated {
        /// Angular frequencies [rad/s].
        omega: Vec<f64>,
        /// Spectral density at each frequency [m²·s/rad].
        density: Vec<f64>,
    },
}

impl Spectrum {
    /// Validated JONSWAP spectrum: Hs > 0 \[m\], Tp > 0 \[s\], 1 ≤ γ ≤ [`MAX_GAMMA`], all finite.
    pub fn jonswap(hs: f64, tp: f64, gamma: f64) -> Result<Self> {
        let bad = |what: &str, v: f64| Error::Numerical(format!("JONSWAP: {what} = {v} is invalid"));
        if !(hs.is_finite() && hs > 0.0) {
            return Err(bad("Hs (must be > 0)", hs));
        }
        if !(tp.is_finite() && tp > 0.0) {
            return Err(bad("Tp (must be > 0)", tp));
        }
        if !(gamma.is_finite() && (1.0..=MAX_GAMMA).contains(&gamma)) {
            return Err(bad("gamma (must be in [1, 20])", gamma));
        }
        Ok(Spectrum::Jonswap { hs, tp, gamma })
    }

    /// Validated tabulated spectrum; `label` names the data source in error messages.
    pub fn tabulated(omega: Vec<f64>, density: Vec<f64>, label: &str) -> Result<Self> {
        let err = |message: String| Error::OutOfRange { file: label.to_string(), message };
        if omega.len() != density.len() || omega.len() < 2 {
            return Err(err(format!(
                "need at least 2 (omega, density) pairs of equal length, got {} and {}",
                omega.len(),
                density.len()
            )));
        }
        if let Some(i) = omega.iter().position(|w| !(w.is_finite() && *w >= 0.0)) {
            return Err(err(format!("omega[{i}] = {} must be finite and >= 0", omega[i])));
        }
        if let Some(i) = omega.windows(2).position(|p| p[1] <= p[0]) {
            return Err(err(format!("omega must be strictly ascending: {} then {}", omega[i], omega[i + 1])));
        }
        if let Some(i) = density.iter().position(|s| !(s.is_finite() && *s >= 0.0)) {
            return Err(err(format!("density[{i}] = {} must be finite and >= 0", density[i])));
        }
        let spectrum = Spectrum::Tabulated { omega, density };
        if spectrum.target_m0() <= 0.0 {
            return Err(err("spectrum has zero energy".to_string()));
        }
        Ok(spectrum)
    }

    /// Reads a tabulated spectrum from a CSV file with header `omega_rad_s,density`
    /// (ω [rad/s] strictly ascending, S [m²·s/rad] ≥ 0; lines starting with `#` are comments).
    /// Errors name the file and the line.
    pub fn from_csv(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let parse = |line: usize, message: String| Error::Parse { file: file.clone(), line, message };
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_path(path)
            .map_err(|e| csv_error(path, e))?;
        let header = reader.headers().map_err(|e| csv_error(path, e))?.clone();
        let columns: Vec<&str> = header.iter().collect();
        if columns != SPECTRUM_CSV_HEADER {
            let line = header.position().map_or(1, |p| p.line() as usize);
            return Err(parse(line, format!("header must be `omega_rad_s,density`, found `{}`", columns.join(","))));
        }
        let (mut omega, mut density) = (Vec::<f64>::new(), Vec::new());
        for record in reader.records() {
            let record = record.map_err(|e| csv_error(path, e))?;
            let line = record.position().map_or(0, |p| p.line() as usize);
            let value = |col: usize| -> Result<f64> {
                let text = record.get(col).unwrap_or("");
                text.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                    parse(line, format!("`{}` = `{text}` is not a finite number", SPECTRUM_CSV_HEADER[col]))
                })
            };
            let (w, s) = (value(0)?, value(1)?);
            if w < 0.0 {
                return Err(parse(line, format!("omega_rad_s = {w} must be >= 0")));
            }
            if let Some(&p) = omega.last()
                && w <= p
            {
                return Err(parse(line, format!("omega_rad_s = {w} is not above the previous value {p}")));
            }
            if s < 0.0 {
                return Err(parse(line, format!("density = {s} must be >= 0")));
            }
            omega.push(w);
            density.push(s);
        }
        Spectrum::tabulated(omega, density, &file)
    }

    /// Spectral density S(ω) [m²·s/rad] at angular frequency ω [rad/s]; 0 for ω ≤ 0.
    pub fn density(&self, omega: f64) -> f64 {
        match self {
            Spectrum::Jonswap { hs, tp, gamma } => jonswap_density(*hs, *tp, *gamma, omega),
            Spectrum::Tabulated { omega: w, density: s } => interpolate(w, s, omega),
        }
    }

    /// The zeroth moment \[m²\] that [`Spectrum::discretise`] reproduces exactly: Hs²/16 for JONSWAP,
    /// the exact integral of the piecewise-linear table for a tabulated spectrum.
    pub fn target_m0(&self) -> f64 {
        match self {
            Spectrum::Jonswap { hs, .. } => hs * hs / 16.0,
            Spectrum::Tabulated { omega, density } => {
                omega.windows(2).zip(density.windows(2)).map(|(w, s)| 0.5 * (w[1] - w[0]) * (s[0] + s[1])).sum()
            }
        }
    }

    /// Significant wave height Hs = 4√m0 \[m\] (the input Hs for JONSWAP).
    pub fn hs(&self) -> f64 {
        4.0 * self.target_m0().sqrt()
    }

    /// Peak period Tp \[s\]: the input Tp for JONSWAP, 2π/ω at the largest tabulated density otherwise.
    pub fn tp(&self) -> f64 {
        match self {
            Spectrum::Jonswap { tp, .. } => *tp,
            Spectrum::Tabulated { omega, density } => {
                let i = density.iter().enumerate().fold(0, |best, (i, s)| if *s > density[best] { i } else { best });
                2.0 * std::f64::consts::PI / omega[i]
            }
        }
    }

    /// Ratio Σ w_i S(ω_i) / target m0 of the raw (unscaled) density on the grid, with the trapezoid
    /// weights of [`quadrature_weights`]. Values well below 1 mean the grid misses wave energy.
    pub fn captured_fraction(&self, omegas: &[f64]) -> Result<f64> {
        let weights = quadrature_weights(omegas)?;
        let raw: f64 = weights.iter().zip(omegas).map(|(w, o)| w * self.density(*o)).sum();
        Ok(raw / self.target_m0())
    }

    /// Discretised density S_i [m²·s/rad] on the response frequency grid `omegas` (strictly
    /// ascending). Rule: S_i = c · S(ω_i) with c = m0_target / Σ w_i S(ω_i), w_i the trapezoid
    /// weights of [`quadrature_weights`], so Σ w_i S_i = Hs²/16 exactly (to rounding). c is
    /// 1/[`Spectrum::captured_fraction`]. Errors if the grid is invalid or carries no energy.
    pub fn discretise(&self, omegas: &[f64]) -> Result<Vec<f64>> {
        let fraction = self.captured_fraction(omegas)?;
        if !(fraction.is_finite() && fraction > 0.0) {
            return Err(Error::Numerical(format!(
                "spectrum has no energy on the frequency grid {}..{} rad/s",
                omegas[0],
                omegas[omegas.len() - 1]
            )));
        }
        Ok(omegas.iter().map(|o| self.density(*o) / fraction).collect())
    }
}

/// JONSWAP density evaluated in the log domain (no overflow/NaN at very small ω).
fn jonswap_density(hs: f64, tp: f64, gamma: f64, omega: f64) -> f64 {
    if omega.is_nan() || omega <= 0.0 {
        return 0.0;
    }
    let wp = 2.0 * std::f64::consts::PI / tp;
    let sigma = if omega <= wp { 0.07 } else { 0.09 };
    let a_gamma = 1.0 - 0.287 * gamma.ln();
    let r = (-(omega - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp();
    let ln_s = (a_gamma * 5.0 / 16.0 * hs * hs * wp.powi(4)).ln() - 5.0 * omega.ln() - 1.25 * (wp / omega).powi(4)
        + r * gamma.ln();
    ln_s.exp()
}

/// Linear interpolation in an ascending table, zero outside it.
fn interpolate(x: &[f64], y: &[f64], at: f64) -> f64 {
    let last = x.len() - 1;
    if !(at >= x[0] && at <= x[last]) {
        return 0.0;
    }
    let j = x.partition_point(|v| *v <= at).clamp(1, last);
    let t = (at - x[j - 1]) / (x[j] - x[j - 1]);
    y[j - 1] + t * (y[j] - y[j - 1])
}

fn csv_error(path: &Path, e: csv::Error) -> Error {
    let line = e.position().map_or(0, |p| p.line() as usize);
    let message = e.to_string();
    match e.into_kind() {
        csv::ErrorKind::Io(io) => Error::io(path, io),
        _ => Error::Parse { file: path.display().to_string(), line, message },
    }
}
