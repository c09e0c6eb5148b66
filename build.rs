//! Generates everything that follows from the one variable table
//! `modelDescription/variables.json` into `OUT_DIR`, with the workspace's
//! `fmu-build` (see there for the files): `src/variables.rs` includes the
//! constants and the table, `src/generated.rs` the text artefacts, so that
//! `fmu-pack` takes them from the library instead of running a second
//! generator.

use fmu_build::{DefaultExperiment, FieldAccess, ModelExchange, Settings, Table};

// The state layout and the structure of Eq. 4, shared with the model.
#[allow(dead_code)]
#[path = "src/model/state_layout.rs"]
mod state_layout;
#[allow(dead_code)]
#[path = "src/model/structure.rs"]
mod structure;

const TABLE: &str = "modelDescription/variables.json";

/// The inputs in the order of `structure`'s input bits.
const INPUTS: [&str; 3] = ["shaft.speed", "load.Fx", "load.Fy"];

/// The table's state names by state-vector index (the rows' `"state": k`).
fn state_names() -> Vec<String> {
    let json = std::fs::read_to_string(TABLE).unwrap_or_else(|e| panic!("read {TABLE}: {e}"));
    let table = Table::parse(&json);
    assert_eq!(
        table.state_count(),
        state_layout::STATE_COUNT,
        "{TABLE} must name every state of src/model/state_layout.rs"
    );
    (0..table.state_count())
        .map(|k| table.rows[table.state_index(k) - 1].name.clone())
        .collect()
}

/// The knowns an output or a `der(x)` depends on, by name (`model::structure`).
fn dependencies(name: &str) -> Option<Vec<String>> {
    let states = state_names();
    let d = match name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        Some(state) => {
            let k = states.iter().position(|s| s == state)?;
            structure::derivative(k)
        }
        None => structure::output(name)?,
    };
    let mut knowns: Vec<String> = d.state_indices().map(|k| states[k].clone()).collect();
    for (m, input) in INPUTS.iter().enumerate() {
        if d.inputs & (1 << m) != 0 {
            knowns.push(input.to_string());
        }
    }
    Some(knowns)
}

fn main() {
    println!("cargo:rerun-if-changed=src/model/state_layout.rs");
    println!("cargo:rerun-if-changed=src/model/structure.rs");
    fmu_build::generate(
        TABLE,
        &Settings {
            // 1 s at the 50 kHz output rate of the paper's figures.
            default_experiment: DefaultExperiment {
                start_time: "0",
                stop_time: "1",
                step_size: "2e-5",
            },
            // Speed and load are ramped over a step (fmi2SetRealInputDerivatives).
            can_interpolate_inputs: true,
            // The exact Jacobian of Eq. 4 (model::jacobian).
            model_exchange: Some(ModelExchange {
                event_indicators: structure::EVENT_INDICATOR_COUNT,
                provides_directional_derivative: true,
                dependencies,
            }),
            // The Simulation's look-ups by value reference (src/sim/settable.rs).
            fields: Some(FieldAccess {
                settable: "Settable",
                outputs: "Outputs",
            }),
        },
    );
}
