//! Standard deviation of the section forces and the sway along the girder in one of the paper's
//! tests: how fast MZG, MYG, QYG, QZG, MXG and YG change between a measurement position and the
//! force gauge that measures it (Pos1 at s = −211.2 m, its gauge at the section joint s = −200 m).
//!
//! Run: `cargo run --release --example section_profile -- [case] [direction offset, deg]
//! [model overrides ...]`, e.g. `-- 532 0.5 girder.f_ei=1.16`. Prints one line per girder node
//! of the half bridge s ≤ 0: s \[m\], then the standard deviations (kN·m, kN, m).

use floatbridge::analysis::{self, Analysis, Responses, SeaOptions};
use floatbridge::frequency::response::{self, Quantity, Response};

const FORCES: [Quantity; 5] = [Quantity::MZG, Quantity::MYG, Quantity::QYG, Quantity::QZG, Quantity::MXG];

fn main() -> floatbridge::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let case = args.first().map_or("532", String::as_str);
    let offset = match args.get(1) {
        Some(s) => s.parse().map_err(|_| floatbridge::Error::Usage(format!("direction offset: not a number: {s}")))?,
        None => 0.0,
    };
    let overrides: Vec<String> = args.iter().skip(2).cloned().collect();
    let a = Analysis::open(&analysis::paper_model_path(), &overrides)?;
    let b = a.bridge();
    let mut list: Vec<Response> = Vec::new();
    let nodes: Vec<usize> = (0..b.nodes.len()).filter(|&i| b.nodes[i].s <= 1e-6).collect();
    for &i in &nodes {
        let name = format!("{:.1}", b.nodes[i].s);
        list.extend(FORCES.iter().map(|&q| response::section_force(b, q, &name, i)));
        list.push(response::displacement(Quantity::YG, &name, i));
    }
    let opts = SeaOptions { direction_offset_deg: offset, responses: Responses::Custom(list), ..Default::default() };
    let r = a.sea_response(case, &opts)?;
    println!("# test {case}, direction offset {offset:+} deg; std of MZG MYG QYG QZG MXG [kN m, kN], YG [m]");
    println!("s_m,MZG,MYG,QYG,QZG,MXG,YG");
    for (k, &i) in nodes.iter().enumerate() {
        let row: Vec<String> = r.stats[6 * k..6 * k + 6].iter().map(|s| format!("{:.4e}", s.std)).collect();
        println!("{:.1},{}", b.nodes[i].s, row.join(","));
    }
    Ok(())
}
