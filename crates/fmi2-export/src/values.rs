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

/// Implements [`ModelValue`] for `$value` through the model's getter and
/// setter of the table type `$type` (`|$v| …` passes the value to the
/// setter).
macro_rules! model_value {
    ($($value:ty: $type:ident, $get:ident, |$v:ident| $set:ident($pass:expr);)*) => {
        $(
            impl ModelValue for $value {
                const TYPE: ValueType = ValueType::$type;
                fn read<M: Fmi2Model>(model: &M, v: &'static Variable) -> Result<$value, ModelError> {
                    model.$get(v)
                }
                fn write<M: Fmi2Model>(
                    model: &mut M,
                    v: &'static Variable,
                    $v: $value,
                ) -> Result<(), ModelError> {
                    model.$set(v, $pass)
                }
            }
        )*
    };
}

model_value! {
    f64: Real, get_real, |value| set_real(value);
    i32: Integer, get_integer, |value| set_integer(value);
    bool: Boolean, get_boolean, |value| set_boolean(value);
    String: String, get_string, |value| set_string(&value);
}

/// A model value as the C type `C` of a version's API: the conversions
/// both ways, written once for FMI 2.0 and 3.0 (whose C types are the same
/// but for 2.0's integer Boolean).
pub trait CValue<C>: Sized {
    /// The C value; strings are kept alive in `strings` (the instance's
    /// buffer) and handed out as pointers into it.
    fn to_c(self, strings: &mut Vec<CString>) -> Result<C, ArgumentError>;

    /// The model value of the C value the master passed.
    ///
    /// # Safety
    /// For strings, `value` is NULL or points to a NUL-terminated string.
    unsafe fn from_c(value: C) -> Result<Self, ArgumentError>;
}

/// The C value is the model's: `f64`, `i32` and FMI 3.0's `bool`.
macro_rules! same_in_c {
    ($($t:ty),*) => {
        $(
            impl CValue<$t> for $t {
                fn to_c(self, _: &mut Vec<CString>) -> Result<$t, ArgumentError> {
                    Ok(self)
                }
                unsafe fn from_c(value: $t) -> Result<$t, ArgumentError> {
                    Ok(value)
                }
            }
        )*
    };
}

same_in_c!(f64, i32, bool);

/// FMI 2.0's Boolean is an integer: any non-zero value is true, as in C.
impl CValue<fmi2Boolean> for bool {
    fn to_c(self, _: &mut Vec<CString>) -> Result<fmi2Boolean, ArgumentError> {
        Ok(if self { fmi2True } else { fmi2False })
    }
    unsafe fn from_c(value: fmi2Boolean) -> Result<bool, ArgumentError> {
        Ok(value != fmi2False)
    }
}

impl CValue<*const c_char> for String {
    fn to_c(self, strings: &mut Vec<CString>) -> Result<*const c_char, ArgumentError> {
        string_to_c(self, strings)
    }
    unsafe fn from_c(value: *const c_char) -> Result<String, ArgumentError> {
        // SAFETY: the caller's guarantee is the callee's.
        unsafe { string_from_c(value) }
    }
}

/// One FMI value type: the C element type and the conversions between it
/// and the model's type.
pub trait ValueKind {
    /// The element type of the C arrays.
    type C: Copy;
    /// The type the model reads and writes.
    type Value: ModelValue + CValue<Self::C>;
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

    /// The C value of a model value (see [`CValue::to_c`]).
    fn to_c(value: Self::Value, strings: &mut Vec<CString>) -> Result<Self::C, ArgumentError> {
        value.to_c(strings)
    }

    /// The model value of the C value the master passed.
    ///
    /// # Safety
    /// For strings, `value` is NULL or points to a NUL-terminated string.
    unsafe fn from_c(value: Self::C) -> Result<Self::Value, ArgumentError> {
        // SAFETY: the caller's guarantee is the callee's.
        unsafe { Self::Value::from_c(value) }
    }
}

/// Defines the value kinds of a version's API: each one's C type, model
/// type and the names of its getter and setter.
macro_rules! value_kinds {
    ($($kind:ident: $c:ty, $value:ty, $get:literal, $set:literal;)*) => {
        $(
            #[doc = concat!("The values of `", $get, "` and `", $set, "`.")]
            pub struct $kind;

            impl $crate::values::ValueKind for $kind {
                type C = $c;
                type Value = $value;
                const GET: &'static str = $get;
                const SET: &'static str = $set;
            }
        )*
    };
}
pub(crate) use value_kinds;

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

value_kinds! {
    Real: fmi2Real, f64, "fmi2GetReal", "fmi2SetReal";
    Integer: fmi2Integer, i32, "fmi2GetInteger", "fmi2SetInteger";
    Boolean: fmi2Boolean, bool, "fmi2GetBoolean", "fmi2SetBoolean";
    Str: fmi2String, String, "fmi2GetString", "fmi2SetString";
}
