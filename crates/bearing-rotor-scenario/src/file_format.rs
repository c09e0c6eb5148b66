//! The scenario file as JSON, read with serde: the shape of the file and
//! the JSON types of its values. What the values mean and whether they are
//! valid is [`crate::scenario`]'s job, which checks them against the
//! variable table.

use std::collections::BTreeMap;
use std::fmt;

use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;

use crate::error::{ScenarioError, ScenarioErrorKind};

/// A scenario file (every field but the description is optional to serde;
/// [`crate::Scenario::parse`] names a missing required one).
#[derive(Debug, Clone, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a JSON object with parameters, stop_time, output_interval, inputs, gear_mesh, description"
)]
pub struct ScenarioFile {
    /// Parameter (and input start) values by variable name.
    #[serde(default)]
    pub parameters: BTreeMap<String, Number>,
    pub stop_time: Option<Number>,
    pub output_interval: Option<Number>,
    /// A `time` column and one column per input.
    pub inputs: Option<BTreeMap<String, Vec<f64>>>,
    pub gear_mesh: Option<GearMeshFile>,
    /// Free text for the reader of the file.
    #[serde(default)]
    pub description: Option<String>,
}

/// `"gear_mesh": {"teeth": 23, "mean": [0, -50], "ripple": [0, 20]}`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, expecting = "an object {teeth, mean, ripple}")]
pub struct GearMeshFile {
    pub teeth: Option<Number>,
    /// Mean mesh force (x, y) [N].
    #[serde(default)]
    pub mean: Option<[f64; 2]>,
    /// Amplitude (x, y) of the mesh-order ripple [N].
    #[serde(default)]
    pub ripple: Option<[f64; 2]>,
}

/// A JSON number as written: an integer literal stays an integer, so that
/// an Integer variable can refuse `8.5` (and `8.0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Number {
    Integer(i64),
    Real(f64),
}

impl Number {
    /// The value as a real number.
    pub fn as_f64(self) -> f64 {
        match self {
            Number::Integer(i) => i as f64,
            Number::Real(x) => x,
        }
    }
}

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Number::Integer(i) => write!(f, "{i}"),
            Number::Real(x) => write!(f, "{x}"),
        }
    }
}

/// A JSON object read as `T`: serde reads a struct from an array too
/// (field by position), which a scenario file must not be.
struct Object<T>(T);

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Object<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Object<T>, D::Error> {
        struct ObjectVisitor<T>(std::marker::PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for ObjectVisitor<T> {
            type Value = Object<T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a JSON object")
            }
            fn visit_map<A: de::MapAccess<'de>>(self, map: A) -> Result<Object<T>, A::Error> {
                T::deserialize(de::value::MapAccessDeserializer::new(map)).map(Object)
            }
        }
        deserializer.deserialize_map(ObjectVisitor(std::marker::PhantomData))
    }
}

impl<'de> Deserialize<'de> for Number {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Number, D::Error> {
        struct NumberVisitor;
        impl Visitor<'_> for NumberVisitor {
            type Value = Number;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number")
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Number, E> {
                Ok(Number::Integer(v))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Number, E> {
                Ok(i64::try_from(v).map_or(Number::Real(v as f64), Number::Integer))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Number, E> {
                Ok(Number::Real(v))
            }
        }
        deserializer.deserialize_any(NumberVisitor)
    }
}

/// Reads a scenario file's JSON text. A syntax error says "not valid
/// JSON"; a value of the wrong type or an unknown field is named by its
/// path in the file (`parameters.rotor.mass`, `inputs.time[2]`).
pub fn read(text: &str) -> Result<ScenarioFile, ScenarioError> {
    let mut json = serde_json::Deserializer::from_str(text);
    let Object(file): Object<ScenarioFile> =
        serde_path_to_error::deserialize(&mut json).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            if inner.classify() != serde_json::error::Category::Data {
                return syntax_error(inner);
            }
            let message = inner.to_string();
            // serde says what went wrong in its first words.
            let kind = if message.starts_with("unknown field") {
                ScenarioErrorKind::UnknownName
            } else if message.starts_with("missing field") {
                ScenarioErrorKind::MissingField
            } else if message.starts_with("invalid type") || message.starts_with("invalid length") {
                ScenarioErrorKind::WrongType
            } else {
                ScenarioErrorKind::InvalidValue
            };
            match path.as_str() {
                "." => ScenarioError::new(kind, message),
                _ => ScenarioError::at(kind, path, message),
            }
        })?;
    json.end().map_err(syntax_error)?;
    Ok(file)
}

fn syntax_error(e: serde_json::Error) -> ScenarioError {
    ScenarioError::new(ScenarioErrorKind::Syntax, format!("not valid JSON: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integers_stay_integers() {
        let file = read(r#"{"parameters": {"a": 8, "b": 8.0, "c": 8.5, "d": -3}}"#).unwrap();
        assert_eq!(file.parameters["a"], Number::Integer(8));
        assert_eq!(file.parameters["b"], Number::Real(8.0));
        assert_eq!(file.parameters["c"], Number::Real(8.5));
        assert_eq!(file.parameters["d"], Number::Integer(-3));
    }

    #[test]
    fn errors_have_their_kind() {
        use ScenarioErrorKind::*;
        for (text, kind) in [
            (r#"{"parameters": {"rotor.mass": "3"}}"#, WrongType),
            (r#"{"gear_mesh": {"mean": [1]}}"#, WrongType),
            (r#"{"stoptime": 1}"#, UnknownName),
            (r#"{"parameters": "#, Syntax),
        ] {
            assert_eq!(read(text).unwrap_err().kind, kind, "{text}");
        }
    }

    #[test]
    fn errors_name_the_path() {
        for (text, expected) in [
            (
                r#"{"parameters": {"rotor.mass": "3"}}"#,
                "parameters.rotor.mass: invalid type: string \"3\", expected a number",
            ),
            (r#"{"inputs": {"time": [0, "a"]}}"#, "inputs.time[1]"),
            (r#"{"stoptime": 1}"#, "stoptime"),
            (
                r#"{"gear_mesh": {"teeth": 2, "phase": 1}}"#,
                "gear_mesh.phase",
            ),
            (r#"[1, 2]"#, "expected a JSON object"),
            (r#"{"parameters": {"#, "not valid JSON"),
            (r#"{} {}"#, "not valid JSON"),
        ] {
            let e = read(text).unwrap_err().to_string();
            assert!(e.contains(expected), "{text}: {e}");
        }
    }
}
