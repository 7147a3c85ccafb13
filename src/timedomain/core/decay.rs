//! Numerical decay test: release the system from a displaced shape, integrate free motion and
//! estimate the damped natural period (mean spacing of upward zero crossings) and the damping
//! ratio (logarithmic decrement of the per-cycle maxima).

use nalgebra::{DMatrix, DVector};

use super::newmark::{NoLoads, Output, RunOptions, Simulator};
use crate::error::{Error, Result};

/// Period and damping identified from a free-decay record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DecayEstimate {
    /// Damped period T_d \[s\]: (t_last − t_first)/(crossings − 1) over upward zero crossings.
    pub period: f64,
    /// ζ = δ/√(4π² + δ²), δ the least-squares slope of −ln(peak) per cycle.
    pub damping_ratio: f64,
    /// Number of full cycles used.
    pub cycles: usize,
}

/// Estimates period and damping of a zero-mean decaying record x(t) (uniform or not).
/// Crossings are located by linear interpolation, the maximum of each cycle (between consecutive
/// upward crossings) by a parabola through the three samples around it. Needs ≥ 2 full cycles.
pub fn estimate_decay(time: &[f64], x: &[f64]) -> Result<DecayEstimate> {
    if time.len() != x.len() || x.len() < 3 {
        return Err(Error::input("decay record", "time/x", "need equal lengths >= 3"));
    }
    let mut crossings: Vec<(f64, usize)> = Vec::new();
    for k in 0..x.len() - 1 {
        if x[k] < 0.0 && x[k + 1] >= 0.0 {
            let t = time[k] + (time[k + 1] - time[k]) * (-x[k]) / (x[k + 1] - x[k]);
            crossings.push((t, k + 1));
        }
    }
    if crossings.len() < 3 {
        return Err(Error::Numerical(format!("decay: only {} upward zero crossings", crossings.len())));
    }
    let cycles = crossings.len() - 1;
    let period = (crossings[cycles].0 - crossings[0].0) / cycles as f64;
    let peaks: Vec<f64> = crossings
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0].1, w[1].1);
            let k = (a..b).max_by(|&i, &j| x[i].total_cmp(&x[j])).expect("non-empty cycle");
            if k == 0 || k + 1 >= x.len() {
                return x[k];
            }
            let (ym, y0, yp) = (x[k - 1], x[k], x[k + 1]);
            let curv = ym - 2.0 * y0 + yp;
            if curv < 0.0 { y0 - (yp - ym).powi(2) / (8.0 * curv) } else { y0 }
        })
        .collect();
    if peaks.iter().any(|p| *p <= 0.0) {
        return Err(Error::Numerical("decay: a cycle has no positive peak".into()));
    }
    let m = peaks.len() as f64;
    let mean_i = (m - 1.0) / 2.0;
    let mean_l = peaks.iter().map(|p| p.ln()).sum::<f64>() / m;
    let (sxy, sxx) = peaks.iter().enumerate().fold((0.0, 0.0), |(a, b), (i, p)| {
        let di = i as f64 - mean_i;
        (a + di * (p.ln() - mean_l), b + di * di)
    });
    let delta = if sxx > 0.0 { -sxy / sxx } else { 0.0 };
    let damping_ratio = delta / (4.0 * std::f64::consts::PI.powi(2) + delta * delta).sqrt();
    Ok(DecayEstimate { period, damping_ratio, cycles })
}

/// Releases the system from rest at displacement `shape` (system DOFs) and integrates free
/// motion for `duration` \[s\], recording rᵀu with r = `response` or, by default,
/// shape/‖shape‖² (the amplitude along the shape). Returns the estimate and the record.
pub fn decay_test(
    sim: &mut Simulator,
    shape: &DVector<f64>,
    response: Option<&DVector<f64>>,
    duration: f64,
) -> Result<(DecayEstimate, Output)> {
    let norm2 = shape.norm_squared();
    if shape.len() != sim.n_dof() || norm2.is_nan() || norm2 <= 0.0 {
        return Err(Error::input(
            "decay test",
            "shape",
            format!("must be a non-zero vector of {} entries", sim.n_dof()),
        ));
    }
    let r = response.cloned().unwrap_or_else(|| shape / norm2);
    let row = DMatrix::from_row_slice(1, r.len(), r.as_slice());
    let opts = RunOptions {
        duration,
        ramp: 0.0,
        output_every: 1,
        corrector_iterations: 0,
        initial_displacement: Some(shape.clone()),
        initial_velocity: None,
    };
    let out = sim.run(&mut NoLoads, &row, &opts, None)?;
    let est = estimate_decay(&out.time, out.responses.column(0).as_slice())?;
    Ok((est, out))
}
