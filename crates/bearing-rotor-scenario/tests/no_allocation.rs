//! `Simulation::do_step` allocates nothing on the heap: a counting global
//! allocator (`allocation-counter`, which counts the calling thread's
//! allocations only, so the test harness's own threads do not count) watches a run of the weight-dominant and spindle cases, with
//! either integrator (`solver.method` 0 and 1).

use bearing_rotor::variables as var;
use bearing_rotor_scenario::Scenario;
use bearing_rotor_test_support::scenario_file;

#[test]
fn do_step_does_not_allocate() {
    for (name, method, slip) in ["weight_outer", "spindle_outer", "unbalance_inner"]
        .into_iter()
        .flat_map(|name| [(name, 0, 0.0), (name, 1, 0.0), (name, 0, 0.02)])
    {
        let mut sim = Scenario::load(&scenario_file(name))
            .unwrap()
            .instantiate()
            .unwrap();
        sim.set_integer(var::SOLVER_METHOD, method).unwrap();
        // Cage slip and measurement noise on: still nothing allocated.
        sim.set_by_name(var::names::BEARING_SLIP, slip).unwrap();
        sim.set_by_name(var::names::NOISE_ACCELERATION, 10.0 * slip)
            .unwrap();
        // Building the model and the integrator may allocate; stepping may not.
        sim.apply_parameters().unwrap();
        let counted = allocation_counter::measure(|| {
            for k in 0..5000 {
                sim.set_real(var::SHAFT_SPEED, 20.0 + k as f64 * 0.01)
                    .unwrap();
                sim.do_step(2e-5).unwrap();
                std::hint::black_box(sim.get_real(var::RESONATOR1_AY).unwrap());
            }
        });
        assert_eq!(
            counted.count_total, 0,
            "{name}, method {method}, slip {slip}: {} allocations in 5000 steps",
            counted.count_total
        );
        assert!(sim.solver_stats().accepted_steps >= 5000);
    }
}
