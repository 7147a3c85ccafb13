//! Model files: the input description of a floating bridge (`inputs/bridge.toml`).
//!
//! Units: kN, tonne, m, s; angles in degrees; the end springs in kN·m/deg as the paper states
//! them. Arc-length coordinates `s` are measured along the girder from the middle of the bridge
//! (negative towards End 1). The TOML is read with `deny_unknown_fields`, so a misspelt key is an
//! error naming the file and the key. Any field can be overridden from the command line with
//! `--set path.to.field=value` (array elements by index, e.g. `pontoons.3.mass=1353`).

pub mod args;
pub mod calibrated;
pub mod limits;

use crate::error::{Error, Result};
use crate::waves::Depth;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The whole model file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BridgeModel {
    /// Water density, gravity and depth (`[environment]`).
    pub environment: Environment,
    /// Geometry and cross-sections of the curved girder (`[girder]`).
    pub girder: Girder,
    /// Boundary conditions at the two girder ends (`[ends]`).
    pub ends: Ends,
    /// Structural damping, Rayleigh or modal (`[damping]`).
    pub damping: Damping,
    /// Properties shared by every pontoon unless a [`PontoonEntry`] overrides them.
    pub pontoon_type: PontoonType,
    /// The pontoons, in file order (the index is the `pontoons.i` of `--set` overrides).
    #[serde(default)]
    pub pontoons: Vec<PontoonEntry>,
    /// Point masses attached to girder nodes (ballast, instruments).
    #[serde(default)]
    pub point_masses: Vec<PointMassEntry>,
    /// Force gauges: box masses with a stiffened girder length.
    #[serde(default)]
    pub gauges: Vec<GaugeEntry>,
    /// Named measurement positions at which responses are reported and measured data are matched.
    pub positions: Vec<PositionEntry>,
    /// Hydrodynamic database options (defaults: single-body, unscaled).
    #[serde(default)]
    pub hydrodynamics: Hydrodynamics,
    /// Frequency grid and sea/loading modifiers (defaults: see [`Analysis`]).
    #[serde(default)]
    pub analysis: Analysis,
}

/// Water and gravity.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Environment {
    /// Water density \[t/m³\].
    pub rho: f64,
    /// Acceleration of gravity \[m/s²\].
    pub g: f64,
    /// Water depth (`"deep"` or `{ finite = h }`).
    pub depth: Depth,
}

/// Horizontally curved girder: a circular arc in the horizontal plane.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Girder {
    /// Horizontal radius of the arc \[m\].
    pub radius: f64,
    /// Arc length between the two ends \[m\].
    pub arc_length: f64,
    /// Height of the girder centre line above the mean water level \[m\].
    pub z: f64,
    /// Side of the centre of curvature: "negative_y" (the middle bulges towards +Y) or "positive_y".
    pub curvature_centre: CurvatureSide,
    /// Target element length \[m\]; nodes are also forced at every pontoon, mass, gauge and position.
    pub element_length: f64,
    /// Modifier on both bending stiffnesses (paper's f_EI).
    pub f_ei: f64,
    /// Modifier on the torsional stiffness GJ.
    #[serde(default = "one")]
    pub f_gj: f64,
    /// Cross-section properties per arc-length segment; together they must cover the arc.
    pub sections: Vec<SectionEntry>,
}

/// Which side of the girder the centre of curvature lies on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CurvatureSide {
    /// The centre of curvature lies on −Y (`"negative_y"`): the middle of the arc bulges towards +Y.
    NegativeY,
    /// The centre of curvature lies on +Y (`"positive_y"`): the middle of the arc bulges towards −Y.
    PositiveY,
}

impl CurvatureSide {
    /// The model-file spelling (`"negative_y"`, `"positive_y"`).
    pub fn key(self) -> &'static str {
        match self {
            CurvatureSide::NegativeY => "negative_y",
            CurvatureSide::PositiveY => "positive_y",
        }
    }
}

/// Girder cross-section over `s_from..s_to`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionEntry {
    /// Arc position where the segment starts \[m\] (from the middle of the bridge, negative towards End 1).
    pub s_from: f64,
    /// Arc position where the segment ends \[m\]; `s_from < s_to`.
    pub s_to: f64,
    /// Mass per length \[t/m\].
    pub mass: f64,
    /// Torsional (polar) mass moment of inertia per length \[t·m²/m\].
    pub torsional_inertia: f64,
    /// Axial stiffness EA \[kN\].
    pub ea: f64,
    /// Weak-axis bending stiffness EI about Y_G (vertical bending) \[kN·m²\].
    pub ei_weak: f64,
    /// Strong-axis bending stiffness EI about Z_G (horizontal bending) \[kN·m²\].
    pub ei_strong: f64,
    /// Torsional stiffness GJ \[kN·m²/rad\].
    pub gj: f64,
}

/// End supports: rotational springs about Y_G and Z_G; torsion about X_G fixed unless
/// `spring_x` gives it a finite spring; translations fixed unless `support_stiffness` gives them
/// a finite spring.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ends {
    /// Rotational spring about Y_G \[kN·m/deg\].
    pub spring_y: f64,
    /// Rotational spring about Z_G \[kN·m/deg\].
    pub spring_z: f64,
    /// Modifier on both springs (paper's f_BC).
    pub f_bc: f64,
    /// Translational stiffness of each end support along the girder axes X_G, Y_G, Z_G at the
    /// end \[kN/m\] (the compliance of the abutment and its force transducer). A component
    /// `inf` is rigid: that translation is constrained, as every translation is when the field
    /// is absent (the paper's "fixed in all translational DOFs"). A finite component is a
    /// spring to ground in 0 < k ≤ [`MAX_SUPPORT_STIFFNESS`]; the end shear is then the spring's
    /// force, read from the end element as before.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_stiffness: Option<[f64; 3]>,
    /// Torsional spring about X_G at each end \[kN·m/deg\] (the torsional compliance of the
    /// abutment and its 6-axis force transducer). Absent or `inf`: torsion is fixed, the paper's
    /// "torsional rotation around the X_G axis is restricted". A finite value is a spring to
    /// ground in 0 < k ≤ [`MAX_SUPPORT_STIFFNESS`]; the end torsional moment MXG is then the
    /// spring's moment. Not scaled by `f_bc`, which the paper defines for the bending springs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spring_x: Option<f64>,
}

/// Largest finite end-support stiffness accepted (`ends.support_stiffness`) \[kN/m\]: 10³–10⁵
/// times the girder's own end-element stiffnesses (EA/L ≈ 5e8, 12EI/L³ ≈ 1e6–1e7 kN/m for
/// 10 m elements), so a spring at the limit is rigid to the solution's accuracy while the
/// stiffness matrix keeps a condition number far from double precision's limit; use `inf` for a
/// rigid support.
pub const MAX_SUPPORT_STIFFNESS: f64 = 1e12;

/// A support spring value is `inf` (rigid) or a stiffness in 0 < k ≤ [`MAX_SUPPORT_STIFFNESS`].
fn is_support_spring(k: f64) -> bool {
    k == f64::INFINITY || (k.is_finite() && k > 0.0 && k <= MAX_SUPPORT_STIFFNESS)
}

impl Ends {
    /// Translational support stiffness of component `k` (0 X_G, 1 Y_G, 2 Z_G) \[kN/m\], `None`
    /// when that translation is rigid (constrained).
    pub fn support(&self, k: usize) -> Option<f64> {
        self.support_stiffness.map(|s| s[k]).filter(|v| v.is_finite())
    }

    /// Torsional end-spring stiffness \[kN·m/rad\], `None` when torsion is fixed.
    pub fn torsion_spring(&self) -> Option<f64> {
        self.spring_x.filter(|v| v.is_finite()).map(|k| k * 180.0 / std::f64::consts::PI)
    }
}

/// Structural damping: either Rayleigh, C = μ M + λ K (girder, point masses, pontoon bodies; K
/// is the elastic stiffness of the girder and end springs, not the hydrostatics), or a constant
/// modal damping ratio ζ on the structural modes (`structural_ratio`, with μ = λ = 0), see
/// [`crate::structure::modal_damping`].
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Damping {
    /// Mass-proportional coefficient μ \[1/s\].
    pub mass_coefficient: f64,
    /// Stiffness-proportional coefficient λ \[s\].
    pub stiffness_coefficient: f64,
    /// Constant damping ratio ζ \[-\] of each of the first `structural_modes` structural modes
    /// (instead of Rayleigh damping: the two coefficients must then be 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structural_ratio: Option<f64>,
    /// Number of structural modes (lowest first) that get `structural_ratio`; higher modes get
    /// no structural damping. Default 60.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structural_modes: Option<usize>,
}

/// Default number of structural modes damped by `damping.structural_ratio`.
pub const DEFAULT_STRUCTURAL_MODES: usize = 60;

/// Properties shared by all pontoons unless overridden per pontoon.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PontoonType {
    /// WAMIT file stem (without .1/.3/.hst), relative to the model file.
    pub hydro: String,
    /// Mass incl. attachment frame, without ballast \[t\].
    pub mass: f64,
    /// Mass moments of inertia about the COG in pontoon axes: [roll (X_P), pitch (Y_P), yaw] \[t·m²\].
    pub inertia: [f64; 3],
    /// Height of the COG above the keel \[m\].
    pub cog_above_keel: f64,
    /// Draft \[m\].
    pub draft: f64,
    /// Displaced mass \[t\].
    pub displacement: f64,
    /// Depth of the centre of buoyancy below the waterline \[m\].
    pub cob_below_waterline: f64,
    /// Heave water-plane stiffness ρ g A_wp \[kN/m\].
    pub heave_stiffness: f64,
    /// Roll water-plane stiffness ρ g I_xx (about X_P) \[kN·m/rad\].
    pub roll_stiffness: f64,
    /// Pitch water-plane stiffness ρ g I_yy (about Y_P) \[kN·m/rad\].
    pub pitch_stiffness: f64,
    /// Viscous drag (paper Eq. 5) in pontoon axes.
    pub drag: DragEntry,
}

/// Morison drag coefficients and reference areas in pontoon axes (x, y, z).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragEntry {
    /// Drag coefficients C_D \[-\] for flow along X_P, Y_P and Z_P.
    pub cd: [f64; 3],
    /// Reference areas \[m²\] for flow along X_P, Y_P and Z_P.
    pub area: [f64; 3],
    /// Where the drag acts: one element at the centre of buoyancy (`"point"`, the paper's
    /// Eq. 5 element) or strips over the bottom and sides (`"strips"`, with moment arms).
    #[serde(default)]
    pub distribution: DragDistribution,
    /// Plan dimensions \[m\]: width along X_P and length along Y_P of the stadium-shaped
    /// pontoon (a rectangle with two half circles on its short sides); needed by `"strips"`.
    #[serde(default)]
    pub plan: Option<[f64; 2]>,
    /// Number of strips across the width (along X_P) and along the length (along Y_P).
    #[serde(default = "default_drag_cells")]
    pub cells: [usize; 2],
}

/// Distribution of the pontoon drag over the hull (see [`DragEntry::distribution`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DragDistribution {
    /// One Morison element per axis at the centre of buoyancy: no moment arm (paper Eq. 5).
    #[default]
    Point,
    /// Bottom cells (heave drag) at the keel and side strips (surge and sway drag) at
    /// mid-draft, each with its share of the reference area, at its own point on the hull.
    Strips,
}

fn default_drag_cells() -> [usize; 2] {
    [3, 6]
}

/// One pontoon, at an arc position under the girder, with optional overrides of the type.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PontoonEntry {
    /// Name used in reports and error messages.
    pub name: String,
    /// Arc position \[m\].
    pub s: f64,
    /// Rotation of X_P from the girder tangent, counter-clockwise \[deg\] (0: X_P along the girder).
    #[serde(default)]
    pub heading_offset: f64,
    /// WAMIT file stem overriding [`PontoonType::hydro`], relative to the model file.
    #[serde(default)]
    pub hydro: Option<String>,
    /// Mass without ballast overriding [`PontoonType::mass`] \[t\].
    #[serde(default)]
    pub mass: Option<f64>,
    /// Moments of inertia about the COG in pontoon axes (roll, pitch, yaw) overriding
    /// [`PontoonType::inertia`] \[t·m²\].
    #[serde(default)]
    pub inertia: Option<[f64; 3]>,
    /// Heave water-plane stiffness overriding [`PontoonType::heave_stiffness`] \[kN/m\].
    #[serde(default)]
    pub heave_stiffness: Option<f64>,
    /// Roll water-plane stiffness overriding [`PontoonType::roll_stiffness`] \[kN·m/rad\].
    #[serde(default)]
    pub roll_stiffness: Option<f64>,
    /// Pitch water-plane stiffness overriding [`PontoonType::pitch_stiffness`] \[kN·m/rad\].
    #[serde(default)]
    pub pitch_stiffness: Option<f64>,
}

/// A point mass (ballast, instrument) rigidly attached to the girder node at `s`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassEntry {
    /// Name used in reports and error messages.
    pub name: String,
    /// Arc position \[m\].
    pub s: f64,
    /// Height of its centre of gravity above the mean water level \[m\].
    pub z: f64,
    /// Mass \[t\].
    pub mass: f64,
    /// Mass moments of inertia about its COG in girder axes \[t·m²\].
    #[serde(default)]
    pub inertia: [f64; 3],
    /// The mass stands on the pontoon at the same arc position (its weight is carried by that
    /// pontoon's buoyancy directly, not by the girder).
    #[serde(default)]
    pub on_pontoon: bool,
}

/// A bending/shear force gauge: a box mass on the girder and a stiffened girder length.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaugeEntry {
    /// Name used in reports and error messages.
    pub name: String,
    /// Arc position of its centre \[m\].
    pub s: f64,
    /// Mass \[t\].
    pub mass: f64,
    /// Box dimensions L (along the girder) × W × H \[m\].
    pub size: [f64; 3],
    /// Multiplier on the girder's bending and torsional stiffness over the gauge length.
    pub stiffness_factor: f64,
}

/// A named measurement position.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PositionEntry {
    /// Name used in reports, CSV headers and measured-data files.
    pub name: String,
    /// Arc position where displacements are measured \[m\].
    pub s: f64,
    /// Arc position where section forces are measured (the force gauge), if any \[m\].
    #[serde(default)]
    pub force_s: Option<f64>,
}

/// How the hydrodynamic interaction between the pontoons is modelled (`hydrodynamics.interaction`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Interaction {
    /// None: every pontoon as an isolated body.
    #[default]
    None,
    /// The coupled multi-body database (`hydrodynamics.coupled`), fixed layout, interpolated in ω.
    Database,
    /// Multiple scattering from the single pontoon's far field (`hydrodynamics.farfield`).
    Scattering,
}

impl Interaction {
    /// Any interaction model on.
    pub fn is_on(self) -> bool {
        self != Interaction::None
    }

    /// The value as written in a model file.
    pub fn as_str(self) -> &'static str {
        match self {
            Interaction::None => "none",
            Interaction::Database => "database",
            Interaction::Scattering => "scattering",
        }
    }
}

impl Serialize for Interaction {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl<'de> Deserialize<'de> for Interaction {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Flag(bool),
            Name(String),
        }
        match Raw::deserialize(d)? {
            Raw::Flag(false) => Ok(Interaction::None),
            Raw::Flag(true) => Ok(Interaction::Database),
            Raw::Name(n) => match n.as_str() {
                "none" => Ok(Interaction::None),
                "database" => Ok(Interaction::Database),
                "scattering" => Ok(Interaction::Scattering),
                other => Err(serde::de::Error::custom(format!(
                    "unknown interaction `{other}`: expected false/\"none\", true/\"database\" or \"scattering\""
                ))),
            },
        }
    }
}

/// Hydrodynamic options.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hydrodynamics {
    /// Inter-pontoon hydrodynamic interaction: `false`/"none" (single bodies, the paper's
    /// assumption), `true`/"database" (the coupled multi-body database `coupled`) or
    /// "scattering" (computed from the single pontoon's far field `farfield` for the model's
    /// layout at every frequency, [`crate::hydro::interaction`]).
    #[serde(default)]
    pub interaction: Interaction,
    /// WAMIT stem of the coupled database, relative to the model file.
    #[serde(default)]
    pub coupled: Option<String>,
    /// Single-pontoon far-field file (JSON, `inputs/hydro/interaction/README.md`) of the
    /// "scattering" interaction, relative to the model file.
    #[serde(default)]
    pub farfield: Option<String>,
    /// Per-DOF multiplier on the pontoons' added mass (surge, sway, heave, roll, pitch, yaw).
    #[serde(default = "ones6")]
    pub added_mass_scale: [f64; 6],
    /// Multiplier on the pontoons' heave water-plane stiffness.
    #[serde(default = "one")]
    pub heave_stiffness_scale: f64,
    /// WAMIT length scale ULEN of the database files \[m\].
    #[serde(default = "one")]
    pub ulen: f64,
    /// The database files are dimensional (t, kN, m, s) rather than WAMIT non-dimensional.
    #[serde(default)]
    pub dimensional: bool,
}

impl Default for Hydrodynamics {
    fn default() -> Self {
        Hydrodynamics {
            interaction: Interaction::None,
            coupled: None,
            farfield: None,
            added_mass_scale: [1.0; 6],
            heave_stiffness_scale: 1.0,
            ulen: 1.0,
            dimensional: false,
        }
    }
}

/// Analysis settings that modify the sea or the loading rather than the structure.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Analysis {
    /// Lowest and highest wave frequency of the analysis grid \[rad/s\].
    #[serde(default = "default_omega_range")]
    pub omega_range: [f64; 2],
    /// Number of frequencies on the grid.
    #[serde(default = "default_n_omega")]
    pub n_omega: usize,
    /// Offset added to every sea state's wave direction \[deg\].
    #[serde(default)]
    pub direction_offset: f64,
    /// Residual short-crestedness of nominally long-crested seas: cos-s exponent (None: none).
    #[serde(default)]
    pub residual_spreading: Option<f64>,
    /// Multiplier on all drag coefficients.
    #[serde(default = "one")]
    pub drag_scale: f64,
    /// Multiplier on the heave (bottom) drag coefficient C_z only: the separation at the flat
    /// bottom's sharp edges, whose strength is the least known of the drag coefficients.
    #[serde(default = "one")]
    pub bottom_drag_scale: f64,
    /// Include the Doppler change of wave number with current (wave–current interaction).
    #[serde(default = "yes")]
    pub current_wave_interaction: bool,
    /// With current (and `current_wave_interaction`): evaluate the pontoons' still-water
    /// excitation transfer functions at the intrinsic frequency σ = ω − k U cos(θ − θc), whose
    /// still-water wave number is the current's k, instead of at the earth-fixed ω
    /// ([`crate::waves::current`]). The Froude–Krylov part is then exact (the incident pressure
    /// depends on k only); the forward-speed terms of the diffraction problem are still left out.
    /// Default true: the seakeeping practice of evaluating zero-speed excitation at the wave's
    /// frequency relative to the water; false is the excitation at ω, as before December 2026.
    #[serde(default = "yes")]
    pub current_excitation_at_intrinsic: bool,
}

impl Analysis {
    /// The frequency \[rad/s\] at which the pontoons' still-water excitation of a wave component
    /// of earth-fixed frequency ω and intrinsic frequency σ is evaluated: σ with
    /// `current_excitation_at_intrinsic`, else ω (they are equal without current).
    pub fn excitation_frequency(&self, omega: f64, sigma: f64) -> f64 {
        if self.current_excitation_at_intrinsic { sigma } else { omega }
    }
}

impl Default for Analysis {
    fn default() -> Self {
        Analysis {
            omega_range: default_omega_range(),
            n_omega: default_n_omega(),
            direction_offset: 0.0,
            residual_spreading: None,
            drag_scale: 1.0,
            bottom_drag_scale: 1.0,
            current_wave_interaction: true,
            current_excitation_at_intrinsic: true,
        }
    }
}

fn one() -> f64 {
    1.0
}
fn yes() -> bool {
    true
}
fn ones6() -> [f64; 6] {
    [1.0; 6]
}
fn default_omega_range() -> [f64; 2] {
    [0.1, 3.0]
}
fn default_n_omega() -> usize {
    300
}

/// A loaded model with the file it came from (for error messages and relative paths).
#[derive(Debug, Clone)]
pub struct ModelFile {
    /// Path the model was read from; relative paths inside the model are resolved against its
    /// directory (see [`ModelFile::resolve`]).
    pub path: PathBuf,
    /// The parsed model, with `--set` overrides applied and validated.
    pub model: BridgeModel,
}

impl ModelFile {
    /// Reads a model file, applies `--set` overrides and validates it.
    pub fn load(path: &Path, overrides: &[String]) -> Result<ModelFile> {
        let text = limits::read_text(path)?;
        let file = path.display().to_string();
        let mut table: toml::Table =
            text.parse().map_err(|e: toml::de::Error| Error::input(&file, "(syntax)", e.to_string()))?;
        for ov in overrides {
            apply_override(&mut table, ov).map_err(|m| Error::input(&file, ov, m))?;
        }
        let model: BridgeModel = toml::Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| Error::input(&file, "(schema)", e.message().to_string()))?;
        model.validate(&file)?;
        Ok(ModelFile { path: path.to_path_buf(), model })
    }

    /// Resolves a path written in the model file relative to the file's directory.
    pub fn resolve(&self, rel: &str) -> PathBuf {
        let p = Path::new(rel);
        if p.is_absolute() { p.to_path_buf() } else { self.path.parent().unwrap_or(Path::new(".")).join(p) }
    }
}

/// Sets `a.b.3.c = value` in a TOML table; the value is parsed as a TOML literal if possible,
/// otherwise taken as a string. The key must already exist unless its parent is a table.
pub fn apply_override(table: &mut toml::Table, assignment: &str) -> std::result::Result<(), String> {
    let (key, raw) = assignment.split_once('=').ok_or("expected KEY=VALUE")?;
    let value = parse_literal(raw.trim());
    let parts: Vec<&str> = key.trim().split('.').collect();
    let mut cur: &mut toml::Value =
        table.entry(parts[0].to_string()).or_insert_with(|| toml::Value::Table(toml::Table::new()));
    for part in &parts[1..] {
        cur = match cur {
            toml::Value::Table(t) => t.entry(part.to_string()).or_insert(toml::Value::Boolean(false)),
            toml::Value::Array(a) => {
                let i: usize = part.parse().map_err(|_| format!("`{part}` is not an array index"))?;
                let n = a.len();
                a.get_mut(i).ok_or(format!("index {i} out of range (array has {n} elements)"))?
            }
            _ => return Err(format!("`{part}`: parent is not a table or array")),
        };
    }
    *cur = value;
    Ok(())
}

fn parse_literal(raw: &str) -> toml::Value {
    let wrapped = format!("v = {raw}");
    match wrapped.parse::<toml::Table>() {
        Ok(mut t) => t.remove("v").unwrap_or(toml::Value::String(raw.to_string())),
        Err(_) => toml::Value::String(raw.to_string()),
    }
}

fn check(ok: bool, file: &str, field: impl Into<String>, msg: &str) -> Result<()> {
    if ok { Ok(()) } else { Err(Error::input(file, field, msg)) }
}

/// Largest magnitude of any physical number of a model file, in its units (kN, t, m, s): far
/// above every real value (the girder's EA is 5.5e9 kN), and small enough that products of a few
/// of them (a stiffness times a scale factor, a mass times a squared lever arm) stay finite. A
/// larger number is a typo; 1e300 would overflow into infinities and a singular system.
pub const MAX_MAGNITUDE: f64 = 1e15;

fn positive(v: f64, file: &str, field: &str) -> Result<()> {
    check(
        v.is_finite() && v > 0.0 && v <= MAX_MAGNITUDE,
        file,
        field,
        &format!("must be a finite positive number up to 1e15, got {}", crate::error::shown(v)),
    )
}

fn non_negative(v: f64, file: &str, field: &str) -> Result<()> {
    check(
        (0.0..=MAX_MAGNITUDE).contains(&v),
        file,
        field,
        &format!("must be finite, non-negative and at most 1e15, got {}", crate::error::shown(v)),
    )
}

/// Largest magnitude of a height or vertical offset \[m\] (`girder.z`, a point mass's `z`, a
/// pontoon's centre of gravity): ten kilometres, beyond any floating structure's; a larger
/// number is a typo, and its square in a moment of inertia would swamp the mass matrix.
pub const MAX_HEIGHT: f64 = 1e4;

fn height(v: f64, file: &str, field: &str) -> Result<()> {
    check(
        v.is_finite() && v.abs() <= MAX_HEIGHT,
        file,
        field,
        &format!("must be a finite height within ±1e4 m, got {}", crate::error::shown(v)),
    )
}

impl BridgeModel {
    /// Half the arc length: the ends sit at s = ±half_length.
    pub fn half_length(&self) -> f64 {
        0.5 * self.girder.arc_length
    }

    /// Checks physical validity; every message names the file and the field.
    pub fn validate(&self, file: &str) -> Result<()> {
        let e = &self.environment;
        positive(e.rho, file, "environment.rho")?;
        positive(e.g, file, "environment.g")?;
        if let Depth::Finite(h) = e.depth {
            positive(h, file, "environment.depth.finite")?;
        }
        let gd = &self.girder;
        positive(gd.radius, file, "girder.radius")?;
        positive(gd.arc_length, file, "girder.arc_length")?;
        height(gd.z, file, "girder.z")?;
        positive(gd.element_length, file, "girder.element_length")?;
        self.validate_sizes(file)?;
        positive(gd.f_ei, file, "girder.f_ei")?;
        positive(gd.f_gj, file, "girder.f_gj")?;
        check(
            gd.arc_length / gd.radius < std::f64::consts::PI,
            file,
            "girder.arc_length",
            "arc must subtend less than 180 degrees",
        )?;
        self.validate_sections(file)?;
        let ends = &self.ends;
        non_negative(ends.spring_y, file, "ends.spring_y")?;
        non_negative(ends.spring_z, file, "ends.spring_z")?;
        positive(ends.f_bc, file, "ends.f_bc")?;
        if let Some(ks) = ends.support_stiffness {
            for (i, k) in ks.iter().enumerate() {
                check(
                    is_support_spring(*k),
                    file,
                    format!("ends.support_stiffness.{i}"),
                    &format!(
                        "must be a stiffness in kN/m with 0 < k <= {MAX_SUPPORT_STIFFNESS:e}, or inf for a rigid support, got {k}"
                    ),
                )?;
            }
        }
        if let Some(k) = ends.spring_x {
            check(
                is_support_spring(k),
                file,
                "ends.spring_x",
                &format!(
                    "must be a torsional stiffness in kN·m/deg with 0 < k <= {MAX_SUPPORT_STIFFNESS:e}, or inf for fixed torsion, got {k}"
                ),
            )?;
        }
        non_negative(self.damping.mass_coefficient, file, "damping.mass_coefficient")?;
        non_negative(self.damping.stiffness_coefficient, file, "damping.stiffness_coefficient")?;
        self.validate_modal_damping(file)?;
        self.validate_pontoons(file)?;
        self.validate_masses(file)?;
        self.validate_analysis(file)
    }

    /// Counts that set the size of the problem, against [`limits`] (before anything is built).
    fn validate_sizes(&self, file: &str) -> Result<()> {
        let gd = &self.girder;
        let elements = (gd.arc_length / gd.element_length).ceil();
        let forced = self.pontoons.len() + self.point_masses.len() + 2 * self.gauges.len() + 2 * self.positions.len();
        let nodes = if elements.is_finite() { elements + 1.0 + forced as f64 } else { f64::INFINITY };
        check(
            nodes <= limits::MAX_NODES as f64,
            file,
            "girder.element_length",
            &format!(
                "{} m on a {} m arc gives about {nodes:.3e} girder nodes, more than the limit of {} (floatbridge::model::limits)",
                gd.element_length,
                gd.arc_length,
                limits::MAX_NODES
            ),
        )?;
        for (field, n) in [
            ("pontoons", self.pontoons.len()),
            ("point_masses", self.point_masses.len()),
            ("gauges", self.gauges.len()),
            ("positions", self.positions.len()),
            ("girder.sections", gd.sections.len()),
        ] {
            limits::count(n, limits::MAX_ITEMS, "entries").map_err(|m| Error::input(file, field, m))?;
        }
        Ok(())
    }

    fn validate_modal_damping(&self, file: &str) -> Result<()> {
        let d = &self.damping;
        if let Some(z) = d.structural_ratio {
            check(
                z.is_finite() && (0.0..1.0).contains(&z),
                file,
                "damping.structural_ratio",
                &format!("must be a damping ratio in [0, 1), got {z}"),
            )?;
            check(
                d.mass_coefficient == 0.0 && d.stiffness_coefficient == 0.0,
                file,
                "damping.structural_ratio",
                "is an alternative to Rayleigh damping: set damping.mass_coefficient and damping.stiffness_coefficient to 0",
            )?;
        }
        if let Some(n) = d.structural_modes {
            check(d.structural_ratio.is_some(), file, "damping.structural_modes", "needs damping.structural_ratio")?;
            check(n >= 1, file, "damping.structural_modes", "must be at least 1")?;
            limits::count(n, limits::MAX_MODES, "structural modes")
                .map_err(|m| Error::input(file, "damping.structural_modes", m))?;
        }
        Ok(())
    }

    fn on_arc(&self, s: f64) -> bool {
        s.is_finite() && s.abs() <= self.half_length() + 1e-9
    }

    fn validate_sections(&self, file: &str) -> Result<()> {
        let h = self.half_length();
        check(!self.girder.sections.is_empty(), file, "girder.sections", "at least one section is required")?;
        let mut sec: Vec<&SectionEntry> = self.girder.sections.iter().collect();
        sec.sort_by(|a, b| a.s_from.total_cmp(&b.s_from));
        let mut reach = -h;
        for (i, s) in self.girder.sections.iter().enumerate() {
            let f = |n: &str| format!("girder.sections.{i}.{n}");
            positive(s.mass, file, &f("mass"))?;
            non_negative(s.torsional_inertia, file, &f("torsional_inertia"))?;
            positive(s.ea, file, &f("ea"))?;
            positive(s.ei_weak, file, &f("ei_weak"))?;
            positive(s.ei_strong, file, &f("ei_strong"))?;
            positive(s.gj, file, &f("gj"))?;
            check(s.s_to > s.s_from, file, f("s_to"), "must exceed s_from")?;
        }
        for s in sec {
            check(
                (s.s_from - reach).abs() < 1e-6,
                file,
                "girder.sections",
                &format!(
                    "sections must cover the arc from {:.3} to {:.3} m without gaps or overlaps (gap/overlap at s = {:.3})",
                    -h, h, reach
                ),
            )?;
            reach = s.s_to;
        }
        check(
            (reach - h).abs() < 1e-6,
            file,
            "girder.sections",
            &format!("sections end at {reach:.3} m, the arc ends at {h:.3} m"),
        )
    }

    fn validate_drag_strips(&self, file: &str) -> Result<()> {
        let d = &self.pontoon_type.drag;
        for (k, &n) in d.cells.iter().enumerate() {
            check(
                (1..=limits::MAX_DRAG_CELLS).contains(&n),
                file,
                format!("pontoon_type.drag.cells.{k}"),
                &format!("must be 1..={}", limits::MAX_DRAG_CELLS),
            )?;
        }
        match (d.distribution, d.plan) {
            (DragDistribution::Strips, None) => Err(Error::input(
                file,
                "pontoon_type.drag.plan",
                "distribution = \"strips\" needs the plan dimensions [width, length] in m",
            )),
            (_, Some([w, l])) => {
                positive(w, file, "pontoon_type.drag.plan.0")?;
                positive(l, file, "pontoon_type.drag.plan.1")?;
                check(l >= w, file, "pontoon_type.drag.plan", "the length (along Y_P) must be at least the width")
            }
            _ => Ok(()),
        }
    }

    fn validate_pontoons(&self, file: &str) -> Result<()> {
        let t = &self.pontoon_type;
        positive(t.mass, file, "pontoon_type.mass")?;
        for (i, v) in t.inertia.iter().enumerate() {
            positive(*v, file, &format!("pontoon_type.inertia.{i}"))?;
        }
        positive(t.draft, file, "pontoon_type.draft")?;
        positive(t.displacement, file, "pontoon_type.displacement")?;
        non_negative(t.cob_below_waterline, file, "pontoon_type.cob_below_waterline")?;
        height(t.cog_above_keel, file, "pontoon_type.cog_above_keel")?;
        positive(t.heave_stiffness, file, "pontoon_type.heave_stiffness")?;
        positive(t.roll_stiffness, file, "pontoon_type.roll_stiffness")?;
        positive(t.pitch_stiffness, file, "pontoon_type.pitch_stiffness")?;
        for k in 0..3 {
            non_negative(t.drag.cd[k], file, &format!("pontoon_type.drag.cd.{k}"))?;
            non_negative(t.drag.area[k], file, &format!("pontoon_type.drag.area.{k}"))?;
        }
        self.validate_drag_strips(file)?;
        for (i, p) in self.pontoons.iter().enumerate() {
            let f = |n: &str| format!("pontoons.{i}.{n}");
            check(
                self.on_arc(p.s),
                file,
                f("s"),
                &format!("pontoon `{}` at s = {} m lies outside the arc (±{:.3} m)", p.name, p.s, self.half_length()),
            )?;
            check(
                args::is_angle(p.heading_offset),
                file,
                f("heading_offset"),
                "must be a finite angle in [-360, 360] deg",
            )?;
            if let Some(m) = p.mass {
                positive(m, file, &f("mass"))?;
            }
            if let Some(i3) = p.inertia {
                for (k, v) in i3.iter().enumerate() {
                    positive(*v, file, &format!("pontoons.{i}.inertia.{k}"))?;
                }
            }
            for (n, v) in [
                ("heave_stiffness", p.heave_stiffness),
                ("roll_stiffness", p.roll_stiffness),
                ("pitch_stiffness", p.pitch_stiffness),
            ] {
                if let Some(v) = v {
                    positive(v, file, &f(n))?;
                }
            }
        }
        let h = &self.hydrodynamics;
        for (k, v) in h.added_mass_scale.iter().enumerate() {
            non_negative(*v, file, &format!("hydrodynamics.added_mass_scale.{k}"))?;
        }
        positive(h.heave_stiffness_scale, file, "hydrodynamics.heave_stiffness_scale")?;
        positive(h.ulen, file, "hydrodynamics.ulen")?;
        check(
            h.interaction != Interaction::Database || h.coupled.is_some(),
            file,
            "hydrodynamics.coupled",
            "interaction = true (\"database\") needs the coupled database stem",
        )?;
        check(
            h.interaction != Interaction::Scattering || h.farfield.is_some(),
            file,
            "hydrodynamics.farfield",
            "interaction = \"scattering\" needs the single-pontoon far-field file",
        )
    }

    fn validate_masses(&self, file: &str) -> Result<()> {
        for (i, m) in self.point_masses.iter().enumerate() {
            let f = |n: &str| format!("point_masses.{i}.{n}");
            check(self.on_arc(m.s), file, f("s"), &format!("`{}` at s = {} m lies outside the arc", m.name, m.s))?;
            positive(m.mass, file, &f("mass"))?;
            height(m.z, file, &f("z"))?;
            for (k, v) in m.inertia.iter().enumerate() {
                non_negative(*v, file, &format!("point_masses.{i}.inertia.{k}"))?;
            }
            check(
                !m.on_pontoon || self.pontoons.iter().any(|p| (p.s - m.s).abs() < 0.05),
                file,
                f("on_pontoon"),
                &format!("`{}` is marked on_pontoon but no pontoon is at s = {} m", m.name, m.s),
            )?;
        }
        for (i, g) in self.gauges.iter().enumerate() {
            let f = |n: &str| format!("gauges.{i}.{n}");
            check(
                self.on_arc(g.s - 0.5 * g.size[0]) && self.on_arc(g.s + 0.5 * g.size[0]),
                file,
                f("s"),
                &format!("gauge `{}` does not fit on the arc", g.name),
            )?;
            positive(g.mass, file, &f("mass"))?;
            positive(g.stiffness_factor, file, &f("stiffness_factor"))?;
            for (k, v) in g.size.iter().enumerate() {
                positive(*v, file, &format!("gauges.{i}.size.{k}"))?;
            }
        }
        for (i, p) in self.positions.iter().enumerate() {
            check(
                self.on_arc(p.s),
                file,
                format!("positions.{i}.s"),
                &format!("position `{}` lies outside the arc", p.name),
            )?;
            if let Some(fs) = p.force_s {
                check(
                    self.on_arc(fs),
                    file,
                    format!("positions.{i}.force_s"),
                    &format!("position `{}` force gauge lies outside the arc", p.name),
                )?;
            }
        }
        Ok(())
    }

    fn validate_analysis(&self, file: &str) -> Result<()> {
        let a = &self.analysis;
        check(
            a.omega_range[0] > 0.0 && a.omega_range[1] > a.omega_range[0] && a.omega_range[1].is_finite(),
            file,
            "analysis.omega_range",
            "must be [low, high] with 0 < low < high",
        )?;
        check(a.n_omega >= 2, file, "analysis.n_omega", "must be at least 2")?;
        limits::count(a.n_omega, limits::MAX_N_OMEGA, "frequencies of the analysis grid")
            .map_err(|m| Error::input(file, "analysis.n_omega", m))?;
        check(
            args::is_angle(a.direction_offset),
            file,
            "analysis.direction_offset",
            "must be a finite angle in [-360, 360] deg",
        )?;
        if let Some(s) = a.residual_spreading {
            positive(s, file, "analysis.residual_spreading")?;
        }
        non_negative(a.drag_scale, file, "analysis.drag_scale")?;
        non_negative(a.bottom_drag_scale, file, "analysis.bottom_drag_scale")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_set_nested_and_indexed_fields() {
        let mut t: toml::Table = "[a]\nb = 1.0\n[[c]]\nd = 2\n[[c]]\nd = 3\n".parse().unwrap();
        apply_override(&mut t, "a.b=1.16").unwrap();
        apply_override(&mut t, "c.1.d=7").unwrap();
        apply_override(&mut t, "a.name=hello").unwrap();
        assert_eq!(t["a"]["b"].as_float(), Some(1.16));
        assert_eq!(t["c"][1]["d"].as_integer(), Some(7));
        assert_eq!(t["a"]["name"].as_str(), Some("hello"));
        assert!(apply_override(&mut t, "c.5.d=1").is_err());
        assert!(apply_override(&mut t, "nokey").is_err());
    }
}
