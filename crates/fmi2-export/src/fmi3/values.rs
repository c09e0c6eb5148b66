//! The FMI 3.0 value types this layer reads and writes through the model
//! (FMI 3.0 section 2.2.6.2): `Float64` is 2.0's `Real`, `Int32` its
//! `Integer`, `Boolean` a C99 `bool`, `String` the same pointer. They reuse
//! the model methods of 2.0's kinds (`values::ModelValue`), so get/set
//! exist once in the instance.

use std::ffi::CString;

use super::types::{fmi3Boolean, fmi3Float64, fmi3Int32, fmi3String};
use crate::error::ArgumentError;
use crate::values::{string_from_c, string_to_c, ValueKind};

pub struct Float64;
pub struct Int32;
pub struct Boolean;
pub struct Str;

impl ValueKind for Float64 {
    type C = fmi3Float64;
    type Value = f64;
    const GET: &'static str = "fmi3GetFloat64";
    const SET: &'static str = "fmi3SetFloat64";

    fn to_c(value: f64, _: &mut Vec<CString>) -> Result<fmi3Float64, ArgumentError> {
        Ok(value)
    }
    unsafe fn from_c(value: fmi3Float64) -> Result<f64, ArgumentError> {
        Ok(value)
    }
}

impl ValueKind for Int32 {
    type C = fmi3Int32;
    type Value = i32;
    const GET: &'static str = "fmi3GetInt32";
    const SET: &'static str = "fmi3SetInt32";

    fn to_c(value: i32, _: &mut Vec<CString>) -> Result<fmi3Int32, ArgumentError> {
        Ok(value)
    }
    unsafe fn from_c(value: fmi3Int32) -> Result<i32, ArgumentError> {
        Ok(value)
    }
}

impl ValueKind for Boolean {
    type C = fmi3Boolean;
    type Value = bool;
    const GET: &'static str = "fmi3GetBoolean";
    const SET: &'static str = "fmi3SetBoolean";

    fn to_c(value: bool, _: &mut Vec<CString>) -> Result<fmi3Boolean, ArgumentError> {
        Ok(value)
    }
    unsafe fn from_c(value: fmi3Boolean) -> Result<bool, ArgumentError> {
        Ok(value)
    }
}

impl ValueKind for Str {
    type C = fmi3String;
    type Value = String;
    const GET: &'static str = "fmi3GetString";
    const SET: &'static str = "fmi3SetString";

    fn to_c(value: String, strings: &mut Vec<CString>) -> Result<fmi3String, ArgumentError> {
        string_to_c(value, strings)
    }
    unsafe fn from_c(value: fmi3String) -> Result<String, ArgumentError> {
        // SAFETY: the caller's guarantee is the callee's.
        unsafe { string_from_c(value) }
    }
}
