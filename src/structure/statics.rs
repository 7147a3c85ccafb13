//! Static analysis: K u = F for point loads at named positions or arc positions, in girder axes.
//! These reproduce the paper's static tests (F_ZG = −6396 kN, F_YG = −6101 kN at Pos 1, 3, 5).

use crate::error::{Error, Result};
use crate::numeric::blocktri::BlockLu;
use crate::structure::Bridge;
use nalgebra::DVector;

/// Names of the six DOF components in girder axes (forces FX, FY, FZ, moments MX, MY, MZ).
pub const LOAD_COMPONENTS: [&str; 6] = ["FX", "FY", "FZ", "MX", "MY", "MZ"];

/// Where a load acts: a named position (`Pos3`, `End1`) or an arc position (`s=12.0`).
#[derive(Debug, Clone, PartialEq)]
pub enum LoadPoint {
    /// A measurement position name or `End1` / `End2` (exact, case-sensitive match).
    Named(String),
    /// Arc position s \[m\] from the middle of the bridge; the load goes to the nearest node.
    Arc(f64),
}

/// A nodal point load in girder axes [kN or kN·m].
#[derive(Debug, Clone, PartialEq)]
pub struct StaticLoad {
    /// Where the load acts.
    pub point: LoadPoint,
    /// 0..6: FX, FY, FZ, MX, MY, MZ.
    pub component: usize,
    /// Magnitude [kN for forces, kN·m for moments], sign along the girder axis.
    pub value: f64,
}

/// Largest magnitude of a static load component \[kN, kN·m\]: about five million times the
/// weight of the paper's bridge (its eight displacements, 8 × 2350 t, ≈ 1.8e5 kN); a larger
/// number is a typo, and 1e308 would overflow the solution.
pub const MAX_LOAD: f64 = 1e12;

/// Parses `Pos3:FZ=-6396` or `s=12:FY=-6101,FZ=-10` into loads.
pub fn parse_load(spec: &str) -> Result<Vec<StaticLoad>> {
    let bad =
        |m: &str| Error::input("static load", spec, format!("{m} (expected e.g. Pos3:FZ=-6396 or s=12.0:FY=-6101)"));
    let (at, comps) = spec.split_once(':').ok_or_else(|| bad("missing ':'"))?;
    let point = match at.strip_prefix("s=") {
        Some(v) => LoadPoint::Arc(
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|s| s.is_finite())
                .ok_or_else(|| bad("arc position is not a finite number"))?,
        ),
        None => LoadPoint::Named(at.trim().to_string()),
    };
    comps
        .split(',')
        .map(|c| {
            let (name, v) = c.split_once('=').ok_or_else(|| bad("component needs NAME=VALUE"))?;
            let component = LOAD_COMPONENTS
                .iter()
                .position(|n| n.eq_ignore_ascii_case(name.trim()))
                .ok_or_else(|| bad(&format!("unknown component `{name}`")))?;
            let value: f64 = v.trim().parse().map_err(|_| bad("value is not a number"))?;
            if !(value.is_finite() && value.abs() <= MAX_LOAD) {
                return Err(bad("value must be finite and at most 1e12 in magnitude [kN, kN·m]"));
            }
            Ok(StaticLoad { point: point.clone(), component, value })
        })
        .collect()
}

/// Static solution: displacements of every DOF (girder frames) and the reactions at the
/// constrained DOFs and springs.
#[derive(Debug, Clone)]
pub struct StaticSolution {
    /// Displacements u, 6 per node in girder frames [m, rad]; zero at constrained DOFs.
    pub displacement: DVector<f64>,
    /// Force vector F applied.
    pub load: DVector<f64>,
    /// Reactions K u − F at every DOF (non-zero only at constrained DOFs). A spring's force
    /// (the end rotational springs, `ends.support_stiffness`) is part of K u at its free DOF,
    /// so it is not listed here; the end section forces include it.
    pub reaction: DVector<f64>,
}

/// Load vector of a set of loads.
pub fn load_vector(bridge: &Bridge, loads: &[StaticLoad]) -> Result<DVector<f64>> {
    let mut f = DVector::zeros(bridge.n_dof());
    for l in loads {
        let node = match &l.point {
            LoadPoint::Named(n) => bridge.named_node(n).ok_or_else(|| {
                let known = bridge.positions.iter().map(|p| p.name.as_str()).collect::<Vec<_>>().join(", ");
                Error::input("static load", n.as_str(), format!("unknown position (known: End1, End2, {known})"))
            })?,
            LoadPoint::Arc(s) => on_girder(bridge, *s)?,
        };
        f[6 * node + l.component] += l.value;
    }
    Ok(f)
}

/// The girder node nearest arc position `s` \[m\], which must lie on the girder (between the
/// end nodes, within half an element).
fn on_girder(bridge: &Bridge, s: f64) -> Result<usize> {
    let (first, last) = match (bridge.nodes.first(), bridge.nodes.last()) {
        (Some(a), Some(b)) => (a.s, b.s),
        _ => return Err(Error::Numerical("the bridge has no nodes".into())),
    };
    let slack = 0.5 * bridge.model().girder.element_length;
    if !(s >= first - slack && s <= last + slack) {
        return Err(Error::input(
            "static load",
            format!("s={}", crate::error::shown(s)),
            format!("arc position outside the girder ({first} .. {last} m)"),
        ));
    }
    Ok(nearest_node(bridge, s))
}

fn nearest_node(bridge: &Bridge, s: f64) -> usize {
    (0..bridge.nodes.len())
        .min_by(|&a, &b| (bridge.nodes[a].s - s).abs().total_cmp(&(bridge.nodes[b].s - s).abs()))
        .unwrap_or(0)
}

/// Solves K u = F with the supports of the model.
pub fn solve(bridge: &Bridge, f: &DVector<f64>) -> Result<StaticSolution> {
    let k = bridge.matrices.stiffness();
    let mut kc = k.clone();
    kc.constrain(&bridge.fixed);
    let mut rhs = f.clone();
    for &d in &bridge.fixed {
        rhs[d] = 0.0;
    }
    let lu = BlockLu::factor(&kc)?;
    let u = lu.solve(&rhs);
    if u.iter().any(|v| !v.is_finite()) {
        return Err(Error::Numerical("static solution is not finite".into()));
    }
    let reaction = k.mul_vec(&u) - f;
    Ok(StaticSolution { displacement: u, load: f.clone(), reaction })
}
