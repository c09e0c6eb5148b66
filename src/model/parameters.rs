//! The physical parameters of the rotor-bearing system (Table 1 of the paper).
//!
//! Values enter through the variable table (`modelDescription/variables.json`),
//! whose start values are Table 1; this module only says what they mean and
//! checks that a set of them describes a physical system.

use std::f64::consts::PI;

/// The rigid rotor and what acts on it (Eq. 4, first two rows).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotor {
    /// m_s [kg].
    pub mass_kg: f64,
    /// c_s [N s/m], to ground.
    pub damping: f64,
    /// Stiffness to ground [N/m]; Table 1 lists 1e6 but Eq. 4 has none,
    /// default 0 (`docs/design/MODEL.md#rotor-stiffness-to-ground`).
    pub stiffness: f64,
    /// Unbalance mass m_u [kg].
    pub unbalance_mass_kg: f64,
    /// Unbalance eccentricity e_u [m].
    pub unbalance_eccentricity_m: f64,
    /// Gravity vector acting on the rotor [m/s²]; y is up.
    pub gravity: [f64; 2],
}

/// The geometry and contact law shared by both bearings (Eqs. 1-3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BearingGeometry {
    /// D_b [m].
    pub pitch_diameter_m: f64,
    /// d_b [m].
    pub ball_diameter_m: f64,
    /// N_b.
    pub ball_count: usize,
    /// K_c [N/m^1.5] in Q = K_c δ^1.5.
    pub contact_stiffness: f64,
    /// Radial clearance c_r [m] (Eq. 1); negative is preload.
    pub clearance_m: f64,
}

/// A pedestal (outer race housing) with its resonator (Eq. 4, rows 3-5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Support {
    pub pedestal_mass_kg: f64,
    pub pedestal_stiffness: f64,
    pub pedestal_damping: f64,
    pub resonator_mass_kg: f64,
    pub resonator_stiffness: f64,
    pub resonator_damping: f64,
}

/// A localized raceway defect modelled as a half-sine dip (Eq. 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Defect {
    /// h [m]; 0 means no defect.
    pub depth_m: f64,
    /// φ_d [rad], the angular width.
    pub width_rad: f64,
    /// θ_d [rad] of the leading edge: fixed frame for the outer race, shaft
    /// frame at t = 0 (φ_i) for the inner race.
    pub angle_rad: f64,
}

impl Defect {
    /// Whether the defect exists at all.
    pub fn is_present(&self) -> bool {
        self.depth_m > 0.0
    }
}

/// Both defects of one bearing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RaceDefects {
    pub outer: Defect,
    pub inner: Defect,
}

/// Random cage slip (not in the paper, which assumes pure rolling; see
/// [`super::slip`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slip {
    /// σ: rms deviation of each ball pass from the pure-rolling lattice, as
    /// a fraction of the ball-pass period; 0 is the paper's pure rolling.
    pub relative_rms: f64,
    /// Seed of the pass-by-pass jitter.
    pub seed: u64,
}

/// How the balls roll, beyond the paper's pure rolling at contact angle 0
/// (`docs/design/MODEL.md#cage-lag-and-contact-angle`): both change the cage
/// speed and the balls' spin, hence every characteristic frequency, and
/// nothing else.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollingKinematics {
    /// λ: the cage and the balls' spin run at (1 − λ) times pure rolling.
    pub cage_lag: f64,
    /// α [rad]: d_b/D_b enters the rolling speeds as d_b cos α / D_b.
    pub contact_angle_rad: f64,
}

impl RollingKinematics {
    /// The paper's kinematics: pure rolling, radial contact.
    pub const PURE_ROLLING: RollingKinematics = RollingKinematics {
        cage_lag: 0.0,
        contact_angle_rad: 0.0,
    };
}

/// Everything that defines the system, for bearings 1 and 2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    pub rotor: Rotor,
    pub bearing: BearingGeometry,
    pub supports: [Support; 2],
    pub defects: [RaceDefects; 2],
    /// The defect on ball 0 of each bearing (`super::ball_defect`); its
    /// `angle_rad` is the spin phase ψ₀ at t = 0.
    pub ball_defects: [Defect; 2],
    pub slip: Slip,
    pub kinematics: RollingKinematics,
}

/// The largest ball count the model accepts (sizes the fixed per-ball arrays).
pub const MAX_BALLS: usize = 64;

/// The largest cage lag the model accepts.
pub const MAX_CAGE_LAG: f64 = 0.05;

/// The largest contact angle the model accepts [rad] (45°: a deep-groove
/// or angular-contact ball bearing; beyond it the radial contact law of
/// Eqs. 1-3 no longer describes the bearing).
pub const MAX_CONTACT_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_4;

/// A parameter set that does not describe a physical system.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterError {
    /// The variable name, as in the variable table (`bearing.ballDiameter`).
    pub name: &'static str,
    pub value: f64,
    /// What the value must satisfy ("must be a finite number > 0").
    pub reason: &'static str,
}

impl std::fmt::Display for ParameterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} = {}: {}", self.name, self.value, self.reason)
    }
}

impl std::error::Error for ParameterError {}

impl Parameters {
    /// Checks the relations between parameters that single-value bounds
    /// cannot express. Bounds of single values are checked by the variable
    /// table when a value is set; this is repeated here for the numbers the
    /// equations divide by, so that a `Parameters` built in code is safe too.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let err = |name: &'static str, value: f64, reason: &'static str| {
            Err(ParameterError {
                name,
                value,
                reason,
            })
        };
        let finite_positive = [
            ("rotor.mass", self.rotor.mass_kg),
            ("bearing.pitchDiameter", self.bearing.pitch_diameter_m),
            ("bearing.ballDiameter", self.bearing.ball_diameter_m),
            ("bearing.contactStiffness", self.bearing.contact_stiffness),
        ];
        for (name, value) in finite_positive {
            if !(value.is_finite() && value > 0.0) {
                return err(name, value, "must be a finite number > 0");
            }
        }
        if self.bearing.ball_diameter_m >= self.bearing.pitch_diameter_m {
            return err(
                "bearing.ballDiameter",
                self.bearing.ball_diameter_m,
                "must be smaller than bearing.pitchDiameter",
            );
        }
        let n = self.bearing.ball_count;
        if !(3..=MAX_BALLS).contains(&n) {
            return err("bearing.ballCount", n as f64, "must be between 3 and 64");
        }
        // Balls must fit on the pitch circle: N d_b < π D_b.
        if n as f64 * self.bearing.ball_diameter_m >= PI * self.bearing.pitch_diameter_m {
            return err(
                "bearing.ballCount",
                n as f64,
                "balls do not fit on the pitch circle (N_b d_b must be below pi D_b)",
            );
        }
        let lag = self.kinematics.cage_lag;
        if !(lag.is_finite() && (0.0..=MAX_CAGE_LAG).contains(&lag)) {
            return err(
                "bearing.cageLag",
                lag,
                "must be between 0 and 0.05 (the fraction by which the cage runs slower than pure rolling)",
            );
        }
        let alpha = self.kinematics.contact_angle_rad;
        if !(alpha.is_finite() && (0.0..=MAX_CONTACT_ANGLE_RAD).contains(&alpha)) {
            return err(
                "bearing.contactAngle",
                alpha,
                "must be between 0 and pi/4 rad",
            );
        }
        const BALL_NAMES: [[&str; 3]; 2] = [
            [
                "bearing1.ball.depth",
                "bearing1.ball.width",
                "bearing1.ball.angle",
            ],
            [
                "bearing2.ball.depth",
                "bearing2.ball.width",
                "bearing2.ball.angle",
            ],
        ];
        for (defect, [depth, width, angle]) in self.ball_defects.iter().zip(BALL_NAMES) {
            if !(defect.depth_m.is_finite() && defect.depth_m >= 0.0) {
                return err(depth, defect.depth_m, "must be a finite number >= 0");
            }
            // A dip reaching the ball's centre leaves no ball to roll on.
            if defect.depth_m >= 0.5 * self.bearing.ball_diameter_m {
                return err(
                    depth,
                    defect.depth_m,
                    "must be smaller than the ball radius (bearing.ballDiameter / 2)",
                );
            }
            if !(defect.width_rad.is_finite()
                && defect.width_rad > 0.0
                && defect.width_rad <= std::f64::consts::PI)
            {
                return err(
                    width,
                    defect.width_rad,
                    "must be > 0 and at most pi (the windows facing the two races must not overlap)",
                );
            }
            if !defect.angle_rad.is_finite() {
                return err(angle, defect.angle_rad, "must be a finite number");
            }
        }
        let slip = self.slip.relative_rms;
        if !(slip.is_finite() && (0.0..=super::slip::MAX_SLIP).contains(&slip)) {
            return err(
                "bearing.slip",
                slip,
                "must be between 0 and 0.1 (the cage must keep turning forward)",
            );
        }
        const SUPPORT_NAMES: [[&str; 6]; 2] = [
            [
                "pedestal1.mass",
                "pedestal1.stiffness",
                "pedestal1.damping",
                "resonator1.mass",
                "resonator1.stiffness",
                "resonator1.damping",
            ],
            [
                "pedestal2.mass",
                "pedestal2.stiffness",
                "pedestal2.damping",
                "resonator2.mass",
                "resonator2.stiffness",
                "resonator2.damping",
            ],
        ];
        for (support, names) in self.supports.iter().zip(SUPPORT_NAMES) {
            let values = [
                support.pedestal_mass_kg,
                support.pedestal_stiffness,
                support.pedestal_damping,
                support.resonator_mass_kg,
                support.resonator_stiffness,
                support.resonator_damping,
            ];
            for (i, (value, name)) in values.into_iter().zip(names).enumerate() {
                let is_damping = i % 3 == 2;
                let ok = value.is_finite()
                    && if is_damping {
                        value >= 0.0
                    } else {
                        value > 0.0
                    };
                if !ok {
                    return err(
                        name,
                        value,
                        if is_damping {
                            "must be >= 0"
                        } else {
                            "must be > 0"
                        },
                    );
                }
            }
        }
        Ok(())
    }
}
