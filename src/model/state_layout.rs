//! Where each of the 18 continuous states sits in the state vector, with
//! no dependency at all, so that `build.rs` can include this file to
//! generate the Model Exchange part of modelDescription.xml (state and
//! derivative variables, their dependencies) from the same definition.
//! The states' names are the variable table's (`variables::STATE_NAMES`).

/// Number of continuous states.
pub const STATE_COUNT: usize = 18;

/// Rotor displacement x_s [m].
pub const ROTOR_X: usize = 0;
/// Rotor displacement y_s [m].
pub const ROTOR_Y: usize = 1;
/// Pedestal i displacement x_pi [m] (i = 0, 1 for bearings 1, 2).
pub const PEDESTAL_X: [usize; 2] = [2, 5];
/// Pedestal i displacement y_pi [m].
pub const PEDESTAL_Y: [usize; 2] = [3, 6];
/// Resonator i deflection r_i = y_ri − y_pi [m].
pub const RESONATOR_DEFLECTION: [usize; 2] = [4, 7];
/// Offset from a displacement to its velocity.
pub const VELOCITY: usize = 8;
/// Shaft angle φ_s [rad], unwrapped.
pub const SHAFT_ANGLE: usize = 16;
/// Cage angle θ_c [rad], unwrapped; ball 1 sits at θ_c.
pub const CAGE_ANGLE: usize = 17;
