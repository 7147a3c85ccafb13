//! The pontoons' hydrodynamics attached to the bridge: added mass, radiation damping and wave
//! excitation of every pontoon, transformed from the hydrodynamic database (pontoon axes about
//! the waterline centre, or global axes for the coupled multi-body database) to the girder node
//! DOFs through each pontoon's rigid link.

use crate::C64;
use crate::error::{Error, Result};
use crate::frames::body_rotation;
use crate::hydro::interaction::{self, ArrayBody, ArraySolution, FarField};
use crate::hydro::{HeadingWeights, HydroDatabase, WamitConvention};
use crate::model::Interaction;
use crate::structure::Bridge;
use crate::waves::phase::cis;
use nalgebra::{DMatrix, DVector, Matrix6};
use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex};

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
    scattering: Option<Arc<Scattering>>,
    /// The scattering model solved per frequency, kept: the drag linearisation and the modal
    /// iterations ask for the same frequencies again and again.
    interaction_cache: Arc<Mutex<HashMap<u64, Arc<InteractionAtOmega>>>>,
    /// Node of each pontoon.
    pub nodes: Vec<usize>,
    /// √ of the per-DOF added-mass scale, applied symmetrically in pontoon axes.
    scale_sqrt: [f64; 6],
}

/// The multiple-scattering interaction model of the layout ([`interaction`]).
#[derive(Debug, Clone)]
struct Scattering {
    farfield: FarField,
    bodies: Vec<ArrayBody>,
    /// SI (kg, N, at the far field's ρ) → t, kN at the model's ρ.
    unit: f64,
}

/// Frequencies kept by the interaction cache before it is emptied (≈ 0.3 MB each).
const INTERACTION_CACHE_MAX: usize = 4096;

/// The interaction solved at one frequency, with the weight of [`interaction::taper`].
#[derive(Debug)]
pub struct InteractionAtOmega {
    /// The array interaction solution at this frequency (pontoon-local far-field form).
    pub solution: ArraySolution,
    /// Blend weight in \[0, 1\] from [`interaction::taper`] given to the interaction at this frequency.
    pub weight: f64,
    unit: f64,
    /// The last direction set's interaction excitation in node DOFs (kN/m, e^{+iωt}, 6P × n_dir):
    /// the drag iterations ask for the same directions at every pass.
    excitation: Mutex<Option<(Vec<f64>, DMatrix<C64>)>>,
}

/// Radiation matrices (6P × 6P, node DOFs).
#[derive(Debug, Clone)]
pub struct Radiation {
    /// Added mass in node DOFs \[t, t·m, t·m²\].
    pub added_mass: DMatrix<f64>,
    /// Radiation damping in node DOFs \[kN·s/m, kN·s, kN·m·s\].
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
                        return Err(Error::input(
                            p.hydro.display().to_string(),
                            "modes",
                            format!("a single-pontoon database needs 6 modes, found {}", db.n_modes()),
                        ));
                    }
                    cache.insert(p.hydro.clone(), db.clone());
                    db
                }
            };
            let link_global = body_rotation(p.heading) * p.link;
            pontoons.push(Attached {
                db,
                link: p.link,
                link_global,
                heading: p.heading,
                x: p.reference.x,
                y: p.reference.y,
            });
        }
        let h = &bridge.model().hydrodynamics;
        let coupled = match (h.interaction, &h.coupled) {
            (Interaction::Database, Some(stem)) => {
                let db = read(&bridge.file.resolve(stem), &conv)?;
                if db.n_modes() != 6 * pontoons.len() {
                    return Err(Error::input(
                        stem.clone(),
                        "modes",
                        format!(
                            "the coupled database has {} modes, the model has {} pontoons",
                            db.n_modes(),
                            pontoons.len()
                        ),
                    ));
                }
                Some(Arc::new(db))
            }
            _ => None,
        };
        let scattering = match (h.interaction, &h.farfield) {
            (Interaction::Scattering, Some(file)) => Some(Arc::new(load_scattering(bridge, file, &pontoons)?)),
            _ => None,
        };
        let s = h.added_mass_scale;
        Ok(PontoonHydro {
            pontoons,
            coupled,
            scattering,
            interaction_cache: Arc::default(),
            nodes: bridge.pontoons.iter().map(|p| p.node).collect(),
            scale_sqrt: s.map(f64::sqrt),
        })
    }

    /// Number of pontoons P (node DOF blocks are 6P).
    pub fn n_pontoons(&self) -> usize {
        self.pontoons.len()
    }

    /// True with any inter-pontoon interaction (coupled database or scattering model).
    pub fn is_coupled(&self) -> bool {
        self.coupled.is_some() || self.scattering.is_some()
    }

    /// The frequencies [rad/s] at which the inter-pontoon terms are known exactly: the coupled
    /// database's grid, or for the scattering model (computed at any ω) a grid of step
    /// `step` over its range; `None` without interaction.
    pub fn interaction_knots(&self, step: f64) -> Option<Vec<f64>> {
        if let Some(db) = &self.coupled {
            return Some(db.radiation_points().iter().map(|p| p.omega).filter(|w| w.is_finite() && *w > 0.0).collect());
        }
        self.scattering.as_ref()?;
        let (lo, hi) = self.omega_range();
        let lo = lo.max(step);
        let n = ((hi - lo) / step).ceil().max(1.0) as usize;
        Some((0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).collect())
    }

    /// The scattering interaction solved at ω, `None` without the model or outside its data.
    pub fn interaction_at(&self, omega: f64) -> Result<Option<Arc<InteractionAtOmega>>> {
        let Some(s) = &self.scattering else { return Ok(None) };
        let weight = interaction::taper(omega, s.farfield.omega_range().1);
        let Some(frame) = s.farfield.at(omega).filter(|_| weight > 0.0) else { return Ok(None) };
        let key = omega.to_bits();
        if let Some(hit) = self.interaction_cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return Ok(Some(hit));
        }
        let solution = ArraySolution::new(frame, s.farfield.g, &s.bodies)?;
        let entry = Arc::new(InteractionAtOmega { solution, weight, unit: s.unit, excitation: Mutex::new(None) });
        if let Ok(mut c) = self.interaction_cache.lock() {
            if c.len() >= INTERACTION_CACHE_MAX {
                c.clear();
            }
            c.insert(key, entry.clone());
        }
        Ok(Some(entry))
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
                    a.view_mut((6 * i, 6 * i), (6, 6))
                        .copy_from(&(p.link.transpose() * self.scaled(&al, 0, 0) * p.link));
                    b.view_mut((6 * i, 6 * i), (6, 6)).copy_from(&(p.link.transpose() * bl * p.link));
                }
                if let Some(ia) = self.interaction_at(omega)? {
                    self.add_interaction(&ia, &mut a, &mut b);
                }
            }
        }
        Ok(Radiation { added_mass: a, damping: b })
    }

    /// Adds the scattering model's inter-pontoon blocks and diagonal changes (pontoon axes,
    /// symmetrised, tapered) to node-DOF radiation matrices.
    fn add_interaction(&self, ia: &InteractionAtOmega, a: &mut DMatrix<f64>, b: &mut DMatrix<f64>) {
        let (da, db) = ia.solution.radiation();
        let f = ia.weight * ia.unit;
        let (da, db) = (symmetric(da) * f, symmetric(db) * f);
        for (i, pi) in self.pontoons.iter().enumerate() {
            for (j, pj) in self.pontoons.iter().enumerate() {
                let gi = pi.link.transpose();
                let dbij = Matrix6::from_fn(|r, c| db[(6 * i + r, 6 * j + c)]);
                let mut blk = a.fixed_view_mut::<6, 6>(6 * i, 6 * j);
                blk += gi * self.scaled(&da, i, j) * pj.link;
                let mut blk = b.fixed_view_mut::<6, 6>(6 * i, 6 * j);
                blk += gi * dbij * pj.link;
            }
        }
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
                        a.view_mut((6 * i, 6 * j), (6, 6))
                            .copy_from(&(pi.link_global.transpose() * self.scaled(ac, i, j) * pj.link_global));
                    }
                }
            }
            None => {
                for (i, p) in self.pontoons.iter().enumerate() {
                    let al = &symmetric(p.db.a_inf()?.clone());
                    a.view_mut((6 * i, 6 * i), (6, 6))
                        .copy_from(&(p.link.transpose() * self.scaled(al, 0, 0) * p.link));
                }
            }
        }
        Some(a)
    }
}

/// The scattering model of the model's layout: the far-field file and every pontoon's
/// water-plane centre and heading (one pontoon type: all pontoons share the far field).
fn load_scattering(bridge: &Bridge, file: &str, pontoons: &[Attached]) -> Result<Scattering> {
    let farfield = FarField::read(&bridge.file.resolve(file))?;
    let m = bridge.model();
    if (farfield.g - m.environment.g).abs() > 1e-6 * m.environment.g {
        return Err(Error::input(
            file,
            "g",
            format!("the far field was computed with g = {}, the model has {}", farfield.g, m.environment.g),
        ));
    }
    let bodies = pontoons.iter().map(|p| ArrayBody { x: p.x, y: p.y, heading: p.heading }).collect();
    Ok(Scattering { unit: m.environment.rho / farfield.rho, farfield, bodies })
}

/// (X + Xᵀ)/2: radiation coefficients are symmetric in exact theory (A_ij = A_ji, B_ij = B_ji);
/// a BEM solution is so only to its discretisation error (≈ 0.5 % here), and the symmetric part
/// keeps the system reciprocal and its power balance exact.
fn symmetric(x: DMatrix<f64>) -> DMatrix<f64> {
    (&x + x.transpose()) * 0.5
}

/// The heading interpolation of every pontoon for a fixed set of wave directions: independent of
/// the frequency, so computed once and reused at every ω ([`PontoonExcitation::fill`]).
#[derive(Debug, Clone)]
pub struct DirectionPlan {
    /// Wave directions θ [rad].
    directions: Vec<f64>,
    /// Per direction j and pontoon p (index j·P + p): the database heading weights and the
    /// phase arm x_p cos θ + y_p sin θ [m] (zero for the coupled database, whose phase is
    /// already relative to the global origin).
    entries: Vec<(HeadingWeights, f64)>,
}

impl DirectionPlan {
    /// The wave directions θ \[rad\] of this plan, in column order.
    pub fn directions(&self) -> &[f64] {
        &self.directions
    }
}

/// All pontoons' excitation at one frequency ([`PontoonHydro::excitation_at`]).
pub struct PontoonExcitation<'a> {
    hydro: &'a PontoonHydro,
    /// The scattering model at this ω (its excitation is added per direction).
    interaction: Option<Arc<InteractionAtOmega>>,
    /// Per pontoon and heading knot ib (index ib·6 + r): the force at node DOF r for the knot's
    /// heading, phase relative to the database origin. The link to the node is applied on the
    /// knots, once per frequency, rather than on every direction.
    node_knots: Vec<Vec<KnotForce>>,
}

impl PontoonHydro {
    /// The plan of [`PontoonExcitation::fill`] for wave directions θ \[rad\]; an out-of-range
    /// error if a pontoon's database does not cover a heading.
    pub fn direction_plan(&self, directions: &[f64]) -> Result<DirectionPlan> {
        let mut entries = Vec::with_capacity(directions.len() * self.pontoons.len());
        for &theta in directions {
            for p in &self.pontoons {
                let e = match &self.coupled {
                    Some(db) => (db.heading_weights(theta.rem_euclid(std::f64::consts::TAU))?, 0.0),
                    None => (
                        p.db.heading_weights((theta - p.heading).rem_euclid(std::f64::consts::TAU))?,
                        p.x * theta.cos() + p.y * theta.sin(),
                    ),
                };
                entries.push(e);
            }
        }
        Ok(DirectionPlan { directions: directions.to_vec(), entries })
    }

    /// Wave excitation (6P node DOFs) per metre of wave amplitude for wave direction θ \[rad\]
    /// with wave number k [rad/m], phase relative to the incident crest at the global origin.
    pub fn excitation(&self, omega: f64, theta: f64, k: f64) -> Result<DVector<C64>> {
        self.excitation_at(omega)?.eval(theta, k)
    }

    /// [`Self::excitation_at`] at the frequency `w` chosen for a wave component of earth-fixed
    /// frequency ω ([`crate::model::Analysis::excitation_frequency`]: the intrinsic frequency σ
    /// in a current). A `w` ≠ ω outside the data says which component asked for it.
    pub fn excitation_for_component(&self, omega: f64, w: f64) -> Result<PontoonExcitation<'_>> {
        self.excitation_at(w).map_err(|e| match e {
            Error::OutOfRange { file, message } if w != omega => Error::OutOfRange {
                file,
                message: format!(
                    "{message}: the intrinsic frequency σ = {w:.4} rad/s of the wave component ω = {omega:.4} rad/s in the current (analysis.current_excitation_at_intrinsic); start analysis.omega_range where σ is inside the data"
                ),
            },
            other => other,
        })
    }

    /// The excitation of every pontoon at ω on its database's heading knots, moved to the node
    /// DOFs (each distinct database interpolated in ω once), for evaluation at many directions.
    pub fn excitation_at(&self, omega: f64) -> Result<PontoonExcitation<'_>> {
        let node_knots = match &self.coupled {
            Some(db) => {
                let t = db.excitation_at(omega)?;
                self.pontoons.iter().enumerate().map(|(p, a)| to_node_knots(&t, 6 * p, &a.link_global)).collect()
            }
            None => {
                let mut distinct: Vec<(&Arc<HydroDatabase>, crate::hydro::ExcitationAtOmega<'_>)> = Vec::new();
                let mut out = Vec::with_capacity(self.pontoons.len());
                for a in &self.pontoons {
                    let i = match distinct.iter().position(|(d, _)| Arc::ptr_eq(d, &a.db)) {
                        Some(i) => i,
                        None => {
                            distinct.push((&a.db, a.db.excitation_at(omega)?));
                            distinct.len() - 1
                        }
                    };
                    out.push(to_node_knots(&distinct[i].1, 0, &a.link));
                }
                out
            }
        };
        Ok(PontoonExcitation { hydro: self, interaction: self.interaction_at(omega)?, node_knots })
    }
}

/// Gᵀ x for modes `first..first + 6` of every heading knot: body forces moved to the node DOFs.
/// The six node-DOF forces at one heading knot, real and imaginary parts apart (planar, so that
/// the heading interpolation runs on real vectors).
type KnotForce = [[f64; 6]; 2];

fn to_node_knots(t: &crate::hydro::ExcitationAtOmega<'_>, first: usize, g: &Matrix6<f64>) -> Vec<KnotForce> {
    (0..t.n_knots())
        .map(|ib| {
            let x = &t.knot(ib)[first..first + 6];
            let node = |r: usize| -> C64 { x.iter().zip(g.column(r).iter()).map(|(v, &w)| v * w).sum() };
            let f: [C64; 6] = std::array::from_fn(node);
            [f.map(|v| v.re), f.map(|v| v.im)]
        })
        .collect()
}

impl PontoonExcitation<'_> {
    /// Pontoon forces (6P node DOFs) per metre of wave amplitude for direction θ \[rad\] and wave
    /// number k [rad/m].
    pub fn eval(&self, theta: f64, k: f64) -> Result<DVector<C64>> {
        let plan = self.hydro.direction_plan(&[theta])?;
        let mut f = DMatrix::zeros(6 * self.node_knots.len(), 1);
        self.fill(&plan, &[k], &mut f);
        Ok(DVector::from_column_slice(f.as_slice()))
    }

    /// Writes the pontoon forces (6P node DOFs, per metre of wave amplitude) of every direction
    /// of `plan` into the columns of `out` (6P × n_dir). `k` holds the wave number [rad/m] of
    /// each direction, or one for all.
    pub fn fill(&self, plan: &DirectionPlan, k: &[f64], out: &mut DMatrix<C64>) {
        self.fill_isolated(plan, k, out);
        if let Some(ia) = &self.interaction {
            self.add_interaction(ia, plan, out);
        }
    }

    fn fill_isolated(&self, plan: &DirectionPlan, k: &[f64], out: &mut DMatrix<C64>) {
        crate::numeric::simd::vectorize(
            crate::numeric::simd::Level::Avx2,
            #[inline(always)]
            || self.fill_kernel(plan, k, out),
        );
    }

    /// Adds the scattering model's interaction excitation (e^{−iωt} → e^{+iωt}: conjugate; SI →
    /// kN; pontoon axes → node DOFs) for every direction of `plan`.
    fn add_interaction(&self, ia: &InteractionAtOmega, plan: &DirectionPlan, out: &mut DMatrix<C64>) {
        let mut cache = ia.excitation.lock().unwrap_or_else(|e| e.into_inner());
        if cache.as_ref().is_none_or(|(d, _)| d != &plan.directions) {
            *cache = Some((plan.directions.clone(), self.interaction_nodes(ia, &plan.directions)));
        }
        if let Some((_, x)) = cache.as_ref() {
            let n = x.nrows();
            for j in 0..x.ncols() {
                for r in 0..n {
                    out[(r, j)] += x[(r, j)];
                }
            }
        }
    }

    fn interaction_nodes(&self, ia: &InteractionAtOmega, directions: &[f64]) -> DMatrix<C64> {
        let x = ia.solution.excitation_interaction(directions);
        let f = ia.weight * ia.unit;
        let np = self.hydro.pontoons.len();
        let mut out = DMatrix::zeros(6 * np, directions.len());
        for (j, col) in x.column_iter().enumerate() {
            for (p, a) in self.hydro.pontoons.iter().enumerate() {
                for r in 0..6 {
                    let v: C64 = (0..6).map(|d| col[6 * p + d].conj() * a.link[(d, r)]).sum();
                    out[(6 * p + r, j)] = v * f;
                }
            }
        }
        out
    }

    #[inline(always)]
    fn fill_kernel(&self, plan: &DirectionPlan, k: &[f64], out: &mut DMatrix<C64>) {
        let np = self.node_knots.len();
        // The phases first, in one independent pass (cis(0) = 1 exactly for the coupled database).
        let phases: Vec<C64> = plan
            .entries
            .iter()
            .enumerate()
            .map(|(e, (_, arm))| cis(-k[if k.len() == 1 { 0 } else { e / np }] * arm))
            .collect();
        let data = out.as_mut_slice();
        for (j, col) in data.chunks_exact_mut(6 * np).enumerate().take(plan.directions.len()) {
            let entries = plan.entries[j * np..(j + 1) * np].iter().zip(&phases[j * np..(j + 1) * np]);
            for ((f, ((hw, _), &phase)), knots) in col.chunks_exact_mut(6).zip(entries).zip(&self.node_knots) {
                let (mut xr, mut xi) = ([0.0; 6], [0.0; 6]);
                for (&ib, &w) in hw.idx.iter().zip(&hw.w) {
                    let [kr, ki] = &knots[ib];
                    for r in 0..6 {
                        xr[r] += w * kr[r];
                        xi[r] += w * ki[r];
                    }
                }
                for (r, fr) in f.iter_mut().enumerate() {
                    *fr = C64::new(xr[r] * phase.re - xi[r] * phase.im, xr[r] * phase.im + xi[r] * phase.re);
                }
            }
        }
    }
}
