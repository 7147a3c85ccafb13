//! The modal analysis pinned to the numbers of the faer build (commit 6da0d04, December 2026),
//! recorded before the eigenproblems moved to nalgebra (`numeric::eigen`, `frequency::poles`):
//! labels, undamped periods, damped periods and damping ratios of the default bridge, with the
//! added mass at each mode's frequency and with A∞ (the calibration loop's path).
//!
//! The pinned model is the default bridge as it was then, with Table 2's pontoon roll inertia
//! 1.47e5 t·m² (the default now derives 2.00e5, `inputs/bridge.toml`); the override keeps this a
//! test of the numerics, not of the inputs.
//!
//! Tolerances: the per-mode added-mass iteration stops at 1e-6 relative in ω, so the undamped
//! periods may move by round-off times the iteration's sensitivity (4e-7 measured); the damped
//! poles are iterated to 1e-7 (moved by 5e-9 measured).

use crate::support::common;
use floatbridge::frequency::modal;

/// (label, period [s], damped period [s], damping ratio), frequency-dependent added mass.
const ITERATED: [(&str, f64, f64, f64); 17] = [
    ("Y2", 9.804077410945e+00, 9.802701684181e+00, 1.474205139742e-02),
    ("Z1", 6.076834989007e+00, 6.199008307117e+00, 1.773457927147e-01),
    ("Z2", 5.878507583725e+00, 5.982077186759e+00, 1.687110016793e-01),
    ("Z3", 5.305925610322e+00, 5.352627363286e+00, 1.343040967421e-01),
    ("RX1", 5.099034422274e+00, 5.089974951069e+00, 3.821859982813e-02),
    ("Y3", 4.691562035597e+00, 4.690021203246e+00, 4.195141710192e-02),
    ("Z4", 4.523659619899e+00, 4.539896538140e+00, 8.790831883116e-02),
    ("RX2", 4.164822241563e+00, 4.178770249413e+00, 4.090421931871e-02),
    ("Z5", 3.700131403101e+00, 3.702215133945e+00, 3.685105400645e-02),
    ("RX3", 3.417323833974e+00, 3.424352539899e+00, 2.290528896426e-02),
    ("RX4", 3.368077256977e+00, 3.367797795828e+00, 8.498444287135e-03),
    ("Z6", 3.098016795874e+00, 3.098179898508e+00, 1.449188539377e-02),
    ("RX5", 2.917877791820e+00, 2.917851875408e+00, 5.237911002604e-03),
    ("RX6", 2.709743146417e+00, 2.709746450612e+00, 4.821262623874e-03),
    ("Y4", 2.378247418775e+00, 2.379702358820e+00, 2.233566645506e-02),
    ("RX5b", 2.236279515712e+00, 2.236295172977e+00, 4.958121679807e-03),
    ("RX6b", 2.235782852390e+00, 2.235802654037e+00, 4.956677291653e-03),
];

/// The same with A∞ (`modes --a-inf-only`).
const A_INF: [(&str, f64, f64, f64); 17] = [
    ("Y2", 9.292805500573e+00, 9.802701688174e+00, 1.474205318190e-02),
    ("Z1", 6.486271037414e+00, 6.199008467042e+00, 1.773458026855e-01),
    ("Z2", 6.311609899931e+00, 5.982077305000e+00, 1.687110129809e-01),
    ("Z3", 5.758937096869e+00, 5.352627387645e+00, 1.343041043560e-01),
    ("RX1", 5.177392429210e+00, 5.089974940963e+00, 3.821859722483e-02),
    ("Z4", 4.942501058690e+00, 4.539896540548e+00, 8.790831256391e-02),
    ("Y3", 4.602972309023e+00, 4.690021160387e+00, 4.195142117334e-02),
    ("RX2", 4.341419264878e+00, 4.178770251554e+00, 4.090423260507e-02),
    ("Z5", 3.966325248101e+00, 3.702215077442e+00, 3.685107453730e-02),
    ("RX3", 3.552966160877e+00, 3.424352539823e+00, 2.290528899843e-02),
    ("RX4", 3.392117270374e+00, 3.367797802732e+00, 8.498443578025e-03),
    ("Z6", 3.257217652840e+00, 3.098179895013e+00, 1.449188611575e-02),
    ("RX5", 2.948256249164e+00, 2.917851875459e+00, 5.237911000774e-03),
    ("RX6", 2.739559457311e+00, 2.709746452711e+00, 4.821262591627e-03),
    ("Y4", 2.439201554210e+00, 2.379702358247e+00, 2.233566676140e-02),
    ("RX5b", 2.252418747587e+00, 2.236295174480e+00, 4.958121834194e-03),
    ("RX6b", 2.251931615393e+00, 2.235802655937e+00, 4.956677485251e-03),
];

/// The pontoon inertia of the pinned build: paper Table 2 as printed (roll, pitch, yaw) [t·m²].
const TABLE2_ROLL_INERTIA: &str = "pontoon_type.inertia=[1.47e5, 4.42e4, 2.40e5]";

fn check(frequency_dependent: bool, pinned: &[(&str, f64, f64, f64)]) {
    let bridge = common::default_bridge(&[TABLE2_ROLL_INERTIA]);
    let modes = modal::analyse_bridge(&bridge, 20, frequency_dependent).unwrap();
    assert_eq!(modes.len(), pinned.len());
    for (m, &(label, period, damped, zeta)) in modes.iter().zip(pinned) {
        assert_eq!(m.label, label);
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(rel(m.period, period) < 1e-6, "{label}: T {} vs {period}", m.period);
        assert!(rel(m.damped_period, damped) < 1e-6, "{label}: damped T {} vs {damped}", m.damped_period);
        assert!(rel(m.damping_ratio, zeta) < 1e-5, "{label}: ζ {} vs {zeta}", m.damping_ratio);
    }
}

#[test]
fn modes_with_the_added_mass_at_their_frequency_match_the_faer_build() {
    check(true, &ITERATED);
}

#[test]
fn modes_with_infinite_frequency_added_mass_match_the_faer_build() {
    check(false, &A_INF);
}
