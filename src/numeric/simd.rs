//! Which instruction-set build of the hand-vectorised kernels runs, and why the choice does not
//! change any result.
//!
//! The kernels (block LU and planar solves in [`crate::numeric::blocktri`], the excitation
//! assembly in `hydro::pontoons`, the complex products in [`crate::numeric::cgemm`]) are plain
//! loops compiled several times: for AVX-512, for AVX2 + FMA, and without target features. The
//! fastest build the CPU supports is chosen at run time.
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
//! Not covered: the standard library's transcendental functions (`sin`, `exp`, ...) come from
//! the platform's libm, which may differ in the last bit between libm versions.
//!
//! **Why not `pulp`.** `pulp` (in the tree through faer: `cargo tree -i pulp`) would replace
//! [`detected`] and the `#[target_feature]` twins by its `Arch` tokens, and nothing in its dispatch
//! changes the arithmetic, so the guarantees above would hold with it too. It is not used for one
//! reason: faer builds pulp with the `x86-v3` feature only (`cargo tree -e features -i pulp`), and
//! pulp offers an AVX-512 token (`V4`) only behind its `x86-v4` feature. Cargo unifies features, so
//! enabling `x86-v4` for these kernels also switches faer's own dispatch to its AVX-512 kernels,
//! and faer's results then change on AVX-512 machines (presumably because its GEMM picks
//! micro-kernels by CPU features, which changes the order of its sums: the reason for
//! [`crate::numeric::cgemm`]).
//! Measured on an AVX-512 machine (December 2026): with `pulp = { version = "0.22.3", features =
//! ["x86-v4"] }` added and nothing else changed, `floatbridge modes` differs in 170 of the 238
//! cells of `modes.csv`, periods by up to 2e-9 relative and the energy fractions by up to 3e-7, so
//! `modes` and everything after it would then differ between AVX-512 and AVX2 machines. faer's
//! dispatch cannot be capped from here ([`force`] does not reach it), so the determinism tests
//! would not catch that. Migrating with `x86-v3` alone would drop the 8-wide AVX-512 builds of the
//! block LU and of [`crate::numeric::cgemm`]; keeping them is what the hand-written twins buy.
//! Measured (criterion group "181 directions by SIMD build" of `benches/solver.rs`, the
//! 300-frequency × 181-direction transfer functions with the kernels capped by [`force`]; one run
//! on the 2-core AMD EPYC VM, loaded by other jobs): AVX-512 620 ms, AVX2 + FMA 718 ms (×1.16),
//! no target features 7.0 s (×11: `f64::mul_add` falls back to the software FMA). So a pulp
//! dispatch with `x86-v3` alone would make the solver about 15 % slower.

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

/// The best build the CPU supports.
pub fn detected() -> Level {
    #[cfg(target_arch = "x86_64")]
    {
        let avx2 = std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
        if avx2 && std::arch::is_x86_feature_detected!("avx512f") {
            return Level::Avx512;
        }
        if avx2 {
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
