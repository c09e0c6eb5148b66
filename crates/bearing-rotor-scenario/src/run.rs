//! Simulating a scenario: the loop an FMI master runs, on the library's
//! [`Simulation`]. At each output interval the inputs of the table are set
//! (the speed with its slope, so that the speed ramp is followed exactly),
//! the gear-mesh force is set with its derivative over the step, and the
//! simulation steps to the next output time; intervals are split at the
//! table's breakpoints.

use std::ops::ControlFlow;

use bearing_rotor::variables::names;
use bearing_rotor::{SimError, Simulation};

use crate::Scenario;

/// Why a run stopped before its end.
#[derive(Debug, Clone, PartialEq)]
pub enum RunError {
    /// The simulation refused a value or failed to integrate.
    Simulation(SimError),
    /// The caller's progress callback asked to stop, at this time [s].
    Stopped { time: f64 },
}

impl From<SimError> for RunError {
    fn from(e: SimError) -> RunError {
        RunError::Simulation(e)
    }
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Simulation(e) => e.fmt(f),
            RunError::Stopped { time } => write!(f, "stopped at t = {time} s"),
        }
    }
}

impl std::error::Error for RunError {}

/// How many output rows pass between two progress reports.
const PROGRESS_EVERY_ROWS: usize = 256;

impl Scenario {
    /// A simulation with this scenario's parameters, initialized at t = 0.
    pub fn instantiate(&self) -> Result<Simulation, SimError> {
        let mut sim = Simulation::new();
        for (name, value) in &self.parameters {
            sim.set_by_name(name, *value)?;
        }
        sim.initialize(0.0)?;
        self.apply_inputs(&mut sim, 0.0)?;
        Ok(sim)
    }

    /// Sets the inputs of the table at time t (value and speed slope).
    fn apply_inputs(&self, sim: &mut Simulation, t: f64) -> Result<(), SimError> {
        if let Some(table) = &self.inputs {
            for (c, (name, _)) in table.columns.iter().enumerate() {
                let (value, slope) = table.value_and_slope(c, t);
                sim.set_by_name(name, value)?;
                if name == names::SHAFT_SPEED {
                    sim.set_speed_rate(slope)?;
                }
            }
        }
        Ok(())
    }

    /// The load (x, y) without the gear mesh at time t: the table's value
    /// where it has a column, else the scenario's value (`load_start`).
    fn base_load(&self, t: f64, load_start: [f64; 2]) -> [f64; 2] {
        let mut load = load_start;
        if let Some(table) = &self.inputs {
            for (k, name) in [names::LOAD_FX, names::LOAD_FY].into_iter().enumerate() {
                if let Some(c) = table.column(name) {
                    load[k] = table.value_and_slope(c, t).0;
                }
            }
        }
        load
    }

    /// Adds the gear-mesh force over the step [t, t + h] to the loads: its
    /// value at the present shaft angle, ramped to its value at the angle
    /// the speed input gives at t + h.
    fn apply_gear_mesh(
        &self,
        sim: &mut Simulation,
        h: f64,
        load_start: [f64; 2],
    ) -> Result<(), SimError> {
        let Some(gear) = &self.gear_mesh else {
            return Ok(());
        };
        let t = sim.time();
        let phi = sim.get_by_name(names::SHAFT_ANGLE)?;
        let speed = sim.get_by_name(names::SHAFT_SPEED)?;
        let alpha = sim.input_rates().0;
        let phi_end = phi + speed * h + 0.5 * alpha * h * h;
        let base = self.base_load(t, load_start);
        let (start, end) = (gear.force(phi), gear.force(phi_end));
        sim.set_by_name(names::LOAD_FX, base[0] + start[0])?;
        sim.set_by_name(names::LOAD_FY, base[1] + start[1])?;
        sim.set_force_rate([0, 1].map(|i| (end[i] - start[i]) / h))
    }

    /// Simulates the scenario, calling `record(time, &sim)` at t = 0 and at
    /// every output interval, and `progress(fraction)` as it goes.
    pub fn run(
        &self,
        record: impl FnMut(f64, &Simulation),
        mut progress: impl FnMut(f64),
    ) -> Result<Simulation, SimError> {
        self.run_while(record, |fraction| {
            progress(fraction);
            ControlFlow::Continue(())
        })
        .map_err(|e| match e {
            RunError::Simulation(e) => e,
            RunError::Stopped { .. } => unreachable!("progress never stops the run"),
        })
    }

    /// [`Scenario::run`] that stops when `progress` breaks (a user's
    /// interrupt, say).
    pub fn run_while(
        &self,
        mut record: impl FnMut(f64, &Simulation),
        mut progress: impl FnMut(f64) -> ControlFlow<()>,
    ) -> Result<Simulation, RunError> {
        let mut sim = self.instantiate()?;
        let load_start = [
            sim.get_by_name(names::LOAD_FX)?,
            sim.get_by_name(names::LOAD_FY)?,
        ];
        record(0.0, &sim);
        let rows = self.sample_count();
        for k in 1..rows {
            let t_next = self.output_time(k);
            while sim.time() < t_next {
                let t = sim.time();
                let piece_end = self
                    .inputs
                    .as_ref()
                    .and_then(|table| table.next_breakpoint(t))
                    .filter(|&b| b < t_next)
                    .unwrap_or(t_next);
                self.apply_inputs(&mut sim, t)?;
                self.apply_gear_mesh(&mut sim, piece_end - t, load_start)?;
                sim.do_step(piece_end - t)?;
            }
            record(t_next, &sim);
            if k % PROGRESS_EVERY_ROWS == 0 && progress(k as f64 / rows as f64).is_break() {
                return Err(RunError::Stopped { time: sim.time() });
            }
        }
        let _ = progress(1.0);
        Ok(sim)
    }
}
