//! The wave phase factor e^{iφ}, evaluated many times per frequency (every pontoon × direction):
//! a Cody–Waite reduction to [−π/4, π/4] and the fdlibm sine and cosine kernels, accurate to
//! about one ulp for |φ| up to 10⁵ rad (phases here are k·r ≤ a few thousand rad) and several
//! times faster than the general libm `sincos`, whose argument reduction handles any magnitude.
//!
//! The constants are fdlibm's, written with all the digits fdlibm publishes (more than an f64
//! holds; the compiler rounds them to the same doubles), so that they can be checked against
//! the source digit by digit.
#![allow(clippy::excessive_precision)]

use crate::C64;

/// π/2 split into three parts (fdlibm's pio2_1, pio2_2, pio2_3), each exactly representable with
/// trailing zeros so that n·part is exact for |n| < 2²⁰.
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
const PIO2_2: f64 = 6.077_100_506_303_965_976_59e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;

/// Beyond this |φ| the reduction is no longer exact: fall back to libm.
const FAST_LIMIT: f64 = 1.0e5;

/// sin on [−π/4, π/4] (fdlibm __kernel_sin coefficients).
#[inline]
fn kernel_sin(x: f64) -> f64 {
    const S: [f64; 6] = [
        -1.666_666_666_666_663_243_48e-1,
        8.333_333_333_322_489_461_09e-3,
        -1.984_126_982_985_794_954_17e-4,
        2.755_731_370_707_006_832_7e-6,
        -2.505_076_025_340_686_341_87e-8,
        1.589_690_995_211_550_102_21e-10,
    ];
    let z = x * x;
    let r = S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5])));
    x + x * z * (S[0] + z * r)
}

/// cos on [−π/4, π/4] (fdlibm __kernel_cos coefficients).
#[inline]
fn kernel_cos(x: f64) -> f64 {
    const C: [f64; 6] = [
        4.166_666_666_666_660_190_37e-2,
        -1.388_888_888_887_410_957_45e-3,
        2.480_158_728_947_672_941_18e-5,
        -2.755_731_435_139_066_330_8e-7,
        2.087_572_321_298_174_827_66e-9,
        -1.135_964_755_778_819_482_87e-11,
    ];
    let z = x * x;
    let r = z * (C[0] + z * (C[1] + z * (C[2] + z * (C[3] + z * (C[4] + z * C[5])))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + z * r)
}

/// e^{iφ} = cos φ + i sin φ.
#[inline]
pub fn cis(phi: f64) -> C64 {
    if !(phi.abs() < FAST_LIMIT) {
        let (s, c) = phi.sin_cos();
        return C64::new(c, s);
    }
    // Round to nearest by the 1.5·2⁵² shift (exact for |x| < 2⁵¹; avoids a libm call).
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let n = (phi * std::f64::consts::FRAC_2_PI + SHIFT) - SHIFT;
    let r = ((phi - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    let (s, c) = (kernel_sin(r), kernel_cos(r));
    // Quadrant q = n mod 4: e^{iφ} = i^q e^{ir}, by selects rather than branches (the quadrant
    // of successive phases is unpredictable).
    let q = (n as i64) & 3;
    let (x, y) = if q & 1 == 1 { (-s, c) } else { (c, s) };
    let sign = if q & 2 == 2 { -1.0 } else { 1.0 };
    C64::new(sign * x, sign * y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cis_matches_libm_over_the_range_of_wave_phases() {
        let mut worst: f64 = 0.0;
        for i in 0..200_001 {
            let phi = -3000.0 + 6000.0 * i as f64 / 200_000.0 + 1e-3 * (i as f64).sin();
            let z = cis(phi);
            let (s, c) = phi.sin_cos();
            worst = worst.max((z.re - c).abs()).max((z.im - s).abs());
        }
        assert!(worst < 4e-16, "worst deviation from libm {worst:e}");
        for phi in [0.0, 1e-300, -0.3, std::f64::consts::FRAC_PI_4, 99_999.9, 2e5, -1e12, f64::NAN] {
            let z = cis(phi);
            let (s, c) = phi.sin_cos();
            assert!(
                ((z.re - c).abs() < 1e-15 && (z.im - s).abs() < 1e-15) || (phi.is_nan() && z.re.is_nan()),
                "{phi}: {z}"
            );
        }
    }
}
