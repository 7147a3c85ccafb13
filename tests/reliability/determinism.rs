//! Reproducible results: the same inputs give the same bits for 1 and 2 rayon threads and for
//! every SIMD build of the kernels (AVX-512, AVX2 + FMA, scalar), which is what keeps the
//! committed outputs from churning between machines (see `floatbridge::numeric::simd`).

use crate::support::common;
use floatbridge::frequency::response;
use floatbridge::hydro::PontoonHydro;
use floatbridge::numeric::simd::{self, Level};
use floatbridge::statistics::sea_response::{self, DragOptions, SeaResponse};
use floatbridge::waves::SeaStates;

/// Every number of a sea-state analysis (spectra, statistics, mean, transfer functions), as bits.
fn bits(r: &SeaResponse) -> Vec<u64> {
    let mut v: Vec<u64> = r.spectra.iter().flatten().map(|x| x.to_bits()).collect();
    for s in &r.stats {
        v.extend([s.std.to_bits(), s.tz_s.to_bits(), s.expected_max.to_bits()]);
    }
    v.extend(r.mean.iter().map(|x| x.to_bits()));
    for f in &r.transfer.frequencies {
        v.extend(f.z.iter().flat_map(|c| [c.re.to_bits(), c.im.to_bits()]));
    }
    v
}

/// Test 532 (short-crested, drag linearised) on a coarse grid, in a pool of `threads` threads.
fn analyse(threads: usize) -> Vec<u64> {
    let bridge = common::default_bridge(&["analysis.n_omega=80"]);
    let hydro = PontoonHydro::load(&bridge).unwrap();
    let seas = SeaStates::load(common::default_model_path().parent().unwrap().join("seastates.toml")).unwrap();
    let sea = seas.case("532").unwrap();
    let responses = response::standard_set(&bridge);
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    let r = pool.install(|| {
        sea_response::analyse(
            &bridge,
            &hydro,
            &responses,
            sea,
            &sea_response::omega_grid(&bridge),
            0.0,
            &DragOptions::default(),
        )
        .unwrap()
    });
    assert!(r.drag.iterations > 1, "the drag iteration must run (it amplifies differences)");
    bits(&r)
}

#[test]
fn one_and_two_threads_and_every_simd_build_give_the_same_bits() {
    let reference = analyse(1);
    assert_eq!(analyse(2), reference, "1 vs 2 threads");
    for level in [Level::Avx2, Level::Scalar] {
        if level > simd::detected() {
            continue;
        }
        simd::force(Some(level));
        let forced = analyse(2);
        simd::force(None);
        assert!(forced == reference, "{level:?} build differs from the {:?} build", simd::detected());
    }
}
