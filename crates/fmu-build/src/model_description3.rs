//! The FMI 3.0 `modelDescription.xml` (FMI 3.0 section 2.4), from the same
//! variable table as the 2.0 one. What differs from 2.0:
//!
//! * a variable is an element of its type (`Float64` for the table's
//!   `Real`, `Int32` for its `Integer`) with every attribute on it, and a
//!   state derivative names its state by value reference;
//! * 3.0 requires one independent variable: `time`, value reference
//!   [`FMI3_TIME_VALUE_REFERENCE`], which no table row may use;
//! * event indicators are variables: one Float64 array `eventIndicators`
//!   of `numberOfEventIndicators` elements after the table's highest value
//!   reference, named by `<EventIndicator>`;
//! * `ModelStructure` lists `Output`, `ContinuousStateDerivative`,
//!   `InitialUnknown` and `EventIndicator` elements with value references;
//! * units carry display units (degrees, revolutions per minute).
//!
//! The capabilities are those of the 2.0 FMU, in 3.0's attributes; 3.0 has
//! no `canInterpolateInputs`, so the 3.0 FMU holds its inputs over a step.

use std::fmt::Write as _;

use fmu_model_types::variables::{
    fmi3_event_indicators_value_reference, FMI3_TIME_VALUE_REFERENCE,
};

use crate::table::{Row, Table};
use crate::xml_parts::{base_unit_exponents, log_categories_and_experiment, xml_escape};
use crate::Settings;

/// The display units offered for a unit of the table: name and factor
/// (display value = factor · value).
fn display_units(unit: &str) -> &'static [(&'static str, f64)] {
    const DEGREES_PER_RADIAN: f64 = 180.0 / std::f64::consts::PI;
    const RPM_PER_RADIAN_PER_SECOND: f64 = 30.0 / std::f64::consts::PI;
    match unit {
        "rad" => &[("deg", DEGREES_PER_RADIAN)],
        "rad/s" => &[("rpm", RPM_PER_RADIAN_PER_SECOND)],
        "m" => &[("mm", 1e3), ("um", 1e6)],
        _ => &[],
    }
}

/// The element name of a table type in FMI 3.0.
fn element(row: &Row) -> &'static str {
    match row.value_type.as_str() {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        "String" => "String",
        other => panic!("{}: no FMI 3.0 type for {other}", row.name),
    }
}

/// The value reference of `eventIndicators`.
fn event_indicators_vr(table: &Table) -> u32 {
    fmi3_event_indicators_value_reference(table.rows.iter().map(|r| r.value_reference as u32))
}

fn variable(table: &Table, row: &Row) -> String {
    let integer = row.value_type == "Integer";
    let number = |x: f64| {
        if integer {
            format!("{}", x as i64)
        } else {
            format!("{x:?}")
        }
    };
    let mut a = format!(
        "name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        xml_escape(&row.name),
        row.value_reference,
        xml_escape(&row.description),
        row.causality,
        row.variability,
    );
    if let Some(initial) = &row.initial {
        let _ = write!(a, " initial=\"{initial}\"");
    }
    if let Some(unit) = &row.unit {
        let _ = write!(a, " unit=\"{}\"", xml_escape(unit));
    }
    // As in 2.0, a strictly positive quantity can only say min="0"; the FMU
    // refuses 0 itself.
    let min = row.min.or(row.strictly_positive.then_some(0.0));
    if let Some(min) = min {
        let _ = write!(a, " min=\"{}\"", number(min));
    }
    if let Some(max) = row.max {
        let _ = write!(a, " max=\"{}\"", number(max));
    }
    if let Some(start) = row.start {
        let _ = write!(a, " start=\"{}\"", number(start));
    }
    if let Some(k) = table.derivative_state(row) {
        let state = &table.rows[table.state_index(k) - 1];
        let _ = write!(a, " derivative=\"{}\"", state.value_reference);
    }
    format!("    <{} {a}/>\n", element(row))
}

fn unit_definitions(table: &Table) -> String {
    let mut xml = String::from("  <UnitDefinitions>\n");
    for unit in table.used_units() {
        let _ = writeln!(xml, "    <Unit name=\"{}\">", xml_escape(&unit.name));
        if !unit.exponents.is_empty() {
            let exponents = base_unit_exponents(unit);
            let _ = writeln!(xml, "      <BaseUnit{exponents}/>");
        }
        for (name, factor) in display_units(&unit.name) {
            let _ = writeln!(
                xml,
                "      <DisplayUnit name=\"{name}\" factor=\"{factor:?}\"/>"
            );
        }
        xml.push_str("    </Unit>\n");
    }
    xml.push_str("  </UnitDefinitions>\n");
    xml
}

/// The value references of the knowns `knowns` (by name), ascending.
fn dependency_list(table: &Table, knowns: &[String]) -> String {
    let mut vrs: Vec<u64> = knowns
        .iter()
        .map(|name| table.rows[table.index_of(name) - 1].value_reference)
        .collect();
    vrs.sort_unstable();
    vrs.iter().map(u64::to_string).collect::<Vec<_>>().join(" ")
}

/// `ModelStructure` (FMI 3.0 section 2.4.8): the same dependencies as the
/// 2.0 XML, by value reference.
fn model_structure(table: &Table, settings: &Settings) -> String {
    let me = settings.model_exchange;
    let knowns_of = |name: &str| -> String {
        match me {
            Some(me) => {
                let knowns = (me.dependencies)(name)
                    .unwrap_or_else(|| panic!("the model names no dependencies for {name}"));
                dependency_list(table, &knowns)
            }
            None => String::new(),
        }
    };
    let mut xml = String::from("  <ModelStructure>\n");
    for row in table.rows.iter().filter(|r| r.causality == "output") {
        let _ = writeln!(
            xml,
            "    <Output valueReference=\"{}\" dependencies=\"{}\"/>",
            row.value_reference,
            knowns_of(&row.name)
        );
    }
    if me.is_some() {
        for k in 0..table.state_count() {
            let row = table
                .rows
                .iter()
                .find(|r| table.derivative_state(r) == Some(k))
                .expect("the table checks that every state has a derivative");
            let _ = writeln!(
                xml,
                "    <ContinuousStateDerivative valueReference=\"{}\" dependencies=\"{}\"/>",
                row.value_reference,
                knowns_of(&row.name)
            );
        }
    }
    let initial_unknowns = table.rows.iter().filter(|r| {
        (r.causality == "output" || r.state.is_some() || r.derivative_of.is_some())
            && matches!(
                r.initial.as_deref(),
                None | Some("calculated") | Some("approx")
            )
    });
    for row in initial_unknowns {
        let _ = writeln!(
            xml,
            "    <InitialUnknown valueReference=\"{}\"/>",
            row.value_reference
        );
    }
    if me.is_some_and(|me| me.event_indicators > 0) {
        let _ = writeln!(
            xml,
            "    <EventIndicator valueReference=\"{}\"/>",
            event_indicators_vr(table)
        );
    }
    xml.push_str("  </ModelStructure>\n");
    xml
}

/// The XML with the given `instantiationToken`.
fn render(
    table: &Table,
    crate_version: &str,
    tool: &str,
    settings: &Settings,
    token: &str,
) -> String {
    assert!(
        table
            .rows
            .iter()
            .all(|r| r.value_reference != u64::from(FMI3_TIME_VALUE_REFERENCE)),
        "value reference {FMI3_TIME_VALUE_REFERENCE} is the FMI 3.0 time variable's; no row of variables.json may use it"
    );
    let identifier = xml_escape(&table.model_identifier);
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        xml,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{token}\" description=\"{}\" author=\"{}\" version=\"{crate_version}\" generationTool=\"{tool} (build.rs)\" variableNamingConvention=\"structured\">",
        xml_escape(&table.model_name),
        xml_escape(&table.description),
        xml_escape(&table.author),
    );
    if let Some(me) = settings.model_exchange {
        let _ = writeln!(
            xml,
            "  <ModelExchange modelIdentifier=\"{identifier}\" needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"{}\" providesAdjointDerivatives=\"false\" providesPerElementDependencies=\"false\" needsCompletedIntegratorStep=\"false\" providesEvaluateDiscreteStates=\"false\"/>",
            me.provides_directional_derivative,
        );
    }
    let _ = writeln!(
        xml,
        "  <CoSimulation modelIdentifier=\"{identifier}\" needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" providesPerElementDependencies=\"false\" canHandleVariableCommunicationStepSize=\"true\" maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" hasEventMode=\"false\" providesEvaluateDiscreteStates=\"false\"/>"
    );
    xml.push_str(&unit_definitions(table));
    xml.push_str(&log_categories_and_experiment(settings));
    xml.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        xml,
        "    <Float64 name=\"time\" valueReference=\"{FMI3_TIME_VALUE_REFERENCE}\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\"/>"
    );
    for row in &table.rows {
        xml.push_str(&variable(table, row));
    }
    if let Some(me) = settings.model_exchange.filter(|me| me.event_indicators > 0) {
        let _ = writeln!(
            xml,
            "    <Float64 name=\"eventIndicators\" valueReference=\"{}\" description=\"The event indicators of Model Exchange, one element each\" causality=\"local\" variability=\"continuous\">\n      <Dimension start=\"{}\"/>\n    </Float64>",
            event_indicators_vr(table),
            me.event_indicators
        );
    }
    xml.push_str("  </ModelVariables>\n");
    xml.push_str(&model_structure(table, settings));
    xml.push_str("</fmiModelDescription>\n");
    xml
}

/// The 3.0 XML and its instantiation token: the hash of the XML rendered
/// with an empty token, as for the 2.0 GUID.
pub fn model_description(
    table: &Table,
    crate_version: &str,
    tool: &str,
    settings: &Settings,
) -> (String, String) {
    crate::guid::self_identified(|token| render(table, crate_version, tool, settings, token))
}
