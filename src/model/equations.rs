//! The equations of motion (Eq. 4) with the contact forces of Eqs. 1-3.

use std::f64::consts::TAU;

use super::angle::{sin_cos, wrap_to_turn};
use super::ball_defect::{self, spin_per_cage_angle, FACE_SPACING};
use super::ball_set::{with_defects, BallSet, DefectWindow};
use super::contact::{hertz_force, BallLoads};
use super::defect_edges::{
    contact_switch_angles, first_crossing_time, next_edge, EdgeCrossing, RelativeMotion,
};
use super::kinematics::cage_speed_ratio_with;
use super::parameters::{Defect, ParameterError, Parameters, MAX_BALLS};
use super::slip::{CageSlip, SlippedCage};
use super::state::*;

/// What the environment imposes over one communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// ω_s at `reference_time` [rad/s].
    pub speed_rad_s: f64,
    /// α = dω_s/dt [rad/s²]; 0 when the speed is held over the step.
    pub speed_rate: f64,
    /// The time at which the speed equals `speed_rad_s` and the force
    /// equals `force_n` [s].
    pub reference_time: f64,
    /// External radial force on the rotor (x, y) at `reference_time` [N].
    pub force_n: [f64; 2],
    /// dF/dt of the external force (x, y) [N/s]; 0 holds it over the step.
    pub force_rate: [f64; 2],
}

impl Inputs {
    /// A constant speed and load.
    pub fn held(speed_rad_s: f64, force_n: [f64; 2]) -> Self {
        Inputs {
            speed_rad_s,
            speed_rate: 0.0,
            reference_time: 0.0,
            force_n,
            force_rate: [0.0; 2],
        }
    }

    /// ω_s(t).
    #[inline]
    pub fn speed_at(&self, t: f64) -> f64 {
        self.speed_rad_s + self.speed_rate * (t - self.reference_time)
    }

    /// The external force (x, y) at t [N]: `force_n` ramped at `force_rate`.
    #[inline]
    pub fn force_at(&self, t: f64) -> [f64; 2] {
        let dt = t - self.reference_time;
        let ramp = |force: f64, rate: f64| {
            // A held force is returned as set, not as `F + 0 * dt`.
            if rate == 0.0 {
                force
            } else {
                force + rate * dt
            }
        };
        [
            ramp(self.force_n[0], self.force_rate[0]),
            ramp(self.force_n[1], self.force_rate[1]),
        ]
    }
}

/// Which race a defect is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Race {
    /// Fixed with the pedestal: θ_d constant.
    Outer,
    /// Turning with the shaft: θ_d = φ_s + φ_i.
    Inner,
}

/// A present defect, with where it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActiveDefect {
    /// 0 for bearing 1, 1 for bearing 2.
    pub bearing: usize,
    pub race: Race,
    pub defect: Defect,
}

/// The forces of Eq. 3 for both bearings, (F_bx, F_by) each [N].
pub type BearingForces = [[f64; 2]; 2];

/// The model's outputs at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// (ẍ_pi, ÿ_pi) [m/s²].
    pub pedestal_acceleration: [[f64; 2]; 2],
    /// ÿ_ri, absolute [m/s²].
    pub resonator_acceleration: [f64; 2],
    /// (F_bxi, F_byi) [N], Eq. 3.
    pub bearing_force: BearingForces,
    /// (x_s, y_s) [m].
    pub rotor_position: [f64; 2],
    /// φ_s [rad], unwrapped.
    pub shaft_angle: f64,
}

/// A validated parameter set with the quantities derived from it, ready to
/// evaluate the right-hand side. Built once per parameter change; evaluating
/// it allocates nothing.
#[derive(Debug, Clone)]
pub struct Model {
    pub(super) params: Parameters,
    pub(super) cage_ratio: f64,
    pub(super) balls: BallSet,
    defects: [ActiveDefect; 4],
    defect_count: usize,
    /// Whether bearing i has a defect: a healthy bearing's force needs no
    /// defect windows.
    defective: [bool; 2],
    /// m_u e_u [kg m].
    pub(super) unbalance: f64,
    /// Random cage slip (inactive by default: pure rolling, the paper).
    slip: CageSlip,
    /// The defect on ball 0 of each bearing, if present.
    ball_defects: [Option<Defect>; 2],
    /// dψ/dθ of the balls' spin phase against their angle.
    spin_ratio: f64,
}

impl Model {
    /// Validates the parameters and derives what the equations need.
    pub fn new(params: Parameters) -> Result<Self, ParameterError> {
        params.validate()?;
        let mut defects = [ActiveDefect {
            bearing: 0,
            race: Race::Outer,
            defect: Defect {
                depth_m: 0.0,
                width_rad: 1.0,
                angle_rad: 0.0,
            },
        }; 4];
        let mut defect_count = 0;
        for (bearing, races) in params.defects.iter().enumerate() {
            for (race, defect) in [(Race::Outer, races.outer), (Race::Inner, races.inner)] {
                if defect.is_present() {
                    defects[defect_count] = ActiveDefect {
                        bearing,
                        race,
                        defect,
                    };
                    defect_count += 1;
                }
            }
        }
        let ball_defects = params.ball_defects.map(|d| d.is_present().then_some(d));
        let defective = [0, 1].map(|i| {
            defects[..defect_count].iter().any(|d| d.bearing == i) || ball_defects[i].is_some()
        });
        Ok(Model {
            params,
            cage_ratio: cage_speed_ratio_with(&params.bearing, &params.kinematics),
            balls: BallSet::new(params.bearing.ball_count),
            defects,
            defect_count,
            defective,
            unbalance: params.rotor.unbalance_mass_kg * params.rotor.unbalance_eccentricity_m,
            slip: CageSlip::new(
                params.slip.relative_rms,
                params.slip.seed,
                params.bearing.ball_count,
            ),
            ball_defects,
            spin_ratio: spin_per_cage_angle(
                params.bearing.ball_diameter_m,
                params.bearing.pitch_diameter_m,
                params.kinematics.contact_angle_rad,
            ),
        })
    }

    /// The parameters this model was built from.
    pub fn parameters(&self) -> &Parameters {
        &self.params
    }

    /// The balls' angular pattern in the cage (the same for both bearings),
    /// derived from the parameters' ball count.
    pub fn balls(&self) -> &BallSet {
        &self.balls
    }

    /// ω_bc / ω_s.
    pub fn cage_speed_ratio(&self) -> f64 {
        self.cage_ratio
    }

    /// The defects that exist (depth > 0).
    pub fn active_defects(&self) -> &[ActiveDefect] {
        &self.defects[..self.defect_count]
    }

    /// The defect on ball 0 of `bearing` (0 or 1), if there is one.
    pub fn ball_defect(&self, bearing: usize) -> Option<&Defect> {
        self.ball_defects[bearing].as_ref()
    }

    /// dψ/dθ: the balls' spin phase per unit of their angle (ω_b/ω_c).
    pub fn spin_ratio(&self) -> f64 {
        self.spin_ratio
    }

    /// The spin phase ψ = ψ₀ + k_ψ θ_0 of `defect` on ball 0, whose angle
    /// (the cage angle its balls sit at) is `ball_angle`, unwrapped.
    #[inline]
    pub(super) fn spin_phase(&self, defect: &Defect, ball_angle: f64) -> f64 {
        defect.angle_rad + self.spin_ratio * ball_angle
    }

    /// The spin phase of the ball defect of `bearing` at state y, if any.
    pub fn ball_spin_phase(&self, y: &State, bearing: usize) -> Option<f64> {
        let defect = self.ball_defects[bearing]?;
        Some(self.spin_phase(&defect, self.cage(y, bearing).angle))
    }

    /// Which race the ball defect of `bearing` faces at state y, if it is
    /// over one.
    pub fn ball_defect_face(&self, y: &State, bearing: usize) -> Option<ball_defect::Face> {
        let defect = self.ball_defects[bearing]?;
        let psi = self.spin_phase(&defect, self.cage(y, bearing).angle);
        ball_defect::face_at(&defect, psi).map(|(face, _)| face)
    }

    /// The extra clearance of ball 0 of `bearing` from its own defect, for
    /// its balls at `ball_angle` (0 without a ball defect).
    #[inline]
    pub(super) fn ball_dip(&self, bearing: usize, ball_angle: f64) -> f64 {
        match &self.ball_defects[bearing] {
            Some(defect) => ball_defect::dip(defect, self.spin_phase(defect, ball_angle)).0,
            None => 0.0,
        }
    }

    /// The cage of `bearing` at state y: θ_c, or θ_c plus its slip.
    #[inline(always)]
    pub(super) fn cage(&self, y: &State, bearing: usize) -> SlippedCage {
        if self.slip.is_active() {
            self.slip.at(bearing, y[CAGE_ANGLE])
        } else {
            SlippedCage {
                angle: y[CAGE_ANGLE],
                slope: 1.0,
            }
        }
    }

    /// (cos, sin) of both bearings' cage angles at state y.
    #[inline]
    fn cage_directions(&self, y: &State) -> [(f64, f64); 2] {
        if self.slip.is_active() {
            [0, 1].map(|i| {
                let (s, c) = sin_cos(self.cage(y, i).angle);
                (c, s)
            })
        } else {
            let (s, c) = sin_cos(y[CAGE_ANGLE]);
            [(c, s); 2]
        }
    }

    /// Ball 0's angle past the leading edge of `d`, in [0, 2π), and its
    /// rate and acceleration, all relative to the race carrying the defect,
    /// for the balls at `cage`.
    #[inline]
    pub(super) fn relative_motion(
        &self,
        d: &ActiveDefect,
        cage: SlippedCage,
        y: &State,
        speed: f64,
        speed_rate: f64,
    ) -> RelativeMotion {
        // dθ/dt of the slipped cage is its slope times ω_bc (exact for slope 1).
        let cage_ratio = cage.slope * self.cage_ratio;
        let (angle, ratio) = match d.race {
            Race::Outer => (cage.angle - d.defect.angle_rad, cage_ratio),
            Race::Inner => (
                cage.angle - y[SHAFT_ANGLE] - d.defect.angle_rad,
                cage_ratio - 1.0,
            ),
        };
        RelativeMotion {
            angle: wrap_to_turn(angle),
            rate: ratio * speed,
            acceleration: ratio * speed_rate,
        }
    }

    /// The balls over each bearing's defects (outer, inner) at state y.
    #[inline]
    pub(super) fn defect_windows(&self, y: &State) -> [[DefectWindow; 2]; 2] {
        [0, 1].map(|bearing| self.bearing_defect_windows(y, bearing))
    }

    /// The balls over one bearing's defects (outer, inner) at state y.
    #[inline]
    fn bearing_defect_windows(&self, y: &State, bearing: usize) -> [DefectWindow; 2] {
        let mut windows = [DefectWindow::EMPTY; 2];
        for d in self
            .active_defects()
            .iter()
            .filter(|d| d.bearing == bearing)
        {
            let slot = match d.race {
                Race::Outer => 0,
                Race::Inner => 1,
            };
            let angle = self
                .relative_motion(d, self.cage(y, d.bearing), y, 0.0, 0.0)
                .angle;
            windows[slot] = self.balls.window(&d.defect, angle);
        }
        windows
    }

    /// F_b of both bearings (Eqs. 1-3): the force the rotor exerts on each
    /// pedestal through the balls.
    #[inline]
    pub fn bearing_forces(&self, y: &State) -> BearingForces {
        let cages = self.cage_directions(y);
        let relative =
            [0, 1].map(|i| [y[ROTOR_X] - y[PEDESTAL_X[i]], y[ROTOR_Y] - y[PEDESTAL_Y[i]]]);
        let healthy = self
            .balls
            .restoring_forces(&self.params.bearing, cages, relative);
        // A bearing is defective through a race defect or its ball defect:
        // a ball defect alone must reach the forces too.
        if !self.defective.iter().any(|&d| d) {
            return healthy;
        }
        let mut forces = healthy;
        for (i, force) in forces.iter_mut().enumerate() {
            // A healthy bearing's windows are empty, and with_defects would
            // return its healthy force unchanged.
            if self.defective[i] {
                let ball_dip = if self.ball_defects[i].is_some() {
                    self.ball_dip(i, self.cage(y, i).angle)
                } else {
                    0.0
                };
                *force = with_defects(
                    healthy[i],
                    &self.balls,
                    &self.params.bearing,
                    cages[i],
                    relative[i],
                    &self.bearing_defect_windows(y, i),
                    ball_dip,
                );
            }
        }
        forces
    }

    /// The contact force of every ball of one bearing (0 or 1) and its angle.
    pub fn ball_loads(&self, y: &State, bearing: usize) -> BallLoads {
        let b = &self.params.bearing;
        let relative = [
            y[ROTOR_X] - y[PEDESTAL_X[bearing]],
            y[ROTOR_Y] - y[PEDESTAL_Y[bearing]],
        ];
        let cage = self.cage(y, bearing).angle;
        let (s, c) = sin_cos(cage);
        let windows = self.defect_windows(y)[bearing];
        let ball_dip = self.ball_dip(bearing, cage);
        let mut loads = BallLoads {
            force_n: [0.0; MAX_BALLS],
            angle_rad: [0.0; MAX_BALLS],
            count: b.ball_count,
        };
        for j in 0..b.ball_count {
            let (cj, sj) = self.balls.direction((c, s), j);
            let mut extra = windows[0].clearance(j) + windows[1].clearance(j);
            if j == 0 {
                extra += ball_dip;
            }
            let deformation = relative[0] * cj + relative[1] * sj - b.clearance_m - extra;
            loads.force_n[j] = hertz_force(b.contact_stiffness, deformation);
            loads.angle_rad[j] = wrap_to_turn(cage + j as f64 * self.balls.spacing_rad());
        }
        loads
    }

    /// The right-hand side dy/dt = f(t, y) of Eq. 4, with gravity, rotor
    /// stiffness, external load and the unbalance α term (`docs/design/MODEL.md#equations-of-motion`). Returns
    /// the bearing forces it used.
    #[inline]
    pub fn derivatives(&self, t: f64, y: &State, inputs: &Inputs, dy: &mut State) -> BearingForces {
        let p = &self.params;
        let force = self.bearing_forces(y);
        let speed = inputs.speed_at(t);
        let alpha = inputs.speed_rate;
        let unbalance = self.unbalance;
        let (sin_phi, cos_phi) = if unbalance != 0.0 {
            sin_cos(y[SHAFT_ANGLE])
        } else {
            (0.0, 0.0)
        };
        let rotor = &p.rotor;
        let external = inputs.force_at(t);
        let applied = [
            unbalance * (speed * speed * cos_phi + alpha * sin_phi)
                + rotor.mass_kg * rotor.gravity[0]
                + external[0],
            unbalance * (speed * speed * sin_phi - alpha * cos_phi)
                + rotor.mass_kg * rotor.gravity[1]
                + external[1],
        ];
        for (axis, &position) in [ROTOR_X, ROTOR_Y].iter().enumerate() {
            let v = y[position + VELOCITY];
            dy[position] = v;
            dy[position + VELOCITY] = (applied[axis]
                - rotor.damping * v
                - rotor.stiffness * y[position]
                - force[0][axis]
                - force[1][axis])
                / rotor.mass_kg;
        }
        for (i, support) in p.supports.iter().enumerate() {
            let (x, yp, r) = (PEDESTAL_X[i], PEDESTAL_Y[i], RESONATOR_DEFLECTION[i]);
            let (vx, vy, vr) = (y[x + VELOCITY], y[yp + VELOCITY], y[r + VELOCITY]);
            // Force of the resonator spring-damper on the pedestal: k_r r + c_r ṙ.
            let resonator_force =
                support.resonator_stiffness * y[r] + support.resonator_damping * vr;
            let ax =
                (force[i][0] - support.pedestal_damping * vx - support.pedestal_stiffness * y[x])
                    / support.pedestal_mass_kg;
            let ay =
                (force[i][1] - support.pedestal_damping * vy - support.pedestal_stiffness * y[yp]
                    + resonator_force)
                    / support.pedestal_mass_kg;
            // m_r ÿ_r = −(k_r r + c_r ṙ), and r̈ = ÿ_r − ÿ_p.
            let resonator_acceleration = -resonator_force / support.resonator_mass_kg;
            dy[x] = vx;
            dy[yp] = vy;
            dy[r] = vr;
            dy[x + VELOCITY] = ax;
            dy[yp + VELOCITY] = ay;
            dy[r + VELOCITY] = resonator_acceleration - ay;
        }
        dy[SHAFT_ANGLE] = speed;
        dy[CAGE_ANGLE] = self.cage_ratio * speed;
        force
    }

    /// The outputs at (t, y).
    pub fn outputs(&self, t: f64, y: &State, inputs: &Inputs) -> Outputs {
        let mut dy = State::zeros();
        self.derivatives(t, y, inputs, &mut dy);
        self.outputs_from_derivative(y, &dy)
    }

    /// The outputs at a point whose derivative `dy` = f(t, y) is known
    /// already (the integrator's last stage): no further evaluation. The
    /// bearing forces follow from the pedestal rows of Eq. 4,
    /// F_bx = m_p ẍ_p + c_p ẋ_p + k_p x_p and
    /// F_by = m_p ÿ_p + c_p ẏ_p + k_p y_p − (k_r r + c_r ṙ).
    pub fn outputs_from_derivative(&self, y: &State, dy: &State) -> Outputs {
        let mut out = Outputs::default();
        for (i, support) in self.params.supports.iter().enumerate() {
            let (x, yp, r) = (PEDESTAL_X[i], PEDESTAL_Y[i], RESONATOR_DEFLECTION[i]);
            let ax = dy[x + VELOCITY];
            let ay = dy[yp + VELOCITY];
            let resonator_force =
                support.resonator_stiffness * y[r] + support.resonator_damping * y[r + VELOCITY];
            out.pedestal_acceleration[i] = [ax, ay];
            out.resonator_acceleration[i] = -resonator_force / support.resonator_mass_kg;
            out.bearing_force[i] = [
                support.pedestal_mass_kg * ax
                    + support.pedestal_damping * y[x + VELOCITY]
                    + support.pedestal_stiffness * y[x],
                support.pedestal_mass_kg * ay
                    + support.pedestal_damping * y[yp + VELOCITY]
                    + support.pedestal_stiffness * y[yp]
                    - resonator_force,
            ];
        }
        out.rotor_position = [y[ROTOR_X], y[ROTOR_Y]];
        out.shaft_angle = y[SHAFT_ANGLE];
        out
    }

    /// The first time in (0, `horizon`] after `t` at which some ball reaches
    /// an edge of a defect, given the speed of `inputs`. Ball angles are
    /// known from the angle states and the speed, so this is exact, and the
    /// integrator can end a step on the edge instead of carrying a ball
    /// across a defect inside one step. An edge a ball sits on already
    /// (within rounding of the angle states) is not reported again.
    ///
    /// With cage slip the ball angles are linear in θ_c only inside one
    /// knot interval (see [`super::slip`]): the search stops at the next
    /// knot, which is reported as [`EdgeCrossing::SlipKnot`] when no edge
    /// comes first, so that the next step searches the next interval.
    pub fn next_defect_edge(
        &self,
        t: f64,
        y: &State,
        inputs: &Inputs,
        horizon: f64,
    ) -> Option<(f64, EdgeCrossing)> {
        let speed = inputs.speed_at(t);
        let angle_scale = y[CAGE_ANGLE].abs().max(y[SHAFT_ANGLE].abs()).max(TAU);
        let eps = 64.0 * f64::EPSILON * angle_scale;
        let mut horizon = horizon;
        let mut knot = None;
        let cages = if self.slip.is_active() {
            let theta = y[CAGE_ANGLE];
            let (w, a) = (self.cage_ratio * speed, self.cage_ratio * inputs.speed_rate);
            let forward = w > 0.0 || (w == 0.0 && a > 0.0);
            let k = self.slip.interval(theta, forward, eps);
            let spacing = self.slip.spacing();
            let ends = [(k + 1) as f64 * spacing - theta, k as f64 * spacing - theta];
            if let Some(tau) = ends
                .into_iter()
                .filter_map(|s| first_crossing_time(w, a, s))
                .reduce(f64::min)
            {
                if tau <= horizon {
                    horizon = tau;
                    knot = Some((tau, EdgeCrossing::SlipKnot));
                }
            }
            [0, 1].map(|i| self.slip.in_interval(i, theta, k))
        } else {
            [self.cage(y, 0); 2]
        };
        let mut best: Option<(f64, EdgeCrossing)> = None;
        for d in self.active_defects() {
            let cage = cages[d.bearing];
            let motion = self.relative_motion(d, cage, y, speed, inputs.speed_rate);
            let limit = best.map_or(horizon, |b| b.0);
            if let Some(edge) = next_edge(
                &motion,
                d.defect.width_rad,
                self.balls.spacing_rad(),
                eps,
                limit,
            ) {
                best = Some(edge);
            }
            let limit = best.map_or(horizon, |b| b.0);
            if let Some(tau) = self.next_contact_switch(d, cage.angle, &motion, y, eps, limit) {
                best = Some((tau, EdgeCrossing::ContactSwitch));
            }
        }
        for (bearing, defect) in self.ball_defects.iter().enumerate() {
            let Some(defect) = defect else { continue };
            let limit = best.map_or(horizon, |b| b.0);
            if let Some(edge) =
                self.next_ball_defect_edge(bearing, defect, cages[bearing], y, inputs, speed, limit)
            {
                best = Some(edge);
            }
        }
        best.or(knot)
    }

    /// The first time in (0, `horizon`] at which the defect on ball 0 of
    /// `bearing` starts or stops facing a race, or ball 0 loses or regains
    /// contact over it. ψ = ψ₀ + k_ψ θ_0 is linear in the ball's angle, so
    /// its motion over the step is the cage's times k_ψ, and its edges form
    /// the lattice of spacing π of [`super::ball_defect`].
    #[allow(clippy::too_many_arguments)]
    fn next_ball_defect_edge(
        &self,
        bearing: usize,
        defect: &Defect,
        cage: SlippedCage,
        y: &State,
        inputs: &Inputs,
        speed: f64,
        horizon: f64,
    ) -> Option<(f64, EdgeCrossing)> {
        let psi = self.spin_phase(defect, cage.angle);
        let ratio = self.spin_ratio * cage.slope * self.cage_ratio;
        let eps = 64.0 * f64::EPSILON * psi.abs().max(TAU);
        let motion = RelativeMotion {
            angle: wrap_to_turn(psi),
            rate: ratio * speed,
            acceleration: ratio * inputs.speed_rate,
        };
        let mut best = next_edge(&motion, defect.width_rad, FACE_SPACING, eps, horizon);
        let i = bearing;
        let relative = [y[ROTOR_X] - y[PEDESTAL_X[i]], y[ROTOR_Y] - y[PEDESTAL_Y[i]]];
        let (s, c) = sin_cos(cage.angle);
        let windows = self.bearing_defect_windows(y, bearing);
        let nominal = relative[0] * c + relative[1] * s
            - self.params.bearing.clearance_m
            - windows[0].clearance(0)
            - windows[1].clearance(0);
        let limit = best.map_or(horizon, |b| b.0);
        if let Some(tau) = ball_defect::next_contact_switch(defect, &motion, nominal, eps, limit) {
            best = Some((tau, EdgeCrossing::ContactSwitch));
        }
        best
    }

    /// The first time in (0, `horizon`] at which a loaded ball over defect
    /// `d` loses or regains contact (see [`EdgeCrossing::ContactSwitch`]).
    /// The deformation without the defect is taken at the present state: it
    /// changes by a negligible amount over the nanoseconds to the switch.
    fn next_contact_switch(
        &self,
        d: &ActiveDefect,
        cage_angle: f64,
        motion: &RelativeMotion,
        y: &State,
        eps: f64,
        horizon: f64,
    ) -> Option<f64> {
        let forward = motion.rate > 0.0 || (motion.rate == 0.0 && motion.acceleration > 0.0);
        // A step that ended on the edge a ball enters by (the leading edge
        // going forward, the trailing edge going backward, as balls pass an
        // inner-race defect) may leave the ball a rounding error short of
        // it, outside the defect: look at the balls as if a little further
        // on, so that the switch just past the edge is not stepped over,
        // and measure from their true angles.
        let spacing = self.balls.spacing_rad();
        let past_lattice = motion.angle - spacing * super::angle::floor(motion.angle / spacing);
        let past_trailing = past_lattice - d.defect.width_rad;
        let shift = if forward && spacing - past_lattice < eps {
            eps
        } else if !forward && (0.0..eps).contains(&past_trailing) {
            -eps
        } else {
            0.0
        };
        let window = self
            .balls
            .window(&d.defect, wrap_to_turn(motion.angle + shift));
        let mut inside = window.balls_with_angles().peekable();
        inside.peek()?;
        let geometry = &self.params.bearing;
        let i = d.bearing;
        let relative = [y[ROTOR_X] - y[PEDESTAL_X[i]], y[ROTOR_Y] - y[PEDESTAL_Y[i]]];
        let (s, c) = sin_cos(cage_angle);
        let mut best: Option<f64> = None;
        for (j, u) in inside {
            let u = u - shift;
            let (cj, sj) = self.balls.direction((c, s), j);
            let nominal = relative[0] * cj + relative[1] * sj - geometry.clearance_m;
            let Some((lost, regained)) =
                contact_switch_angles(nominal, d.defect.depth_m, d.defect.width_rad)
            else {
                continue;
            };
            if lost <= eps {
                // The switch coincides with the defect's edges, events already.
                continue;
            }
            // A switch closer than a millionth of the ramp, or than the
            // rounding of the angle states, is the one the ball sits on
            // already (the step just ended there).
            let passed = (1e-6 * lost).max(eps);
            let target = if forward {
                [lost, regained].into_iter().find(|&x| x - u > passed)
            } else {
                [regained, lost].into_iter().find(|&x| u - x > passed)
            };
            if let Some(tau) =
                target.and_then(|x| first_crossing_time(motion.rate, motion.acceleration, x - u))
            {
                if tau <= horizon && best.is_none_or(|b| tau < b) {
                    best = Some(tau);
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_force_ramps_from_the_reference_time_and_a_held_force_is_exact() {
        let mut inputs = Inputs::held(20.0, [-0.0, 7.0]);
        assert_eq!(inputs.force_at(5.0)[0].to_bits(), (-0.0f64).to_bits());
        inputs.reference_time = 1.0;
        inputs.force_rate = [0.0, -4.0];
        assert_eq!(inputs.force_at(1.0), [-0.0, 7.0]);
        assert_eq!(inputs.force_at(1.5), [-0.0, 5.0]);
    }
}
