//! Result codes, the per-thread last error, and the boundary every extern
//! function goes through: a Rust panic becomes `GM_ERR_INTERNAL`, never an
//! unwind into C.

use crate::types::gm_status;
use std::cell::RefCell;
use std::ffi::{c_char, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// A failed call: its code and what went wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub status: gm_status,
    pub message: String,
}

impl Failure {
    pub fn new(status: gm_status, message: impl Into<String>) -> Self {
        Failure {
            status,
            message: message.into(),
        }
    }
}

/// `Err(Failure)` in one line.
macro_rules! fail {
    ($status:ident, $($arg:tt)*) => {
        return Err($crate::error::Failure::new($crate::types::gm_status::$status, format!($($arg)*)))
    };
}
pub(crate) use fail;

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn set_last_error(message: &str) {
    // An inner NUL would cut the message; show it instead.
    let text = CString::new(message.replace('\0', "\\0")).unwrap_or_default();
    let _ = LAST_ERROR.try_with(|e| {
        if let Ok(mut e) = e.try_borrow_mut() {
            *e = text;
        }
    });
}

/// The message of the last call on this thread that failed ("" if none has).
/// Valid until the next failing call on this thread; do not free it.
#[no_mangle]
pub extern "C" fn gm_last_error() -> *const c_char {
    // try_with: a thread that is exiting has no last error any more.
    LAST_ERROR
        .try_with(|e| e.try_borrow().map(|e| e.as_ptr()).ok())
        .ok()
        .flatten()
        .unwrap_or(c"".as_ptr())
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> &str {
    p.downcast_ref::<&str>()
        .copied()
        .or_else(|| p.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("a panic")
}

/// Runs `f` for an extern function: its failure or panic is recorded for
/// `gm_last_error()` and turned into a code.
pub(crate) fn guard(what: &str, f: impl FnOnce() -> Result<(), Failure>) -> gm_status {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => gm_status::GM_OK,
        Ok(Err(e)) => {
            set_last_error(&format!("{what}: {}", e.message));
            e.status
        }
        Err(p) => {
            set_last_error(&format!(
                "{what}: internal error (please report): {}",
                panic_text(&*p)
            ));
            gm_status::GM_ERR_INTERNAL
        }
    }
}

/// For the functions that have no error to report (names, frees): a panic,
/// which their code cannot raise short of a bug, gives `fallback` and a last error.
pub(crate) fn no_panic<T>(fallback: T, f: impl FnOnce() -> T) -> T {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(v) => v,
        Err(p) => {
            set_last_error(&format!(
                "internal error (please report): {}",
                panic_text(&*p)
            ));
            fallback
        }
    }
}

/// `guard` for a function returning a handle: NULL on failure, the code in `*err` if given.
pub(crate) fn guard_ptr<T>(
    what: &str,
    err: *mut gm_status,
    f: impl FnOnce() -> Result<Box<T>, Failure>,
) -> *mut T {
    let mut out: *mut T = std::ptr::null_mut();
    let status = guard(what, || {
        out = Box::into_raw(f()?);
        Ok(())
    });
    if !err.is_null() {
        // SAFETY: a non-NULL `err` points to a gm_status the caller owns.
        unsafe { *err = status };
    }
    out
}

/// A C string argument as UTF-8.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string that outlives the call.
pub(crate) unsafe fn c_str<'a>(p: *const c_char, name: &str) -> Result<&'a str, Failure> {
    if p.is_null() {
        fail!(GM_ERR_NULL, "{name} is NULL");
    }
    // SAFETY: checked non-NULL; NUL-terminated by the caller's contract.
    let s = unsafe { std::ffi::CStr::from_ptr(p) };
    match s.to_str() {
        Ok(s) => Ok(s),
        Err(e) => fail!(
            GM_ERR_INVALID,
            "{name} is not UTF-8 (byte {})",
            e.valid_up_to()
        ),
    }
}

/// A pointer argument as a reference.
///
/// # Safety
/// `p` is NULL or points to a valid `T` for the call.
pub(crate) unsafe fn arg<'a, T>(p: *const T, name: &str) -> Result<&'a T, Failure> {
    // SAFETY: the caller's contract.
    match unsafe { p.as_ref() } {
        Some(r) => Ok(r),
        None => fail!(GM_ERR_NULL, "{name} is NULL"),
    }
}
