//! The options that describe a bearing and a constant shaft speed when no
//! scenario does: `frequencies` without a scenario and `diagnose` of a
//! measured record take the same ones (each command flattens them under a
//! help heading of its own), so they are declared, documented and read
//! into the diagnosis's types once.

use std::f64::consts::TAU;

use bearing_rotor_diagnosis::Geometry;

/// The bearing's geometry and a constant shaft speed.
#[derive(clap::Args)]
pub struct BearingOptions {
    /// The number of balls.
    #[arg(long, value_name = "N")]
    pub balls: Option<usize>,
    /// The ball diameter [m].
    #[arg(long, value_name = "M")]
    pub ball_diameter: Option<f64>,
    /// The pitch diameter [m].
    #[arg(long, value_name = "M")]
    pub pitch_diameter: Option<f64>,
    /// The contact angle [degrees] (default 0, deep-groove ball bearings;
    /// angular-contact and spherical roller bearings have their own), used
    /// in every fault frequency.
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub contact_angle: Option<f64>,
    /// A constant shaft speed [rad/s].
    #[arg(
        long,
        value_name = "RAD_S",
        allow_negative_numbers = true,
        conflicts_with = "rpm"
    )]
    pub speed: Option<f64>,
    /// A constant shaft speed [rpm].
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub rpm: Option<f64>,
}

impl BearingOptions {
    /// The constant speed given by `--speed` or `--rpm` [rad/s].
    pub fn speed_rad_s(&self) -> Option<f64> {
        self.speed.or(self.rpm.map(|rpm| rpm * TAU / 60.0))
    }

    /// The geometry as given, not yet checked; an option not given is 0
    /// (the check names it), the contact angle 0°.
    pub fn geometry(&self) -> Geometry {
        Geometry {
            balls: self.balls.unwrap_or_default(),
            ball_diameter_m: self.ball_diameter.unwrap_or_default(),
            pitch_diameter_m: self.pitch_diameter.unwrap_or_default(),
            contact_angle_rad: self.contact_angle_deg().to_radians(),
        }
    }

    /// The contact angle as given [degrees] (0 when not given).
    pub fn contact_angle_deg(&self) -> f64 {
        self.contact_angle.unwrap_or(0.0)
    }

    /// The geometry options not given, as `--flag VALUE_NAME`.
    pub fn missing_geometry(&self) -> Vec<&'static str> {
        [
            ("--balls N", self.balls.is_none()),
            ("--ball-diameter M", self.ball_diameter.is_none()),
            ("--pitch-diameter M", self.pitch_diameter.is_none()),
        ]
        .into_iter()
        .filter_map(|(name, absent)| absent.then_some(name))
        .collect()
    }

    /// The options given, by flag.
    pub fn given(&self) -> Vec<&'static str> {
        [
            ("--balls", self.balls.is_some()),
            ("--ball-diameter", self.ball_diameter.is_some()),
            ("--pitch-diameter", self.pitch_diameter.is_some()),
            ("--contact-angle", self.contact_angle.is_some()),
            ("--speed", self.speed.is_some()),
            ("--rpm", self.rpm.is_some()),
        ]
        .into_iter()
        .filter_map(|(name, set)| set.then_some(name))
        .collect()
    }

    /// The speed option as given (`--speed 3` or `--rpm 1797`), for a
    /// message about it.
    pub fn speed_as_given(&self) -> String {
        match (self.speed, self.rpm) {
            (Some(w), _) => format!("--speed {w}"),
            (None, rpm) => format!("--rpm {}", rpm.unwrap_or_default()),
        }
    }
}
