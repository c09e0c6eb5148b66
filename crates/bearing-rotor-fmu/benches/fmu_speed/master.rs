//! The FMU as a master sees it: imported by the `fmi` crate, instantiated,
//! parameterised from a scenario and stepped at a fixed communication step.

use std::time::Instant;

use bearing_rotor::variables::{self as var, ValueReference, ValueType};
use bearing_rotor_scenario::Scenario;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;

/// The signals whose accuracy is measured.
pub const SIGNALS: [(&str, ValueReference); 6] = [
    ("resonator1.ay", var::RESONATOR1_AY),
    ("resonator2.ay", var::RESONATOR2_AY),
    ("pedestal1.ax", var::PEDESTAL1_AX),
    ("pedestal1.ay", var::PEDESTAL1_AY),
    ("pedestal2.ax", var::PEDESTAL2_AX),
    ("pedestal2.ay", var::PEDESTAL2_AY),
];

/// One record of the signals, sampled at every communication point.
pub struct Record {
    /// `columns[s][k]`: signal s at communication point k (k = 1..).
    pub columns: Vec<Vec<f64>>,
    pub wall_s: f64,
}

pub struct Fmu {
    import: Fmi2Import,
}

impl Fmu {
    /// The packed FMU; it must come from this source tree (same GUID).
    pub fn load() -> Fmu {
        let path = bearing_rotor_test_support::workspace_root().join("target/fmu/BearingRotor.fmu");
        assert!(
            path.is_file(),
            "{} is missing: run `cargo run --release -p fmu-pack` first",
            path.display()
        );
        let import = fmi::import::from_path::<Fmi2Import>(&path).expect("import the FMU");
        assert_eq!(
            import.model_description().guid,
            bearing_rotor::generated::GUID,
            "the packed FMU is stale: run `cargo run --release -p fmu-pack` again"
        );
        Fmu { import }
    }

    /// An initialized instance with the scenario's parameters and `extra` on top.
    pub fn instantiate(&self, scenario: &Scenario, extra: &[(&str, f64)]) -> InstanceCS {
        let mut instance = self
            .import
            // Logging off, as a production master runs: with it on, the FMU
            // reports every step in the "solver" category.
            .instantiate_cs("bench", false, false)
            .expect("instantiate");
        let settings = scenario
            .parameters
            .iter()
            .map(|(n, v)| (n.as_str(), *v))
            .chain(extra.iter().copied());
        for (name, value) in settings {
            let v = var::by_name(name).expect("a variable of the table");
            match v.value_type {
                ValueType::Integer => instance.set_integer(&[v.value_reference], &[value as i32]),
                _ => instance.set_real(&[v.value_reference], &[value]),
            }
            .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        }
        Common::setup_experiment(&mut instance, None, 0.0, None).expect("setup");
        Common::enter_initialization_mode(&mut instance).expect("enter initialization");
        Common::exit_initialization_mode(&mut instance).expect("exit initialization");
        instance
    }

    /// Steps `stop_time / step` times and records the signals, timing the
    /// loop (do_step and get_real, what a master pays per step).
    pub fn run(&self, scenario: &Scenario, extra: &[(&str, f64)], step: f64) -> Record {
        let mut instance = self.instantiate(scenario, extra);
        let steps = (scenario.stop_time / step).round() as usize;
        let vrs: Vec<ValueReference> = SIGNALS.iter().map(|s| s.1).collect();
        let mut values = vec![0.0; vrs.len()];
        let mut columns = vec![Vec::with_capacity(steps); vrs.len()];
        let start = Instant::now();
        let mut t = 0.0;
        for k in 1..=steps {
            let t_next = k as f64 * step;
            instance.do_step(t, t_next - t, true).expect("do_step");
            t = t_next;
            instance.get_real(&vrs, &mut values).expect("get_real");
            for (column, value) in columns.iter_mut().zip(&values) {
                column.push(*value);
            }
        }
        let wall_s = start.elapsed().as_secs_f64();
        Record { columns, wall_s }
    }
}

impl Fmu {
    /// Steps `stop_time / step` times and reads every output at each
    /// point, as a master recording them all does; nothing is kept.
    pub fn run_all_outputs(&self, scenario: &Scenario, step: f64) {
        let mut instance = self.instantiate(scenario, &[]);
        let steps = (scenario.stop_time / step).round() as usize;
        let vrs: Vec<ValueReference> = var::outputs().map(|v| v.value_reference).collect();
        let mut values = vec![0.0; vrs.len()];
        let mut t = 0.0;
        for k in 1..=steps {
            let t_next = k as f64 * step;
            instance.do_step(t, t_next - t, true).expect("do_step");
            t = t_next;
            instance.get_real(&vrs, &mut values).expect("get_real");
            std::hint::black_box(&values);
        }
    }
}

/// What one instance costs in memory.
pub struct Memory {
    /// `size_of::<Simulation>()`, the whole simulation state.
    pub simulation_bytes: usize,
    /// Heap bytes in use per live FMU instance (malloc's own count, which
    /// includes the FMU's allocations), over 1000 instances.
    pub heap_bytes_per_instance: f64,
}

/// Bytes malloc has handed out and not taken back, process-wide.
#[allow(unsafe_code)]
fn heap_in_use() -> f64 {
    // SAFETY: mallinfo2 only reads the allocator's counters.
    unsafe { libc::mallinfo2() }.uordblks as f64
}

pub fn memory_per_instance(fmu: &Fmu) -> Memory {
    let scenario = Scenario::parse(r#"{"stop_time": 1, "output_interval": 1e-3}"#).unwrap();
    // The resident set would miss memory malloc reuses from earlier runs;
    // malloc's count of bytes in use does not.
    let before = heap_in_use();
    let instances: Vec<InstanceCS> = (0..1000).map(|_| fmu.instantiate(&scenario, &[])).collect();
    let after = heap_in_use();
    drop(instances);
    Memory {
        simulation_bytes: std::mem::size_of::<bearing_rotor::Simulation>(),
        heap_bytes_per_instance: (after - before) / 1000.0,
    }
}
