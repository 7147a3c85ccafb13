//! Result files of the time-domain checks ([`crate::timedomain::verify`]): sampled series, their
//! statistics and Welch spectra, the comparison tables with the frequency domain, the decay
//! record and the `compare.svg` figure. Units: responses in their own units (m, rad, kN, kN·m),
//! times in s, ω in rad/s, spectral densities in unit²·s/rad.

use std::f64::consts::{PI, SQRT_2};
use std::fmt::Write as _;
use std::path::Path;

use crate::error::Result;
use crate::frequency::response::{self, Quantity, Response};
use crate::report::output::{CsvTable, fmt_f64};
use crate::report::plot::{Figure, Panel, Series};
use crate::report::schemas;
use crate::report::table::{Column, TableOut};
use crate::timedomain::bridge::driver::RunConfig;
use crate::timedomain::bridge::driver::Simulation;
use crate::timedomain::bridge::reduced::{MatrixSummary, RadiationSummary, ReducedBridge};
use crate::timedomain::core::signal::{SeriesStats, welch};
use crate::timedomain::verify::{DecayComparison, Drag, RegularComparison, RegularWave, SeaStateComparison};
use crate::waves::SeaState;

/// A one-sided spectrum: ω [rad/s] and density.
pub type Spectrum = (Vec<f64>, Vec<f64>);

/// Header of the statistics tables (`stats.csv`), shared with `floatbridge stats`.
pub const STATS_HEADER: [&str; 8] = ["case", "response", "position", "unit", "std", "tz_s", "expected_max", "mean"];

const COMPARE_HEADER: [&str; 14] = [
    "case",
    "response",
    "position",
    "unit",
    "fd_std",
    "fd_std_full",
    "td_std",
    "ratio",
    "sampling_error",
    "z",
    "fd_mean",
    "td_mean",
    "fd_tz_s",
    "td_tz_s",
];

/// Writes, in `out`'s directory and format (`.csv` or `.parquet`), `stats`, `spectra` (Welch, segments of about `welch_segment` s) and
/// `series` (the responses `series` of `resp`, indices into it, with the wave elevation);
/// returns the Welch spectra per response.
pub fn write_records(
    out: &TableOut,
    case: &str,
    resp: &[Response],
    sim: &Simulation,
    stats: &[SeriesStats],
    series: &[usize],
    welch_segment: f64,
) -> Result<Vec<Spectrum>> {
    let mut st = CsvTable::new(STATS_HEADER);
    for (r, s) in resp.iter().zip(stats) {
        st.push_row([
            case.to_string(),
            r.quantity.name().into(),
            r.position.clone(),
            r.unit().into(),
            fmt_f64(s.std),
            fmt_f64(s.tz_s),
            fmt_f64(s.max_abs_dev),
            fmt_f64(s.mean),
        ]);
    }
    out.write("stats", &st, schemas::response_stats(), &TIME_CONVENTIONS)?;
    let spectra = write_spectra(out, case, resp, sim, welch_segment)?;
    write_series(out, series, resp, sim)?;
    Ok(spectra)
}

/// Power-of-two Welch segment nearest `welch_segment` [s] that fits in the record.
fn segment_samples(sim: &Simulation, welch_segment: f64) -> usize {
    let n = sim.time.len();
    let want = ((welch_segment / sim.sample_dt).round() as usize).max(8);
    let mut segment = want.next_power_of_two();
    if segment > want * 3 / 2 {
        segment /= 2;
    }
    while segment > n {
        segment /= 2;
    }
    segment
}

fn write_spectra(
    out: &TableOut,
    case: &str,
    resp: &[Response],
    sim: &Simulation,
    welch_segment: f64,
) -> Result<Vec<Spectrum>> {
    let segment = segment_samples(sim, welch_segment);
    let omega_max = 3.0f64.min(PI / sim.sample_dt);
    let mut sp = CsvTable::new(["case", "response", "position", "omega_rad_s", "density"]);
    let mut spectra = Vec::with_capacity(resp.len());
    for (r, rr) in resp.iter().enumerate() {
        let w = welch(sim.values.column(r).as_slice(), sim.sample_dt, segment, omega_max)?;
        for (o, d) in w.omega.iter().zip(&w.density) {
            sp.push_row([case.to_string(), rr.quantity.name().into(), rr.position.clone(), fmt_f64(*o), fmt_f64(*d)]);
        }
        spectra.push((w.omega, w.density));
    }
    out.write("spectra", &sp, schemas::spectra(), &TIME_CONVENTIONS)?;
    Ok(spectra)
}

fn write_series(out: &TableOut, sel: &[usize], resp: &[Response], sim: &Simulation) -> Result<()> {
    let header = ["time_s".to_string(), "eta_m".to_string()]
        .into_iter()
        .chain(sel.iter().map(|&i| format!("{}_{}_{}", resp[i].quantity.name(), resp[i].position, resp[i].unit())));
    let mut t = CsvTable::new(header);
    for (s, time) in sim.time.iter().enumerate() {
        t.push_row(
            [fmt_f64(*time), fmt_f64(sim.elevation[s])]
                .into_iter()
                .chain(sel.iter().map(|&i| fmt_f64(sim.values[(s, i)]))),
        );
    }
    let columns = [Column::float("time_s", "s"), Column::float("eta_m", "m").distinct()]
        .into_iter()
        .chain(
            sel.iter().zip(t.header().iter().skip(2)).map(|(&i, name)| Column::float(name, resp[i].unit()).distinct()),
        )
        .collect();
    out.write("series", &t, columns, &TIME_CONVENTIONS)?;
    Ok(())
}

/// `compare.csv` (or `.parquet`, see [`TableOut`]) of a sea-state check.
pub fn write_sea_comparison(out: &TableOut, case: &str, c: &SeaStateComparison) -> Result<()> {
    let mut cmp = CsvTable::new(COMPARE_HEADER);
    for (resp, row) in c.responses.iter().zip(&c.rows) {
        cmp.push_row([
            case.to_string(),
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(row.fd_std),
            fmt_f64(row.fd_std_full),
            fmt_f64(row.td_std),
            fmt_f64(row.ratio()),
            fmt_f64(row.sampling_error),
            fmt_f64(row.z()),
            fmt_f64(row.fd_mean),
            fmt_f64(row.td_mean),
            fmt_f64(row.fd_tz_s),
            fmt_f64(row.td_tz_s),
        ]);
    }
    out.write("compare", &cmp, compare_columns(), &TIME_CONVENTIONS)?;
    Ok(())
}

/// `regular.csv` (amplitudes and phases) and `compare.csv` (or `.parquet`, see [`TableOut`]) (as stds: amplitude/√2) of a
/// regular-wave check labelled `label`.
pub fn write_regular_comparison(out: &TableOut, label: &str, period: f64, c: &RegularComparison) -> Result<()> {
    let mut reg = CsvTable::new([
        "response",
        "position",
        "unit",
        "fd_amplitude",
        "td_amplitude",
        "ratio",
        "fd_phase_deg",
        "td_phase_deg",
    ]);
    let mut cmp = CsvTable::new(COMPARE_HEADER);
    for ((resp, row), st) in c.responses.iter().zip(&c.rows).zip(&c.stats) {
        reg.push_row([
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(row.fd.norm()),
            fmt_f64(row.td.norm()),
            fmt_f64(row.ratio()),
            fmt_f64(row.fd.arg().to_degrees()),
            fmt_f64(row.td.arg().to_degrees()),
        ]);
        cmp.push_row([
            label.to_string(),
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(row.fd.norm() / SQRT_2),
            fmt_f64(row.fd_full.norm() / SQRT_2),
            fmt_f64(st.std),
            fmt_f64(st.std * SQRT_2 / row.fd.norm()),
            "0".into(),
            "NaN".into(),
            "0".into(),
            fmt_f64(st.mean),
            fmt_f64(period),
            fmt_f64(st.tz_s),
        ]);
    }
    let regular_columns = vec![
        Column::text("response"),
        Column::text("position"),
        Column::text("unit"),
        Column::float("fd_amplitude", "(unit)"),
        Column::float("td_amplitude", "(unit)"),
        Column::float("ratio", ""),
        Column::float("fd_phase_deg", "deg"),
        Column::float("td_phase_deg", "deg"),
    ];
    out.write("regular", &reg, regular_columns, &TIME_CONVENTIONS)?;
    out.write("compare", &cmp, compare_columns(), &TIME_CONVENTIONS)?;
    Ok(())
}

/// `decay.csv` (the record) and `decay_summary.csv` (or `.parquet`, see [`TableOut`]) of a decay
/// check.
pub fn write_decay(out: &TableOut, c: &DecayComparison) -> Result<()> {
    let mut rec = CsvTable::new(["time_s", "amplitude"]);
    for (s, t) in c.record.time.iter().enumerate() {
        rec.push_row([fmt_f64(*t), fmt_f64(c.record.responses[(s, 0)])]);
    }
    let record_columns = vec![Column::float("time_s", "s"), Column::float("amplitude", "(mode)").distinct()];
    out.write("decay", &rec, record_columns, &TIME_CONVENTIONS)?;
    let mut sum = CsvTable::new([
        "label",
        "modal_period_s",
        "modal_damped_period_s",
        "td_period_s",
        "modal_damping_ratio",
        "td_damping_ratio",
        "cycles",
    ]);
    let (m, e) = (&c.mode, &c.estimate);
    sum.push_row([
        m.label.clone(),
        fmt_f64(m.period),
        fmt_f64(m.damped_period),
        fmt_f64(e.period),
        fmt_f64(m.damping_ratio),
        fmt_f64(e.damping_ratio),
        e.cycles.to_string(),
    ]);
    let summary_columns = vec![
        Column::text("label"),
        Column::float("modal_period_s", "s"),
        Column::float("modal_damped_period_s", "s"),
        Column::float("td_period_s", "s"),
        Column::float("modal_damping_ratio", ""),
        Column::float("td_damping_ratio", ""),
        Column::int("cycles"),
    ];
    out.write("decay_summary", &sum, summary_columns, &TIME_CONVENTIONS)?;
    Ok(())
}

/// The columns of `compare.csv` (`z` is missing in Parquet, `NaN` in CSV, for a regular wave).
fn compare_columns() -> Vec<Column> {
    let mut c = vec![Column::text("case"), Column::text("response"), Column::text("position"), Column::text("unit")];
    c.extend(["fd_std", "fd_std_full", "td_std"].map(|n| Column::float(n, "(unit)")));
    c.extend([Column::float("ratio", ""), Column::float("sampling_error", ""), Column::float("z", "").nullable()]);
    c.extend(["fd_mean", "td_mean"].map(|n| Column::float(n, "(unit)")));
    c.extend(["fd_tz_s", "td_tz_s"].map(|n| Column::float(n, "s")));
    c
}

/// Conventions in the Parquet metadata of the `time` tables.
const TIME_CONVENTIONS: [(&str, &str); 3] = [
    schemas::STATS_CONVENTIONS[0],
    schemas::STATS_CONVENTIONS[1],
    ("time", "time from the start of the analysed window, s; e^{+i omega t} for the frequency-domain values"),
];

/// What `compare.svg` shows: per response the frequency-domain std, the relative sampling error
/// (0 for a regular wave), the time-domain statistics, and both spectra (the frequency-domain
/// one may be empty).
pub struct CompareFigure<'a> {
    /// Figure title.
    pub title: String,
    /// The compared responses.
    pub responses: &'a [Response],
    /// Frequency-domain std per response.
    pub fd_std: Vec<f64>,
    /// Relative sampling error of the std per response.
    pub sampling_error: Vec<f64>,
    /// Time-domain statistics per response.
    pub td: &'a [SeriesStats],
    /// Frequency-domain spectra per response (empty vectors: none).
    pub fd_spectra: Vec<Spectrum>,
    /// Time-domain Welch spectra per response.
    pub td_spectra: &'a [Spectrum],
}

/// `compare.svg`: TD/FD std ratio per response with the ±2σ sampling band, and the spectra of
/// YG, ZG, MZG at Pos3. Responses whose FD std is negligible (zero by symmetry) are left out of
/// the ratio panel.
pub fn write_compare_figure(path: &Path, f: &CompareFigure) -> Result<()> {
    let mut fig = Figure::new(&f.title, 2, 2);
    fig.panels[0] = ratio_panel(f);
    let picks: Vec<usize> = [(Quantity::YG, "Pos3"), (Quantity::ZG, "Pos3"), (Quantity::MZG, "Pos3")]
        .iter()
        .filter_map(|(q, p)| response::find(f.responses, *q, p).map(|x| x.0))
        .collect();
    for (k, &r) in picks.iter().enumerate() {
        let pairs = |s: &Spectrum| s.0.iter().copied().zip(s.1.iter().copied()).collect::<Vec<_>>();
        fig.panels[k + 1] = Panel::xy(
            format!("{} {} spectrum", f.responses[r].quantity.name(), f.responses[r].position),
            "ω [rad/s]",
            format!("S [{}²·s/rad]", f.responses[r].unit()),
        )
        .with_series(Series::line("frequency domain", pairs(&f.fd_spectra[r])))
        .with_series(Series::line("time domain (Welch)", pairs(&f.td_spectra[r])));
    }
    fig.write_svg(path)
}

fn ratio_panel(f: &CompareFigure) -> Panel {
    let big = f.fd_std.iter().copied().fold(0.0, f64::max);
    let shown: Vec<usize> = (0..f.responses.len()).filter(|&r| f.fd_std[r] > 1e-9 * big).collect();
    let pts: Vec<(f64, f64)> = shown.iter().map(|&r| (r as f64, f.td[r].std / f.fd_std[r])).collect();
    let n = f.responses.len() as f64;
    let mut panel = Panel::xy("std ratio time / frequency domain", "response index (stats.csv order)", "ratio [-]");
    if shown.iter().any(|&r| f.sampling_error[r] > 0.0) {
        let upper = shown.iter().map(|&r| (r as f64, 1.0 + 2.0 * f.sampling_error[r])).collect();
        let lower = shown.iter().map(|&r| (r as f64, 1.0 - 2.0 * f.sampling_error[r])).collect();
        panel = panel.with_series(Series::band("±2σ sampling", upper, lower));
    }
    panel.with_series(Series::line("1", vec![(0.0, 1.0), (n, 1.0)])).with_series(Series::markers("TD/FD", pts))
}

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

/// The `compare.svg` of a sea-state check of `case` with `drag`.
pub fn sea_state_figure<'a>(
    case: &str,
    drag: Drag,
    c: &'a SeaStateComparison,
    td_spectra: &'a [Spectrum],
) -> CompareFigure<'a> {
    let n_r = c.responses.len();
    let fd = &c.frequency_domain;
    CompareFigure {
        title: format!("case {case}: time domain ({drag:?} drag) vs frequency domain"),
        responses: &c.responses,
        fd_std: c.rows.iter().map(|r| r.fd_std).collect(),
        sampling_error: c.rows.iter().map(|r| r.sampling_error).collect(),
        td: &c.stats,
        fd_spectra: fd.spectra[..n_r].iter().map(|s| (fd.omegas.clone(), s.clone())).collect(),
        td_spectra,
    }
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

/// The `compare.svg` of a regular-wave check of period `period` \[s\].
pub fn regular_wave_figure<'a>(period: f64, c: &'a RegularComparison, td_spectra: &'a [Spectrum]) -> CompareFigure<'a> {
    let n_r = c.responses.len();
    CompareFigure {
        title: format!("regular wave T = {period} s"),
        responses: &c.responses,
        fd_std: c.rows.iter().map(|r| r.fd.norm() / std::f64::consts::SQRT_2).collect(),
        sampling_error: vec![0.0; n_r],
        td: &c.stats,
        fd_spectra: vec![(Vec::new(), Vec::new()); n_r],
        td_spectra,
    }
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
