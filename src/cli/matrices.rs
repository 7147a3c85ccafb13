//! `floatbridge matrices`: exports the system matrices (Matrix Market) so that other tools can
//! check our numbers.

use super::ModelArgs;
use floatbridge::frequency::solve::{self, DirectionalExcitation, IncidentExcitation};
use floatbridge::hydro::PontoonHydro;
use floatbridge::numeric::blocktri::BlockTridiag;
use floatbridge::report::output::{CsvTable, fmt_f64, write_text_atomic};
use floatbridge::report::table::{Column, FormatChoice, TableOut};
use floatbridge::{C64, Result};
use nalgebra::DMatrix;
use std::fmt::Write;
use std::path::PathBuf;

/// Writes M, C (Rayleigh), K (elastic + restoring) over all DOFs (girder frames, constraints not
/// applied; the constrained DOFs are listed in dofs.csv, or dofs.parquet), and at each requested frequency the
/// pontoons' A(ω), B(ω) (6P × 6P node DOFs) and excitation F(ω, θ) (6P × directions, complex).
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Frequency [rad/s] for A, B and F (repeatable).
    #[arg(long = "omega")]
    pub omegas: Vec<f64>,
    /// Wave direction [deg] for F (repeatable; default −90).
    #[arg(long = "dir", allow_hyphen_values = true)]
    pub dirs: Vec<f64>,
    /// Format of the DOF table dofs.csv: csv, parquet, or auto (the matrices are always Matrix
    /// Market files).
    #[arg(long, default_value = "csv")]
    pub format: FormatChoice,
    /// Output directory.
    #[arg(long, default_value = "outputs/matrices")]
    pub out: PathBuf,
}

fn mm_real(a: &DMatrix<f64>, comment: &str) -> String {
    let nnz = a.iter().filter(|v| **v != 0.0).count();
    let mut s =
        format!("%%MatrixMarket matrix coordinate real general\n% {comment}\n{} {} {nnz}\n", a.nrows(), a.ncols());
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            if a[(i, j)] != 0.0 {
                let _ = writeln!(s, "{} {} {}", i + 1, j + 1, fmt_f64(a[(i, j)]));
            }
        }
    }
    s
}

fn mm_complex(a: &DMatrix<C64>, comment: &str) -> String {
    let mut s = format!("%%MatrixMarket matrix array complex general\n% {comment}\n{} {}\n", a.nrows(), a.ncols());
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            let _ = writeln!(s, "{} {}", fmt_f64(a[(i, j)].re), fmt_f64(a[(i, j)].im));
        }
    }
    s
}

fn dense(b: &BlockTridiag<f64>) -> DMatrix<f64> {
    b.to_dense()
}

pub fn run(args: &Args) -> Result<()> {
    for &w in &args.omegas {
        floatbridge::model::args::positive(w, "--omega")?;
    }
    floatbridge::model::args::directions(&args.dirs, "--dir")?;
    floatbridge::model::args::output_dir(&args.out)?;
    let bridge = args.model.bridge()?;
    let m = &bridge.matrices;
    let out = &args.out;
    write_text_atomic(
        &out.join("M.mtx"),
        &mm_real(&dense(&m.mass), "structural mass [t, t·m, t·m²], girder-frame node DOFs"),
    )?;
    write_text_atomic(
        &out.join("C.mtx"),
        &mm_real(&m.damping_dense(), "structural damping (Rayleigh, plus modal if structural_ratio) [kN·s/m ...]"),
    )?;
    write_text_atomic(
        &out.join("K.mtx"),
        &mm_real(&dense(&m.stiffness()), "stiffness: elastic + water-plane + dead-load restoring [kN/m ...]"),
    )?;
    let mut dofs = CsvTable::new(["dof", "node", "s_m", "component", "constrained"]);
    let comp = ["ux", "uy", "uz", "rx", "ry", "rz"];
    for d in 0..bridge.n_dof() {
        dofs.push_row([
            d.to_string(),
            (d / 6).to_string(),
            fmt_f64(bridge.nodes[d / 6].s),
            comp[d % 6].to_string(),
            bridge.fixed.contains(&d).to_string(),
        ]);
    }
    let tables = TableOut {
        dir: out.clone(),
        format: args.format.resolve(dofs.rows().len()),
        provenance: args.model.provenance()?,
    };
    let columns = vec![
        Column::int("dof"),
        Column::int("node"),
        Column::float("s_m", "m"),
        Column::text("component"),
        Column::text("constrained"),
    ];
    tables.write(
        "dofs",
        &dofs,
        columns,
        &[("dofs", "node-major: DOF 6 node + component; components ux uy uz rx ry rz in girder-frame node axes")],
    )?;
    let hydro = PontoonHydro::load(&bridge)?;
    solve::check_frequencies(&hydro, &args.omegas)?;
    let dirs = if args.dirs.is_empty() { vec![-90.0] } else { args.dirs.clone() };
    let env = &bridge.model().environment;
    let rad: Vec<f64> = dirs.iter().map(|d| d.to_radians()).collect();
    let exc = IncidentExcitation::new(&hydro, &rad, env.depth, env.g)?;
    let pdofs: Vec<String> = hydro.nodes.iter().flat_map(|&n| (0..6).map(move |r| (6 * n + r).to_string())).collect();
    for &w in &args.omegas {
        let r = hydro.radiation(w)?;
        let tag = format!("w{}", fmt_f64(w));
        let note = format!("at ω = {w} rad/s over pontoon node DOFs {}", pdofs.join(" "));
        write_text_atomic(&out.join(format!("A_{tag}.mtx")), &mm_real(&r.added_mass, &format!("added mass {note}")))?;
        write_text_atomic(
            &out.join(format!("B_{tag}.mtx")),
            &mm_real(&r.damping, &format!("radiation damping {note}")),
        )?;
        let mut f = DMatrix::zeros(pdofs.len(), dirs.len());
        exc.fill(w, &mut f)?;
        write_text_atomic(
            &out.join(format!("F_{tag}.mtx")),
            &mm_complex(&f, &format!("excitation per m wave amplitude, e^(+iωt), {note}, directions {dirs:?} deg")),
        )?;
    }
    println!("wrote {} (n_dof = {}, {} frequencies)", out.display(), bridge.n_dof(), args.omegas.len());
    Ok(())
}
