//! The exact Jacobian of the right-hand side of Eq. 4 with respect to the
//! 18 states and the three inputs, for `fmi2GetDirectionalDerivative`.
//!
//! The contact forces are where it is not trivial. With Eq. 1-2
//! δ_j = r·e_j − c_r − Σ_races h sin(π u_j/φ_d) and Eq. 3
//! F_b = Σ_j Q(δ_j) e_j, Q = K_c δ^{3/2} (δ > 0), e_j = (cos θ_j, sin θ_j),
//! r the rotor displacement relative to the pedestal:
//!
//! * ∂F_b/∂r = Σ_j Q′(δ_j) e_j e_jᵀ with Q′ = (3/2) K_c δ^{1/2} (0 for δ ≤ 0);
//! * ∂F_b/∂θ_c = Σ_j [Q′(δ_j) ∂δ_j/∂θ_c e_j + Q(δ_j) e_j⊥], e_j⊥ = (−sin θ_j, cos θ_j),
//!   ∂δ_j/∂θ_c = r·e_j⊥ − Σ_races (π h/φ_d) cos(π u_j/φ_d) over the balls inside;
//! * ∂F_b/∂φ_s = Σ_j Q′(δ_j) (π h/φ_d) cos(π u_j/φ_d) e_j for an inner-race
//!   defect (u_j = θ_j − φ_s − φ_i);
//! * a defect on ball 0 (`super::ball_defect`) adds its dip to δ_0, and
//!   −k_ψ (π h/φ) cos(π u/φ) to ∂δ_0/∂θ_c, its spin phase being
//!   ψ = ψ₀ + k_ψ θ_0.
//!
//! The unbalance force m_u e_u (ω² cos φ_s + α sin φ_s, ω² sin φ_s − α cos φ_s)
//! (`docs/design/MODEL.md#unbalance-force-under-varying-speed`) gives the φ_s and ω_s columns. The dip's slope jumps at the
//! defect edges and Q′ is not differentiable at δ = 0: there the one-sided
//! value of the side the right-hand side evaluates is returned.

use nalgebra::SMatrix;

use super::angle::{sin_cos, wrap_to_turn};
use super::equations::{Inputs, Model, Race};
use super::state::*;

/// The input columns: ω_s, F_x, F_y.
pub const INPUT_COUNT: usize = 3;

/// ∂f/∂y, ∂f/∂u and ∂F_b/∂y at one point.
#[derive(Debug, Clone, PartialEq)]
pub struct Jacobian {
    /// ∂f_i/∂y_k.
    pub states: SMatrix<f64, STATE_COUNT, STATE_COUNT>,
    /// ∂f_i/∂u_m, u = (ω_s, F_x, F_y).
    pub inputs: SMatrix<f64, STATE_COUNT, INPUT_COUNT>,
    /// ∂F_b/∂y_k, rows bearing 1 x, bearing 1 y, bearing 2 x, bearing 2 y.
    pub bearing_forces: SMatrix<f64, 4, STATE_COUNT>,
}

/// Derivatives of one bearing's force (Eq. 3): ∂F/∂r (2×2), ∂F/∂θ_c, ∂F/∂φ_s.
struct ForceDerivatives {
    by_relative: [[f64; 2]; 2],
    by_cage: [f64; 2],
    by_shaft: [f64; 2],
}

impl Model {
    /// The exact Jacobian of [`Model::derivatives`] at (t, y, inputs).
    pub fn jacobian(&self, t: f64, y: &State, inputs: &Inputs) -> Jacobian {
        let p = &self.params;
        let mut j = Jacobian {
            states: SMatrix::zeros(),
            inputs: SMatrix::zeros(),
            bearing_forces: SMatrix::zeros(),
        };
        let forces = [0, 1].map(|i| self.force_derivatives(y, i));
        for (i, f) in forces.iter().enumerate() {
            for axis in 0..2 {
                let row = 2 * i + axis;
                j.bearing_forces[(row, ROTOR_X)] = f.by_relative[axis][0];
                j.bearing_forces[(row, ROTOR_Y)] = f.by_relative[axis][1];
                j.bearing_forces[(row, PEDESTAL_X[i])] = -f.by_relative[axis][0];
                j.bearing_forces[(row, PEDESTAL_Y[i])] = -f.by_relative[axis][1];
                j.bearing_forces[(row, CAGE_ANGLE)] = f.by_cage[axis];
                j.bearing_forces[(row, SHAFT_ANGLE)] = f.by_shaft[axis];
            }
        }
        for k in 0..VELOCITY {
            j.states[(k, k + VELOCITY)] = 1.0;
        }
        // Rotor (Eq. 4, rows of x_s and y_s).
        let rotor = &p.rotor;
        let speed = inputs.speed_at(t);
        let alpha = inputs.speed_rate;
        let (sin_phi, cos_phi) = sin_cos(y[SHAFT_ANGLE]);
        let u = self.unbalance;
        let by_phi = [
            u * (-speed * speed * sin_phi + alpha * cos_phi),
            u * (speed * speed * cos_phi + alpha * sin_phi),
        ];
        let by_speed = [2.0 * u * speed * cos_phi, 2.0 * u * speed * sin_phi];
        for (axis, &position) in [ROTOR_X, ROTOR_Y].iter().enumerate() {
            let row = position + VELOCITY;
            for k in 0..STATE_COUNT {
                j.states[(row, k)] = -(j.bearing_forces[(axis, k)]
                    + j.bearing_forces[(2 + axis, k)])
                    / rotor.mass_kg;
            }
            j.states[(row, position)] -= rotor.stiffness / rotor.mass_kg;
            j.states[(row, row)] -= rotor.damping / rotor.mass_kg;
            j.states[(row, SHAFT_ANGLE)] += by_phi[axis] / rotor.mass_kg;
            j.inputs[(row, 0)] = by_speed[axis] / rotor.mass_kg;
            j.inputs[(row, 1 + axis)] = 1.0 / rotor.mass_kg;
        }
        // Pedestals and resonators.
        for (i, s) in p.supports.iter().enumerate() {
            let (x, yp, r) = (PEDESTAL_X[i], PEDESTAL_Y[i], RESONATOR_DEFLECTION[i]);
            for (axis, position) in [x, yp].into_iter().enumerate() {
                let row = position + VELOCITY;
                for k in 0..STATE_COUNT {
                    j.states[(row, k)] = j.bearing_forces[(2 * i + axis, k)] / s.pedestal_mass_kg;
                }
                j.states[(row, position)] -= s.pedestal_stiffness / s.pedestal_mass_kg;
                j.states[(row, row)] -= s.pedestal_damping / s.pedestal_mass_kg;
            }
            let ay = yp + VELOCITY;
            j.states[(ay, r)] += s.resonator_stiffness / s.pedestal_mass_kg;
            j.states[(ay, r + VELOCITY)] += s.resonator_damping / s.pedestal_mass_kg;
            // r̈ = −(k_r r + c_r ṙ)/m_r − ÿ_p.
            let rr = r + VELOCITY;
            for k in 0..STATE_COUNT {
                j.states[(rr, k)] = -j.states[(ay, k)];
            }
            j.states[(rr, r)] -= s.resonator_stiffness / s.resonator_mass_kg;
            j.states[(rr, rr)] -= s.resonator_damping / s.resonator_mass_kg;
        }
        j.inputs[(SHAFT_ANGLE, 0)] = 1.0;
        j.inputs[(CAGE_ANGLE, 0)] = self.cage_ratio;
        j
    }

    /// The derivatives of bearing `i`'s force, ball by ball.
    fn force_derivatives(&self, y: &State, i: usize) -> ForceDerivatives {
        let geometry = &self.params.bearing;
        let relative = [y[ROTOR_X] - y[PEDESTAL_X[i]], y[ROTOR_Y] - y[PEDESTAL_Y[i]]];
        // With slip the balls sit at the slipped cage angle, whose rate
        // against θ_c is `cage.slope`.
        let cage = self.cage(y, i);
        let (s, c) = sin_cos(cage.angle);
        let windows = self.defect_windows(y)[i];
        let (ball_dip, ball_dip_slope) = match self.ball_defect(i) {
            Some(d) => {
                let (dip, by_psi) = super::ball_defect::dip(d, self.spin_phase(d, cage.angle));
                (dip, by_psi * self.spin_ratio())
            }
            None => (0.0, 0.0),
        };
        let mut out = ForceDerivatives {
            by_relative: [[0.0; 2]; 2],
            by_cage: [0.0; 2],
            by_shaft: [0.0; 2],
        };
        for ball in 0..self.balls.count() {
            let (cj, sj) = self.balls.direction((c, s), ball);
            let own = if ball == 0 { ball_dip } else { 0.0 };
            let deformation = relative[0] * cj + relative[1] * sj
                - geometry.clearance_m
                - windows[0].clearance(ball)
                - windows[1].clearance(ball)
                - own;
            if deformation <= 0.0 {
                continue;
            }
            let root = deformation.sqrt();
            let q = geometry.contact_stiffness * deformation * root;
            let slope = 1.5 * geometry.contact_stiffness * root;
            // d(dip)/du of each race's defect over this ball, 0 elsewhere.
            let (mut dip_outer, mut dip_inner) = (0.0, 0.0);
            for d in self.active_defects().iter().filter(|d| d.bearing == i) {
                let u = wrap_to_turn(
                    self.relative_motion(d, cage, y, 0.0, 0.0).angle
                        + ball as f64 * self.balls.spacing_rad(),
                );
                let inside = match d.race {
                    Race::Outer => windows[0].contains(ball),
                    Race::Inner => windows[1].contains(ball),
                };
                if inside && u < d.defect.width_rad {
                    let k = std::f64::consts::PI / d.defect.width_rad;
                    let dip_slope = d.defect.depth_m * k * (k * u).cos();
                    match d.race {
                        Race::Outer => dip_outer = dip_slope,
                        Race::Inner => dip_inner = dip_slope,
                    }
                }
            }
            let e = [cj, sj];
            let e_perp = [-sj, cj];
            let own_slope = if ball == 0 { ball_dip_slope } else { 0.0 };
            let by_cage = relative[0] * e_perp[0] + relative[1] * e_perp[1]
                - dip_outer
                - dip_inner
                - own_slope;
            for a in 0..2 {
                for b in 0..2 {
                    out.by_relative[a][b] += slope * e[a] * e[b];
                }
                out.by_cage[a] += cage.slope * (slope * by_cage * e[a] + q * e_perp[a]);
                out.by_shaft[a] += slope * dip_inner * e[a];
            }
        }
        out
    }
}
