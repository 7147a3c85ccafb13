//! Command implementations of the `floatbridge` binary: each parses nothing itself (clap does),
//! calls the library and writes its outputs.

pub mod bench;
pub mod calibrate;
pub mod interaction;
pub mod layout;
pub mod matrices;
pub mod modes;
pub mod rao;
pub mod reproduce;
pub mod statics;
pub mod stats;
pub mod time;

use floatbridge::Result;
use floatbridge::analysis::Analysis;
use floatbridge::model::ModelFile;
use floatbridge::structure::Bridge;
use std::path::{Path, PathBuf};

/// Default model file: the paper's bridge, shipped with the crate.
pub fn default_model() -> PathBuf {
    floatbridge::analysis::paper_model_path()
}

/// Options shared by every command that builds the bridge.
#[derive(Debug, Clone, clap::Args)]
pub struct ModelArgs {
    /// Model file (TOML). Default: the paper's bridge, inputs/bridge.toml.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Override any model field, e.g. --set girder.f_ei=1.16 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// Options of the commands that write validation reports (`reproduce`, `interaction`).
#[derive(Debug, Clone, clap::Args)]
pub struct ValidationArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Sea-state file. Default: inputs/seastates.toml.
    #[arg(long)]
    pub seastates: Option<PathBuf>,
    /// Directory of the paper's tables. Default: validation/paper.
    #[arg(long)]
    pub paper: Option<PathBuf>,
    /// Output directory for the validation reports.
    #[arg(long, default_value = "validation")]
    pub validation: PathBuf,
}

impl ModelArgs {
    /// The model file: `--model`, or the paper's bridge.
    pub fn path(&self) -> PathBuf {
        self.model.clone().unwrap_or_else(default_model)
    }

    /// The front door on this model (`--model`, `--set`) with the sea states of `seastates`
    /// (`None`: the paper's, inputs/seastates.toml).
    pub fn analysis(&self, seastates: Option<&Path>) -> Result<Analysis> {
        Analysis::open_with_seas(&self.path(), &self.set, seastates)
    }

    pub fn load(&self) -> Result<ModelFile> {
        ModelFile::load(&self.path(), &self.set)
    }

    pub fn bridge(&self) -> Result<Bridge> {
        Bridge::build(&self.load()?)
    }

    /// Provenance of a result of this model (program, command line, model file hash).
    pub fn provenance(&self) -> Result<floatbridge::report::table::Provenance> {
        floatbridge::report::table::Provenance::of_run(Some(&self.path()))
    }
}
