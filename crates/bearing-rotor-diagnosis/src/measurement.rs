//! A record as it is read once, at the start, from a file (the command
//! line) or from arrays (Python): the checked samples, the unit they are
//! in, and how the shaft turned (a constant speed, or a speed or angle
//! column sampled with the signal). Everything later takes this one type.

use crate::input_error::{Field, InputError, Problem};
use crate::Record;

/// The unit of a signal when none is given: the model's accelerations.
pub const DEFAULT_UNIT: &str = "m/s^2";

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
    /// The field a refusal of this speed names.
    pub fn field(&self) -> Field {
        match self {
            Speed::Constant(_) => Field::Speed,
            Speed::Signal(_) => Field::SpeedSignal,
            Speed::Angle(_) => Field::ShaftAngle,
        }
    }

    /// Checks the speed against a record of `samples` samples: a constant
    /// finite and above 0 (a negative one is refused, not taken as its
    /// magnitude), a column as long as the signal and finite.
    pub fn check(&self, samples: usize) -> Result<(), InputError> {
        let field = self.field();
        let values = match self {
            Speed::Constant(w) => {
                return match *w {
                    w if w.is_finite() && w > 0.0 => Ok(()),
                    w if w < 0.0 && w.is_finite() => {
                        Err(InputError::new(field, w, Problem::Negative))
                    }
                    w => Err(InputError::new(field, w, Problem::NotTurning)),
                }
            }
            Speed::Signal(v) | Speed::Angle(v) => v,
        };
        let first = values.first().copied().unwrap_or(f64::NAN);
        if values.len() != samples {
            return Err(InputError::new(
                field,
                first,
                Problem::LengthMismatch {
                    got: values.len(),
                    expected: samples,
                },
            ));
        }
        match values.iter().position(|v| !v.is_finite()) {
            Some(index) => Err(InputError::new(
                field,
                values[index],
                Problem::NotFiniteAt { index },
            )),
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

/// One record to diagnose, read once.
#[derive(Debug, Clone, PartialEq)]
pub struct Measurement {
    /// The checked samples, their rate and start time.
    pub record: Record,
    /// The unit of the samples, for axis labels and reports (e.g. `m/s^2`,
    /// `g`, `V`).
    pub unit: String,
    /// How the shaft turned, when the record carries it (a speed or angle
    /// column) or the caller gave it (a constant speed).
    pub speed: Option<Speed>,
}

impl Measurement {
    /// The record with its unit and, when known, its speed (checked
    /// against the record: see [`Speed::check`]).
    pub fn new(
        record: Record,
        unit: impl Into<String>,
        speed: Option<Speed>,
    ) -> Result<Measurement, InputError> {
        if let Some(speed) = &speed {
            speed.check(record.samples.len())?;
        }
        Ok(Measurement {
            record,
            unit: unit.into(),
            speed,
        })
    }

    /// The record in the default unit ([`DEFAULT_UNIT`]), without a speed.
    pub fn of(record: Record) -> Measurement {
        Measurement {
            record,
            unit: DEFAULT_UNIT.to_string(),
            speed: None,
        }
    }

    /// The shaft angle at every sample [rad], when the speed is known.
    pub fn shaft_angle(&self) -> Option<Vec<f64>> {
        self.speed
            .as_ref()
            .map(|s| s.angle(self.record.samples.len(), self.record.sample_rate_hz))
    }

    /// The baseline to compare this record with: sampled at the same rate
    /// and at least as long (so that both envelope spectra have the same
    /// resolution), cut to the record's length.
    pub fn baseline_for(&self, baseline: &Measurement) -> Result<Record, InputError> {
        let (got, expected) = (baseline.record.sample_rate_hz, self.record.sample_rate_hz);
        if (got - expected).abs() > 1e-9 * expected {
            return Err(InputError::new(
                Field::Baseline,
                got,
                Problem::SampleRateMismatch { got, expected },
            ));
        }
        let (got, expected) = (baseline.record.duration_s(), self.record.duration_s());
        if baseline.record.samples.len() < self.record.samples.len() {
            return Err(InputError::new(
                Field::Baseline,
                got,
                Problem::BaselineShorter { got, expected },
            ));
        }
        Ok(baseline.record.clone().truncated(self.record.samples.len()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(n: usize) -> Record {
        Record::from_samples(vec![0.0; n], 1000.0, 0.0).unwrap()
    }

    #[test]
    fn speeds_are_checked_against_the_record() {
        let e = Measurement::new(record(100), "g", Some(Speed::Constant(-5.0))).unwrap_err();
        assert_eq!(e, InputError::new(Field::Speed, -5.0, Problem::Negative));
        let e = Measurement::new(record(100), "g", Some(Speed::Constant(0.0))).unwrap_err();
        assert_eq!(e.problem, Problem::NotTurning);
        let e = Measurement::new(record(100), "g", Some(Speed::Signal(vec![1.0; 99]))).unwrap_err();
        assert_eq!(
            (e.field, e.problem),
            (
                Field::SpeedSignal,
                Problem::LengthMismatch {
                    got: 99,
                    expected: 100
                }
            )
        );
        let mut angle = vec![0.0; 100];
        angle[3] = f64::NAN;
        let e = Measurement::new(record(100), "g", Some(Speed::Angle(angle))).unwrap_err();
        assert_eq!(
            (e.field, e.problem),
            (Field::ShaftAngle, Problem::NotFiniteAt { index: 3 })
        );
        let m = Measurement::new(record(100), "g", Some(Speed::Constant(20.0))).unwrap();
        assert_eq!(m.unit, "g");
        assert!((m.shaft_angle().unwrap()[99] - 20.0 * 99.0 / 1000.0).abs() < 1e-12);
    }

    #[test]
    fn speed_and_angle_agree() {
        let rate = 1000.0;
        let speed = Speed::Signal(vec![20.0; 1001]);
        assert!((speed.mean_rad_s(rate) - 20.0).abs() < 1e-12);
        let angle = speed.angle(1001, rate);
        assert!((angle[1000] - 20.0).abs() < 1e-9);
        assert!((Speed::Angle(angle).mean_rad_s(rate) - 20.0).abs() < 1e-9);
    }

    #[test]
    fn a_longer_baseline_is_cut_a_shorter_or_other_rate_refused() {
        let m = Measurement::of(record(200));
        let b = m.baseline_for(&Measurement::of(record(300))).unwrap();
        assert_eq!(b.samples.len(), 200);
        let e = m.baseline_for(&Measurement::of(record(120))).unwrap_err();
        assert_eq!(
            (e.field, e.problem),
            (
                Field::Baseline,
                Problem::BaselineShorter {
                    got: 0.12,
                    expected: 0.2
                }
            )
        );
        let other = Measurement::of(Record::from_samples(vec![0.0; 200], 500.0, 0.0).unwrap());
        let e = m.baseline_for(&other).unwrap_err();
        assert!(
            matches!(e.problem, Problem::SampleRateMismatch { .. }),
            "{e}"
        );
    }
}
