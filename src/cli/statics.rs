//! `floatbridge static`: the paper's static load tests.

use super::ModelArgs;
use floatbridge::Result;
use floatbridge::report::output::{CsvTable, fmt_f64};
use floatbridge::report::table::{Column, FormatChoice, TableOut};
use floatbridge::structure::statics::{self, StaticLoad};
use std::path::PathBuf;

/// Static point loads in girder axes; prints and writes the displacements at every position.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Load as POSITION:COMP=VALUE[,COMP=VALUE] with COMP in FX FY FZ MX MY MZ [kN, kNm],
    /// POSITION a name (Pos1..Pos5, End1, End2) or s=ARC (m). Repeatable.
    #[arg(long, required = true, value_name = "SPEC")]
    pub load: Vec<String>,
    /// Table format: csv, parquet, or auto (CSV for a table this small).
    #[arg(long, default_value = "csv")]
    pub format: FormatChoice,
    /// Output directory for static.csv (or .parquet).
    #[arg(long, default_value = "outputs/static")]
    pub out: PathBuf,
}

pub fn run(args: &Args) -> Result<()> {
    let loads: Vec<StaticLoad> = args
        .load
        .iter()
        .map(|l| statics::parse_load(l).map_err(|e| floatbridge::Error::Usage(format!("--load: {e}"))))
        .collect::<Result<Vec<_>>>()?
        .concat();
    floatbridge::model::args::output_dir(&args.out)?;
    let analysis = args.model.analysis(None)?;
    let (bridge, sol) = (analysis.bridge(), analysis.static_loads(&loads)?.solution);
    let mut t = CsvTable::new(["position", "s_m", "xg_m", "yg_m", "zg_m", "rxg_deg", "ryg_deg", "rzg_deg"]);
    println!("{:>6} {:>9} {:>10} {:>10} {:>10} {:>10}", "pos", "s [m]", "YG [m]", "ZG [m]", "RXG [deg]", "RZG [deg]");
    for p in &bridge.positions {
        let u = |k: usize| sol.displacement[6 * p.node + k];
        let s = bridge.nodes[p.node].s;
        println!(
            "{:>6} {:>9.1} {:>10.4} {:>10.4} {:>10.4} {:>10.4}",
            p.name,
            s,
            u(1),
            u(2),
            u(3).to_degrees(),
            u(5).to_degrees()
        );
        t.push_row([
            p.name.clone(),
            fmt_f64(s),
            fmt_f64(u(0)),
            fmt_f64(u(1)),
            fmt_f64(u(2)),
            fmt_f64(u(3).to_degrees()),
            fmt_f64(u(4).to_degrees()),
            fmt_f64(u(5).to_degrees()),
        ]);
    }
    let out = TableOut {
        dir: args.out.clone(),
        format: args.format.resolve(t.rows().len()),
        provenance: args.model.provenance()?,
    };
    let columns = vec![
        Column::text("position"),
        Column::float("s_m", "m"),
        Column::float("xg_m", "m"),
        Column::float("yg_m", "m"),
        Column::float("zg_m", "m"),
        Column::float("rxg_deg", "deg"),
        Column::float("ryg_deg", "deg"),
        Column::float("rzg_deg", "deg"),
    ];
    let loads = args.load.join("; ");
    let path = out.write(
        "static",
        &t,
        columns,
        &[("axes", "displacements and rotations in girder axes (XG along the girder)"), ("loads", &loads)],
    )?;
    println!("wrote {}", path.display());
    Ok(())
}
