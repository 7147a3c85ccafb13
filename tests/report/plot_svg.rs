//! SVG figure rendering: structure, legends, colours, clipping, degenerate data and errors.

use floatbridge::Error;
use floatbridge::report::plot::{Figure, Legend, Panel, PanelKind, Series, Style, palette_color};

/// Number of occurrences of `needle` in `hay`.
fn count(hay: &str, needle: &str) -> usize {
    hay.matches(needle).count()
}

/// `(attributes, content)` of every `<text>` element.
fn text_elements(svg: &str) -> Vec<(String, String)> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let open = t.find('>')?;
            let end = t.find("</text>")?;
            Some((t[..open].to_string(), t[open + 1..end].trim().to_string()))
        })
        .collect()
}

/// All text contents of `<text>` elements.
fn texts(svg: &str) -> Vec<String> {
    text_elements(svg).into_iter().map(|(_, c)| c).collect()
}

/// Attribute strings of `<polyline>` elements drawn in a palette colour (axes and grid are black).
fn data_polylines(svg: &str) -> Vec<&str> {
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| p.split_once("/>").map(|(element, _)| element))
        .filter(|p| !p.contains("stroke=\"#000000\""))
        .collect()
}

/// Every coordinate pair of every data polyline.
fn polyline_points(svg: &str) -> Vec<(f64, f64)> {
    data_polylines(svg)
        .into_iter()
        .flat_map(|p| {
            let start = p.find("points=\"").unwrap() + 8;
            let end = start + p[start..].find('"').unwrap();
            p[start..end]
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

fn hex(index: usize) -> String {
    let (r, g, b) = palette_color(index);
    format!("#{r:02X}{g:02X}{b:02X}")
}

fn curve(f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    (0..=40).map(|i| 0.05 * i as f64).map(|x| (x, f(x))).collect()
}

/// The 2×3 demo figure used by several tests (and for visual checks).
fn demo_figure() -> Figure {
    let mut fig = Figure::new("Demo figure", 2, 3);
    fig.panels[0] = Panel::xy("Linear lines", "ω [rad/s]", "|H| [m/m]")
        .with_series(Series::line("θ = −90°", curve(|x| (3.0 * x).sin().abs())))
        .with_series(Series::new("θ = −67.5°", curve(|x| 0.5 * (2.0 * x).cos().abs()), Style::Dashed))
        .with_series(Series::markers("measured", vec![(0.3, 0.8), (0.9, 0.4), (1.5, 0.9)]).with_color(3));
    let mut log = Panel::xy("Log spectrum", "ω [rad/s]", "S [m²s]")
        .with_series(Series::band(
            "±50 %",
            curve(|x| 2.0 * (1.0 + 100.0 * (-(x - 1.0).powi(2) * 20.0).exp())),
            curve(|x| 0.5 * (1.0 + 100.0 * (-(x - 1.0).powi(2) * 20.0).exp())),
        ))
        .with_series(Series::new(
            "S(ω)",
            curve(|x| 1.0 + 100.0 * (-(x - 1.0).powi(2) * 20.0).exp()),
            Style::LineMarkers,
        ));
    log.y_log = true;
    fig.panels[1] = log;
    fig.panels[2] = Panel::bars("Bars", ["Pos. 1", "Pos. 2", "Pos. 3", "End 1"], "error [%]")
        .with_series(Series::bars("before", &[12.0, 30.0, f64::NAN, 8.0]))
        .with_series(Series::bars("after", &[3.0, 4.5, 2.0, 1.0]));
    fig.panels[3] = Panel::xy("NaN gaps", "x", "y").with_series(Series::line(
        "gappy",
        vec![(0.0, 1.0), (1.0, f64::NAN), (2.0, 2.0), (3.0, 3.0), (f64::INFINITY, 1.0), (4.0, 2.5), (5.0, 1.0)],
    ));
    // panels[4] stays blank.
    fig.panels[5] = Panel::xy("Constant", "x", "y").with_series(Series::line("flat", vec![(0.0, 2.0), (1.0, 2.0)]));
    fig
}

#[test]
fn demo_figure_structure() {
    let fig = demo_figure();
    let svg = fig.to_svg().unwrap();
    assert!(svg.starts_with("<svg"), "{}", &svg[..80]);
    assert!(svg.trim_end().ends_with("</svg>"));
    assert_eq!(count(&svg, "<svg"), 1);
    let t = texts(&svg);
    for title in ["Demo figure", "Linear lines", "Log spectrum", "Bars", "NaN gaps", "Constant"] {
        assert!(t.iter().any(|s| s == title), "missing title {title}");
    }
    for label in ["θ = −90°", "θ = −67.5°", "measured", "±50 %", "S(ω)", "before", "after", "gappy", "flat"] {
        assert!(t.iter().any(|s| s == label), "missing legend label {label}");
    }
    for axis_label in ["ω [rad/s]", "|H| [m/m]", "S [m²s]", "error [%]"] {
        assert!(t.iter().any(|s| s == axis_label), "missing axis label {axis_label}");
    }
    for category in ["Pos. 1", "Pos. 2", "Pos. 3", "End 1"] {
        assert!(t.iter().any(|s| s == category), "missing category {category}");
    }
    // Log axis decades are labelled.
    for decade in ["1", "10", "100"] {
        assert!(t.iter().any(|s| s == decade), "missing log tick {decade}");
    }
    // Line-like series: line, dashed (many dashes), line-markers, gappy (2 pieces), flat; plus
    // legend samples.
    assert!(data_polylines(&svg).len() >= 6);
    // Markers: 3 measured + 41 line-marker points, plus 2 legend samples.
    assert!(count(&svg, "<circle") >= 3 + 41 + 2);
    // Band: one polygon.
    assert_eq!(count(&svg, "<polygon"), 1);
}

#[test]
fn bars_are_grouped_and_nan_bars_skipped() {
    let svg = demo_figure().to_svg().unwrap();
    // Bar fills of series 0 and 1 in the bar panel: 3 finite "before" bars, 4 "after" bars,
    // plus one legend sample each. The band of the log panel also uses colour 0, but translucent,
    // so count opaque filled rectangles only.
    let filled_rects = |color: &str| {
        let opaque = format!("opacity=\"1\" fill=\"{color}\"");
        svg.split("<rect").skip(1).filter(|r| r.split_once("/>").is_some_and(|(e, _)| e.contains(&opaque))).count()
    };
    assert_eq!(filled_rects(&hex(0)), 3 + 1);
    assert_eq!(filled_rects(&hex(1)), 4 + 1);
}

#[test]
fn nan_breaks_lines_into_pieces() {
    let mut fig = Figure::new("", 1, 1);
    fig.legend = Legend::Hidden;
    fig.panels[0] = demo_figure().panels[3].clone();
    let svg = fig.to_svg().unwrap();
    // (0,1) is isolated by the NaN; (2,2)-(3,3) and (4,2.5)-(5,1) are separated by the infinity.
    assert_eq!(data_polylines(&svg).len(), 2);
}

#[test]
fn same_series_index_same_colour_across_panels() {
    let mut fig = Figure::new("", 1, 2);
    fig.legend = Legend::Hidden;
    for p in &mut fig.panels {
        *p = Panel::xy("p", "x", "y")
            .with_series(Series::line("a", vec![(0.0, 0.0), (1.0, 1.0)]))
            .with_series(Series::line("b", vec![(0.0, 1.0), (1.0, 0.0)]).with_color(7));
    }
    let svg = fig.to_svg().unwrap();
    let strokes: Vec<&str> = data_polylines(&svg)
        .into_iter()
        .map(|p| {
            let s = p.find("stroke=\"").unwrap() + 8;
            &p[s..s + 7]
        })
        .collect();
    assert_eq!(strokes, [hex(0), hex(7), hex(0), hex(7)]);
}

#[test]
fn lines_are_clipped_to_a_fixed_range() {
    let mut fig = Figure::new("", 1, 1);
    fig.legend = Legend::Hidden;
    let mut p = Panel::xy("clip", "x", "y")
        .with_series(Series::line("spike", vec![(0.0, 0.5), (1.0, 1e6), (2.0, -1e6), (3.0, 0.5)]));
    p.y_range = Some((0.0, 1.0));
    p.x_range = Some((0.5, 2.5));
    fig.panels[0] = p;
    let (w, h) = fig.panel_size;
    let svg = fig.to_svg().unwrap();
    let pts = polyline_points(&svg);
    assert!(!pts.is_empty());
    // Without clipping the spike would map millions of pixels outside the canvas.
    for (x, y) in pts {
        assert!((0.0..=w as f64).contains(&x) && (0.0..=h as f64).contains(&y), "({x}, {y})");
    }
}

#[test]
fn degenerate_panels_render() {
    let mut fig = Figure::new("Degenerate", 2, 2);
    fig.panels[0] = Panel::xy("all NaN", "x", "y").with_series(Series::line("nan", vec![(f64::NAN, f64::NAN); 3]));
    fig.panels[1] = Panel::xy("no data", "x", "y");
    let mut log = Panel::xy("log, non-positive", "x", "y")
        .with_series(Series::markers("neg", vec![(-1.0, -1.0), (0.0, 0.0), (1.0, 5.0)]));
    log.x_log = true;
    log.y_log = true;
    fig.panels[2] = log;
    fig.panels[3] = Panel::bars("empty bars", Vec::<String>::new(), "v");
    let svg = fig.to_svg().unwrap();
    assert!(svg.starts_with("<svg"));
    // Only the single positive point of the log panel is a marker (+1 legend sample).
    assert_eq!(count(&svg, "<circle"), 2);
    // Fewer panels than cells is fine: missing ones are blank.
    let mut short = Figure::new("short", 2, 2);
    short.panels.truncate(1);
    short.panels[0] = Panel::xy("only", "x", "y");
    assert!(short.to_svg().is_ok());
}

#[test]
fn many_categories_get_rotated_labels() {
    let cats: Vec<String> = (0..50).map(|i| format!("obs {i:02} sway")).collect();
    let before: Vec<f64> = (0..50).map(|i| 10.0 + (i % 7) as f64).collect();
    let after: Vec<f64> = (0..50).map(|i| 1.0 + (i % 3) as f64).collect();
    let mut fig = Figure::new("Calibration", 1, 1);
    fig.panel_size = (1400, 420);
    fig.panels[0] = Panel::bars("error per observation", cats.clone(), "|error| [%]")
        .with_series(Series::bars("before", &before))
        .with_series(Series::bars("after", &after));
    let svg = fig.to_svg().unwrap();
    let rotated = text_elements(&svg)
        .into_iter()
        .filter(|(attrs, text)| attrs.contains("rotate(270") && text.starts_with("obs"))
        .count();
    assert_eq!(rotated, 50);
    let t = texts(&svg);
    assert!(cats.iter().all(|c| t.contains(c)));
}

#[test]
fn invalid_figures_are_input_errors() {
    let mut fig = Figure::new("bad", 1, 1);
    let mut p = Panel::xy("p", "x", "y").with_series(Series::line("a", vec![(1.0, 1.0), (2.0, 2.0)]));
    p.y_log = true;
    p.y_range = Some((0.0, 10.0));
    fig.panels[0] = p;
    assert!(matches!(fig.to_svg(), Err(Error::Input { .. })));

    let mut fig = Figure::new("bad", 1, 1);
    fig.panels.push(Panel::default());
    assert!(matches!(fig.to_svg(), Err(Error::Input { .. })));

    assert!(matches!(Figure::new("empty", 0, 3).to_svg(), Err(Error::Input { .. })));
}

#[test]
fn write_svg_creates_file() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("plot_svg_test");
    let path = dir.join("demo.svg");
    let _ = std::fs::remove_file(&path);
    let fig = demo_figure();
    fig.write_svg(&path).unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), fig.to_svg().unwrap());
    assert!(matches!(fig.panels[2].kind, PanelKind::Bars { .. }));
}
