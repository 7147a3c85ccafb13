//! The modal analysis and the RAO solver given the pontoon hydrodynamics a caller already holds
//! (`modal::analyse_bridge_with`, `RaoSolver::with_hydro`, as `Analysis` does) give the same
//! values as the convenience functions that read the databases themselves.

use crate::support::common;
use floatbridge::frequency::modal;
use floatbridge::frequency::response;
use floatbridge::frequency::solve::{DirectionalTransfer, RaoSolver};
use floatbridge::hydro::PontoonHydro;

#[test]
fn given_hydrodynamics_give_the_same_modes_and_raos() {
    let bridge = common::default_bridge(&[]);
    let hydro = PontoonHydro::load(&bridge).unwrap();
    let (read, given) = (
        modal::analyse_bridge(&bridge, 6, true).unwrap(),
        modal::analyse_bridge_with(&bridge, &hydro, 6, true).unwrap(),
    );
    assert_eq!(read.len(), given.len());
    for (r, g) in read.iter().zip(&given) {
        assert_eq!((r.omega, &r.label, r.potential_damping_ratio), (g.omega, &g.label, g.potential_damping_ratio));
        assert_eq!(r.forced_peak_period, g.forced_peak_period);
        assert_eq!(r.shape, g.shape);
    }
    let resp = response::standard_set(&bridge);
    let periods = [5.0, 8.05, 12.0];
    let (mut a, mut b) = (DirectionalTransfer::default(), DirectionalTransfer::default());
    RaoSolver::new(&bridge, &resp, &periods).unwrap().directions_into(&[-90.0, -67.5], &mut a).unwrap();
    RaoSolver::with_hydro(&bridge, &hydro, &resp, &periods).unwrap().directions_into(&[-90.0, -67.5], &mut b).unwrap();
    assert_eq!((a.omegas, a.directions, a.values), (b.omegas, b.directions, b.values));
    let e = RaoSolver::with_hydro(&bridge, &hydro, &resp, &[8.0, -1.0]).err().expect("a negative period was accepted");
    assert_eq!(e.to_string(), RaoSolver::new(&bridge, &resp, &[8.0, -1.0]).err().unwrap().to_string());
}
