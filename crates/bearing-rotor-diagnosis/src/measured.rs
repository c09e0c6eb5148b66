//! Diagnosis of a measured record: a test rig's signal with no scenario
//! behind it. The bearing's geometry comes from the caller, the shaft
//! speed with the record ([`Measurement::speed`]): a constant, a speed
//! signal [rad/s] or a tachometer angle [rad] sampled with the signal.
//! Nothing is dropped from the start unless asked (the machine was
//! running), and there is no simulated defect-free twin: the decision rests
//! on the envelope evidence alone, or on a measured healthy `baseline`
//! when one is given.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use bearing_rotor::model::{BearingGeometry, FaultFrequencies};
use thiserror::Error;

use crate::input_error::{Field, InputError, Problem};
use crate::measurement::{Measurement, Speed};
use crate::shaft_line::refined_speed;
use crate::{
    analyse_orders_skipping, analyse_skipping, Analysis, AnalysisError, OrderAnalysis, Record,
    Settings, Skip,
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
    /// α [rad]: 0 for a deep-groove ball bearing; angular-contact ball
    /// bearings and spherical roller bearings have one of their own.
    pub contact_angle_rad: f64,
}

impl Geometry {
    /// Checks the geometry, naming the offending field and value.
    pub fn checked(self) -> Result<Geometry, InputError> {
        if self.balls < 3 {
            return Err(InputError::new(
                Field::Balls,
                self.balls as f64,
                Problem::TooFewBalls,
            ));
        }
        for (field, value) in [
            (Field::BallDiameter, self.ball_diameter_m),
            (Field::PitchDiameter, self.pitch_diameter_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(InputError::new(field, value, Problem::NotPositiveLength));
            }
        }
        if self.ball_diameter_m >= self.pitch_diameter_m {
            return Err(InputError::new(
                Field::BallDiameter,
                self.ball_diameter_m,
                Problem::BallNotSmallerThanPitch {
                    pitch_diameter_m: self.pitch_diameter_m,
                },
            ));
        }
        if self.balls as f64 * self.ball_diameter_m >= PI * self.pitch_diameter_m {
            return Err(InputError::new(
                Field::PitchDiameter,
                self.pitch_diameter_m,
                Problem::BallsDoNotFit {
                    balls: self.balls,
                    ball_diameter_m: self.ball_diameter_m,
                },
            ));
        }
        let alpha = self.contact_angle_rad;
        if !(alpha.is_finite() && (0.0..FRAC_PI_2).contains(&alpha)) {
            return Err(InputError::new(
                Field::ContactAngle,
                alpha,
                Problem::ContactAngleOutOfRange,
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

    /// The fault frequencies at shaft speed `speed_rad_s`, with the
    /// contact angle.
    pub fn frequencies(&self, speed_rad_s: f64) -> FaultFrequencies {
        FaultFrequencies::with_contact_angle(&self.bearing(), speed_rad_s, self.contact_angle_rad)
    }
}

/// Why a measured record cannot be diagnosed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MeasuredError {
    /// A field the caller gave is refused.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The record has no speed: neither a constant nor a column.
    #[error(
        "the record has no shaft speed: give a constant speed, a speed signal or a shaft angle"
    )]
    NoSpeed,
    /// The analysis could not be done.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
}

/// What to drop from a measured record's start: the given seconds, or
/// nothing.
fn measured_skip(settings: &Settings) -> Skip {
    settings.skip_s.map_or_else(Skip::measured, Skip::given)
}

/// The record's speed, checked.
fn speed_of(measurement: &Measurement) -> Result<&Speed, MeasuredError> {
    let speed = measurement.speed.as_ref().ok_or(MeasuredError::NoSpeed)?;
    speed.check(measurement.record.samples.len())?;
    Ok(speed)
}

/// Refuses a speed whose fault frequencies the record cannot show: the
/// envelope's examined range (`settings.harmonics_examined` times the
/// larger ball-pass frequency) needs a band twice as wide below the
/// Nyquist frequency, and the cage frequency must be at least one
/// frequency bin (1/T). A speed given in rpm or in Hz where rad/s are
/// expected fails one of the two.
pub fn check_plausible(
    frequencies: &FaultFrequencies,
    speed: &Speed,
    record: &Record,
    settings: &Settings,
) -> Result<(), InputError> {
    let value = speed.mean_rad_s(record.sample_rate_hz);
    let nyquist_hz = 0.5 * record.sample_rate_hz;
    let highest_fault_hz = frequencies.outer_race_hz.max(frequencies.inner_race_hz);
    if 2.0 * settings.harmonics_examined * highest_fault_hz >= nyquist_hz {
        return Err(InputError::new(
            speed.field(),
            value,
            Problem::FaultsAboveNyquist {
                shaft_hz: frequencies.shaft_hz,
                highest_fault_hz,
                nyquist_hz,
            },
        ));
    }
    let resolution_hz = 1.0 / record.duration_s();
    if frequencies.cage_hz < resolution_hz {
        return Err(InputError::new(
            speed.field(),
            value,
            Problem::FaultsBelowResolution {
                shaft_hz: frequencies.shaft_hz,
                cage_hz: frequencies.cage_hz,
                resolution_hz,
            },
        ));
    }
    Ok(())
}

/// The fault frequencies of `geometry` at the record's speed: its mean, a
/// constant speed refined from the signal's shaft line when one stands out
/// close to it ([`refined_speed`]).
pub fn frequencies(geometry: &Geometry, speed: &Speed, record: &Record) -> FaultFrequencies {
    let mean = speed.mean_rad_s(record.sample_rate_hz);
    let speed_rad_s = match speed {
        Speed::Constant(w) => refined_speed(record, *w).unwrap_or(mean),
        _ => mean,
    };
    geometry.frequencies(speed_rad_s)
}

/// The baseline cut to the record's length, checked.
fn baseline_record(
    measurement: &Measurement,
    baseline: Option<&Measurement>,
) -> Result<Option<Record>, InputError> {
    baseline.map(|b| measurement.baseline_for(b)).transpose()
}

/// Diagnoses a measured record at the mean of its speed (use
/// [`diagnose_measured_orders`] when the speed changes during the record).
pub fn diagnose_measured(
    measurement: &Measurement,
    geometry: &Geometry,
    baseline: Option<&Measurement>,
    settings: &Settings,
) -> Result<Analysis, MeasuredError> {
    let geometry = geometry.checked()?;
    let speed = speed_of(measurement)?;
    let record = &measurement.record;
    let nominal = geometry.frequencies(speed.mean_rad_s(record.sample_rate_hz));
    check_plausible(&nominal, speed, record, settings)?;
    let f = frequencies(&geometry, speed, record);
    let baseline = baseline_record(measurement, baseline)?;
    Ok(analyse_skipping(
        record,
        baseline.as_ref(),
        &f,
        settings,
        measured_skip(settings),
    )?)
}

/// Order-analyses a measured record with the shaft angle of its speed.
pub fn diagnose_measured_orders(
    measurement: &Measurement,
    geometry: &Geometry,
    baseline: Option<&Measurement>,
    settings: &Settings,
) -> Result<OrderAnalysis, MeasuredError> {
    let geometry = geometry.checked()?;
    let speed = speed_of(measurement)?;
    let record = &measurement.record;
    let angle = speed.angle(record.samples.len(), record.sample_rate_hz);
    let baseline = baseline_record(measurement, baseline)?;
    Ok(analyse_orders_skipping(
        record,
        &angle,
        baseline.as_ref(),
        &geometry.frequencies(TAU),
        settings,
        measured_skip(settings),
    )?)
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
            contact_angle_rad: 0.0,
        }
    }

    #[test]
    fn a_bad_geometry_is_named() {
        for (g, field, value) in [
            (
                Geometry {
                    balls: 2,
                    ..table1()
                },
                Field::Balls,
                2.0,
            ),
            (
                Geometry {
                    ball_diameter_m: -1.0,
                    ..table1()
                },
                Field::BallDiameter,
                -1.0,
            ),
            (
                Geometry {
                    ball_diameter_m: 0.05,
                    ..table1()
                },
                Field::BallDiameter,
                0.05,
            ),
            (
                Geometry {
                    balls: 40,
                    ..table1()
                },
                Field::PitchDiameter,
                0.0449,
            ),
            (
                Geometry {
                    contact_angle_rad: 40.0,
                    ..table1()
                },
                Field::ContactAngle,
                40.0,
            ),
        ] {
            let e = g.checked().unwrap_err();
            assert_eq!((e.field, e.value), (field, value), "{e}");
        }
        assert!(table1().checked().is_ok());
    }

    #[test]
    fn an_implausible_speed_is_refused_naming_what_it_implies() {
        let record = Record::from_samples(vec![0.0; 120_000], 12_000.0, 0.0).unwrap();
        let settings = Settings::default();
        let check = |w: f64| {
            check_plausible(
                &table1().frequencies(w),
                &Speed::Constant(w),
                &record,
                &settings,
            )
        };
        assert!(check(188.0).is_ok());
        // rpm given as rad/s: BPFI 1.4 kHz, its harmonics beyond 6 kHz.
        let e = check(1796.0).unwrap_err();
        assert!(
            matches!(e.problem, Problem::FaultsAboveNyquist { .. }),
            "{e}"
        );
        assert_eq!((e.field, e.value), (Field::Speed, 1796.0));
        // Hz given as rad/s over a 0.1 s record: the cage below one bin.
        let short = Record::from_samples(vec![0.0; 1200], 12_000.0, 0.0).unwrap();
        let e = check_plausible(
            &table1().frequencies(3.0),
            &Speed::Constant(3.0),
            &short,
            &settings,
        )
        .unwrap_err();
        assert!(
            matches!(e.problem, Problem::FaultsBelowResolution { .. }),
            "{e}"
        );
    }
}
