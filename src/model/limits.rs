//! Upper limits on every size that is derived from a number the user gives (a model field, a
//! command-line argument, a count in a data file). Each is checked before anything is allocated
//! or computed, so a typo such as `n_omega = 1000000000` or `--dirs -1e9:1e9:0.1` is refused at
//! once with the limit named, instead of exhausting memory or running for hours.
//!
//! The limits are generous for the problems this tool is for (the paper's bridge needs about a
//! tenth of each); every constant says what it costs at the limit. They are deliberately
//! round numbers: if a real analysis needs more, raise the constant here, in one place.

use crate::error::{Error, Result};

/// Frequencies of the analysis grid (`analysis.n_omega`). Per frequency the transfer functions
/// keep n_resp × 6P + 6P × 6P complex values (≈ 70 kB for the paper's bridge), so the limit is
/// ≈ 0.7 GB of transfer functions and ≈ 3 s of solves per thousand frequencies.
pub const MAX_N_OMEGA: usize = 10_000;

/// Wave periods of a `--periods START:STOP:STEP` list: each is one frequency of the solve, the
/// same cost as [`MAX_N_OMEGA`].
pub const MAX_PERIODS: usize = 10_000;

/// Wave directions of one request (`--dirs` ranges, repeated `--dir`, the main directions of a
/// sweep). The directional transfer functions hold n_ω × n_resp × n_dir complex values:
/// 300 × 45 × 3601 × 16 B ≈ 0.8 GB at the limit on the default grid (0.1° steps round the circle).
pub const MAX_DIRECTIONS: usize = 3601;

/// Complex values of one directional transfer-function result (n_ω × n_resp × n_dir), 16 B each:
/// 1.6 GB. Guards the product when each factor is within its own limit.
pub const MAX_TRANSFER_VALUES: usize = 100_000_000;

/// Girder nodes (arc_length / element_length and the forced nodes). The modal analysis works on
/// the dense free-DOF matrices: 6 × 2000 DOFs → 1.2 GB per dense matrix, minutes per eigen-solve.
pub const MAX_NODES: usize = 2000;

/// Most drag strips along one pontoon axis (`pontoon_type.drag.cells`): bounds the drag
/// elements per pontoon, and with them the work per frequency and time step.
pub const MAX_DRAG_CELLS: usize = 64;

/// Most values (samples × channels, f32) of a synthesised wave record of the time domain:
/// 1 GB. The default 3-hour record at 0.1 s with drag strips (2¹⁷ × 697) is about a third of it.
pub const MAX_WAVE_RECORD_VALUES: usize = 1 << 28;

/// Pontoons, point masses, gauges and positions of one model each (the paper's bridge has 8 / 17
/// / 3 / 5). The coupled hydrodynamics are dense in 6P: 6 × 200 DOFs is still small.
pub const MAX_ITEMS: usize = 200;

/// Mode (DOF) index in a WAMIT file: the matrices are dense n × n in the largest index, so an
/// index of 10⁹ would ask for 10¹⁸ values; 6 DOFs of [`MAX_ITEMS`] bodies.
pub const MAX_WAMIT_MODES: usize = 6 * MAX_ITEMS;

/// Modes of a modal analysis (`modes --n`, `time --modes`): each is one Ritz iteration with
/// its own hydrodynamic coefficients; a thousand modes reach far above the wave band.
pub const MAX_MODES: usize = 1000;

/// Time steps of one time-domain run ((lead-in + duration) / dt): 2·10⁷ steps are 55 h of
/// full-scale time at dt = 0.01 s, about 2 min for the single-body model and 2 h for the coupled
/// one (≈ 2.7 k steps/s).
pub const MAX_TIME_STEPS: usize = 20_000_000;

/// Stored output samples of one time-domain run (duration / output_dt): with 45 responses,
/// 2·10⁶ samples are 0.7 GB of series.
pub const MAX_OUTPUT_SAMPLES: usize = 2_000_000;

/// Size of one text input file read whole (model TOML, sea states, measured CSV, WAMIT files):
/// the largest shipped file (the coupled 8-body WAMIT `.1`) is a few MB.
pub const MAX_INPUT_BYTES: u64 = 256 * 1024 * 1024;

/// Number of elements of a START:STOP:STEP range, refusing (before allocating) a range longer
/// than `limit` with a message naming `what` and the limit.
pub fn range_len(start: f64, stop: f64, step: f64, limit: usize, what: &str) -> Result<usize> {
    let n = ((stop - start) / step + 1e-9).floor();
    if !(n.is_finite() && n >= 0.0) {
        return Err(Error::Usage(format!("{what}: the range has no valid length")));
    }
    if n + 1.0 > limit as f64 {
        return Err(Error::Usage(format!(
            "{what}: the range has {:.3e} elements, more than the limit of {limit} (floatbridge::model::limits)",
            n + 1.0
        )));
    }
    Ok(n as usize + 1)
}

/// Refuses a count above `limit`, naming `what` and the limit.
pub fn count(n: usize, limit: usize, what: &str) -> std::result::Result<(), String> {
    if n > limit {
        Err(format!("{n} exceeds the limit of {limit} ({what}, floatbridge::model::limits)"))
    } else {
        Ok(())
    }
}

/// Refuses a count above `limit` as a usage error (command-line arguments).
pub fn usage_count(n: usize, limit: usize, what: &str) -> Result<()> {
    count(n, limit, what).map_err(|m| Error::Usage(format!("{what}: {m}")))
}

/// Reads a whole text file, refusing one larger than [`MAX_INPUT_BYTES`] before reading it.
pub fn read_text(path: &std::path::Path) -> Result<String> {
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if meta.len() > MAX_INPUT_BYTES {
        return Err(Error::input(
            path.display().to_string(),
            "(file)",
            format!("{} bytes is larger than the limit of {MAX_INPUT_BYTES} bytes", meta.len()),
        ));
    }
    std::fs::read_to_string(path).map_err(|e| Error::io(path, e))
}
