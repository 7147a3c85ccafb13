//! `floatbridge reproduce`: the main job. Runs the paper's analyses on the model and writes
//! outputs/ (results and figures) and validation/ (comparisons with the paper's tables).

use super::ValidationArgs;
use floatbridge::Result;
use floatbridge::analysis::{Analysis, ModeOptions, RaoOptions, SeaOptions};
use floatbridge::model::calibrated::CalibratedModel;
use floatbridge::report::figures;
use floatbridge::report::output::write_text_atomic;
use floatbridge::report::paper::{self, Table5Row, Table6Row, Table8Row};
use floatbridge::report::reproduce as report;
use floatbridge::report::sea_response::{stats_rows, stats_table};
use floatbridge::statistics::sea_response::SeaResponse;
use std::path::PathBuf;
use std::time::Instant;

/// Runs modes (f_EI = 1.00, 1.16, coupled database), static tests, layout check, RAOs, the
/// irregular-wave tests 530–534 and 540 and a direction sweep, and writes the validation tables.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: ValidationArgs,
    /// Output directory for results and figures.
    #[arg(long, default_value = "outputs")]
    pub out: PathBuf,
}

/// The withheld tests of the calibrated model's blind predictions, each at its declared direction
/// plus the calibrated model's own offset (`analysis.direction_offset`).
const BLIND_CASES: [&str; 3] = ["531", "534", "540"];

/// The calibrated model's responses in the withheld tests, if `calibrated.toml` lies beside the
/// model file ([`floatbridge::model::calibrated`]).
fn blind_calibrated(args: &Args, model: &std::path::Path) -> Result<Option<report::CalibratedBlind>> {
    let path = model.with_file_name("calibrated.toml");
    let Some(cal) = CalibratedModel::load(&path)? else { return Ok(None) };
    let overrides = [args.common.model.set.clone(), cal.overrides.clone()].concat();
    let a = Analysis::open_with_seas(model, &overrides, args.common.seastates.as_deref())?;
    let offset = a.model().model.analysis.direction_offset;
    let results = BLIND_CASES
        .iter()
        .map(|c| {
            Ok((c.to_string(), a.sea_state(c)?.direction_deg + offset, a.sea_response(c, &SeaOptions::default())?))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Some(report::CalibratedBlind { model: cal, results }))
}

fn step(name: &str, t0: Instant) {
    println!("[{:7.1} s] {name}", t0.elapsed().as_secs_f64());
}

pub fn run(args: &Args) -> Result<()> {
    let t0 = Instant::now();
    let nominal = args.common.model.analysis(args.common.seastates.as_deref())?;
    let (file, bridge) = (nominal.model(), nominal.bridge());
    let paper = args
        .common
        .paper
        .clone()
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/validation/paper")));
    let seas = nominal.seastates()?;
    let hydro = nominal.hydro()?;
    let out = &args.out;
    let val = &args.common.validation;

    // Layout and statics.
    write_text_atomic(&val.join("layout.md"), &report::layout_md(&file.path, &args.common.model.set)?)?;
    write_text_atomic(&val.join("static.md"), &report::static_md(bridge)?)?;
    step("layout and static tests", t0);

    // Modes.
    let modes = |n_modes| ModeOptions { n_modes, frequency_dependent: true };
    let variant = |set: &str| Analysis::open(&file.path, &[args.common.model.set.clone(), vec![set.into()]].concat());
    let m100 = nominal.modes(&modes(16))?;
    let m116 = variant("girder.f_ei=1.16")?.modes(&modes(16))?;
    let mcpl = variant("hydrodynamics.interaction=true")?.modes(&modes(12))?;
    super::modes::write_csv(&m100, &out.join("modes/modes.csv"))?;
    super::modes::write_csv(&m116, &out.join("modes/modes_fei116.csv"))?;
    figures::mode_shapes_figure(bridge, &m100[..m100.len().min(12)]).write_svg(&out.join("modes/modes.svg"))?;
    let t5: Vec<Table5Row> = paper::read_csv(&paper.join("table5_modes.csv"))?;
    let mut modes_text = report::modes_md(&t5, &m100, &m116, &mcpl, hydro, bridge)?;
    modes_text += &report::peaks_md(&file.path, &args.common.model.set, seas)?;
    write_text_atomic(&val.join("modes.md"), &modes_text)?;
    step("modal analyses (f_EI 1.00, 1.16, coupled database)", t0);

    // RAOs.
    let periods =
        floatbridge::model::args::parse_range("3:16:0.05", "periods", floatbridge::model::limits::MAX_PERIODS)?;
    let raos =
        nominal.raos(&RaoOptions { periods, directions_deg: vec![-90.0, -89.5, -67.5], ..Default::default() })?;
    super::rao::table(&raos.responses, &raos.transfer).write(&out.join("rao/rao.csv"))?;
    figures::rao_figure(&raos.responses, &raos.transfer, &[]).write_svg(&out.join("rao/rao.svg"))?;
    step("RAOs at -90, -89.5, -67.5 deg", t0);

    // Irregular waves.
    let run = |case: &str, dir: f64| -> Result<SeaResponse> {
        let offset = dir - nominal.sea_state(case)?.direction_deg;
        nominal.sea_response(case, &SeaOptions { direction_offset_deg: offset, ..Default::default() })
    };
    let mut results: Vec<(String, f64, SeaResponse)> = Vec::new();
    for (case, dir) in [
        ("532", -89.0),
        ("532", -89.5),
        ("532", -90.0),
        ("530", -89.5),
        ("533", -89.5),
        ("530", -90.0),
        ("533", -90.0),
        ("531", -89.5),
        ("534", -89.5),
        ("540", -89.5),
        ("540", -90.0),
    ] {
        let r = run(case, dir)?;
        step(
            &format!(
                "test {case} at {dir} deg ({} directions, {} drag iterations)",
                r.directions.len(),
                r.drag.iterations
            ),
            t0,
        );
        results.push((case.into(), dir, r));
    }
    let get = |c: &str, d: f64| {
        results.iter().find(|(x, y, _)| x == c && (*y - d).abs() < 1e-9).map(|x| &x.2).expect("computed above")
    };
    for d in [-89.0, -89.5, -90.0] {
        let mut t = stats_table();
        for (_, dd, r) in results.iter().filter(|(_, dd, _)| (*dd - d).abs() < 1e-9) {
            let _ = dd;
            stats_rows(&mut t, r);
        }
        t.write(&out.join(format!("stats/stats_{}.csv", dir_tag(d))))?;
    }
    let fig7: Vec<(String, &SeaResponse)> =
        [-89.0, -89.5, -90.0].iter().map(|d| (format!("532 at {d}°"), get("532", *d))).collect();
    figures::spectra_figure("Test 532: directional sensitivity of response spectra", &fig7, &figures::FIG7_RESPONSES)
        .write_svg(&out.join("stats/spectra_532.svg"))?;
    let t6: Vec<Table6Row> = paper::read_csv(&paper.join("table6_test532_std.csv"))?;
    let t8: Vec<Table8Row> = paper::read_csv(&paper.join("table8_std_per_hs_530_533.csv"))?;
    let hs = |c: &str| seas.case(c).map(|s| s.hs());
    let md = report::table6_md(
        &t6,
        &t8,
        [get("532", -89.0), get("532", -89.5), get("532", -90.0)],
        [(get("530", -89.5), get("533", -89.5)), (get("530", -90.0), get("533", -90.0))],
        [hs("530")?, hs("533")?, hs("532")?],
    );
    write_text_atomic(&val.join("table6.md"), &md)?;
    let calibrated = blind_calibrated(args, &file.path)?;
    write_text_atomic(&val.join("blind.md"), &report::blind_md(&results, seas, calibrated.as_ref())?)?;
    step("validation tables", t0);

    // Inter-pontoon interaction (issue 12): the scattering model against the direct BEM reference.
    let inter = floatbridge::report::interaction::interaction_markdown(
        &floatbridge::report::interaction::InteractionReportInputs {
            model: &file.path,
            overrides: &args.common.model.set,
            paper: &paper,
            seastates: seas,
            data: &PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/hydro/interaction")),
        },
    )?;
    write_text_atomic(&val.join("interaction.md"), &inter)?;
    step("interaction report", t0);

    // Direction sweep.
    let sea = seas.case("532")?;
    let sdirs =
        floatbridge::model::args::parse_range("-95:-85:0.1", "dirs", floatbridge::model::limits::MAX_DIRECTIONS)?;
    let base = get("532", -90.0);
    let ts = Instant::now();
    let stds = nominal.sweep("532", base, &sdirs.iter().map(|d| d - sea.direction_deg).collect::<Vec<_>>())?;
    let sweep_s = ts.elapsed().as_secs_f64();
    let mut t =
        floatbridge::report::output::CsvTable::new(["case", "direction_deg", "response", "position", "unit", "std"]);
    for (d, row) in sdirs.iter().zip(&stds) {
        for (r, s) in base.responses.iter().zip(row) {
            t.push_row([
                "532".to_string(),
                floatbridge::report::output::fmt_f64(*d),
                r.quantity.name().into(),
                r.position.clone(),
                r.unit().into(),
                floatbridge::report::output::fmt_f64(*s),
            ]);
        }
    }
    t.write(&out.join("sweep/sweep.csv"))?;
    figures::sweep_figure("Test 532: std against wave direction", &base.responses, &sdirs, &stds)
        .write_svg(&out.join("sweep/sweep.svg"))?;
    step(&format!("direction sweep, {} directions in {:.3} s", sdirs.len(), sweep_s), t0);
    println!("done: results in {}, reports in {}", out.display(), val.display());
    Ok(())
}

fn dir_tag(d: f64) -> String {
    format!("m{}", format!("{:.1}", d.abs()).replace('.', "p"))
}
