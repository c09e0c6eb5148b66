//! Scenario files: which parameters to set, how long to simulate, how often
//! to record, and optionally a time table for the inputs. Names are the
//! variable table's, so a scenario means the same in the CLI and the FMU.
//!
//! ```json
//! { "parameters": { "gravity.y": 0, "bearing1.outer.angle": 0.1 },
//!   "stop_time": 1.0, "output_interval": 2e-5,
//!   "inputs": { "time": [0, 5], "shaft.speed": [20, 300] } }
//! ```
//!
//! `inputs` is optional: a strictly increasing `time` column and one column
//! per input, interpolated linearly in time and held after the last row.
//! The speed follows its table exactly (value and slope, the α term of the
//! unbalance force); a load is held at its value at the start of each piece.
//!
//! `gear_mesh` is optional too: `{"teeth": z, "mean": [Fx, Fy], "ripple":
//! [Fx, Fy]}` adds the force of a pinion on the shaft to the load inputs,
//! computed from the model's `shaft.angle` at each step as a master
//! coupling a drivetrain would (see [`gear_mesh`]).

use serde_json::{Map, Value};

pub mod gear_mesh;

pub use gear_mesh::GearMesh;

use crate::sim::{SimError, Simulation};
use crate::variables::{self as var, Causality, ValueType};

/// A parsed, checked scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Parameter (and input start) values by variable name, in file order.
    pub parameters: Vec<(String, f64)>,
    pub stop_time: f64,
    pub output_interval: f64,
    pub inputs: Option<InputTable>,
    /// A gear-mesh force added to the loads, from the shaft angle.
    pub gear_mesh: Option<GearMesh>,
}

/// Piecewise-linear input signals.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    pub time: Vec<f64>,
    /// (input name, values at `time`).
    pub columns: Vec<(String, Vec<f64>)>,
}

impl InputTable {
    /// The value and slope of column `c` at time t (held outside the table).
    pub fn value_and_slope(&self, c: usize, t: f64) -> (f64, f64) {
        let values = &self.columns[c].1;
        let n = self.time.len();
        if t < self.time[0] || n == 1 {
            return (values[0], 0.0);
        }
        if t >= self.time[n - 1] {
            return (values[n - 1], 0.0);
        }
        let k = self.time.partition_point(|&x| x <= t) - 1;
        let slope = (values[k + 1] - values[k]) / (self.time[k + 1] - self.time[k]);
        (values[k] + slope * (t - self.time[k]), slope)
    }

    /// The first breakpoint strictly after t, if any.
    pub fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.time.iter().copied().find(|&x| x > t)
    }
}

fn field_error(field: &str, message: impl std::fmt::Display) -> String {
    format!("{field}: {message}")
}

fn number(value: &Value, field: &str) -> Result<f64, String> {
    value
        .as_f64()
        .ok_or_else(|| field_error(field, format!("expected a number, got {value}")))
}

impl Scenario {
    /// Parses and checks a scenario from JSON text. Every value is checked
    /// against the variable table here, before any simulation starts; the
    /// error names the offending field.
    pub fn parse(text: &str) -> Result<Scenario, String> {
        let root: Value = serde_json::from_str(text).map_err(|e| format!("not valid JSON: {e}"))?;
        let object = root
            .as_object()
            .ok_or("the scenario must be a JSON object")?;
        for key in object.keys() {
            if ![
                "parameters",
                "stop_time",
                "output_interval",
                "inputs",
                "gear_mesh",
                "description",
            ]
            .contains(&key.as_str())
            {
                return Err(field_error(
                    key,
                    "unknown field (expected parameters, stop_time, output_interval, inputs, gear_mesh, description)",
                ));
            }
        }
        let stop_time = number(
            object.get("stop_time").ok_or("stop_time: missing")?,
            "stop_time",
        )?;
        if !(stop_time.is_finite() && stop_time > 0.0) {
            return Err(field_error(
                "stop_time",
                format!("must be a positive number of seconds, got {stop_time}"),
            ));
        }
        let output_interval = number(
            object
                .get("output_interval")
                .ok_or("output_interval: missing")?,
            "output_interval",
        )?;
        if !(output_interval.is_finite() && output_interval > 0.0 && output_interval <= stop_time) {
            return Err(field_error(
                "output_interval",
                format!("must be a positive number of seconds not above stop_time, got {output_interval}"),
            ));
        }
        let samples = stop_time / output_interval;
        if samples > 1e9 {
            return Err(field_error(
                "output_interval",
                format!("gives {samples:.0} samples; at most 1e9"),
            ));
        }
        let empty = Map::new();
        let parameter_object = match object.get("parameters") {
            None => &empty,
            Some(v) => v
                .as_object()
                .ok_or("parameters: must be an object of name: value")?,
        };
        let mut parameters = Vec::new();
        let mut probe = Simulation::new();
        for (name, value) in parameter_object {
            let field = format!("parameters.{name}");
            let variable =
                var::by_name(name).ok_or_else(|| field_error(&field, "unknown variable name"))?;
            if variable.causality == Causality::Output {
                return Err(field_error(&field, "is an output and cannot be set"));
            }
            let x = match variable.value_type {
                ValueType::Integer => value.as_i64().map(|i| i as f64).ok_or_else(|| {
                    field_error(&field, format!("expected an integer, got {value}"))
                })?,
                _ => number(value, &field)?,
            };
            probe
                .set_by_name(name, x)
                .map_err(|e| field_error(&field, e))?;
            parameters.push((name.clone(), x));
        }
        probe.initialize(0.0).map_err(|e| match e {
            SimError::InvalidParameters(reason) => field_error("parameters", reason),
            other => other.to_string(),
        })?;
        let inputs = match object.get("inputs") {
            None => None,
            Some(v) => Some(parse_inputs(v)?),
        };
        let gear_mesh = match object.get("gear_mesh") {
            None => None,
            Some(v) => Some(GearMesh::parse(v)?),
        };
        Ok(Scenario {
            parameters,
            stop_time,
            output_interval,
            inputs,
            gear_mesh,
        })
    }

    /// Reads and parses a scenario file.
    pub fn load(path: &std::path::Path) -> Result<Scenario, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Scenario::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The value the scenario gives a variable (its parameter entry, else
    /// the start value); for inputs, the value at t = 0.
    pub fn value_of(&self, name: &str) -> Option<f64> {
        if let Some(table) = &self.inputs {
            if let Some(c) = table.columns.iter().position(|(n, _)| n == name) {
                return Some(table.value_and_slope(c, 0.0).0);
            }
        }
        self.parameters
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
            .or_else(|| var::by_name(name)?.start)
    }

    /// A simulation with this scenario's parameters, initialized at t = 0.
    pub fn instantiate(&self) -> Result<Simulation, SimError> {
        let mut sim = Simulation::new();
        for (name, value) in &self.parameters {
            sim.set_by_name(name, *value)?;
        }
        sim.initialize(0.0)?;
        self.apply_inputs(&mut sim, 0.0)?;
        Ok(sim)
    }

    /// Sets the inputs of the table at time t (value and speed slope).
    fn apply_inputs(&self, sim: &mut Simulation, t: f64) -> Result<(), SimError> {
        if let Some(table) = &self.inputs {
            for (c, (name, _)) in table.columns.iter().enumerate() {
                let (value, slope) = table.value_and_slope(c, t);
                sim.set_by_name(name, value)?;
                if name == "shaft.speed" {
                    sim.set_speed_rate(slope)?;
                }
            }
        }
        Ok(())
    }

    /// The load (x, y) without the gear mesh at time t: the table's value
    /// where it has a column, else the scenario's value (`load_start`).
    fn base_load(&self, t: f64, load_start: [f64; 2]) -> [f64; 2] {
        let mut load = load_start;
        if let Some(table) = &self.inputs {
            for (c, (name, _)) in table.columns.iter().enumerate() {
                match name.as_str() {
                    "load.Fx" => load[0] = table.value_and_slope(c, t).0,
                    "load.Fy" => load[1] = table.value_and_slope(c, t).0,
                    _ => {}
                }
            }
        }
        load
    }

    /// Adds the gear-mesh force over the step [t, t + h] to the loads: its
    /// value at the present shaft angle, ramped to its value at the angle
    /// the speed input gives at t + h.
    fn apply_gear_mesh(
        &self,
        sim: &mut Simulation,
        h: f64,
        load_start: [f64; 2],
    ) -> Result<(), SimError> {
        let Some(gear) = &self.gear_mesh else {
            return Ok(());
        };
        let t = sim.time();
        let phi = sim.get_by_name("shaft.angle")?;
        let speed = sim.get_by_name("shaft.speed")?;
        let alpha = sim.input_rates().0;
        let phi_end = phi + speed * h + 0.5 * alpha * h * h;
        let base = self.base_load(t, load_start);
        let (start, end) = (gear.force(phi), gear.force(phi_end));
        sim.set_by_name("load.Fx", base[0] + start[0])?;
        sim.set_by_name("load.Fy", base[1] + start[1])?;
        sim.set_force_rate([0, 1].map(|i| (end[i] - start[i]) / h))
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

    /// Simulates the scenario, calling `record(time, &sim)` at t = 0 and at
    /// every output interval, and `progress(fraction)` as it goes.
    pub fn run(
        &self,
        mut record: impl FnMut(f64, &Simulation),
        mut progress: impl FnMut(f64),
    ) -> Result<Simulation, SimError> {
        let mut sim = self.instantiate()?;
        let load_start = [sim.get_by_name("load.Fx")?, sim.get_by_name("load.Fy")?];
        record(0.0, &sim);
        let rows = self.sample_count();
        for k in 1..rows {
            let t_next = self.output_time(k);
            // Split the interval at input-table breakpoints so that the
            // speed ramp is followed exactly.
            while sim.time() < t_next {
                let t = sim.time();
                let piece_end = self
                    .inputs
                    .as_ref()
                    .and_then(|table| table.next_breakpoint(t))
                    .filter(|&b| b < t_next)
                    .unwrap_or(t_next);
                self.apply_inputs(&mut sim, t)?;
                self.apply_gear_mesh(&mut sim, piece_end - t, load_start)?;
                sim.do_step(piece_end - t)?;
            }
            record(t_next, &sim);
            if k % 256 == 0 {
                progress(k as f64 / rows as f64);
            }
        }
        progress(1.0);
        Ok(sim)
    }
}

fn parse_inputs(value: &Value) -> Result<InputTable, String> {
    let object = value
        .as_object()
        .ok_or("inputs: must be an object of column name: [numbers]")?;
    let column = |name: &str, v: &Value| -> Result<Vec<f64>, String> {
        let field = format!("inputs.{name}");
        let array = v
            .as_array()
            .ok_or_else(|| field_error(&field, "must be an array of numbers"))?;
        array
            .iter()
            .enumerate()
            .map(|(i, x)| {
                let y = number(x, &format!("{field}[{i}]"))?;
                if y.is_finite() {
                    Ok(y)
                } else {
                    Err(field_error(&format!("{field}[{i}]"), "must be finite"))
                }
            })
            .collect()
    };
    let time = column("time", object.get("time").ok_or("inputs.time: missing")?)?;
    if time.is_empty() {
        return Err(field_error("inputs.time", "needs at least one row"));
    }
    if time.windows(2).any(|w| w[1] <= w[0]) {
        return Err(field_error("inputs.time", "must be strictly increasing"));
    }
    let mut columns = Vec::new();
    for (name, v) in object {
        if name == "time" {
            continue;
        }
        let field = format!("inputs.{name}");
        let variable =
            var::by_name(name).ok_or_else(|| field_error(&field, "unknown variable name"))?;
        if variable.causality != Causality::Input {
            return Err(field_error(
                &field,
                "is not an input (inputs are shaft.speed, load.Fx, load.Fy)",
            ));
        }
        let values = column(name, v)?;
        if values.len() != time.len() {
            return Err(field_error(
                &field,
                format!(
                    "has {} rows but inputs.time has {}",
                    values.len(),
                    time.len()
                ),
            ));
        }
        for (i, &x) in values.iter().enumerate() {
            variable
                .check_value(x)
                .map_err(|e| field_error(&format!("{field}[{i}]"), e))?;
        }
        columns.push((name.clone(), values));
    }
    Ok(InputTable { time, columns })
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
            let e = Scenario::parse(text).unwrap_err();
            assert!(e.contains(field), "{text}: {e}");
        }
    }

    #[test]
    fn input_table_interpolates_and_holds() {
        let table = InputTable {
            time: vec![0.0, 2.0],
            columns: vec![("shaft.speed".into(), vec![10.0, 30.0])],
        };
        assert_eq!(table.value_and_slope(0, 1.0), (20.0, 10.0));
        assert_eq!(table.value_and_slope(0, 3.0), (30.0, 0.0));
        assert_eq!(table.value_and_slope(0, 0.0), (10.0, 10.0));
        assert_eq!(table.value_and_slope(0, -1.0), (10.0, 0.0));
        assert_eq!(table.next_breakpoint(0.5), Some(2.0));
    }
}
