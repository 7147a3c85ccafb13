//! `floatbridge` command-line interface: a thin layer over the library.

mod cli;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Frequency-domain stochastic response analyser for hydroelastic floating structures.
/// Units: kN, tonne, m, s; angles in degrees. Default model: the paper's curved pontoon bridge.
#[derive(Debug, Parser)]
#[command(name = "floatbridge", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// The main job: every analysis of the paper on the model; writes outputs/ and validation/.
    Reproduce(cli::reproduce::Args),
    /// Static point-load tests (the paper's static tests).
    Static(cli::statics::Args),
    /// Modal analysis with frequency-dependent added mass.
    Modes(cli::modes::Args),
    /// Check the pontoon layout against the mass balance.
    Layout(cli::layout::Args),
    /// Regular-wave RAOs of the paper's response quantities.
    Rao(cli::rao::Args),
    /// Irregular-sea response statistics and spectra of the paper's tests.
    Stats(cli::stats::Args),
    /// Response standard deviations against the main wave direction.
    Sweep(cli::stats::SweepArgs),
    /// Export M, C, K and A(ω), B(ω), F(ω, θ) as Matrix Market files.
    Matrices(cli::matrices::Args),
    /// Benchmark of the frequency-domain solver (prints timings and ratios).
    Bench(cli::bench::Args),
    /// Time-domain verification: a sea state, a regular wave or a decay test (Cummins, Newmark).
    Time(cli::time::Args),
    /// Calibrate against measured data: residuals, missing effects, refit, before/after report.
    Calibrate(cli::calibrate::Args),
    /// Inter-pontoon hydrodynamic interaction report (validation/interaction.md).
    Interaction(cli::interaction::Args),
}

fn run(cli: &Cli) -> floatbridge::Result<()> {
    match &cli.command {
        Command::Reproduce(a) => cli::reproduce::run(a),
        Command::Static(a) => cli::statics::run(a),
        Command::Modes(a) => cli::modes::run(a),
        Command::Layout(a) => cli::layout::run(a),
        Command::Rao(a) => cli::rao::run(a),
        Command::Stats(a) => cli::stats::run(a),
        Command::Sweep(a) => cli::stats::run_sweep(a),
        Command::Bench(a) => cli::bench::run(a),
        Command::Matrices(a) => cli::matrices::run(a),
        Command::Time(a) => cli::time::run(a),
        Command::Calibrate(a) => cli::calibrate::run(a),
        Command::Interaction(a) => cli::interaction::run(a),
    }
}

fn main() -> ExitCode {
    floatbridge::io::interrupt::install();
    let cli = Cli::parse();
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(if e.is_user_error() { 2 } else { 1 })
        }
    }
}
