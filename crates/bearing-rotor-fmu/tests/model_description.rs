//! The generated modelDescription.xml, parsed by the `fmi` crate's schema
//! reader, agrees with the variable table and with what the FMU does; the
//! repository's docs/reference/VARIABLES.md is the generated one.

use std::str::FromStr;

use bearing_rotor::generated::{GUID, MODEL_DESCRIPTION_XML, VARIABLES_MARKDOWN};
use bearing_rotor::model::state::STATE_COUNT;
use bearing_rotor::variables::STATE_NAMES;
use bearing_rotor::variables::{self as var, Causality};
use bearing_rotor::Simulation;
use fmi::schema::fmi2::Fmi2ModelDescription;
use fmi2_export::log_category::LogCategory;

fn parsed() -> Fmi2ModelDescription {
    Fmi2ModelDescription::from_str(MODEL_DESCRIPTION_XML).unwrap()
}

#[test]
fn header_and_capabilities() {
    let md = parsed();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "BearingRotor");
    assert_eq!(md.guid, GUID);
    assert_eq!(md.variable_naming_convention.as_deref(), Some("structured"));
    assert_eq!(
        md.number_of_event_indicators,
        Some(bearing_rotor::model::EVENT_INDICATOR_COUNT as u32)
    );
    assert_eq!(
        md.generation_tool.as_deref(),
        Some(concat!(
            "bearing-rotor ",
            env!("CARGO_PKG_VERSION"),
            " (build.rs)"
        ))
    );
    let me = md
        .model_exchange
        .as_ref()
        .expect("Model Exchange is offered");
    assert_eq!(me.model_identifier, "BearingRotor");
    assert!(MODEL_DESCRIPTION_XML.contains("completedIntegratorStepNotNeeded=\"true\""));
    assert_eq!(
        MODEL_DESCRIPTION_XML
            .matches("providesDirectionalDerivative=\"true\"")
            .count(),
        1,
        "Model Exchange provides directional derivatives, Co-Simulation does not"
    );
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "BearingRotor");
    assert!(MODEL_DESCRIPTION_XML.contains("canHandleVariableCommunicationStepSize=\"true\""));
    assert!(MODEL_DESCRIPTION_XML.contains("canGetAndSetFMUstate=\"true\""));
    assert!(MODEL_DESCRIPTION_XML.contains("canSerializeFMUstate=\"true\""));
    assert!(MODEL_DESCRIPTION_XML.contains("canInterpolateInputs=\"true\""));
    assert!(MODEL_DESCRIPTION_XML.contains("maxOutputDerivativeOrder=\"0\""));
    assert!(MODEL_DESCRIPTION_XML.contains("canRunAsynchronuously=\"false\""));
    let experiment = md.default_experiment.as_ref().unwrap();
    assert_eq!(experiment.start_time, Some(0.0));
    assert_eq!(experiment.stop_time, Some(1.0));
    assert_eq!(experiment.step_size, Some(2e-5));
    // A GUID in the usual spelling, from the 128-bit content hash.
    assert_eq!(GUID.len(), 38);
    assert!(GUID.starts_with('{') && GUID.ends_with('}'));
}

#[test]
fn variables_follow_the_table_in_order() {
    let md = parsed();
    let variables = &md.model_variables.variables;
    assert_eq!(variables.len(), var::VARIABLES.len());
    for (xml, table) in variables.iter().zip(var::VARIABLES) {
        assert_eq!(xml.name, table.name);
        assert_eq!(xml.value_reference, table.value_reference);
    }
}

#[test]
fn every_unit_used_is_defined() {
    let md = parsed();
    let defined: Vec<&str> = md
        .unit_definitions
        .as_ref()
        .unwrap()
        .units
        .iter()
        .map(|u| u.name.as_str())
        .collect();
    for v in var::VARIABLES.iter().filter(|v| !v.unit.is_empty()) {
        assert!(
            defined.contains(&v.unit),
            "{}: unit {} is not defined",
            v.name,
            v.unit
        );
    }
}

#[test]
fn log_categories_are_those_of_the_fmu() {
    let md = parsed();
    let names: Vec<&str> = md
        .log_categories
        .as_ref()
        .unwrap()
        .categories
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    let ours: Vec<&str> = LogCategory::ALL.iter().map(|c| c.name()).collect();
    assert_eq!(names, ours);
}

/// The 1-based ScalarVariable index of a variable.
fn index_of(name: &str) -> u32 {
    1 + var::VARIABLES.iter().position(|v| v.name == name).unwrap() as u32
}

#[test]
fn model_structure_lists_the_outputs_without_direct_feedthrough() {
    let md = parsed();
    let output_indices: Vec<u32> = var::VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i as u32 + 1)
        .collect();
    let outputs = &md.model_structure.outputs.unknowns;
    assert_eq!(
        outputs.iter().map(|u| u.index).collect::<Vec<_>>(),
        output_indices
    );
    let inputs: Vec<u32> = ["shaft.speed", "load.Fx", "load.Fy"].map(index_of).to_vec();
    let states: Vec<u32> = (0..STATE_COUNT)
        .map(|k| index_of(var::of_state(k).name))
        .collect();
    for u in outputs {
        // Model Exchange: states only; no input has direct feedthrough, so
        // for Co-Simulation an output depends on no known.
        assert!(!u.dependencies.is_empty(), "{u:?}");
        assert!(u.dependencies.iter().all(|d| states.contains(d)), "{u:?}");
        assert!(u.dependencies.iter().all(|d| !inputs.contains(d)), "{u:?}");
    }
    let resonator = outputs
        .iter()
        .find(|u| u.index == index_of("resonator1.ay"))
        .unwrap();
    assert_eq!(
        resonator.dependencies,
        [
            index_of("resonator1.deflection"),
            index_of("resonator1.deflectionRate")
        ]
    );
    // InitialUnknowns: the calculated outputs, states and derivatives, in
    // index order, with no `dependencies` attribute ("depends on all knowns").
    let initial = &md.model_structure.initial_unknowns.unknowns;
    let expected: Vec<u32> = var::VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.causality == Causality::Output || v.state.is_some() || v.derivative_of.is_some()
        })
        .map(|(i, _)| i as u32 + 1)
        .collect();
    assert_eq!(
        initial.iter().map(|u| u.index).collect::<Vec<_>>(),
        expected
    );
    assert!(initial.iter().all(|u| u.dependencies.is_empty()));
}

/// `ModelStructure/Derivatives`: der(x) of every state in state order, each
/// a `derivative=` of its state, with the dependencies of Eq. 4.
#[test]
fn derivatives_point_at_their_states() {
    let md = parsed();
    let derivatives = &md.model_structure.derivatives.unknowns;
    assert_eq!(derivatives.len(), STATE_COUNT);
    let variables = &md.model_variables.variables;
    for (k, u) in derivatives.iter().enumerate() {
        let v = &variables[u.index as usize - 1];
        assert_eq!(v.name, format!("der({})", STATE_NAMES[k]));
        let state_index = index_of(STATE_NAMES[k]);
        assert!(
            MODEL_DESCRIPTION_XML.contains(&format!(
                "valueReference=\"{}\"",
                var::derivative_of_state(k).value_reference
            )),
            "{}",
            v.name
        );
        let element = MODEL_DESCRIPTION_XML
            .split("<ScalarVariable")
            .find(|e| e.contains(&format!("name=\"{}\"", v.name)))
            .unwrap();
        assert!(
            element.contains(&format!("derivative=\"{state_index}\"")),
            "{element}"
        );
    }
    // dx_s/dt = v_x; the rotor's acceleration depends on both pedestals,
    // the angles and the speed and load inputs.
    assert_eq!(derivatives[0].dependencies, [index_of("rotor.vx")]);
    let rotor_ax = &derivatives[8].dependencies;
    for name in [
        "pedestal2.y",
        "cage.angle",
        "shaft.angle",
        "shaft.speed",
        "load.Fx",
    ] {
        assert!(rotor_ax.contains(&index_of(name)), "{name}: {rotor_ax:?}");
    }
    assert!(!rotor_ax.contains(&index_of("load.Fy")));
    assert_eq!(derivatives[17].dependencies, [index_of("shaft.speed")]);
}

/// What `dependencies=""` claims: changing the inputs alone leaves every
/// output unchanged until the next step.
#[test]
fn outputs_do_not_depend_directly_on_inputs() {
    let mut sim = Simulation::new();
    sim.set_by_name("unbalance.mass", 0.02).unwrap();
    sim.initialize(0.0).unwrap();
    for _ in 0..200 {
        sim.do_step(2e-5).unwrap();
    }
    let read = |sim: &Simulation| -> Vec<u64> {
        var::outputs()
            .map(|v| sim.get_real(v.value_reference).unwrap().to_bits())
            .collect()
    };
    let before = read(&sim);
    assert!(
        sim.get_real(var::BEARING1_FY).unwrap() != 0.0,
        "the bearing is loaded"
    );
    sim.set_real(var::SHAFT_SPEED, 300.0).unwrap();
    sim.set_real(var::LOAD_FX, 500.0).unwrap();
    sim.set_real(var::LOAD_FY, -800.0).unwrap();
    // Recompute the outputs from the state with the new inputs.
    sim.apply_parameters().unwrap();
    assert_eq!(read(&sim), before);
}

#[test]
fn docs_variables_md_is_up_to_date() {
    let path = bearing_rotor_test_support::workspace_root().join("docs/reference/VARIABLES.md");
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == VARIABLES_MARKDOWN,
        "{} is not the generated table: run `cargo run --release -p fmu-pack -- --write-docs`",
        path.display()
    );
}
