//! `modelDescription.xml` (FMI 2.0 section 2.2), generated from the variable
//! table so that the XML, the Rust constants and the documentation can never
//! disagree.

use std::fmt::Write as _;

use fmi2_export::log_category::LogCategory;

use crate::table::{Row, Table};
use crate::Settings;

/// Escapes text for an XML attribute value.
pub fn xml_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A number in the xs:double spelling (Rust's shortest round-trip form).
fn xml_number(x: f64) -> String {
    format!("{x:?}")
}

/// The attributes of the `<Real>` or `<Integer>` element of a row.
fn type_attributes(row: &Row) -> String {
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
    attributes
}

fn scalar_variable(index: usize, row: &Row) -> String {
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
        type_attributes(row),
    )
}

fn unit_definitions(table: &Table) -> String {
    let mut xml = String::from("  <UnitDefinitions>\n");
    for unit in table.used_units() {
        if unit.exponents.is_empty() {
            // No integral SI exponents exist (N/m^1.5): a unit without BaseUnit.
            let _ = writeln!(xml, "    <Unit name=\"{}\"/>", xml_escape(&unit.name));
        } else {
            let exponents: String = unit
                .exponents
                .iter()
                .map(|(base, e)| format!(" {base}=\"{e}\""))
                .collect();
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

/// `ModelStructure` (FMI 2.0 section 2.2.8). Indices are 1-based positions
/// in `ModelVariables`.
///
/// * `Outputs`: `dependencies=""`. A co-simulation FMU exposes no states, so
///   the knowns an output could depend on directly are the inputs; every
///   output is a function of the internal state alone (accelerations from the
///   contact forces, positions and angles), so no input has direct
///   feedthrough. The test `outputs_do_not_depend_directly_on_inputs` checks it.
/// * `InitialUnknowns`: every output (they are `initial="calculated"`), with
///   no `dependencies` attribute, meaning "depends on all knowns": at
///   initialization they depend on the parameters through the model build.
fn model_structure(table: &Table) -> String {
    let output_indices: Vec<usize> = table
        .rows
        .iter()
        .enumerate()
        .filter(|(_, r)| r.causality == "output")
        .map(|(i, _)| i + 1)
        .collect();
    let mut xml = String::from("  <ModelStructure>\n    <Outputs>\n");
    for i in &output_indices {
        let _ = writeln!(xml, "      <Unknown index=\"{i}\" dependencies=\"\"/>");
    }
    xml.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    let initial_unknowns = table.rows.iter().enumerate().filter(|(_, r)| {
        r.causality == "output"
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
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{guid}\" description=\"{}\" author=\"{}\" version=\"{crate_version}\" generationTool=\"{tool} (build.rs)\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        xml_escape(&table.model_name),
        xml_escape(&table.description),
        xml_escape(&table.author),
    );
    // Capabilities (FMI 2.0 section 4.3.1). Memory comes from Rust's
    // allocator, so the master's allocateMemory is never called.
    let _ = writeln!(
        xml,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"{}\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
        xml_escape(&table.model_identifier),
        settings.can_interpolate_inputs,
    );
    xml.push_str(&unit_definitions(table));
    xml.push_str("  <LogCategories>\n");
    for category in LogCategory::ALL {
        let _ = writeln!(
            xml,
            "    <Category name=\"{}\" description=\"{}\"/>",
            category.name(),
            xml_escape(category.description())
        );
    }
    xml.push_str("  </LogCategories>\n");
    let experiment = settings.default_experiment;
    let _ = writeln!(
        xml,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        experiment.start_time, experiment.stop_time, experiment.step_size
    );
    xml.push_str("  <ModelVariables>\n");
    for (i, row) in table.rows.iter().enumerate() {
        xml.push_str(&scalar_variable(i + 1, row));
    }
    xml.push_str("  </ModelVariables>\n");
    xml.push_str(&model_structure(table));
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
    let guid = crate::guid::guid_of(&render(table, crate_version, tool, settings, ""));
    (render(table, crate_version, tool, settings, &guid), guid)
}
