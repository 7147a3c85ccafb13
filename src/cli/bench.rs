//! `floatbridge bench`: speed of the frequency-domain solver, measured as ratios in one run, and
//! the cost of producing results: `rao` run as a child process with one and with many
//! directions, its wall time, peak memory (the child's max RSS from `wait4`, see
//! [`floatbridge::report::measure`]) and file sizes, against the targets of issue 13.

use super::ModelArgs;
use floatbridge::frequency::response;
use floatbridge::frequency::solve::{DirectionalExcitation, DirectionalTransfer, IncidentExcitation, System};
use floatbridge::hydro::PontoonHydro;
use floatbridge::report::measure::{ChildRun, run_child};
use floatbridge::{C64, Error, Result};
use nalgebra::{DMatrix, DVector};
use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// Times the solver: (a) 300 frequencies × 181 directions × all response quantities with the
/// block-LU path in parallel, (b) the same frequencies with a dense LU per frequency (one
/// direction), (c) 1 against 181 directions. Repeats each measurement and reports the fastest.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Number of frequencies.
    #[arg(long, default_value_t = 300)]
    pub n_omega: usize,
    /// Number of directions for the full sweep.
    #[arg(long, default_value_t = 181)]
    pub n_dir: usize,
    /// Repetitions (the fastest is reported).
    #[arg(long, default_value_t = 3)]
    pub repeat: usize,
    /// Directions of the results benchmark (`rao` run as a child process over −180…180°,
    /// 3:16:0.02 s periods, against a one-direction run); 0 skips it.
    #[arg(long, default_value_t = 181)]
    pub rao_dirs: usize,
    /// Run only the results benchmark (skip the solver timings).
    #[arg(long)]
    pub results_only: bool,
}

/// The sizes a user's numbers ask for, within the limits of `floatbridge::model::limits`
/// (refused before anything is built): frequencies, directions (the solver's and the results
/// benchmark's), their product of kept complex values, and the repetitions.
fn check_sizes(args: &Args) -> Result<()> {
    use floatbridge::model::limits;
    limits::usage_count(args.n_omega, limits::MAX_N_OMEGA, "--n-omega")?;
    limits::usage_count(args.n_dir, limits::MAX_DIRECTIONS, "--n-dir")?;
    limits::usage_count(args.rao_dirs, limits::MAX_DIRECTIONS, "--rao-dirs")?;
    limits::usage_count(args.repeat, MAX_REPEAT, "--repeat")?;
    // Per frequency and direction the sweep keeps one value per response (about 45).
    let values = args.n_omega.saturating_mul(args.n_dir).saturating_mul(64);
    limits::usage_count(values, limits::MAX_TRANSFER_VALUES, "--n-omega × --n-dir × responses")
}

/// Most repetitions of each timing (the fastest is reported; a hundred is already plenty).
const MAX_REPEAT: usize = 100;

fn best<F: FnMut() -> Result<()>>(n: usize, mut f: F) -> Result<f64> {
    let mut t = f64::INFINITY;
    for _ in 0..n.max(1) {
        let t0 = Instant::now();
        f()?;
        t = t.min(t0.elapsed().as_secs_f64());
    }
    Ok(t)
}

pub fn run(args: &Args) -> Result<()> {
    if args.n_omega < 2 || args.n_dir < 1 {
        return Err(floatbridge::Error::Usage(format!(
            "bench needs --n-omega >= 2 and --n-dir >= 1 (got {} and {})",
            args.n_omega, args.n_dir
        )));
    }
    check_sizes(args)?;
    if args.results_only {
        return results_bench(args);
    }
    let bridge = args.model.bridge()?;
    let hydro = PontoonHydro::load(&bridge)?;
    let (lo, hi) = hydro.omega_range();
    let (lo, hi) = (lo.max(0.2), hi.min(2.5));
    let omegas: Vec<f64> =
        (0..args.n_omega).map(|i| lo + (hi - lo) * i as f64 / (args.n_omega - 1).max(1) as f64).collect();
    let dirs: Vec<f64> =
        (0..args.n_dir).map(|i| (-180.0 + 360.0 * i as f64 / args.n_dir as f64).to_radians()).collect();
    let responses = response::standard_set(&bridge);
    let sys = System { bridge: &bridge, hydro: &hydro, responses: &responses, extra_damping: None };
    let env = &bridge.model().environment;
    let incident = |d: &[f64]| IncidentExcitation::new(&hydro, d, env.depth, env.g);
    let threads = rayon::current_num_threads();
    println!(
        "model: {} nodes, {} DOFs, {} pontoons, {} responses; {} threads",
        bridge.nodes.len(),
        bridge.n_dof(),
        hydro.n_pontoons(),
        responses.len(),
        threads
    );
    let full = best(args.repeat, || sys.solve(&omegas, true)?.for_directions(&incident(&dirs)?).map(|_| ()))?;
    let one = best(args.repeat, || sys.solve(&omegas, true)?.for_directions(&incident(&dirs[..1])?).map(|_| ()))?;
    // Repeated sweeps into a kept result (what an interactive session does): the 39 MB of
    // 181-direction output is then written into memory already mapped.
    let (mut keep_full, mut keep_one) = (DirectionalTransfer::default(), DirectionalTransfer::default());
    let full_kept =
        best(args.repeat, || sys.solve(&omegas, true)?.for_directions_into(&incident(&dirs)?, &mut keep_full))?;
    let one_kept =
        best(args.repeat, || sys.solve(&omegas, true)?.for_directions_into(&incident(&dirs[..1])?, &mut keep_one))?;
    let single = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .map_err(|e| floatbridge::Error::Numerical(format!("thread pool: {e}")))?;
    let seq =
        single.install(|| best(1, || sys.solve(&omegas, false)?.for_directions(&incident(&dirs)?).map(|_| ())))?;
    let first = incident(&dirs[..1])?;
    let dense = best(1, || {
        let mut f = DMatrix::<C64>::zeros(6 * hydro.n_pontoons(), 1);
        for &w in &omegas {
            first.fill(w, &mut f)?;
            let f = DVector::from_column_slice(f.as_slice());
            sys.solve_dense(w, &f)?;
        }
        Ok(())
    })?;
    let nd = dirs.len();
    println!("(a) {} ω × {nd} directions, all responses, parallel: {:.4} s", omegas.len(), full);
    println!("    same, one thread:                              {:.4} s  (parallel speed-up {:.2})", seq, seq / full);
    println!("(b) dense LU per frequency, 1 direction:          {:.4} s  (ratio b/a = {:.1})", dense, dense / full);
    println!("(c) 1 direction: {:.4} s; {nd} directions: {:.4} s  (ratio {:.2})", one, full, full / one);
    println!(
        "    into a kept result: 1 direction {:.4} s; {nd} directions {:.4} s  (ratio {:.2})",
        one_kept,
        full_kept,
        full_kept / one_kept
    );
    if args.rao_dirs > 0 {
        results_bench(args)?;
    }
    Ok(())
}

/// Targets of the results benchmark (issue 13).
const TARGET_PEAK_MB: f64 = 400.0;
const TARGET_WALL_RATIO: f64 = 8.0;
const TARGET_PARQUET_MB: f64 = 150.0;
const TARGET_SVG_MB: f64 = 5.0;

/// One `rao` child run: its cost and the sizes of what it wrote.
struct RaoRun {
    run: ChildRun,
    table: (String, f64),
    svg_mb: f64,
}

fn rao_child(args: &Args, dirs: &str, format: &str, out: &Path) -> Result<RaoRun> {
    let exe = std::env::current_exe().map_err(|e| Error::Numerical(format!("current_exe: {e}")))?;
    let mut cmd = Command::new(exe);
    cmd.args(["rao", "--dirs", dirs, "--periods", "3:16:0.02", "--format", format]).arg("--out").arg(out);
    if let Some(m) = &args.model.model {
        cmd.arg("--model").arg(m);
    }
    for s in &args.model.set {
        cmd.arg("--set").arg(s);
    }
    let run = run_child(&mut cmd)?;
    if run.code != Some(0) {
        return Err(Error::Numerical(format!("bench: `rao --dirs {dirs}` failed ({:?})", run.code)));
    }
    let mb = |p: &Path| std::fs::metadata(p).map(|m| m.len() as f64 / 1e6).unwrap_or(f64::NAN);
    let name = if out.join("rao.parquet").exists() { "rao.parquet" } else { "rao.csv" };
    Ok(RaoRun { run, table: (name.to_string(), mb(&out.join(name))), svg_mb: mb(&out.join("rao.svg")) })
}

fn results_bench(args: &Args) -> Result<()> {
    let n = args.rao_dirs;
    let tmp = std::env::temp_dir().join(format!("floatbridge-bench-{}", std::process::id()));
    let step = if n > 1 { 360.0 / (n - 1) as f64 } else { 1.0 };
    let many = format!("-180:{}:{step}", -180.0 + step * (n - 1) as f64);
    let one = rao_child(args, "-90:-90:1", "auto", &tmp.join("one"));
    let all = one.and_then(|o| Ok((o, rao_child(args, &many, "parquet", &tmp.join("many"))?)));
    let _ = std::fs::remove_dir_all(&tmp);
    let (one, all) = all?;
    let mb = |r: &ChildRun| r.max_rss_bytes.map_or(f64::NAN, |b| b as f64 / 1e6);
    let cpu = |r: &ChildRun| r.cpu_s.unwrap_or(f64::NAN);
    println!("results: `rao` as a child process, periods 3:16:0.02 s, all standard responses");
    println!("  peak memory = the child's max RSS (wait4 ru_maxrss)");
    println!(
        "  1 direction:    wall {:.2} s (CPU {:.2} s), peak {:.0} MB, {} {:.2} MB, rao.svg {:.2} MB",
        one.run.wall_s,
        cpu(&one.run),
        mb(&one.run),
        one.table.0,
        one.table.1,
        one.svg_mb
    );
    let ratio = all.run.wall_s / one.run.wall_s;
    let verdict = |ok: bool| if ok { "ok" } else { "MISSED" };
    println!(
        "  {n} directions: wall {:.2} s (×{ratio:.2} the 1-direction run, target ≤ {TARGET_WALL_RATIO}: {}; \
         CPU {:.2} s, ×{:.2}), peak {:.0} MB (target < {TARGET_PEAK_MB}: {}), {} {:.1} MB (target < {TARGET_PARQUET_MB}: {}), \
         rao.svg {:.2} MB (target < {TARGET_SVG_MB}: {})",
        all.run.wall_s,
        verdict(ratio <= TARGET_WALL_RATIO),
        cpu(&all.run),
        cpu(&all.run) / cpu(&one.run),
        mb(&all.run),
        verdict(mb(&all.run) < TARGET_PEAK_MB),
        all.table.0,
        all.table.1,
        verdict(all.table.1 < TARGET_PARQUET_MB),
        all.svg_mb,
        verdict(all.svg_mb < TARGET_SVG_MB)
    );
    Ok(())
}
