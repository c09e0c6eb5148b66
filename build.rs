//! Generates everything that follows from the one variable table
//! `modelDescription/variables.json` into `OUT_DIR`, with the workspace's
//! `fmu-build` (see there for the files): `src/variables.rs` includes the
//! constants and the table, `src/generated.rs` the text artefacts, so that
//! `fmu-pack` takes them from the library instead of running a second
//! generator.

use fmu_build::{DefaultExperiment, Settings};

fn main() {
    fmu_build::generate(
        "modelDescription/variables.json",
        &Settings {
            // 1 s at the 50 kHz output rate of the paper's figures.
            default_experiment: DefaultExperiment {
                start_time: "0",
                stop_time: "1",
                step_size: "2e-5",
            },
            // Speed and load are ramped over a step (fmi2SetRealInputDerivatives).
            can_interpolate_inputs: true,
        },
    );
    fmu_build::link_unwinder_statically();
}
