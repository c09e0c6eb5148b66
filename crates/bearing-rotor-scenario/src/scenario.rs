//! The checked scenario: every value of a scenario file checked against
//! the variable table before any simulation starts, so that a bad file is
//! refused with a message naming its field and nothing runs.
//!
//! `inputs` (optional) is a strictly increasing `time` column and one
//! column per input, interpolated linearly in time and held after the last
//! row ([`InputTable`]). The speed follows its table exactly (value and
//! slope, the α term of the unbalance force); a load is held at its value
//! at the start of each piece. `gear_mesh` (optional) adds the force of a
//! pinion on the shaft to the load inputs ([`GearMesh`]).

use std::collections::BTreeMap;

use bearing_rotor::variables::{self as var, Causality, ValueType, Variable};
use bearing_rotor::{SimError, Simulation};

use crate::error::{ScenarioError, ScenarioErrorKind};
use crate::file_format::{self, Number};
use crate::{GearMesh, InputTable};

/// A parsed, checked scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Parameter (and input start) values by variable name, in name order.
    pub parameters: Vec<(String, f64)>,
    pub stop_time: f64,
    pub output_interval: f64,
    pub inputs: Option<InputTable>,
    /// A gear-mesh force added to the loads, from the shaft angle.
    pub gear_mesh: Option<GearMesh>,
}

/// `field: message`, of `kind`.
fn field_error(
    kind: ScenarioErrorKind,
    field: &str,
    message: impl std::fmt::Display,
) -> ScenarioError {
    ScenarioError::at(kind, field, message.to_string())
}

fn missing(field: &str) -> ScenarioError {
    field_error(ScenarioErrorKind::MissingField, field, "missing")
}

/// The most output rows a scenario may ask for.
const MAX_SAMPLES: f64 = 1e9;

impl Scenario {
    /// Parses and checks a scenario from JSON text. Every value is checked
    /// against the variable table here, before any simulation starts; the
    /// error names the offending field.
    pub fn parse(text: &str) -> Result<Scenario, ScenarioError> {
        let file = file_format::read(text)?;
        let stop_time = file.stop_time.ok_or_else(|| missing("stop_time"))?.as_f64();
        if !(stop_time.is_finite() && stop_time > 0.0) {
            return Err(field_error(
                ScenarioErrorKind::InvalidValue,
                "stop_time",
                format!("must be a positive number of seconds, got {stop_time}"),
            ));
        }
        let output_interval = file
            .output_interval
            .ok_or_else(|| missing("output_interval"))?
            .as_f64();
        if !(output_interval.is_finite() && output_interval > 0.0 && output_interval <= stop_time) {
            return Err(field_error(ScenarioErrorKind::InvalidValue,
                "output_interval",
                format!("must be a positive number of seconds not above stop_time, got {output_interval}"),
            ));
        }
        let samples = stop_time / output_interval;
        if samples > MAX_SAMPLES {
            return Err(field_error(
                ScenarioErrorKind::InvalidValue,
                "output_interval",
                format!("gives {samples:.0} samples; at most {MAX_SAMPLES:e}"),
            ));
        }
        let parameters = check_parameters(&file.parameters)?;
        let inputs = file.inputs.as_ref().map(check_inputs).transpose()?;
        let gear_mesh = file
            .gear_mesh
            .as_ref()
            .map(GearMesh::from_file)
            .transpose()?;
        Ok(Scenario {
            parameters,
            stop_time,
            output_interval,
            inputs,
            gear_mesh,
        })
    }

    /// Reads and parses a scenario file.
    pub fn load(path: &std::path::Path) -> Result<Scenario, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|e| {
            ScenarioError::new(
                ScenarioErrorKind::Io,
                format!("cannot read {}: {e}", path.display()),
            )
        })?;
        Scenario::parse(&text).map_err(|e| e.within(path.display()))
    }

    /// The value the scenario gives a variable (its parameter entry, else
    /// the start value); for inputs, the value at t = 0.
    pub fn value_of(&self, name: &str) -> Option<f64> {
        if let Some(table) = &self.inputs {
            if let Some(c) = table.column(name) {
                return Some(table.value_and_slope(c, 0.0).0);
            }
        }
        self.parameters
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
            .or_else(|| var::by_name(name)?.start)
    }

    /// Number of output rows including t = 0.
    pub fn sample_count(&self) -> usize {
        (self.stop_time / self.output_interval + 1e-9).floor() as usize + 1
    }

    /// The time of output row k. When the sample rate is a whole number of
    /// hertz (50 kHz), k / rate is the correctly rounded decimal time.
    pub fn output_time(&self, k: usize) -> f64 {
        let rate = 1.0 / self.output_interval;
        if (rate - rate.round()).abs() < 1e-9 * rate {
            k as f64 / rate.round()
        } else {
            k as f64 * self.output_interval
        }
    }
}

/// The variable `name` of the table; an unknown one is refused at `field`.
fn variable_named(name: &str, field: &str) -> Result<&'static Variable, ScenarioError> {
    var::by_name(name).ok_or_else(|| {
        field_error(
            ScenarioErrorKind::UnknownName,
            field,
            "unknown variable name",
        )
    })
}

/// Checks each parameter against the variable table (name, settable, type,
/// range), then all of them together as a model.
fn check_parameters(
    values: &BTreeMap<String, Number>,
) -> Result<Vec<(String, f64)>, ScenarioError> {
    let mut parameters = Vec::new();
    let mut probe = Simulation::new();
    for (name, &value) in values {
        let field = format!("parameters.{name}");
        let variable = variable_named(name, &field)?;
        if variable.causality == Causality::Output {
            return Err(field_error(
                ScenarioErrorKind::InvalidValue,
                &field,
                "is an output and cannot be set",
            ));
        }
        let x = match (variable.value_type, value) {
            (ValueType::Integer, Number::Integer(i)) => i as f64,
            (ValueType::Integer, Number::Real(_)) => {
                return Err(field_error(
                    ScenarioErrorKind::WrongType,
                    &field,
                    format!("expected an integer, got {value}"),
                ))
            }
            (_, number) => number.as_f64(),
        };
        probe
            .set_by_name(name, x)
            .map_err(|e| field_error(ScenarioErrorKind::InvalidValue, &field, e))?;
        parameters.push((name.clone(), x));
    }
    probe.initialize(0.0).map_err(|e| match e {
        SimError::InvalidParameters(e) => {
            field_error(ScenarioErrorKind::InvalidValue, "parameters", e)
        }
        other => ScenarioError::new(ScenarioErrorKind::InvalidValue, other.to_string()),
    })?;
    Ok(parameters)
}

/// Checks the `inputs` table: a strictly increasing `time` column and
/// columns of inputs, each as long as `time`, each value in range.
fn check_inputs(columns: &BTreeMap<String, Vec<f64>>) -> Result<InputTable, ScenarioError> {
    let time = columns
        .get("time")
        .ok_or_else(|| missing("inputs.time"))?
        .clone();
    if time.is_empty() {
        return Err(field_error(
            ScenarioErrorKind::InvalidValue,
            "inputs.time",
            "needs at least one row",
        ));
    }
    if time.windows(2).any(|w| w[1] <= w[0]) {
        return Err(field_error(
            ScenarioErrorKind::InvalidValue,
            "inputs.time",
            "must be strictly increasing",
        ));
    }
    let mut table = Vec::new();
    for (name, values) in columns {
        if name == "time" {
            continue;
        }
        let field = format!("inputs.{name}");
        let variable = variable_named(name, &field)?;
        if variable.causality != Causality::Input {
            return Err(field_error(
                ScenarioErrorKind::InvalidValue,
                &field,
                "is not an input (inputs are shaft.speed, load.Fx, load.Fy)",
            ));
        }
        if values.len() != time.len() {
            return Err(field_error(
                ScenarioErrorKind::InvalidValue,
                &field,
                format!(
                    "has {} rows but inputs.time has {}",
                    values.len(),
                    time.len()
                ),
            ));
        }
        for (i, &x) in values.iter().enumerate() {
            variable.check_value(x).map_err(|e| {
                field_error(ScenarioErrorKind::InvalidValue, &format!("{field}[{i}]"), e)
            })?;
        }
        table.push((name.clone(), values.clone()));
    }
    Ok(InputTable {
        time,
        columns: table,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_fields_are_named() {
        let cases = [
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "parameters": {"rotor.mas": 3}}"#,
                "parameters.rotor.mas",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "parameters": {"rotor.mass": -3}}"#,
                "parameters.rotor.mass",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "parameters": {"rotor.mass": "3"}}"#,
                "parameters.rotor.mass",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "parameters": {"bearing.ballCount": 2}}"#,
                "parameters.bearing.ballCount",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "parameters": {"bearing.ballCount": 8.5}}"#,
                "parameters.bearing.ballCount",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "parameters": {"bearing2.inner.width": 0}}"#,
                "parameters.bearing2.inner.width",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "parameters": {"pedestal1.ax": 0}}"#,
                "parameters.pedestal1.ax",
            ),
            (r#"{"stop_time": -1, "output_interval": 0.1}"#, "stop_time"),
            (r#"{"output_interval": 0.1}"#, "stop_time"),
            (
                r#"{"stop_time": 1, "output_interval": 0}"#,
                "output_interval",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "stoptime": 1}"#,
                "stoptime",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "inputs": {"time": [0, 0], "shaft.speed": [1, 2]}}"#,
                "inputs.time",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "inputs": {"time": [0, 1], "shaft.speed": [1]}}"#,
                "inputs.shaft.speed",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "inputs": {"time": [0, 1], "rotor.mass": [1, 2]}}"#,
                "inputs.rotor.mass",
            ),
            (
                r#"{"stop_time": 1, "output_interval": 0.1, "parameters": {"bearing.ballDiameter": 0.1}}"#,
                "bearing.ballDiameter",
            ),
        ];
        for (text, field) in cases {
            let e = Scenario::parse(text).unwrap_err().to_string();
            assert!(e.contains(field), "{text}: {e}");
        }
    }

    #[test]
    fn the_offending_field_is_named_apart_from_the_problem() {
        let text = r#"{"stop_time": 1, "output_interval": 0.1, "inputs": {"time": [0, 1], "shaft.speed": [1]}}"#;
        let e = Scenario::parse(text).unwrap_err();
        assert_eq!(e.kind, ScenarioErrorKind::InvalidValue, "{e}");
        assert_eq!(e.field.as_deref(), Some("inputs.shaft.speed"), "{e}");
        assert!(!e.problem.contains("inputs.shaft.speed"), "{e}");
        let e = e.within("case.json");
        assert_eq!(e.source.as_deref(), Some("case.json"));
        assert!(
            e.to_string().starts_with("case.json: inputs.shaft.speed: "),
            "{e}"
        );
    }
}
