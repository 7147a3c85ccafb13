//! `floatbridge rao`: regular-wave response amplitude operators.

use super::ModelArgs;
use floatbridge::frequency::response::{self, Quantity, Response};
use floatbridge::frequency::solve::{self, DirectionalTransfer};
use floatbridge::model::{args as check_args, limits};
use floatbridge::report::figures::RaoPoint;
use floatbridge::report::output::{CsvTable, fmt_f64};
use floatbridge::{Error, Result};
use std::path::PathBuf;

/// RAOs (amplitude per metre of wave amplitude, phase) of the paper's response quantities for
/// one or more wave directions; writes DIR/rao.csv and DIR/rao.svg (the paper's Fig. 6 layout).
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Wave direction [deg], direction of propagation counter-clockwise from X (repeatable).
    #[arg(long = "dir", required = true, allow_hyphen_values = true)]
    pub dirs: Vec<f64>,
    /// Wave periods START:STOP:STEP [s].
    #[arg(long, default_value = "3:16:0.02")]
    pub periods: String,
    /// Measured RAO points to overlay (CSV with the columns of rao.csv).
    #[arg(long)]
    pub measured: Option<PathBuf>,
    /// `all`: also write every DOF's transfer function (dofs.csv).
    #[arg(long)]
    pub dofs: Option<String>,
    /// Also every quantity (displacements and section forces) at this node index (repeatable).
    #[arg(long = "node")]
    pub nodes: Vec<usize>,
    /// Output directory.
    #[arg(long, default_value = "outputs/rao")]
    pub out: PathBuf,
}

/// Parses START:STOP:STEP into an ascending list of at most `limit` values (see
/// [`floatbridge::model::args::parse_range`]).
pub fn parse_range(spec: &str, what: &str, limit: usize) -> Result<Vec<f64>> {
    floatbridge::model::args::parse_range(spec, what, limit)
}

/// rao.csv rows.
pub fn table(responses: &[Response], rao: &DirectionalTransfer) -> CsvTable {
    let mut t = CsvTable::new([
        "response",
        "position",
        "direction_deg",
        "period_s",
        "omega_rad_s",
        "amplitude",
        "phase_deg",
        "unit",
    ]);
    for (r, resp) in responses.iter().enumerate() {
        for (j, th) in rao.directions.iter().enumerate() {
            for (w, vals) in rao.omegas.iter().zip(&rao.values).rev() {
                let h = vals[(r, j)];
                t.push_row([
                    resp.quantity.name().to_string(),
                    resp.position.clone(),
                    fmt_f64(th.to_degrees()),
                    fmt_f64(2.0 * std::f64::consts::PI / w),
                    fmt_f64(*w),
                    fmt_f64(h.norm()),
                    fmt_f64(h.arg().to_degrees()),
                    resp.unit().to_string(),
                ]);
            }
        }
    }
    t
}

pub fn run(args: &Args) -> Result<()> {
    let periods = parse_range(&args.periods, "--periods", limits::MAX_PERIODS)?;
    check_args::directions(&args.dirs, "--dir")?;
    check_args::output_dir(&args.out)?;
    let bridge = args.model.bridge()?;
    let mut responses = response::standard_set(&bridge);
    for &n in &args.nodes {
        if n >= bridge.nodes.len() {
            return Err(Error::Usage(format!("--node {n}: the model has nodes 0..{}", bridge.nodes.len() - 1)));
        }
        responses.extend(response::at_node(&bridge, n));
    }
    let rao = solve::raos(&bridge, &responses, &periods, &args.dirs)?;
    let path = args.out.join("rao.csv");
    table(&responses, &rao).write(&path)?;
    println!(
        "wrote {} ({} responses × {} directions × {} periods)",
        path.display(),
        responses.len(),
        args.dirs.len(),
        periods.len()
    );
    match args.dofs.as_deref() {
        None => {}
        Some("all") => {
            let all = response::all_dofs(&bridge);
            let t = solve::raos(&bridge, &all, &periods, &args.dirs)?;
            let p = args.out.join("dofs.csv");
            table(&all, &t).write(&p)?;
            println!("wrote {}", p.display());
        }
        Some(other) => return Err(Error::Usage(format!("--dofs `{other}`: only `all` is supported"))),
    }
    let measured = match &args.measured {
        Some(m) => read_measured(m)?,
        None => Vec::new(),
    };
    let svg = args.out.join("rao.svg");
    floatbridge::report::figures::rao_figure(&responses, &rao, &measured).write_svg(&svg)?;
    println!("wrote {}", svg.display());
    Ok(())
}

/// Reads measured RAO points from a CSV with the columns of rao.csv (response, position,
/// direction_deg, period_s, amplitude; other columns ignored).
pub fn read_measured(path: &std::path::Path) -> Result<Vec<RaoPoint>> {
    let file = path.display().to_string();
    let mut rdr = csv::Reader::from_path(path).map_err(|e| Error::input(&file, "(file)", e.to_string()))?;
    let headers = rdr.headers().map_err(|e| Error::input(&file, "(header)", e.to_string()))?.clone();
    let col =
        |name: &str| headers.iter().position(|h| h == name).ok_or_else(|| Error::input(&file, name, "missing column"));
    let (cq, cp, cd, ct, ca) =
        (col("response")?, col("position")?, col("direction_deg")?, col("period_s")?, col("amplitude")?);
    let mut out = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| Error::Parse { file: file.clone(), line, message: e.to_string() })?;
        let num = |c: usize, what: &str| -> Result<f64> {
            rec.get(c).and_then(|v| v.trim().parse::<f64>().ok()).filter(|v| v.is_finite()).ok_or_else(|| {
                Error::Parse { file: file.clone(), line, message: format!("{what} is not a finite number") }
            })
        };
        let q = rec.get(cq).unwrap_or("");
        let quantity = Quantity::parse(q).ok_or_else(|| Error::Parse {
            file: file.clone(),
            line,
            message: format!("unknown response `{q}`"),
        })?;
        out.push(RaoPoint {
            quantity,
            position: rec.get(cp).unwrap_or("").to_string(),
            direction_deg: num(cd, "direction_deg")?,
            period_s: num(ct, "period_s")?,
            amplitude: num(ca, "amplitude")?,
        });
    }
    Ok(out)
}
