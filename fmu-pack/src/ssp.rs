//! The run-up example as an SSP 1.0 package (System Structure and
//! Parameterization, Modelica Association): `SystemStructure.ssd` written
//! from code, and `RunUp.ssp`, a zip of it with both FMUs under
//! `resources/`.
//!
//! The system: the drive's speed feeds the bearing rotor's `shaft.speed`,
//! the gear-mesh force its `load.Fx`/`load.Fy`. One parameter set (a
//! system-level `ParameterBinding` with hierarchical names, which fmpy's
//! `simulate_ssp` can be given directly) makes the run-up from 20 to
//! 300 rad/s over 5 s with an outer-race defect on bearing 1. Every name
//! and value is checked against the FMUs' variable tables before anything
//! is written, so a renamed variable fails `fmu-pack`, not the master.

use std::fmt::Write as _;
use std::fs::File;
use std::io::Write as _;
use std::path::Path;

use bearing_rotor::variables::names as bearing;
use drivetrain::variables::names as drive;
use fmu_model_types::variables::{Causality, ValueType, Variable};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::error::PackError;
use crate::fmus::{FmuSpec, BEARING_ROTOR, DRIVETRAIN};

/// The SSD's entry name in the package (SSP 1.0 section 3).
pub const SSD_ENTRY: &str = "SystemStructure.ssd";
/// The package's file name.
pub const SSP_FILE: &str = "RunUp.ssp";
/// Where the generated SSD is kept in the repository.
pub const SSD_IN_REPOSITORY: &str = "examples/runup/SystemStructure.ssd";

/// One component of the system.
struct Component {
    name: &'static str,
    fmu: &'static FmuSpec,
    variables: &'static [Variable],
}

const DRIVE: Component = Component {
    name: "drivetrain",
    fmu: &DRIVETRAIN,
    variables: drivetrain::variables::VARIABLES,
};

const BEARING: Component = Component {
    name: "bearing",
    fmu: &BEARING_ROTOR,
    variables: bearing_rotor::variables::VARIABLES,
};

/// The connections: (from drive output, to bearing input).
const CONNECTIONS: [(&str, &str); 3] = [
    (drive::SHAFT_SPEED, bearing::SHAFT_SPEED),
    (drive::MESH_FX, bearing::LOAD_FX),
    (drive::MESH_FY, bearing::LOAD_FY),
];

/// The parameter set of the run-up, per component: the drive ramps from
/// 20 to 300 rad/s over 5 s from t = 0 through a 19-tooth gear whose mesh
/// pushes with 40 N ± 8 N; bearing 1 has an outer-race defect 0.5 mm deep
/// and 1 mm wide, 0.1 rad past the bottom of the load zone (where the
/// weight-dominant scenario has it), nothing else has a defect. The gear
/// and the defect depth differ from the FMUs' start values, so that a
/// master that ignored the parameter set would be seen to.
const PARAMETERS: [(&Component, &str, f64); 14] = [
    (&DRIVE, drive::MOTOR_START_SPEED, 20.0),
    (&DRIVE, drive::MOTOR_END_SPEED, 300.0),
    (&DRIVE, drive::MOTOR_RAMP_START, 0.0),
    (&DRIVE, drive::MOTOR_RAMP_TIME, 5.0),
    (&DRIVE, drive::GEAR_TEETH, 19.0),
    (&DRIVE, drive::GEAR_MEAN_FORCE, 40.0),
    (&DRIVE, drive::GEAR_FORCE_VARIATION, 8.0),
    (&BEARING, bearing::BEARING1_OUTER_DEPTH, 5e-4),
    (&BEARING, bearing::BEARING1_OUTER_WIDTH, 1e-3),
    (&BEARING, bearing::BEARING1_OUTER_ANGLE, 4.812388980384689),
    (&BEARING, bearing::BEARING1_INNER_DEPTH, 0.0),
    (&BEARING, bearing::BEARING2_OUTER_DEPTH, 0.0),
    (&BEARING, bearing::BEARING2_INNER_DEPTH, 0.0),
    (&BEARING, bearing::UNBALANCE_MASS, 0.01),
];

/// The run's length and the communication step the example suggests.
const STOP_TIME: f64 = 5.0;

fn variable(component: &Component, name: &str) -> Result<&'static Variable, PackError> {
    component
        .variables
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| PackError::NoVariable {
            component: component.name,
            name: name.to_string(),
            fmu: component.fmu.file_name(),
        })
}

fn kind(v: &Variable) -> &'static str {
    match v.causality {
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Parameter => "parameter",
        Causality::Local => "unspecified",
    }
}

/// `<ssc:Real unit="…"/>` and the like (SSP 1.0 `GTypeChoice`).
fn type_element(v: &Variable) -> String {
    match v.value_type {
        ValueType::Real if !v.unit.is_empty() => format!("<ssc:Real unit=\"{}\"/>", v.unit),
        ValueType::Real => "<ssc:Real/>".to_string(),
        ValueType::Integer => "<ssc:Integer/>".to_string(),
        ValueType::Boolean => "<ssc:Boolean/>".to_string(),
        ValueType::String => "<ssc:String/>".to_string(),
    }
}

/// The connectors of a component: its connected and bound variables and
/// every output, in the order of its table.
fn connectors(component: &Component) -> Vec<&'static Variable> {
    component
        .variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Output
                || v.causality == Causality::Input
                || PARAMETERS
                    .iter()
                    .any(|(c, name, _)| c.name == component.name && *name == v.name)
        })
        .collect()
}

/// The value of a parameter in the SSV spelling of its type.
fn parameter_value(
    component: &Component,
    v: &'static Variable,
    value: f64,
) -> Result<String, PackError> {
    if v.causality != Causality::Parameter {
        return Err(PackError::NotAParameter {
            component: component.name,
            name: v.name,
        });
    }
    v.check_value(value)
        .map_err(|source| PackError::ParameterValue {
            component: component.name,
            source,
        })?;
    Ok(match v.value_type {
        ValueType::Integer => format!("<ssv:Integer value=\"{}\"/>", value as i64),
        _ => format!("<ssv:Real value=\"{value:?}\"/>"),
    })
}

/// The units the connectors use, with their SI exponents (SSP 1.0
/// section 5.2, `ssc:Units`).
fn units(used: &[&str]) -> String {
    // The connectors' units: the two FMUs define them the same way.
    const EXPONENTS: [(&str, &str); 6] = [
        ("rad/s", "rad=\"1\" s=\"-1\""),
        ("rad", "rad=\"1\""),
        ("N", "kg=\"1\" m=\"1\" s=\"-2\""),
        ("m/s2", "m=\"1\" s=\"-2\""),
        ("m", "m=\"1\""),
        ("s", "s=\"1\""),
    ];
    let mut xml = String::from("  <ssd:Units>\n");
    for (name, exponents) in EXPONENTS {
        if used.contains(&name) {
            let _ = writeln!(
                xml,
                "    <ssc:Unit name=\"{name}\"><ssc:BaseUnit {exponents}/></ssc:Unit>"
            );
        }
    }
    xml.push_str("  </ssd:Units>\n");
    xml
}

/// The text of `SystemStructure.ssd`.
pub fn runup_ssd() -> Result<String, PackError> {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    xml.push_str(
        // No double hyphen may appear inside an XML comment.
        "<!-- Generated from the FMUs' variable tables by fmu-pack (fmu-pack/src/ssp.rs). -->\n",
    );
    xml.push_str(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"RunUp\" generationTool=\"fmu-pack\">\n",
    );
    xml.push_str("  <ssd:System name=\"RunUp\" description=\"Drive run-up from 20 to 300 rad/s over 5 s: the drive's speed and gear-mesh force drive the bearing rotor, which has an outer-race defect on bearing 1\">\n");
    xml.push_str("    <ssd:ParameterBindings>\n      <ssd:ParameterBinding>\n        <ssd:ParameterValues>\n");
    xml.push_str("          <ssv:ParameterSet version=\"1.0\" name=\"RunUp\">\n            <ssv:Parameters>\n");
    for (component, name, value) in PARAMETERS {
        let v = variable(component, name)?;
        let value = parameter_value(component, v, value)?;
        let _ = writeln!(
            xml,
            "              <ssv:Parameter name=\"{}.{name}\">{value}</ssv:Parameter>",
            component.name
        );
    }
    xml.push_str("            </ssv:Parameters>\n          </ssv:ParameterSet>\n");
    xml.push_str("        </ssd:ParameterValues>\n      </ssd:ParameterBinding>\n    </ssd:ParameterBindings>\n");
    xml.push_str("    <ssd:Elements>\n");
    let mut used_units = Vec::new();
    for component in [&DRIVE, &BEARING] {
        let _ = writeln!(
            xml,
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}\">",
            component.name,
            component.fmu.file_name()
        );
        xml.push_str("        <ssd:Connectors>\n");
        for v in connectors(component) {
            if !v.unit.is_empty() && !used_units.contains(&v.unit) {
                used_units.push(v.unit);
            }
            let _ = writeln!(
                xml,
                "          <ssd:Connector name=\"{}\" kind=\"{}\">{}</ssd:Connector>",
                v.name,
                kind(v),
                type_element(v)
            );
        }
        xml.push_str("        </ssd:Connectors>\n      </ssd:Component>\n");
    }
    xml.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (from, to) in CONNECTIONS {
        let (start, end) = (variable(&DRIVE, from)?, variable(&BEARING, to)?);
        if start.causality != Causality::Output || end.causality != Causality::Input {
            return Err(PackError::ConnectionDirection {
                from: format!("{}.{from}", DRIVE.name),
                to: format!("{}.{to}", BEARING.name),
            });
        }
        if start.unit != end.unit {
            return Err(PackError::ConnectionUnits {
                from: from.to_string(),
                from_unit: start.unit,
                to: to.to_string(),
                to_unit: end.unit,
            });
        }
        let _ = writeln!(
            xml,
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{from}\" endElement=\"{}\" endConnector=\"{to}\"/>",
            DRIVE.name, BEARING.name
        );
    }
    xml.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    xml.push_str(&units(&used_units));
    let _ = writeln!(
        xml,
        "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{STOP_TIME:?}\"/>"
    );
    xml.push_str("</ssd:SystemStructureDescription>\n");
    Ok(xml)
}

/// Writes `RunUp.ssp`: the SSD and the two FMUs under `resources/`.
/// Written beside and renamed into place, like the FMUs.
pub fn write_ssp(ssp: &Path, ssd: &str, fmu_dir: &Path) -> Result<(), PackError> {
    let partial = ssp.with_extension("ssp.partial");
    let file = File::create(&partial).map_err(PackError::io("create", &partial))?;
    let mut zip = ZipWriter::new(file);
    let text = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    // An FMU is a zip already: stored, not compressed again.
    let stored = text.compression_method(CompressionMethod::Stored);
    zip.start_file(SSD_ENTRY, text)
        .map_err(PackError::zip_write(SSD_ENTRY))?;
    zip.write_all(ssd.as_bytes())
        .map_err(PackError::zip_write(SSD_ENTRY))?;
    for component in [&DRIVE, &BEARING] {
        let name = component.fmu.file_name();
        let path = fmu_dir.join(&name);
        let bytes = std::fs::read(&path).map_err(PackError::io("read", &path))?;
        let entry = format!("resources/{name}");
        zip.start_file(entry.as_str(), stored)
            .map_err(PackError::zip_write(&entry))?;
        zip.write_all(&bytes)
            .map_err(PackError::zip_write(&entry))?;
    }
    zip.finish().map_err(|source| PackError::ZipFinish {
        archive: partial.clone(),
        source,
    })?;
    std::fs::rename(&partial, ssp).map_err(PackError::io("write", ssp))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ssd_connects_and_parameterizes_what_the_fmus_have() {
        let ssd = runup_ssd().unwrap();
        let document = roxmltree::Document::parse(&ssd).unwrap();
        let connections: Vec<_> = document
            .descendants()
            .filter(|n| n.has_tag_name("Connection"))
            .map(|n| {
                (
                    n.attribute("startConnector").unwrap(),
                    n.attribute("endConnector").unwrap(),
                )
            })
            .collect();
        assert_eq!(
            connections,
            [
                ("shaft.speed", "shaft.speed"),
                ("mesh.Fx", "load.Fx"),
                ("mesh.Fy", "load.Fy")
            ]
        );
        let parameter = |name: &str| {
            document
                .descendants()
                .find(|n| n.has_tag_name("Parameter") && n.attribute("name") == Some(name))
                .and_then(|n| n.first_element_child())
                .and_then(|n| n.attribute("value"))
                .unwrap_or_else(|| panic!("no parameter {name}"))
                .to_string()
        };
        assert_eq!(parameter("drivetrain.motor.startSpeed"), "20.0");
        assert_eq!(parameter("drivetrain.motor.endSpeed"), "300.0");
        assert_eq!(parameter("drivetrain.motor.rampTime"), "5.0");
        assert_eq!(parameter("drivetrain.gear.teeth"), "19");
        assert_eq!(parameter("bearing.bearing1.outer.depth"), "0.0005");
        // Every connector of a component is a variable of its FMU.
        for component in document
            .descendants()
            .filter(|n| n.has_tag_name("Component"))
        {
            let c = if component.attribute("name") == Some("bearing") {
                &BEARING
            } else {
                &DRIVE
            };
            for connector in component
                .descendants()
                .filter(|n| n.has_tag_name("Connector"))
            {
                let v = variable(c, connector.attribute("name").unwrap()).unwrap();
                assert_eq!(connector.attribute("kind"), Some(kind(v)));
            }
        }
    }

    #[test]
    fn the_committed_ssd_is_the_generated_one() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap()
            .join(SSD_IN_REPOSITORY);
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == runup_ssd().unwrap(),
            "{} is stale: run `cargo run --release -p fmu-pack`",
            path.display()
        );
    }
}
