//! Clean interruption: SIGINT/SIGTERM remove the temporary files of writes in progress, and a
//! closed stdout (`floatbridge … | head`) ends the process quietly.
//!
//! [`crate::io::atomic::write_atomic`] writes every result to a hidden temporary file and
//! renames it over the final name, so an interrupted run never leaves a partial file under a
//! final name. Without a handler, a signal arriving during a write would still leave the hidden
//! temporary file behind; [`install`] sets a handler that unlinks the temporary files registered
//! here (at most [`SLOTS`] at a time, one per concurrent write) and then re-raises the signal
//! with its default action, so the exit status is the usual one for the signal.
//!
//! The handler only does async-signal-safe things: atomic swaps on a fixed table of C-string
//! pointers, `unlink`, `signal` and `raise`. A slot is owned by whoever swaps the pointer out of
//! it: the writer frees it after the rename, the handler (about to end the process) never frees.
//!
//! SIGPIPE is reset to its default action, so writing to a closed pipe ends the process silently
//! instead of making `println!` panic ("failed printing to stdout").

use std::ffi::CString;
use std::path::Path;
use std::sync::atomic::{AtomicPtr, Ordering};

/// Number of temporary files that can be registered at once (writes run one at a time per
/// thread; further registrations beyond this are simply not cleaned up on a signal).
pub const SLOTS: usize = 64;

static TEMP_FILES: [AtomicPtr<libc::c_char>; SLOTS] = [const { AtomicPtr::new(std::ptr::null_mut()) }; SLOTS];

/// A registered temporary file; dropping it unregisters the path (call after the rename or the
/// removal of the file).
#[derive(Debug)]
pub struct Registration(Option<usize>);

/// Registers `path` for removal if SIGINT or SIGTERM arrives before the guard is dropped.
pub fn register(path: &Path) -> Registration {
    use std::os::unix::ffi::OsStrExt;
    let Ok(c) = CString::new(path.as_os_str().as_bytes()) else { return Registration(None) };
    let ptr = c.into_raw();
    for (i, slot) in TEMP_FILES.iter().enumerate() {
        if slot.compare_exchange(std::ptr::null_mut(), ptr, Ordering::AcqRel, Ordering::Acquire).is_ok() {
            return Registration(Some(i));
        }
    }
    // SAFETY: `ptr` came from `CString::into_raw` above and was not stored anywhere.
    drop(unsafe { CString::from_raw(ptr) });
    Registration(None)
}

impl Drop for Registration {
    fn drop(&mut self) {
        if let Some(i) = self.0 {
            let ptr = TEMP_FILES[i].swap(std::ptr::null_mut(), Ordering::AcqRel);
            if !ptr.is_null() {
                // SAFETY: the pointer was stored by `register` from `CString::into_raw`, and the
                // swap made this the only owner.
                drop(unsafe { CString::from_raw(ptr) });
            }
        }
    }
}

extern "C" fn on_signal(sig: libc::c_int) {
    for slot in &TEMP_FILES {
        let ptr = slot.swap(std::ptr::null_mut(), Ordering::AcqRel);
        if !ptr.is_null() {
            // SAFETY: a NUL-terminated path from `CString::into_raw`; unlink is async-signal-safe.
            unsafe { libc::unlink(ptr) };
        }
    }
    // SAFETY: signal and raise are async-signal-safe; the default action ends the process.
    unsafe {
        libc::signal(sig, libc::SIG_DFL);
        libc::raise(sig);
    }
}

/// Installs the SIGINT/SIGTERM handler and restores the default SIGPIPE action (call once at
/// the start of `main`).
pub fn install() {
    // SAFETY: installing handlers at start-up; `on_signal` only calls async-signal-safe functions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
        let handler = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
        libc::signal(libc::SIGINT, handler);
        libc::signal(libc::SIGTERM, handler);
    }
}
