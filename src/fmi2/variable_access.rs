//! Which variable may be set in which state (FMI 2.0 section 4.2.4, the
//! table of the co-simulation calling sequence, `fmi2SetXXX` rows, and
//! section 2.2.7 on causality and variability).

use super::state_machine::FmiState;
use crate::variables::{self as var, Causality, ValueReference, ValueType, Variability, Variable};

/// The variable of `vr`, or the message naming the unknown reference.
pub fn lookup(vr: ValueReference) -> Result<&'static Variable, String> {
    var::by_value_reference(vr).ok_or_else(|| format!("unknown value reference {vr}"))
}

/// The variable of `vr` if it has the type of the call.
pub fn lookup_typed(vr: ValueReference, call_type: ValueType) -> Result<&'static Variable, String> {
    let v = lookup(vr)?;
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
/// * before and during initialization: parameters and inputs (all of them
///   have `initial="exact"`);
/// * between steps: inputs and tunable parameters only.
pub fn check_settable(v: &Variable, state: FmiState) -> Result<(), String> {
    match (v.causality, state) {
        (Causality::Output, _) => Err(format!("{} is an output and cannot be set", v.name)),
        (Causality::Local, _) => Err(format!(
            "{} is a continuous state or state derivative and cannot be set with fmi2SetReal",
            v.name
        )),
        (_, FmiState::Instantiated | FmiState::InitializationMode) => Ok(()),
        (Causality::Input, FmiState::StepComplete) => Ok(()),
        (Causality::Parameter, FmiState::StepComplete) if v.variability == Variability::Tunable => {
            Ok(())
        }
        (Causality::Parameter, FmiState::StepComplete) => Err(format!(
            "{} is a fixed parameter and can only be set before fmi2ExitInitializationMode",
            v.name
        )),
        (_, other) => Err(format!("{} cannot be set in state {other:?}", v.name)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settability_follows_causality_and_variability() {
        let fixed = var::by_name("rotor.mass").unwrap();
        let tunable = var::by_name("bearing1.outer.depth").unwrap();
        let input = var::by_name("shaft.speed").unwrap();
        let output = var::by_name("resonator1.ay").unwrap();
        for state in [FmiState::Instantiated, FmiState::InitializationMode] {
            assert!(check_settable(fixed, state).is_ok());
            assert!(check_settable(tunable, state).is_ok());
            assert!(check_settable(input, state).is_ok());
            assert!(check_settable(output, state)
                .unwrap_err()
                .contains("resonator1.ay"));
        }
        let e = check_settable(fixed, FmiState::StepComplete).unwrap_err();
        assert!(e.contains("rotor.mass") && e.contains("fixed"), "{e}");
        assert!(check_settable(tunable, FmiState::StepComplete).is_ok());
        assert!(check_settable(input, FmiState::StepComplete).is_ok());
    }

    #[test]
    fn unknown_and_mistyped_references_are_named() {
        assert!(lookup(9999).unwrap_err().contains("9999"));
        let e = lookup_typed(var::BEARING_BALL_COUNT, ValueType::Real).unwrap_err();
        assert!(
            e.contains("bearing.ballCount") && e.contains("Integer"),
            "{e}"
        );
    }
}
