//! The four FMI value types as one generic description, so that the
//! `fmi2Get…`/`fmi2Set…` functions are written once (FMI 2.0 section
//! 2.1.7): the C element type, the model's Rust type, the conversions
//! between them, and which [`Fmi2Model`] methods read and write them.

use std::ffi::CString;
use std::os::raw::c_char;

use crate::c_args::optional_string;
use crate::error::{ArgumentError, ModelError, StringArgument};
use crate::model::Fmi2Model;
use crate::types::{fmi2Boolean, fmi2False, fmi2Integer, fmi2Real, fmi2String, fmi2True};
use crate::variables::{ValueType, Variable};

/// A value of the model's own type, read and written through the
/// [`Fmi2Model`] method of its FMI 2.0 type (the FMI 3.0 types reuse
/// them, see `fmi3::values`).
pub trait ModelValue: Sized {
    const TYPE: ValueType;
    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<Self, ModelError>;
    fn write<M: Fmi2Model>(
        model: &mut M,
        v: &'static Variable,
        value: Self,
    ) -> Result<(), ModelError>;
}

impl ModelValue for f64 {
    const TYPE: ValueType = ValueType::Real;
    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<f64, ModelError> {
        model.get_real(v)
    }
    fn write<M: Fmi2Model>(
        model: &mut M,
        v: &'static Variable,
        value: f64,
    ) -> Result<(), ModelError> {
        model.set_real(v, value)
    }
}

impl ModelValue for i32 {
    const TYPE: ValueType = ValueType::Integer;
    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<i32, ModelError> {
        model.get_integer(v)
    }
    fn write<M: Fmi2Model>(
        model: &mut M,
        v: &'static Variable,
        value: i32,
    ) -> Result<(), ModelError> {
        model.set_integer(v, value)
    }
}

impl ModelValue for bool {
    const TYPE: ValueType = ValueType::Boolean;
    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<bool, ModelError> {
        model.get_boolean(v)
    }
    fn write<M: Fmi2Model>(
        model: &mut M,
        v: &'static Variable,
        value: bool,
    ) -> Result<(), ModelError> {
        model.set_boolean(v, value)
    }
}

impl ModelValue for String {
    const TYPE: ValueType = ValueType::String;
    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<String, ModelError> {
        model.get_string(v)
    }
    fn write<M: Fmi2Model>(
        model: &mut M,
        v: &'static Variable,
        value: String,
    ) -> Result<(), ModelError> {
        model.set_string(v, &value)
    }
}

/// One FMI value type: the C element type and the conversions between it
/// and the model's type.
pub trait ValueKind {
    /// The element type of the C arrays.
    type C: Copy;
    /// The type the model reads and writes.
    type Value: ModelValue;
    const TYPE: ValueType = <Self::Value as ModelValue>::TYPE;
    /// The names of the getter and setter, for the log.
    const GET: &'static str;
    const SET: &'static str;

    fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<Self::Value, ModelError> {
        Self::Value::read(model, v)
    }
    fn write<M: Fmi2Model>(
        model: &mut M,
        v: &'static Variable,
        value: Self::Value,
    ) -> Result<(), ModelError> {
        Self::Value::write(model, v, value)
    }

    /// The C value of a model value; strings are kept alive in `strings`
    /// (the instance's buffer) and handed out as pointers into it.
    fn to_c(value: Self::Value, strings: &mut Vec<CString>) -> Result<Self::C, ArgumentError>;

    /// The model value of the C value the master passed.
    ///
    /// # Safety
    /// For strings, `value` is NULL or points to a NUL-terminated string.
    unsafe fn from_c(value: Self::C) -> Result<Self::Value, ArgumentError>;
}

/// A string handed to the master (both versions' strings are C strings):
/// kept alive in `strings`, the instance's buffer, until the next call.
pub fn string_to_c(
    value: String,
    strings: &mut Vec<CString>,
) -> Result<*const c_char, ArgumentError> {
    let c = CString::new(value).map_err(|_| ArgumentError::StringHoldsNul)?;
    // The pointer stays valid while the CString lives in the buffer:
    // moving the CString into the vector does not move its bytes.
    let pointer: *const c_char = c.as_ptr();
    strings.push(c);
    Ok(pointer)
}

/// A string the master passed.
///
/// # Safety
/// `value` is NULL or points to a NUL-terminated string.
pub unsafe fn string_from_c(value: *const c_char) -> Result<String, ArgumentError> {
    // SAFETY: NULL or NUL-terminated, by the caller's guarantee.
    unsafe { optional_string(value) }.ok_or(ArgumentError::NullString(StringArgument::Value))
}

pub struct Real;
pub struct Integer;
pub struct Boolean;
pub struct Str;

impl ValueKind for Real {
    type C = fmi2Real;
    type Value = f64;
    const GET: &'static str = "fmi2GetReal";
    const SET: &'static str = "fmi2SetReal";

    fn to_c(value: f64, _: &mut Vec<CString>) -> Result<fmi2Real, ArgumentError> {
        Ok(value)
    }
    unsafe fn from_c(value: fmi2Real) -> Result<f64, ArgumentError> {
        Ok(value)
    }
}

impl ValueKind for Integer {
    type C = fmi2Integer;
    type Value = i32;
    const GET: &'static str = "fmi2GetInteger";
    const SET: &'static str = "fmi2SetInteger";

    fn to_c(value: i32, _: &mut Vec<CString>) -> Result<fmi2Integer, ArgumentError> {
        Ok(value)
    }
    unsafe fn from_c(value: fmi2Integer) -> Result<i32, ArgumentError> {
        Ok(value)
    }
}

impl ValueKind for Boolean {
    type C = fmi2Boolean;
    type Value = bool;
    const GET: &'static str = "fmi2GetBoolean";
    const SET: &'static str = "fmi2SetBoolean";

    fn to_c(value: bool, _: &mut Vec<CString>) -> Result<fmi2Boolean, ArgumentError> {
        Ok(if value { fmi2True } else { fmi2False })
    }
    /// Any non-zero value is true, as in C.
    unsafe fn from_c(value: fmi2Boolean) -> Result<bool, ArgumentError> {
        Ok(value != fmi2False)
    }
}

impl ValueKind for Str {
    type C = fmi2String;
    type Value = String;
    const GET: &'static str = "fmi2GetString";
    const SET: &'static str = "fmi2SetString";

    fn to_c(value: String, strings: &mut Vec<CString>) -> Result<fmi2String, ArgumentError> {
        string_to_c(value, strings)
    }
    unsafe fn from_c(value: fmi2String) -> Result<String, ArgumentError> {
        // SAFETY: the caller's guarantee is the callee's.
        unsafe { string_from_c(value) }
    }
}
