//! Option structs of the [`Analysis`](super::Analysis) front door. Every field has a default that
//! reproduces what the CLI does without flags. Units: periods in s, directions in degrees
//! (propagation, counter-clockwise from global +X), frequencies in rad/s.

use crate::frequency::response::{self, Response};
use crate::statistics::sea_response::DragOptions;
use crate::structure::Bridge;
use crate::timedomain::bridge::driver::RunConfig;
use crate::timedomain::bridge::reduced::ReductionOptions;
use crate::timedomain::verify::SeaStateRun;

/// Which response quantities an analysis evaluates.
#[derive(Debug, Clone, Default)]
pub enum Responses {
    /// The paper's quantities (Fig. 6 layout): displacements and rotations at Pos1–Pos5 and the
    /// section forces at the ends and the gauges of Pos1, 3, 5.
    #[default]
    Standard,
    /// Every DOF of every node.
    AllDofs,
    /// The six displacements/rotations of one node.
    Node(usize),
    /// A list built by the caller (e.g. with [`crate::frequency::response::section_force`]).
    Custom(Vec<Response>),
}

impl Responses {
    /// The response list for `bridge`.
    pub fn resolve(&self, bridge: &Bridge) -> Vec<Response> {
        match self {
            Responses::Standard => response::standard_set(bridge),
            Responses::AllDofs => response::all_dofs(bridge),
            Responses::Node(n) => response::at_node(bridge, *n),
            Responses::Custom(list) => list.clone(),
        }
    }
}

/// Options of [`Analysis::raos`](super::Analysis::raos).
#[derive(Debug, Clone)]
pub struct RaoOptions {
    /// Wave periods \[s\] (ascending or not; each is solved).
    pub periods: Vec<f64>,
    /// Wave directions \[deg\]; the model's direction offset is added.
    pub directions_deg: Vec<f64>,
    /// Quantities to evaluate.
    pub responses: Responses,
}

impl Default for RaoOptions {
    /// The CLI's defaults: periods 3–16 s every 0.02 s, the paper's two directions −90° and −67.5°.
    fn default() -> Self {
        let periods = (0..=650).map(|i| 3.0 + 0.02 * i as f64).collect();
        RaoOptions { periods, directions_deg: vec![-90.0, -67.5], responses: Responses::Standard }
    }
}

/// Options of [`Analysis::sea_response`](super::Analysis::sea_response) and
/// [`Analysis::sweep`](super::Analysis::sweep).
#[derive(Debug, Clone, Default)]
pub struct SeaOptions {
    /// Offset added to the sea state's main direction \[deg\].
    pub direction_offset_deg: f64,
    /// Drag linearisation (on by default, as in the paper).
    pub drag: DragOptions,
    /// Frequency grid [rad/s]; `None`: the model's `analysis` grid.
    pub omegas: Option<Vec<f64>>,
    /// Quantities to evaluate.
    pub responses: Responses,
}

/// Options of [`Analysis::modes`](super::Analysis::modes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModeOptions {
    /// Number of modes, in period order.
    pub n_modes: usize,
    /// Added mass at each mode's own frequency (true) or A∞ (false).
    pub frequency_dependent: bool,
}

impl Default for ModeOptions {
    fn default() -> Self {
        ModeOptions { n_modes: 20, frequency_dependent: true }
    }
}

/// Options of [`Analysis::time_domain`](super::Analysis::time_domain): the reduced model and the
/// time stepping of its simulations.
#[derive(Debug, Clone, Default)]
pub struct TimeDomainOptions {
    /// Modal reduction and radiation-memory fit.
    pub reduction: ReductionOptions,
    /// Time step, lead-in, duration, ramp and output step. The duration is replaced by the
    /// check's own default where a check says so.
    pub run: RunConfig,
    /// Phases, amplitudes, offset and drag of sea-state simulations.
    pub sea: SeaStateRun,
}
