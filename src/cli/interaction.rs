//! `floatbridge interaction`: writes `validation/interaction.md` (what the inter-pontoon
//! hydrodynamic interaction changes, [`floatbridge::report::interaction`]).

use floatbridge::Result;
use floatbridge::report::interaction::{InteractionReportInputs, interaction_markdown};
use floatbridge::report::output::write_text_atomic;
use floatbridge::waves::SeaStates;
use std::path::PathBuf;

/// Interaction report: the model against the direct 8-body BEM reference, Z1–Z3, spectral peaks
/// and the paper's Tables 6 and 8 with and without interaction. The options are those of
/// `reproduce` without its `--out`.
pub type Args = super::ValidationArgs;

pub fn run(args: &Args) -> Result<()> {
    let file = args.model.load()?;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let paper = args.paper.clone().unwrap_or_else(|| root.join("validation/paper"));
    let seas = SeaStates::load(args.seastates.clone().unwrap_or_else(floatbridge::analysis::paper_seastates_path))?;
    let data = root.join("inputs/hydro/interaction");
    let md = interaction_markdown(&InteractionReportInputs {
        model: &file.path,
        overrides: &args.model.set,
        paper: &paper,
        seastates: &seas,
        data: &data,
    })?;
    let path = args.validation.join("interaction.md");
    write_text_atomic(&path, &md)?;
    println!("wrote {}", path.display());
    Ok(())
}
