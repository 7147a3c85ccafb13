//! Criterion benchmark of the frequency-domain solver on the paper's bridge, beside the
//! `floatbridge bench` command (which prints ratios measured in one run): transfer functions of
//! all standard responses for 300 frequencies, combined for 1 and for 181 wave directions.
//!
//! A second group runs the 181-direction case with the hand-vectorised kernels capped at each
//! instruction-set build ([`floatbridge::numeric::simd::force`]): what pulp's AVX-512 token buys
//! over its AVX2 + FMA token and over the scalar loops. The results are bit-identical in every
//! build (`numeric::simd`).
//!
//! Run: `cargo bench --bench solver`. Compare ratios within one run; the machines are noisy.

use criterion::{Criterion, criterion_group, criterion_main};
use floatbridge::Analysis;
use floatbridge::frequency::response;
use floatbridge::frequency::solve::{IncidentExcitation, System};
use floatbridge::numeric::simd::{self, Level};

fn solver(c: &mut Criterion) {
    let analysis = Analysis::paper_bridge().expect("the paper's bridge loads");
    let (bridge, hydro) = (analysis.bridge(), analysis.hydro().expect("the paper's hydrodynamics load"));
    let (lo, hi) = hydro.omega_range();
    let (lo, hi) = (lo.max(0.2), hi.min(2.5));
    let omegas: Vec<f64> = (0..300).map(|i| lo + (hi - lo) * i as f64 / 299.0).collect();
    let dirs: Vec<f64> = (0..181).map(|i| (-180.0 + 360.0 * i as f64 / 181.0f64).to_radians()).collect();
    let responses = response::standard_set(bridge);
    let sys = System { bridge, hydro, responses: &responses, extra_damping: None };
    let env = &bridge.model().environment;
    let mut group = c.benchmark_group("transfer functions, 300 frequencies");
    group.sample_size(10);
    for n_dir in [1usize, 181] {
        let exc = IncidentExcitation::new(hydro, &dirs[..n_dir], env.depth, env.g).expect("excitation");
        group.bench_function(format!("{n_dir} directions"), |b| {
            b.iter(|| sys.solve(&omegas, true).and_then(|tf| tf.for_directions(&exc)).expect("solve"))
        });
    }
    group.finish();
    let exc = IncidentExcitation::new(hydro, &dirs, env.depth, env.g).expect("excitation");
    let mut group = c.benchmark_group("181 directions by SIMD build");
    group.sample_size(10);
    for level in [Level::Avx512, Level::Avx2, Level::Scalar] {
        simd::force(Some(level));
        group.bench_function(format!("{level:?}"), |b| {
            b.iter(|| sys.solve(&omegas, true).and_then(|tf| tf.for_directions(&exc)).expect("solve"))
        });
    }
    simd::force(None);
    group.finish();
}

criterion_group!(benches, solver);
criterion_main!(benches);
