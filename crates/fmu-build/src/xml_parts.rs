//! The pieces of `modelDescription.xml` that FMI 2.0 and FMI 3.0 spell
//! alike: attribute escaping, a unit's base-unit exponents, the log
//! categories and the default experiment.

use std::fmt::Write as _;

use fmu_model_types::log_category::LogCategory;

use crate::table::Unit;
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

/// The attributes of a unit's `<BaseUnit>` element (` kg="1" m="1"`);
/// empty for a unit without integral SI exponents.
pub fn base_unit_exponents(unit: &Unit) -> String {
    unit.exponents
        .iter()
        .map(|(base, e)| format!(" {base}=\"{e}\""))
        .collect()
}

/// `<LogCategories>` (every category of [`LogCategory`]) and
/// `<DefaultExperiment>`, which both versions place between the unit
/// definitions and the model variables.
pub fn log_categories_and_experiment(settings: &Settings) -> String {
    let mut xml = String::from("  <LogCategories>\n");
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
    xml
}
