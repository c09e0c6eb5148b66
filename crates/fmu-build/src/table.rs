//! The variable table `modelDescription/variables.json`, read once into typed
//! rows so that every generator below works on the same checked data.

use serde_json::Value;

/// One unit of the `units` map: its name and SI base-unit exponents
/// (FMI 2.0 section 2.2.2, `BaseUnit`). An empty list means the unit has no
/// integral-exponent expression (`N/m1.5`) and gets no `BaseUnit`.
pub struct Unit {
    pub name: String,
    pub exponents: Vec<(String, i64)>,
}

/// One row of the table, as written in the JSON file.
pub struct Row {
    pub name: String,
    pub value_reference: u64,
    pub value_type: String,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub start: Option<f64>,
    pub unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub strictly_positive: bool,
    pub description: String,
    /// The index in the model's state vector, for a continuous state.
    pub state: Option<usize>,
    /// The name of the state this variable is the derivative of.
    pub derivative_of: Option<String>,
    /// Where the model keeps the value: a Rust place below the struct that
    /// holds the model's settable values or its outputs (see
    /// [`crate::FieldAccess`]), e.g. `parameters.rotor.mass_kg`.
    pub field: Option<String>,
}

/// The whole table.
pub struct Table {
    pub model_name: String,
    pub model_identifier: String,
    pub description: String,
    pub author: String,
    pub units: Vec<Unit>,
    pub rows: Vec<Row>,
}

fn text(v: &Value, key: &str) -> String {
    v[key]
        .as_str()
        .unwrap_or_else(|| panic!("variables.json: '{key}' must be a string"))
        .to_string()
}

fn optional_text(v: &Value, key: &str) -> Option<String> {
    v.get(key).and_then(Value::as_str).map(str::to_string)
}

impl Table {
    /// Parses the JSON text; panics (failing the build) with the offending
    /// field on anything malformed or duplicated.
    pub fn parse(json: &str) -> Table {
        let root: Value =
            serde_json::from_str(json).expect("parse modelDescription/variables.json");
        let units = root["units"]
            .as_object()
            .expect("variables.json: 'units' must be an object")
            .iter()
            .map(|(name, exponents)| Unit {
                name: name.clone(),
                exponents: exponents
                    .as_object()
                    .unwrap_or_else(|| panic!("unit {name}: exponents must be an object"))
                    .iter()
                    .map(|(base, e)| {
                        let e = e.as_i64().unwrap_or_else(|| {
                            panic!("unit {name}: exponent of {base} must be an integer")
                        });
                        (base.clone(), e)
                    })
                    .collect(),
            })
            .collect::<Vec<_>>();
        let mut seen_vr = std::collections::BTreeSet::new();
        let mut seen_name = std::collections::BTreeSet::new();
        let rows = root["variables"]
            .as_array()
            .expect("variables.json: 'variables' must be an array")
            .iter()
            .map(|v| {
                let row = Row {
                    name: text(v, "name"),
                    value_reference: v["valueReference"].as_u64().expect("valueReference"),
                    value_type: text(v, "type"),
                    causality: text(v, "causality"),
                    variability: text(v, "variability"),
                    initial: optional_text(v, "initial"),
                    start: v.get("start").and_then(Value::as_f64),
                    unit: optional_text(v, "unit"),
                    min: v.get("min").and_then(Value::as_f64),
                    max: v.get("max").and_then(Value::as_f64),
                    strictly_positive: v.get("positive").and_then(Value::as_bool).unwrap_or(false),
                    description: optional_text(v, "description").unwrap_or_default(),
                    state: v
                        .get("state")
                        .map(|k| k.as_u64().expect("state must be a state-vector index") as usize),
                    derivative_of: optional_text(v, "derivativeOf"),
                    field: optional_text(v, "field"),
                };
                assert!(
                    seen_vr.insert(row.value_reference),
                    "duplicate valueReference {}",
                    row.value_reference
                );
                assert!(
                    seen_name.insert(row.name.clone()),
                    "duplicate name {}",
                    row.name
                );
                if let Some(unit) = &row.unit {
                    assert!(
                        units.iter().any(|u| &u.name == unit),
                        "{}: unit {unit} is not in 'units'",
                        row.name
                    );
                }
                row
            })
            .collect::<Vec<Row>>();
        check_states(&rows);
        Table {
            model_name: text(&root, "modelName"),
            model_identifier: text(&root, "modelIdentifier"),
            description: text(&root, "description"),
            author: text(&root, "author"),
            units,
            rows,
        }
    }

    /// The ScalarVariable index (1-based) of the variable named `name`.
    pub fn index_of(&self, name: &str) -> usize {
        1 + self
            .rows
            .iter()
            .position(|r| r.name == name)
            .unwrap_or_else(|| panic!("variables.json has no variable {name}"))
    }

    /// The ScalarVariable index of state k.
    pub fn state_index(&self, k: usize) -> usize {
        1 + self
            .rows
            .iter()
            .position(|r| r.state == Some(k))
            .expect("every state has a variable")
    }

    /// The number of continuous states.
    pub fn state_count(&self) -> usize {
        self.rows.iter().filter(|r| r.state.is_some()).count()
    }

    /// The state-vector index that row `row` is the derivative of.
    pub fn derivative_state(&self, row: &Row) -> Option<usize> {
        let of = row.derivative_of.as_deref()?;
        self.rows
            .iter()
            .find(|r| r.name == of)
            .and_then(|r| r.state)
    }

    /// The units that some variable uses, sorted by name (serde_json keeps
    /// object keys sorted), so the XML does not depend on the file order.
    pub fn used_units(&self) -> impl Iterator<Item = &Unit> {
        self.units.iter().filter(|u| {
            self.rows
                .iter()
                .any(|r| r.unit.as_deref() == Some(u.name.as_str()))
        })
    }
}

/// The continuous states (rows with `"state": k`) are numbered 0..n
/// without gaps or repeats, and each has exactly one derivative variable
/// `der(name)`, a local one (FMI 2.0 section 2.2.7: the `derivative`
/// attribute).
fn check_states(rows: &[Row]) {
    let count = rows.iter().filter(|r| r.state.is_some()).count();
    for k in 0..count {
        let states: Vec<&Row> = rows.iter().filter(|r| r.state == Some(k)).collect();
        assert!(
            states.len() == 1,
            "state {k} must have exactly one variable"
        );
        let name = &states[0].name;
        let derivatives = rows
            .iter()
            .filter(|r| r.derivative_of.as_deref() == Some(name.as_str()))
            .count();
        assert!(derivatives == 1, "state {name} must have one derivative");
    }
    for r in rows {
        if let Some(of) = &r.derivative_of {
            assert_eq!(
                r.name,
                format!("der({of})"),
                "derivative names follow der(x)"
            );
            assert!(r.causality == "local", "{}: derivatives are local", r.name);
            assert!(
                rows.iter().any(|s| &s.name == of && s.state.is_some()),
                "{}: {of} is not a state",
                r.name
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &str = r#"{ "modelName": "M", "modelIdentifier": "M", "description": "d", "author": "a",
        "units": { "s": { "s": 1 } },
        "variables": [
          { "name": "t0", "valueReference": 1, "type": "Real", "causality": "parameter",
            "variability": "fixed", "start": 0.5, "unit": "s", "min": 0.0, "positive": true },
          { "name": "y", "valueReference": 2, "type": "Real", "causality": "output",
            "variability": "continuous", "initial": "calculated" } ] }"#;

    #[test]
    fn rows_come_back_typed() {
        let table = Table::parse(TABLE);
        assert_eq!(table.model_identifier, "M");
        assert_eq!(table.rows.len(), 2);
        assert!(table.rows[0].strictly_positive);
        assert_eq!(table.rows[0].start, Some(0.5));
        assert_eq!(table.rows[1].initial.as_deref(), Some("calculated"));
        assert_eq!(table.used_units().count(), 1);
    }

    #[test]
    #[should_panic(expected = "duplicate valueReference 1")]
    fn a_duplicate_value_reference_fails_the_build() {
        Table::parse(&TABLE.replace("\"valueReference\": 2", "\"valueReference\": 1"));
    }

    #[test]
    #[should_panic(expected = "unit ms is not in 'units'")]
    fn an_undefined_unit_fails_the_build() {
        Table::parse(&TABLE.replace("\"unit\": \"s\"", "\"unit\": \"ms\""));
    }
}
