//! Wall time and peak memory of a child process, for `floatbridge bench` and the memory tests.
//!
//! Peak memory is the child's maximum resident set size as the kernel accounts it, read with
//! `wait4(2)` when the child is reaped (`ru_maxrss`, KiB on Linux). `wait4` gives the figure of
//! that one child, unlike `getrusage(RUSAGE_CHILDREN)`, which reports the largest of all children
//! waited for so far, and unlike polling `/proc/<pid>/status` (VmHWM) it cannot miss the end of
//! the run. Unix only; elsewhere the peak is reported as unknown.

use std::process::Command;
use std::time::Instant;

use crate::error::{Error, Result};

/// What a child run cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChildRun {
    /// Wall time from spawn to exit \[s\].
    pub wall_s: f64,
    /// Peak resident set size \[bytes\] (None where the platform does not report it).
    pub max_rss_bytes: Option<u64>,
    /// User + system CPU time \[s\] (None where the platform does not report it); unlike the
    /// wall time it does not depend on how busy the machine is.
    pub cpu_s: Option<f64>,
    /// Exit code (None if killed by a signal).
    pub code: Option<i32>,
}

/// Runs `cmd` to completion (its stdout and stderr are discarded) and measures it.
pub fn run_child(cmd: &mut Command) -> Result<ChildRun> {
    cmd.stdout(std::process::Stdio::null()).stderr(std::process::Stdio::null());
    let t0 = Instant::now();
    let child = cmd.spawn().map_err(|e| Error::Numerical(format!("cannot start {cmd:?}: {e}")))?;
    let (code, usage) = wait_with_rusage(child)?;
    let wall_s = t0.elapsed().as_secs_f64();
    Ok(ChildRun { wall_s, max_rss_bytes: usage.map(|u| u.0), cpu_s: usage.map(|u| u.1), code })
}

/// (exit code, (peak RSS \[bytes\], CPU \[s\]) if known).
type Waited = (Option<i32>, Option<(u64, f64)>);

#[cfg(unix)]
fn wait_with_rusage(child: std::process::Child) -> Result<Waited> {
    let pid = child.id() as libc::pid_t;
    let mut status: libc::c_int = 0;
    // SAFETY: `rusage` is plain data that wait4 fills; `status` is a valid out-pointer.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    if r != pid {
        return Err(Error::Numerical(format!("wait4({pid}): {}", std::io::Error::last_os_error())));
    }
    let code = libc::WIFEXITED(status).then(|| libc::WEXITSTATUS(status));
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    Ok((code, Some((usage.ru_maxrss as u64 * 1024, secs(usage.ru_utime) + secs(usage.ru_stime)))))
}

#[cfg(not(unix))]
fn wait_with_rusage(mut child: std::process::Child) -> Result<Waited> {
    let status = child.wait().map_err(|e| Error::Numerical(format!("wait: {e}")))?;
    Ok((status.code(), None))
}
