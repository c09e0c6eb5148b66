//! `modelDescription.xml` (FMI 2.0 section 2.2), generated from the variable
//! table so that the XML, the Rust constants and the documentation can never
//! disagree.

use std::fmt::Write as _;

use crate::table::{Row, Table};
use crate::xml_parts::{base_unit_exponents, log_categories_and_experiment, xml_escape};
use crate::Settings;

/// A number in the xs:double spelling (Rust's shortest round-trip form).
fn xml_number(x: f64) -> String {
    format!("{x:?}")
}

/// The attributes of the `<Real>` or `<Integer>` element of a row.
fn type_attributes(table: &Table, row: &Row) -> String {
    let mut attributes = String::new();
    let integer = row.value_type == "Integer";
    if let Some(unit) = &row.unit {
        let _ = write!(attributes, " unit=\"{}\"", xml_escape(unit));
    }
    let number = |x: f64| {
        if integer {
            format!("{}", x as i64)
        } else {
            xml_number(x)
        }
    };
    // A strictly positive quantity can only be stated as min="0" in FMI 2.0;
    // the FMU refuses 0 itself in fmi2SetReal.
    let min = row.min.or(if row.strictly_positive {
        Some(0.0)
    } else {
        None
    });
    if let Some(min) = min {
        let _ = write!(attributes, " min=\"{}\"", number(min));
    }
    if let Some(max) = row.max {
        let _ = write!(attributes, " max=\"{}\"", number(max));
    }
    if let Some(start) = row.start {
        let _ = write!(attributes, " start=\"{}\"", number(start));
    }
    if let Some(k) = table.derivative_state(row) {
        let _ = write!(attributes, " derivative=\"{}\"", table.state_index(k));
    }
    attributes
}

fn scalar_variable(table: &Table, index: usize, row: &Row) -> String {
    let initial = match &row.initial {
        Some(initial) => format!(" initial=\"{initial}\""),
        None => String::new(),
    };
    format!(
        "    <!-- index {index} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"{initial}>\n      <{}{}/>\n    </ScalarVariable>\n",
        xml_escape(&row.name),
        row.value_reference,
        xml_escape(&row.description),
        row.causality,
        row.variability,
        row.value_type,
        type_attributes(table, row),
    )
}

fn unit_definitions(table: &Table) -> String {
    let mut xml = String::from("  <UnitDefinitions>\n");
    for unit in table.used_units() {
        if unit.exponents.is_empty() {
            // No integral SI exponents exist (N/m^1.5): a unit without BaseUnit.
            let _ = writeln!(xml, "    <Unit name=\"{}\"/>", xml_escape(&unit.name));
        } else {
            let exponents = base_unit_exponents(unit);
            let _ = writeln!(
                xml,
                "    <Unit name=\"{}\">\n      <BaseUnit{exponents}/>\n    </Unit>",
                xml_escape(&unit.name)
            );
        }
    }
    xml.push_str("  </UnitDefinitions>\n");
    xml
}

/// The `dependencies` attribute value for the knowns named `knowns`: their
/// ScalarVariable indices, ascending.
fn dependency_list(table: &Table, knowns: &[String]) -> String {
    let mut indices: Vec<usize> = knowns.iter().map(|name| table.index_of(name)).collect();
    indices.sort_unstable();
    indices
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// `ModelStructure` (FMI 2.0 section 2.2.8). Indices are 1-based positions
/// in `ModelVariables`.
///
/// Co-Simulation only: `Outputs` with `dependencies=""` (the knowns of an
/// output are the inputs, and no input has direct feedthrough) and
/// `InitialUnknowns` with the calculated outputs.
///
/// With Model Exchange ([`crate::ModelExchange`]): the knowns are the inputs
/// and the continuous states, and the model names them.
/// * `Outputs`: each output with the knowns it depends on;
/// * `Derivatives`: every derivative variable, in state order, with its knowns;
/// * `InitialUnknowns`: the outputs, states and derivatives that are
///   `initial="calculated"` (or approx), in index order.
///
/// `InitialUnknowns` carry no `dependencies` attribute, meaning "depends on
/// all knowns": at initialization they depend on the parameters.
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
    let mut xml = String::from("  <ModelStructure>\n    <Outputs>\n");
    for (i, row) in table.rows.iter().enumerate() {
        if row.causality == "output" {
            let _ = writeln!(
                xml,
                "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
                i + 1,
                knowns_of(&row.name)
            );
        }
    }
    xml.push_str("    </Outputs>\n");
    if me.is_some() {
        xml.push_str("    <Derivatives>\n");
        for k in 0..table.state_count() {
            let (i, row) = table
                .rows
                .iter()
                .enumerate()
                .find(|(_, r)| table.derivative_state(r) == Some(k))
                .expect("the table checks that every state has a derivative");
            let _ = writeln!(
                xml,
                "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
                i + 1,
                knowns_of(&row.name)
            );
        }
        xml.push_str("    </Derivatives>\n");
    }
    xml.push_str("    <InitialUnknowns>\n");
    let initial_unknowns = table.rows.iter().enumerate().filter(|(_, r)| {
        (r.causality == "output" || r.state.is_some() || r.derivative_of.is_some())
            && matches!(
                r.initial.as_deref(),
                None | Some("calculated") | Some("approx")
            )
    });
    for (i, _) in initial_unknowns {
        let _ = writeln!(xml, "      <Unknown index=\"{}\"/>", i + 1);
    }
    xml.push_str("    </InitialUnknowns>\n  </ModelStructure>\n");
    xml
}

/// The XML with the given `guid` attribute value.
fn render(
    table: &Table,
    crate_version: &str,
    tool: &str,
    settings: &Settings,
    guid: &str,
) -> String {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        xml,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{guid}\" description=\"{}\" author=\"{}\" version=\"{crate_version}\" generationTool=\"{tool} (build.rs)\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"{}\">",        xml_escape(&table.model_name),
        xml_escape(&table.description),
        xml_escape(&table.author),
        settings.model_exchange.map_or(0, |me| me.event_indicators),
    );
    // Model Exchange capabilities (FMI 2.0 section 3.3.1): no discrete
    // states, so fmi2CompletedIntegratorStep never asks for an event.
    if let Some(me) = settings.model_exchange {
        let _ = writeln!(
            xml,
            "  <ModelExchange modelIdentifier=\"{}\" needsExecutionTool=\"false\" completedIntegratorStepNotNeeded=\"true\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"{}\"/>",
            xml_escape(&table.model_identifier),
            me.provides_directional_derivative,
        );
    }
    // Co-Simulation capabilities (FMI 2.0 section 4.3.1). Memory comes from Rust's
    // allocator, so the master's allocateMemory is never called.
    let _ = writeln!(
        xml,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"{}\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
        xml_escape(&table.model_identifier),
        settings.can_interpolate_inputs,
    );
    xml.push_str(&unit_definitions(table));
    xml.push_str(&log_categories_and_experiment(settings));
    xml.push_str("  <ModelVariables>\n");
    for (i, row) in table.rows.iter().enumerate() {
        xml.push_str(&scalar_variable(table, i + 1, row));
    }
    xml.push_str("  </ModelVariables>\n");
    xml.push_str(&model_structure(table, settings));
    xml.push_str("</fmiModelDescription>\n");
    xml
}

/// The XML and its GUID: the hash of the XML rendered with an empty guid.
/// `tool` is the generating crate and its version.
pub fn model_description(
    table: &Table,
    crate_version: &str,
    tool: &str,
    settings: &Settings,
) -> (String, String) {
    crate::guid::self_identified(|guid| render(table, crate_version, tool, settings, guid))
}
