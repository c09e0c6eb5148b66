//! The rows of a model's variable table as the FMI layer sees them. Each
//! model generates its table (`VARIABLES`) from its `variables.json` with
//! `fmu-build`; these are the types of its entries.

use std::fmt;

/// An FMI value reference.
pub type ValueReference = u32;

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
    Discrete,
}

/// One row of the variable table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// The FMI name (`bearing1.outer.depth`); scenario files use it too.
    pub name: &'static str,
    pub value_reference: ValueReference,
    pub value_type: ValueType,
    pub causality: Causality,
    pub variability: Variability,
    /// Start value (Integer variables hold an integral number here).
    pub start: Option<f64>,
    /// Inclusive lower bound, as in the modelDescription.
    pub min: Option<f64>,
    /// Inclusive upper bound, as in the modelDescription.
    pub max: Option<f64>,
    /// The value must be strictly above zero (a mass, a stiffness); the
    /// modelDescription can only say `min="0"`.
    pub strictly_positive: bool,
    pub unit: &'static str,
    pub description: &'static str,
    /// For a continuous state (Model Exchange): its position in the
    /// model's state vector.
    pub state: Option<usize>,
    /// For a state derivative `der(x)`: the state-vector position of x.
    pub derivative_of: Option<usize>,
}

impl Variable {
    /// Checks a value against the bounds of this variable: finite, within
    /// `[min, max]`, above zero where required, integral for Integers.
    /// The error names the variable, the value and the bound it breaks.
    pub fn check_value(&self, value: f64) -> Result<(), ValueError> {
        let name = self.name;
        if !value.is_finite() {
            return Err(ValueError::NotFinite { name, value });
        }
        if self.value_type == ValueType::Integer && value.fract() != 0.0 {
            return Err(ValueError::NotInteger { name, value });
        }
        if self.strictly_positive && value <= 0.0 {
            return Err(ValueError::NotPositive { name, value });
        }
        if let Some(min) = self.min {
            if value < min {
                return Err(ValueError::BelowMin { name, value, min });
            }
        }
        if let Some(max) = self.max {
            if value > max {
                return Err(ValueError::AboveMax { name, value, max });
            }
        }
        Ok(())
    }
}

/// Why [`Variable::check_value`] refused a value: each case names the
/// variable and the value, and the bound it breaks. Display phrases it for
/// a user (`bearing1.outer.depth must be >= 0, got -1`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ValueError {
    /// NaN or infinite.
    NotFinite { name: &'static str, value: f64 },
    /// An Integer variable given a number with a fractional part.
    NotInteger { name: &'static str, value: f64 },
    /// Zero or negative where the variable must be strictly positive.
    NotPositive { name: &'static str, value: f64 },
    /// Below the variable's `min`.
    BelowMin {
        name: &'static str,
        value: f64,
        min: f64,
    },
    /// Above the variable's `max`.
    AboveMax {
        name: &'static str,
        value: f64,
        max: f64,
    },
}

impl ValueError {
    /// The name of the variable the value was for.
    pub fn name(&self) -> &'static str {
        match *self {
            ValueError::NotFinite { name, .. }
            | ValueError::NotInteger { name, .. }
            | ValueError::NotPositive { name, .. }
            | ValueError::BelowMin { name, .. }
            | ValueError::AboveMax { name, .. } => name,
        }
    }

    /// The value that was refused.
    pub fn value(&self) -> f64 {
        match *self {
            ValueError::NotFinite { value, .. }
            | ValueError::NotInteger { value, .. }
            | ValueError::NotPositive { value, .. }
            | ValueError::BelowMin { value, .. }
            | ValueError::AboveMax { value, .. } => value,
        }
    }
}

impl fmt::Display for ValueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ValueError::NotFinite { name, value } => {
                write!(f, "{name} must be a finite number, got {value}")
            }
            ValueError::NotInteger { name, value } => {
                write!(f, "{name} must be an integer, got {value}")
            }
            ValueError::NotPositive { name, value } => write!(f, "{name} must be > 0, got {value}"),
            ValueError::BelowMin { name, value, min } => {
                write!(f, "{name} must be >= {min}, got {value}")
            }
            ValueError::AboveMax { name, value, max } => {
                write!(f, "{name} must be <= {max}, got {value}")
            }
        }
    }
}

impl std::error::Error for ValueError {}

/// The value reference of `time`, the independent variable that FMI 3.0
/// requires (section 2.4.7) and the table does not hold: 0, which no table
/// row may use.
pub const FMI3_TIME_VALUE_REFERENCE: ValueReference = 0;

/// The value reference of the Float64 array `eventIndicators` that FMI 3.0
/// declares the event indicators with (section 2.4.8, `EventIndicator`):
/// the one after the table's highest.
pub fn fmi3_event_indicators_value_reference(
    table_value_references: impl IntoIterator<Item = ValueReference>,
) -> ValueReference {
    table_value_references.into_iter().max().unwrap_or(0) + 1
}

/// The variable of `vr` in `table`, if any.
pub fn by_value_reference(
    table: &'static [Variable],
    vr: ValueReference,
) -> Option<&'static Variable> {
    table.iter().find(|v| v.value_reference == vr)
}

/// The variable of `vr` in `table` through `index`, the position of each
/// value reference in the table (u16::MAX for none) that `fmu-build`
/// generates as `VALUE_REFERENCE_INDEX`; by a scan when it is empty.
#[inline]
pub fn by_value_reference_indexed(
    table: &'static [Variable],
    index: &[u16],
    vr: ValueReference,
) -> Option<&'static Variable> {
    if index.is_empty() {
        return by_value_reference(table, vr);
    }
    let position = *index.get(vr as usize)?;
    table.get(position as usize)
}

/// The variable called `name` in `table`, if any.
pub fn by_name(table: &'static [Variable], name: &str) -> Option<&'static Variable> {
    table.iter().find(|v| v.name == name)
}

/// Brings in the variable table that the model's build script generated
/// with `fmu-build` (`$OUT_DIR/variables.rs`: the value-reference constants
/// and `VARIABLES`), the variable types, and the look-ups
/// `by_value_reference` and `by_name` over that table. Every FMU crate of
/// the workspace calls it once, in its `variables` module.
#[macro_export]
macro_rules! variable_table {
    () => {
        pub use $crate::variables::{
            Causality, ValueError, ValueReference, ValueType, Variability, Variable,
        };

        /// The generated part: constants and the table.
        mod generated {
            // The table stores bounds such as π as the literal the JSON holds.
            #![allow(clippy::approx_constant)]
            use super::{Causality, ValueReference, ValueType, Variability, Variable};
            include!(concat!(env!("OUT_DIR"), "/variables.rs"));
        }
        pub use generated::*;

        /// The variable with this value reference, if any.
        pub fn by_value_reference(vr: ValueReference) -> Option<&'static Variable> {
            $crate::variables::by_value_reference_indexed(VARIABLES, VALUE_REFERENCE_INDEX, vr)
        }

        /// The variable with this name, if any.
        pub fn by_name(name: &str) -> Option<&'static Variable> {
            $crate::variables::by_name(VARIABLES, name)
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEPTH: Variable = Variable {
        name: "depth",
        value_reference: 1,
        value_type: ValueType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        start: Some(0.0),
        min: Some(0.0),
        max: Some(2.0),
        strictly_positive: false,
        unit: "m",
        description: "",
        state: None,
        derivative_of: None,
    };

    #[test]
    fn each_refusal_names_the_variable_the_value_and_the_bound() {
        assert_eq!(DEPTH.check_value(1.0), Ok(()));
        let e = DEPTH.check_value(-1.0).unwrap_err();
        assert_eq!(
            e,
            ValueError::BelowMin {
                name: "depth",
                value: -1.0,
                min: 0.0
            }
        );
        assert_eq!((e.name(), e.value()), ("depth", -1.0));
        assert_eq!(e.to_string(), "depth must be >= 0, got -1");
        assert_eq!(
            DEPTH.check_value(3.0).unwrap_err().to_string(),
            "depth must be <= 2, got 3"
        );
        assert!(matches!(
            DEPTH.check_value(f64::NAN),
            Err(ValueError::NotFinite { name: "depth", .. })
        ));
        let teeth = Variable {
            value_type: ValueType::Integer,
            strictly_positive: true,
            min: None,
            ..DEPTH
        };
        assert_eq!(
            teeth.check_value(1.5).unwrap_err().to_string(),
            "depth must be an integer, got 1.5"
        );
        assert_eq!(
            teeth.check_value(0.0).unwrap_err(),
            ValueError::NotPositive {
                name: "depth",
                value: 0.0
            }
        );
    }
}
