//! Loads on the pontoon bodies of the reduced bridge during a simulation: the synthesised wave
//! excitation and the pontoons' viscous drag (paper Eq. 5), quadratic in the relative velocity
//! (with current) or the frequency domain's linearisation.

use nalgebra::Vector3;

use super::reduced::{DragPoint, ReducedBridge};
use super::synthesis::WaveRecord;
use crate::error::{Error, Result};
use crate::statistics::sea_response::DragState;
use crate::timedomain::core::newmark::BodyLoads;

/// Viscous drag of the pontoons in a simulation.
#[derive(Debug, Clone)]
pub enum DragModel {
    /// No drag.
    Off,
    /// Quadratic drag on the relative velocity (paper Eq. 5).
    Nonlinear,
    /// The frequency domain's linearisation: damping b_j and mean force F̄_j per drag element
    /// and pontoon axis.
    Linearised(Vec<DragState>),
}

/// Wave excitation and drag on the pontoon bodies, for
/// [`Simulator::run`](crate::timedomain::core::newmark::Simulator::run).
pub struct BridgeLoads<'a> {
    waves: &'a WaveRecord,
    drag: &'a [DragPoint],
    model: DragModel,
    current: Vec<[f64; 3]>,
    /// Water velocity at the drag elements (3 per element) at time `velocity_time`.
    velocity: Vec<f64>,
    velocity_time: f64,
}

impl<'a> BridgeLoads<'a> {
    /// Loads of `waves` with drag `model` and the mean current per drag point (pontoon axes).
    pub fn new(
        model_bridge: &'a ReducedBridge,
        waves: &'a WaveRecord,
        drag: DragModel,
        current: Vec<[f64; 3]>,
    ) -> Result<Self> {
        let np = model_bridge.drag.len();
        if current.len() != np || waves.n_drag() != np {
            return Err(Error::input(
                "bridge loads",
                "drag elements",
                format!("current and waves must cover {np} drag elements"),
            ));
        }
        if let DragModel::Linearised(s) = &drag
            && s.len() != np
        {
            return Err(Error::input(
                "bridge loads",
                "linearised drag",
                format!("needs {np} drag-element states, got {}", s.len()),
            ));
        }
        Ok(Self {
            waves,
            drag: &model_bridge.drag,
            model: drag,
            current,
            velocity: vec![0.0; 3 * np],
            velocity_time: f64::NAN,
        })
    }
}

impl BridgeLoads<'_> {
    /// Incident wave elevation at the global origin at time `t` \[m\].
    pub fn elevation(&self, t: f64) -> f64 {
        self.waves.elevation(t)
    }
}

impl BodyLoads for BridgeLoads<'_> {
    fn excitation(&mut self, t: f64, out: &mut [f64]) {
        self.waves.force(t, out);
    }

    fn has_nonlinear(&self) -> bool {
        !matches!(self.model, DragModel::Off)
    }

    fn nonlinear(&mut self, t: f64, ramp: f64, v_body: &[f64], out: &mut [f64]) {
        if self.velocity_time != t {
            self.waves.velocity(t, &mut self.velocity);
            self.velocity_time = t;
        }
        out.fill(0.0);
        for (p, d) in self.drag.iter().enumerate() {
            let b = 6 * d.pontoon;
            let vb = nalgebra::Vector6::from_column_slice(&v_body[b..b + 6]);
            let v = d.velocity_map * vb;
            let mut f = Vector3::zeros();
            for j in 0..3 {
                let uw = ramp * self.velocity[3 * p + j];
                f[j] = match &self.model {
                    DragModel::Off => 0.0,
                    DragModel::Nonlinear => {
                        let ur = ramp * self.current[p][j] + uw - v[j];
                        d.coeff[j] * ur * ur.abs()
                    }
                    DragModel::Linearised(s) => ramp * s[p].mean_force[j] + s[p].damping[j] * (uw - v[j]),
                };
            }
            let fb = d.velocity_map.transpose() * f;
            out[b..b + 6].iter_mut().zip(fb.iter()).for_each(|(o, x)| *o += x);
        }
    }
}
