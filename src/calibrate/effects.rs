//! The effect library: named model extensions, each a real change of the physics written as
//! model-file overrides (`girder.f_ei=1.16`, `hydrodynamics.interaction=true`, ...), with
//! physical parameters, bounds and a Gaussian prior, and each OFF (at the input model's own
//! value) in the nominal model.
//!
//! Parameters are fitted in an internal variable x (identity, logarithm or reciprocal of the
//! physical value p) in which the responses are closer to linear and the prior is Gaussian:
//! multiplicative factors in ln p, the gauges' stiffness factor as its compliance 1/p (a rigid
//! gauge is the finite value 1/p = 0). Switches (on/off effects) have no continuous parameter:
//! the candidate is the opposite of the input model's setting.

use super::layout::PontoonLayout;
use crate::error::{Error, Result};
use crate::model::{BridgeModel, CurvatureSide, ModelFile};
use crate::report::output::fmt_f64;

/// Map between the physical parameter p and the fitted variable x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Transform {
    /// x = p.
    Identity,
    /// x = ln p.
    Log,
    /// x = 1/p.
    Reciprocal,
}

impl Transform {
    /// The fitted variable x for a physical value `p` (`Log` needs p > 0, `Reciprocal` p ≠ 0).
    pub fn to_internal(&self, p: f64) -> f64 {
        match self {
            Transform::Identity => p,
            Transform::Log => p.ln(),
            Transform::Reciprocal => 1.0 / p,
        }
    }

    /// The physical value p for a fitted variable `x`; the inverse of [`Transform::to_internal`].
    pub fn to_physical(&self, x: f64) -> f64 {
        match self {
            Transform::Identity => x,
            Transform::Log => x.exp(),
            Transform::Reciprocal => 1.0 / x,
        }
    }

    /// dp/dx at x.
    pub fn derivative(&self, x: f64) -> f64 {
        match self {
            Transform::Identity => 1.0,
            Transform::Log => x.exp(),
            Transform::Reciprocal => -1.0 / (x * x),
        }
    }

    /// The fitted variable written in terms of p (`"p"`, `"ln p"`, `"1/p"`), for reports.
    pub fn name(&self) -> &'static str {
        match self {
            Transform::Identity => "p",
            Transform::Log => "ln p",
            Transform::Reciprocal => "1/p",
        }
    }
}

/// One continuous parameter of an effect.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Parameter name in reports and in the fitted-parameter map (`f_ei`, `offset_deg`, ...).
    pub name: String,
    /// Unit of the physical value (`"-"` for a dimensionless factor, `"deg"`, `"t"`).
    pub unit: String,
    /// Value in the input model (the effect is off there) \[physical\].
    pub nominal: f64,
    /// Lower physical bound; the fit is clamped to `lower..=upper` (in x, see
    /// [`Parameter::internal_bounds`]).
    pub lower: f64,
    /// Upper physical bound.
    pub upper: f64,
    /// Prior: x ~ N(x(nominal), prior_sigma²) in the internal variable.
    pub prior_sigma: f64,
    /// Map from the physical value p to the fitted variable x.
    pub transform: Transform,
    /// Finite-difference step in the internal variable.
    pub step: f64,
    /// Physical starting values tried besides the current one (effects whose first derivative
    /// vanishes at the nominal value by symmetry, such as a wave-direction offset from beam sea).
    pub scan: Vec<f64>,
}

impl Parameter {
    /// Internal bounds (lo < hi).
    pub fn internal_bounds(&self) -> (f64, f64) {
        let (a, b) = (self.transform.to_internal(self.lower), self.transform.to_internal(self.upper));
        (a.min(b), a.max(b))
    }

    /// The nominal (input-model) value in the internal variable: the prior's mean and the
    /// fit's starting point.
    pub fn internal_nominal(&self) -> f64 {
        self.transform.to_internal(self.nominal)
    }

    /// Clamps an internal value into the bounds.
    pub fn clamp(&self, x: f64) -> f64 {
        let (lo, hi) = self.internal_bounds();
        x.clamp(lo, hi)
    }
}

/// What an effect is, i.e. which overrides it writes.
#[derive(Debug, Clone, PartialEq)]
pub enum EffectKind {
    /// Factor on both girder bending stiffnesses (`girder.f_ei`).
    GirderBending,
    /// Stiffness factor of every force gauge (`gauges.*.stiffness_factor`), one shared value.
    GaugeStiffness {
        /// Number of gauges in the model (one override is written for each).
        gauges: usize,
    },
    /// Factor on both end rotational springs (`ends.f_bc`).
    EndSprings,
    /// Factor on the girder torsional stiffness GJ (`girder.f_gj`).
    Torsion,
    /// Torsional compliance of both end supports (`ends.spring_x`), parameter in deg/(MN·m):
    /// 0 is a fixed end, c > 0 a spring of 1000/c kN·m/deg.
    EndTorsion,
    /// Offset of the wave direction of every test (`analysis.direction_offset`), parameter in
    /// degrees.
    DirectionOffset,
    /// Residual cos-s spreading; the parameter is the spreading angle in degrees, written as
    /// the exponent s (`analysis.residual_spreading`, see [`spreading_exponent`]).
    Spreading,
    /// Multiplier on all pontoon drag coefficients (`analysis.drag_scale`).
    DragScale,
    /// Side of the girder's centre of curvature (`girder.curvature_centre`), i.e. whether the
    /// arc's convex or concave side faces the waves: the mirror of the input model's.
    CurvatureSide {
        /// Side written (the opposite of the input model's).
        centre: CurvatureSide,
    },
    /// Multiplier on the heave (bottom) drag coefficient C_z (`analysis.bottom_drag_scale`).
    BottomDragScale,
    /// Drag spread over the hull with moment arms (strips) or at the centre of buoyancy
    /// (`pontoon_type.drag.distribution`).
    DragStrips {
        /// Strips (true) or the point element (false): the opposite of the input model's.
        on: bool,
    },
    /// One multiplier on both Rayleigh coefficients, applied to the input model's values.
    StructuralDamping {
        /// Input model's mass-proportional coefficient μ \[1/s\].
        mass_coefficient: f64,
        /// Input model's stiffness-proportional coefficient λ \[s\].
        stiffness_coefficient: f64,
    },
    /// Pontoon added mass of one DOF in pontoon axes (0 surge … 5 yaw).
    AddedMass {
        /// DOF index in pontoon axes, 0..6 (`hydrodynamics.added_mass_scale.{dof}`).
        dof: usize,
    },
    /// Multiplier on the pontoons' heave water-plane stiffness
    /// (`hydrodynamics.heave_stiffness_scale`).
    HeaveStiffness,
    /// Coupled multi-body database; the analysis grid is restricted to its frequency range.
    Interaction {
        /// Setting written to `hydrodynamics.interaction` (the opposite of the input model's).
        on: bool,
        /// Analysis grid `[lowest, highest]` \[rad/s\] written with `on = true`: the model's
        /// grid clipped strictly inside the coupled database's range.
        omega_range: [f64; 2],
    },
    /// Constant A∞ (off) or A(ω) at each pole (on) in the modal analysis.
    FrequencyDependentAddedMass {
        /// A(ω) at each pole (true) or constant A∞ (false).
        on: bool,
    },
    /// Doppler change of the wave number by the current (`analysis.current_wave_interaction`).
    CurrentWaveInteraction {
        /// Setting written (the opposite of the input model's).
        on: bool,
    },
    /// Still-water excitation at the intrinsic frequency σ (on) or at ω (off) in the tests with
    /// current (`analysis.current_excitation_at_intrinsic`).
    CurrentExcitation {
        /// Setting written (the opposite of the input model's).
        on: bool,
    },
    /// Mass of pontoon `index` \[t\].
    PontoonMass {
        /// Index into [`BridgeModel::pontoons`] (`pontoons.{index}.mass`).
        index: usize,
    },
    /// Symmetric pontoon positions with the ballast that follows them
    /// ([`super::layout`]); parameters: the positive half's arc positions \[m\].
    PontoonLayout(Box<PontoonLayout>),
}

/// Which observation groups an effect can change (the others are not re-evaluated).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Influence {
    /// Natural periods (modal analysis).
    pub modal: bool,
    /// Static load tests.
    pub statics: bool,
    /// Regular-wave response amplitudes (RAOs).
    pub rao: bool,
    /// Irregular-sea tests without current.
    pub std_still: bool,
    /// Irregular-sea tests with current.
    pub std_current: bool,
}

impl Influence {
    const STRUCTURE: Influence =
        Influence { modal: true, statics: true, rao: true, std_still: true, std_current: true };
    const DYNAMIC: Influence = Influence { modal: true, statics: false, rao: true, std_still: true, std_current: true };
    const SEA: Influence = Influence { modal: false, statics: false, rao: false, std_still: true, std_current: true };
}

/// A named effect of the library.
#[derive(Debug, Clone, PartialEq)]
pub struct Effect {
    /// Unique name (`girder_bending_stiffness`, `pontoon_added_mass.heave`, ...); a group's
    /// members share the prefix before the dot (see [`choose`]).
    pub name: String,
    /// One-line description for reports, naming the model-file keys it overrides.
    pub description: String,
    /// Which overrides the effect writes.
    pub kind: EffectKind,
    /// Continuous parameters; empty for a switch.
    pub params: Vec<Parameter>,
    /// Observation groups the effect can change.
    pub influence: Influence,
    /// Can be written into a model file (otherwise reported as a diagnostic only).
    pub writable: bool,
}

/// Names of the default candidate set (every effect of the issue; `pontoon_mass` only on
/// request). `pontoon_layout` adds 4 parameters at little cost (the default split on the
/// paper's data: 250 → 294 analyses, 176 → 179 s). With the stated priors, held-out periods, it
/// was accepted at a layout that broke the mass balance by up to 174 t without moving the end
/// shear QZG End (a compensation, since the prior counted as much as the ×3.3-overdispersed
/// data); the quasi-likelihood priors ([`crate::calibrate::Input::quasi_prior`]) give the mass
/// balance its due weight. Its effect on the vertical periods with `hydrodynamic_interaction`
/// is strongly non-linear ([`super::layout`]).
pub const DEFAULT_EFFECTS: [&str; 19] = [
    "girder_bending_stiffness",
    "gauge_stiffness",
    "end_spring_stiffness",
    "torsional_stiffness",
    "end_torsion_stiffness",
    "wave_direction_offset",
    "wave_spreading",
    "drag_scale",
    "bottom_drag_scale",
    "drag_strips",
    "structural_damping",
    "pontoon_added_mass",
    "pontoon_heave_stiffness",
    "hydrodynamic_interaction",
    "frequency_dependent_added_mass",
    "current_wave_interaction",
    "current_excitation_frequency",
    "pontoon_layout",
    "curvature_side",
];

const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

fn factor(name: &str, nominal: f64, lower: f64, upper: f64, prior_sigma: f64, step: f64) -> Parameter {
    Parameter {
        name: name.into(),
        unit: "-".into(),
        nominal,
        lower,
        upper,
        prior_sigma,
        transform: Transform::Log,
        step,
        scan: Vec::new(),
    }
}

impl Effect {
    fn new(name: &str, description: &str, kind: EffectKind, params: Vec<Parameter>, influence: Influence) -> Effect {
        Effect { name: name.into(), description: description.into(), kind, params, influence, writable: true }
    }

    /// True for an on/off effect without continuous parameters.
    pub fn is_switch(&self) -> bool {
        self.params.is_empty()
    }

    /// Number of fitted degrees of freedom counted by the information criterion (a switch: 1).
    pub fn dof(&self) -> usize {
        self.params.len().max(1)
    }

    /// Model-file overrides for physical parameter values `p` (ignored for a switch).
    pub fn overrides(&self, p: &[f64]) -> Vec<String> {
        let v = |i: usize| fmt_f64(p[i]);
        match &self.kind {
            EffectKind::GirderBending => vec![format!("girder.f_ei={}", v(0))],
            EffectKind::GaugeStiffness { gauges } => {
                (0..*gauges).map(|i| format!("gauges.{i}.stiffness_factor={}", v(0))).collect()
            }
            EffectKind::EndSprings => vec![format!("ends.f_bc={}", v(0))],
            EffectKind::Torsion => vec![format!("girder.f_gj={}", v(0))],
            EffectKind::EndTorsion => vec![format!("ends.spring_x={}", end_torsion_stiffness(p[0]))],
            EffectKind::DirectionOffset => vec![format!("analysis.direction_offset={}", v(0))],
            EffectKind::Spreading => vec![format!("analysis.residual_spreading={}", fmt_f64(spreading_exponent(p[0])))],
            EffectKind::DragScale => vec![format!("analysis.drag_scale={}", v(0))],
            EffectKind::CurvatureSide { centre } => vec![format!("girder.curvature_centre=\"{}\"", centre.key())],
            EffectKind::BottomDragScale => vec![format!("analysis.bottom_drag_scale={}", v(0))],
            EffectKind::DragStrips { on } => {
                vec![format!("pontoon_type.drag.distribution=\"{}\"", if *on { "strips" } else { "point" })]
            }
            EffectKind::StructuralDamping { mass_coefficient, stiffness_coefficient } => vec![
                format!("damping.mass_coefficient={}", fmt_f64(mass_coefficient * p[0])),
                format!("damping.stiffness_coefficient={}", fmt_f64(stiffness_coefficient * p[0])),
            ],
            EffectKind::AddedMass { dof } => vec![format!("hydrodynamics.added_mass_scale.{dof}={}", v(0))],
            EffectKind::HeaveStiffness => vec![format!("hydrodynamics.heave_stiffness_scale={}", v(0))],
            EffectKind::Interaction { on, omega_range } => {
                let mut o = vec![format!("hydrodynamics.interaction={}", if *on { "scattering" } else { "none" })];
                if *on {
                    o.push(format!("analysis.omega_range=[{}, {}]", fmt_f64(omega_range[0]), fmt_f64(omega_range[1])));
                }
                o
            }
            EffectKind::FrequencyDependentAddedMass { .. } => Vec::new(),
            EffectKind::CurrentWaveInteraction { on } => vec![format!("analysis.current_wave_interaction={on}")],
            EffectKind::CurrentExcitation { on } => vec![format!("analysis.current_excitation_at_intrinsic={on}")],
            EffectKind::PontoonMass { index } => vec![format!("pontoons.{index}.mass={}", v(0))],
            EffectKind::PontoonLayout(layout) => layout.overrides(p),
        }
    }

    /// The layout of a [`EffectKind::PontoonLayout`] effect (its mass-balance prior and report).
    pub fn layout(&self) -> Option<&PontoonLayout> {
        match &self.kind {
            EffectKind::PontoonLayout(l) => Some(l),
            _ => None,
        }
    }

    /// Checks physical parameters `p` before they are written as overrides (a pontoon layout:
    /// order and clearance, [`PontoonLayout::validate`]); other effects are kept in range by
    /// their bounds.
    pub fn check(&self, p: &[f64]) -> Result<()> {
        match &self.kind {
            EffectKind::PontoonLayout(l) => l.validate(p),
            _ => Ok(()),
        }
    }

    /// For [`EffectKind::FrequencyDependentAddedMass`]: the modal analysis uses A(ω) at the pole.
    pub fn modal_frequency_dependent(&self) -> Option<bool> {
        match self.kind {
            EffectKind::FrequencyDependentAddedMass { on } => Some(on),
            _ => None,
        }
    }

    /// The state the switch sets (for reports).
    pub fn switch_state(&self) -> Option<bool> {
        match self.kind {
            EffectKind::Interaction { on, .. }
            | EffectKind::FrequencyDependentAddedMass { on }
            | EffectKind::CurrentWaveInteraction { on }
            | EffectKind::CurrentExcitation { on }
            | EffectKind::DragStrips { on } => Some(on),
            EffectKind::CurvatureSide { centre } => Some(centre == CurvatureSide::PositiveY),
            _ => None,
        }
    }
}

/// cos-s exponent of a residual spreading with spreading angle `spread_deg` = (180/π)/√s
/// (≈ the rms spreading angle for large s); 0° gives s = 1e9, i.e. long-crested on any grid.
pub fn spreading_exponent(spread_deg: f64) -> f64 {
    let r = spread_deg.to_radians();
    if r < 1e-4 { 1e9 } else { (1.0 / (r * r)).min(1e9) }
}

/// Torsional end-spring stiffness \[kN·m/deg\] of an end compliance `c` \[deg/(MN·m)\], as an
/// override value: `inf` (fixed torsion) when the spring would be stiffer than
/// [`crate::model::MAX_SUPPORT_STIFFNESS`].
fn end_torsion_stiffness(c: f64) -> String {
    let k = 1000.0 / c;
    if c > 0.0 && k <= crate::model::MAX_SUPPORT_STIFFNESS { fmt_f64(k) } else { "inf".into() }
}

/// End torsional compliance \[deg/(MN·m)\] of a model's `ends.spring_x` (0 when fixed).
fn end_torsion_compliance(spring_x: Option<f64>) -> f64 {
    spring_x.filter(|k| k.is_finite()).map_or(0.0, |k| 1000.0 / k)
}

fn spread_deg_of(s: Option<f64>) -> f64 {
    s.map_or(0.0, |s| (1.0 / s.sqrt()).to_degrees())
}

/// Every effect available for `file` (its nominal values taken from the model). The coupled
/// database's frequency range (for `hydrodynamic_interaction`) is passed in by the caller.
pub fn library(file: &ModelFile, coupled_range: Option<(f64, f64)>) -> Vec<Effect> {
    let m: &BridgeModel = &file.model;
    let mut lib = Vec::new();
    let structure = Influence::STRUCTURE;
    lib.push(Effect::new(
        "girder_bending_stiffness",
        "modifier f_EI on both girder bending stiffnesses (girder.f_ei)",
        EffectKind::GirderBending,
        vec![factor("f_ei", m.girder.f_ei, 0.5, 3.0, 0.3, 0.03)],
        structure,
    ));
    if let Some(g) = m.gauges.first() {
        let mut p = factor("stiffness_factor", g.stiffness_factor, 0.5, 100.0, 1.0, -0.05);
        p.transform = Transform::Reciprocal;
        p.prior_sigma = 1.0 / g.stiffness_factor;
        p.step = -0.05 / g.stiffness_factor;
        lib.push(Effect::new(
            "gauge_stiffness",
            "stiffness factor of the force gauges on the girder's bending and torsion over their 12 m length (every gauges.*.stiffness_factor); fitted as the compliance 1/factor",
            EffectKind::GaugeStiffness { gauges: m.gauges.len() },
            vec![p],
            structure,
        ));
    }
    lib.push(Effect::new(
        "end_spring_stiffness",
        "modifier f_BC on the end rotational springs (ends.f_bc)",
        EffectKind::EndSprings,
        vec![factor("f_bc", m.ends.f_bc, 0.1, 10.0, 0.7, 0.05)],
        structure,
    ));
    lib.push(Effect::new(
        "torsional_stiffness",
        "modifier on the girder torsional stiffness GJ (girder.f_gj)",
        EffectKind::Torsion,
        vec![factor("f_gj", m.girder.f_gj, 0.5, 2.0, 0.3, 0.03)],
        structure,
    ));
    lib.push(Effect::new(
        "end_torsion_stiffness",
        "torsional compliance of both end supports (ends.spring_x = 1000/c kN·m/deg; c = 0 is the paper's fixed torsion): the abutment, its attachment and the 6-axis force transducer that measures MXG End; prior σ = 0.1 deg/(MN·m), assumed: a spring of 1e4 kN·m/deg (218 N·m/rad in the 1:40 model, Froude scaling λ⁴ × 1.025), about an eighth of the 24 m end span's own torsional stiffness GJ/L, is a 1σ departure from \"restricted\"",
        EffectKind::EndTorsion,
        vec![Parameter {
            name: "compliance".into(),
            unit: "deg/(MN·m)".into(),
            nominal: end_torsion_compliance(m.ends.spring_x),
            lower: 0.0,
            upper: 2.0,
            prior_sigma: 0.1,
            transform: Transform::Identity,
            step: 0.01,
            scan: vec![0.02, 0.05, 0.1, 0.3],
        }],
        structure,
    ));
    lib.push(Effect::new(
        "wave_direction_offset",
        "offset of the actual wave direction from the declared one, all tests (analysis.direction_offset)",
        EffectKind::DirectionOffset,
        vec![Parameter {
            name: "offset_deg".into(),
            unit: "deg".into(),
            nominal: m.analysis.direction_offset,
            lower: m.analysis.direction_offset - 3.0,
            upper: m.analysis.direction_offset + 3.0,
            prior_sigma: 1.0,
            transform: Transform::Identity,
            step: 0.1,
            scan: [-1.0, -0.5, 0.5, 1.0].iter().map(|d| m.analysis.direction_offset + d).collect(),
        }],
        Influence { rao: true, ..Influence::SEA },
    ));
    lib.push(curvature_effect(m.girder.curvature_centre));
    lib.push(Effect::new(
        "wave_spreading",
        "residual short-crestedness of the nominally long-crested seas: cos-s spreading with spread angle (180/π)/√s (analysis.residual_spreading = s, 41 directions)",
        EffectKind::Spreading,
        vec![Parameter {
            name: "spread_deg".into(),
            unit: "deg".into(),
            nominal: spread_deg_of(m.analysis.residual_spreading),
            lower: 0.0,
            upper: 30.0,
            prior_sigma: 10.0,
            transform: Transform::Identity,
            step: 1.0,
            scan: vec![4.0, 8.0, 15.0],
        }],
        Influence::SEA,
    ));
    lib.push(Effect::new(
        "drag_scale",
        "multiplier on all pontoon drag coefficients (analysis.drag_scale)",
        EffectKind::DragScale,
        vec![factor("drag_scale", m.analysis.drag_scale, 0.1, 5.0, 0.5, 0.05)],
        Influence::SEA,
    ));
    lib.push(Effect::new(
        "bottom_drag_scale",
        "multiplier on the heave (bottom) drag coefficient C_z only: the separation at the flat bottom's sharp edges (analysis.bottom_drag_scale); prior σ(ln) = 0.7, assumed: a factor of 2, wider than the ±50 % the paper quotes for its horizontal coefficients, because drag of sharp-edged bodies at low Keulegan–Carpenter numbers depends strongly on KC",
        EffectKind::BottomDragScale,
        vec![factor("bottom_drag_scale", m.analysis.bottom_drag_scale, 0.2, 5.0, 0.7, 0.05)],
        Influence::SEA,
    ));
    if m.pontoon_type.drag.plan.is_some() {
        let on = m.pontoon_type.drag.distribution != crate::model::DragDistribution::Strips;
        lib.push(Effect::new(
            "drag_strips",
            "pontoon drag spread over the bottom (heave) and the sides (surge, sway) with moment arms, so it damps roll, pitch and yaw, against one element at the centre of buoyancy (pontoon_type.drag.distribution = \"strips\" / \"point\", src/hydro/drag.rs); the candidate is the opposite of the input model's",
            EffectKind::DragStrips { on },
            Vec::new(),
            Influence::SEA,
        ));
    }
    lib.push(Effect::new(
        "structural_damping",
        "multiplier on both Rayleigh coefficients (damping.mass_coefficient, damping.stiffness_coefficient)",
        EffectKind::StructuralDamping {
            mass_coefficient: m.damping.mass_coefficient,
            stiffness_coefficient: m.damping.stiffness_coefficient,
        },
        vec![factor("factor", 1.0, 0.1, 30.0, 1.0, 0.1)],
        Influence::DYNAMIC,
    ));
    for (dof, name) in DOF_NAMES.iter().enumerate() {
        lib.push(Effect::new(
            &format!("pontoon_added_mass.{name}"),
            &format!("multiplier on the pontoons' {name} added mass, all frequencies, symmetric in pontoon axes (hydrodynamics.added_mass_scale.{dof})"),
            EffectKind::AddedMass { dof },
            vec![factor("scale", m.hydrodynamics.added_mass_scale[dof], 0.3, 3.0, 0.5, 0.03)],
            Influence::DYNAMIC,
        ));
    }
    lib.push(Effect::new(
        "pontoon_heave_stiffness",
        "multiplier on the pontoons' heave water-plane stiffness (hydrodynamics.heave_stiffness_scale)",
        EffectKind::HeaveStiffness,
        vec![factor("scale", m.hydrodynamics.heave_stiffness_scale, 0.5, 2.0, 0.1, 0.02)],
        structure,
    ));
    if let (Some(_), Some((lo, hi))) = (&m.hydrodynamics.farfield, coupled_range) {
        let on = !m.hydrodynamics.interaction.is_on();
        let a = m.analysis.omega_range;
        lib.push(Effect::new(
            "hydrodynamic_interaction",
            "switch the inter-pontoon hydrodynamic interaction on or off (hydrodynamics.interaction = \"scattering\": multiple scattering from the single pontoon's far field, any layout, src/hydro/interaction); with it on, the analysis grid is restricted to the frequency range of the hydrodynamic data",
            EffectKind::Interaction { on, omega_range: [a[0].max(lo * (1.0 + 1e-9)), a[1].min(hi * (1.0 - 1e-9))] },
            Vec::new(),
            Influence::DYNAMIC,
        ));
    }
    let mut fd = Effect::new(
        "frequency_dependent_added_mass",
        "modal analysis with the added mass and damping at each pole's own frequency, against the constant infinite-frequency added mass A∞ (SIMO-RIFLEX's default); the nominal analysis already uses A(ω), so the candidate is A∞ — a diagnostic, not expressible in a model file",
        EffectKind::FrequencyDependentAddedMass { on: false },
        Vec::new(),
        Influence { modal: true, ..Influence::default() },
    );
    fd.writable = false;
    lib.push(fd);
    let cw = m.analysis.current_wave_interaction;
    lib.push(Effect::new(
        "current_wave_interaction",
        "Doppler change of the wave number by the current (wave–current interaction) in the tests with current (analysis.current_wave_interaction); the candidate is the opposite of the input model's setting",
        EffectKind::CurrentWaveInteraction { on: !cw },
        Vec::new(),
        Influence { std_current: true, ..Influence::default() },
    ));
    let ce = m.analysis.current_excitation_at_intrinsic;
    lib.push(Effect::new(
        "current_excitation_frequency",
        "in the tests with current, the pontoons' still-water excitation at the intrinsic frequency σ = ω − kU cos(θ − θc), whose still-water wave number is the current's k (enabled = true), or at the earth-fixed ω (analysis.current_excitation_at_intrinsic); the candidate is the opposite of the input model's setting",
        EffectKind::CurrentExcitation { on: !ce },
        Vec::new(),
        Influence { std_current: true, ..Influence::default() },
    ));
    for (i, p) in m.pontoons.iter().enumerate() {
        let mass = p.mass.unwrap_or(m.pontoon_type.mass);
        let mut par = factor("mass_t", mass, 0.5 * mass, 2.0 * mass, 0.2, 0.03);
        par.unit = "t".into();
        lib.push(Effect::new(
            &format!("pontoon_mass.{}", p.name),
            &format!("mass of pontoon {} without ballast (pontoons.{i}.mass)", p.name),
            EffectKind::PontoonMass { index: i },
            vec![par],
            structure,
        ));
    }
    if let Some(layout) = PontoonLayout::of_model(m) {
        lib.push(layout_effect(layout));
    }
    lib
}

/// The `curvature_side` switch: the mirror of the input model's arc. The paper's text does not
/// say which side of the arc faces the waves (its Fig. 1 does), so the default model's side is an
/// assumption; the mirrored bridge has the same modes and static response (a mirror image) but
/// meets the waves with its other face, which changes the phases of the wave loads along the arc.
fn curvature_effect(side: CurvatureSide) -> Effect {
    let centre = match side {
        CurvatureSide::NegativeY => CurvatureSide::PositiveY,
        CurvatureSide::PositiveY => CurvatureSide::NegativeY,
    };
    Effect::new(
        "curvature_side",
        "which face of the arc meets the waves (girder.curvature_centre): the paper's text does not give it (its Fig. 1 does, which we do not have), so the input model's side is an assumption; the candidate is its mirror (enabled = true: centre of curvature on +Y, the concave side facing waves from θ = −90°)",
        EffectKind::CurvatureSide { centre },
        Vec::new(),
        Influence::STRUCTURE,
    )
}

/// The `pontoon_layout` effect of a symmetric layout (rules in [`super::layout`]).
fn layout_effect(layout: PontoonLayout) -> Effect {
    let params = layout
        .bounds()
        .iter()
        .zip(layout.nominal.iter().zip(&layout.names))
        .map(|(&(lower, upper), (&nominal, name))| Parameter {
            name: format!("s_{name}"),
            unit: "m".into(),
            nominal,
            lower,
            upper,
            prior_sigma: super::layout::POSITION_PRIOR_SIGMA_M,
            transform: Transform::Identity,
            step: 1.0,
            scan: Vec::new(),
        })
        .collect();
    let description = format!(
        "symmetric pontoon positions: the arc positions s of {} (pontoons.*.s; their mirror images at -s), order kept, centres >= 2 widths ({:.0} m) apart and >= half a width + 1 m from the abutments; ballast on a pontoon (on_pontoon, same s) moves with it, the off-pontoon ballast at span midpoints (Ballast 9-17) stays at the midpoints of the new spans (point_masses.*.s); prior 10 m on each position and the mass balance (end reaction and each pair's carried - target, +-40 t)",
        layout.names.join(", "),
        layout.min_spacing()
    );
    Effect::new(
        "pontoon_layout",
        &description,
        EffectKind::PontoonLayout(Box::new(layout)),
        params,
        Influence::STRUCTURE,
    )
}

/// Picks effects from the library by a comma-separated list of names; a group name
/// (`pontoon_added_mass`, `pontoon_mass`) selects all its members (`pontoon_added_mass.heave`...).
pub fn choose(lib: &[Effect], list: &[String]) -> Result<Vec<Effect>> {
    let mut out: Vec<Effect> = Vec::new();
    for name in list.iter().flat_map(|s| s.split(',')).map(str::trim).filter(|s| !s.is_empty()) {
        let hits: Vec<&Effect> = lib
            .iter()
            .filter(|e| e.name == name || e.name.strip_prefix(name).is_some_and(|r| r.starts_with('.')))
            .collect();
        if hits.is_empty() {
            let known: Vec<&str> = lib.iter().map(|e| e.name.as_str()).collect();
            return Err(Error::Usage(format!(
                "effects list: unknown or unavailable effect `{name}` (available: {})",
                known.join(", ")
            )));
        }
        for e in hits {
            if !out.iter().any(|o| o.name == e.name) {
                out.push(e.clone());
            }
        }
    }
    Ok(out)
}
