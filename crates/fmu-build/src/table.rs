//! The variable table `modelDescription/variables.json`, read once into typed
//! rows so that every generator below works on the same checked data.

use std::collections::{BTreeMap, BTreeSet};

use serde::Deserialize;

/// One unit of the `units` map: its name and SI base-unit exponents
/// (FMI 2.0 section 2.2.2, `BaseUnit`). An empty list means the unit has no
/// integral-exponent expression (`N/m1.5`) and gets no `BaseUnit`.
pub struct Unit {
    pub name: String,
    pub exponents: Vec<(String, i64)>,
}

/// One row of the table, as written in the JSON file. A key the table
/// does not define (a misspelt `"positve"`) fails the build.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub struct Row {
    pub name: String,
    pub value_reference: u64,
    #[serde(rename = "type")]
    pub value_type: String,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub start: Option<f64>,
    pub unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    #[serde(rename = "positive", default)]
    pub strictly_positive: bool,
    #[serde(default)]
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

/// The file as written: units keyed by name (sorted, so that the XML does
/// not depend on the file's order), exponents keyed by base unit.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
struct TableFile {
    model_name: String,
    model_identifier: String,
    description: String,
    author: String,
    units: BTreeMap<String, BTreeMap<String, i64>>,
    variables: Vec<Row>,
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

impl Table {
    /// Parses the JSON text; panics (failing the build) with the offending
    /// field on anything malformed, unknown or duplicated.
    pub fn parse(json: &str) -> Table {
        let file: TableFile = serde_json::from_str(json)
            .unwrap_or_else(|e| panic!("modelDescription/variables.json: {e}"));
        let units: Vec<Unit> = file
            .units
            .into_iter()
            .map(|(name, exponents)| Unit {
                name,
                exponents: exponents.into_iter().collect(),
            })
            .collect();
        let mut seen_vr = BTreeSet::new();
        let mut seen_name = BTreeSet::new();
        for row in &file.variables {
            assert!(
                seen_vr.insert(row.value_reference),
                "duplicate valueReference {}",
                row.value_reference
            );
            assert!(
                seen_name.insert(row.name.as_str()),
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
        }
        check_states(&file.variables);
        Table {
            model_name: file.model_name,
            model_identifier: file.model_identifier,
            description: file.description,
            author: file.author,
            units,
            rows: file.variables,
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
    #[should_panic(expected = "unknown field `positve`")]
    fn a_misspelt_key_fails_the_build() {
        Table::parse(&TABLE.replace("\"positive\"", "\"positve\""));
    }

    #[test]
    #[should_panic(expected = "unknown field `modelVersion`")]
    fn an_unknown_table_key_fails_the_build() {
        Table::parse(&TABLE.replace("\"author\"", "\"modelVersion\": \"1\", \"author\""));
    }

    #[test]
    #[should_panic(expected = "unit ms is not in 'units'")]
    fn an_undefined_unit_fails_the_build() {
        Table::parse(&TABLE.replace("\"unit\": \"s\"", "\"unit\": \"ms\""));
    }
}
