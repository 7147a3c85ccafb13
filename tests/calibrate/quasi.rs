//! Quasi-likelihood priors and the selection order. (1) Data whose stated uncertainties are all
//! three times too small (overdispersed ×9) must give the same calibration as the same data with
//! honest uncertainties (to a fraction of σ): the second pass weighs χ²/ĉ against the priors, the criterion χ²/ĉ, so a
//! common scale of the stated uncertainties cancels (the defining property of a
//! quasi-likelihood), up to ĉ's floor of 1 for the honest data. With
//! plain priors the prior loses weight against the inflated χ² and the estimate moves towards
//! the data's own value. (2) A true direction offset is chosen over `pontoon_layout`, whose four
//! parameters may lower χ² further but not the criterion: the candidates of a round are ranked by
//! the criterion, not by χ².

use crate::support::calibrate::*;

fn template() -> Vec<floatbridge::calibrate::Observation> {
    let mut t = stds("532", -90.0, &TABLE6);
    t.extend(stds("530", -90.0, &TABLE6));
    t
}

fn overdispersed(mut obs: Vec<floatbridge::calibrate::Observation>) -> Vec<floatbridge::calibrate::Observation> {
    obs.iter_mut().for_each(|o| o.uncertainty /= 3.0);
    obs
}

#[test]
fn a_common_scale_of_the_stated_uncertainties_cancels() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &["analysis.direction_offset=0.6", "analysis.drag_scale=1.6"], 7);
    let cands = ["wave_direction_offset", "drag_scale"];
    let honest = run(&input(s.clone(), data.clone(), &cands, &["case=530"]));
    let tight = run(&input(s.clone(), overdispersed(data.clone()), &cands, &["case=530"]));
    let mut plain_in = input(s, overdispersed(data), &cands, &["case=530"]);
    plain_in.quasi_prior = false;
    let plain = run(&plain_in);
    let d = |r: &floatbridge::calibrate::Report| found(r, "drag_scale", "drag_scale");
    let (h, t, p) = (d(&honest), d(&tight), d(&plain));
    eprintln!(
        "drag scale (true 1.6): honest {:.4} ± {:.4}, ×3 tight {:.4} ± {:.4}, tight with plain priors {:.4} ± {:.4}; effects {:?} / {:?} / {:?}",
        h.0,
        h.1,
        t.0,
        t.1,
        p.0,
        p.1,
        names(&honest),
        names(&tight),
        names(&plain)
    );
    assert_eq!(names(&honest), names(&tight));
    // One reweighting pass, ĉ from each pass-one fit: invariant to a fraction of σ, and at least
    // twice as close to the honest estimate as the plain priors.
    assert!((h.0 - t.0).abs() < 0.15 * h.1, "{h:?} vs {t:?}");
    assert!((h.1 / t.1 - 1.0).abs() < 0.25, "{h:?} vs {t:?}");
    assert!((p.0 - h.0).abs() > 2.0 * (t.0 - h.0).abs(), "plain priors {p:?} should move away from {h:?}");
}

#[test]
fn candidates_are_ranked_by_the_criterion_not_by_chi2() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &["analysis.direction_offset=0.6"], 7);
    let r = run(&input(s, data, &["pontoon_layout", "wave_direction_offset"], &["case=530"]));
    eprintln!("effects {:?}", names(&r));
    assert_eq!(names(&r), ["wave_direction_offset"]);
}
