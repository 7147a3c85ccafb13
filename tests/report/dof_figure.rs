//! The `--dofs all` figure: one period × arc-position heat map per displacement component, a
//! row per direction up to three directions, the envelope beyond; the envelope is the largest
//! amplitude over the directions, cell by cell, and the girder has no empty columns.

use floatbridge::frequency::response;
use floatbridge::frequency::solve;
use floatbridge::report::dof_figure::{DofFigureBuilder, MAX_DOF_ROWS};
use floatbridge::report::plot::PanelKind;

use crate::support::common;

const PERIODS: [f64; 5] = [4.0, 5.0, 6.5, 9.0, 14.0];

fn maps(fig: &floatbridge::report::plot::Figure) -> Vec<&floatbridge::report::plot::HeatMap> {
    fig.panels
        .iter()
        .filter_map(|p| match &p.kind {
            PanelKind::HeatMap(m) => Some(m.as_ref()),
            _ => None,
        })
        .collect()
}

#[test]
fn rows_per_direction_then_the_envelope_over_directions() {
    let bridge = common::default_bridge(&[]);
    let all = response::all_dofs(&bridge);
    let s: Vec<f64> = bridge.nodes.iter().map(|n| n.s).collect();
    let dirs = [-90.0, -67.5, 0.0, 45.0];
    let rao = solve::raos(&bridge, &all, &PERIODS, &dirs).unwrap();
    let one_by_one: Vec<_> = dirs
        .iter()
        .map(|&d| {
            let mut b = DofFigureBuilder::new(&all, &s, &[d], &PERIODS);
            b.add(&solve::raos(&bridge, &all, &PERIODS, &[d]).unwrap());
            b.finish()
        })
        .collect();
    let mut env = DofFigureBuilder::new(&all, &s, &dirs, &PERIODS);
    env.add(&rao);
    let env = env.finish();
    assert!(dirs.len() > MAX_DOF_ROWS);
    assert_eq!((env.rows, env.cols), (1, 6));
    let env_maps = maps(&env);
    assert_eq!(env_maps.len(), 6);
    for (c, m) in env_maps.iter().enumerate() {
        assert!(m.values.iter().all(|v| v.is_finite()), "component {c}: an empty cell");
        for (i, v) in m.values.iter().enumerate() {
            let best = one_by_one.iter().map(|f| maps(f)[c].values[i]).fold(f32::MIN, f32::max);
            assert!((v - best).abs() <= 1e-6 * best.abs().max(1e-12), "component {c} cell {i}: {v} vs {best}");
        }
    }
    let mut two = DofFigureBuilder::new(&all, &s, &dirs[..2], &PERIODS);
    two.add(&solve::raos(&bridge, &all, &PERIODS, &dirs[..2]).unwrap());
    let two = two.finish();
    assert_eq!((two.rows, two.cols), (2, 6));
    let svg = two.to_svg().unwrap();
    assert!(svg.len() < 2_000_000, "{} bytes", svg.len());
    assert_eq!(svg.matches("<image ").count(), 2 * 12, "12 heat maps, each with its colour bar");
}
