//! Saving and restoring a [`Simulation`] exactly: what a master needs for
//! rollback (FMI 2.0 section 2.1.8, `fmi2GetFMUstate`/`fmi2SetFMUstate`) and
//! for a restart in another process (`fmi2SerializeFMUstate`).
//!
//! In memory a snapshot is a copy of the simulation (it holds no heap
//! memory). As bytes, the body (inside the envelope of [`crate::snapshot`])
//! holds, in this order:
//!
//! 1. every parameter and input of the variable table, in table order, as
//!    f64 bits (the table and its order are fixed by the GUID);
//! 2. the input ramp: speed rate dω/dt, force rates dF/dt, the ramps'
//!    reference time;
//! 3. time, the 18 states, the 13 outputs;
//! 4. whether parameters changed since the model was built;
//! 5. the solver: the active integrator (a `solver.method` code; under
//!    auto, the one the last step used), tolerance, max step, next step
//!    size, PI error memory,
//!    FSAL stage (18) and its validity, the six work counters, the
//!    continuous extension of the last step (start, size, 5 × 18
//!    coefficients);
//! 6. the integrator's own point (time, 18 states) and whether it is
//!    ahead of the reported one.
//!
//! Everything derived (the validated model, error scales) is rebuilt from
//! these fields, deterministically, so the continuation is bit for bit the
//! one of the saved simulation.

use crate::model::{Model, Outputs, State, STATE_COUNT};
use crate::snapshot::{self, Reader, SnapshotError, Writer};
use crate::solver::{
    DenseOutput, RotorBearingSystem, SelectedIntegrator, SolverMemory, SolverMethod,
    SolverSettings, SolverStats,
};
use crate::variables::{self as var, Causality};

use super::snapshot_refusal::SnapshotRefusal;
use super::Simulation;

/// The magic of a serialized [`Simulation`].
const SIMULATION_MAGIC: &[u8; 8] = b"BRSIMST\0";

impl Simulation {
    /// A copy to return to later with [`Simulation::restore`].
    pub fn snapshot(&self) -> Simulation {
        self.clone()
    }

    /// Returns to `snapshot`: the next steps are bit for bit those that
    /// followed when the snapshot was taken.
    pub fn restore(&mut self, snapshot: &Simulation) {
        *self = snapshot.clone();
    }

    /// The simulation as a self-checking blob tagged with `guid` (the
    /// modelDescription.xml GUID).
    pub fn to_bytes(&self, guid: &str) -> Vec<u8> {
        let mut w = Writer::new();
        self.write_body(&mut w);
        snapshot::seal(
            SIMULATION_MAGIC,
            snapshot::FORMAT_VERSION,
            guid,
            &w.into_bytes(),
        )
    }

    /// Reads a blob of [`Simulation::to_bytes`], refusing a corrupted,
    /// truncated or foreign one.
    pub fn from_bytes(bytes: &[u8], guid: &str) -> Result<Simulation, SnapshotError> {
        let mut r = snapshot::open(SIMULATION_MAGIC, snapshot::FORMAT_VERSION, guid, bytes)?;
        let sim = Simulation::read_body(&mut r)?;
        r.finish()?;
        Ok(sim)
    }

    /// Appends the body fields (see the module documentation) to `w`, so
    /// that an FMU instance can put its own fields around them.
    pub fn write_body(&self, w: &mut Writer) {
        for v in settable_variables() {
            w.f64(self.value(v));
        }
        w.f64(self.values.inputs.speed_rate);
        w.f64s(&self.values.inputs.force_rate);
        w.f64(self.values.inputs.reference_time);
        w.f64(self.time);
        w.f64s(self.state.as_slice());
        write_outputs(w, &self.outputs);
        w.bool(self.parameters_changed);
        let solver = self.solver.memory();
        w.u32(self.solver.active_method() as u32);
        w.f64(solver.settings.tolerance);
        w.f64(solver.settings.max_step);
        w.f64(solver.step);
        w.f64(solver.previous_error);
        w.f64s(solver.first_stage.as_slice());
        w.bool(solver.first_stage_valid);
        let s = solver.stats;
        for counter in [
            s.accepted_steps,
            s.rejected_steps,
            s.derivative_evaluations,
            s.defect_entries,
            s.defect_exits,
            s.contact_switches,
        ] {
            w.u64(counter);
        }
        w.f64(solver.dense.start);
        w.f64(solver.dense.step);
        for c in &solver.dense.coefficients {
            w.f64s(c.as_slice());
        }
        w.f64(self.solver_time);
        w.f64s(self.solver_state.as_slice());
        w.bool(self.ahead);
    }

    /// Reads the body fields of [`Simulation::write_body`]. Every value is
    /// checked as if a master had set it, so a blob cannot smuggle in what
    /// `fmi2SetReal` would refuse.
    pub fn read_body(r: &mut Reader) -> Result<Simulation, SnapshotError> {
        let mut sim = Simulation::new();
        for v in settable_variables() {
            let value = r.f64()?;
            sim.set_value(v, value)
                .map_err(|e| SnapshotError::refused(SnapshotRefusal::Variable(e)))?;
        }
        sim.values.inputs.speed_rate = finite(r.f64()?, "the speed rate")?;
        for rate in &mut sim.values.inputs.force_rate {
            *rate = finite(r.f64()?, "a load rate")?;
        }
        sim.values.inputs.reference_time = finite(r.f64()?, "the input reference time")?;
        sim.time = finite(r.f64()?, "the time")?;
        sim.state = finite_state(r, "a state")?;
        sim.outputs = read_outputs(r)?;
        sim.parameters_changed = r.bool()?;
        let active_code = r.u32()?;
        let active =
            SolverMethod::from_code(active_code as i32).ok_or(SnapshotError::UnknownCode {
                field: "integrator",
                code: active_code,
            })?;
        let settings = SolverSettings {
            tolerance: r.f64()?,
            max_step: r.f64()?,
        };
        let step = r.f64()?;
        if !(step.is_finite() && step > 0.0) {
            return Err(SnapshotError::NotPositive {
                field: "the solver's next step size",
                value: step,
            });
        }
        let previous_error = r.f64()?;
        let first_stage = State::from(r.f64s::<STATE_COUNT>()?);
        let first_stage_valid = r.bool()?;
        let mut counters = [0u64; 6];
        for c in &mut counters {
            *c = r.u64()?;
        }
        let [accepted_steps, rejected_steps, derivative_evaluations, defect_entries, defect_exits, contact_switches] =
            counters;
        let dense_start = finite(r.f64()?, "the start of the last step")?;
        let dense_step = finite(r.f64()?, "the size of the last step")?;
        let mut coefficients = [State::zeros(); 5];
        for c in &mut coefficients {
            *c = finite_state(r, "a coefficient of the last step's extension")?;
        }
        sim.solver_time = finite(r.f64()?, "the integrator's time")?;
        sim.solver_state = finite_state(r, "an integrator state")?;
        sim.ahead = r.bool()?;
        let dense = DenseOutput {
            start: dense_start,
            step: dense_step,
            coefficients,
        };
        if sim.ahead && !(sim.solver_time == dense.end() && dense.covers(sim.time)) {
            return Err(SnapshotError::refused(
                SnapshotRefusal::AheadStepMissesTime {
                    solver_time: sim.solver_time,
                    step_start: dense.start,
                    step_end: dense.end(),
                    time: sim.time,
                },
            ));
        }
        if !sim.ahead && (sim.solver_time != sim.time || sim.solver_state != sim.state) {
            return Err(SnapshotError::refused(
                SnapshotRefusal::IntegratorPointDiffers,
            ));
        }
        sim.solver = SelectedIntegrator::from_memory(
            sim.values.method,
            active,
            SolverMemory {
                settings,
                step,
                previous_error,
                first_stage,
                first_stage_valid,
                dense,
                stats: SolverStats {
                    accepted_steps,
                    rejected_steps,
                    derivative_evaluations,
                    defect_entries,
                    defect_exits,
                    contact_switches,
                },
            },
        )
        .ok_or_else(|| {
            SnapshotError::refused(SnapshotRefusal::IntegratorNotOfMethod {
                active,
                method: sim.values.method,
            })
        })?;
        if !sim.parameters_changed {
            // The saved simulation had built its model from these values.
            let model = Model::new(sim.values.parameters)
                .map_err(|e| SnapshotError::refused(SnapshotRefusal::Parameters(e)))?;
            sim.system = RotorBearingSystem::new(model, sim.values.inputs);
        }
        Ok(sim)
    }
}

/// The variables a master can set: parameters (solver settings included)
/// and inputs, in table order.
fn settable_variables() -> impl Iterator<Item = &'static var::Variable> {
    var::VARIABLES
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
}

fn finite(value: f64, what: &'static str) -> Result<f64, SnapshotError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SnapshotError::NotFinite { field: what, value })
    }
}

fn finite_state(r: &mut Reader, what: &'static str) -> Result<State, SnapshotError> {
    let values = r.f64s::<STATE_COUNT>()?;
    for &x in &values {
        finite(x, what)?;
    }
    Ok(State::from(values))
}

fn write_outputs(w: &mut Writer, o: &Outputs) {
    for a in o.pedestal_acceleration {
        w.f64s(&a);
    }
    w.f64s(&o.resonator_acceleration);
    for f in o.bearing_force {
        w.f64s(&f);
    }
    w.f64s(&o.rotor_position);
    w.f64(o.shaft_angle);
}

fn read_outputs(r: &mut Reader) -> Result<Outputs, SnapshotError> {
    Ok(Outputs {
        pedestal_acceleration: [r.f64s()?, r.f64s()?],
        resonator_acceleration: r.f64s()?,
        bearing_force: [r.f64s()?, r.f64s()?],
        rotor_position: r.f64s()?,
        shaft_angle: r.f64()?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generated::GUID;
    use crate::sim::SimError;

    /// The weight-dominant case with an outer-race defect, some steps in.
    fn running() -> Simulation {
        let mut sim = Simulation::new();
        sim.set_by_name("bearing1.outer.depth", 5e-4).unwrap();
        sim.set_by_name("shaft.speed", 40.0).unwrap();
        sim.initialize(0.0).unwrap();
        for _ in 0..20 {
            sim.do_step(1e-4).unwrap();
        }
        sim
    }

    /// The bits of every output and state over `steps` further steps.
    fn continuation(mut sim: Simulation, steps: usize) -> Vec<u64> {
        let mut bits = Vec::new();
        for i in 0..steps {
            if i == steps / 2 {
                sim.set_by_name("load.Fx", 3.0).unwrap();
            }
            sim.do_step(1e-4).unwrap();
            bits.extend(sim.state().iter().map(|x| x.to_bits()));
            for v in var::outputs() {
                bits.push(sim.get_by_name(v.name).unwrap().to_bits());
            }
        }
        bits
    }

    #[test]
    fn restore_continues_bit_for_bit() {
        let sim = running();
        let saved = sim.snapshot();
        let expected = continuation(sim.clone(), 30);
        let mut other = Simulation::new();
        other.restore(&saved);
        assert_eq!(continuation(other, 30), expected);
    }

    #[test]
    fn bytes_round_trip_to_the_same_continuation_and_the_same_bytes() {
        let mut sim = running();
        sim.set_speed_rate(200.0).unwrap();
        sim.set_force_rate([0.0, -50.0]).unwrap();
        let bytes = sim.to_bytes(GUID);
        let back = Simulation::from_bytes(&bytes, GUID).unwrap();
        assert_eq!(back.to_bytes(GUID), bytes);
        assert_eq!(back.solver_stats(), sim.solver_stats());
        assert_eq!(continuation(back, 30), continuation(sim, 30));
    }

    #[test]
    fn pending_parameter_changes_survive_a_round_trip() {
        let mut sim = running();
        sim.set_by_name("unbalance.mass", 0.3).unwrap();
        let back = Simulation::from_bytes(&sim.to_bytes(GUID), GUID).unwrap();
        assert_eq!(continuation(back, 10), continuation(sim, 10));
    }

    #[test]
    fn corrupted_truncated_and_foreign_blobs_are_refused() {
        let bytes = running().to_bytes(GUID);
        for i in (0..bytes.len()).step_by(7) {
            let mut bad = bytes.clone();
            bad[i] ^= 0x10;
            assert!(Simulation::from_bytes(&bad, GUID).is_err(), "byte {i}");
        }
        assert!(Simulation::from_bytes(&bytes[..bytes.len() - 1], GUID).is_err());
        assert!(matches!(
            Simulation::from_bytes(&bytes, "{another-guid}"),
            Err(SnapshotError::WrongGuid { .. })
        ));
    }

    #[test]
    fn a_well_sealed_blob_with_an_invalid_value_is_refused_with_its_name() {
        let sim = running();
        let mut w = Writer::new();
        sim.write_body(&mut w);
        let mut body = w.into_bytes();
        // rotor.mass replaced by -1.
        let index = settable_variables()
            .position(|v| v.value_reference == var::ROTOR_MASS)
            .unwrap();
        body[8 * index..8 * index + 8].copy_from_slice(&(-1.0f64).to_bits().to_le_bytes());
        let blob = snapshot::seal(SIMULATION_MAGIC, snapshot::FORMAT_VERSION, GUID, &body);
        let e = Simulation::from_bytes(&blob, GUID).unwrap_err();
        assert!(e.to_string().contains("rotor.mass"), "{e}");
        // The refusal is the setter's own error, kept as its type.
        let SnapshotError::Refused(snapshot::ModelRefusal(refusal)) = &e else {
            panic!("{e:?}")
        };
        assert!(
            matches!(
                refusal.downcast_ref::<SnapshotRefusal>(),
                Some(SnapshotRefusal::Variable(SimError::OutOfRange(v))) if v.name() == "rotor.mass"
            ),
            "{refusal:?}"
        );
    }

    #[test]
    fn an_integrator_point_that_contradicts_the_reported_one_is_refused() {
        // Not ahead (the last step ended on the reported point), so the
        // integrator's point must be the reported one: move its time.
        let mut sim = running();
        sim.land_on_communication_points(true);
        sim.do_step(1e-4).unwrap();
        assert!(!sim.ahead);
        sim.solver_time += 1e-3;
        let e = Simulation::from_bytes(&sim.to_bytes(GUID), GUID).unwrap_err();
        let SnapshotError::Refused(snapshot::ModelRefusal(refusal)) = &e else {
            panic!("{e:?}")
        };
        assert_eq!(
            refusal.downcast_ref::<SnapshotRefusal>(),
            Some(&SnapshotRefusal::IntegratorPointDiffers),
            "{e}"
        );
        // A non-finite integrator time is named as such.
        sim.solver_time = f64::NAN;
        let e = Simulation::from_bytes(&sim.to_bytes(GUID), GUID).unwrap_err();
        assert!(
            matches!(
                e,
                SnapshotError::NotFinite {
                    field: "the integrator's time",
                    ..
                }
            ),
            "{e:?}"
        );
    }
}
