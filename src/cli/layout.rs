//! `floatbridge layout`: checks the pontoon layout against the mass balance.

use super::ModelArgs;
use floatbridge::Result;
use floatbridge::structure::layout;

/// Superstructure weight carried by every pontoon and end on level rigid supports, against the
/// mass balance (displacement − own mass − own ballast).
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
}

pub fn run(args: &Args) -> Result<()> {
    let bridge = args.model.bridge()?;
    println!("dry mass {:.1} t, displacement {:.1} t", bridge.dry_mass, bridge.displacement);
    println!("{:>6} {:>9} {:>12} {:>12} {:>9}", "support", "s [m]", "carried [t]", "target [t]", "diff [t]");
    for l in layout::support_loads(&bridge)? {
        println!("{:>6} {:>9.1} {:>12.1} {:>12.1} {:>9.1}", l.name, l.s, l.carried, l.target, l.carried - l.target);
    }
    Ok(())
}
