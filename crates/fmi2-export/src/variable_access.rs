//! Which variable may be set in which state (FMI 2.0 section 4.2.4, the
//! table of the co-simulation calling sequence, `fmi2SetXXX` rows, and
//! section 2.2.7 on causality and variability).

use crate::model::Fmi2Model;
use crate::state_machine::{FmiState, Standard};
use crate::variables::{
    by_value_reference_indexed, Causality, ValueReference, ValueType, Variability, Variable,
};

/// The variable of `vr` in the model's table, or the message naming the
/// unknown reference.
pub fn lookup<M: Fmi2Model>(vr: ValueReference) -> Result<&'static Variable, String> {
    by_value_reference_indexed(M::VARIABLES, M::VALUE_REFERENCE_INDEX, vr)
        .ok_or_else(|| format!("unknown value reference {vr}"))
}

/// The variable of `vr` if it has the type of the call.
pub fn lookup_typed<M: Fmi2Model>(
    vr: ValueReference,
    call_type: ValueType,
) -> Result<&'static Variable, String> {
    let v = lookup::<M>(vr)?;
    if v.value_type != call_type {
        return Err(format!(
            "{} (value reference {vr}) is of type {:?}, not {call_type:?}",
            v.name, v.value_type
        ));
    }
    Ok(v)
}

/// Whether `v` may be set in `state`:
/// * outputs never;
/// * before and during initialization: parameters and inputs (the table
///   gives all of them `initial="exact"`);
/// * between steps: inputs and tunable parameters only.
///
/// The messages name the functions of `standard`.
pub fn check_settable(v: &Variable, state: FmiState, standard: Standard) -> Result<(), String> {
    match (v.causality, state) {
        (Causality::Output, _) => Err(format!("{} is an output and cannot be set", v.name)),
        (Causality::Local, _) => Err(format!(
            "{} is a continuous state or state derivative and cannot be set with {}",
            v.name,
            standard.set_real_function()
        )),
        (_, FmiState::Instantiated | FmiState::InitializationMode) => Ok(()),
        (
            Causality::Input,
            FmiState::StepComplete | FmiState::EventMode | FmiState::ContinuousTimeMode,
        ) => Ok(()),
        (Causality::Parameter, FmiState::StepComplete | FmiState::EventMode)
            if v.variability == Variability::Tunable =>
        {
            Ok(())
        }
        (Causality::Parameter, FmiState::StepComplete | FmiState::EventMode) => Err(format!(
            "{} is a fixed parameter and can only be set before {}",
            v.name,
            standard.exit_initialization_function()
        )),
        // FMI 2.0 section 3.2.3: tunable parameters change in event mode.
        (Causality::Parameter, FmiState::ContinuousTimeMode) => Err(format!(
            "{} is a parameter and cannot be set in continuous-time mode; tunable parameters can be set in event mode",
            v.name
        )),
        (_, other) => Err(format!("{} cannot be set in state {other:?}", v.name)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_model::{Counter, GAIN, N, RATE, U, Y};

    fn v(vr: ValueReference) -> &'static Variable {
        lookup::<Counter>(vr).unwrap()
    }

    #[test]
    fn settability_follows_causality_and_variability() {
        let (fixed, tunable, input, output) = (v(RATE), v(GAIN), v(U), v(Y));
        for state in [FmiState::Instantiated, FmiState::InitializationMode] {
            assert!(check_settable(fixed, state, Standard::Fmi2).is_ok());
            assert!(check_settable(tunable, state, Standard::Fmi2).is_ok());
            assert!(check_settable(input, state, Standard::Fmi2).is_ok());
            assert!(check_settable(output, state, Standard::Fmi2)
                .unwrap_err()
                .contains("y is an output"));
        }
        let e = check_settable(fixed, FmiState::StepComplete, Standard::Fmi2).unwrap_err();
        assert!(e.contains("rate") && e.contains("fixed"), "{e}");
        assert!(check_settable(tunable, FmiState::StepComplete, Standard::Fmi2).is_ok());
        assert!(check_settable(input, FmiState::StepComplete, Standard::Fmi2).is_ok());
        for state in [FmiState::Terminated, FmiState::Error] {
            assert!(check_settable(input, state, Standard::Fmi2).is_err());
        }
    }

    #[test]
    fn unknown_and_mistyped_references_are_named() {
        assert!(lookup::<Counter>(9999).unwrap_err().contains("9999"));
        let e = lookup_typed::<Counter>(N, ValueType::Real).unwrap_err();
        assert!(
            e.contains("n (value reference 5)") && e.contains("Integer"),
            "{e}"
        );
    }
}
