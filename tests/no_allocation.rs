//! `Simulation::do_step` allocates nothing on the heap: a counting global
//! allocator watches a run of the weight-dominant and spindle cases, with
//! either integrator (`solver.method` 0 and 1).

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct CountingAllocator;

thread_local! {
    // Per thread, so that the test harness's own threads do not count.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|count| count.set(count.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn do_step_does_not_allocate() {
    for (name, method, slip) in ["weight_outer", "spindle_outer", "unbalance_inner"]
        .into_iter()
        .flat_map(|name| [(name, 0, 0.0), (name, 1, 0.0), (name, 0, 0.02)])
    {
        let mut sim = common::scenario(name).instantiate().unwrap();
        sim.set_integer(bearing_rotor::variables::SOLVER_METHOD, method)
            .unwrap();
        // Cage slip and measurement noise on: still nothing allocated.
        sim.set_by_name("bearing.slip", slip).unwrap();
        sim.set_by_name("noise.acceleration", 10.0 * slip).unwrap();
        // Building the model and the integrator may allocate; stepping may not.
        sim.apply_parameters().unwrap();
        let before = allocations();
        for k in 0..5000 {
            sim.set_real(
                bearing_rotor::variables::SHAFT_SPEED,
                20.0 + k as f64 * 0.01,
            )
            .unwrap();
            sim.do_step(2e-5).unwrap();
            std::hint::black_box(
                sim.get_real(bearing_rotor::variables::RESONATOR1_AY)
                    .unwrap(),
            );
        }
        let after = allocations();
        assert_eq!(
            after - before,
            0,
            "{name}, method {method}, slip {slip}: {} allocations in 5000 steps",
            after - before
        );
        assert!(sim.solver_stats().accepted_steps >= 5000);
    }
}
