//! Per-group estimates of the fitted parameters, and conflicts between groups.
//!
//! The joint fit may hide that different groups of observations want different values of one
//! parameter (the periods one heave added mass, the standard deviations another). For every
//! fitted parameter of the final model (and the best few rejected candidates), each group of the
//! calibration observations gives its own estimate, linearised at the joint optimum (one
//! Gauss–Newton step with the other parameters held at their joint values, no prior):
//!
//!   x_g = x̂ − (j_gᵀ r_g)/(j_gᵀ j_g),   σ_g = b_g / √(j_gᵀ j_g),
//!
//! with j_g the group's rows of the Jacobian column and r_g its weighted residuals, in the
//! parameter's internal variable, and b_g = max(1, √(χ²_g/(n_g − 1))) the group's own Birge
//! factor after the step (its scatter beyond the stated uncertainties inflates its σ). For a
//! rejected candidate the column is its sensitivity at the nominal model and x̂ its nominal
//! value. Groups are formed in three partitions: observation kind, test (stds only) and
//! response type (stds only: motions, rotations, section forces, moments). Within a partition,
//! two groups conflict when |x_a − x_b| > z_c √(σ_a² + σ_b²) (z_c = [`CONFLICT_Z`]); a group's
//! value is compared with the weighted mean of the rest of its partition to name the one that
//! conflicts.

use super::effects::Effect;
use super::fit::Free;
use super::measured::{Kind, Observation};
use super::select::Selection;
use serde::Serialize;

/// Number of combined standard deviations beyond which two groups are reported as conflicting.
pub const CONFLICT_Z: f64 = 2.0;
/// A group whose information on a parameter is below this fraction of all groups' together is
/// not given an estimate (it says nothing about it).
const MIN_INFORMATION: f64 = 1e-3;
/// Rejected candidates (by their best-fit Δχ²) also given per-group estimates.
const REJECTED_SHOWN: usize = 3;

/// One group's estimate of one parameter (physical values).
#[derive(Debug, Clone, Serialize)]
pub struct GroupEstimate {
    /// Partition: `kind`, `test` or `response type`.
    pub partition: String,
    /// Group within it, e.g. `kind=period`, `case=532`, `moments`.
    pub group: String,
    /// Calibration observations in the group.
    pub n: usize,
    /// The group's estimate (physical) and its one-σ uncertainty.
    pub value: f64,
    /// One σ of `value` (physical).
    pub sigma: f64,
    /// Internal value and σ (the scale in which conflicts are judged).
    pub internal: f64,
    /// One σ of `internal`.
    pub internal_sigma: f64,
}

/// Two groups of one partition that disagree.
#[derive(Debug, Clone, Serialize)]
pub struct Conflict {
    /// Partition of the two sides.
    pub partition: String,
    /// The group that conflicts (largest deviation from the rest of its partition).
    pub group: String,
    /// Its estimate (physical).
    pub value: f64,
    /// One σ of `value`.
    pub sigma: f64,
    /// The rest of the partition: name(s) and weighted-mean value.
    pub others: String,
    /// Weighted-mean estimate of the rest (physical).
    pub others_value: f64,
    /// One σ of `others_value`.
    pub others_sigma: f64,
    /// |difference| / combined σ.
    pub z: f64,
}

/// Per-group estimates of one parameter.
#[derive(Debug, Clone, Serialize)]
pub struct ParameterGroups {
    /// Effect name.
    pub effect: String,
    /// Parameter name.
    pub parameter: String,
    /// "fitted" (in the final model) or "rejected" (linearised at the nominal model).
    pub status: String,
    /// Joint value (final model; nominal for a rejected candidate).
    pub joint: f64,
    /// Per-group estimates.
    pub estimates: Vec<GroupEstimate>,
    /// Conflicts found (at most one per partition).
    pub conflicts: Vec<Conflict>,
}

/// A note when every calibration standard deviation comes from one test (one sea state): the
/// test partition and the cross-validation's folds (each test's stds one fold) then have
/// nothing to compare, so nothing in the data can show that an effect fitted to that sea fails
/// in another. `None` when the stds come from two or more tests, or there are none.
pub fn single_sea_note(obs: &[Observation], cal: &[bool]) -> Option<String> {
    let mut cases: Vec<&str> =
        obs.iter().zip(cal).filter(|(o, c)| **c && o.kind == Kind::Std).map(|(o, _)| o.case.as_str()).collect();
    cases.sort_unstable();
    cases.dedup();
    let [case] = cases[..] else { return None };
    Some(format!(
        "one sea state: every calibration standard deviation comes from test {case}, so no group of the \
         data can show that an effect fitted to it fails in another sea (the test partition and the \
         cross-validation have one test); an accepted effect on the structure may fit this sea alone, \
         and holding out a test of another sea is its check"
    ))
}

/// Group names of an observation in each partition (None: not in that partition).
fn memberships(o: &Observation) -> [(&'static str, Option<String>); 3] {
    let is_std = o.kind == Kind::Std;
    let rtype = o.response.filter(|_| is_std).map(|q| {
        let n = q.name();
        if n.starts_with('M') {
            "moments".to_string()
        } else if q.is_force() {
            "section forces".to_string()
        } else if n.starts_with('R') {
            "rotations".to_string()
        } else {
            "motions".to_string()
        }
    });
    [
        ("kind", Some(format!("kind={}", o.kind.name()))),
        ("test", is_std.then(|| format!("case={}", o.case))),
        ("response type", rtype),
    ]
}

/// Per-group estimates of `free` parameters (Jacobian columns `jac`, n_cal rows) and of the best
/// rejected candidates, from the final residuals of `sel`.
pub fn analyse(effects: &[Effect], obs: &[Observation], cal: &[bool], sel: &Selection) -> Vec<ParameterGroups> {
    let cal_obs: Vec<&Observation> = obs.iter().zip(cal).filter(|(_, c)| **c).map(|(o, _)| o).collect();
    let r = &sel.eval.r;
    let mut out = Vec::new();
    if let Some(j) = &sel.jacobian {
        for (c, f) in sel.free.iter().enumerate() {
            let col: Vec<f64> = j.column(c).iter().copied().collect();
            let par = &effects[f.effect].params[f.param];
            let x =
                sel.state[f.effect].as_ref().map_or(par.internal_nominal(), |v| par.transform.to_internal(v[f.param]));
            out.push(one(effects, *f, "fitted", x, &col, r, &cal_obs));
        }
    }
    let mut shown = 0;
    for rej in &sel.rejected {
        if shown >= REJECTED_SHOWN || rej.delta_chi2 <= 0.0 {
            break;
        }
        let e = &effects[rej.effect];
        if e.params.len() != 1 || sel.state[rej.effect].is_some() {
            continue;
        }
        let Some(s) = sel.sensitivity.iter().find(|s| s.effect == rej.effect && s.param == Some(0)) else { continue };
        shown += 1;
        let f = Free { effect: rej.effect, param: 0 };
        out.push(one(effects, f, "rejected", e.params[0].internal_nominal(), &s.column, r, &cal_obs));
    }
    out
}

fn one(
    effects: &[Effect],
    f: Free,
    status: &str,
    x: f64,
    col: &[f64],
    r: &[f64],
    cal_obs: &[&Observation],
) -> ParameterGroups {
    let par = &effects[f.effect].params[f.param];
    let total_info: f64 = col.iter().map(|v| v * v).sum();
    let mut estimates = Vec::new();
    for part in 0..3 {
        let mut names: Vec<String> = Vec::new();
        for o in cal_obs {
            if let Some(g) = &memberships(o)[part].1
                && !names.contains(g)
            {
                names.push(g.clone());
            }
        }
        for g in names {
            let idx: Vec<usize> =
                (0..cal_obs.len()).filter(|&i| memberships(cal_obs[i])[part].1.as_deref() == Some(&g)).collect();
            let info: f64 = idx.iter().map(|&i| col[i] * col[i]).sum();
            if idx.is_empty() || info <= MIN_INFORMATION * total_info || info <= 0.0 {
                continue;
            }
            let grad: f64 = idx.iter().map(|&i| col[i] * r[i]).sum();
            let step = -grad / info;
            let chi2: f64 = idx.iter().map(|&i| (r[i] + col[i] * step).powi(2)).sum();
            let n = idx.len();
            let birge = if n > 1 { (chi2 / (n - 1) as f64).sqrt().max(1.0) } else { 1.0 };
            let (xi, si) = (x + step, birge / info.sqrt());
            estimates.push(GroupEstimate {
                partition: memberships(cal_obs[idx[0]])[part].0.to_string(),
                group: g,
                n,
                value: par.transform.to_physical(xi),
                sigma: si * par.transform.derivative(xi).abs(),
                internal: xi,
                internal_sigma: si,
            });
        }
    }
    let conflicts = conflicts(par, &estimates);
    ParameterGroups {
        effect: effects[f.effect].name.clone(),
        parameter: par.name.clone(),
        status: status.into(),
        joint: par.transform.to_physical(x),
        estimates,
        conflicts,
    }
}

/// Per partition with two or more groups: the group farthest (in combined σ) from the weighted
/// mean of the others, if beyond [`CONFLICT_Z`].
fn conflicts(par: &super::effects::Parameter, est: &[GroupEstimate]) -> Vec<Conflict> {
    let mut out = Vec::new();
    let mut parts: Vec<&str> = est.iter().map(|e| e.partition.as_str()).collect();
    parts.dedup();
    for part in parts {
        let members: Vec<&GroupEstimate> = est.iter().filter(|e| e.partition == part).collect();
        if members.len() < 2 {
            continue;
        }
        let mut worst: Option<Conflict> = None;
        for (a, g) in members.iter().enumerate() {
            let rest: Vec<&&GroupEstimate> =
                members.iter().enumerate().filter(|(b, _)| *b != a).map(|(_, e)| e).collect();
            let w: f64 = rest.iter().map(|e| e.internal_sigma.powi(-2)).sum();
            let mean = rest.iter().map(|e| e.internal * e.internal_sigma.powi(-2)).sum::<f64>() / w;
            let s_rest = w.powf(-0.5);
            let z = (g.internal - mean).abs() / (g.internal_sigma.powi(2) + s_rest * s_rest).sqrt();
            if z > CONFLICT_Z && worst.as_ref().is_none_or(|c| z > c.z) {
                worst = Some(Conflict {
                    partition: part.to_string(),
                    group: g.group.clone(),
                    value: g.value,
                    sigma: g.sigma,
                    others: rest.iter().map(|e| e.group.clone()).collect::<Vec<_>>().join(", "),
                    others_value: par.transform.to_physical(mean),
                    others_sigma: s_rest * par.transform.derivative(mean).abs(),
                    z,
                });
            }
        }
        out.extend(worst);
    }
    out
}
