use floatbridge::{fem::Bridge, model::ModelFile, modal};
use nalgebra::{DMatrix, Matrix6, Vector6};
fn main() {
    let f = ModelFile::load(std::path::Path::new("inputs/bridge.toml"), &std::env::args().skip(1).collect::<Vec<_>>()).unwrap();
    let b = Bridge::build(&f).unwrap();
    let p = b.pontoons.len();
    let rad = |w: f64| -> floatbridge::Result<(DMatrix<f64>, DMatrix<f64>)> {
        let mut a = DMatrix::zeros(6*p, 6*p); let mut bb = DMatrix::zeros(6*p, 6*p);
        for (i, po) in b.pontoons.iter().enumerate() {
            let al = Matrix6::from_diagonal(&Vector6::new(300.0, 1500.0, 2500.0, 1.5e5, 3e4, 1.5e5));
            let bl = Matrix6::from_diagonal(&Vector6::new(10.0, 300.0*w, 2000.0*w, 1e4, 5e3, 1e4));
            let g = po.link;
            a.view_mut((6*i,6*i),(6,6)).copy_from(&(g.transpose()*al*g));
            bb.view_mut((6*i,6*i),(6,6)).copy_from(&(g.transpose()*bl*g));
        }
        Ok((a, bb))
    };
    let att = modal::HydroAttachment { nodes: b.pontoons.iter().map(|p| p.node).collect(), radiation: &rad, a_inf: None };
    let t = std::time::Instant::now();
    let modes = modal::analyse(&b, &att, &modal::ModalOptions { n_modes: 14, ..Default::default() }).unwrap();
    println!("{:?}", t.elapsed());
    for m in modes { println!("{:5} T {:6.3} Td {:6.3} z {:.3} pot {:.3} E {:?}", m.label, m.period, m.damped_period, m.damping_ratio, m.potential_damping_ratio, m.energy.map(|e| (e*100.0).round())); }
}
