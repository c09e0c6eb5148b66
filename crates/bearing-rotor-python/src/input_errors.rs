//! The diagnosis's refused inputs as Python exceptions, named by the
//! keyword arguments of `bearing_rotor.diagnose` and `.frequencies`.

use bearing_rotor_diagnosis::{Field, InputError};
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

/// How the constant speed was given, so that a refusal names it so.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpeedGiven {
    /// `speed=` [rad/s].
    RadPerSecond,
    /// `rpm=`.
    Rpm(f64),
}

/// The keyword argument of a field.
pub fn keyword(field: Field) -> &'static str {
    match field {
        Field::Balls => "balls",
        Field::BallDiameter => "ball_diameter",
        Field::PitchDiameter => "pitch_diameter",
        Field::ContactAngle => "contact_angle",
        Field::Speed | Field::SpeedSignal => "speed",
        Field::ShaftAngle => "shaft_angle",
        Field::Baseline => "baseline",
    }
}

/// A ValueError naming the keyword and the value as it was given
/// (degrees for the contact angle, rpm for `rpm=`).
pub fn input_error(e: &InputError, speed: SpeedGiven) -> PyErr {
    let problem = &e.problem;
    PyValueError::new_err(match (e.field, speed) {
        (Field::Speed, SpeedGiven::Rpm(rpm)) => {
            format!("rpm={rpm} ({:.4} rad/s): {problem}", e.value)
        }
        (Field::ContactAngle, _) => {
            format!("contact_angle={}: {problem}", e.value.to_degrees())
        }
        (Field::SpeedSignal | Field::ShaftAngle | Field::Baseline, _) => {
            format!("{}: {problem}", keyword(e.field))
        }
        (field, _) => format!("{}={}: {problem}", keyword(field), e.value),
    })
}
