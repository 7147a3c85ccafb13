//! Standard deviations of the paper's test 532 (long-crested JONSWAP, Hs 1.32 m, Tp 6.89 s,
//! beam sea) with linearised drag, and the sensitivity of mid-span sway to the main direction,
//! through the front door.
//!
//! Run: `cargo run --release --example sea_state_532`

use floatbridge::Analysis;
use floatbridge::analysis::SeaOptions;

fn main() -> floatbridge::Result<()> {
    let bridge = Analysis::paper_bridge()?;
    let sea = bridge.sea_response("532", &SeaOptions::default())?;
    println!("test 532: drag linearisation converged in {} iterations", sea.drag.iterations);
    for (r, s) in sea.responses.iter().zip(&sea.stats).filter(|(r, _)| r.position == "Pos3") {
        println!("{:>4} {:>5}: std {:.4e} {}, Tz {:.2} s", r.quantity.name(), r.position, s.std, r.unit(), s.tz_s);
    }
    let offsets = [-1.0, -0.5, 0.0, 0.5, 1.0];
    let sweep = bridge.sweep("532", &sea, &offsets)?;
    let yg1 = sea.responses.iter().position(|r| r.quantity.name() == "YG" && r.position == "Pos1").unwrap();
    for (o, stds) in offsets.iter().zip(&sweep) {
        println!("direction offset {o:+.1} deg: YG Pos1 std {:.4} m", stds[yg1]);
    }
    Ok(())
}
