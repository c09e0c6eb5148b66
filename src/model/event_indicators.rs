//! Event indicators for Model Exchange (FMI 2.0 section 3.1: state events
//! where an indicator z_j changes sign): continuous functions of the state
//! whose zero crossings are exactly the points where the co-simulation
//! solver ends a step ([`Model::next_defect_edge`]), so that a master's
//! integrator with root finding never carries a ball across a defect edge
//! or across the near-step of its contact force inside one step.
//!
//! Three indicators for each of the six possible defects (bearing 1
//! outer, bearing 1 inner, bearing 2 outer, bearing 2 inner, ball 0 of
//! bearing 1, ball 0 of bearing 2), always [`EVENT_INDICATOR_COUNT`] of
//! them; a defect of depth 0 gives the constant 1 for its three.
//!
//! * **Leading edge** `sin(N_b u/2)`, with u = θ_c − θ_d (outer race) or
//!   θ_c − φ_s − φ_i (inner race) unwrapped: zero exactly when some ball j
//!   sits on the leading edge, u + 2π j/N_b = 0 mod 2π (the lattice of
//!   `defect_edges`), with slope N_b/2 · du/dt there, smooth everywhere.
//! * **Trailing edge** `sin(N_b (u − φ_d)/2)`: the same for the trailing edge.
//! * **Contact** the contact deformation δ_j (Eqs. 1-2, both races' dips)
//!   of the ball over the defect, so zero where it loses or regains contact
//!   ([`EdgeCrossing::ContactSwitch`](super::EdgeCrossing::ContactSwitch)).
//!   Between two balls' passages it blends linearly from the deformation
//!   of the ball that left to that of the ball coming next; both ends
//!   have zero dip, so the indicator is continuous. It can change sign in
//!   that gap only when one of the two balls is loaded and the other is
//!   not (the defect near the edge of the load zone): a harmless extra
//!   event. For a defect at least as wide as the ball spacing (several
//!   balls over it at once) it follows the ball that entered last and
//!   jumps when the next one enters: piecewise continuous, as section 3.1
//!   allows.
//!
//! For the defect on ball 0 (`super::ball_defect`), with its spin phase
//! ψ = ψ₀ + k_ψ θ_0 unwrapped:
//!
//! * **Leading edge** `sin ψ`: zero when the defect starts facing a race
//!   (ψ ≡ 0 outer, ψ ≡ π inner: the lattice of spacing π);
//! * **Trailing edge** `sin(ψ − φ)`: zero when it stops facing it;
//! * **Contact** ball 0's deformation δ_0 with every dip: continuous (each
//!   dip is 0 at its edges), zero where the ball loses or regains contact
//!   over its defect, and also where ball 0 enters or leaves the load
//!   zone, twice a cage turn: a harmless extra event.

use super::angle::{floor, sin_cos};
use super::equations::{ActiveDefect, Model, Race};
use super::state::*;

pub use super::structure::{EVENT_INDICATOR_COUNT, INDICATORS_PER_DEFECT};

/// What an indicator marks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IndicatorKind {
    /// Some ball on the leading edge (an entry when the balls move forward
    /// over the defect, as over an outer-race one; an exit over an
    /// inner-race one, which the balls pass backwards).
    LeadingEdge,
    /// Some ball on the trailing edge.
    TrailingEdge,
    /// The ball over the defect loses or regains contact.
    Contact,
}

/// The defect slot (0: bearing 1 outer, 1: bearing 1 inner, 2: bearing 2
/// outer, 3: bearing 2 inner, 4: bearing 1 ball, 5: bearing 2 ball) and
/// kind of indicator `k`.
pub fn indicator_of(k: usize) -> (usize, IndicatorKind) {
    let kind = match k % INDICATORS_PER_DEFECT {
        0 => IndicatorKind::LeadingEdge,
        1 => IndicatorKind::TrailingEdge,
        _ => IndicatorKind::Contact,
    };
    (k / INDICATORS_PER_DEFECT, kind)
}

/// The slot of the defect on ball 0 of `bearing` in the indicator vector.
pub const fn ball_slot(bearing: usize) -> usize {
    4 + bearing
}

/// The slot of a race defect in the indicator vector.
fn slot(d: &ActiveDefect) -> usize {
    2 * d.bearing
        + match d.race {
            Race::Outer => 0,
            Race::Inner => 1,
        }
}

impl Model {
    /// The event indicators at state `y` (see the module documentation).
    pub fn event_indicators(&self, y: &State, z: &mut [f64; EVENT_INDICATOR_COUNT]) {
        z.fill(1.0);
        let n = self.balls.count() as f64;
        for d in self.active_defects() {
            let base = INDICATORS_PER_DEFECT * slot(d);
            // The balls sit at the (slipped) cage angle of their bearing.
            let cage = self.cage(y, d.bearing).angle;
            let unwrapped = match d.race {
                Race::Outer => cage - d.defect.angle_rad,
                Race::Inner => cage - y[SHAFT_ANGLE] - d.defect.angle_rad,
            };
            z[base] = (0.5 * n * unwrapped).sin();
            z[base + 1] = (0.5 * n * (unwrapped - d.defect.width_rad)).sin();
            z[base + 2] = self.contact_indicator(d, y);
        }
        for bearing in 0..2 {
            let Some(defect) = self.ball_defect(bearing) else {
                continue;
            };
            let base = INDICATORS_PER_DEFECT * ball_slot(bearing);
            let cage = self.cage(y, bearing).angle;
            let psi = self.spin_phase(defect, cage);
            z[base] = psi.sin();
            z[base + 1] = (psi - defect.width_rad).sin();
            let windows = self.defect_windows(y)[bearing];
            let relative = [
                y[ROTOR_X] - y[PEDESTAL_X[bearing]],
                y[ROTOR_Y] - y[PEDESTAL_Y[bearing]],
            ];
            let (s, c) = sin_cos(cage);
            z[base + 2] = relative[0] * c + relative[1] * s
                - self.params.bearing.clearance_m
                - windows[0].clearance(0)
                - windows[1].clearance(0)
                - self.ball_dip(bearing, cage);
        }
    }

    /// The contact indicator of defect `d`.
    fn contact_indicator(&self, d: &ActiveDefect, y: &State) -> f64 {
        let count = self.balls.count();
        let spacing = self.balls.spacing_rad();
        let cage = self.cage(y, d.bearing);
        let u = self.relative_motion(d, cage, y, 0.0, 0.0).angle;
        // Ball `last` sits at v = u mod spacing past the leading edge: the
        // one that entered last; ball `next` at v − spacing enters next.
        let q = floor(u / spacing);
        let v = (u - q * spacing).clamp(0.0, spacing);
        let last = (count - (q as usize).min(count - 1)) % count;
        let next = (last + count - 1) % count;
        let windows = self.defect_windows(y)[d.bearing];
        let deformation = |j: usize| {
            let i = d.bearing;
            let relative = [y[ROTOR_X] - y[PEDESTAL_X[i]], y[ROTOR_Y] - y[PEDESTAL_Y[i]]];
            let (s, c) = sin_cos(cage.angle);
            let (cj, sj) = self.balls.direction((c, s), j);
            let own = if j == 0 {
                self.ball_dip(i, cage.angle)
            } else {
                0.0
            };
            relative[0] * cj + relative[1] * sj
                - self.params.bearing.clearance_m
                - windows[0].clearance(j)
                - windows[1].clearance(j)
                - own
        };
        let width = d.defect.width_rad;
        if v < width || width >= spacing {
            return deformation(last);
        }
        let w = (v - width) / (spacing - width);
        (1.0 - w) * deformation(last) + w * deformation(next)
    }
}
