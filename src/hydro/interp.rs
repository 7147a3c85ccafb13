//! One-dimensional local cubic Hermite interpolation, evaluated from a four-knot stencil so that
//! no slope tables need to be stored. Two slope rules:
//! - [`Slopes::Monotone`] — PCHIP (Fritsch–Carlson with the Fritsch–Butland weighted harmonic
//!   mean, Moler's limited one-sided end slopes). C¹, exact for linear data, and never overshoots
//!   the data between knots: a damping term that is non-negative in the data stays non-negative
//!   and a sharp peak (gap resonance, residual irregular frequency) produces no wiggles. The
//!   price: the slope is set to zero at a local extremum of the data, so between knots
//!   straddling an extremum the error is O(h² f'') instead of O(h³).
//! - [`Slopes::Parabolic`] — the slope of the parabola through three neighbouring knots
//!   ("Bessel" cubic Hermite). C¹, exact for quadratics, O(h³) everywhere, no shape limiting.
//!   Used for headings: the real and imaginary parts of X(β) oscillate with extrema anywhere on
//!   a comparatively coarse (15°) grid and have no sign to preserve.

use std::f64::consts::TAU;

/// Rule for the knot slopes of the cubic Hermite interpolant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Slopes {
    Monotone,
    Parabolic,
}

/// Knots around one interpolation interval `[x[1], x[2]]` and the position `t ∈ [0, 1]` of the
/// query inside it. `x[0]` and `x[3]` are used for the end slopes only when present.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stencil {
    /// Indices of the four knots (`idx[0]`, `idx[3]` meaningless when absent).
    pub idx: [usize; 4],
    /// Abscissae of the four knots (unwrapped for periodic axes).
    pub x: [f64; 4],
    pub has_prev: bool,
    pub has_next: bool,
    /// Position in the interval; for a single-knot axis the interval is degenerate and t = 0.
    pub t: f64,
    /// True when the axis has one knot only: the value is that knot's value.
    pub single: bool,
    pub slopes: Slopes,
}

impl Stencil {
    /// A degenerate stencil on one knot.
    fn single(idx: usize, x: f64) -> Self {
        Stencil {
            idx: [idx; 4],
            x: [x; 4],
            has_prev: false,
            has_next: false,
            t: 0.0,
            single: true,
            slopes: Slopes::Monotone,
        }
    }

    /// Interpolated value from the knot values `y` (indexed like `idx`).
    pub fn eval(&self, y: [f64; 4]) -> f64 {
        if self.single {
            return y[1];
        }
        let h = self.x[2] - self.x[1];
        let d = (y[2] - y[1]) / h;
        let (m1, m2) = self.knot_slopes(y, d);
        let t = self.t;
        let t2 = t * t;
        let t3 = t2 * t;
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        h00 * y[1] + h10 * h * m1 + h01 * y[2] + h11 * h * m2
    }

    /// The interpolant as weights on the four knot values, Σ w_k y_k, for a rule that is linear
    /// in the data ([`Slopes::Parabolic`], or a single knot); None for the monotone rule, whose
    /// slopes depend nonlinearly on the data.
    pub fn weights(&self) -> Option<[f64; 4]> {
        if self.slopes == Slopes::Monotone && !self.single {
            return None;
        }
        Some(std::array::from_fn(|k| {
            let mut y = [0.0; 4];
            y[k] = 1.0;
            self.eval(y)
        }))
    }

    /// Slopes at the two interval ends, given the secant `d` of the interval.
    fn knot_slopes(&self, y: [f64; 4], d: f64) -> (f64, f64) {
        let mono = self.slopes == Slopes::Monotone;
        let h = self.x[2] - self.x[1];
        let m1 = if self.has_prev {
            let hp = self.x[1] - self.x[0];
            interior_slope(hp, (y[1] - y[0]) / hp, h, d, mono)
        } else if self.has_next {
            let hn = self.x[3] - self.x[2];
            end_slope(h, d, hn, (y[3] - y[2]) / hn, mono)
        } else {
            d
        };
        let m2 = if self.has_next {
            let hn = self.x[3] - self.x[2];
            interior_slope(h, d, hn, (y[3] - y[2]) / hn, mono)
        } else if self.has_prev {
            let hp = self.x[1] - self.x[0];
            end_slope(h, d, hp, (y[1] - y[0]) / hp, mono)
        } else {
            d
        };
        (m1, m2)
    }
}

/// Slope at an interior knot between intervals of widths `h0`, `h1` and secants `d0`, `d1`.
/// Monotone: zero at a local extremum of the data, otherwise the weighted harmonic mean.
/// Parabolic: slope of the parabola through the three knots.
fn interior_slope(h0: f64, d0: f64, h1: f64, d1: f64, monotone: bool) -> f64 {
    if !monotone {
        return (h1 * d0 + h0 * d1) / (h0 + h1);
    }
    if d0 * d1 <= 0.0 {
        return 0.0;
    }
    let w1 = 2.0 * h1 + h0;
    let w2 = h1 + 2.0 * h0;
    (w1 + w2) / (w1 / d0 + w2 / d1)
}

/// One-sided three-point (parabola) slope at an end knot, for the interval `h0`, `d0` adjacent
/// to the end and the next one `h1`, `d1`; limited to preserve shape when `monotone`.
fn end_slope(h0: f64, d0: f64, h1: f64, d1: f64, monotone: bool) -> f64 {
    let m = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if !monotone {
        m
    } else if m * d0 <= 0.0 {
        0.0
    } else if d0 * d1 <= 0.0 && m.abs() > (3.0 * d0).abs() {
        3.0 * d0
    } else {
        m
    }
}

/// Relative tolerance at the ends of a non-periodic axis.
const END_TOL: f64 = 1e-6;

/// Where a query lies relative to an ascending set of knots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Locate {
    Below,
    Above,
    Inside(Stencil),
}

/// Monotone (PCHIP) stencil for `x` on strictly ascending knots `xs` (non-periodic). Queries within a
/// relative 1e-6 of the end knots (the printing precision of WAMIT files) are clamped onto them.
pub(crate) fn locate(xs: &[f64], x: f64) -> Locate {
    let n = xs.len();
    let (first, last) = match (xs.first(), xs.last()) {
        (Some(&f), Some(&l)) => (f, l),
        _ => return Locate::Below,
    };
    let tol = END_TOL * first.abs().max(last.abs()).max(1e-300);
    if x < first - tol {
        return Locate::Below;
    }
    if x > last + tol {
        return Locate::Above;
    }
    if n == 1 {
        return Locate::Inside(Stencil::single(0, first));
    }
    let x = x.clamp(first, last);
    // Index j of the interval [xs[j], xs[j+1]] containing x.
    let j = xs.partition_point(|&k| k <= x).saturating_sub(1).min(n - 2);
    let get = |k: usize| xs[k];
    let has_prev = j >= 1;
    let has_next = j + 2 < n;
    let idx = [j.saturating_sub(1), j, j + 1, (j + 2).min(n - 1)];
    let xv = [get(idx[0]), get(idx[1]), get(idx[2]), get(idx[3])];
    let t = (x - xv[1]) / (xv[2] - xv[1]);
    Locate::Inside(Stencil { idx, x: xv, has_prev, has_next, t, single: false, slopes: Slopes::Monotone })
}

/// Wrap an angle into [0, 2π).
pub(crate) fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    if w >= TAU { 0.0 } else { w }
}

/// A circular axis of headings (radians, strictly ascending in [0, 2π)). It is periodic when
/// it covers the whole circle, i.e. when its largest circular gap is at most twice the second
/// largest; otherwise the largest gap is outside the data and the covered arc runs from the
/// knot after that gap, counter-clockwise, to the knot before it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CircularAxis {
    knots: Vec<f64>,
    periodic: bool,
    /// Index of the first knot of the covered arc (non-periodic case).
    start: usize,
}

/// Tolerance on headings at the ends of a non-periodic arc \[rad\].
const HEADING_TOL: f64 = 1e-9;

impl CircularAxis {
    /// `knots` must be strictly ascending in [0, 2π) and non-empty (checked by the caller).
    pub fn new(knots: Vec<f64>) -> Self {
        let n = knots.len();
        let gap = |i: usize| {
            if i + 1 < n { knots[i + 1] - knots[i] } else { knots[0] + TAU - knots[n - 1] }
        };
        let mut gaps: Vec<(f64, usize)> = (0..n).map(|i| (gap(i), i)).collect();
        gaps.sort_by(|a, b| b.0.total_cmp(&a.0));
        let (periodic, start) = match gaps.as_slice() {
            [] | [_] => (false, 0),
            [(g0, i0), (g1, _), ..] => {
                if *g0 <= 2.0 * *g1 {
                    (true, 0)
                } else {
                    (false, (i0 + 1) % n)
                }
            }
        };
        CircularAxis { knots, periodic, start }
    }

    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    pub fn is_periodic(&self) -> bool {
        self.periodic
    }

    /// Covered arc `(from, to)` in radians, `to` possibly above 2π when the arc crosses 0.
    pub fn arc(&self) -> (f64, f64) {
        let n = self.knots.len();
        if self.periodic {
            return (0.0, TAU);
        }
        let from = self.knots[self.start];
        let last = (self.start + n - 1) % n;
        let to = if last < self.start { self.knots[last] + TAU } else { self.knots[last] };
        (from, to)
    }

    /// Unwrapped abscissa and index of virtual knot `j` counted from `start`.
    fn virtual_knot(&self, j: isize) -> (usize, f64) {
        let n = self.knots.len() as isize;
        let k = self.start as isize + j;
        let turns = k.div_euclid(n);
        let i = k.rem_euclid(n) as usize;
        (i, self.knots[i] + TAU * turns as f64)
    }

    /// Parabolic-slope stencil for heading `beta` [rad, any value], or None when it lies outside
    /// the arc.
    pub fn locate(&self, beta: f64) -> Option<Stencil> {
        let n = self.knots.len() as isize;
        let q = wrap_angle(beta);
        if self.periodic {
            // Interval j (virtual, from 0) with x_j <= q < x_{j+1}; j = -1 below the first knot.
            let j = self.knots.partition_point(|&k| k <= q) as isize - 1;
            let ks = [j - 1, j, j + 1, j + 2].map(|v| self.virtual_knot(v));
            let x = ks.map(|k| k.1);
            let t = (q - x[1]) / (x[2] - x[1]);
            return Some(Stencil {
                idx: ks.map(|k| k.0),
                x,
                has_prev: true,
                has_next: true,
                t,
                single: false,
                slopes: Slopes::Parabolic,
            });
        }
        let (from, to) = self.arc();
        let mut u = from + wrap_angle(q - from);
        if u > to + HEADING_TOL && u >= from + TAU - HEADING_TOL {
            u = from;
        }
        if u > to + HEADING_TOL {
            return None;
        }
        let xs: Vec<f64> = (0..n).map(|j| self.virtual_knot(j).1).collect();
        match locate(&xs, u.min(to)) {
            Locate::Inside(mut s) => {
                s.idx = s.idx.map(|j| self.virtual_knot(j as isize).0);
                s.slopes = Slopes::Parabolic;
                Some(s)
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
        match locate(xs, x) {
            Locate::Inside(s) => s.eval(s.idx.map(|i| ys[i])),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn pchip_is_exact_on_linear_data_and_at_knots() {
        let xs = [0.0, 0.3, 1.0, 1.1, 2.5];
        let ys: Vec<f64> = xs.iter().map(|x| 2.0 - 3.0 * x).collect();
        for x in [0.0, 0.1, 0.3, 0.77, 1.05, 2.0, 2.5] {
            assert!((interp(&xs, &ys, x) - (2.0 - 3.0 * x)).abs() < 1e-13);
        }
        let ys = [1.0, -2.0, 5.0, 0.5, 0.7];
        for (x, y) in xs.iter().zip(ys) {
            assert!((interp(&xs, &ys, *x) - y).abs() < 1e-14);
        }
    }

    #[test]
    fn heading_weights_reproduce_the_interpolant() {
        // Non-uniform periodic headings; data = smooth periodic function.
        let knots: Vec<f64> =
            (0..24).map(|i| (i as f64 * 15.0 + if i % 3 == 0 { 2.0 } else { 0.0 }).to_radians()).collect();
        let ax = CircularAxis::new(knots.clone());
        let y: Vec<f64> = knots.iter().map(|b| (2.0 * b).sin() + 0.3 * b.cos()).collect();
        for deg in [-170.0, -89.5, 0.0, 3.3, 181.0, 359.9] {
            let s = ax.locate(f64::to_radians(deg)).unwrap();
            let w = s.weights().unwrap();
            let by_weights: f64 = s.idx.iter().zip(w).map(|(&i, w)| w * y[i]).sum();
            assert!((by_weights - s.eval(s.idx.map(|i| y[i]))).abs() < 1e-14);
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-14, "constants are reproduced");
        }
        // The monotone rule is not linear in the data: no weights.
        let xs = [0.0, 1.0, 2.0, 3.0];
        let Locate::Inside(s) = locate(&xs, 1.5) else { panic!() };
        assert!(s.weights().is_none());
    }

    #[test]
    fn pchip_does_not_overshoot_monotone_data() {
        // A step-like monotone data set: a cubic spline overshoots, PCHIP must not.
        let xs = [0.0, 1.0, 2.0, 3.0, 4.0];
        let ys = [0.0, 0.0, 0.0, 1.0, 1.0];
        for k in 0..=400 {
            let v = interp(&xs, &ys, k as f64 * 0.01);
            assert!((0.0..=1.0).contains(&v), "{v}");
        }
        assert_eq!(locate(&xs, -0.1), Locate::Below);
        assert_eq!(locate(&xs, 4.1), Locate::Above);
    }

    #[test]
    fn periodic_axis_wraps_and_half_circle_does_not() {
        let deg = |d: f64| d.to_radians();
        let full = CircularAxis::new((0..24).map(|k| deg(15.0 * k as f64)).collect());
        assert!(full.is_periodic());
        let s = full.locate(deg(352.5)).unwrap();
        assert_eq!((s.idx[1], s.idx[2]), (23, 0));
        assert!((s.t - 0.5).abs() < 1e-12);
        let half = CircularAxis::new((0..=12).map(|k| deg(15.0 * k as f64)).collect());
        assert!(!half.is_periodic());
        assert!(half.locate(deg(180.0)).is_some());
        assert!(half.locate(deg(-1e-12)).is_some());
        assert!(half.locate(deg(200.0)).is_none());
        // An arc crossing zero: -90..90 stored as [0, 90] ∪ [270, 360).
        let mut k: Vec<f64> = (0..=6).map(|k| deg(15.0 * k as f64)).collect();
        k.extend((18..24).map(|k| deg(15.0 * k as f64)));
        let arc = CircularAxis::new(k);
        assert!(!arc.is_periodic());
        assert!(arc.locate(deg(-45.0)).is_some() && arc.locate(deg(95.0)).is_none());
    }
}
