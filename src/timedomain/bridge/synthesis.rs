//! First-order wave loads and wave kinematics in the time domain (paper Eq. 3): regular waves, or
//! the superposition of the directional spectrum with seeded random phases.
//!
//! Irregular seas are synthesised on an equally spaced frequency grid ω_m = m Δω, Δω = 2π/T_r,
//! whose repeat period T_r = N Δt_s (N a power of two) covers the simulated time, by one inverse
//! FFT per pair of real channels (two real signals packed as real and imaginary part of one
//! Hermitian spectrum). Channels: the 6P body forces (pontoon axes), the 3P water particle
//! velocities at the drag points (pontoon axes) and the wave elevation at the global origin.
//! They are stored at the sample step Δt_s (single precision) and interpolated by 4-point cubic
//! Lagrange interpolation, so the per-step cost does not depend on the number of wave components
//! (relative interpolation error at most (9/16)(ωΔt_s)⁴/24: 2e-6 at ω = 1 rad/s and 2e-4 at
//! 3 rad/s for Δt_s = 0.1 s).
//!
//! Component m, direction θ_n: complex amplitude c = A_mn e^{iε_mn} with A_mn² = 2 S_m w_m D_n,
//! S_m the wave spectrum normalised on the grid as in the frequency domain
//! ([`crate::waves::Spectrum::discretise`]), w_m the trapezoid weights, D_n the direction weights
//! of [`crate::statistics::sea_response::sea_directions`] and ε_mn uniform phases from a seeded ChaCha8 stream.
//! With [`Amplitudes::Rayleigh`] A_mn is also random (Rayleigh with the same mean square), which
//! makes the sea a Gaussian process for any record length. Wave number and particle kinematics
//! follow [`crate::statistics::sea_response`]: wave number in current, intrinsic frequency for the kinematics.

use nalgebra::Vector3;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::reduced::ReducedBridge;
use crate::C64;
use crate::error::{Error, Result};
use crate::hydro::PontoonHydro;
use crate::numeric::quadrature_weights;
use crate::statistics::sea_response::sea_directions;
use crate::structure::Bridge;
use crate::timedomain::core::signal::fft_in_place;
use crate::waves::{Current, SeaState, intrinsic_frequency, particle_velocity, wave_number, wave_number_in_current};

/// Amplitudes of the wave components.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Amplitudes {
    /// A = √(2 S Δω D), random phases only (paper Eq. 3).
    #[default]
    Deterministic,
    /// Rayleigh-distributed amplitudes with the same mean square (Gaussian sea).
    Rayleigh,
}

/// Options of the irregular-sea synthesis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SynthesisOptions {
    /// Time the record must cover without repeating \[s\].
    pub length: f64,
    /// Sample step of the stored record \[s\].
    pub sample_dt: f64,
    /// Seed of the random phases.
    pub seed: u64,
    /// Offset added to the sea state's direction (besides the model's) \[deg\].
    pub offset_deg: f64,
    /// How the component amplitudes are drawn.
    pub amplitudes: Amplitudes,
}

impl Default for SynthesisOptions {
    fn default() -> Self {
        Self { length: 11100.0, sample_dt: 0.1, seed: 1, offset_deg: 0.0, amplitudes: Amplitudes::Deterministic }
    }
}

#[derive(Debug, Clone)]
enum Kind {
    /// Re{X e^{iωt}} per channel.
    Harmonic { omega: f64, amplitude: Vec<C64> },
    /// Periodic samples, sample-major: data[s · channels + c].
    Sampled { dt: f64, n: usize, data: Vec<f32> },
}

/// Wave loads on the pontoon bodies and wave kinematics at the drag points as functions of time.
#[derive(Debug, Clone)]
pub struct WaveRecord {
    n_pontoons: usize,
    n_drag: usize,
    n_components: usize,
    kind: Kind,
}

/// Wave number and intrinsic frequency for (ω, θ), with the current if the model lets it act.
fn wave_k(bridge: &Bridge, current: Option<&Current>, omega: f64, theta: f64) -> Result<(f64, f64)> {
    let env = &bridge.model().environment;
    match (current, bridge.model().analysis.current_wave_interaction) {
        (Some(c), true) => {
            let ua = c.along(theta);
            let k = wave_number_in_current(omega, ua, env.depth, env.g)?;
            Ok((k, intrinsic_frequency(omega, k, ua)))
        }
        _ => Ok((wave_number(omega, env.depth, env.g)?, omega)),
    }
}

/// Channels of a wave record: body forces (6 per pontoon), drag-element water velocities
/// (3 per element), the elevation at the origin (1).
fn n_channels(n_pontoons: usize, n_drag: usize) -> usize {
    6 * n_pontoons + 3 * n_drag + 1
}

/// [`check_record_size`] for the drag elements of `bridge`, before its reduced model is built.
pub fn check_record_for(bridge: &Bridge, length: f64, sample_dt: f64) -> Result<()> {
    let n_drag = crate::hydro::drag::drag_elements(bridge).len();
    check_record_size(bridge.pontoons.len(), n_drag, length, sample_dt).map(|_| ())
}

/// Refuses a wave record of `length` \[s\] sampled at `sample_dt` \[s\] for `n_pontoons` bodies
/// and `n_drag` drag elements that would exceed [`crate::model::limits::MAX_TIME_STEPS`] samples
/// or [`crate::model::limits::MAX_WAVE_RECORD_VALUES`] values, before anything is allocated.
/// Returns the record's (samples, channels): the samples a power of two.
pub fn check_record_size(n_pontoons: usize, n_drag: usize, length: f64, sample_dt: f64) -> Result<(usize, usize)> {
    use crate::model::limits::{MAX_TIME_STEPS, MAX_WAVE_RECORD_VALUES};
    let samples = length / sample_dt;
    if !(samples <= MAX_TIME_STEPS as f64) {
        return Err(Error::input(
            "wave synthesis",
            "length/sample_dt",
            format!("{samples:.3e} samples is more than the limit of {MAX_TIME_STEPS}"),
        ));
    }
    let n = (samples.ceil() as usize).max(16).next_power_of_two();
    let n_ch = n_channels(n_pontoons, n_drag);
    if n.saturating_mul(n_ch) > MAX_WAVE_RECORD_VALUES {
        return Err(Error::input(
            "wave synthesis",
            "length/sample_dt/pontoon_type.drag.cells",
            format!(
                "{n} samples × {n_ch} channels (forces, drag-element velocities) is more than the limit of {MAX_WAVE_RECORD_VALUES} values; shorten the record, sample it more coarsely or use fewer drag strips"
            ),
        ));
    }
    Ok((n, n_ch))
}

/// Channels of one unit-amplitude wave component: body forces (6P), drag-element water velocity
/// (3 per element, pontoon axes), elevation at the origin (1).
fn unit_component(
    model: &ReducedBridge,
    bridge: &Bridge,
    hydro: &PontoonHydro,
    current: Option<&Current>,
    omega: f64,
    theta: f64,
) -> Result<Vec<C64>> {
    let (k, sigma) = wave_k(bridge, current, omega, theta)?;
    let depth = bridge.model().environment.depth;
    let w = bridge.model().analysis.excitation_frequency(omega, sigma);
    let mut ch = model.body_forces(&hydro.excitation_for_component(omega, w)?.eval(theta, k)?);
    for d in &model.drag {
        let v = particle_velocity(sigma, k, theta, d.point.x, d.point.y, d.point.z, depth);
        let vl = d.frame.transpose().map(C64::from) * Vector3::new(v[0], v[1], v[2]);
        ch.extend(vl.iter());
    }
    ch.push(C64::new(1.0, 0.0));
    Ok(ch)
}

impl WaveRecord {
    /// Regular wave of angular frequency `omega` [rad/s], amplitude \[m\] and direction θ \[rad\]
    /// (no current, as [`crate::frequency::solve::raos`]).
    pub fn regular(
        model: &ReducedBridge,
        bridge: &Bridge,
        hydro: &PontoonHydro,
        omega: f64,
        amplitude: f64,
        theta: f64,
    ) -> Result<Self> {
        if !(omega.is_finite() && omega > 0.0 && amplitude.is_finite() && amplitude >= 0.0 && theta.is_finite()) {
            return Err(Error::input("regular wave", "period/amplitude/direction", "need period > 0, amplitude >= 0"));
        }
        crate::frequency::solve::check_frequencies(hydro, &[omega])?;
        let amp =
            unit_component(model, bridge, hydro, None, omega, theta)?.into_iter().map(|c| c * amplitude).collect();
        Ok(Self {
            n_pontoons: model.n_pontoons(),
            n_drag: model.drag.len(),
            n_components: 1,
            kind: Kind::Harmonic { omega, amplitude: amp },
        })
    }

    /// Irregular sea of `sea` (long- or short-crested, with its current) on the model's
    /// analysis frequency range.
    pub fn irregular(
        model: &ReducedBridge,
        bridge: &Bridge,
        hydro: &PontoonHydro,
        sea: &SeaState,
        opts: &SynthesisOptions,
    ) -> Result<Self> {
        let (len, h) = (opts.length, opts.sample_dt);
        if !(len.is_finite() && len > 0.0 && h.is_finite() && h > 0.0) {
            return Err(Error::input("wave synthesis", "length/sample_dt", "must be > 0"));
        }
        let (n, n_ch) = check_record_size(model.n_pontoons(), model.drag.len(), len, h)?;
        let d_omega = 2.0 * std::f64::consts::PI / (n as f64 * h);
        let a = &bridge.model().analysis;
        let (db_lo, db_hi) = hydro.omega_range();
        let (lo, hi) = (a.omega_range[0].max(db_lo), a.omega_range[1].min(db_hi));
        let bins: Vec<usize> = ((lo / d_omega).ceil() as usize..=(hi / d_omega).floor() as usize)
            .filter(|&m| m > 0 && m < n / 2)
            .collect();
        if bins.len() < 2 {
            return Err(Error::input("wave synthesis", "length", "too short for the frequency range"));
        }
        let omegas: Vec<f64> = bins.iter().map(|&m| m as f64 * d_omega).collect();
        let spectrum = sea.discretise(&omegas)?;
        let weights = quadrature_weights(&omegas)?;
        let dirs = sea_directions(bridge, sea, opts.offset_deg)?;
        // Random numbers drawn in a fixed order (frequency-major), then used in parallel.
        let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
        let draws: Vec<C64> = (0..omegas.len() * dirs.len())
            .map(|_| {
                let phase = rng.random_range(0.0..std::f64::consts::TAU);
                let scale = match opts.amplitudes {
                    Amplitudes::Deterministic => 1.0,
                    Amplitudes::Rayleigh => (-(1.0 - rng.random::<f64>()).ln()).sqrt(),
                };
                C64::from_polar(scale, phase)
            })
            .collect();
        let current = sea.current.as_ref();
        let coeffs: Vec<Vec<C64>> = (0..omegas.len())
            .into_par_iter()
            .map(|i| {
                let mut sum = vec![C64::new(0.0, 0.0); n_ch];
                for (j, d) in dirs.iter().enumerate() {
                    let amp = (2.0 * spectrum[i] * weights[i] * d.weight).sqrt();
                    let c = draws[i * dirs.len() + j] * amp;
                    for (s, x) in sum.iter_mut().zip(unit_component(model, bridge, hydro, current, omegas[i], d.theta)?)
                    {
                        *s += c * x;
                    }
                }
                Ok(sum)
            })
            .collect::<Result<_>>()?;
        let data = inverse_transform(&bins, &coeffs, n, n_ch)?;
        Ok(Self {
            n_pontoons: model.n_pontoons(),
            n_drag: model.drag.len(),
            n_components: omegas.len() * dirs.len(),
            kind: Kind::Sampled { dt: h, n, data },
        })
    }

    /// Number of pontoons P.
    pub fn n_pontoons(&self) -> usize {
        self.n_pontoons
    }

    /// Number of drag elements (3 water-velocity channels each).
    pub fn n_drag(&self) -> usize {
        self.n_drag
    }

    /// Number of wave components (frequencies × directions).
    pub fn n_components(&self) -> usize {
        self.n_components
    }

    /// Repeat period of the record \[s\] (∞ for a regular wave: it is exactly periodic in 2π/ω).
    pub fn repeat_period(&self) -> f64 {
        match &self.kind {
            Kind::Harmonic { .. } => f64::INFINITY,
            Kind::Sampled { dt, n, .. } => dt * *n as f64,
        }
    }

    /// Body forces (6P, pontoon axes) at time t [kN, kN·m] (before the ramp).
    pub fn force(&self, t: f64, out: &mut [f64]) {
        self.channels(t, 0, out);
    }

    /// Water particle velocity at the drag elements (3 each, pontoon axes) at time t [m/s].
    pub fn velocity(&self, t: f64, out: &mut [f64]) {
        self.channels(t, 6 * self.n_pontoons, out);
    }

    /// Incident wave elevation at the global origin \[m\].
    pub fn elevation(&self, t: f64) -> f64 {
        let mut e = [0.0];
        self.channels(t, 6 * self.n_pontoons + 3 * self.n_drag, &mut e);
        e[0]
    }

    /// Channels first..first + out.len() at time t.
    fn channels(&self, t: f64, first: usize, out: &mut [f64]) {
        match &self.kind {
            Kind::Harmonic { omega, amplitude } => {
                let e = C64::from_polar(1.0, omega * t);
                for (o, x) in out.iter_mut().zip(&amplitude[first..]) {
                    *o = (x * e).re;
                }
            }
            Kind::Sampled { dt, n, data } => {
                let n_ch = n_channels(self.n_pontoons, self.n_drag);
                let u = t / dt;
                let s = u.floor();
                let f = u - s;
                // Cubic Lagrange weights on the samples s − 1, s, s + 1, s + 2.
                let w = [
                    -f * (f - 1.0) * (f - 2.0) / 6.0,
                    (f + 1.0) * (f - 1.0) * (f - 2.0) / 2.0,
                    -(f + 1.0) * f * (f - 2.0) / 2.0,
                    (f + 1.0) * f * (f - 1.0) / 6.0,
                ];
                let s = s as i64;
                out.fill(0.0);
                for (k, wk) in w.iter().enumerate() {
                    let idx = (s - 1 + k as i64).rem_euclid(*n as i64) as usize;
                    let row = &data[idx * n_ch + first..idx * n_ch + first + out.len()];
                    for (o, x) in out.iter_mut().zip(row) {
                        *o += wk * f64::from(*x);
                    }
                }
            }
        }
    }
}

/// x_c(t_s) = Re Σ_m X_{m,c} e^{iω_m t_s} for every channel c at t_s = s Δt_s, two channels per
/// inverse FFT; returns sample-major single-precision data.
fn inverse_transform(bins: &[usize], coeffs: &[Vec<C64>], n: usize, n_ch: usize) -> Result<Vec<f32>> {
    let pairs: Vec<Vec<(f32, f32)>> = (0..n_ch.div_ceil(2))
        .into_par_iter()
        .map(|p| {
            let (a, b) = (2 * p, 2 * p + 1);
            let mut y = vec![C64::new(0.0, 0.0); n];
            for (&m, x) in bins.iter().zip(coeffs) {
                let xa = 0.5 * x[a];
                let xb = if b < n_ch { 0.5 * x[b] } else { C64::new(0.0, 0.0) };
                y[m] += xa + C64::i() * xb;
                y[n - m] += xa.conj() + C64::i() * xb.conj();
            }
            fft_in_place(&mut y, true)?;
            Ok(y.iter().map(|z| (z.re as f32, z.im as f32)).collect())
        })
        .collect::<Result<_>>()?;
    let mut data = vec![0.0f32; n * n_ch];
    for (p, v) in pairs.iter().enumerate() {
        for (s, &(ra, rb)) in v.iter().enumerate() {
            data[s * n_ch + 2 * p] = ra;
            if 2 * p + 1 < n_ch {
                data[s * n_ch + 2 * p + 1] = rb;
            }
        }
    }
    Ok(data)
}
