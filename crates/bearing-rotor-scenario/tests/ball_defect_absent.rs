//! Without a ball defect and without cage lag the model is the one before
//! either existed: short runs of the shipped scenarios (both integrators,
//! random slip, a run-up, 1000 rad/s) give every output and state bit for
//! bit as recorded from the code before the ball defect was added. The
//! digest is FNV-1a over the outputs' and states' f64 bits.

use bearing_rotor_test_support as common;

use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use bearing_rotor_scenario::Scenario;

/// Loads `scenarios/NAME.json`.
fn scenario(name: &str) -> Scenario {
    Scenario::load(&common::scenario_file(name)).unwrap()
}

/// FNV-1a, 64 bit, over the bits of `values`.
fn digest(values: impl Iterator<Item = f64>) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    for v in values {
        for byte in v.to_bits().to_le_bytes() {
            hash ^= byte as u64;
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
    }
    hash
}

/// Every output and state after each of `count` steps of `h`.
fn run_digest(mut sim: Simulation, h: f64, count: usize) -> u64 {
    let mut values = Vec::new();
    for _ in 0..count {
        sim.do_step(h).unwrap();
        values.extend(var::outputs().map(|v| sim.get_real(v.value_reference).unwrap()));
        values.extend(sim.state().iter().copied());
    }
    digest(values.into_iter())
}

fn case(name: &str, method: i32, h: f64, count: usize) -> u64 {
    let mut sim = scenario(name).instantiate().unwrap();
    sim.set_integer(var::SOLVER_METHOD, method).unwrap();
    run_digest(sim, h, count)
}

#[test]
fn outputs_without_a_ball_defect_are_the_recorded_ones() {
    let digests = [
        case("weight_outer", 0, 2e-5, 2000),
        case("weight_outer", 1, 2e-4, 200),
        case("unbalance_inner", 2, 2e-5, 2000),
        case("runup_outer", 2, 2e-5, 1000),
        case("spindle_outer", 0, 1e-5, 1000),
        case("healthy", 2, 2e-5, 1000),
    ];
    // Recorded from the code before the ball defect, cage lag and contact
    // angle were added.
    let recorded: [u64; 6] = [
        0xd5ff46c7e421fe39,
        0x520f0415ff71a13e,
        0x3c439e2bc51b6990,
        0xac154f4093dfe930,
        0x7d28f2ab5d763394,
        0xcf35c539404a480f,
    ];
    for (d, r) in digests.iter().zip(recorded) {
        assert_eq!(format!("{d:#018x}"), format!("{r:#018x}"));
    }
}
