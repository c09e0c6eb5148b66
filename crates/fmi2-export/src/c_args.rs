//! Turning C arguments (arrays with a length, NUL-terminated strings) into
//! Rust slices and strings, refusing NULL where the standard requires a
//! pointer.

use std::ffi::CStr;
use std::os::raw::c_char;

use crate::error::{ArgumentError, StringArgument};

/// The `n` elements at `ptr`; NULL is allowed only for `n = 0`
/// (`argument` names the array in the error).
///
/// # Safety
/// Unless NULL, `ptr` points to `n` initialized elements that stay valid
/// and unaliased by writes for `'a`.
pub unsafe fn input_slice<'a, T>(
    ptr: *const T,
    n: usize,
    argument: &'static str,
) -> Result<&'a [T], ArgumentError> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(ArgumentError::NullArray {
            argument,
            length: n,
        });
    }
    // SAFETY: non-null, and the caller guarantees n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// The `n` writable elements at `ptr`; NULL is allowed only for `n = 0`.
///
/// # Safety
/// Unless NULL, `ptr` points to `n` elements writable and not otherwise
/// accessed for `'a`.
pub unsafe fn output_slice<'a, T>(
    ptr: *mut T,
    n: usize,
    argument: &'static str,
) -> Result<&'a mut [T], ArgumentError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(ArgumentError::NullArray {
            argument,
            length: n,
        });
    }
    // SAFETY: non-null, and the caller guarantees n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// The string at `ptr`, or `None` for NULL.
///
/// # Safety
/// Unless NULL, `ptr` points to a NUL-terminated string.
pub unsafe fn optional_string(ptr: *const c_char) -> Option<String> {
    if ptr.is_null() {
        None
    } else {
        // SAFETY: non-null and NUL-terminated by the caller's guarantee.
        Some(
            unsafe { CStr::from_ptr(ptr) }
                .to_string_lossy()
                .into_owned(),
        )
    }
}

/// The `n` log category names of `fmi2SetDebugLogging` and
/// `fmi3SetDebugLogging`; a NULL name is refused with its index.
///
/// # Safety
/// Unless NULL, `categories` points to `n` pointers, each NULL or to a
/// NUL-terminated string.
pub unsafe fn category_names(
    categories: *const *const c_char,
    n: usize,
) -> Result<Vec<String>, ArgumentError> {
    // SAFETY: the caller's guarantee.
    let pointers = unsafe { input_slice(categories, n, "categories") }?;
    pointers
        .iter()
        .enumerate()
        .map(|(index, &p)| {
            // SAFETY: NULL or NUL-terminated, by the caller's guarantee.
            unsafe { optional_string(p) }.ok_or(ArgumentError::NullString(
                StringArgument::Category { index },
            ))
        })
        .collect()
}
