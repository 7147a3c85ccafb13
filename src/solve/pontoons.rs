//! The pontoons' hydrodynamics attached to the bridge: added mass, radiation damping and wave
//! excitation of every pontoon, transformed from the hydrodynamic database (pontoon axes about
//! the waterline centre, or global axes for the coupled multi-body database) to the girder node
//! DOFs through each pontoon's rigid link.

use crate::error::{Error, Result};
use crate::hydro::transform::body_rotation;
use crate::fem::Bridge;
use crate::hydro::{HydroDatabase, WamitConvention};
use crate::C64;
use nalgebra::{DMatrix, DVector, Matrix6, Vector6};
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

/// One pontoon's link to its database.
#[derive(Debug, Clone)]
struct Attached {
    db: Arc<HydroDatabase>,
    /// G: node DOFs → pontoon-axes DOFs at the waterline centre.
    link: Matrix6<f64>,
    /// G in global axes at the waterline centre (for the coupled database).
    link_global: Matrix6<f64>,
    heading: f64,
    x: f64,
    y: f64,
}

/// Hydrodynamic model of all pontoons, in girder-node DOFs (6 per pontoon, pontoon order).
#[derive(Debug, Clone)]
pub struct PontoonHydro {
    pontoons: Vec<Attached>,
    coupled: Option<Arc<HydroDatabase>>,
    /// Node of each pontoon.
    pub nodes: Vec<usize>,
    /// √ of the per-DOF added-mass scale, applied symmetrically in pontoon axes.
    scale_sqrt: [f64; 6],
}

/// Radiation matrices (6P × 6P, node DOFs).
#[derive(Debug, Clone)]
pub struct Radiation {
    pub added_mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
}

fn convention(bridge: &Bridge) -> WamitConvention {
    let m = bridge.model();
    if m.hydrodynamics.dimensional {
        WamitConvention::dimensional()
    } else {
        WamitConvention::nondimensional(m.environment.rho, m.environment.g, m.hydrodynamics.ulen)
    }
}

fn read(stem: &Path, conv: &WamitConvention) -> Result<HydroDatabase> {
    HydroDatabase::read_wamit(stem, conv)
}

impl PontoonHydro {
    /// Loads every pontoon's database (each distinct file once) and, if interaction is on, the
    /// coupled database.
    pub fn load(bridge: &Bridge) -> Result<PontoonHydro> {
        let conv = convention(bridge);
        let mut cache: HashMap<std::path::PathBuf, Arc<HydroDatabase>> = HashMap::new();
        let mut pontoons = Vec::new();
        for p in &bridge.pontoons {
            let db = match cache.get(&p.hydro) {
                Some(db) => db.clone(),
                None => {
                    let db = Arc::new(read(&p.hydro, &conv)?);
                    if db.n_modes() != 6 {
                        return Err(Error::input(p.hydro.display().to_string(), "modes", format!("a single-pontoon database needs 6 modes, found {}", db.n_modes())));
                    }
                    cache.insert(p.hydro.clone(), db.clone());
                    db
                }
            };
            let link_global = body_rotation(p.heading) * p.link;
            pontoons.push(Attached { db, link: p.link, link_global, heading: p.heading, x: p.reference.x, y: p.reference.y });
        }
        let h = &bridge.model().hydrodynamics;
        let coupled = match (&h.interaction, &h.coupled) {
            (true, Some(stem)) => {
                let db = read(&bridge.file.resolve(stem), &conv)?;
                if db.n_modes() != 6 * pontoons.len() {
                    return Err(Error::input(stem.clone(), "modes", format!("the coupled database has {} modes, the model has {} pontoons", db.n_modes(), pontoons.len())));
                }
                Some(Arc::new(db))
            }
            _ => None,
        };
        let s = h.added_mass_scale;
        Ok(PontoonHydro {
            pontoons,
            coupled,
            nodes: bridge.pontoons.iter().map(|p| p.node).collect(),
            scale_sqrt: s.map(f64::sqrt),
        })
    }

    pub fn n_pontoons(&self) -> usize {
        self.pontoons.len()
    }

    pub fn is_coupled(&self) -> bool {
        self.coupled.is_some()
    }

    /// Frequency range covered by all databases [rad/s].
    pub fn omega_range(&self) -> (f64, f64) {
        let mut r = (0.0f64, f64::INFINITY);
        let dbs = self.pontoons.iter().map(|p| &p.db).chain(self.coupled.iter());
        for db in dbs {
            let (lo, hi) = db.omega_range();
            r = (r.0.max(lo), r.1.min(hi));
        }
        r
    }

    fn scaled(&self, a: &DMatrix<f64>, i: usize, j: usize) -> Matrix6<f64> {
        Matrix6::from_fn(|r, c| a[(6 * i + r, 6 * j + c)] * self.scale_sqrt[r] * self.scale_sqrt[c])
    }

    /// Added mass and radiation damping at ω, 6P × 6P in node DOFs. With the coupled database
    /// the inter-pontoon blocks are filled; otherwise the matrix is block diagonal.
    pub fn radiation(&self, omega: f64) -> Result<Radiation> {
        let n = 6 * self.pontoons.len();
        let mut a = DMatrix::zeros(n, n);
        let mut b = DMatrix::zeros(n, n);
        match &self.coupled {
            Some(db) => {
                let (ac, bc) = (symmetric(db.added_mass(omega)?), symmetric(db.damping(omega)?));
                for (i, pi) in self.pontoons.iter().enumerate() {
                    for (j, pj) in self.pontoons.iter().enumerate() {
                        let gi = pi.link_global.transpose();
                        a.view_mut((6 * i, 6 * j), (6, 6)).copy_from(&(gi * self.scaled(&ac, i, j) * pj.link_global));
                        let bij = Matrix6::from_fn(|r, c| bc[(6 * i + r, 6 * j + c)]);
                        b.view_mut((6 * i, 6 * j), (6, 6)).copy_from(&(gi * bij * pj.link_global));
                    }
                }
            }
            None => {
                for (i, p) in self.pontoons.iter().enumerate() {
                    let (al, bl) = (symmetric(p.db.added_mass(omega)?), symmetric(p.db.damping(omega)?));
                    let bl = Matrix6::from_fn(|r, c| bl[(r, c)]);
                    a.view_mut((6 * i, 6 * i), (6, 6)).copy_from(&(p.link.transpose() * self.scaled(&al, 0, 0) * p.link));
                    b.view_mut((6 * i, 6 * i), (6, 6)).copy_from(&(p.link.transpose() * bl * p.link));
                }
            }
        }
        Ok(Radiation { added_mass: a, damping: b })
    }

    /// Infinite-frequency added mass (6P × 6P node DOFs), if every database has it.
    pub fn added_mass_inf(&self) -> Option<DMatrix<f64>> {
        let n = 6 * self.pontoons.len();
        let mut a = DMatrix::zeros(n, n);
        match &self.coupled {
            Some(db) => {
                let ac = &symmetric(db.a_inf()?.clone());
                for (i, pi) in self.pontoons.iter().enumerate() {
                    for (j, pj) in self.pontoons.iter().enumerate() {
                        a.view_mut((6 * i, 6 * j), (6, 6)).copy_from(&(pi.link_global.transpose() * self.scaled(ac, i, j) * pj.link_global));
                    }
                }
            }
            None => {
                for (i, p) in self.pontoons.iter().enumerate() {
                    let al = &symmetric(p.db.a_inf()?.clone());
                    a.view_mut((6 * i, 6 * i), (6, 6)).copy_from(&(p.link.transpose() * self.scaled(al, 0, 0) * p.link));
                }
            }
        }
        Some(a)
    }

    /// Wave excitation (6P node DOFs) per metre of wave amplitude for wave direction θ [rad]
    /// with wave number k [rad/m], phase relative to the incident crest at the global origin.
    pub fn excitation(&self, omega: f64, theta: f64, k: f64) -> Result<DVector<C64>> {
        self.excitation_at(omega)?.eval(theta, k)
    }

    /// The excitation tables of every database at ω, for evaluation at many directions.
    pub fn excitation_at(&self, omega: f64) -> Result<PontoonExcitation<'_>> {
        let tables = match &self.coupled {
            Some(db) => vec![db.excitation_at(omega)?],
            None => self.pontoons.iter().map(|p| p.db.excitation_at(omega)).collect::<Result<_>>()?,
        };
        Ok(PontoonExcitation { hydro: self, tables })
    }
}

/// (X + Xᵀ)/2: radiation coefficients are symmetric in exact theory (A_ij = A_ji, B_ij = B_ji);
/// a BEM solution is so only to its discretisation error (≈ 0.5 % here), and the symmetric part
/// keeps the system reciprocal and its power balance exact.
fn symmetric(x: DMatrix<f64>) -> DMatrix<f64> {
    (&x + x.transpose()) * 0.5
}

/// f[6i..6i+6] = Gᵀ x: a body force moved to the node DOFs.
fn put(f: &mut DVector<C64>, i: usize, g: &Matrix6<f64>, x: &Vector6<C64>) {
    for r in 0..6 {
        f[6 * i + r] = (0..6).map(|c| x[c] * g[(c, r)]).sum();
    }
}

/// All pontoons' excitation at one frequency ([`PontoonHydro::excitation_at`]).
pub struct PontoonExcitation<'a> {
    hydro: &'a PontoonHydro,
    tables: Vec<crate::hydro::ExcitationAtOmega<'a>>,
}

impl PontoonExcitation<'_> {
    /// Pontoon forces (6P node DOFs) per metre of wave amplitude for direction θ [rad] and wave
    /// number k [rad/m].
    pub fn eval(&self, theta: f64, k: f64) -> Result<DVector<C64>> {
        let h = self.hydro;
        let mut f = DVector::zeros(6 * h.pontoons.len());
        if h.coupled.is_some() {
            // Coupled database: global axes, phase already relative to the global origin.
            let x = self.tables[0].heading(theta.rem_euclid(std::f64::consts::TAU))?;
            for (i, p) in h.pontoons.iter().enumerate() {
                let xi: Vector6<C64> = Vector6::from_fn(|r, _| x[6 * i + r]);
                put(&mut f, i, &p.link_global, &xi);
            }
        } else {
            for (i, (p, t)) in h.pontoons.iter().zip(&self.tables).enumerate() {
                let beta = (theta - p.heading).rem_euclid(std::f64::consts::TAU);
                let phase = C64::from_polar(1.0, -k * (p.x * theta.cos() + p.y * theta.sin()));
                let x = t.heading(beta)?;
                let xi: Vector6<C64> = Vector6::from_fn(|r, _| x[r] * phase);
                put(&mut f, i, &p.link, &xi);
            }
        }
        Ok(f)
    }
}
