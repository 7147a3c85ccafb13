//! Check of a pontoon layout against the mass balance: the girder (with everything it carries
//! that is not on a pontoon) resting on level rigid supports at the pontoons and at the ends,
//! under gravity. Each pontoon must carry its displacement minus its own weight and the weight of
//! the ballast placed on it; the ends should carry (almost) nothing. This is how the default
//! pontoon positions of `inputs/bridge.toml` were chosen and how a user checks a new layout.

use crate::error::Result;
use crate::numeric::blocktri::BlockLu;
use crate::structure::Bridge;
use nalgebra::DVector;

/// Load carried by one support \[t\].
#[derive(Debug, Clone)]
pub struct SupportLoad {
    /// Name of the support (node or column label of the model).
    pub name: String,
    /// Arc position \[m\].
    pub s: f64,
    /// Superstructure weight carried, in tonnes (reaction / g).
    pub carried: f64,
    /// What the mass balance asks of it \[t\] (displacement − own mass − own ballast; 0 at ends).
    pub target: f64,
}

/// Support loads of the layout.
pub fn support_loads(bridge: &Bridge) -> Result<Vec<SupportLoad>> {
    let m = bridge.model();
    let g = m.environment.g;
    // Gravity on every structural mass, as the consistent load of a uniform −g acceleration.
    let mut ez = DVector::zeros(bridge.n_dof());
    for i in 0..bridge.nodes.len() {
        ez[6 * i + 2] = 1.0;
    }
    let mut f = -bridge.matrices.mass.mul_vec(&ez) * g;
    // Masses standing on a pontoon are carried by its buoyancy directly, not by the girder.
    let mut targets = Vec::new();
    for (p, entry) in bridge.pontoons.iter().zip(&m.pontoons) {
        let own: f64 = entry.mass.unwrap_or(m.pontoon_type.mass)
            + m.point_masses
                .iter()
                .filter(|pm| pm.on_pontoon && bridge.node_at(pm.s) == Some(p.node))
                .map(|pm| pm.mass)
                .sum::<f64>();
        f[6 * p.node + 2] += own * g;
        targets.push(m.pontoon_type.displacement - own);
    }
    let mut fixed = bridge.fixed.clone();
    fixed.extend(bridge.pontoons.iter().map(|p| 6 * p.node + 2));
    // Level rigid supports: the ends' translations too, when the model gives them springs.
    let last = bridge.nodes.len() - 1;
    for d in [0, last].into_iter().flat_map(|node| (0..3).map(move |k| 6 * node + k)) {
        if !fixed.contains(&d) {
            fixed.push(d);
        }
    }
    let mut k = bridge.matrices.elastic.clone();
    k.constrain(&fixed);
    let mut rhs = f.clone();
    for &d in &fixed {
        rhs[d] = 0.0;
    }
    let u = BlockLu::factor(&k)?.solve(&rhs);
    let reaction = bridge.matrices.elastic.mul_vec(&u) - &f;
    let mut out =
        vec![SupportLoad { name: "End1".into(), s: bridge.nodes[0].s, carried: reaction[2] / g, target: 0.0 }];
    for (p, t) in bridge.pontoons.iter().zip(targets) {
        out.push(SupportLoad {
            name: p.name.clone(),
            s: bridge.nodes[p.node].s,
            carried: reaction[6 * p.node + 2] / g,
            target: t,
        });
    }
    out.push(SupportLoad {
        name: "End2".into(),
        s: bridge.nodes[last].s,
        carried: reaction[6 * last + 2] / g,
        target: 0.0,
    });
    Ok(out)
}
