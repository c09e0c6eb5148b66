//! Diagnosis of a measured record: a test rig's signal with no scenario
//! behind it. The bearing's geometry and the shaft speed come from the
//! user; the speed as a constant, as a speed signal [rad/s] or as a
//! tachometer angle [rad] sampled with the signal. Nothing is dropped from
//! the start unless asked (the machine was running), and there is no
//! simulated defect-free twin: the decision rests on the envelope evidence
//! alone, or on a measured healthy `baseline` when one is given.

use std::f64::consts::{PI, TAU};

use bearing_rotor::model::{BearingGeometry, FaultFrequencies};

use crate::{
    analyse_orders_skipping, analyse_skipping, Analysis, OrderAnalysis, Record, Settings, Skip,
};

/// The bearing as far as its fault frequencies go.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// N_b.
    pub balls: usize,
    /// d_b [m].
    pub ball_diameter_m: f64,
    /// D_b [m].
    pub pitch_diameter_m: f64,
}

impl Geometry {
    /// Checks the geometry, naming the offending value with the command
    /// line's option names.
    pub fn checked(self) -> Result<Geometry, String> {
        if self.balls < 3 {
            return Err(format!(
                "--balls {}: a bearing has at least 3 balls",
                self.balls
            ));
        }
        for (name, value) in [
            ("--ball-diameter", self.ball_diameter_m),
            ("--pitch-diameter", self.pitch_diameter_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!(
                    "{name} {value}: must be a positive length in metres"
                ));
            }
        }
        if self.ball_diameter_m >= self.pitch_diameter_m {
            return Err(format!(
                "--ball-diameter {} must be smaller than --pitch-diameter {}",
                self.ball_diameter_m, self.pitch_diameter_m
            ));
        }
        if self.balls as f64 * self.ball_diameter_m >= PI * self.pitch_diameter_m {
            return Err(format!(
                "{} balls of {} m do not fit on a pitch circle of {} m",
                self.balls, self.ball_diameter_m, self.pitch_diameter_m
            ));
        }
        Ok(self)
    }

    /// As the model's geometry (the contact parameters do not enter the
    /// frequencies).
    pub fn bearing(&self) -> BearingGeometry {
        BearingGeometry {
            pitch_diameter_m: self.pitch_diameter_m,
            ball_diameter_m: self.ball_diameter_m,
            ball_count: self.balls,
            contact_stiffness: f64::NAN,
            clearance_m: f64::NAN,
        }
    }
}

/// How the shaft turned during the record.
#[derive(Debug, Clone, PartialEq)]
pub enum Speed {
    /// A constant speed [rad/s].
    Constant(f64),
    /// The speed at every sample [rad/s].
    Signal(Vec<f64>),
    /// The shaft angle at every sample [rad] (a tachometer).
    Angle(Vec<f64>),
}

impl Speed {
    /// Checks the speed against a record of `samples` samples, naming what
    /// is wrong.
    fn check(&self, samples: usize) -> Result<(), String> {
        let (what, values) = match self {
            Speed::Constant(w) => {
                return if w.is_finite() && *w != 0.0 {
                    Ok(())
                } else {
                    Err(format!(
                        "--speed {w}: the shaft must turn (a finite, non-zero rad/s)"
                    ))
                }
            }
            Speed::Signal(v) => ("the speed column", v),
            Speed::Angle(v) => ("the angle column", v),
        };
        if values.len() != samples {
            return Err(format!(
                "{what} has {} samples, the signal {samples}",
                values.len()
            ));
        }
        match values.iter().position(|v| !v.is_finite()) {
            Some(index) => Err(format!("{what} is NaN or infinite at sample {index}")),
            None => Ok(()),
        }
    }

    /// The mean speed over the record [rad/s], sampled at `rate_hz`.
    pub fn mean_rad_s(&self, rate_hz: f64) -> f64 {
        match self {
            Speed::Constant(w) => *w,
            Speed::Signal(v) => v.iter().sum::<f64>() / v.len() as f64,
            Speed::Angle(a) => (a[a.len() - 1] - a[0]) * rate_hz / (a.len() - 1).max(1) as f64,
        }
    }

    /// The shaft angle at every sample [rad]: the tachometer's, or the
    /// integral of the speed (trapezoidal), from 0.
    pub fn angle(&self, samples: usize, rate_hz: f64) -> Vec<f64> {
        match self {
            Speed::Constant(w) => (0..samples).map(|k| w * k as f64 / rate_hz).collect(),
            Speed::Angle(a) => a.clone(),
            Speed::Signal(v) => {
                let mut angle = Vec::with_capacity(v.len());
                let mut phi = 0.0;
                angle.push(phi);
                for pair in v.windows(2) {
                    phi += 0.5 * (pair[0] + pair[1]) / rate_hz;
                    angle.push(phi);
                }
                angle
            }
        }
    }
}

/// What to drop from a measured record's start: the given seconds, or
/// nothing.
fn measured_skip(settings: &Settings) -> Skip {
    settings.skip_s.map_or_else(Skip::measured, Skip::given)
}

/// The fault frequencies of `geometry` at the record's mean speed.
pub fn frequencies(geometry: &Geometry, speed: &Speed, rate_hz: f64) -> FaultFrequencies {
    FaultFrequencies::new(&geometry.bearing(), speed.mean_rad_s(rate_hz))
}

/// Diagnoses a measured `record` at the mean speed of `speed` (use
/// [`diagnose_measured_orders`] when the speed changes during the record).
pub fn diagnose_measured(
    record: &Record,
    speed: &Speed,
    geometry: &Geometry,
    baseline: Option<&Record>,
    settings: &Settings,
) -> Result<Analysis, String> {
    let geometry = geometry.checked()?;
    speed.check(record.samples.len())?;
    let f = frequencies(&geometry, speed, record.sample_rate_hz);
    analyse_skipping(record, baseline, &f, settings, measured_skip(settings))
        .map_err(|e| e.to_string())
}

/// Order-analyses a measured `record` with the shaft angle of `speed`.
pub fn diagnose_measured_orders(
    record: &Record,
    speed: &Speed,
    geometry: &Geometry,
    baseline: Option<&Record>,
    settings: &Settings,
) -> Result<OrderAnalysis, String> {
    let geometry = geometry.checked()?;
    speed.check(record.samples.len())?;
    let angle = speed.angle(record.samples.len(), record.sample_rate_hz);
    analyse_orders_skipping(
        record,
        &angle,
        baseline,
        &geometry.bearing(),
        settings,
        measured_skip(settings),
    )
    .map_err(|e| e.to_string())
}

/// The revolutions of `speed` over a record of `samples` samples.
pub fn revolutions(speed: &Speed, samples: usize, rate_hz: f64) -> f64 {
    let angle = speed.angle(samples, rate_hz);
    (angle[angle.len() - 1] - angle[0]).abs() / TAU
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table1() -> Geometry {
        Geometry {
            balls: 8,
            ball_diameter_m: 0.0072,
            pitch_diameter_m: 0.0449,
        }
    }

    #[test]
    fn a_bad_geometry_is_named() {
        for (g, words) in [
            (
                Geometry {
                    balls: 2,
                    ..table1()
                },
                "--balls 2",
            ),
            (
                Geometry {
                    ball_diameter_m: -1.0,
                    ..table1()
                },
                "--ball-diameter -1",
            ),
            (
                Geometry {
                    ball_diameter_m: 0.05,
                    ..table1()
                },
                "smaller than --pitch-diameter",
            ),
            (
                Geometry {
                    balls: 40,
                    ..table1()
                },
                "do not fit",
            ),
        ] {
            let e = g.checked().unwrap_err();
            assert!(e.contains(words), "{e}");
        }
        assert!(table1().checked().is_ok());
    }

    #[test]
    fn speed_and_angle_agree() {
        let rate = 1000.0;
        let speed = Speed::Signal(vec![20.0; 1001]);
        assert!((speed.mean_rad_s(rate) - 20.0).abs() < 1e-12);
        let angle = speed.angle(1001, rate);
        assert!((angle[1000] - 20.0).abs() < 1e-9);
        let tachometer = Speed::Angle(angle);
        assert!((tachometer.mean_rad_s(rate) - 20.0).abs() < 1e-9);
        let f = frequencies(&table1(), &Speed::Constant(20.0), rate);
        // At 20 rad/s: f_s = 3.183, f_o = 10.691, f_i = 14.774 Hz.
        assert!((f.outer_race_hz - 10.691).abs() < 5e-4);
        assert!(Speed::Constant(0.0).check(10).is_err());
        assert!(Speed::Signal(vec![1.0; 9])
            .check(10)
            .unwrap_err()
            .contains("9 samples"));
    }
}
