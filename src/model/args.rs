//! Command-line values parsed and validated in the library (so that the property tests reach
//! them): START:STOP:STEP ranges, finite numbers in their physical range, output directories.
//!
//! Every check here runs before any analysis starts: a bad value costs nothing but the message,
//! and an output path that cannot be written is refused before minutes of computation.

use crate::error::{Error, Result};
use crate::model::limits;
use std::path::Path;

/// Parses START:STOP:STEP into an ascending list (STOP included when it lies on the grid).
/// STEP > 0, STOP ≥ START, all finite, and at most `limit` elements (refused before allocating).
pub fn parse_range(spec: &str, what: &str, limit: usize) -> Result<Vec<f64>> {
    let bad = || Error::Usage(format!("{what} `{spec}`: expected START:STOP:STEP with STEP > 0 and STOP >= START"));
    let v: Vec<f64> = spec.split(':').map(|x| x.trim().parse::<f64>().map_err(|_| bad())).collect::<Result<_>>()?;
    let [a, b, h] = v[..] else { return Err(bad()) };
    if !(h > 0.0 && h.is_finite() && b >= a && a.is_finite() && b.is_finite()) {
        return Err(bad());
    }
    let n = limits::range_len(a, b, h, limit, &format!("{what} `{spec}`"))?;
    Ok((0..n).map(|i| a + h * i as f64).collect())
}

/// Largest magnitude of an angle accepted at the interface \[deg\] (a direction, an offset): one
/// turn either way covers every direction; a larger number is a typo, and reducing it modulo
/// the circle would lose its digits.
pub const MAX_ANGLE_DEG: f64 = 360.0;

/// A finite number.
pub fn finite(v: f64, what: &str) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::Usage(format!("{what} must be a finite number, got {}", crate::error::shown(v))))
    }
}

/// True for an angle \[deg\] the interface accepts: finite, within ±[`MAX_ANGLE_DEG`]. The one
/// rule behind [`angle`] and the model, sea-state and measured-data checks of directions.
pub fn is_angle(v: f64) -> bool {
    v.abs() <= MAX_ANGLE_DEG
}

/// An angle \[deg\] (a wave direction, a direction offset): finite, within ±[`MAX_ANGLE_DEG`].
pub fn angle(v: f64, what: &str) -> Result<f64> {
    if is_angle(v) {
        Ok(v)
    } else {
        Err(Error::Usage(format!("{what} must be a finite angle in [-360, 360] deg, got {}", crate::error::shown(v))))
    }
}

/// A finite number > 0 (a period, a frequency, a time step).
pub fn positive(v: f64, what: &str) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::Usage(format!("{what} must be a finite number > 0, got {}", crate::error::shown(v))))
    }
}

/// Wave directions \[deg\]: each an [`angle`], at most [`limits::MAX_DIRECTIONS`] of them.
pub fn directions(dirs: &[f64], what: &str) -> Result<()> {
    limits::usage_count(dirs.len(), limits::MAX_DIRECTIONS, what)?;
    for &d in dirs {
        angle(d, what)?;
    }
    Ok(())
}

/// Makes sure `dir` is (or can be made) a writable directory, before any analysis: creates it
/// (and its parents) and writes and removes a probe file. Fails with the path if it is an
/// existing file, or if the directory cannot be created or written.
pub fn output_dir(dir: &Path) -> Result<()> {
    if dir.exists() && !dir.is_dir() {
        return Err(Error::Usage(format!("output directory {}: exists and is not a directory", dir.display())));
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| Error::Usage(format!("output directory {}: cannot be created: {e}", dir.display())))?;
    let probe = dir.join(format!(".floatbridge-probe.{}", std::process::id()));
    std::fs::write(&probe, b"")
        .map_err(|e| Error::Usage(format!("output directory {}: not writable: {e}", dir.display())))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_bounded_and_checked() {
        assert_eq!(parse_range("1:2:0.5", "x", 10).unwrap(), vec![1.0, 1.5, 2.0]);
        assert_eq!(parse_range("-1:-1:1", "x", 10).unwrap(), vec![-1.0]);
        for bad in ["1:2", "2:1:0.1", "1:2:0", "1:2:-1", "nan:1:1", "1:inf:1", "1:2:nan", "a:b:c", "1:2:3:4", ""] {
            assert!(parse_range(bad, "x", 10).is_err(), "{bad}");
        }
        let e = parse_range("-1e9:1e9:0.1", "--dirs", limits::MAX_DIRECTIONS).unwrap_err().to_string();
        assert!(e.contains("limit of 3601"), "{e}");
        // A step far below the spacing of the doubles still stays bounded.
        assert!(parse_range("0:1:1e-300", "x", 10).is_err());
    }
}
