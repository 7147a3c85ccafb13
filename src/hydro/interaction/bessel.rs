//! Bessel functions J_n, Y_n and the Hankel function H⁽¹⁾_n = J_n + iY_n of integer order n
//! (either sign) and real argument x > 0.
//!
//! Not written by hand: `libm::jn`/`libm::yn` (the maintained Rust port of musl's libm, already a
//! dependency) evaluate them with Miller's backward recurrence for J_n above the argument and the
//! forward recurrence for Y_n, accurate to a few ulp over the range used here (orders up to about
//! 60, arguments 10⁻²…10⁴). Negative orders follow from J_{−n} = (−1)ⁿ J_n, Y_{−n} = (−1)ⁿ Y_n.

use crate::C64;

/// J_n(x).
pub fn bessel_j(n: i32, x: f64) -> f64 {
    let v = libm::jn(n.abs(), x);
    if n < 0 && n % 2 != 0 { -v } else { v }
}

/// Y_n(x), x > 0.
pub fn bessel_y(n: i32, x: f64) -> f64 {
    let v = libm::yn(n.abs(), x);
    if n < 0 && n % 2 != 0 { -v } else { v }
}

/// H⁽¹⁾_n(x) = J_n(x) + i Y_n(x), x > 0: the outgoing wave for the time factor e^{−iωt}.
pub fn hankel1(n: i32, x: f64) -> C64 {
    C64::new(bessel_j(n, x), bessel_y(n, x))
}

/// H⁽¹⁾_q(x) for q = −q_max..=q_max (index q + q_max), from two evaluations and the symmetry.
pub fn hankel1_orders(q_max: usize, x: f64) -> Vec<C64> {
    let q_max = q_max as i32;
    let pos: Vec<C64> = (0..=q_max).map(|q| hankel1(q, x)).collect();
    (-q_max..=q_max)
        .map(|q| if q < 0 && q % 2 != 0 { -pos[(-q) as usize] } else { pos[q.unsigned_abs() as usize] })
        .collect()
}
