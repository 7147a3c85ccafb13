//! Which instruction-set build of the hand-vectorised kernels runs, and why the choice does not
//! change any result.
//!
//! The kernels (block LU and planar solves in [`crate::numeric::blocktri`], the excitation
//! assembly in `hydro::pontoons`, the complex products in [`crate::numeric::cgemm`]) are plain
//! loops that [`vectorize`] runs inside `pulp`'s instruction-set tokens: `V4` (AVX-512),
//! `V3` (AVX2 + FMA, x86-64-v3) or none. pulp compiles the loops once per token with that
//! token's target features and checks the CPU once; the fastest build the CPU supports runs,
//! capped by [`force`].
//!
//! **Determinism across machines.** Results are bit-identical for every build, so outputs do not
//! churn between an AVX-512 and an AVX2 machine (or a scalar one):
//! - every output element is computed by the same sequence of floating-point operations in every
//!   build: the vector width only decides how many elements run side by side, never the order in
//!   which one element's terms are summed (no horizontal reductions, no split accumulators);
//! - fused multiply-adds appear only as explicit `f64::mul_add`, which is exactly rounded on
//!   every target (hardware FMA, or the correctly rounded software routine without it), and Rust
//!   never contracts a plain `a * b + c` into an FMA, so builds with and without FMA agree;
//! - remainder loops (columns left over after the full vector blocks) use the same per-element
//!   formula as the blocks, so a different block width moves elements between the two loops
//!   without changing them.
//!
//! The alternative, rounding the written values to a "meaningful" accuracy, was rejected: a
//! symmetric zero such as QZG at Pos3 under head seas is pure rounding noise (5e-9 against
//! O(1e3)), which no number of significant digits makes stable, and a rounding boundary always
//! catches some values. The tests force each build with [`force`] and compare bit for bit.
//!
//! The dense eigenproblems and LU solves use nalgebra's generic code (no run-time dispatch), so
//! they give the same bits on every x86-64 CPU too. (Before December 2026 faer did the
//! eigenproblems; its GEMM picks micro-kernels by CPU features, and enabling pulp's `x86-v4`
//! feature, which faer shares, changed faer's results on AVX-512 machines — one reason it was
//! replaced, see [`crate::numeric::eigen`].)
//!
//! **Measured** (criterion group "181 directions by SIMD build" of `benches/solver.rs`: the
//! 300-frequency × 181-direction transfer functions with the kernels capped by [`force`]; the
//! 2-core AMD EPYC VM, December 2026, the two builds one after the other):
//!
//! | build | pulp tokens (this module) | hand-written `#[target_feature]` twins (before) |
//! |---|---|---|
//! | AVX-512 | 129 ms | 149 ms |
//! | AVX2 + FMA | 141 ms (× 1.09) | 158 ms |
//! | no target features | 1.26 s (× 9.8: `f64::mul_add` falls back to the software FMA) | 1.38 s |
//!
//! So pulp's dispatch costs nothing against the twins it replaced.
//!
//! Not covered: the standard library's transcendental functions (`sin`, `exp`, ...) come from
//! the platform's libm, which may differ in the last bit between libm versions.

use std::sync::atomic::{AtomicU8, Ordering};

/// A build of the kernels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Level {
    /// No target features (plain scalar or baseline SSE2 code).
    Scalar = 0,
    /// AVX2 + FMA.
    Avx2 = 1,
    /// AVX-512F (with AVX2 + FMA).
    Avx512 = 2,
}

/// u8::MAX: not forced.
static FORCED: AtomicU8 = AtomicU8::new(u8::MAX);

/// Caps the build used from now on at `level` (None: the best the CPU has). For tests and for
/// checking a result on the scalar path; the results are the same either way.
pub fn force(level: Option<Level>) {
    FORCED.store(level.map_or(u8::MAX, |l| l as u8), Ordering::Relaxed);
}

/// The best build the CPU supports (pulp's detection of the x86-64-v4 and -v3 feature sets).
pub fn detected() -> Level {
    #[cfg(target_arch = "x86_64")]
    {
        if pulp::x86::V4::try_new().is_some() {
            return Level::Avx512;
        }
        if pulp::x86::V3::try_new().is_some() {
            return Level::Avx2;
        }
    }
    Level::Scalar
}

/// The build the kernels use now: the detected one, capped by [`force`].
#[inline]
pub fn level() -> Level {
    let d = detected();
    match FORCED.load(Ordering::Relaxed) {
        0 => Level::Scalar,
        1 => d.min(Level::Avx2),
        2 => d,
        _ => d,
    }
}

/// Runs `kernel` compiled for the build [`level`] selects, capped at `widest`: inside pulp's
/// `V4` or `V3` token
/// (the kernel's loops are inlined into a function with those target features) or as plain
/// code. The closure must be marked `#[inline(always)]` and call only `#[inline(always)]` code:
/// a closure left to the inliner's judgement may be compiled on its own, without the target
/// features, and its `f64::mul_add` then become calls to the software FMA (measured: the
/// direction sweep of `reproduce` 15 times slower). Its result is the same for every build
/// (module doc). Kernels on 6 × 6 blocks pass `widest` = [`Level::Avx2`]: their loops are too
/// short for eight lanes, and their AVX-512 build was measured slower (solver benchmark (a)
/// about 14 % slower on the EPYC).
#[inline(always)]
pub fn vectorize<R>(widest: Level, kernel: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    {
        match level().min(widest) {
            Level::Avx512 => {
                if let Some(v4) = pulp::x86::V4::try_new() {
                    return v4.vectorize(kernel);
                }
            }
            Level::Avx2 => {
                if let Some(v3) = pulp::x86::V3::try_new() {
                    return v3.vectorize(kernel);
                }
            }
            Level::Scalar => {}
        }
    }
    kernel()
}

/// f64 lanes of the build [`level`] selects (8 for AVX-512, 4 otherwise): the tile height the
/// kernels use. Scalar code keeps 4 so that its loops have the AVX2 build's shape.
pub fn lanes() -> usize {
    if level() == Level::Avx512 { 8 } else { 4 }
}
