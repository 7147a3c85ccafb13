//! The hydrodynamic database of one body (6 modes) or of several bodies solved together (6N
//! modes), in body axes, with interpolation in frequency and heading.
//!
//! Interpolation scheme (every term and mode separately; real and imaginary parts separately):
//! local cubic Hermite interpolation, C¹ and exact at the knots.
//! - In frequency: monotone slopes (PCHIP). It never overshoots the data between knots, so a
//!   non-negative damping term stays non-negative and a sharp peak (e.g. a gap resonance of a
//!   multi-body database) is not turned into wiggles; O(h³) on smooth monotone stretches, O(h²)
//!   across a local extremum of the data, which is small on the dense frequency grids used.
//! - In heading: parabolic (Bessel) slopes, exact for quadratics, O(h³) everywhere: Re X and
//!   Im X oscillate in β with extrema between the (typically 15°) knots, where PCHIP's flattening
//!   costs about 1.5 % of the amplitude on a 15° grid (0.1 % with parabolic slopes; test
//!   `hydro_interpolation`); there is no sign to preserve.
//!
//! In frequency the knots are the finite frequencies of the files plus, when
//! available, the ω = 0 limit (A(0) from the zero-frequency row with B(0) = 0; X(0) = C·e_heave
//! from the hydrostatics, see [`HydroDatabase::excitation_zero_frequency`]). In heading the knots
//! are periodic over 2π when the table covers the whole circle; ω is interpolated first, then
//! the heading.
//!
//! Outside the data every query is an [`Error::OutOfRange`] naming the file and the range:
//! there is no extrapolation.

use nalgebra::{DMatrix, DVector};

use super::interp::{CircularAxis, Locate, Stencil, locate, wrap_angle};
use crate::C64;
use crate::error::{Error, Result};

/// Added mass and potential damping at one finite frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationPoint {
    /// Angular frequency ω > 0 [rad/s].
    pub omega: f64,
    /// A(ω), n_modes x n_modes; A[(i, j)] = force in mode i per unit acceleration of mode j
    /// [t, t·m, t·m²].
    pub added_mass: DMatrix<f64>,
    /// B(ω), same layout [kN·s/m, kN·s, kN·m·s].
    pub damping: DMatrix<f64>,
}

/// First-order wave excitation per metre of wave amplitude, tabulated in frequency and heading.
/// Values [kN/m for forces, kN·m/m for moments] are complex amplitudes multiplying e^{iωt}, with
/// the phase relative to the incident wave crest at the body-axes origin.
#[derive(Debug, Clone, PartialEq)]
pub struct ExcitationTable {
    omegas: Vec<f64>,
    headings: CircularAxis,
    n_modes: usize,
    /// Row-major `[iω][iβ][mode]`.
    values: Vec<C64>,
}

/// Error about in-memory data (the file reader relabels it with the file name).
fn bad(field: &str, message: String) -> Error {
    Error::input("hydrodynamic data", field, message)
}

/// Permutation sorting `keys` ascending; errors on non-finite keys or on two keys closer than
/// `tol`.
fn sorted_order(keys: &[f64], tol: f64, field: &str) -> Result<Vec<usize>> {
    if let Some(k) = keys.iter().find(|k| !k.is_finite()) {
        return Err(bad(field, format!("non-finite value {k}")));
    }
    let mut order: Vec<usize> = (0..keys.len()).collect();
    order.sort_by(|&a, &b| keys[a].total_cmp(&keys[b]));
    for w in order.windows(2) {
        if keys[w[1]] - keys[w[0]] <= tol {
            return Err(bad(field, format!("duplicate value {}", keys[w[0]])));
        }
    }
    Ok(order)
}

impl ExcitationTable {
    /// Builds a table from frequencies ω > 0 [rad/s], headings [rad, any value, wrapped into
    /// [0, 2π)] and values laid out `[iω][iβ][mode]` in the order given. Both axes are sorted.
    pub fn new(omegas: Vec<f64>, headings: Vec<f64>, n_modes: usize, values: Vec<C64>) -> Result<Self> {
        let (nw, nb) = (omegas.len(), headings.len());
        if nw == 0 || nb == 0 || n_modes == 0 {
            return Err(bad("excitation", "needs at least one frequency, heading and mode".into()));
        }
        if values.len() != nw * nb * n_modes {
            return Err(bad(
                "excitation",
                format!("{} values for {nw} frequencies x {nb} headings x {n_modes} modes", values.len()),
            ));
        }
        if omegas.iter().any(|&w| !w.is_finite() || w <= 0.0) {
            return Err(bad("excitation.omegas", "frequencies must be finite and > 0".into()));
        }
        if values.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
            return Err(bad("excitation", "non-finite value".into()));
        }
        let wrapped: Vec<f64> = headings.iter().map(|&b| wrap_angle(b)).collect();
        let ow = sorted_order(&omegas, 0.0, "excitation.omegas")?;
        let ob = sorted_order(&wrapped, 1e-9, "excitation.headings")?;
        let mut sorted = Vec::with_capacity(values.len());
        for &iw in &ow {
            for &ib in &ob {
                let start = (iw * nb + ib) * n_modes;
                sorted.extend_from_slice(&values[start..start + n_modes]);
            }
        }
        Ok(ExcitationTable {
            omegas: ow.iter().map(|&i| omegas[i]).collect(),
            headings: CircularAxis::new(ob.iter().map(|&i| wrapped[i]).collect()),
            n_modes,
            values: sorted,
        })
    }

    /// Tabulated frequencies, ascending [rad/s].
    pub fn omegas(&self) -> &[f64] {
        &self.omegas
    }

    /// Tabulated headings, ascending in [0, 2π) \[rad\].
    pub fn headings(&self) -> &[f64] {
        self.headings.knots()
    }

    /// Number of modes per heading and frequency, 6 per body.
    pub fn n_modes(&self) -> usize {
        self.n_modes
    }

    /// True when the headings cover the whole circle (interpolation is periodic); otherwise
    /// headings outside the covered arc are out of range.
    pub fn covers_full_circle(&self) -> bool {
        self.headings.is_periodic()
    }

    /// Covered arc of headings `(from, to)` \[rad\]; `to` may exceed 2π when the arc crosses 0.
    pub fn heading_arc(&self) -> (f64, f64) {
        self.headings.arc()
    }

    /// Excitation vector (all modes) at tabulated frequency `i_omega` and heading `i_heading`.
    /// Panics if an index is out of bounds (indices come from [`Self::omegas`] and
    /// [`Self::headings`]).
    pub fn value(&self, i_omega: usize, i_heading: usize) -> &[C64] {
        let nb = self.headings.knots().len();
        assert!(i_omega < self.omegas.len() && i_heading < nb, "excitation index out of bounds");
        let start = (i_omega * nb + i_heading) * self.n_modes;
        &self.values[start..start + self.n_modes]
    }
}

/// The parts of a database, as read from files or built by a program.
#[derive(Debug, Clone, PartialEq)]
pub struct HydroData {
    /// Finite-frequency radiation coefficients (any order; sorted by the database).
    pub radiation: Vec<RadiationPoint>,
    /// A(ω = 0), if the source has it.
    pub added_mass_zero: Option<DMatrix<f64>>,
    /// A(ω = ∞), if the source has it.
    pub added_mass_inf: Option<DMatrix<f64>>,
    /// Wave excitation X(ω, β) per metre of wave amplitude, body axes, e^{+iωt}.
    pub excitation: ExcitationTable,
    /// Hydrostatic restoring C [kN/m, kN, kN·m per rad], if known.
    pub hydrostatics: Option<DMatrix<f64>>,
}

/// A validated hydrodynamic database with interpolation. See the module doc for the scheme.
#[derive(Debug, Clone, PartialEq)]
pub struct HydroDatabase {
    source: String,
    n_modes: usize,
    data: HydroData,
    /// Radiation frequency knots, with ω = 0 first when A(0) is known.
    radiation_knots: Vec<f64>,
    /// Excitation frequency knots, with ω = 0 first when the hydrostatics are known.
    excitation_knots: Vec<f64>,
    /// X(ω = 0) when the hydrostatics are known.
    excitation_zero: Option<DVector<C64>>,
}

fn check_matrix(m: &DMatrix<f64>, n: usize, field: &str) -> Result<()> {
    if m.nrows() != n || m.ncols() != n {
        return Err(bad(field, format!("is {}x{}, expected {n}x{n}", m.nrows(), m.ncols())));
    }
    if m.iter().any(|v| !v.is_finite()) {
        return Err(bad(field, "contains a non-finite value".into()));
    }
    Ok(())
}

/// The quasi-static excitation of a unit-amplitude wave: every body heaves with the water
/// surface, X(0) = C · Σ_b e_heave(b).
fn zero_frequency_excitation(c: &DMatrix<f64>) -> DVector<C64> {
    let n = c.nrows();
    let heave = DVector::from_fn(n, |i, _| if i % 6 == 2 { 1.0 } else { 0.0 });
    (c * heave).map(|v| C64::new(v, 0.0))
}

impl HydroDatabase {
    /// Validates `data` (consistent sizes, finite values, distinct positive frequencies) and
    /// builds the database. `source` names it in error messages; for a database read from WAMIT
    /// files it is the file stem, and messages name `source.1` / `source.3`.
    pub fn new(source: impl Into<String>, mut data: HydroData) -> Result<Self> {
        let source = source.into();
        let n = data.excitation.n_modes();
        if data.radiation.is_empty() {
            return Err(bad("radiation", "no finite frequency".into()));
        }
        for p in &data.radiation {
            if !(p.omega.is_finite() && p.omega > 0.0) {
                return Err(bad("radiation.omega", format!("{} is not a finite frequency > 0", p.omega)));
            }
            check_matrix(&p.added_mass, n, "radiation.added_mass")?;
            check_matrix(&p.damping, n, "radiation.damping")?;
        }
        data.radiation.sort_by(|a, b| a.omega.total_cmp(&b.omega));
        if let Some(w) = data.radiation.windows(2).find(|w| w[0].omega == w[1].omega) {
            return Err(bad("radiation.omega", format!("duplicate frequency {}", w[0].omega)));
        }
        for (m, field) in [
            (&data.added_mass_zero, "added_mass_zero"),
            (&data.added_mass_inf, "added_mass_inf"),
            (&data.hydrostatics, "hydrostatics"),
        ] {
            if let Some(m) = m {
                check_matrix(m, n, field)?;
            }
        }
        let zero = data.added_mass_zero.is_some();
        let radiation_knots = zero.then_some(0.0).into_iter().chain(data.radiation.iter().map(|p| p.omega)).collect();
        let excitation_zero = data.hydrostatics.as_ref().map(zero_frequency_excitation);
        let excitation_knots = excitation_zero
            .is_some()
            .then_some(0.0)
            .into_iter()
            .chain(data.excitation.omegas().iter().copied())
            .collect();
        Ok(HydroDatabase { source, n_modes: n, data, radiation_knots, excitation_knots, excitation_zero })
    }

    /// Name of the source (file stem for WAMIT files).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Number of modes (6 per body).
    pub fn n_modes(&self) -> usize {
        self.n_modes
    }

    /// All stored data.
    pub fn data(&self) -> &HydroData {
        &self.data
    }

    /// Finite-frequency radiation points, ascending in ω.
    pub fn radiation_points(&self) -> &[RadiationPoint] {
        &self.data.radiation
    }

    /// A(ω = 0), if known.
    pub fn a_zero(&self) -> Option<&DMatrix<f64>> {
        self.data.added_mass_zero.as_ref()
    }

    /// A(ω = ∞), if known.
    pub fn a_inf(&self) -> Option<&DMatrix<f64>> {
        self.data.added_mass_inf.as_ref()
    }

    /// Hydrostatic restoring matrix, if known.
    pub fn hydrostatics(&self) -> Option<&DMatrix<f64>> {
        self.data.hydrostatics.as_ref()
    }

    /// The tabulated wave excitation, as sorted and validated on construction.
    pub fn excitation_table(&self) -> &ExcitationTable {
        &self.data.excitation
    }

    /// X(ω → 0) = C·e_heave (per body), real, heading-independent, when the hydrostatics are
    /// known: a very long wave only lifts the body with the water surface.
    pub fn excitation_zero_frequency(&self) -> Option<&DVector<C64>> {
        self.excitation_zero.as_ref()
    }

    fn radiation_file(&self) -> String {
        format!("{}.1", self.source)
    }

    fn excitation_file(&self) -> String {
        format!("{}.3", self.source)
    }

    /// Frequencies [rad/s] where A and B can be evaluated (from 0 when A(0) is known).
    pub fn radiation_omega_range(&self) -> (f64, f64) {
        knot_range(&self.radiation_knots)
    }

    /// Frequencies [rad/s] where X can be evaluated (from 0 when the hydrostatics are known).
    pub fn excitation_omega_range(&self) -> (f64, f64) {
        knot_range(&self.excitation_knots)
    }

    /// Frequencies [rad/s] where A, B and X can all be evaluated.
    pub fn omega_range(&self) -> (f64, f64) {
        let (a, b) = self.radiation_omega_range();
        let (c, d) = self.excitation_omega_range();
        (a.max(c), b.min(d))
    }

    /// A(ω) and B(ω). ω = +∞ gives A∞ and B = 0 when A∞ is known.
    pub fn radiation(&self, omega: f64) -> Result<RadiationPoint> {
        let n = self.n_modes;
        if omega == f64::INFINITY
            && let Some(a) = self.a_inf()
        {
            return Ok(RadiationPoint { omega, added_mass: a.clone(), damping: DMatrix::zeros(n, n) });
        }
        let hint = "; the file has no zero-frequency (PER < 0) row";
        let s = stencil(&self.radiation_knots, omega, &self.radiation_file(), "added mass and damping", hint)?;
        let zero = self.data.added_mass_zero.as_ref();
        // Knot k: (A, Some(B)) at a finite frequency, (A(0), None) for the zero-frequency knot.
        let knot = |k: usize| match zero {
            Some(a0) if k == 0 => (a0, None),
            _ => {
                let p = &self.data.radiation[k - usize::from(zero.is_some())];
                (&p.added_mass, Some(&p.damping))
            }
        };
        let knots = s.idx.map(knot);
        let added_mass = DMatrix::from_fn(n, n, |r, c| s.eval(knots.map(|(a, _)| a[(r, c)])));
        let damping = DMatrix::from_fn(n, n, |r, c| s.eval(knots.map(|(_, b)| b.map_or(0.0, |b| b[(r, c)]))));
        Ok(RadiationPoint { omega, added_mass, damping })
    }

    /// Added mass A(ω) [t, t·m, t·m²].
    pub fn added_mass(&self, omega: f64) -> Result<DMatrix<f64>> {
        Ok(self.radiation(omega)?.added_mass)
    }

    /// Potential damping B(ω) [kN·s/m, kN·s, kN·m·s].
    pub fn damping(&self, omega: f64) -> Result<DMatrix<f64>> {
        Ok(self.radiation(omega)?.damping)
    }

    /// Excitation X(ω, β) per metre of wave amplitude [kN/m, kN·m/m] for the wave heading `beta`
    /// \[rad\] relative to the body x axis ("towards", counter-clockwise), in body axes, phase
    /// relative to the wave crest at the body-axes origin.
    pub fn excitation(&self, omega: f64, beta: f64) -> Result<DVector<C64>> {
        self.excitation_at(omega)?.heading(beta)
    }

    /// The excitation at ω on every heading knot of the table (PCHIP in ω, as [`Self::excitation`]),
    /// for fast evaluation at many headings: `excitation_at(ω)?.heading(β)` equals
    /// `excitation(ω, β)`.
    pub fn excitation_at(&self, omega: f64) -> Result<ExcitationAtOmega<'_>> {
        let table = &self.data.excitation;
        let file = self.excitation_file();
        let hint = "; the zero-frequency limit needs the hydrostatics (.hst)";
        let sw = stencil(&self.excitation_knots, omega, &file, "excitation", hint)?;
        let off = usize::from(self.excitation_zero.is_some());
        let value = |kw: usize, ib: usize, m: usize| match &self.excitation_zero {
            Some(x0) if kw == 0 => x0[m],
            _ => table.value(kw - off, ib)[m],
        };
        let nb = table.headings.knots().len();
        let mut knots = Vec::with_capacity(nb * self.n_modes);
        for ib in 0..nb {
            for m in 0..self.n_modes {
                let v = sw.idx.map(|kw| value(kw, ib, m));
                knots.push(C64::new(sw.eval(v.map(|z| z.re)), sw.eval(v.map(|z| z.im))));
            }
        }
        Ok(ExcitationAtOmega { db: self, knots })
    }
}

fn knot_range(knots: &[f64]) -> (f64, f64) {
    (knots.first().copied().unwrap_or(f64::NAN), knots.last().copied().unwrap_or(f64::NAN))
}

/// Frequency stencil or an out-of-range error naming `file` and the available range.
fn stencil(knots: &[f64], omega: f64, file: &str, what: &str, below_hint: &str) -> Result<Stencil> {
    let (lo, hi) = knot_range(knots);
    let out = |side: &str| Error::OutOfRange {
        file: file.to_string(),
        message: format!(
            "{what}: frequency {omega:.6} rad/s is {side} the data (available {lo:.6} to {hi:.6} rad/s){}",
            if side == "below" && lo > 0.0 { below_hint } else { "" }
        ),
    };
    if omega.is_nan() {
        return Err(out("not a number, outside"));
    }
    match locate(knots, omega) {
        Locate::Inside(s) => Ok(s),
        Locate::Below => Err(out("below")),
        Locate::Above => Err(out("above")),
    }
}

/// Excitation of a database at one frequency on its heading knots ([`HydroDatabase::excitation_at`]).
#[derive(Debug, Clone)]
pub struct ExcitationAtOmega<'a> {
    db: &'a HydroDatabase,
    /// `[iβ][mode]`.
    knots: Vec<C64>,
}

/// The heading interpolation as weights on four heading knots: X(β) = Σ_k w_k X(β_{idx_k}).
/// Independent of the frequency, so it is computed once per heading and reused at every ω.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadingWeights {
    /// Indices of the four heading knots, in the order of [`ExcitationTable::headings`].
    pub idx: [usize; 4],
    /// Weight of each knot; the weights sum to 1.
    pub w: [f64; 4],
}

impl HydroDatabase {
    /// Interpolation weights (periodic cubic with parabolic slopes) for heading β [rad, body
    /// axes]; an out-of-range error when β lies outside the headings of the data.
    pub fn heading_weights(&self, beta: f64) -> Result<HeadingWeights> {
        let table = &self.data.excitation;
        let outside = || {
            let (from, to) = table.heading_arc();
            Error::OutOfRange {
                file: self.excitation_file(),
                message: format!(
                    "excitation: heading {:.4}° is outside the headings of the data ({:.4}° to {:.4}° counter-clockwise)",
                    beta.to_degrees(),
                    from.to_degrees(),
                    to.to_degrees()
                ),
            }
        };
        let sb = table.headings.locate(beta).ok_or_else(outside)?;
        let w =
            sb.weights().ok_or_else(|| Error::Numerical("heading interpolation is not linear in the data".into()))?;
        Ok(HeadingWeights { idx: sb.idx, w })
    }
}

impl ExcitationAtOmega<'_> {
    /// Periodic cubic interpolation in heading β \[rad\] (body axes).
    pub fn heading(&self, beta: f64) -> Result<DVector<C64>> {
        let hw = self.db.heading_weights(beta)?;
        let mut x = DVector::zeros(self.db.n_modes);
        self.weighted(&hw, 0, x.as_mut_slice());
        Ok(x)
    }

    /// Number of heading knots.
    pub fn n_knots(&self) -> usize {
        self.knots.len() / self.db.n_modes
    }

    /// All modes at heading knot `ib` (the order of [`ExcitationTable::headings`]).
    pub fn knot(&self, ib: usize) -> &[C64] {
        let n = self.db.n_modes;
        &self.knots[ib * n..(ib + 1) * n]
    }

    /// Modes `first..first + out.len()` at the heading described by `hw`, written to `out`.
    #[inline]
    pub fn weighted(&self, hw: &HeadingWeights, first: usize, out: &mut [C64]) {
        let n = self.db.n_modes;
        out.fill(C64::new(0.0, 0.0));
        for (&ib, &w) in hw.idx.iter().zip(&hw.w) {
            let row = &self.knots[ib * n + first..ib * n + first + out.len()];
            for (o, v) in out.iter_mut().zip(row) {
                *o += v * w;
            }
        }
    }
}
