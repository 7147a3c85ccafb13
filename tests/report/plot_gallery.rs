//! Large layouts: a 9×7 RAO-style grid with a shared legend and a 50-category bar chart.
//! The SVGs are also written to the cargo target tmp dir for visual inspection.

use std::path::PathBuf;

use floatbridge::report::plot::{Figure, Legend, Panel, Series, Style};

fn out_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plot_gallery")
}

fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t[t.find('>')? + 1..t.find("</text>")?].trim().to_string()))
        .collect()
}

/// Resonance-like curve |1 / (1 − (ω/ω₀)² + 2iζω/ω₀)| scaled by `a`.
fn rao(a: f64, w0: f64, zeta: f64) -> Vec<(f64, f64)> {
    (1..=120)
        .map(|i| {
            let w = 0.02 * i as f64;
            let r = w / w0;
            (w, a / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt())
        })
        .collect()
}

fn rao_grid() -> Figure {
    let responses = [
        "Y_G [m/m]",
        "Z_G [m/m]",
        "R_XG [deg/m]",
        "M_YG [kNm/m]",
        "M_ZG [kNm/m]",
        "Q_YG [kN/m]",
        "Q_ZG [kN/m]",
        "N [kN/m]",
        "T [kNm/m]",
    ];
    let positions = ["End 1", "Pos. 1", "Pos. 2", "Pos. 3", "Pos. 4", "Pos. 5", "End 2"];
    let directions = [-90.0, -89.5, -67.5];
    let mut fig = Figure::new("RAO comparison", responses.len(), positions.len());
    fig.legend = Legend::Shared;
    fig.panel_size = (230, 150);
    for (r, resp) in responses.iter().enumerate() {
        for (c, pos) in positions.iter().enumerate() {
            let scale = 10f64.powi(r as i32 % 4) * (1.0 + c as f64 * 0.1);
            let mut p = Panel::xy(
                if r == 0 { *pos } else { "" },
                if r + 1 == responses.len() { "ω [rad/s]" } else { "" },
                if c == 0 { *resp } else { "" },
            );
            for (k, d) in directions.iter().enumerate() {
                let s = Series::line(format!("θ = {d}°"), rao(scale, 0.6 + 0.2 * k as f64, 0.08)).with_color(k);
                if k < 2 {
                    let upper: Vec<_> = s.points.iter().map(|&(w, v)| (w, 1.2 * v)).collect();
                    let lower: Vec<_> = s.points.iter().map(|&(w, v)| (w, 0.8 * v)).collect();
                    p.series
                        .push(Series::new(format!("±50 % drag, θ = {d}°"), upper, Style::Band { lower }).with_color(k));
                }
                p.series.push(s);
            }
            let measured = rao(scale * 1.1, 0.62, 0.1).into_iter().step_by(12).collect();
            p.series.push(Series::markers("experiment", measured).with_color(3));
            p.y_log = r == 8;
            fig.panels[r * positions.len() + c] = p;
        }
    }
    fig
}

#[test]
fn rao_grid_shared_legend_lists_each_series_once() {
    let fig = rao_grid();
    let svg = fig.to_svg().unwrap();
    std::fs::create_dir_all(out_dir()).unwrap();
    fig.write_svg(&out_dir().join("rao_grid.svg")).unwrap();
    let t = texts(&svg);
    for label in ["θ = -90°", "θ = -89.5°", "θ = -67.5°", "±50 % drag, θ = -90°", "experiment"] {
        assert_eq!(t.iter().filter(|s| *s == label).count(), 1, "{label}");
    }
    // No per-panel legend frames.
    assert!(!svg.contains("opacity=\"0.85\""));
    // 63 panels × (3 lines) data polylines at least.
    let data_lines = svg
        .split("<polyline")
        .skip(1)
        .filter_map(|p| p.split_once("/>"))
        .filter(|(e, _)| !e.contains("stroke=\"#000000\""))
        .count();
    assert!(data_lines >= 63 * 3, "{data_lines}");
    assert_eq!(svg.matches("<polygon").count(), 63 * 2);
}

#[test]
fn calibration_bars_50_categories() {
    let cats: Vec<String> =
        (0..50).map(|i| format!("obs{:02} {}", i, ["M_Y Pos. 3", "sway End 1", "Q_Z"][i % 3])).collect();
    let before: Vec<f64> = (0..50).map(|i| 5.0 + 20.0 * ((i as f64) * 0.7).sin().abs()).collect();
    let after: Vec<f64> = before.iter().map(|b| 0.2 * b).collect();
    let mut fig = Figure::new("", 1, 1);
    fig.panel_size = (1300, 420);
    fig.panels[0] = Panel::bars("Error before/after calibration", cats, "|error| [%]")
        .with_series(Series::bars("before", &before))
        .with_series(Series::bars("after", &after));
    std::fs::create_dir_all(out_dir()).unwrap();
    fig.write_svg(&out_dir().join("calibration_bars.svg")).unwrap();
    let svg = fig.to_svg().unwrap();
    let bars = |color: &str| svg.matches(&format!("opacity=\"1\" fill=\"{color}\"")).count();
    assert_eq!(bars("#1F77B4"), 50 + 1);
    assert_eq!(bars("#FF7F0E"), 50 + 1);
}

#[test]
fn tick_formats_for_extreme_magnitudes() {
    let mut fig = Figure::new("Tick formats", 1, 4);
    let big: Vec<(f64, f64)> = (0..20).map(|i| (i as f64 * 1e5, -1.2e6 + 2.3e5 * i as f64)).collect();
    let small: Vec<(f64, f64)> = (0..20).map(|i| (1e-3 * i as f64, 3e-6 * (i as f64).sqrt())).collect();
    let narrow: Vec<(f64, f64)> = (0..20).map(|i| (2.0 + 0.3 * i as f64, 1e-6 * 10f64.powf(0.6 * i as f64))).collect();
    fig.panels[0] = Panel::xy("large", "x [m]", "force [kN]").with_series(Series::line("big", big));
    fig.panels[1] = Panel::xy("small", "t [s]", "strain [-]").with_series(Series::markers("small", small));
    let mut log = Panel::xy("log-log", "T [s]", "S [m²s]").with_series(Series::line("narrow x", narrow));
    log.x_log = true;
    log.y_log = true;
    fig.panels[2] = log;
    let mut near = Panel::xy("narrow log y", "x", "y").with_series(Series::line("n", vec![(0.0, 2.0), (1.0, 2.1)]));
    near.y_log = true;
    fig.panels[3] = near;
    std::fs::create_dir_all(out_dir()).unwrap();
    fig.write_svg(&out_dir().join("tick_formats.svg")).unwrap();
    let t = texts(&fig.to_svg().unwrap());
    for label in ["-1e6", "5e5", "1.5e6", "5e-6", "1e-6", "1e-4", "10000", "2", "5"] {
        assert!(t.iter().any(|s| s == label), "missing tick label {label}: {t:?}");
    }
}
