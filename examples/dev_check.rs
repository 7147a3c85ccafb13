use floatbridge::{fem::Bridge, model::ModelFile, statics};
fn main() {
    let f = ModelFile::load(std::path::Path::new("inputs/bridge.toml"), &[]).unwrap();
    let b = Bridge::build(&f).unwrap();
    println!("nodes {} elements {} dry mass {:.1} displacement {:.1}", b.nodes.len(), b.elements.len(), b.dry_mass, b.displacement);
    for spec in ["Pos1:FZ=-6396", "Pos3:FZ=-6396", "Pos5:FZ=-6396", "Pos1:FY=-6101", "Pos3:FY=-6101", "Pos5:FY=-6101"] {
        let loads = statics::parse_load(spec).unwrap();
        let fv = statics::load_vector(&b, &loads).unwrap();
        let sol = statics::solve(&b, &fv).unwrap();
        let mut line = format!("{spec:16}");
        for p in &b.positions { let n = p.node; line += &format!(" {}: y {:7.4} z {:7.4} |", p.name, sol.displacement[6*n+1], sol.displacement[6*n+2]); }
        println!("{line}");
    }
}
