//! Generates the Drivetrain FMU's constants, modelDescription.xml (and its
//! GUID) and documentation from `modelDescription/variables.json`, with the
//! workspace's `fmu-build`, exactly as BearingRotor's build script does.

use fmu_build::{DefaultExperiment, Settings};

fn main() {
    fmu_build::generate(
        "modelDescription/variables.json",
        &Settings {
            // The run-up: 5 s at a 1 kHz communication rate.
            default_experiment: DefaultExperiment {
                start_time: "0",
                stop_time: "5",
                step_size: "1e-3",
            },
            // No inputs, so nothing to interpolate.
            can_interpolate_inputs: false,
            // Co-Simulation only: a closed form of time has nothing to integrate.
            model_exchange: None,
            // Few variables, most of them computed: looked up by hand.
            fields: None,
        },
    );
}
