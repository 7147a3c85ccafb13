//! `floatbridge reproduce`: the main job. Runs the paper's analyses on the model and writes
//! outputs/ (results and figures) and validation/ (comparisons with the paper's tables).

use super::{ModelArgs, ValidationArgs};
use floatbridge::Result;
use floatbridge::frequency::modal;
use floatbridge::frequency::response;
use floatbridge::frequency::solve::{self};
use floatbridge::hydro::PontoonHydro;
use floatbridge::report::figures;
use floatbridge::report::output::write_text_atomic;
use floatbridge::report::paper::{self, Table5Row, Table6Row, Table8Row};
use floatbridge::statistics::sea_response::{self, DragOptions, SeaResponse};
use floatbridge::structure::Bridge;
use floatbridge::structure::layout;
use floatbridge::structure::statics;
use floatbridge::waves::SeaStates;
use std::fmt::Write;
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

fn step(name: &str, t0: Instant) {
    println!("[{:7.1} s] {name}", t0.elapsed().as_secs_f64());
}

pub fn run(args: &Args) -> Result<()> {
    let t0 = Instant::now();
    let file = args.common.model.load()?;
    let bridge = Bridge::build(&file)?;
    let paper = args
        .common
        .paper
        .clone()
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/validation/paper")));
    let seas = SeaStates::load(args.common.seastates.clone().unwrap_or_else(super::stats::default_seastates))?;
    let hydro = PontoonHydro::load(&bridge)?;
    let out = &args.out;
    let val = &args.common.validation;

    // Layout and statics.
    write_text_atomic(&val.join("layout.md"), &layout_md(&args.common.model)?)?;
    write_text_atomic(&val.join("static.md"), &static_md(&bridge)?)?;
    step("layout and static tests", t0);

    // Modes.
    let m100 = modal::analyse_bridge(&bridge, 16, true)?;
    let b116 = Bridge::build(&floatbridge::model::ModelFile::load(
        &file.path,
        &[args.common.model.set.clone(), vec!["girder.f_ei=1.16".into()]].concat(),
    )?)?;
    let m116 = modal::analyse_bridge(&b116, 16, true)?;
    let bcpl = Bridge::build(&floatbridge::model::ModelFile::load(
        &file.path,
        &[args.common.model.set.clone(), vec!["hydrodynamics.interaction=true".into()]].concat(),
    )?)?;
    let mcpl = modal::analyse_bridge(&bcpl, 12, true)?;
    super::modes::write_csv(&m100, &out.join("modes/modes.csv"))?;
    super::modes::write_csv(&m116, &out.join("modes/modes_fei116.csv"))?;
    figures::mode_shapes_figure(&bridge, &m100[..m100.len().min(12)]).write_svg(&out.join("modes/modes.svg"))?;
    let t5: Vec<Table5Row> = paper::read_csv(&paper.join("table5_modes.csv"))?;
    let mut modes_text = modes_md(&t5, &m100, &m116, &mcpl, &hydro, &bridge)?;
    modes_text += &peaks_md(&file.path, &args.common.model.set, &seas)?;
    write_text_atomic(&val.join("modes.md"), &modes_text)?;
    step("modal analyses (f_EI 1.00, 1.16, coupled database)", t0);

    // RAOs.
    let resp = response::standard_set(&bridge);
    let periods =
        floatbridge::model::args::parse_range("3:16:0.05", "periods", floatbridge::model::limits::MAX_PERIODS)?;
    let dirs = [-90.0, -89.5, -67.5];
    let rao = solve::raos(&bridge, &resp, &periods, &dirs)?;
    super::rao::table(&resp, &rao).write(&out.join("rao/rao.csv"))?;
    figures::rao_figure(&resp, &rao, &[]).write_svg(&out.join("rao/rao.svg"))?;
    step("RAOs at -90, -89.5, -67.5 deg", t0);

    // Irregular waves.
    let drag = DragOptions::default();
    let omegas = sea_response::omega_grid(&bridge);
    let run = |case: &str, dir: f64| -> Result<SeaResponse> {
        let sea = seas.case(case)?;
        sea_response::analyse(&bridge, &hydro, &resp, sea, &omegas, dir - sea.direction_deg, &drag)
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
        let mut t = super::stats::stats_table();
        for (_, dd, r) in results.iter().filter(|(_, dd, _)| (*dd - d).abs() < 1e-9) {
            let _ = dd;
            super::stats::stats_rows(&mut t, r);
        }
        t.write(&out.join(format!("stats/stats_{}.csv", dir_tag(d))))?;
    }
    let fig7: Vec<(String, &SeaResponse)> =
        [-89.0, -89.5, -90.0].iter().map(|d| (format!("532 at {d}°"), get("532", *d))).collect();
    figures::spectra_figure(
        "Test 532: directional sensitivity of response spectra",
        &fig7,
        &super::stats::FIG7_RESPONSES,
    )
    .write_svg(&out.join("stats/spectra_532.svg"))?;
    let t6: Vec<Table6Row> = paper::read_csv(&paper.join("table6_test532_std.csv"))?;
    let t8: Vec<Table8Row> = paper::read_csv(&paper.join("table8_std_per_hs_530_533.csv"))?;
    let hs = |c: &str| seas.case(c).map(|s| s.hs());
    let mut md = String::from(
        "# Test 532 (paper Table 6) and tests 530/533 (paper Table 8)\n\nGenerated by `floatbridge reproduce` from the model as it is (no tuning to these tables). Factor = ours / measured. Nominal model: f_EI = 1.00, single-body hydrodynamics, linearised drag, 300 frequencies 0.1–3.0 rad/s.\n\n## Table 6: test 532, standard deviations\n\n",
    );
    md += &paper::table6_markdown(&t6, [get("532", -89.0), get("532", -89.5), get("532", -90.0)]);
    md += "\n## Table 8: std / Hs, tests 530 (no current) and 533 (0.92 m/s following current), at −89.5°\n\n";
    md += &paper::table8_markdown(&t8, get("530", -89.5), hs("530")?, get("533", -89.5), hs("533")?);
    md += "\nAt −90.0°:\n\n";
    md += &paper::table8_markdown(&t8, get("530", -90.0), hs("530")?, get("533", -90.0), hs("533")?);
    write_text_atomic(&val.join("table6.md"), &md)?;
    write_text_atomic(&val.join("blind.md"), &blind_md(&results, &seas)?)?;
    step("validation tables", t0);

    // Inter-pontoon interaction (issue 12): the scattering model against the direct BEM reference.
    let inter = floatbridge::report::interaction::interaction_markdown(
        &floatbridge::report::interaction::InteractionReportInputs {
            model: &file.path,
            overrides: &args.common.model.set,
            paper: &paper,
            seastates: &seas,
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
    let stds = sea_response::sweep(
        &bridge,
        &hydro,
        sea,
        base,
        &sdirs.iter().map(|d| d - sea.direction_deg).collect::<Vec<_>>(),
    )?;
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

fn layout_md(model: &ModelArgs) -> Result<String> {
    let file = model.load()?;
    let bridge = Bridge::build(&file)?;
    let base = layout::support_loads(&bridge)?;
    let mut s = String::from(
        "# Pontoon layout against the mass balance\n\nGenerated by `floatbridge reproduce` (same as `floatbridge layout`). The girder with everything it carries that is not on a pontoon rests on level rigid supports at the pontoons and the ends under gravity; each pontoon must carry its displacement minus its own mass and ballast, the ends nothing.\n\n",
    );
    let _ = writeln!(s, "Dry mass {:.1} t, displacement {:.1} t.\n", bridge.dry_mass, bridge.displacement);
    let _ = writeln!(
        s,
        "| support | s [m] | carried [t] | target [t] | difference [t] | d(carried)/ds of the pontoon pair [t/m] | d(End load)/ds [t/m] |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    let n = bridge.pontoons.len();
    for (k, l) in base.iter().enumerate() {
        // Sensitivity: move this pontoon and its mirror partner (and their ballast) outwards by 1 m.
        let sens = if k >= 1 && k <= n {
            let i = k - 1;
            let j = n - 1 - i;
            let mut ov = model.set.clone();
            let ds = 1.0;
            let pair = if i == j { vec![i] } else { vec![i, j] };
            for idx in pair {
                let sp = file.model.pontoons[idx].s;
                let moved = sp + ds * sp.signum();
                ov.push(format!("pontoons.{idx}.s={moved}"));
                for (m, pm) in file.model.point_masses.iter().enumerate() {
                    if pm.on_pontoon && (pm.s - sp).abs() < 0.05 {
                        ov.push(format!("point_masses.{m}.s={moved}"));
                    }
                }
            }
            let f2 = floatbridge::model::ModelFile::load(&file.path, &ov)?;
            let moved = layout::support_loads(&Bridge::build(&f2)?)?;
            Some((moved[k].carried - l.carried, moved[0].carried - base[0].carried))
        } else {
            None
        };
        let (a, b) = sens.map_or(("–".into(), "–".into()), |(a, b)| (format!("{a:+.1}"), format!("{b:+.1}")));
        let _ = writeln!(
            s,
            "| {} | {:.1} | {:.1} | {:.1} | {:+.1} | {} | {} |",
            l.name,
            l.s,
            l.carried,
            l.target,
            l.carried - l.target,
            a,
            b
        );
    }
    s += "\nSensitivity columns: the pontoon pair (this pontoon and its mirror image, with its ballast) moved 1 m away from the middle; the change of the load it carries and of the load on End 1.\n";
    Ok(s)
}

fn static_md(bridge: &Bridge) -> Result<String> {
    let mut s = String::from(
        "# Static load tests (paper §4.1)\n\nGenerated by `floatbridge reproduce`. Displacements in girder axes [m] at Pos 1–5 for the paper's six static tests: F_ZG = −6396 kN and F_YG = −6101 kN at Pos 1, 3, 5 (the horizontal load at Pos 3 attacks 12 m towards +X_G, offset OS3 of the paper). The measured values are in the paper's Fig. 4, which is not in the text, so only our results are listed.\n\n| load | ",
    );
    for p in &bridge.positions {
        let _ = write!(s, "{} YG | {} ZG | ", p.name, p.name);
    }
    s += "\n|---|";
    s += &"---|".repeat(2 * bridge.positions.len());
    s += "\n";
    let pos3 = bridge.positions.iter().find(|p| p.name == "Pos3").map(|p| bridge.nodes[p.node].s).unwrap_or(0.0);
    let cases = [
        "Pos1:FZ=-6396".to_string(),
        "Pos3:FZ=-6396".into(),
        "Pos5:FZ=-6396".into(),
        "Pos1:FY=-6101".into(),
        format!("s={}:FY=-6101", pos3 + 12.0),
        "Pos5:FY=-6101".into(),
    ];
    for c in &cases {
        let f = statics::load_vector(bridge, &statics::parse_load(c)?)?;
        let sol = statics::solve(bridge, &f)?;
        let _ = write!(s, "| `{c}` |");
        for p in &bridge.positions {
            let _ = write!(s, " {:.4} | {:.4} |", sol.displacement[6 * p.node + 1], sol.displacement[6 * p.node + 2]);
        }
        s += "\n";
    }
    Ok(s)
}

fn modes_md(
    t5: &[Table5Row],
    m100: &[modal::Mode],
    m116: &[modal::Mode],
    mcpl: &[modal::Mode],
    hydro: &PontoonHydro,
    bridge: &Bridge,
) -> Result<String> {
    fn find<'a>(m: &'a [modal::Mode], l: &str) -> Option<&'a modal::Mode> {
        m.iter().find(|x| x.label == l)
    }
    let meas = |l: &str| t5.iter().find(|r| r.shape_fei116 == l).and_then(|r| r.measured_s);
    let ratio = |l: &str| match (find(m116, l), meas(l)) {
        (Some(a), Some(b)) => format!("{:+.1} %", 100.0 * (a.damped_period / b - 1.0)),
        _ => "–".into(),
    };
    let simo = |l: &str| t5.iter().find(|r| r.shape_fei100 == l).map(|r| r.period_fei100_s);
    let vs_simo = |l: &str| match (find(m100, l), simo(l)) {
        (Some(a), Some(b)) => format!("{l} {:.2} s vs {:.2} s", a.period, b),
        _ => format!("{l} –"),
    };
    // Heave added mass of one pontoon (pontoon axes, waterline centre) at Z1's frequency and at ω → 0.
    let a33 = |w: f64| -> Result<f64> {
        let r = hydro.radiation(w)?;
        let p = &bridge.pontoons[0];
        let gi = p.link.try_inverse().unwrap_or_else(nalgebra::Matrix6::identity);
        let local = gi.transpose() * nalgebra::Matrix6::from_fn(|i, j| r.added_mass[(i, j)]) * gi;
        Ok(local[(2, 2)])
    };
    let z1 = find(m100, "Z1");
    let (w_z1, a_z1) = match z1 {
        Some(m) => (m.omega, a33(m.omega)?),
        None => (f64::NAN, f64::NAN),
    };
    let a_0 = a33(1e-6)?;
    let t = &bridge.model().pontoon_type;
    let need = |tm: f64| t.heave_stiffness * (tm / (2.0 * std::f64::consts::PI)).powi(2) - t.displacement;
    let header = format!(
        "# Natural periods against the paper's Table 5\n\nGenerated by `floatbridge reproduce` (no inputs tuned to this table). T: undamped period with the pontoons' added mass iterated to each mode's own frequency; T_d: damped period of the frequency-dependent system's pole (A and B at the pole); T(A∞): with the infinite-frequency added mass only; ζ_pole: damping ratio of the pole. Modes are matched to Table 5 by label (Y horizontal, Z vertical, RX torsion, + number of half waves, found from the mode shape). The measured periods come from decay tests and RAO/spectral peaks, so they compare with T_d.\n\n\
Damped period at f_EI = 1.16 against the measurement: Y2 {}, Y3 {}, Z1 {}, Z2 {}, Z3 {}, RX1 {}, RX2 {}. Undamped periods at f_EI = 1.00 against SIMO-RIFLEX: {}, {}, {}, {}, {}.\n\n\
- Horizontal and torsional modes: within about 15 % of SIMO-RIFLEX and the experiment (RX1 matches SIMO-RIFLEX), ours shorter. The horizontal modes depend on the end springs and on how mass and supports are spread along the arc; the pontoon and ballast 9–17 positions are derived, not known (see layout.md), which is the first suspect.\n\
- Vertical modes: about 20 % shorter than both SIMO-RIFLEX and the experiment. Their periods are set by each pontoon's heave added mass against its heave stiffness ({:.0} kN/m): our Capytaine database gives A33 = {:.0} t at Z1's frequency {:.2} rad/s ({:.0} t in the ω → 0 limit), while the measured Z1 = {:.2} s needs an effective A33 of about {:.0} t per pontoon (2π√((Δ + A33)/C33), girder stiffness neglected). Inter-pontoon hydrodynamic interaction (coupled database column) moves Z1 only to {}. This is the known large residual handed to the calibration (validation/calibration.md).\n",
        ratio("Y2"),
        ratio("Y3"),
        ratio("Z1"),
        ratio("Z2"),
        ratio("Z3"),
        ratio("RX1"),
        ratio("RX2"),
        vs_simo("Y2"),
        vs_simo("Z1"),
        vs_simo("Y3"),
        vs_simo("RX1"),
        vs_simo("RX2"),
        t.heave_stiffness,
        a_z1,
        w_z1,
        a_0,
        meas("Z1").unwrap_or(f64::NAN),
        need(meas("Z1").unwrap_or(f64::NAN)),
        find(mcpl, "Z1").map_or("–".into(), |m| format!("{:.2} s (damped)", m.damped_period))
    );
    Ok(paper::modes_markdown(t5, m100, m116, mcpl, &header))
}

fn blind_md(results: &[(String, f64, SeaResponse)], seas: &SeaStates) -> Result<String> {
    let mut s = String::from(
        "# Blind predictions (withheld measurements)\n\nGenerated by `floatbridge reproduce`: the nominal model's standard deviations for the tests whose measured values the paper's transcription withholds (Table 7: short-crested test 540, s = 2, 101 directions; Table 8: tests 531 and 534, given here per measured Hs as in Table 8). Not compared with anything; written before any comparison.\n\n",
    );
    for (case, dir) in [("531", -89.5), ("534", -89.5), ("540", -89.5), ("540", -90.0)] {
        let r = &results.iter().find(|(c, d, _)| c == case && (*d - dir).abs() < 1e-9).expect("computed").2;
        let hs = seas.case(case)?.hs();
        let per_hs = case != "540";
        let _ = writeln!(
            s,
            "## Test {case}, main direction {dir}°{}\n",
            if per_hs { format!(", std / Hs (Hs = {hs} m)") } else { String::new() }
        );
        let _ = writeln!(s, "| response | position | unit | std | Tz [s] |\n|---|---|---|---|---|");
        for (resp, st) in r.responses.iter().zip(&r.stats) {
            let v = if per_hs { st.std / hs } else { st.std };
            let unit = if per_hs { format!("{}/m", resp.unit()) } else { resp.unit().to_string() };
            let _ =
                writeln!(s, "| {} | {} | {} | {:.3e} | {:.2} |", resp.quantity.name(), resp.position, unit, v, st.tz_s);
        }
        s += "\n";
    }
    Ok(s)
}

/// The periods of Table 5 read from peaks, compared like with like: the nominal model's peak of the
/// same quantity in the same test, with the identification uncertainty (issue 11).
fn peaks_md(model: &std::path::Path, overrides: &[String], seas: &SeaStates) -> Result<String> {
    use floatbridge::calibrate::{Setup, measured, peaks};
    let obs =
        measured::read(&PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/validation/measured/table5_periods.csv")))?;
    let setup =
        Setup { model_path: model.to_path_buf(), overrides: overrides.to_vec(), seastates: seas.clone(), n_modes: 16 };
    let (_, reports) = peaks::with_identification(&setup, &[], &obs, &DragOptions::default())?;
    Ok(format!(
        "\nHow the Table 5 periods read from peaks compare, like with like: the model's value is the peak of the same quantity in the same test (`src/calibrate/peaks.rs`); Y2 is a decay test and is compared with the damped pole above.\n\n{}",
        floatbridge::calibrate::report::peaks_markdown(&reports)
    ))
}
