//! The FMI 3.0 value types this layer reads and writes through the model
//! (FMI 3.0 section 2.2.6.2): `Float64` is 2.0's `Real`, `Int32` its
//! `Integer`, `Boolean` a C99 `bool`, `String` the same pointer. They reuse
//! the model methods of 2.0's kinds, so get/set exist once in the instance.

use std::ffi::CString;
use std::os::raw::c_char;

use super::types::{fmi3Boolean, fmi3Float64, fmi3Int32, fmi3String};
use crate::c_args::optional_string;
use crate::model::Fmi2Model;
use crate::values::ValueKind;
use crate::variables::{ValueType, Variable};

pub struct Float64;
pub struct Int32;
pub struct Boolean;
pub struct Str;

impl ValueKind for Float64 {
    type C = fmi3Float64;
    type Value = f64;
    const TYPE: ValueType = ValueType::Real;
    const GET: &'static str = "fmi3GetFloat64";
    const SET: &'static str = "fmi3SetFloat64";

    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<f64, String> {
        model.get_real(v)
    }
    fn write<M: Fmi2Model>(model: &mut M, v: &'static Variable, value: f64) -> Result<(), String> {
        model.set_real(v, value)
    }
    fn to_c(value: f64, _: &mut Vec<CString>) -> Result<fmi3Float64, String> {
        Ok(value)
    }
    unsafe fn from_c(value: fmi3Float64) -> Result<f64, String> {
        Ok(value)
    }
}

impl ValueKind for Int32 {
    type C = fmi3Int32;
    type Value = i32;
    const TYPE: ValueType = ValueType::Integer;
    const GET: &'static str = "fmi3GetInt32";
    const SET: &'static str = "fmi3SetInt32";

    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<i32, String> {
        model.get_integer(v)
    }
    fn write<M: Fmi2Model>(model: &mut M, v: &'static Variable, value: i32) -> Result<(), String> {
        model.set_integer(v, value)
    }
    fn to_c(value: i32, _: &mut Vec<CString>) -> Result<fmi3Int32, String> {
        Ok(value)
    }
    unsafe fn from_c(value: fmi3Int32) -> Result<i32, String> {
        Ok(value)
    }
}

impl ValueKind for Boolean {
    type C = fmi3Boolean;
    type Value = bool;
    const TYPE: ValueType = ValueType::Boolean;
    const GET: &'static str = "fmi3GetBoolean";
    const SET: &'static str = "fmi3SetBoolean";

    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<bool, String> {
        model.get_boolean(v)
    }
    fn write<M: Fmi2Model>(model: &mut M, v: &'static Variable, value: bool) -> Result<(), String> {
        model.set_boolean(v, value)
    }
    fn to_c(value: bool, _: &mut Vec<CString>) -> Result<fmi3Boolean, String> {
        Ok(value)
    }
    unsafe fn from_c(value: fmi3Boolean) -> Result<bool, String> {
        Ok(value)
    }
}

impl ValueKind for Str {
    type C = fmi3String;
    type Value = String;
    const TYPE: ValueType = ValueType::String;
    const GET: &'static str = "fmi3GetString";
    const SET: &'static str = "fmi3SetString";

    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<String, String> {
        model.get_string(v)
    }
    fn write<M: Fmi2Model>(
        model: &mut M,
        v: &'static Variable,
        value: String,
    ) -> Result<(), String> {
        model.set_string(v, &value)
    }
    fn to_c(value: String, strings: &mut Vec<CString>) -> Result<fmi3String, String> {
        let c = CString::new(value).map_err(|_| "a string value holds a NUL byte".to_string())?;
        // The pointer stays valid while the CString lives in the buffer.
        let pointer: *const c_char = c.as_ptr();
        strings.push(c);
        Ok(pointer)
    }
    unsafe fn from_c(value: fmi3String) -> Result<String, String> {
        // SAFETY: NULL or NUL-terminated, by the caller's guarantee.
        unsafe { optional_string(value) }.ok_or_else(|| "a string value is NULL".to_string())
    }
}
