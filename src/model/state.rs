//! The 18 continuous states of the model and where each one sits.
//!
//! Eq. 4 has 8 degrees of freedom; with speed an input the shaft angle φ_s
//! and the cage angle θ_c are integrated too (`docs/design/MODEL.md#shaft-and-cage-angles-as-states`), never
//! taken as ω t.
//! The resonators are stored relative to their pedestal, `r = y_r − y_p`:
//! r is a nanometre-sized difference of two micrometre-sized displacements,
//! and the error control must see it directly to resolve the resonance.

use nalgebra::SVector;

pub use super::state_layout::*;

/// The state vector: 8 displacements, 8 velocities, φ_s, θ_c.
pub type State = SVector<f64, STATE_COUNT>;

/// The initial state (`docs/design/MODEL.md#initial-state-and-start-up-transient`):
/// at rest, concentric, ball 1 at angle 0.
pub fn initial_state() -> State {
    State::zeros()
}
