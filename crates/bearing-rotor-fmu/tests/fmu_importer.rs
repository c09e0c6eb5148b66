//! The packed FMU driven by a real FMI 2.0 master, the `fmi` crate's
//! importer: results identical to the native library to the last bit, and
//! the physics visible through the FMI interface.

mod fmu_support;

use bearing_rotor::variables::{self as var, ValueReference, ValueType};
use bearing_rotor_scenario::Scenario;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

/// The weight-dominant case of docs/design/MODEL.md, shortened to `stop_time` seconds.
fn weight_outer(stop_time: f64) -> Scenario {
    let path = bearing_rotor_test_support::scenario_file("weight_outer");
    let mut scenario = Scenario::load(&path).unwrap();
    scenario.stop_time = stop_time;
    scenario
}

fn output_references() -> Vec<ValueReference> {
    var::outputs().map(|v| v.value_reference).collect()
}

/// An FMU instance with the scenario's parameters, initialized at t = 0.
fn instantiate(
    import: &fmi::fmi2::import::Fmi2Import,
    name: &str,
    scenario: &Scenario,
) -> InstanceCS {
    let mut instance = import.instantiate_cs(name, false, true).unwrap();
    for (name, value) in &scenario.parameters {
        let v = var::by_name(name).unwrap();
        match v.value_type {
            ValueType::Integer => instance.set_integer(&[v.value_reference], &[*value as i32]),
            _ => instance.set_real(&[v.value_reference], &[*value]),
        }
        .unwrap_or_else(|e| panic!("{name}: {e:?}"));
    }
    Common::setup_experiment(&mut instance, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut instance).unwrap();
    Common::exit_initialization_mode(&mut instance).unwrap();
    instance
}

/// Steps the FMU through the scenario's output times exactly as
/// `Scenario::run` steps the native simulation (h = t_next − t, t ← t + h),
/// recording every output after each step.
fn run_fmu(instance: &mut InstanceCS, scenario: &Scenario) -> Vec<Vec<f64>> {
    let vrs = output_references();
    let mut rows = Vec::with_capacity(scenario.sample_count());
    let mut values = vec![0.0; vrs.len()];
    instance.get_real(&vrs, &mut values).unwrap();
    rows.push(values.clone());
    let mut t = 0.0;
    for k in 1..scenario.sample_count() {
        let h = scenario.output_time(k) - t;
        instance.do_step(t, h, true).unwrap();
        t += h;
        instance.get_real(&vrs, &mut values).unwrap();
        rows.push(values.clone());
    }
    rows
}

fn run_native(scenario: &Scenario) -> Vec<Vec<f64>> {
    let vrs = output_references();
    let mut rows = Vec::with_capacity(scenario.sample_count());
    scenario
        .run(
            |_, sim| rows.push(vrs.iter().map(|&vr| sim.get_real(vr).unwrap()).collect()),
            |_| {},
        )
        .unwrap();
    rows
}

fn assert_bitwise_equal(fmu: &[Vec<f64>], native: &[Vec<f64>]) {
    assert_eq!(fmu.len(), native.len());
    let names: Vec<&str> = var::outputs().map(|v| v.name).collect();
    for (k, (a, b)) in fmu.iter().zip(native).enumerate() {
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "{} at row {k}: FMU {x:e}, native {y:e}",
                names[i]
            );
        }
    }
}

#[test]
fn fmu_reproduces_the_native_simulation_to_the_last_bit() {
    let import = fmu_support::import();
    let scenario = weight_outer(0.5);
    let mut instance = instantiate(&import, "bitwise", &scenario);
    let fmu = run_fmu(&mut instance, &scenario);
    let native = run_native(&scenario);
    assert_bitwise_equal(&fmu, &native);
    let peak = fmu.iter().map(|r| r[4].abs()).fold(0.0, f64::max);
    assert!(peak > 1.0, "resonator1.ay must show impacts, peak {peak}");
}

/// The outer-race passing frequency f_o = Z/2 (1 − d/D) f_s (zero contact
/// angle, docs/design/MODEL.md) from the start values of the geometry.
fn outer_race_passing_frequency(speed: f64) -> f64 {
    let start = |name: &str| var::by_name(name).unwrap().start.unwrap();
    let balls = start("bearing.ballCount");
    let ratio = start("bearing.ballDiameter") / start("bearing.pitchDiameter");
    balls / 2.0 * (1.0 - ratio) * speed / std::f64::consts::TAU
}

/// The times of the impacts in `signal`: the largest |value| of each run of
/// samples above half the largest |value|, runs closer than `gap` merged.
fn impact_times(times: &[f64], signal: &[f64], gap: f64) -> Vec<f64> {
    let threshold = 0.5 * signal.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    let mut impacts: Vec<(f64, f64)> = Vec::new();
    for (&t, &x) in times.iter().zip(signal) {
        if x.abs() < threshold {
            continue;
        }
        match impacts.last_mut() {
            Some((t_peak, peak)) if t - *t_peak < gap => {
                if x.abs() > *peak {
                    (*t_peak, *peak) = (t, x.abs());
                }
            }
            _ => impacts.push((t, x.abs())),
        }
    }
    impacts.into_iter().map(|(t, _)| t).collect()
}

#[test]
fn weight_dominant_impacts_repeat_at_the_outer_race_passing_period() {
    let import = fmu_support::import();
    let scenario = weight_outer(0.7);
    let mut instance = instantiate(&import, "impacts", &scenario);
    let rows = run_fmu(&mut instance, &scenario);
    let f_o = outer_race_passing_frequency(scenario.value_of("shaft.speed").unwrap());
    assert!((f_o - 10.691).abs() < 5e-4, "f_o = {f_o} Hz");
    let period = 1.0 / f_o;
    // After the 0.2 s start-up transient.
    let first = (0.2 / scenario.output_interval).round() as usize;
    let times: Vec<f64> = (first..rows.len())
        .map(|k| scenario.output_time(k))
        .collect();
    let column = var::outputs()
        .position(|v| v.value_reference == var::RESONATOR1_AY)
        .unwrap();
    let signal: Vec<f64> = rows[first..].iter().map(|r| r[column]).collect();
    let impacts = impact_times(&times, &signal, 0.2 * period);
    assert!(impacts.len() >= 4, "impacts at {impacts:?}");
    for pair in impacts.windows(2) {
        let spacing = pair[1] - pair[0];
        // Within two samples of the period.
        assert!(
            (spacing - period).abs() <= 2.0 * scenario.output_interval,
            "impacts at {impacts:?}: spacing {spacing} s, 1/f_o = {period} s"
        );
    }
}

#[test]
fn variable_steps_and_a_tunable_change_match_the_native_run() {
    let import = fmu_support::import();
    let scenario = weight_outer(0.05);
    let mut instance = instantiate(&import, "variable-steps", &scenario);
    let mut native = scenario.instantiate().unwrap();
    let vrs = output_references();
    let mut fmu_values = vec![0.0; vrs.len()];
    let mut t = 0.0;
    for k in 0..2000 {
        // 10, 20 and 35 µs steps in turn.
        let h = [1e-5, 2e-5, 3.5e-5][k % 3];
        if k == 1000 {
            // A deeper defect from here on, in both.
            instance
                .set_real(&[var::BEARING1_OUTER_DEPTH], &[2e-3])
                .unwrap();
            native.set_real(var::BEARING1_OUTER_DEPTH, 2e-3).unwrap();
            native.apply_parameters().unwrap();
        }
        instance.do_step(t, h, true).unwrap();
        native.do_step(h).unwrap();
        t += h;
        instance.get_real(&vrs, &mut fmu_values).unwrap();
        for (&vr, x) in vrs.iter().zip(&fmu_values) {
            let y = native.get_real(vr).unwrap();
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "vr {vr} after step {k}: FMU {x:e}, native {y:e}"
            );
        }
    }
    assert_eq!(instance.last_successful_time().unwrap(), t);
    assert_eq!(native.time(), t);
}

#[test]
fn instances_in_parallel_threads_are_independent() {
    let import = fmu_support::import();
    let scenario = weight_outer(0.05);
    let alone = run_native(&scenario);
    // Four instances stepping at once, two with another speed in between.
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..4)
            .map(|i| {
                let import = &import;
                let scenario = &scenario;
                s.spawn(move || {
                    let mut instance = instantiate(import, &format!("thread{i}"), scenario);
                    if i % 2 == 1 {
                        instance.set_real(&[var::SHAFT_SPEED], &[35.0]).unwrap();
                    }
                    run_fmu(&mut instance, scenario)
                })
            })
            .collect();
        for (i, handle) in handles.into_iter().enumerate() {
            let rows = handle.join().unwrap();
            if i % 2 == 0 {
                assert_bitwise_equal(&rows, &alone);
            } else {
                assert_ne!(
                    rows.last(),
                    alone.last(),
                    "instance {i} ran at another speed"
                );
            }
        }
    });
}
