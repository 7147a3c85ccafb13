//! The single pontoon's far-field data ([`FarField`]): per frequency the cylindrical-wave
//! coefficients of its radiated waves, its diffraction transfer matrix and its partial-wave
//! forces, read from the JSON file written offline by
//! `inputs/hydro/interaction/make_interaction_data.py` (conventions there and in the module
//! documentation of [`super`]), and interpolated linearly in ω.
//!
//! Units inside: SI as in the file (N, kg, m, s), time factor e^{−iωt}. Everything is in the
//! pontoon's own axes with the polar angle from its x axis.

use crate::C64;
use crate::error::{Error, Result};
use nalgebra::{DMatrix, Matrix6};
use serde::Deserialize;
use std::path::Path;

#[derive(Deserialize)]
struct RawFile {
    rho: f64,
    g: f64,
    frequencies: Vec<RawFrequency>,
}

#[derive(Deserialize)]
struct RawFrequency {
    omega: f64,
    #[serde(rename = "M")]
    m: usize,
    #[serde(rename = "A")]
    a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    b: Vec<Vec<f64>>,
    #[serde(rename = "R")]
    r: Vec<[f64; 2]>,
    #[serde(rename = "DTM")]
    dtm: Vec<[f64; 2]>,
    #[serde(rename = "F")]
    f: Vec<[f64; 2]>,
}

/// Far-field data at one frequency, truncated at |n| ≤ `order` (index n + order).
#[derive(Debug, Clone)]
pub struct FarFieldFrame {
    /// Angular frequency ω \[rad/s\] of this frame.
    pub omega: f64,
    /// Truncation order N of the partial-wave expansion (modes n = −N..=N).
    pub order: usize,
    /// R[(d, n)]: outgoing coefficient b_n radiated by unit displacement in local mode d.
    pub radiated: DMatrix<C64>,
    /// DTM[(n, m)]: outgoing b_n due to the incoming partial wave a_m (fixed body).
    pub dtm: DMatrix<C64>,
    /// F[(d, m)]: force in local mode d due to the incoming partial wave with a_m = 1 [N, N·m].
    pub force: DMatrix<C64>,
    /// The isolated body's added mass [kg...] and damping [N·s/m...] on the same mesh.
    pub added_mass: Matrix6<f64>,
    /// Isolated-body radiation damping, 6×6 in local modes (see `added_mass` for units).
    pub damping: Matrix6<f64>,
}

impl FarFieldFrame {
    /// 2·order + 1.
    pub fn n_terms(&self) -> usize {
        2 * self.order + 1
    }

    /// The same data truncated to a lower order.
    pub fn truncated(&self, order: usize) -> FarFieldFrame {
        if order >= self.order {
            return self.clone();
        }
        let (n, s) = (2 * order + 1, self.order - order);
        FarFieldFrame {
            order,
            radiated: self.radiated.view((0, s), (6, n)).into_owned(),
            dtm: self.dtm.view((s, s), (n, n)).into_owned(),
            force: self.force.view((0, s), (6, n)).into_owned(),
            ..self.clone()
        }
    }

    /// The same data padded with zeros to a higher order.
    fn padded(&self, order: usize) -> FarFieldFrame {
        let (n, s) = (2 * order + 1, order - self.order);
        let old = self.n_terms();
        let mut r = DMatrix::zeros(6, n);
        r.view_mut((0, s), (6, old)).copy_from(&self.radiated);
        let mut f = DMatrix::zeros(6, n);
        f.view_mut((0, s), (6, old)).copy_from(&self.force);
        let mut d = DMatrix::zeros(n, n);
        d.view_mut((s, s), (old, old)).copy_from(&self.dtm);
        FarFieldFrame { order, radiated: r, dtm: d, force: f, ..self.clone() }
    }
}

/// The far field of one pontoon over its frequency grid.
#[derive(Debug, Clone)]
pub struct FarField {
    source: String,
    /// Water density ρ used by the far-field solver \[kg/m³\].
    pub rho: f64,
    /// Gravitational acceleration g used by the far-field solver \[m/s²\].
    pub g: f64,
    frames: Vec<FarFieldFrame>,
}

fn complex(file: &str, field: &str, v: &[[f64; 2]], len: usize) -> Result<Vec<C64>> {
    if v.len() != len {
        return Err(Error::input(file, field, format!("expected {len} complex values, found {}", v.len())));
    }
    v.iter()
        .map(|&[re, im]| {
            if re.is_finite() && im.is_finite() {
                Ok(C64::new(re, im))
            } else {
                Err(Error::input(file, field, "non-finite value"))
            }
        })
        .collect()
}

fn matrix6(file: &str, field: &str, v: &[Vec<f64>]) -> Result<Matrix6<f64>> {
    if v.len() != 6 || v.iter().any(|r| r.len() != 6 || r.iter().any(|x| !x.is_finite())) {
        return Err(Error::input(file, field, "expected a finite 6 × 6 matrix"));
    }
    Ok(Matrix6::from_fn(|i, j| v[i][j]))
}

impl FarField {
    /// Reads a far-field file (see the module documentation).
    pub fn read(path: &Path) -> Result<FarField> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let raw: RawFile = serde_json::from_str(&text).map_err(|e| Error::Parse {
            file: file.clone(),
            line: e.line(),
            message: e.to_string(),
        })?;
        if !(raw.rho > 0.0 && raw.g > 0.0) {
            return Err(Error::input(&file, "rho/g", "must be positive"));
        }
        let mut frames = Vec::with_capacity(raw.frequencies.len());
        for (i, f) in raw.frequencies.iter().enumerate() {
            let field = |n: &str| format!("frequencies.{i}.{n}");
            if !(f.omega.is_finite() && f.omega > 0.0)
                || frames.last().is_some_and(|p: &FarFieldFrame| p.omega >= f.omega)
            {
                return Err(Error::input(&file, field("omega"), "frequencies must be positive and increasing"));
            }
            let n = 2 * f.m + 1;
            let r = complex(&file, &field("R"), &f.r, 6 * n)?;
            let d = complex(&file, &field("DTM"), &f.dtm, n * n)?;
            let fo = complex(&file, &field("F"), &f.f, 6 * n)?;
            frames.push(FarFieldFrame {
                omega: f.omega,
                order: f.m,
                radiated: DMatrix::from_row_slice(6, n, &r),
                dtm: DMatrix::from_row_slice(n, n, &d),
                force: DMatrix::from_row_slice(6, n, &fo),
                added_mass: matrix6(&file, &field("A"), &f.a)?,
                damping: matrix6(&file, &field("B"), &f.b)?,
            });
        }
        if frames.len() < 2 {
            return Err(Error::input(&file, "frequencies", "needs at least two frequencies"));
        }
        Ok(FarField { source: file, rho: raw.rho, g: raw.g, frames })
    }

    /// The file the far field was read from (for error messages and reports).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Frequencies of the data [rad/s].
    pub fn omegas(&self) -> Vec<f64> {
        self.frames.iter().map(|f| f.omega).collect()
    }

    /// (first, last) frequency [rad/s].
    pub fn omega_range(&self) -> (f64, f64) {
        (self.frames[0].omega, self.frames[self.frames.len() - 1].omega)
    }

    /// The data at ω, linear in ω between the two neighbouring frequencies (the lower order
    /// padded with zeros); `None` outside the grid.
    pub fn at(&self, omega: f64) -> Option<FarFieldFrame> {
        let (lo, hi) = self.omega_range();
        if !(omega >= lo && omega <= hi) {
            return None;
        }
        let i = self.frames.partition_point(|f| f.omega <= omega).clamp(1, self.frames.len() - 1);
        let (f0, f1) = (&self.frames[i - 1], &self.frames[i]);
        let t = (omega - f0.omega) / (f1.omega - f0.omega);
        let order = f0.order.max(f1.order);
        let (p0, p1) = (f0.padded(order), f1.padded(order));
        let use_order = super::truncation(omega * omega / self.g, order);
        let (p0, p1) = (p0.truncated(use_order), p1.truncated(use_order));
        let order = use_order;
        let mix = |a: &DMatrix<C64>, b: &DMatrix<C64>| a * C64::from(1.0 - t) + b * C64::from(t);
        Some(FarFieldFrame {
            omega,
            order,
            radiated: mix(&p0.radiated, &p1.radiated),
            dtm: mix(&p0.dtm, &p1.dtm),
            force: mix(&p0.force, &p1.force),
            added_mass: p0.added_mass * (1.0 - t) + p1.added_mass * t,
            damping: p0.damping * (1.0 - t) + p1.damping * t,
        })
    }
}
