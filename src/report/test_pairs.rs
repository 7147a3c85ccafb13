//! Test 532 against test 530, per metre of Hs, for the quantities of both paper tables
//! (`validation/table6.md`).
//!
//! R = (σ/Hs in test 532) / (σ/Hs in test 530), for the measurements, SIMO-RIFLEX (−89.5°) and
//! ours. The two long-crested seas (Tp 6.89 s against 4.81 s) meet the same structure. Any
//! factor that scales a response equally in both tests therefore cancels from R, and so from
//! measured R / ours R: a stiffness, a mass, a uniform excitation error or an instrument gain.
//! What is left tests only how the transfer function's frequency dependence meets the two
//! spectra (see `validation/horizontal_response.md` §9).

use std::fmt::Write;

use crate::report::paper::{Table6Row, Table8Row};

/// One quantity's ratios R (532 over 530, per metre of Hs).
#[derive(Debug, Clone, PartialEq)]
pub struct PairRatio {
    /// Response name (`YG`, `MZG`, …).
    pub response: String,
    /// Position name (`Pos1`, `End1`, …).
    pub position: String,
    /// Measured R.
    pub measured: f64,
    /// SIMO-RIFLEX's R (Table 6 at −89.5°, Table 8).
    pub simo: f64,
    /// Our R; `None` where our results lack the quantity.
    pub ours: Option<f64>,
}

/// The ratios for every quantity of Table 8 that Table 6 also has. `hs532` is test 532's
/// significant wave height \[m\] (Table 6 gives σ, Table 8 σ/Hs). `ours(response, position)`
/// gives our (σ in test 532, σ/Hs in test 530), in the tables' units.
pub fn pair_ratios(
    t6: &[Table6Row],
    t8: &[Table8Row],
    hs532: f64,
    ours: impl Fn(&str, &str) -> Option<(f64, f64)>,
) -> Vec<PairRatio> {
    t8.iter()
        .filter_map(|r8| {
            let r6 = t6.iter().find(|r| r.response == r8.response && r.position == r8.position)?;
            let ratio = |a: f64, b: f64| a / hs532 / b;
            Some(PairRatio {
                response: r8.response.clone(),
                position: r8.position.clone(),
                measured: ratio(r6.measured, r8.measured_530),
                simo: ratio(r6.simo_riflex_m89p5, r8.simo_riflex_530),
                ours: ours(&r8.response, &r8.position).map(|(a, b)| ratio(a, b)),
            })
        })
        .collect()
}

/// The Markdown section of `validation/table6.md` for `ratios` (from [`pair_ratios`]).
pub fn pair_ratios_markdown(ratios: &[PairRatio]) -> String {
    let mut s = String::from(
        "## Test 532 against test 530, per metre of Hs\n\nR = (std/Hs in test 532) / (std/Hs in test 530), at −89.5°. A factor that scales a response equally in both tests (a stiffness, a mass, the excitation, an instrument gain) cancels from R, so measured R / ours R tests only how the transfer function's frequency dependence meets the two seas (Tp 6.89 s and 4.81 s).\n\n",
    );
    let _ = writeln!(s, "| response | position | measured R | SIMO-RIFLEX R | ours R | measured R / ours R |");
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    // A zero standard deviation (a quantity the symmetric sea does not excite) would make a
    // ratio infinite or NaN: such cells are written as "–", never as a non-finite number.
    let cell = |v: Option<f64>| v.filter(|x| x.is_finite() && *x > 0.0).map_or("–".into(), |x| format!("{x:.2}"));
    for r in ratios {
        let rel = r.ours.map(|o| r.measured / o);
        let (m, si, o, q) = (cell(Some(r.measured)), cell(Some(r.simo)), cell(r.ours), cell(rel));
        let _ = writeln!(s, "| {} | {} | {m} | {si} | {o} | {q} |", r.response, r.position);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t6(measured: f64, simo: f64) -> Table6Row {
        Table6Row {
            test: "532".into(),
            response: "MZG".into(),
            position: "Pos3".into(),
            unit: "kNm".into(),
            measured,
            simo_riflex_m89p0: f64::NAN,
            simo_riflex_m89p5: simo,
            simo_riflex_m90p0: f64::NAN,
        }
    }

    fn t8(measured: f64, simo: f64) -> Table8Row {
        Table8Row {
            response: "MZG".into(),
            position: "Pos3".into(),
            unit: "kNm/m".into(),
            measured_530: measured,
            measured_533: f64::NAN,
            simo_riflex_530: simo,
            simo_riflex_533: f64::NAN,
        }
    }

    #[test]
    fn a_factor_common_to_both_tests_cancels_and_one_test_alone_does_not() {
        // Table 6's MZG Pos3 (3.61e4 kN·m, SIMO 3.76e4) and Table 8's (2.87e4, SIMO 3.72e4 kN·m/m).
        let (a, b) = ([t6(3.61e4, 3.76e4)], [t8(2.87e4, 3.72e4)]);
        let ours = |scale532: f64, scale530: f64| {
            pair_ratios(&a, &b, 1.32, |_, _| Some((2.55e4 * scale532, 2.905e4 * scale530)))[0].clone()
        };
        let base = ours(1.0, 1.0);
        assert!((base.measured - 3.61e4 / 1.32 / 2.87e4).abs() < 1e-12);
        assert!((base.simo - 3.76e4 / 1.32 / 3.72e4).abs() < 1e-12);
        // A stiffness or gain error common to both tests: R is unchanged.
        let common = ours(1.37, 1.37);
        assert!((common.ours.unwrap() / base.ours.unwrap() - 1.0).abs() < 1e-12);
        // An error in one test's sea: R moves by exactly that factor.
        let one = ours(1.2, 1.0);
        assert!((one.ours.unwrap() / base.ours.unwrap() - 1.2).abs() < 1e-12);
        // A quantity missing from our results is reported as missing, not as a number.
        let none = pair_ratios(&a, &b, 1.32, |_, _| None);
        assert!(none[0].ours.is_none());
        assert!(pair_ratios_markdown(&none).contains("| – | – |"));
        // A quantity our symmetric sea does not excite in test 530 (σ = 0): no inf or NaN.
        let zero = pair_ratios(&a, &b, 1.32, |_, _| Some((2.55e4, 0.0)));
        let md = pair_ratios_markdown(&zero);
        assert!(!md.contains("inf") && !md.contains("NaN"), "{md}");
    }

    #[test]
    fn only_quantities_in_both_tables_are_compared() {
        let a = [t6(1.0, 1.0)];
        let mut other = t8(1.0, 1.0);
        other.position = "Pos5".into();
        assert!(pair_ratios(&a, &[other], 1.32, |_, _| Some((1.0, 1.0))).is_empty());
    }
}
