//! Mode labels stay unique when a half-wave count repeats (the default bridge has two torsion
//! modes with five half waves): the longer period keeps `RX5`, the next is `RX5b`.

use crate::support::common;
use floatbridge::frequency::modal;

#[test]
fn mode_labels_are_unique_and_keep_their_base() {
    let bridge = common::default_bridge(&[]);
    let modes = modal::analyse_bridge(&bridge, 20, false).unwrap();
    let mut labels: Vec<&str> = modes.iter().map(|m| m.label.as_str()).collect();
    let n = labels.len();
    labels.sort();
    labels.dedup();
    assert_eq!(labels.len(), n, "duplicate labels: {:?}", modes.iter().map(|m| &m.label).collect::<Vec<_>>());
    for (i, m) in modes.iter().enumerate() {
        let base = format!("{}{}", m.dominant.name(), m.half_waves);
        assert!(m.label.starts_with(&base), "{} from {base}", m.label);
        if m.label != base {
            // A suffixed label follows the plain one at a longer period.
            let first = modes.iter().position(|x| x.label == base).expect("plain label present");
            assert!(first < i && modes[first].period >= m.period);
        }
    }
}
