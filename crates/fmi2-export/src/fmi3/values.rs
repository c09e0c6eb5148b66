//! The FMI 3.0 value types this layer reads and writes through the model
//! (FMI 3.0 section 2.2.6.2): `Float64` is 2.0's `Real`, `Int32` its
//! `Integer`, `Boolean` a C99 `bool`, `String` the same pointer. They reuse
//! the model methods of 2.0's kinds (`values::ModelValue`) and the
//! conversions (`values::CValue`), so get/set exist once in the instance.

use super::types::{fmi3Boolean, fmi3Float64, fmi3Int32, fmi3String};
use crate::values::value_kinds;

value_kinds! {
    Float64: fmi3Float64, f64, "fmi3GetFloat64", "fmi3SetFloat64";
    Int32: fmi3Int32, i32, "fmi3GetInt32", "fmi3SetInt32";
    Boolean: fmi3Boolean, bool, "fmi3GetBoolean", "fmi3SetBoolean";
    Str: fmi3String, String, "fmi3GetString", "fmi3SetString";
}
