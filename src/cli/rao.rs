//! `floatbridge rao`: regular-wave response amplitude operators.

use super::ModelArgs;
use floatbridge::frequency::response::{self, Quantity, Response};
use floatbridge::frequency::solve::{DirectionalTransfer, RaoSolver};
use floatbridge::model::{args as check_args, limits};
use floatbridge::report::dof_figure::DofFigureBuilder;
use floatbridge::report::figures::{RaoFigureBuilder, RaoPoint};
use floatbridge::report::table::{Format, FormatChoice, Provenance, TableMeta, TableWriter};
use floatbridge::report::transfer::{self, TransferTable};
use floatbridge::{Error, Result};
use std::path::{Path, PathBuf};

/// RAOs (amplitude per metre of wave amplitude, phase) of the paper's response quantities for
/// one or more wave directions; writes DIR/rao.csv (or rao.parquet) and DIR/rao.svg (the paper's
/// Fig. 6 layout up to 6 directions, one period × direction heat map per response beyond).
///
/// Directions are solved a chunk at a time and each chunk's rows are written before the next is
/// solved, so memory does not grow with the number of directions.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Wave direction [deg], direction of propagation counter-clockwise from X (repeatable).
    #[arg(long = "dir", required_unless_present = "dir_range", allow_hyphen_values = true)]
    pub dirs: Vec<f64>,
    /// Wave directions START:STOP:STEP [deg] (added to any --dir).
    #[arg(long = "dirs", value_name = "START:STOP:STEP", allow_hyphen_values = true)]
    pub dir_range: Option<String>,
    /// Wave periods START:STOP:STEP [s].
    #[arg(long, default_value = "3:16:0.02")]
    pub periods: String,
    /// Measured RAO points to overlay (CSV with the columns of rao.csv).
    #[arg(long)]
    pub measured: Option<PathBuf>,
    /// `all`: also write every DOF's transfer function (dofs.csv) and its heat maps (dofs.svg).
    #[arg(long)]
    pub dofs: Option<String>,
    /// Also every quantity (displacements and section forces) at this node index (repeatable).
    #[arg(long = "node")]
    pub nodes: Vec<usize>,
    /// Table format: csv, parquet, or auto (CSV up to 1 000 000 rows, Parquet beyond).
    #[arg(long, default_value = "auto")]
    pub format: FormatChoice,
    /// Output directory.
    #[arg(long, default_value = "outputs/rao")]
    pub out: PathBuf,
}

/// Complex values per solved chunk of directions (16 MB): bounds the working memory; the
/// 181-direction run with all responses takes 35 directions at a time. Smaller chunks cost time:
/// each chunk interpolates the excitation database at every frequency again.
const CHUNK_VALUES: usize = 1 << 20;

/// The whole in-memory result as the rao table (the in-memory path; `run` streams instead).
pub fn table<'a>(responses: &'a [Response], rao: &'a DirectionalTransfer) -> TransferTable<'a> {
    let provenance = Provenance::of_run(None).unwrap_or_default();
    TransferTable { responses, rao, meta: transfer::meta("rao", provenance) }
}

/// Solves `dirs` a chunk at a time and streams the rows to `path`; every chunk is also handed
/// to `figure`. Returns the number of rows.
pub fn stream_table(
    solver: &RaoSolver,
    responses: &[Response],
    dirs: &[f64],
    (path, format): (&Path, Format),
    meta: &TableMeta,
    mut figure: Option<&mut dyn FnMut(&DirectionalTransfer)>,
) -> Result<u64> {
    let chunk = (CHUNK_VALUES / (responses.len() * solver.n_omega()).max(1)).max(1);
    let mut w = TableWriter::create(path, format, transfer::columns(), meta)?;
    let mut buf = DirectionalTransfer::default();
    for range in RaoSolver::direction_chunks(dirs.len(), chunk) {
        solver.directions_into(&dirs[range], &mut buf)?;
        transfer::write_rows(&mut w, responses, &buf)?;
        if let Some(f) = figure.as_deref_mut() {
            f(&buf);
        }
    }
    w.finish()
}

pub fn run(args: &Args) -> Result<()> {
    let periods = check_args::parse_range(&args.periods, "--periods", limits::MAX_PERIODS)?;
    let mut dirs = args.dirs.clone();
    if let Some(spec) = &args.dir_range {
        dirs.extend(check_args::parse_range(spec, "--dirs", limits::MAX_DIRECTIONS)?);
    }
    check_args::directions(&dirs, "--dir/--dirs")?;
    check_args::output_dir(&args.out)?;
    let analysis = args.model.analysis(None)?;
    let bridge = analysis.bridge();
    let mut responses = response::standard_set(bridge);
    for &n in &args.nodes {
        if n >= bridge.nodes.len() {
            return Err(Error::Usage(format!("--node {n}: the model has nodes 0..{}", bridge.nodes.len() - 1)));
        }
        responses.extend(response::at_node(bridge, n));
    }
    let dofs = match args.dofs.as_deref() {
        None => None,
        Some("all") => Some(response::all_dofs(bridge)),
        Some(other) => return Err(Error::Usage(format!("--dofs `{other}`: only `all` is supported"))),
    };
    let measured = match &args.measured {
        Some(m) => read_measured(m)?,
        None => Vec::new(),
    };
    let provenance = args.model.provenance()?;
    let solver = analysis.rao_solver(&responses, &periods)?;
    let off = bridge.model().analysis.direction_offset;
    let fig_dirs: Vec<f64> = dirs.iter().map(|d| d + off).collect();
    let mut figure = RaoFigureBuilder::new(&responses, &fig_dirs, &periods);
    let rows = transfer::row_count(responses.len(), dirs.len(), periods.len());
    let (path, format) = args.format.path_in(&args.out, "rao", rows);
    let meta = transfer::meta("rao", provenance.clone());
    stream_table(&solver, &responses, &dirs, (&path, format), &meta, Some(&mut |c| figure.add(c)))?;
    drop(solver);
    println!(
        "wrote {} ({} responses × {} directions × {} periods)",
        path.display(),
        responses.len(),
        dirs.len(),
        periods.len()
    );
    if let Some(all) = dofs {
        let solver = analysis.rao_solver(&all, &periods)?;
        let rows = transfer::row_count(all.len(), dirs.len(), periods.len());
        let (p, format) = args.format.path_in(&args.out, "dofs", rows);
        let node_s: Vec<f64> = bridge.nodes.iter().map(|n| n.s).collect();
        let mut dof_fig = DofFigureBuilder::new(&all, &node_s, &fig_dirs, &periods);
        let meta = transfer::meta("dofs", provenance);
        stream_table(&solver, &all, &dirs, (&p, format), &meta, Some(&mut |c| dof_fig.add(c)))?;
        println!("wrote {}", p.display());
        let svg = args.out.join("dofs.svg");
        dof_fig.finish().write_svg(&svg)?;
        println!("wrote {}", svg.display());
    }
    let svg = args.out.join("rao.svg");
    figure.finish(&measured).write_svg(&svg)?;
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
