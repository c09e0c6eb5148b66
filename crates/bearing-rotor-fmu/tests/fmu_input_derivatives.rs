//! `fmi2SetRealInputDerivatives` through the packed FMU (FMI 2.0 section
//! 4.2.1, `canInterpolateInputs="true"`): the speed and the load ramp
//! linearly over each step from their values at the step's start; the
//! speed derivative enters the unbalance force (α term).
// These tests call the loaded library's C functions directly.
#![allow(unsafe_code)]

mod fmu_support;

use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use fmu_support::logged;
use fmu_support::raw::{self, RawFmu};

const H: f64 = 1e-4;
const STEPS: usize = 200;

/// A master that interpolates: at each communication point it sets the
/// input's value on the ramp and the ramp's slope (as fmpy does).
fn ramp_through_the_fmu(
    fmu: &RawFmu,
    vr: u32,
    start: f64,
    rate: f64,
    outputs: &[u32],
) -> Vec<Vec<f64>> {
    let mut rows = Vec::new();
    for k in 0..STEPS {
        let t = k as f64 * H;
        assert_eq!(fmu.set_real(&[vr], &[start + rate * t]), raw::OK);
        assert_eq!(fmu.set_input_derivatives(&[vr], &[1], &[rate]), raw::OK);
        assert_eq!(fmu.do_step(t, H), raw::OK);
        rows.push(fmu.get_real(outputs));
    }
    rows
}

/// The same ramp on the native simulation.
fn ramp_natively(
    vr: u32,
    start: f64,
    rate: f64,
    outputs: &[u32],
    setup: impl Fn(&mut Simulation),
) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new();
    setup(&mut sim);
    sim.initialize(0.0).unwrap();
    let mut rows = Vec::new();
    for k in 0..STEPS {
        let t = k as f64 * H;
        sim.set_real(vr, start + rate * t).unwrap();
        match vr {
            var::SHAFT_SPEED => sim.set_speed_rate(rate).unwrap(),
            var::LOAD_FX => sim.set_force_rate([rate, 0.0]).unwrap(),
            var::LOAD_FY => sim.set_force_rate([0.0, rate]).unwrap(),
            _ => unreachable!(),
        }
        sim.do_step(H).unwrap();
        rows.push(outputs.iter().map(|&o| sim.get_real(o).unwrap()).collect());
    }
    rows
}

fn bits(rows: &[Vec<f64>]) -> Vec<u64> {
    rows.iter().flatten().map(|x| x.to_bits()).collect()
}

#[test]
fn a_speed_ramp_integrates_the_angle_exactly_and_matches_the_native_run() {
    let lib = raw::Library::load();
    let fmu = RawFmu::new(&lib, "speed-ramp");
    let unbalance = [var::UNBALANCE_MASS];
    assert_eq!(fmu.set_real(&unbalance, &[0.05]), raw::OK);
    fmu.initialize();
    let (start, rate) = (20.0, 3000.0);
    let outputs = [
        var::SHAFT_ANGLE,
        var::ROTOR_X,
        var::ROTOR_Y,
        var::RESONATOR1_AY,
    ];
    let through_fmu = ramp_through_the_fmu(&fmu, var::SHAFT_SPEED, start, rate, &outputs);
    let native = ramp_natively(var::SHAFT_SPEED, start, rate, &outputs, |sim| {
        sim.set_real(var::UNBALANCE_MASS, 0.05).unwrap()
    });
    assert_eq!(bits(&through_fmu), bits(&native));

    // φ(T) = ω0 T + α T²/2; the quadratic is within the integrator's reach
    // to rounding, while holding the speed over each step lags by α h T / 2.
    let t_end = STEPS as f64 * H;
    let exact = start * t_end + 0.5 * rate * t_end * t_end;
    let angle = through_fmu.last().unwrap()[0];
    assert!((angle - exact).abs() < 1e-12 * exact, "{angle} vs {exact}");
    let held_lag = 0.5 * rate * H * t_end;
    assert!(held_lag > 1e6 * (angle - exact).abs());
}

#[test]
fn a_load_ramp_matches_the_native_run_and_differs_from_a_held_load() {
    let lib = raw::Library::load();
    let outputs: Vec<u32> = var::outputs().map(|v| v.value_reference).collect();
    let ramped = RawFmu::new(&lib, "load-ramp");
    ramped.initialize();
    let through_fmu = ramp_through_the_fmu(&ramped, var::LOAD_FY, 0.0, -2e4, &outputs);
    let native = ramp_natively(var::LOAD_FY, 0.0, -2e4, &outputs, |_| {});
    assert_eq!(bits(&through_fmu), bits(&native));

    // The same values at the communication points, held over each step:
    // the rotor sinks less, by the mean lag of the force (α h / 2).
    let held = RawFmu::new(&lib, "load-held");
    held.initialize();
    let rotor_y = [var::ROTOR_Y];
    let mut last_held = 0.0;
    for k in 0..STEPS {
        let t = k as f64 * H;
        assert_eq!(held.set_real(&[var::LOAD_FY], &[-2e4 * t]), raw::OK);
        assert_eq!(held.do_step(t, H), raw::OK);
        last_held = held.get_real(&rotor_y)[0];
    }
    let last_ramped = ramped.get_real(&rotor_y)[0];
    assert!(last_ramped < last_held, "{last_ramped} vs {last_held}");
}

#[test]
fn a_derivative_stays_until_set_again() {
    let lib = raw::Library::load();
    let fmu = RawFmu::new(&lib, "derivative-stays");
    fmu.initialize();
    assert_eq!(
        fmu.set_input_derivatives(&[var::SHAFT_SPEED], &[1], &[1000.0]),
        raw::OK
    );
    assert_eq!(fmu.do_step(0.0, H), raw::OK);
    assert_eq!(fmu.do_step(H, H), raw::OK);
    // Each step ramps from the value set (20 rad/s) at its own start.
    let mut sim = Simulation::new();
    sim.initialize(0.0).unwrap();
    sim.set_speed_rate(1000.0).unwrap();
    sim.do_step(H).unwrap();
    sim.do_step(H).unwrap();
    assert_eq!(
        fmu.get_real(&[var::SHAFT_ANGLE])[0].to_bits(),
        sim.get_real(var::SHAFT_ANGLE).unwrap().to_bits()
    );
    // Derivative 0 holds the input again.
    assert_eq!(
        fmu.set_input_derivatives(&[var::SHAFT_SPEED], &[1], &[0.0]),
        raw::OK
    );
    sim.set_speed_rate(0.0).unwrap();
    assert_eq!(fmu.do_step(2.0 * H, H), raw::OK);
    sim.do_step(H).unwrap();
    assert_eq!(
        fmu.get_real(&[var::SHAFT_ANGLE])[0].to_bits(),
        sim.get_real(var::SHAFT_ANGLE).unwrap().to_bits()
    );
    // fmi2Reset forgets a derivative: the speed is held again.
    assert_eq!(
        fmu.set_input_derivatives(&[var::SHAFT_SPEED, var::LOAD_FY], &[1, 1], &[1000.0, -5.0]),
        raw::OK
    );
    assert_eq!(fmu.reset(), raw::OK);
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, H), raw::OK);
    let mut held = Simulation::new();
    held.initialize(0.0).unwrap();
    held.do_step(H).unwrap();
    for vr in [var::SHAFT_ANGLE, var::ROTOR_Y] {
        assert_eq!(
            fmu.get_real(&[vr])[0].to_bits(),
            held.get_real(vr).unwrap().to_bits()
        );
    }
}

/// References, orders, values, and what the log must say.
type RefusedCall<'a> = (&'a [u32], &'a [i32], &'a [f64], &'a [&'a str]);

#[test]
fn other_orders_variables_and_values_are_refused_with_the_name() {
    let lib = raw::Library::load();
    let name = "derivative-refusals";
    let fmu = RawFmu::new(&lib, name);
    let cases: [RefusedCall; 6] = [
        (
            &[var::SHAFT_SPEED],
            &[2],
            &[1.0],
            &["order 2 for shaft.speed", "order 1"],
        ),
        (&[var::LOAD_FX], &[0], &[1.0], &["order 0 for load.Fx"]),
        (
            &[var::RESONATOR1_AY],
            &[1],
            &[1.0],
            &["resonator1.ay is not an input"],
        ),
        (
            &[var::ROTOR_MASS],
            &[1],
            &[1.0],
            &["rotor.mass is not an input"],
        ),
        (&[9999], &[1], &[1.0], &["unknown value reference 9999"]),
        (
            &[var::LOAD_FY],
            &[1],
            &[f64::INFINITY],
            &["the derivative of load.Fy must be a finite number, got inf"],
        ),
    ];
    for (vrs, orders, values, message) in cases {
        assert_eq!(fmu.set_input_derivatives(vrs, orders, values), raw::ERROR);
        assert!(logged(name, message), "{message:?}");
        assert_eq!(fmu.reset(), raw::OK);
    }
    // NULL arrays with a length.
    // SAFETY: NULL order with nvr = 1, which the FMU must refuse.
    let status = unsafe {
        lib.binding.fmi2SetRealInputDerivatives(
            fmu.component,
            [var::SHAFT_SPEED].as_ptr(),
            1,
            std::ptr::null(),
            [1.0].as_ptr(),
        )
    };
    assert_eq!(status, raw::ERROR);
    assert!(logged(name, &["order is NULL while its length is 1"]));
}
