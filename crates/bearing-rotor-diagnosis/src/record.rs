//! A uniformly sampled measurement, checked once so that every later step
//! may assume a finite signal on a regular grid.

use std::fmt;

/// Why a time series cannot be analysed; each message says what to fix.
#[derive(Debug, Clone, PartialEq)]
pub enum RecordError {
    /// Fewer samples than any spectrum needs.
    TooFewSamples { samples: usize, needed: usize },
    /// `time` and the signal have different lengths.
    LengthMismatch { time: usize, signal: usize },
    /// A time or signal value is NaN or infinite.
    NotFinite { column: &'static str, row: usize },
    /// Time goes backwards, or a row is off the uniform grid by more than
    /// the precision the time column was written with.
    NonUniformTime {
        row: usize,
        time: f64,
        expected: f64,
    },
    /// The record is shorter than the frequency resolution the decision needs.
    TooShort {
        analysed_s: f64,
        needed_s: f64,
        reason: String,
    },
    /// A sample of a bare sample array ([`Record::from_samples`]) is NaN or
    /// infinite.
    NotFiniteSample { index: usize },
    /// The sample rate is not a positive finite number.
    InvalidSampleRate { sample_rate_hz: f64 },
    /// The start time is not a finite number.
    InvalidStartTime { start_time_s: f64 },
}

impl fmt::Display for RecordError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RecordError::TooFewSamples { samples, needed } => write!(
                f,
                "the record has {samples} samples; at least {needed} are needed"
            ),
            RecordError::LengthMismatch { time, signal } => write!(
                f,
                "the time column has {time} rows but the signal has {signal}"
            ),
            RecordError::NotFinite { column, row } => write!(
                f,
                "{column} is NaN or infinite in data row {row} (counting from 0 after the header): remove or repair that row \
                 (a simulation that diverged cannot be diagnosed)"
            ),
            RecordError::NonUniformTime {
                row,
                time,
                expected,
            } => write!(
                f,
                "time is not uniformly sampled: data row {row} has t = {time} s where the \
                 grid from the first and last rows gives {expected} s; resample the signal \
                 to a constant interval (e.g. a fixed output interval) and try again"
            ),
            RecordError::TooShort {
                analysed_s,
                needed_s,
                reason,
            } => write!(
                f,
                "the record gives {analysed_s:.3} s to analyse but the decision needs at least \
                 {needed_s:.3} s ({reason}); simulate or measure longer"
            ),
            RecordError::NotFiniteSample { index } => write!(
                f,
                "sample {index} (counting from 0) is NaN or infinite: remove or repair it \
                 (a simulation that diverged cannot be diagnosed)"
            ),
            RecordError::InvalidSampleRate { sample_rate_hz } => write!(
                f,
                "the sample rate must be a positive finite number of Hz, got {sample_rate_hz}"
            ),
            RecordError::InvalidStartTime { start_time_s } => write!(
                f,
                "the start time must be a finite number of seconds, got {start_time_s}"
            ),
        }
    }
}

impl std::error::Error for RecordError {}

/// A finite signal sampled at a constant rate.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Samples per second [Hz].
    pub sample_rate_hz: f64,
    /// Time of the first sample [s].
    pub start_time_s: f64,
    pub samples: Vec<f64>,
}

/// The fewest samples a record may have: enough for the smallest spectrum.
pub const MIN_SAMPLES: usize = 64;

impl Record {
    /// Checks a (time, value) series and builds the record.
    ///
    /// `time_quantum[k]` is the resolution with which time k was written
    /// (half of it is the rounding error; 0 for exact binary values). A text
    /// file written with few digits, such as fmpy's `%g` CSV, has times that
    /// are off the grid by up to half a quantum; larger deviations mean that
    /// the data is not uniformly sampled and are refused: an FFT of such data
    /// would put the lines at the wrong frequencies.
    pub fn from_time_series(
        time: &[f64],
        time_quantum: &[f64],
        signal: &[f64],
    ) -> Result<Record, RecordError> {
        if time.len() != signal.len() {
            return Err(RecordError::LengthMismatch {
                time: time.len(),
                signal: signal.len(),
            });
        }
        if signal.len() < MIN_SAMPLES {
            return Err(RecordError::TooFewSamples {
                samples: signal.len(),
                needed: MIN_SAMPLES,
            });
        }
        for (row, (&t, &x)) in time.iter().zip(signal).enumerate() {
            if !t.is_finite() {
                return Err(RecordError::NotFinite {
                    column: "time",
                    row,
                });
            }
            if !x.is_finite() {
                return Err(RecordError::NotFinite {
                    column: "the signal",
                    row,
                });
            }
        }
        let n = time.len();
        let first = time[0];
        let interval = (time[n - 1] - first) / (n - 1) as f64;
        if interval.is_nan() || interval <= 0.0 {
            return Err(RecordError::NonUniformTime {
                row: n - 1,
                time: time[n - 1],
                expected: first + (n - 1) as f64 * interval.abs().max(f64::MIN_POSITIVE),
            });
        }
        for (row, &t) in time.iter().enumerate() {
            let expected = first + row as f64 * interval;
            // Rounding of this row, and of the first and last rows that
            // define the grid, plus floating-point slack.
            let quantum = |k: usize| time_quantum.get(k).copied().unwrap_or(0.0);
            let allowed = 0.5 * (quantum(row) + quantum(0) + quantum(n - 1)) + 1e-3 * interval;
            let backwards = row > 0 && t < time[row - 1];
            if backwards || (t - expected).abs() > allowed {
                return Err(RecordError::NonUniformTime {
                    row,
                    time: t,
                    expected,
                });
            }
        }
        Ok(Record {
            sample_rate_hz: 1.0 / interval,
            start_time_s: first,
            samples: signal.to_vec(),
        })
    }

    /// A record of `samples` taken every 1/`sample_rate_hz` s from
    /// `start_time_s`, checked: the rate positive and finite, the start time
    /// finite, at least [`MIN_SAMPLES`] samples, every sample finite (the
    /// error names the index of the first that is not).
    pub fn from_samples(
        samples: Vec<f64>,
        sample_rate_hz: f64,
        start_time_s: f64,
    ) -> Result<Record, RecordError> {
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(RecordError::InvalidSampleRate { sample_rate_hz });
        }
        if !start_time_s.is_finite() {
            return Err(RecordError::InvalidStartTime { start_time_s });
        }
        if let Some(index) = samples.iter().position(|x| !x.is_finite()) {
            return Err(RecordError::NotFiniteSample { index });
        }
        if samples.len() < MIN_SAMPLES {
            return Err(RecordError::TooFewSamples {
                samples: samples.len(),
                needed: MIN_SAMPLES,
            });
        }
        Ok(Record {
            sample_rate_hz,
            start_time_s,
            samples,
        })
    }

    /// Duration covered by the samples, `len / rate` [s].
    pub fn duration_s(&self) -> f64 {
        self.samples.len() as f64 / self.sample_rate_hz
    }

    /// The record cut to its first `len` samples (all of them if fewer).
    pub fn truncated(mut self, len: usize) -> Record {
        self.samples.truncate(len);
        self
    }

    /// The part of the record from `start_s` seconds after its first sample.
    pub fn without_first(&self, start_s: f64) -> Record {
        let skip =
            ((start_s * self.sample_rate_hz).round().max(0.0) as usize).min(self.samples.len());
        Record {
            sample_rate_hz: self.sample_rate_hz,
            start_time_s: self.start_time_s + skip as f64 / self.sample_rate_hz,
            samples: self.samples[skip..].to_vec(),
        }
    }
}

/// The largest n' ≤ n whose prime factors are 2, 3 and 5: FFTs of such
/// lengths take the fast mixed-radix paths, while a length with a large
/// prime factor (500 001 = 3 · 166 667) needs Bluestein's algorithm, several
/// times slower. Such lengths are dense: n − n' is a fraction of a percent.
pub fn fast_fft_length(n: usize) -> usize {
    let smooth = |mut m: usize| {
        for p in [2, 3, 5] {
            while m > 0 && m.is_multiple_of(p) {
                m /= p;
            }
        }
        m == 1
    };
    (1..=n).rev().find(|&m| smooth(m)).unwrap_or(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(n: usize, dt: f64) -> Vec<f64> {
        (0..n).map(|k| k as f64 * dt).collect()
    }

    #[test]
    fn fast_lengths_are_5_smooth_and_close() {
        assert_eq!(fast_fft_length(500_001), 500_000);
        assert_eq!(fast_fft_length(75_001), 75_000);
        assert_eq!(fast_fft_length(97), 96);
        for n in [1000usize, 123_457, 1_000_003] {
            let m = fast_fft_length(n);
            assert!(m <= n && (n - m) as f64 <= 0.01 * n as f64, "{n} -> {m}");
        }
    }

    #[test]
    fn uniform_series_gives_its_rate() {
        let t = grid(1000, 2e-5);
        let r = Record::from_time_series(&t, &vec![0.0; 1000], &vec![1.0; 1000]).unwrap();
        assert!((r.sample_rate_hz - 50_000.0).abs() < 1e-6);
        assert!((r.duration_s() - 0.02).abs() < 1e-12);
    }

    #[test]
    fn rounded_times_within_their_precision_are_accepted() {
        // fmpy writes %g: six significant digits.
        let t: Vec<f64> = grid(2000, 2e-5)
            .iter()
            .map(|&t| format!("{:.5}", t + 10.0).parse::<f64>().unwrap())
            .collect();
        let q = vec![1e-5; t.len()];
        assert!(Record::from_time_series(&t, &q, &vec![0.0; t.len()]).is_ok());
    }

    #[test]
    fn bare_samples_are_checked() {
        let r = Record::from_samples(vec![1.0; 100], 50_000.0, 0.5).unwrap();
        assert_eq!(
            (r.sample_rate_hz, r.start_time_s, r.samples.len()),
            (50_000.0, 0.5, 100)
        );
        let mut x = vec![0.0; 100];
        x[42] = f64::INFINITY;
        x[70] = f64::NAN;
        assert_eq!(
            Record::from_samples(x, 1e3, 0.0).unwrap_err(),
            RecordError::NotFiniteSample { index: 42 }
        );
        for rate in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = Record::from_samples(vec![0.0; 100], rate, 0.0).unwrap_err();
            assert!(matches!(e, RecordError::InvalidSampleRate { .. }), "{e}");
        }
        let e = Record::from_samples(vec![0.0; 100], 1e3, f64::NAN).unwrap_err();
        assert!(matches!(e, RecordError::InvalidStartTime { .. }), "{e}");
        let e = Record::from_samples(vec![0.0; 10], 1e3, 0.0).unwrap_err();
        assert!(
            matches!(e, RecordError::TooFewSamples { samples: 10, .. }),
            "{e}"
        );
    }

    #[test]
    fn a_gap_or_nan_is_refused() {
        let mut t = grid(1000, 1e-3);
        t[500] += 0.4e-3;
        let e = Record::from_time_series(&t, &vec![0.0; 1000], &vec![0.0; 1000]).unwrap_err();
        assert!(
            matches!(e, RecordError::NonUniformTime { row: 500, .. }),
            "{e}"
        );
        let t = grid(1000, 1e-3);
        let mut x = vec![0.0; 1000];
        x[7] = f64::NAN;
        let e = Record::from_time_series(&t, &vec![0.0; 1000], &x).unwrap_err();
        assert_eq!(
            e,
            RecordError::NotFinite {
                column: "the signal",
                row: 7
            }
        );
    }
}
