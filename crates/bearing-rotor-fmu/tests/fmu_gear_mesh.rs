//! With slip and noise off, the bearing in the emulated
//! drivetrain run (a run-up through a gear mesh, `scenarios/runup_outer.json`
//! with its slip switched off) gives bit for bit the outputs of the
//! stand-alone FMU fed the same inputs and input derivatives through its C
//! API, step by step.

mod fmu_support;

use bearing_rotor::variables::{self as var, ValueReference};
use bearing_rotor_scenario::Scenario;
use fmu_support::raw::{Library, RawFmu, OK};

/// One communication step as the scenario runner made it.
struct Step {
    /// The output time the step ends on (the runner steps by t_next − t).
    t_next: f64,
    inputs: [f64; 3],
    rates: [f64; 3],
    outputs: Vec<f64>,
}

fn output_references() -> Vec<ValueReference> {
    var::outputs().map(|v| v.value_reference).collect()
}

#[test]
fn the_drivetrain_run_equals_the_stand_alone_fmu() {
    let path = bearing_rotor_test_support::scenario_file("runup_outer");
    let mut scenario = Scenario::load(&path).unwrap();
    scenario.stop_time = 0.6; // through the start of the ramp at 0.5 s
    for (name, value) in &mut scenario.parameters {
        if name == "bearing.slip" {
            *value = 0.0;
        }
    }
    scenario
        .parameters
        .push(("noise.acceleration".to_string(), 0.0));
    assert!(scenario.gear_mesh.is_some());
    let vrs = output_references();
    let mut steps = Vec::new();
    scenario
        .run(
            |t, sim| {
                let (speed_rate, force_rate) = sim.input_rates();
                steps.push(Step {
                    t_next: t,
                    inputs: [var::SHAFT_SPEED, var::LOAD_FX, var::LOAD_FY]
                        .map(|vr| sim.get_real(vr).unwrap()),
                    rates: [speed_rate, force_rate[0], force_rate[1]],
                    outputs: vrs.iter().map(|&vr| sim.get_real(vr).unwrap()).collect(),
                });
            },
            |_| {},
        )
        .unwrap();
    // The mesh force moved the load at every step.
    assert!(steps[1..].iter().all(|s| s.rates[2] != 0.0));

    let lib = Library::load();
    let fmu = RawFmu::quiet(&lib, "gear-mesh");
    let parameter_vrs: Vec<u32> = scenario
        .parameters
        .iter()
        .filter(|(name, _)| var::by_name(name).unwrap().value_type == var::ValueType::Real)
        .map(|(name, _)| var::by_name(name).unwrap().value_reference)
        .collect();
    let parameter_values: Vec<f64> = scenario
        .parameters
        .iter()
        .filter(|(name, _)| var::by_name(name).unwrap().value_type == var::ValueType::Real)
        .map(|(_, v)| *v)
        .collect();
    assert_eq!(fmu.set_real(&parameter_vrs, &parameter_values), OK);
    fmu.initialize();
    let inputs = [var::SHAFT_SPEED, var::LOAD_FX, var::LOAD_FY];
    assert_eq!(fmu.get_real(&vrs), steps[0].outputs);
    let mut t = 0.0;
    let mut differing = 0;
    for step in &steps[1..] {
        assert_eq!(fmu.set_real(&inputs, &step.inputs), OK);
        assert_eq!(fmu.set_input_derivatives(&inputs, &[1; 3], &step.rates), OK);
        let h = step.t_next - t;
        assert_eq!(fmu.do_step(t, h), OK);
        t += h;
        let out = fmu.get_real(&vrs);
        let same = out
            .iter()
            .zip(&step.outputs)
            .all(|(a, b)| a.to_bits() == b.to_bits());
        differing += !same as usize;
    }
    println!("{} steps compared, {differing} differ", steps.len() - 1);
    assert_eq!(differing, 0);
}
