//! Which states and inputs each state derivative and each output depends
//! on: the structure of the right-hand side of Eq. 4 (with the contact
//! forces of Eqs. 1-3), whatever the parameter values. `build.rs` includes
//! this file to write `ModelStructure/Derivatives` and `…/Outputs` of
//! modelDescription.xml (FMI 2.0 section 2.2.8); a test checks that every
//! non-zero of the exact Jacobian lies inside these patterns.
//!
//! No dependency beyond [`super::state_layout`], so that the build script
//! can use it.

use super::state_layout::*;

/// Event indicators per possible defect: leading edge, trailing edge, contact
/// (`model::event_indicators`).
pub const INDICATORS_PER_DEFECT: usize = 3;
/// The defects that can exist: two races and a ball in each bearing.
pub const DEFECT_SLOTS: usize = 6;
/// Number of event indicators (`numberOfEventIndicators`): three for each
/// of the six possible defects (two races and ball 0 of two bearings).
pub const EVENT_INDICATOR_COUNT: usize = DEFECT_SLOTS * INDICATORS_PER_DEFECT;

/// Dependencies as bit sets: bit k of `states` is state k, bit m of
/// `inputs` is input m in the order shaft.speed, load.Fx, load.Fy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dependencies {
    pub states: u32,
    pub inputs: u8,
}

/// The input bits.
pub const INPUT_SPEED: u8 = 1;
pub const INPUT_FORCE_X: u8 = 2;
pub const INPUT_FORCE_Y: u8 = 4;

const fn bit(k: usize) -> u32 {
    1 << k
}

impl Dependencies {
    const NONE: Dependencies = Dependencies {
        states: 0,
        inputs: 0,
    };

    const fn with_states(self, states: u32) -> Dependencies {
        Dependencies {
            states: self.states | states,
            inputs: self.inputs,
        }
    }

    const fn with_inputs(self, inputs: u8) -> Dependencies {
        Dependencies {
            states: self.states,
            inputs: self.inputs | inputs,
        }
    }

    /// Whether state k is among the dependencies.
    pub const fn has_state(self, k: usize) -> bool {
        self.states & bit(k) != 0
    }

    /// The states depended on, ascending.
    pub fn state_indices(self) -> impl Iterator<Item = usize> {
        (0..STATE_COUNT).filter(move |&k| self.has_state(k))
    }
}

/// F_b of bearing i (Eqs. 1-3): the rotor and pedestal i displacements,
/// the cage angle (ball directions, outer defect) and the shaft angle
/// (inner defect position θ_d = φ_s + φ_i).
pub const fn bearing_force(i: usize) -> Dependencies {
    Dependencies::NONE.with_states(
        bit(ROTOR_X)
            | bit(ROTOR_Y)
            | bit(PEDESTAL_X[i])
            | bit(PEDESTAL_Y[i])
            | bit(CAGE_ANGLE)
            | bit(SHAFT_ANGLE),
    )
}

/// Row `row` of dy/dt = f(t, y, u).
pub const fn derivative(row: usize) -> Dependencies {
    if row < VELOCITY {
        // dx/dt = v.
        return Dependencies::NONE.with_states(bit(row + VELOCITY));
    }
    if row == SHAFT_ANGLE || row == CAGE_ANGLE {
        // dφ_s/dt = ω_s, dθ_c/dt = ω_bc/ω_s · ω_s.
        return Dependencies::NONE.with_inputs(INPUT_SPEED);
    }
    let position = row - VELOCITY;
    if position == ROTOR_X || position == ROTOR_Y {
        // m_s a = unbalance(φ_s, ω_s) + m_s g + F_ext − c_s v − k_s x − F_b1 − F_b2.
        let force = if position == ROTOR_X {
            INPUT_FORCE_X
        } else {
            INPUT_FORCE_Y
        };
        return bearing_force(0)
            .with_states(bearing_force(1).states | bit(row))
            .with_inputs(INPUT_SPEED | force);
    }
    let mut i = 0;
    while i < 2 {
        if position == PEDESTAL_X[i] {
            return bearing_force(i).with_states(bit(row));
        }
        if position == PEDESTAL_Y[i] {
            // The resonator spring-damper acts on the pedestal.
            return bearing_force(i).with_states(
                bit(row) | bit(RESONATOR_DEFLECTION[i]) | bit(RESONATOR_DEFLECTION[i] + VELOCITY),
            );
        }
        if position == RESONATOR_DEFLECTION[i] {
            // r̈ = ÿ_r − ÿ_p.
            return derivative(PEDESTAL_Y[i] + VELOCITY);
        }
        i += 1;
    }
    panic!("row is below STATE_COUNT")
}

/// The output of the variable table named `name`, if it is one of the
/// model's outputs (`crate::model::Outputs`).
pub fn output(name: &str) -> Option<Dependencies> {
    let (group, rest) = name.split_once('.')?;
    let i = match group.chars().last()? {
        '1' => Some(0),
        '2' => Some(1),
        _ => None,
    };
    Some(match (group.trim_end_matches(['1', '2']), rest, i) {
        ("pedestal", "ax", Some(i)) => derivative(PEDESTAL_X[i] + VELOCITY),
        ("pedestal", "ay", Some(i)) => derivative(PEDESTAL_Y[i] + VELOCITY),
        // ÿ_r = −(k_r r + c_r ṙ)/m_r.
        ("resonator", "ay", Some(i)) => Dependencies::NONE
            .with_states(bit(RESONATOR_DEFLECTION[i]) | bit(RESONATOR_DEFLECTION[i] + VELOCITY)),
        ("bearing", "Fx" | "Fy", Some(i)) => bearing_force(i),
        ("rotor", "x", None) => Dependencies::NONE.with_states(bit(ROTOR_X)),
        ("rotor", "y", None) => Dependencies::NONE.with_states(bit(ROTOR_Y)),
        ("shaft", "angle", None) => Dependencies::NONE.with_states(bit(SHAFT_ANGLE)),
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_follow_eq_4() {
        assert_eq!(
            derivative(ROTOR_X).state_indices().collect::<Vec<_>>(),
            [ROTOR_X + VELOCITY]
        );
        let rotor_ay = derivative(ROTOR_Y + VELOCITY);
        assert!(rotor_ay.has_state(PEDESTAL_Y[1]) && rotor_ay.has_state(ROTOR_Y + VELOCITY));
        assert!(!rotor_ay.has_state(ROTOR_X + VELOCITY));
        assert_eq!(rotor_ay.inputs, INPUT_SPEED | INPUT_FORCE_Y);
        let resonator = derivative(RESONATOR_DEFLECTION[1] + VELOCITY);
        assert!(
            resonator.has_state(RESONATOR_DEFLECTION[1]) && !resonator.has_state(PEDESTAL_X[0])
        );
        assert_eq!(derivative(CAGE_ANGLE).states, 0);
        assert_eq!(output("bearing2.Fy"), Some(bearing_force(1)));
        assert_eq!(output("resonator1.ay").unwrap().state_indices().count(), 2);
        assert_eq!(output("rotor.x").unwrap().states, 1 << ROTOR_X);
        assert_eq!(output("bearing3.Fx"), None);
        assert_eq!(output("nope"), None);
    }
}
