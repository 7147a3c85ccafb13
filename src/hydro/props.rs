//! Geometric and hydrostatic properties of one pontoon (`pontoon_props.toml`, written next to
//! the hydrodynamic database by its generator), in pontoon axes (origin at the water-plane
//! centre, z up). Every value may carry a `<name>_source` provenance string.

use std::path::Path;

use serde::Deserialize;

use crate::error::{Error, Result};

/// Pontoon water-plane and displacement properties [m, t/m³, m/s²].
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PontoonProps {
    /// Draft \[m\].
    pub draft_m: f64,
    /// Submerged volume \[m³\].
    pub volume_m3: f64,
    /// Height of the centre of buoyancy relative to the mean water level \[m\] (negative).
    pub z_cob_m: f64,
    /// Water-plane area \[m²\].
    pub waterplane_area_m2: f64,
    /// ∫ y² dA over the water plane (roll, about x) \[m⁴\].
    pub ixx_wp_m4: f64,
    /// ∫ x² dA over the water plane (pitch, about y) \[m⁴\].
    pub iyy_wp_m4: f64,
    /// Water density [t/m³].
    pub rho: f64,
    /// Gravity [m/s²].
    pub g: f64,
    /// Displacement ρ·volume \[t\].
    pub displacement_t: f64,
    /// Provenance of `draft_m` (where the value comes from), if given.
    pub draft_source: Option<String>,
    /// Provenance of `volume_m3` (where the value comes from), if given.
    pub volume_source: Option<String>,
    /// Provenance of `z_cob_m` (where the value comes from), if given.
    pub z_cob_source: Option<String>,
    /// Provenance of `waterplane_area_m2` (where the value comes from), if given.
    pub waterplane_area_source: Option<String>,
    /// Provenance of `ixx_wp_m4` (where the value comes from), if given.
    pub ixx_wp_source: Option<String>,
    /// Provenance of `iyy_wp_m4` (where the value comes from), if given.
    pub iyy_wp_source: Option<String>,
    /// Provenance of `rho` (where the value comes from), if given.
    pub rho_source: Option<String>,
    /// Provenance of `g` (where the value comes from), if given.
    pub g_source: Option<String>,
    /// Provenance of `displacement_t` (where the value comes from), if given.
    pub displacement_source: Option<String>,
}

impl PontoonProps {
    /// Reads and checks a properties file (all sizes positive, z_cob ≤ 0).
    pub fn read(path: &Path) -> Result<Self> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let p: PontoonProps = toml::from_str(&text).map_err(|e| Error::input(&file, "(file)", e.to_string()))?;
        let positive = [
            (p.draft_m, "draft_m"),
            (p.volume_m3, "volume_m3"),
            (p.waterplane_area_m2, "waterplane_area_m2"),
            (p.ixx_wp_m4, "ixx_wp_m4"),
            (p.iyy_wp_m4, "iyy_wp_m4"),
            (p.rho, "rho"),
            (p.g, "g"),
            (p.displacement_t, "displacement_t"),
        ];
        for (v, name) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::input(&file, name, format!("{v} must be finite and > 0")));
            }
        }
        if !(p.z_cob_m.is_finite() && p.z_cob_m <= 0.0) {
            return Err(Error::input(&file, "z_cob_m", format!("{} must be <= 0 (below the water line)", p.z_cob_m)));
        }
        Ok(p)
    }

    /// Heave water-plane stiffness ρ g A_wp [kN/m].
    pub fn heave_stiffness(&self) -> f64 {
        self.rho * self.g * self.waterplane_area_m2
    }

    /// Roll water-plane stiffness ρ g I_xx [kN·m/rad] (without the ρ g ∇ z_B − m g z_G terms).
    pub fn roll_stiffness(&self) -> f64 {
        self.rho * self.g * self.ixx_wp_m4
    }

    /// Pitch water-plane stiffness ρ g I_yy [kN·m/rad].
    pub fn pitch_stiffness(&self) -> f64 {
        self.rho * self.g * self.iyy_wp_m4
    }
}
