//! RAOs of the paper's bridge in beam sea (−90°): mid-span sway, heave and roll per metre of
//! wave amplitude at a few periods, through the front door.
//!
//! Run: `cargo run --release --example beam_sea_raos`

use floatbridge::Analysis;
use floatbridge::analysis::RaoOptions;

fn main() -> floatbridge::Result<()> {
    let bridge = Analysis::paper_bridge()?;
    let periods = vec![4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0];
    let raos =
        bridge.raos(&RaoOptions { periods: periods.clone(), directions_deg: vec![-90.0], ..Default::default() })?;
    let pick = |q: &str| raos.responses.iter().position(|r| r.quantity.name() == q && r.position == "Pos3");
    let (y, z, rx) = (pick("YG").unwrap(), pick("ZG").unwrap(), pick("RXG").unwrap());
    println!("{:>6} {:>12} {:>12} {:>14}", "T [s]", "YG [m/m]", "ZG [m/m]", "RXG [deg/m]");
    for (i, t) in periods.iter().enumerate() {
        let v = &raos.transfer.values[i];
        println!("{t:>6.1} {:>12.4} {:>12.4} {:>14.4}", v[(y, 0)].norm(), v[(z, 0)].norm(), v[(rx, 0)].norm());
    }
    Ok(())
}
