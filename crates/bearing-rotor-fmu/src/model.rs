//! BearingRotor as an FMI model: [`BearingRotor`], the simulation behind
//! the generic instance of `fmi2-export`. Every method hands on the
//! simulation's own error, which names the variable and the value, as its
//! type: the layer phrases the master's log message from it.

use bearing_rotor::generated::{GUID, INSTANTIATION_TOKEN};
use bearing_rotor::model::{EVENT_INDICATOR_COUNT, STATE_COUNT};
use bearing_rotor::snapshot::FORMAT_VERSION;
use bearing_rotor::variables::{self as var, ValueReference, Variable};
use bearing_rotor::{SimError, Simulation};
use fmi2_export::call_result::Finding;
use fmi2_export::error::{ModelError, NotSettable};
use fmi2_export::snapshot::{Reader, SnapshotError, Writer};
use fmi2_export::Fmi2Model;

/// The simulation as the FMI layer instantiates it. A type of this crate
/// (Rust implements a trait of one crate for a type of another only in
/// one of the two), so that the model library needs no FMI layer.
#[derive(Debug, Clone)]
pub struct BearingRotor(pub Simulation);

/// The simulation's error as the layer's: a value out of its table row's
/// bounds and an output set are the layer's own kinds; every other
/// refusal or failure is kept as the simulation's type.
fn model_error(e: SimError) -> ModelError {
    match e {
        SimError::OutOfRange(e) => ModelError::InvalidValue(e),
        SimError::NotSettable { name } => ModelError::NotSettable(NotSettable::Output { name }),
        other => ModelError::simulation(other),
    }
}

impl Fmi2Model for BearingRotor {
    const GUID: &'static str = GUID;
    const INSTANTIATION_TOKEN: &'static str = INSTANTIATION_TOKEN;
    const VARIABLES: &'static [Variable] = var::VARIABLES;
    const VALUE_REFERENCE_INDEX: &'static [u16] = var::VALUE_REFERENCE_INDEX;
    const STATE_MAGIC: &'static [u8; 8] = b"BRFMU2ST";
    const STATE_VERSION: u32 = FORMAT_VERSION;
    // Inputs are ramped linearly over a step (canInterpolateInputs).
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 1;

    fn instantiate() -> BearingRotor {
        BearingRotor(Simulation::new())
    }

    fn reset(&mut self) {
        self.0.reset();
    }

    fn time(&self) -> f64 {
        self.0.time()
    }

    /// The tolerance of fmi2SetupExperiment is the `solver.tolerance`
    /// parameter.
    fn set_tolerance(&mut self, tolerance: f64) -> Result<(), ModelError> {
        self.0
            .set_real(var::SOLVER_TOLERANCE, tolerance)
            .map_err(model_error)
    }

    /// Checks the parameters together and puts the system at rest.
    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.0.initialize(start_time).map_err(model_error)
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        self.0.apply_parameters().map_err(model_error)
    }

    fn do_step(&mut self, step_size: f64) -> Result<(), ModelError> {
        self.0.do_step(step_size).map_err(model_error)
    }

    fn step_report(&self) -> Option<String> {
        Some(format!(
            "t = {}: {:?}",
            self.0.time(),
            self.0.solver_stats()
        ))
    }

    /// A bearing past the model's range (`crate::model::validity`).
    fn take_warning(&mut self) -> Option<Finding> {
        self.0
            .take_overload()
            .map(|overload| Box::new(overload) as Finding)
    }

    // The layer has looked the variable up and checked its type: read and
    // write it directly instead of looking it up again by value reference.
    fn get_real(&self, v: &'static Variable) -> Result<f64, ModelError> {
        Ok(self.0.value(v))
    }

    fn set_real(&mut self, v: &'static Variable, value: f64) -> Result<(), ModelError> {
        self.0.set_value(v, value).map_err(model_error)
    }

    fn get_integer(&self, v: &'static Variable) -> Result<i32, ModelError> {
        Ok(self.0.value(v) as i32)
    }

    fn set_integer(&mut self, v: &'static Variable, value: i32) -> Result<(), ModelError> {
        self.0.set_value(v, f64::from(value)).map_err(model_error)
    }

    /// First derivatives of `shaft.speed`, `load.Fx` and `load.Fy` (the
    /// layer has checked them); a derivative stays in effect until it is
    /// set again, 0 holds the input.
    fn set_input_derivatives(
        &mut self,
        derivatives: &[(ValueReference, i32, f64)],
    ) -> Result<(), ModelError> {
        let (mut speed_rate, mut force_rate) = self.0.input_rates();
        for &(vr, _order, value) in derivatives {
            match vr {
                var::SHAFT_SPEED => speed_rate = value,
                var::LOAD_FX => force_rate[0] = value,
                var::LOAD_FY => force_rate[1] = value,
                _ => unreachable!("the inputs are shaft.speed, load.Fx and load.Fy"),
            }
        }
        self.0.set_speed_rate(speed_rate).map_err(model_error)?;
        self.0.set_force_rate(force_rate).map_err(model_error)
    }

    // Model Exchange (FMI 2.0 section 3): the 18 states of model::state,
    // the 18 indicators of model::event_indicators.
    const MODEL_EXCHANGE: bool = true;
    const CONTINUOUS_STATES: usize = STATE_COUNT;
    const EVENT_INDICATORS: usize = EVENT_INDICATOR_COUNT;

    fn set_time(&mut self, time: f64) -> Result<(), ModelError> {
        self.0.set_time(time).map_err(model_error)
    }

    fn get_continuous_states(&self, x: &mut [f64]) -> Result<(), ModelError> {
        x.copy_from_slice(self.0.state().as_slice());
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        self.0.set_continuous_states(x).map_err(model_error)
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), ModelError> {
        dx.copy_from_slice(self.0.state_derivatives().map_err(model_error)?.as_slice());
        Ok(())
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<(), ModelError> {
        z.copy_from_slice(&self.0.event_indicators().map_err(model_error)?);
        Ok(())
    }

    fn get_nominals(&mut self, nominals: &mut [f64]) -> Result<(), ModelError> {
        nominals.copy_from_slice(self.0.state_nominals().map_err(model_error)?.as_slice());
        Ok(())
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        result: &mut [f64],
    ) -> Result<(), ModelError> {
        self.0
            .directional_derivative(unknowns, knowns, seed, result)
            .map_err(model_error)
    }

    fn write_state(&self, w: &mut Writer) {
        self.0.write_body(w);
    }

    fn read_state(r: &mut Reader) -> Result<BearingRotor, SnapshotError> {
        Simulation::read_body(r).map(BearingRotor)
    }
}

#[cfg(test)]
mod tests {
    use fmi2_export::error::ArgumentError;
    use fmi2_export::state_machine::{FmiState, Standard};
    use fmi2_export::variable_access::{check_settable, lookup_typed};
    use fmi2_export::variables::ValueType;

    use super::*;

    #[test]
    fn settability_follows_causality_and_variability() {
        let fixed = var::by_name("rotor.mass").unwrap();
        let tunable = var::by_name("bearing1.outer.depth").unwrap();
        let input = var::by_name("shaft.speed").unwrap();
        let output = var::by_name("resonator1.ay").unwrap();
        for state in [FmiState::Instantiated, FmiState::InitializationMode] {
            assert!(check_settable(fixed, state, Standard::Fmi2).is_ok());
            assert!(check_settable(tunable, state, Standard::Fmi2).is_ok());
            assert!(check_settable(input, state, Standard::Fmi2).is_ok());
            assert_eq!(
                check_settable(output, state, Standard::Fmi2),
                Err(NotSettable::Output {
                    name: "resonator1.ay"
                })
            );
        }
        let e = check_settable(fixed, FmiState::StepComplete, Standard::Fmi2)
            .unwrap_err()
            .to_string();
        assert!(e.contains("rotor.mass") && e.contains("fixed"), "{e}");
        assert!(check_settable(tunable, FmiState::StepComplete, Standard::Fmi2).is_ok());
        assert!(check_settable(input, FmiState::StepComplete, Standard::Fmi2).is_ok());
    }

    #[test]
    fn a_serialized_simulation_is_not_an_fmu_state() {
        use fmi2_export::fmu_states::SavedInstance;
        let mut simulation = Simulation::new();
        simulation.initialize(0.25).unwrap();
        assert_eq!(
            SavedInstance::<BearingRotor>::from_bytes(&simulation.to_bytes(GUID)).unwrap_err(),
            SnapshotError::WrongMagic
        );
    }

    #[test]
    fn unknown_and_mistyped_references_are_named() {
        assert_eq!(
            lookup_typed::<BearingRotor>(9999, ValueType::Real).unwrap_err(),
            ArgumentError::UnknownValueReference(9999)
        );
        let e = lookup_typed::<BearingRotor>(var::BEARING_BALL_COUNT, ValueType::Real)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("bearing.ballCount") && e.contains("Integer"),
            "{e}"
        );
    }
}

#[cfg(test)]
mod error_tests {
    use super::*;

    #[test]
    fn the_simulation_error_reaches_the_layer_as_its_type() {
        let mut model = BearingRotor::instantiate();
        let depth = var::by_name("bearing1.outer.depth").unwrap();
        let e = model.set_real(depth, -1.0).unwrap_err();
        assert!(
            matches!(&e, ModelError::InvalidValue(v) if v.name() == "bearing1.outer.depth" && v.value() == -1.0),
            "{e:?}"
        );
        let e = model.do_step(-1.0).unwrap_err();
        let ModelError::Simulation(source) = &e else {
            panic!("{e:?}")
        };
        assert_eq!(
            source.downcast_ref::<SimError>(),
            Some(&SimError::InvalidStepSize(-1.0))
        );
        assert_eq!(e.to_string(), SimError::InvalidStepSize(-1.0).to_string());
    }
}
