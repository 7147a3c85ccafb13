//! What `floatbridge time` prints: the reduced model and the outcome of each check.

use crate::frequency::response::Quantity;
use crate::timedomain::bridge::driver::RunConfig;
use crate::timedomain::bridge::reduced::{MatrixSummary, RadiationSummary, ReducedBridge};
use crate::timedomain::verify::{DecayComparison, Drag, RegularComparison, RegularWave, SeaStateComparison};
use crate::waves::SeaState;
use std::fmt::Write as _;

/// What `floatbridge time` prints about the reduced model: modes and static correction vectors,
/// the radiation-memory fit (kernel by kernel, or the coupled matrix fit) with its warnings, and
/// the Kramers–Kronig consistency of A∞; `seconds` is the build time.
pub fn model_summary(model: &ReducedBridge, seconds: f64) -> String {
    let mut out = String::new();
    let s = model.radiation_summary();
    let _ = writeln!(
        out,
        "reduced model: {} modes (up to {:.2} rad/s) + {} static correction vectors; {:.2} s",
        model.n_eigenmodes,
        model.omegas[model.n_eigenmodes - 1],
        model.n_modes() - model.n_eigenmodes,
        seconds
    );
    match &s.matrix {
        Some(m) => matrix_fit_summary(&mut out, &s, m),
        None => kernel_fit_summary(&mut out, &s),
    }
    let _ = writeln!(
        out,
        "Kramers–Kronig: largest relative error of a diagonal term {:.2e}; A∞ used differs from the database's by up to {:.2} % (diagonal)",
        s.kk_max_rel_error,
        100.0 * s.a_inf_database_difference
    );
    out
}

fn kernel_fit_summary(out: &mut String, s: &RadiationSummary) {
    let _ = writeln!(
        out,
        "radiation memory: {} kernels, {} states; fit error {:.2e} in the database band (to {:.2} rad/s), {:.2e} with the causal continuation (to {:.2} rad/s); passivity {:+.2e} at {:.2} rad/s",
        s.kernels,
        s.states,
        s.max_fit_error_band,
        s.omega_data_max,
        s.max_fit_error,
        s.omega_fit_max,
        s.passivity.0,
        s.passivity.1
    );
    if s.max_fit_error_band > 0.05 {
        let _ = writeln!(
            out,
            "warning: a memory kernel misses the database by {:.0} %: the time domain does not represent the radiation accurately",
            100.0 * s.max_fit_error_band
        );
    }
}

fn matrix_fit_summary(out: &mut String, s: &RadiationSummary, m: &MatrixSummary) {
    let _ = writeln!(
        out,
        "radiation memory (coupled, common poles): {} poles, {} states; matrix-norm fit error {:.2e} in the database band (to {:.2} rad/s), {:.2e} with the continuation (to {:.2} rad/s); worst pontoon-pair block {:.2e} (pontoons {}, {}); passivity {:+.2e} at {:.2} rad/s",
        m.poles,
        s.states,
        m.band.matrix,
        s.omega_data_max,
        m.all.matrix,
        s.omega_fit_max,
        m.band.block,
        m.band.block_pair.0 + 1,
        m.band.block_pair.1 + 1,
        s.passivity.0,
        s.passivity.1
    );
    if m.band.matrix > m.target {
        let _ = writeln!(
            out,
            "warning: the radiation-memory fit misses the coupled kernels by {:.1} % (matrix norm), above its target of {:.1} %: raise --fit-poles",
            100.0 * m.band.matrix,
            100.0 * m.target
        );
    }
}

/// What `floatbridge time` prints after a sea-state check: timings of the three stages, the
/// wave elevation against Hs/4 and the time/frequency-domain std ratios per response type.
pub fn sea_state_summary(c: &SeaStateComparison, sea: &SeaState, cfg: &RunConfig, drag: Drag) -> String {
    let mut out = String::new();
    let case = sea.id.as_str();
    let [fd_s, synth_s, td_s] = c.wall_s;
    let drag_fd = if drag == Drag::None { "none" } else { "linearised" };
    let _ = writeln!(out, "frequency domain (case {case}, drag {drag_fd}): {fd_s:.2} s");
    let _ = writeln!(
        out,
        "wave synthesis: {} components, repeat period {:.0} s, {synth_s:.2} s",
        c.components.0, c.components.1
    );
    let steps = ((cfg.lead_in + cfg.duration) / cfg.dt).round();
    let _ = writeln!(
        out,
        "time domain: {:.0} s simulated at dt = {} s ({steps:.0} steps) in {td_s:.2} s ({:.0} steps/s); ratio to the frequency domain {:.1}",
        cfg.lead_in + cfg.duration,
        cfg.dt,
        steps / td_s,
        td_s / fd_s
    );
    let _ = writeln!(
        out,
        "wave elevation at the origin: std {:.4} m (target Hs/4 = {:.4} m)",
        c.elevation.std,
        sea.spectrum.hs() / 4.0
    );
    let ratios: Vec<(Quantity, f64)> =
        (0..c.rows.len()).filter(|&r| c.significant(r)).map(|r| (c.responses[r].quantity, c.rows[r].ratio())).collect();
    let _ = writeln!(out, "time/frequency-domain std ratio:");
    ratio_summary(&mut out, &ratios, drag);
    out
}

/// What `floatbridge time` prints after a regular-wave check: the wave, the wall time and the
/// steady-state amplitude / RAO ratios per response type.
pub fn regular_wave_summary(c: &RegularComparison, wave: &RegularWave) -> String {
    let mut out = String::new();
    let (period, drag) = (wave.period, wave.drag);
    let _ = writeln!(
        out,
        "regular wave T = {period} s, a = {} m, θ = {} deg, drag {drag:?}: simulated in {:.2} s",
        wave.amplitude, wave.direction_deg, c.wall_s
    );
    let ratios: Vec<(Quantity, f64)> =
        (0..c.rows.len()).filter(|&r| c.significant(r)).map(|r| (c.responses[r].quantity, c.rows[r].ratio())).collect();
    let _ = writeln!(out, "steady-state amplitude / RAO:");
    ratio_summary(&mut out, &ratios, drag);
    out
}

/// What `floatbridge time` prints after a decay check: period and damping ratio from the time
/// domain against the modal analysis.
pub fn decay_summary(c: &DecayComparison) -> String {
    let mut out = String::new();
    let (m, e) = (&c.mode, &c.estimate);
    let _ = writeln!(out, "modal analysis: {:.2} s", c.wall_s[0]);
    let _ = writeln!(out, "decay test of {} ({:.0} s simulated in {:.2} s):", m.label, c.duration, c.wall_s[1]);
    let _ = writeln!(
        out,
        "  period: time domain {:.3} s, modal damped {:.3} s (ratio {:.4}), modal undamped {:.3} s",
        e.period,
        m.damped_period,
        e.period / m.damped_period,
        m.period
    );
    let _ = writeln!(
        out,
        "  damping ratio: time domain {:.4}, modal {:.4} ({} cycles)",
        e.damping_ratio, m.damping_ratio, e.cycles
    );
    out
}

/// Mean, min and max TD/FD ratio per response quantity (`ratios`: one per significant response).
fn ratio_summary(out: &mut String, ratios: &[(Quantity, f64)], drag: Drag) {
    let _ = writeln!(out, "  per response type ({drag:?} drag; mean, min, max):");
    for (q, mean, lo, hi, n) in crate::timedomain::verify::ratio_summary(ratios) {
        let _ = writeln!(out, "  {:>4}: {mean:.4} ({lo:.4} … {hi:.4}), {n} positions", q.name());
    }
}
