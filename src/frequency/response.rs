//! Response quantities: displacements, rotations and section forces in girder axes, each a
//! sparse linear functional of the DOF vector.
//!
//! Section forces are recovered from the element end forces f_e = (K_e − ω² M_e + iω C_e) u_e of
//! the elements meeting at the node, computed from the elements' own displacements, including the
//! elements' consistent inertia and Rayleigh damping forces. At an interior node the force is the
//! mean of the forces on the two faces (the cut through the node's own point mass is taken half
//! way, as a gauge of finite length centred on the node measures). Sign: the force that the part
//! at larger s exerts on the part at smaller s, in the girder axes of the node (axial force FXG
//! positive in tension). At End 1 and End 2 it is the force in the girder next to the support.

use crate::C64;
use crate::error::{Error, Result};
use crate::structure::Bridge;
use std::f64::consts::PI;

/// A response type in girder axes X_G, Y_G, Z_G of its node: the six node DOFs in node-DOF order
/// (three translations, three rotations), then the six section forces in the same order.
/// `Quantity as usize` is the index in [`Quantity::ALL`]; `% 6` gives the node-DOF component.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// Translation along X_G, the girder's tangent (increasing arc position s) \[m\].
    XG,
    /// Translation along Y_G, horizontal and transverse to the girder \[m\].
    YG,
    /// Translation along Z_G, vertical up \[m\].
    ZG,
    /// Rotation about X_G (torsion of the girder) \[deg\].
    RXG,
    /// Rotation about Y_G \[deg\].
    RYG,
    /// Rotation about Z_G (horizontal bending) \[deg\].
    RZG,
    /// Axial section force along X_G, positive in tension \[kN\].
    FXG,
    /// Shear force along Y_G \[kN\].
    QYG,
    /// Shear force along Z_G \[kN\].
    QZG,
    /// Torsional moment about X_G \[kNm\].
    MXG,
    /// Bending moment about Y_G (vertical bending) \[kNm\].
    MYG,
    /// Bending moment about Z_G (horizontal bending) \[kNm\].
    MZG,
}

impl Quantity {
    /// All twelve quantities in declaration order: displacements, rotations, forces, moments.
    pub const ALL: [Quantity; 12] = [
        Quantity::XG,
        Quantity::YG,
        Quantity::ZG,
        Quantity::RXG,
        Quantity::RYG,
        Quantity::RZG,
        Quantity::FXG,
        Quantity::QYG,
        Quantity::QZG,
        Quantity::MXG,
        Quantity::MYG,
        Quantity::MZG,
    ];

    /// Upper-case name as used in input selections and output headers (`"MZG"`).
    pub fn name(&self) -> &'static str {
        match self {
            Quantity::XG => "XG",
            Quantity::YG => "YG",
            Quantity::ZG => "ZG",
            Quantity::RXG => "RXG",
            Quantity::RYG => "RYG",
            Quantity::RZG => "RZG",
            Quantity::FXG => "FXG",
            Quantity::QYG => "QYG",
            Quantity::QZG => "QZG",
            Quantity::MXG => "MXG",
            Quantity::MYG => "MYG",
            Quantity::MZG => "MZG",
        }
    }

    /// Quantity with name `s`, case-insensitive; `None` if there is none.
    pub fn parse(s: &str) -> Option<Quantity> {
        Quantity::ALL.iter().copied().find(|q| q.name().eq_ignore_ascii_case(s))
    }

    /// Unit of the response (rotations in degrees).
    pub fn unit(&self) -> &'static str {
        match self {
            Quantity::XG | Quantity::YG | Quantity::ZG => "m",
            Quantity::RXG | Quantity::RYG | Quantity::RZG => "deg",
            Quantity::FXG | Quantity::QYG | Quantity::QZG => "kN",
            Quantity::MXG | Quantity::MYG | Quantity::MZG => "kNm",
        }
    }

    /// Component 0..6 in the node frame.
    pub fn component(&self) -> usize {
        (*self as usize) % 6
    }

    /// True for the six section forces and moments (FXG..MZG), false for DOF responses.
    pub fn is_force(&self) -> bool {
        (*self as usize) >= 6
    }
}

/// Coefficient of one DOF in a response: value = Σ (k − ω² m + iω c) u_dof.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Term {
    /// Global DOF index, 6·node + component, in the girder frame of that node.
    pub dof: usize,
    /// Stiffness coefficient (for a displacement response: 1, or 180/π for a rotation in degrees).
    pub k: f64,
    /// Mass coefficient, multiplied by −ω².
    pub m: f64,
    /// Damping coefficient, multiplied by iω (Rayleigh μ m + λ k for section forces).
    pub c: f64,
}

/// One response quantity at one place.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// What is measured.
    pub quantity: Quantity,
    /// Position name (`Pos1`, `End1`, `N17` for node 17).
    pub position: String,
    /// Girder node the response is taken at.
    pub node: usize,
    /// Sparse coefficients of the linear functional; each DOF appears at most once.
    pub terms: Vec<Term>,
}

impl Response {
    /// Complex amplitude for the DOF vector `u` (convention e^{+iωt}) at frequency ω [rad/s].
    pub fn evaluate(&self, u: &[C64], omega: f64) -> C64 {
        self.terms.iter().map(|t| C64::new(t.k - omega * omega * t.m, omega * t.c) * u[t.dof]).sum()
    }

    /// Static value for a real DOF vector `u` (stiffness terms only).
    pub fn evaluate_static(&self, u: &[f64]) -> f64 {
        self.terms.iter().map(|t| t.k * u[t.dof]).sum()
    }

    /// Unit of the value, that of its [`Quantity`].
    pub fn unit(&self) -> &'static str {
        self.quantity.unit()
    }
}

/// Displacement response of component `q` at `node`.
pub fn displacement(q: Quantity, position: &str, node: usize) -> Response {
    let scale = if (3..6).contains(&q.component()) { 180.0 / PI } else { 1.0 };
    Response {
        quantity: q,
        position: position.into(),
        node,
        terms: vec![Term { dof: 6 * node + q.component(), k: scale, m: 0.0, c: 0.0 }],
    }
}

/// Section force of component `q` at `node` (see the module doc for the convention).
pub fn section_force(bridge: &Bridge, q: Quantity, position: &str, node: usize) -> Response {
    let n = bridge.nodes.len();
    let c = q.component();
    let (mu, lam) = (bridge.model().damping.mass_coefficient, bridge.model().damping.stiffness_coefficient);
    let mut terms: Vec<Term> = Vec::new();
    let mut add = |elem: usize, row: usize, sign: f64| {
        let e = &bridge.elements[elem];
        for col in 0..12 {
            let (k, m) = (e.stiffness[(row, col)], e.mass[(row, col)]);
            if k == 0.0 && m == 0.0 {
                continue;
            }
            let dof = 6 * e.first + col;
            let t = Term { dof, k: sign * k, m: sign * m, c: sign * (mu * m + lam * k) };
            match terms.iter_mut().find(|x| x.dof == dof) {
                Some(x) => {
                    x.k += t.k;
                    x.m += t.m;
                    x.c += t.c;
                }
                None => terms.push(t),
            }
        }
    };
    // Left element (node − 1 → node): force on it at its end 2. Right element: minus its end-1 force.
    let (left, right) = (node.checked_sub(1), (node + 1 < n).then_some(node));
    let w = if left.is_some() && right.is_some() { 0.5 } else { 1.0 };
    if let Some(e) = left {
        add(e, 6 + c, w);
    }
    if let Some(e) = right {
        add(e, c, -w);
    }
    Response { quantity: q, position: position.into(), node, terms }
}

/// The paper's response set: YG, ZG, RXG at every position; the six section forces at every
/// position with a force gauge and at both ends.
pub fn standard_set(bridge: &Bridge) -> Vec<Response> {
    let mut out = Vec::new();
    for p in &bridge.positions {
        for q in [Quantity::YG, Quantity::ZG, Quantity::RXG] {
            out.push(displacement(q, &p.name, p.node));
        }
    }
    let mut force_points: Vec<(String, usize)> = vec![("End1".into(), 0)];
    force_points.extend(bridge.positions.iter().filter_map(|p| p.force_node.map(|n| (p.name.clone(), n))));
    force_points.push(("End2".into(), bridge.nodes.len() - 1));
    for (name, node) in force_points {
        for q in &Quantity::ALL[6..] {
            out.push(section_force(bridge, *q, &name, node));
        }
    }
    out
}

/// Every DOF of every node (`--dofs all`): displacements and rotations in girder axes.
pub fn all_dofs(bridge: &Bridge) -> Vec<Response> {
    (0..bridge.nodes.len())
        .flat_map(|i| Quantity::ALL[..6].iter().map(move |q| displacement(*q, &format!("N{i}"), i)))
        .collect()
}

/// Finds a response by quantity and position name.
pub fn find<'a>(set: &'a [Response], q: Quantity, position: &str) -> Option<(usize, &'a Response)> {
    set.iter().enumerate().find(|(_, r)| r.quantity == q && r.position == position)
}

/// All twelve quantities (displacements, rotations, section forces) at an arbitrary node,
/// named `N<node>`.
pub fn at_node(bridge: &Bridge, node: usize) -> Vec<Response> {
    let name = format!("N{node}");
    Quantity::ALL
        .iter()
        .map(|&q| if q.is_force() { section_force(bridge, q, &name, node) } else { displacement(q, &name, node) })
        .collect()
}

/// Indices into `resp` of the responses selected by `spec`: comma-separated items, each a
/// position (all responses there, e.g. `Pos3`), `QUANTITY:POSITION` (e.g. `MZG:Pos1`) or `all`;
/// case-insensitive, duplicates removed, in the order given. An item that selects nothing is an
/// error naming it and the known positions.
pub fn select(spec: &str, resp: &[Response]) -> Result<Vec<usize>> {
    let mut out: Vec<usize> = Vec::new();
    for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let hits: Vec<usize> = if item.eq_ignore_ascii_case("all") {
            (0..resp.len()).collect()
        } else if let Some((q, pos)) = item.split_once(':') {
            let q = Quantity::parse(q)
                .ok_or_else(|| Error::input("response selection", item, format!("unknown quantity `{q}`")))?;
            resp.iter()
                .enumerate()
                .filter(|(_, r)| r.quantity == q && r.position.eq_ignore_ascii_case(pos))
                .map(|(i, _)| i)
                .collect()
        } else {
            resp.iter().enumerate().filter(|(_, r)| r.position.eq_ignore_ascii_case(item)).map(|(i, _)| i).collect()
        };
        if hits.is_empty() {
            let positions: std::collections::BTreeSet<&str> = resp.iter().map(|r| r.position.as_str()).collect();
            let known = positions.into_iter().collect::<Vec<_>>().join(", ");
            return Err(Error::input("response selection", item, format!("no such response; positions: {known}")));
        }
        for h in hits {
            if !out.contains(&h) {
                out.push(h);
            }
        }
    }
    Ok(out)
}
