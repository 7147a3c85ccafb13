//! Structural finite-element model of the bridge: curved girder of 3D beam elements (6 DOFs a
//! node, expressed in each node's girder frame X_G, Y_G, Z_G), pontoons and point masses on rigid
//! links, end springs, Rayleigh damping, and the hydrostatic and dead-load restoring terms.
//!
//! Restoring: each pontoon contributes its water-plane stiffness (heave, roll, pitch about the
//! waterline centre) and every weight and buoyancy force contributes the load stiffness of a dead
//! vertical force through its offset from the node, K = (r·F) I − r Fᵀ (the ρ g ∇ z_B − m g z_G
//! terms, relative to the girder node). Buoyancy therefore acts at the centre of buoyancy and is
//! not also contained in the water-plane matrix — the equivalent of the paper's model, which put
//! the buoyancy force at the COB and removed those terms from the hydrostatic matrix.

pub mod beam;
pub mod geometry;
pub mod layout;
pub mod modal_damping;
pub mod rigid;
pub mod statics;

use crate::error::{Error, Result};
use crate::frames::rotation_z;
use crate::model::{BridgeModel, ModelFile, PontoonEntry};
use crate::numeric::blocktri::BlockTridiag;
use beam::{Mat12, Section};
use geometry::Arc;
use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3};
use std::path::PathBuf;

/// Nodes closer than this along the arc are merged \[m\].
const MERGE_TOL: f64 = 0.05;

/// A girder node.
#[derive(Debug, Clone)]
pub struct Node {
    /// Arc position \[m\].
    pub s: f64,
    /// Position on the centre line, global axes \[m\].
    pub position: Vector3<f64>,
    /// Girder frame: columns X_G, Y_G, Z_G in global axes.
    pub frame: Matrix3<f64>,
}

/// A beam element between consecutive nodes `i` and `i + 1`.
#[derive(Debug, Clone)]
pub struct Element {
    /// Index of its first node `i`; its DOFs are 6·i .. 6·i + 12.
    pub first: usize,
    /// Chord length between its two nodes \[m\].
    pub length: f64,
    /// Cross-section properties used for this element.
    pub section: Section,
    /// Elastic stiffness in the node frames of its two nodes (12×12).
    pub stiffness: Mat12,
    /// Consistent mass in the node frames of its two nodes (12×12).
    pub mass: Mat12,
}

/// Viscous drag data of a pontoon, pontoon axes.
#[derive(Debug, Clone, Copy)]
pub struct PontoonDragData {
    /// Morison drag coefficients for flow along X_P, Y_P, Z_P [-].
    pub cd: [f64; 3],
    /// Reference areas for flow along X_P, Y_P, Z_P \[m²\].
    pub area: [f64; 3],
    /// Point element at the centre of buoyancy or strips over the hull.
    pub distribution: crate::model::DragDistribution,
    /// Plan width (along X_P) and length (along Y_P) \[m\], for strips.
    pub plan: Option<[f64; 2]>,
    /// Strips across the width and along the length.
    pub cells: [usize; 2],
}

/// A pontoon rigidly attached to a girder node.
#[derive(Debug, Clone)]
pub struct Pontoon {
    /// Pontoon name from the model file.
    pub name: String,
    /// Girder node it is rigidly linked to.
    pub node: usize,
    /// Waterline centre (the hydrodynamic reference point), global axes \[m\].
    pub reference: Vector3<f64>,
    /// Direction of X_P, counter-clockwise from global X \[rad\].
    pub heading: f64,
    /// G: node DOFs (girder frame) → DOFs at the waterline centre in pontoon axes.
    pub link: Matrix6<f64>,
    /// Resolved WAMIT file stem of its hydrodynamic database.
    pub hydro: PathBuf,
    /// Viscous drag coefficients, areas and their distribution over the hull.
    pub drag: PontoonDragData,
}

/// A named measurement position.
#[derive(Debug, Clone)]
pub struct Position {
    /// Position name (`Pos1`, ...), as used in response selections.
    pub name: String,
    /// Node where displacements are taken.
    pub node: usize,
    /// Node where section forces are taken (the force gauge), if any.
    pub force_node: Option<usize>,
}

/// Assembled structural matrices (all DOFs, girder frames; constraints applied at solve time).
#[derive(Debug, Clone)]
pub struct StructuralMatrices {
    /// Structural mass: girder, point masses, gauges, pontoon bodies [t, t·m, t·m²].
    pub mass: BlockTridiag<f64>,
    /// Elastic stiffness of girder and end springs.
    pub elastic: BlockTridiag<f64>,
    /// Hydrostatic water-plane stiffness and dead-load (gravity, buoyancy) stiffness.
    pub restoring: BlockTridiag<f64>,
    /// Rayleigh damping μ M + λ K_elastic.
    pub damping: BlockTridiag<f64>,
    /// Constant-ratio modal damping (`damping.structural_ratio`), added to `damping`.
    pub modal_damping: Option<modal_damping::ModalDamping>,
}

impl StructuralMatrices {
    /// The whole structural damping as a dense matrix: Rayleigh plus the modal part, if any.
    pub fn damping_dense(&self) -> nalgebra::DMatrix<f64> {
        let c = self.damping.to_dense();
        match &self.modal_damping {
            Some(md) => c + md.dense(),
            None => c,
        }
    }

    /// Total stiffness K = K_elastic + K_restoring.
    pub fn stiffness(&self) -> BlockTridiag<f64> {
        let mut k = self.elastic.clone();
        for i in 0..k.n_nodes() {
            k.diag[i] += self.restoring.diag[i];
        }
        for i in 0..k.n_nodes().saturating_sub(1) {
            k.lower[i] += self.restoring.lower[i];
            k.upper[i] += self.restoring.upper[i];
        }
        k
    }
}

/// The built structure.
#[derive(Debug, Clone)]
pub struct Bridge {
    /// The model file it was built from (model and resolved paths).
    pub file: ModelFile,
    /// Girder centre-line geometry.
    pub arc: Arc,
    /// Girder nodes in increasing arc position s; node 0 is End 1, the last is End 2.
    pub nodes: Vec<Node>,
    /// Beam elements; element i joins nodes i and i + 1.
    pub elements: Vec<Element>,
    /// Pontoons in model-file order.
    pub pontoons: Vec<Pontoon>,
    /// Named measurement positions in model-file order.
    pub positions: Vec<Position>,
    /// Constrained DOFs (global DOF indices 6·node + k).
    pub fixed: Vec<usize>,
    /// Assembled structural matrices.
    pub matrices: StructuralMatrices,
    /// Total structural (dry) mass: girder, point masses and pontoons \[t\].
    pub dry_mass: f64,
    /// Total displaced mass of all pontoons \[t\].
    pub displacement: f64,
}

impl Bridge {
    /// Builds the structure from a loaded model file.
    pub fn build(file: &ModelFile) -> Result<Bridge> {
        let m = &file.model;
        let arc = Arc::from_model(m);
        let s_nodes =
            geometry::node_positions(arc.half_length, &forced_positions(m), m.girder.element_length, MERGE_TOL);
        let nodes: Vec<Node> =
            s_nodes.iter().map(|&s| Node { s, position: arc.point(s), frame: arc.frame(s) }).collect();
        let elements = build_elements(m, &nodes);
        let n = nodes.len();
        let mut mats = StructuralMatrices {
            mass: BlockTridiag::zeros(n),
            elastic: BlockTridiag::zeros(n),
            restoring: BlockTridiag::zeros(n),
            damping: BlockTridiag::zeros(n),
            modal_damping: None,
        };
        for e in &elements {
            mats.elastic.add_element(e.first, &e.stiffness);
            mats.mass.add_element(e.first, &e.mass);
        }
        let mut bridge = Bridge {
            file: file.clone(),
            arc,
            nodes,
            elements,
            pontoons: Vec::new(),
            positions: Vec::new(),
            fixed: Vec::new(),
            matrices: mats,
            dry_mass: m.girder.sections.iter().map(|s| s.mass * (s.s_to - s.s_from)).sum(),
            displacement: 0.0,
        };
        bridge.add_ends();
        bridge.add_point_masses()?;
        bridge.add_pontoons()?;
        bridge.add_positions()?;
        let d = &m.damping;
        let mut c = BlockTridiag::zeros(n);
        for i in 0..n {
            c.diag[i] = bridge.matrices.mass.diag[i] * d.mass_coefficient
                + bridge.matrices.elastic.diag[i] * d.stiffness_coefficient;
        }
        for i in 0..n - 1 {
            c.lower[i] = bridge.matrices.mass.lower[i] * d.mass_coefficient
                + bridge.matrices.elastic.lower[i] * d.stiffness_coefficient;
            c.upper[i] = bridge.matrices.mass.upper[i] * d.mass_coefficient
                + bridge.matrices.elastic.upper[i] * d.stiffness_coefficient;
        }
        bridge.matrices.damping = c;
        if let Some(ratio) = d.structural_ratio {
            let n_modes = d.structural_modes.unwrap_or(crate::model::DEFAULT_STRUCTURAL_MODES);
            let k = bridge.matrices.stiffness();
            bridge.matrices.modal_damping =
                modal_damping::ModalDamping::build(&k, &bridge.matrices.mass, &bridge.fixed, ratio, n_modes)?;
        }
        Ok(bridge)
    }

    /// The bridge model of [`Bridge::file`].
    pub fn model(&self) -> &BridgeModel {
        &self.file.model
    }

    /// Number of DOFs before constraints, 6 per node (order: x, y, z, rx, ry, rz in the node frame).
    pub fn n_dof(&self) -> usize {
        6 * self.nodes.len()
    }

    /// Index of the node at arc position `s` (nodes are forced at every named position).
    pub fn node_at(&self, s: f64) -> Option<usize> {
        let (i, d) =
            self.nodes.iter().enumerate().map(|(i, n)| (i, (n.s - s).abs())).min_by(|a, b| a.1.total_cmp(&b.1))?;
        (d <= MERGE_TOL + 1e-9).then_some(i)
    }

    /// Node index of a named position, or of `End1` / `End2`.
    pub fn named_node(&self, name: &str) -> Option<usize> {
        match name {
            "End1" => Some(0),
            "End2" => Some(self.nodes.len() - 1),
            _ => self.positions.iter().find(|p| p.name == name).map(|p| p.node),
        }
    }

    fn node_of(&self, s: f64, field: &str) -> Result<usize> {
        self.node_at(s)
            .ok_or_else(|| Error::input(self.file.path.display().to_string(), field, format!("no node at s = {s} m")))
    }

    fn add_ends(&mut self) {
        let m = &self.file.model;
        let to_rad = 180.0 / std::f64::consts::PI;
        let ky = m.ends.spring_y * to_rad * m.ends.f_bc;
        let kz = m.ends.spring_z * to_rad * m.ends.f_bc;
        let last = self.nodes.len() - 1;
        for node in [0, last] {
            self.matrices.elastic.diag[node][(4, 4)] += ky;
            self.matrices.elastic.diag[node][(5, 5)] += kz;
            for k in 0..3 {
                match m.ends.support(k) {
                    Some(spring) => self.matrices.elastic.diag[node][(k, k)] += spring,
                    None => self.fixed.push(6 * node + k),
                }
            }
            match m.ends.torsion_spring() {
                Some(spring) => self.matrices.elastic.diag[node][(3, 3)] += spring,
                None => self.fixed.push(6 * node + 3),
            }
        }
    }

    /// Adds a rigid body (mass about its COG in frame `body_frame`) at offset from `node`.
    fn add_body_mass(
        &mut self,
        node: usize,
        cog: Vector3<f64>,
        body_frame: &Matrix3<f64>,
        mass: f64,
        inertia: [f64; 3],
    ) {
        let nd = &self.nodes[node];
        let g = rigid::link(&nd.frame, body_frame, &(cog - nd.position));
        self.matrices.mass.diag[node] += rigid::to_node(&g, &rigid::body_mass(mass, inertia));
        self.add_dead_load(node, -mass * self.model().environment.g, cog);
        self.dry_mass += mass;
    }

    /// Adds the load stiffness of a vertical dead force `fz` \[kN\] applied at `point` (global).
    fn add_dead_load(&mut self, node: usize, fz: f64, point: Vector3<f64>) {
        let nd = &self.nodes[node];
        let kg = rigid::dead_load_stiffness(fz, &(point - nd.position));
        let t = crate::frames::block_rotation(&nd.frame);
        self.matrices.restoring.diag[node] += t.transpose() * kg * t;
    }

    fn add_point_masses(&mut self) -> Result<()> {
        let m = self.file.model.clone();
        for (i, pm) in m.point_masses.iter().enumerate() {
            let node = self.node_of(pm.s, &format!("point_masses.{i}.s"))?;
            let mut cog = self.nodes[node].position;
            cog.z = pm.z;
            let frame = self.nodes[node].frame;
            self.add_body_mass(node, cog, &frame, pm.mass, pm.inertia);
        }
        for (i, gauge) in m.gauges.iter().enumerate() {
            let node = self.node_of(gauge.s, &format!("gauges.{i}.s"))?;
            let [l, w, h] = gauge.size;
            let inertia = [
                gauge.mass * (w * w + h * h) / 12.0,
                gauge.mass * (l * l + h * h) / 12.0,
                gauge.mass * (l * l + w * w) / 12.0,
            ];
            let (cog, frame) = (self.nodes[node].position, self.nodes[node].frame);
            self.add_body_mass(node, cog, &frame, gauge.mass, inertia);
        }
        Ok(())
    }

    fn add_pontoons(&mut self) -> Result<()> {
        let m = self.file.model.clone();
        let t = &m.pontoon_type;
        let g = m.environment.g;
        for (i, p) in m.pontoons.iter().enumerate() {
            let node = self.node_of(p.s, &format!("pontoons.{i}.s"))?;
            let heading = self.arc.tangent_angle(p.s) + p.heading_offset.to_radians();
            let frame = rotation_z(heading);
            let mut reference = self.nodes[node].position;
            reference.z = 0.0;
            let cog = reference + Vector3::new(0.0, 0.0, t.cog_above_keel - t.draft);
            self.add_body_mass(node, cog, &frame, p.mass.unwrap_or(t.mass), p.inertia.unwrap_or(t.inertia));
            let cob = reference - Vector3::new(0.0, 0.0, t.cob_below_waterline);
            self.add_dead_load(node, t.displacement * g, cob);
            self.displacement += t.displacement;
            let link = rigid::link(&self.nodes[node].frame, &frame, &(reference - self.nodes[node].position));
            let c = waterplane(p, t, m.hydrodynamics.heave_stiffness_scale);
            self.matrices.restoring.diag[node] += rigid::to_node(&link, &c);
            self.pontoons.push(Pontoon {
                name: p.name.clone(),
                node,
                reference,
                heading,
                link,
                hydro: self.file.resolve(p.hydro.as_deref().unwrap_or(&t.hydro)),
                drag: PontoonDragData {
                    cd: t.drag.cd,
                    area: t.drag.area,
                    distribution: t.drag.distribution,
                    plan: t.drag.plan,
                    cells: t.drag.cells,
                },
            });
        }
        Ok(())
    }

    fn add_positions(&mut self) -> Result<()> {
        let m = self.file.model.clone();
        for (i, p) in m.positions.iter().enumerate() {
            let node = self.node_of(p.s, &format!("positions.{i}.s"))?;
            let force_node = match p.force_s {
                Some(fs) => Some(self.node_of(fs, &format!("positions.{i}.force_s"))?),
                None => None,
            };
            self.positions.push(Position { name: p.name.clone(), node, force_node });
        }
        Ok(())
    }
}

/// Water-plane stiffness of a pontoon about its waterline centre, pontoon axes.
fn waterplane(p: &PontoonEntry, t: &crate::model::PontoonType, heave_scale: f64) -> Matrix6<f64> {
    let mut c = Matrix6::zeros();
    c[(2, 2)] = p.heave_stiffness.unwrap_or(t.heave_stiffness) * heave_scale;
    c[(3, 3)] = p.roll_stiffness.unwrap_or(t.roll_stiffness);
    c[(4, 4)] = p.pitch_stiffness.unwrap_or(t.pitch_stiffness);
    c
}

/// Every arc position that must carry a node.
fn forced_positions(m: &BridgeModel) -> Vec<f64> {
    let mut f: Vec<f64> = Vec::new();
    f.extend(m.pontoons.iter().map(|p| p.s));
    f.extend(m.point_masses.iter().map(|p| p.s));
    for g in &m.gauges {
        f.extend([g.s - 0.5 * g.size[0], g.s, g.s + 0.5 * g.size[0]]);
    }
    for p in &m.positions {
        f.push(p.s);
        f.extend(p.force_s);
    }
    for s in &m.girder.sections {
        f.extend([s.s_from, s.s_to]);
    }
    f
}

/// Section of the element whose midpoint is `s_mid`, with the global modifiers and any gauge
/// stiffening applied.
fn section_at(m: &BridgeModel, s_mid: f64) -> Section {
    let e =
        m.girder.sections.iter().find(|sec| s_mid >= sec.s_from && s_mid <= sec.s_to).unwrap_or(&m.girder.sections[0]);
    let gauge = m.gauges.iter().find(|g| (s_mid - g.s).abs() < 0.5 * g.size[0]).map_or(1.0, |g| g.stiffness_factor);
    Section {
        mass: e.mass,
        torsional_inertia: e.torsional_inertia,
        ea: e.ea,
        ei_y: e.ei_weak * m.girder.f_ei * gauge,
        ei_z: e.ei_strong * m.girder.f_ei * gauge,
        gj: e.gj * m.girder.f_gj * gauge,
    }
}

fn build_elements(m: &BridgeModel, nodes: &[Node]) -> Vec<Element> {
    nodes
        .windows(2)
        .enumerate()
        .map(|(i, w)| {
            let chord = w[1].position - w[0].position;
            let length = chord.norm();
            let local = rotation_z(chord.y.atan2(chord.x));
            let section = section_at(m, 0.5 * (w[0].s + w[1].s));
            // Node-frame DOFs → element-local DOFs.
            let mut t = SMatrix::<f64, 12, 12>::zeros();
            for (k, nd) in w.iter().enumerate() {
                let r = local.transpose() * nd.frame;
                t.fixed_view_mut::<3, 3>(6 * k, 6 * k).copy_from(&r);
                t.fixed_view_mut::<3, 3>(6 * k + 3, 6 * k + 3).copy_from(&r);
            }
            let kl = beam::stiffness(&section, length);
            let ml = beam::mass(&section, length);
            Element { first: i, length, section, stiffness: t.transpose() * kl * t, mass: t.transpose() * ml * t }
        })
        .collect()
}
