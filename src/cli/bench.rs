//! `floatbridge bench`: speed of the frequency-domain solver, measured as ratios in one run.

use super::ModelArgs;
use floatbridge::frequency::response;
use floatbridge::frequency::solve::{DirectionalExcitation, DirectionalTransfer, IncidentExcitation, System};
use floatbridge::hydro::PontoonHydro;
use floatbridge::{C64, Result};
use nalgebra::{DMatrix, DVector};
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
}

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
    Ok(())
}
