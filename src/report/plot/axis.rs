//! Axis ranges and tick marks.
//!
//! An [`Axis`] works in *plot space*: the data value itself on a linear axis, its base-10
//! logarithm on a log axis. Data values that cannot be shown (NaN, ±inf, and values ≤ 0 on a log
//! axis) map to `None` and are treated as gaps.

/// One axis of a panel: scale and visible range in plot space (`lo < hi`, both finite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Axis {
    pub log: bool,
    pub lo: f64,
    pub hi: f64,
}

/// Tick marks of an axis, in plot space: labelled major ticks and unlabelled minor grid lines.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Ticks {
    pub major: Vec<(f64, String)>,
    pub minor: Vec<f64>,
}

/// How to choose the range of an axis from its data.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RangeRule {
    /// Fraction of the data span added on each side.
    pub margin: f64,
    /// Extend a linear range so that it contains zero (bar charts).
    pub include_zero: bool,
}

impl Axis {
    /// Maps a data value to plot space, or `None` if it cannot be shown on this scale.
    pub fn plot_coord(&self, v: f64) -> Option<f64> {
        plot_coord(v, self.log)
    }

    /// Chooses the axis range: `explicit` (data units) if given, otherwise the span of the
    /// displayable `values` widened by `rule`. A constant series gets a span of ±10 % (±1 if
    /// zero; ±half a decade on a log axis) and an axis without data gets [0, 1] ([1, 10] on a
    /// log axis).
    ///
    /// Errors with a message if `explicit` is not an increasing pair of displayable values.
    pub fn fit(
        values: impl IntoIterator<Item = f64>,
        log: bool,
        explicit: Option<(f64, f64)>,
        rule: RangeRule,
    ) -> Result<Axis, String> {
        if let Some((a, b)) = explicit {
            return match (plot_coord(a, log), plot_coord(b, log)) {
                (Some(lo), Some(hi)) if lo < hi => Ok(Axis { log, lo, hi }),
                _ => Err(format!(
                    "range ({a}, {b}) must be increasing and finite{}",
                    if log { " and positive on a log axis" } else { "" }
                )),
            };
        }
        let (mut lo, mut hi) = values
            .into_iter()
            .filter_map(|v| plot_coord(v, log))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if rule.include_zero && !log && lo <= hi {
            lo = lo.min(0.0);
            hi = hi.max(0.0);
        }
        if lo > hi {
            return Ok(Axis { log, lo: 0.0, hi: 1.0 });
        }
        if lo == hi {
            let half = if log {
                0.5
            } else if lo == 0.0 {
                1.0
            } else {
                0.1 * lo.abs()
            };
            return Ok(Axis { log, lo: lo - half, hi: hi + half });
        }
        let pad = rule.margin * (hi - lo);
        let zero_lo = rule.include_zero && !log && lo == 0.0;
        let zero_hi = rule.include_zero && !log && hi == 0.0;
        Ok(Axis { log, lo: if zero_lo { lo } else { lo - pad }, hi: if zero_hi { hi } else { hi + pad } })
    }

    /// Ticks for this axis with at most about `max_major` labelled ticks (at least 2).
    pub fn ticks(&self, max_major: usize) -> Ticks {
        let max_major = max_major.max(2);
        if self.log {
            log_ticks(self.lo, self.hi, max_major)
        } else {
            Ticks { major: at_least_two_ticks(self.lo, self.hi, max_major, |v| v), minor: Vec::new() }
        }
    }
}

fn plot_coord(v: f64, log: bool) -> Option<f64> {
    match (v.is_finite(), log) {
        (false, _) => None,
        (true, false) => Some(v),
        (true, true) if v > 0.0 => Some(v.log10()),
        _ => None,
    }
}

/// A step `m·10^k` (m ∈ {1, 2, 2.5, 5}) giving at most `max_ticks` ticks over `span`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Step {
    mantissa: f64,
    exp: i32,
}

impl Step {
    fn value(self) -> f64 {
        self.mantissa * 10f64.powi(self.exp)
    }

    /// The next smaller nice step (5 → 2.5 → 2 → 1 → 0.5 …).
    fn finer(self) -> Step {
        let (mantissa, exp) = if self.mantissa == 5.0 {
            (2.5, self.exp)
        } else if self.mantissa == 2.5 {
            (2.0, self.exp)
        } else if self.mantissa == 2.0 {
            (1.0, self.exp)
        } else {
            (5.0, self.exp - 1)
        };
        Step { mantissa, exp }
    }

    /// Decimal places needed to print multiples of this step exactly.
    fn decimals(self) -> usize {
        let extra = usize::from(self.mantissa == 2.5);
        (-self.exp).max(0) as usize + extra
    }
}

fn nice_step(span: f64, max_ticks: usize) -> Step {
    let raw = span / (max_ticks.saturating_sub(1).max(1)) as f64;
    let exp = raw.log10().floor() as i32;
    let base = 10f64.powi(exp);
    let mantissa = [1.0, 2.0, 2.5, 5.0, 10.0].into_iter().find(|&m| m * base >= raw * (1.0 - 1e-9)).unwrap_or(10.0);
    if mantissa == 10.0 { Step { mantissa: 1.0, exp: exp + 1 } } else { Step { mantissa, exp } }
}

/// Linear ticks for about `max_ticks` labels, refined until at least two fall in the range.
fn at_least_two_ticks(lo: f64, hi: f64, max_ticks: usize, plot_to_data: impl Fn(f64) -> f64) -> Vec<(f64, String)> {
    let mut step = nice_step(plot_to_data(hi) - plot_to_data(lo), max_ticks);
    loop {
        let ticks = linear_ticks(lo, hi, step, &plot_to_data);
        if ticks.len() >= 2 || step.exp < -300 {
            return ticks;
        }
        step = step.finer();
    }
}

/// Multiples of `step` in data space lying inside the plot-space range `[lo, hi]` (mapped to
/// data space by `plot_to_data`), labelled with [`format_tick`]. Returns data-space values.
fn linear_ticks(lo: f64, hi: f64, step: Step, plot_to_data: impl Fn(f64) -> f64) -> Vec<(f64, String)> {
    let (dlo, dhi) = (plot_to_data(lo), plot_to_data(hi));
    let s = step.value();
    let tol = 1e-9 * s;
    let first = ((dlo - tol) / s).ceil() as i64;
    let last = ((dhi + tol) / s).floor() as i64;
    let magnitude = dlo.abs().max(dhi.abs());
    (first..=last)
        .map(|i| {
            let v = i as f64 * s;
            (v, format_tick(v, step, magnitude))
        })
        .collect()
}

/// Formats a tick value that is a multiple of `step`: plain decimals with just enough digits,
/// or exponent notation (`2e5`, `1.5e-4`) when the axis magnitude is ≥ 1e5 or < 1e-3.
fn format_tick(v: f64, step: Step, magnitude: f64) -> String {
    if !(1e-3..1e5).contains(&magnitude) {
        if v.abs() < 1e-9 * step.value() {
            return "0".to_string();
        }
        // Round to the step's precision, then print the shortest form ("5e5", "1.5e6").
        let own_exp = v.abs().log10().floor() as i32;
        let digits = (own_exp - step.exp).max(0) as usize + usize::from(step.mantissa == 2.5);
        let rounded: f64 = format!("{v:.digits$e}").parse().unwrap_or(v);
        return format!("{rounded:e}");
    }
    format!("{:.*}", step.decimals(), v)
}

/// Label of the power of ten `10^k`.
fn format_decade(k: i32) -> String {
    if (-3..=4).contains(&k) { format!("{}", 10f64.powi(k)) } else { format!("1e{k}") }
}

fn log_ticks(lo: f64, hi: f64, max_major: usize) -> Ticks {
    let eps = 1e-9;
    let k0 = (lo - eps).ceil() as i32;
    let k1 = (hi + eps).floor() as i32;
    let decades = if k1 >= k0 { (k1 - k0 + 1) as usize } else { 0 };
    let in_range = |v: f64| v >= lo - eps && v <= hi + eps;
    // Mantissas 1..9 of every decade touching the range, as minor grid lines.
    let all_minor = || {
        ((lo.floor() as i32)..=(hi.ceil() as i32))
            .flat_map(|k| (1..10).map(move |m| (m as f64 * 10f64.powi(k)).log10()))
            .filter(|&v| in_range(v))
    };
    if decades >= 2 {
        let every = decades.div_ceil(max_major).max(1) as i32;
        let major: Vec<(f64, String)> =
            (k0..=k1).filter(|k| (k - k0) % every == 0).map(|k| (k as f64, format_decade(k))).collect();
        let minor = if every == 1 && decades <= 8 { all_minor().collect() } else { Vec::new() };
        return Ticks { major, minor };
    }
    // Less than two decades: label 1, 2, 5 × 10^k if that gives at least two ticks.
    let candidates: Vec<(f64, String)> = ((lo.floor() as i32)..=(hi.ceil() as i32))
        .flat_map(|k| [1.0, 2.0, 5.0].map(|m| (m, k)))
        .filter_map(|(m, k)| {
            let v = m * 10f64.powi(k);
            let p = v.log10();
            in_range(p).then(|| (p, format_tick(v, Step { mantissa: m, exp: k }, v)))
        })
        .collect();
    if candidates.len() >= 2 && candidates.len() <= max_major {
        return Ticks { major: candidates, minor: all_minor().collect() };
    }
    // Narrow range: linear ticks in data space.
    let major = at_least_two_ticks(lo, hi, max_major, |p| 10f64.powf(p))
        .into_iter()
        .filter(|(v, _)| *v > 0.0)
        .map(|(v, s)| (v.log10(), s))
        .collect();
    Ticks { major, minor: Vec::new() }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RULE: RangeRule = RangeRule { margin: 0.05, include_zero: false };

    #[test]
    fn fit_ignores_non_finite_and_pads() {
        let a = Axis::fit([1.0, f64::NAN, 3.0, f64::INFINITY], false, None, RULE).unwrap();
        assert!((a.lo - 0.9).abs() < 1e-12 && (a.hi - 3.1).abs() < 1e-12, "{a:?}");
    }

    #[test]
    fn fit_log_ignores_non_positive() {
        let a =
            Axis::fit([-1.0, 0.0, 10.0, 1000.0], true, None, RangeRule { margin: 0.0, include_zero: false }).unwrap();
        assert_eq!((a.lo, a.hi), (1.0, 3.0));
    }

    #[test]
    fn fit_constant_and_empty() {
        let c = Axis::fit([2.0, 2.0], false, None, RULE).unwrap();
        assert!(c.lo < 2.0 && c.hi > 2.0);
        let z = Axis::fit([0.0], false, None, RULE).unwrap();
        assert_eq!((z.lo, z.hi), (-1.0, 1.0));
        let e = Axis::fit([f64::NAN], true, None, RULE).unwrap();
        assert!(e.lo < e.hi);
    }

    #[test]
    fn fit_bars_keep_zero_baseline() {
        let a = Axis::fit([1.0, 4.0], false, None, RangeRule { margin: 0.05, include_zero: true }).unwrap();
        assert_eq!(a.lo, 0.0);
        assert!(a.hi > 4.0);
    }

    #[test]
    fn fit_rejects_bad_explicit_range() {
        assert!(Axis::fit([], true, Some((0.0, 10.0)), RULE).is_err());
        assert!(Axis::fit([], false, Some((2.0, 1.0)), RULE).is_err());
        assert!(Axis::fit([], false, Some((f64::NAN, 1.0)), RULE).is_err());
    }

    #[test]
    fn linear_ticks_are_nice_and_inside() {
        let t = Axis { log: false, lo: -0.13, hi: 2.07 }.ticks(6);
        let labels: Vec<&str> = t.major.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(labels, ["0.0", "0.5", "1.0", "1.5", "2.0"]);
        for (v, _) in &t.major {
            assert!(*v >= -0.13 && *v <= 2.07);
        }
        let t = Axis { log: false, lo: 0.0, hi: 1e6 }.ticks(6);
        assert_eq!(t.major[1].1, "2e5");
    }

    #[test]
    fn tick_labels_distinct_increasing_inside() {
        let ranges: [(f64, f64); 9] = [
            (0.0, 1.0),
            (-0.13, 2.07),
            (1e-7, 3e-6),
            (-1.2e6, 3.2e6),
            (99.0, 101.0),
            (2.0, 2.1),
            (-5.0, -4.999),
            (0.0, 1e15),
            (1e5, 1.0001e5),
        ];
        for log in [false, true] {
            for &(a, b) in &ranges {
                let axis = if log {
                    match Axis::fit([a.abs().max(1e-9), b.abs()], true, None, RULE) {
                        Ok(ax) => ax,
                        Err(_) => continue,
                    }
                } else {
                    Axis { log, lo: a, hi: b }
                };
                for max in [2, 4, 7, 10] {
                    let t = axis.ticks(max);
                    assert!(t.major.len() >= 2, "{axis:?} {max}: {t:?}");
                    for w in t.major.windows(2) {
                        assert!(w[0].0 < w[1].0, "{axis:?}: {t:?}");
                        assert_ne!(w[0].1, w[1].1, "{axis:?}: {t:?}");
                    }
                    for (p, _) in &t.major {
                        let tol = 1e-9 * (axis.hi - axis.lo).abs().max(1e-300);
                        assert!(*p >= axis.lo - tol && *p <= axis.hi + tol, "{axis:?}: {t:?}");
                    }
                }
            }
        }
        let t = Axis { log: false, lo: 0.0, hi: 1.6e6 }.ticks(5);
        let labels: Vec<&str> = t.major.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(labels, ["0", "5e5", "1e6", "1.5e6"]);
    }

    #[test]
    fn log_ticks_decades_and_narrow_ranges() {
        let t = Axis { log: true, lo: -2.0, hi: 1.0 }.ticks(8);
        let labels: Vec<&str> = t.major.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(labels, ["0.01", "0.1", "1", "10"]);
        assert_eq!(t.minor.len(), 28);
        // Within one decade: 1-2-5 labels.
        let t = Axis { log: true, lo: 0.1, hi: 0.9 }.ticks(8);
        let labels: Vec<&str> = t.major.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(labels, ["2", "5"]);
        // Very narrow: still at least two ticks.
        let t = Axis { log: true, lo: 0.30, hi: 0.32 }.ticks(6);
        assert!(t.major.len() >= 2, "{t:?}");
        for (p, _) in &t.major {
            assert!(*p >= 0.30 - 1e-9 && *p <= 0.32 + 1e-9);
        }
    }
}
