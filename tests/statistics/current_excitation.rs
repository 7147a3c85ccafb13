//! The pontoons' excitation in a current (`analysis.current_excitation_at_intrinsic`): with it,
//! each wave component of earth-fixed frequency ω is loaded by the still-water excitation of the
//! same wave number k, i.e. at the intrinsic frequency σ = ω − kU cos(θ − θc); without it, at ω.
//! Checked against a response built from the public parts (transfer functions per unit pontoon
//! force, the database's excitation, the Doppler dispersion relation), without drag so that no
//! linearisation enters; and without current the option changes nothing.

use crate::support::common;

use floatbridge::C64;
use floatbridge::error::Result;
use floatbridge::frequency::response;
use floatbridge::frequency::solve::DirectionalExcitation;
use floatbridge::hydro::PontoonHydro;
use floatbridge::statistics::sea_response::{self, DragOptions, SeaResponse};
use floatbridge::structure::Bridge;
use floatbridge::waves::{SeaState, SeaStates, SpreadingSpec, intrinsic_frequency, wave_number_in_current};
use nalgebra::DMatrix;

fn sea(case: &str) -> SeaState {
    let s = SeaStates::load(common::default_model_path().parent().unwrap().join("seastates.toml")).unwrap();
    s.case(case).unwrap().clone()
}

fn omegas() -> Vec<f64> {
    (0..120).map(|i| 0.3 + 1.7 * i as f64 / 119.0).collect()
}

fn analyse(b: &Bridge, h: &PontoonHydro, sea: &SeaState, drag: bool) -> SeaResponse {
    let opts = DragOptions { enabled: drag, ..DragOptions::default() };
    sea_response::analyse(b, h, &response::standard_set(b), sea, &omegas(), 0.0, &opts).unwrap()
}

/// The excitation of the sea's directions in a current, X(ω_x, θ, k) with ω_x = σ(θ) or ω.
struct InCurrent<'a> {
    hydro: &'a PontoonHydro,
    sea: &'a SeaState,
    theta: Vec<f64>,
    at_intrinsic: bool,
    env: floatbridge::model::Environment,
}

impl DirectionalExcitation for InCurrent<'_> {
    fn directions(&self) -> &[f64] {
        &self.theta
    }

    fn fill(&self, omega: f64, out: &mut DMatrix<C64>) -> Result<()> {
        for (j, &th) in self.theta.iter().enumerate() {
            let ua = self.sea.current.unwrap().along(th);
            let k = wave_number_in_current(omega, ua, self.env.depth, self.env.g)?;
            let w = if self.at_intrinsic { intrinsic_frequency(omega, k, ua) } else { omega };
            out.set_column(j, &self.hydro.excitation(w, th, k)?);
        }
        Ok(())
    }
}

fn rebuilt(b: &Bridge, r: &SeaResponse, h: &PontoonHydro, sea: &SeaState, at_intrinsic: bool) -> Vec<Vec<f64>> {
    let theta = r.directions.iter().map(|d| d.theta).collect();
    let env = b.model().environment.clone();
    let tf = r.transfer.for_directions(&InCurrent { hydro: h, sea, theta, at_intrinsic, env }).unwrap();
    let weight = |v: &DMatrix<C64>, j: usize| -> f64 {
        r.directions.iter().enumerate().map(|(d, dw)| dw.weight * v[(j, d)].norm_sqr()).sum()
    };
    (0..r.responses.len())
        .map(|j| tf.values.iter().zip(&r.wave_spectrum).map(|(v, s)| weight(v, j) * s).collect())
        .collect()
}

fn max_rel(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    let mut worst = 0.0f64;
    for (x, y) in a.iter().zip(b) {
        let scale = x.iter().cloned().fold(0.0, f64::max);
        for (p, q) in x.iter().zip(y) {
            worst = worst.max((p - q).abs() / scale);
        }
    }
    worst
}

#[test]
fn in_a_current_the_excitation_is_the_still_water_one_of_the_same_wave_number() {
    let sea = sea("533");
    assert!(sea.current.is_some() && sea.spreading.is_none());
    for at_intrinsic in [true, false] {
        let b = common::default_bridge(&[&format!("analysis.current_excitation_at_intrinsic={at_intrinsic}")]);
        let h = PontoonHydro::load(&b).unwrap();
        let r = analyse(&b, &h, &sea, false);
        let own = rebuilt(&b, &r, &h, &sea, at_intrinsic);
        let other = rebuilt(&b, &r, &h, &sea, !at_intrinsic);
        let (d_own, d_other) = (max_rel(&r.spectra, &own), max_rel(&r.spectra, &other));
        eprintln!("at σ = {at_intrinsic}: rebuilt {d_own:.2e}, the other choice {d_other:.3}");
        assert!(d_own < 1e-9, "spectra differ from |Z X|² S by {d_own:.2e} of their peak");
        // The choice matters: a 0.92 m/s current changes k by up to ~25 % in the wave band.
        assert!(d_other > 0.05, "the other choice differs by only {d_other}");
    }
}

/// In a short-crested sea each direction meets the current at its own angle, so each has its own σ.
#[test]
fn in_a_short_crested_sea_each_direction_takes_its_own_intrinsic_frequency() {
    let mut sea = sea("533");
    sea.spreading = Some(SpreadingSpec { s: 2.0, n_directions: 11 });
    let b = common::default_bridge(&[]);
    let h = PontoonHydro::load(&b).unwrap();
    let r = analyse(&b, &h, &sea, false);
    assert_eq!(r.directions.len(), 11);
    let d = max_rel(&r.spectra, &rebuilt(&b, &r, &h, &sea, true));
    assert!(d < 1e-9, "spectra differ from Σ w |Z X(σ(θ))|² S by {d:.2e} of their peak");
    let other = max_rel(&r.spectra, &rebuilt(&b, &r, &h, &sea, false));
    assert!(other > 0.05, "the excitation at ω differs by only {other}");
}

#[test]
fn without_current_the_excitation_option_changes_nothing() {
    let sea = sea("530");
    assert!(sea.current.is_none());
    let on = common::default_bridge(&["analysis.current_excitation_at_intrinsic=true"]);
    let off = common::default_bridge(&["analysis.current_excitation_at_intrinsic=false"]);
    let h = PontoonHydro::load(&on).unwrap();
    let (a, c) = (analyse(&on, &h, &sea, true), analyse(&off, &h, &sea, true));
    for (x, y) in a.stats.iter().zip(&c.stats) {
        assert_eq!(x.std, y.std);
    }
}
