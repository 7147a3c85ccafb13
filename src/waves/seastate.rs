//! Sea states of the irregular-wave tests, read from a TOML file such as `inputs/seastates.toml`:
//!
//! ```toml
//! [case.532]
//! hs = 1.32             # significant wave height \[m\]
//! tp = 6.89             # peak period \[s\]
//! gamma = 2.80          # JONSWAP peak enhancement [-]
//! direction_deg = -90.0 # main propagation direction, towards, CCW from +X \[deg\]
//! duration_s = 10800.0  # duration for expected maxima \[s\] (default 10800)
//! # optional: spectrum_csv = "measured.csv" (instead of hs/tp/gamma; relative to this file)
//! # optional: [case.532.current]   speed_m_s, direction_deg (flowing towards)
//! # optional: [case.532.spreading] s, n_directions (default 101)
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::waves::current::Current;
use crate::waves::spectrum::Spectrum;
use crate::waves::spreading::{DirectionWeight, Spreading};

/// Default number of directions of a short-crested sea (paper §4.5: 101).
pub const DEFAULT_N_DIRECTIONS: usize = 101;
/// Default duration for expected maxima \[s\] (3 h, the paper's simulation length, §4.4).
pub const DEFAULT_DURATION_S: f64 = 10800.0;
/// Largest significant wave height accepted \[m\]: far above any sea (the largest measured Hs
/// are near 20 m); a larger number is a typo, and its square would overflow the spectrum.
pub const MAX_HS: f64 = 100.0;
/// Smallest share of the spectrum's energy that must lie on the analysis frequency grid. The
/// discretised spectrum is rescaled to the exact Hs (see [`Spectrum::discretise`]), which is a
/// small correction when the grid misses a tail; below this share it would turn a sea the grid
/// cannot see (a Tp typed as 0.69 s for 6.9 s) into a different sea, so the analysis is refused.
pub const MIN_CAPTURED_FRACTION: f64 = 0.5;

/// Short-crestedness of a sea state: paper Eq. 4 exponent and number of discrete directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpreadingSpec {
    /// Spreading exponent s > 0 [-].
    pub s: f64,
    /// Number of equally spaced directions over the half circle (≥ 1; 1 = long-crested).
    pub n_directions: usize,
}

/// One irregular-wave test.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaState {
    /// Test number, e.g. "532".
    pub id: String,
    /// The sea-state file it was read from (for messages).
    pub source: String,
    /// Wave spectrum in earth-fixed frequency: JONSWAP from hs/tp/gamma or tabulated from CSV.
    pub spectrum: Spectrum,
    /// The CSV the spectrum was read from, if any.
    pub spectrum_csv: Option<PathBuf>,
    /// Main propagation direction θ0 \[deg\], towards, counter-clockwise from global +X.
    pub direction_deg: f64,
    /// Duration \[s\] used for expected maxima.
    pub duration_s: f64,
    /// Uniform current, if any.
    pub current: Option<Current>,
    /// Directional spreading; `None` = long-crested.
    pub spreading: Option<SpreadingSpec>,
}

impl SeaState {
    /// Significant wave height \[m\] (4√m0 of the spectrum).
    pub fn hs(&self) -> f64 {
        self.spectrum.hs()
    }

    /// The spreading model (long-crested when no spreading is given).
    pub fn spreading_model(&self) -> Spreading {
        match self.spreading {
            Some(spec) => Spreading::CosPower { s: spec.s },
            None => Spreading::LongCrested,
        }
    }

    /// Discrete directions \[rad\] and weights (summing to 1) about θ0 + `offset_deg` \[deg\]; see
    /// [`Spreading::discretise`]. The offset serves `--dir-offset` and direction sweeps.
    pub fn directions(&self, offset_deg: f64) -> Vec<DirectionWeight> {
        let n = self.spreading.map_or(1, |s| s.n_directions);
        self.spreading_model().discretise((self.direction_deg + offset_deg).to_radians(), n)
    }

    /// The wave spectrum discretised on the analysis grid `omegas` \[rad/s\] (strictly ascending),
    /// rescaled to the exact Hs ([`Spectrum::discretise`]). Refused, as an input error naming
    /// this sea state's file and field, when less than [`MIN_CAPTURED_FRACTION`] of the
    /// spectrum's energy lies on the grid.
    pub fn discretise(&self, omegas: &[f64]) -> Result<Vec<f64>> {
        let fraction = self.spectrum.captured_fraction(omegas)?;
        if !(fraction >= MIN_CAPTURED_FRACTION) {
            let field = if self.spectrum_csv.is_some() { "spectrum_csv" } else { "tp" };
            let (lo, hi) = (omegas[0], omegas[omegas.len() - 1]);
            return Err(Error::input(
                &self.source,
                format!("case.{}.{field}", self.id),
                format!(
                    "only {:.3} % of the spectrum's energy (peak period {} s) lies on the analysis grid \
                     {lo}..{hi} rad/s (analysis.omega_range of the model); at least {:.0} % must: check \
                     the peak period, or widen the grid",
                    100.0 * fraction.max(0.0),
                    self.spectrum.tp(),
                    100.0 * MIN_CAPTURED_FRACTION
                ),
            ));
        }
        self.spectrum.discretise(omegas)
    }
}

/// All sea states of one file, ordered by id (string order).
#[derive(Debug, Clone, PartialEq)]
pub struct SeaStates {
    source: PathBuf,
    cases: Vec<SeaState>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    case: BTreeMap<String, RawCase>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    hs: Option<f64>,
    tp: Option<f64>,
    gamma: Option<f64>,
    spectrum_csv: Option<PathBuf>,
    direction_deg: f64,
    duration_s: Option<f64>,
    current: Option<Current>,
    spreading: Option<RawSpreading>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpreading {
    s: f64,
    n_directions: Option<usize>,
}

impl SeaStates {
    /// Reads and validates a sea-state TOML file. Errors name the file and the field
    /// (e.g. `case.533.hs`) or the line (syntax, unknown or missing keys).
    pub fn load(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let text = crate::model::limits::read_text(path)?;
        Self::parse(&text, path)
    }

    /// Parses sea states from TOML `text`; `path` is used in messages and as the base directory of
    /// relative `spectrum_csv` paths.
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        let file = path.display().to_string();
        let raw: RawFile = toml::from_str(text).map_err(|e| {
            let line = e.span().map_or(0, |s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            Error::Parse { file: file.clone(), line, message: e.message().to_string() }
        })?;
        if raw.case.is_empty() {
            return Err(Error::input(&file, "case", "no sea states defined"));
        }
        let base = path.parent().unwrap_or(Path::new(""));
        let cases =
            raw.case.into_iter().map(|(id, case)| validate(&file, base, id, case)).collect::<Result<Vec<_>>>()?;
        Ok(SeaStates { source: path.to_path_buf(), cases })
    }

    /// The sea state with this id, if defined.
    pub fn get(&self, id: &str) -> Option<&SeaState> {
        self.cases.iter().find(|c| c.id == id)
    }

    /// The sea state with this id, or an [`Error::Input`] listing the defined ids.
    pub fn case(&self, id: &str) -> Result<&SeaState> {
        self.get(id).ok_or_else(|| {
            let known: Vec<&str> = self.cases.iter().map(|c| c.id.as_str()).collect();
            Error::input(
                self.source.display().to_string(),
                format!("case.{id}"),
                format!("not defined; defined: {}", known.join(", ")),
            )
        })
    }

    /// All sea states, ordered by id.
    pub fn iter(&self) -> impl Iterator<Item = &SeaState> {
        self.cases.iter()
    }

    /// The file the sea states were read from.
    pub fn source(&self) -> &Path {
        &self.source
    }
}

fn validate(file: &str, base: &Path, id: String, raw: RawCase) -> Result<SeaState> {
    let field = |name: &str| format!("case.{id}.{name}");
    let check = |name: &str, value: f64, ok: bool, rule: &str| -> Result<f64> {
        if value.is_finite() && ok {
            Ok(value)
        } else {
            Err(Error::input(file, field(name), format!("{} must be finite and {rule}", crate::error::shown(value))))
        }
    };
    if id.trim().is_empty() {
        return Err(Error::input(file, "case", "empty case id"));
    }
    let (spectrum, spectrum_csv) = match (raw.spectrum_csv, raw.hs, raw.tp, raw.gamma) {
        (None, Some(hs), Some(tp), Some(gamma)) => {
            check("hs", hs, hs > 0.0 && hs <= MAX_HS, "in (0, 100] [m]")?;
            check("tp", tp, tp > 0.0, "> 0 [s]")?;
            check("gamma", gamma, (1.0..=crate::waves::spectrum::MAX_GAMMA).contains(&gamma), "in [1, 20]")?;
            (Spectrum::jonswap(hs, tp, gamma)?, None)
        }
        (Some(csv), None, None, None) => {
            let csv_path = base.join(csv);
            (Spectrum::from_csv(&csv_path)?, Some(csv_path))
        }
        (Some(_), ..) => {
            return Err(Error::input(file, field("spectrum_csv"), "give either spectrum_csv or hs/tp/gamma, not both"));
        }
        (None, hs, tp, _) => {
            let missing = if hs.is_none() {
                "hs"
            } else if tp.is_none() {
                "tp"
            } else {
                "gamma"
            };
            return Err(Error::input(
                file,
                field(missing),
                "missing (JONSWAP needs hs, tp and gamma, or give spectrum_csv)",
            ));
        }
    };
    let angle = crate::model::args::is_angle;
    let direction_deg = check("direction_deg", raw.direction_deg, angle(raw.direction_deg), "in [-360, 360] [deg]")?;
    let duration = raw.duration_s.unwrap_or(DEFAULT_DURATION_S);
    let duration_s = check("duration_s", duration, duration > 0.0, "> 0 [s]")?;
    if let Some(c) = raw.current {
        check("current.speed_m_s", c.speed_m_s, c.speed_m_s >= 0.0, ">= 0 [m/s]")?;
        check("current.direction_deg", c.direction_deg, angle(c.direction_deg), "in [-360, 360] [deg]")?;
    }
    let spreading = match raw.spreading {
        None => None,
        Some(sp) => {
            check("spreading.s", sp.s, sp.s > 0.0, "> 0")?;
            let n_directions = sp.n_directions.unwrap_or(DEFAULT_N_DIRECTIONS);
            if n_directions == 0 {
                return Err(Error::input(file, field("spreading.n_directions"), "must be >= 1"));
            }
            crate::model::limits::count(n_directions, crate::model::limits::MAX_DIRECTIONS, "spreading directions")
                .map_err(|m| Error::input(file, field("spreading.n_directions"), m))?;
            Some(SpreadingSpec { s: sp.s, n_directions })
        }
    };
    Ok(SeaState {
        id,
        source: file.to_string(),
        spectrum,
        spectrum_csv,
        direction_deg,
        duration_s,
        current: raw.current,
        spreading,
    })
}
