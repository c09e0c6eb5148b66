//! Which variable may be set in which state (FMI 2.0 section 4.2.4, the
//! table of the co-simulation calling sequence, `fmi2SetXXX` rows, and
//! section 2.2.7 on causality and variability).

use crate::error::{ArgumentError, NotSettable};
use crate::model::Fmi2Model;
use crate::state_machine::{FmiState, Standard};
use crate::variables::{
    by_value_reference_indexed, Causality, ValueReference, ValueType, Variability, Variable,
};

/// The variable of `vr` in the model's table, or the error naming the
/// unknown reference.
pub fn lookup<M: Fmi2Model>(vr: ValueReference) -> Result<&'static Variable, ArgumentError> {
    by_value_reference_indexed(M::VARIABLES, M::VALUE_REFERENCE_INDEX, vr)
        .ok_or(ArgumentError::UnknownValueReference(vr))
}

/// The variable of `vr` if it has the type of the call.
pub fn lookup_typed<M: Fmi2Model>(
    vr: ValueReference,
    call_type: ValueType,
) -> Result<&'static Variable, ArgumentError> {
    let v = lookup::<M>(vr)?;
    if v.value_type != call_type {
        return Err(ArgumentError::WrongType {
            name: v.name,
            value_reference: vr,
            actual: fmi2_type_name(v.value_type),
            expected: fmi2_type_name(call_type),
        });
    }
    Ok(v)
}

/// The FMI 2.0 name of a table type.
pub fn fmi2_type_name(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
        ValueType::String => "String",
    }
}

/// Whether `v` may be set in `state`:
/// * outputs never;
/// * before and during initialization: parameters and inputs (the table
///   gives all of them `initial="exact"`);
/// * between steps: inputs and tunable parameters only.
///
/// The messages name the functions of `standard`.
pub fn check_settable(
    v: &Variable,
    state: FmiState,
    standard: Standard,
) -> Result<(), NotSettable> {
    let name = v.name;
    match (v.causality, state) {
        (Causality::Output, _) => Err(NotSettable::Output { name }),
        (Causality::Local, _) => Err(NotSettable::Local {
            name,
            setter: standard.set_real_function(),
        }),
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
        (Causality::Parameter, FmiState::StepComplete | FmiState::EventMode) => {
            Err(NotSettable::FixedParameter {
                name,
                exit_initialization: standard.exit_initialization_function(),
            })
        }
        // FMI 2.0 section 3.2.3: tunable parameters change in event mode.
        (Causality::Parameter, FmiState::ContinuousTimeMode) => {
            Err(NotSettable::ParameterInContinuousTime { name })
        }
        (_, state) => Err(NotSettable::InState { name, state }),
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
            assert_eq!(
                check_settable(output, state, Standard::Fmi2),
                Err(NotSettable::Output { name: "y" })
            );
        }
        let e = check_settable(fixed, FmiState::StepComplete, Standard::Fmi2).unwrap_err();
        assert_eq!(
            e,
            NotSettable::FixedParameter {
                name: "rate",
                exit_initialization: Standard::Fmi2.exit_initialization_function()
            }
        );
        assert!(e.to_string().contains("rate is a fixed parameter"), "{e}");
        assert!(check_settable(tunable, FmiState::StepComplete, Standard::Fmi2).is_ok());
        assert!(check_settable(input, FmiState::StepComplete, Standard::Fmi2).is_ok());
        for state in [FmiState::Terminated, FmiState::Error] {
            assert!(check_settable(input, state, Standard::Fmi2).is_err());
        }
    }

    #[test]
    fn unknown_and_mistyped_references_are_named() {
        assert_eq!(
            lookup::<Counter>(9999).unwrap_err(),
            ArgumentError::UnknownValueReference(9999)
        );
        let e = lookup_typed::<Counter>(N, ValueType::Real)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("n (value reference 5)") && e.contains("Integer"),
            "{e}"
        );
    }
}
