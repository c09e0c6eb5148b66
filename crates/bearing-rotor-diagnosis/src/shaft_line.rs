//! The shaft speed refined from the signal's own shaft line.
//!
//! A given speed is a nameplate or a tachometer reading rounded to some
//! rpm; real machines run a fraction of a percent away from it, and every
//! fault frequency is off by the same fraction. Unbalance and
//! misalignment put a line at f_s into nearly every vibration spectrum: when
//! one stands out within [`SEARCH_FRACTION`] of the given f_s, its
//! frequency is the better speed.

use std::f64::consts::TAU;

use crate::envelope_spectrum::amplitude_spectrum;
use crate::fourier::Fourier;
use crate::Record;

/// The search window around the given shaft frequency, as a fraction of
/// it: the slip of an induction motor under load and the rounding of a
/// speed reading, with room to spare; a line further away is another
/// machine's.
pub const SEARCH_FRACTION: f64 = 0.02;

/// How many times the median amplitude around it (0.5 to 1.5 f_s, the
/// window excluded) the shaft line must reach to count as a line rather
/// than noise.
pub const PROMINENCE: f64 = 8.0;

/// The speed [rad/s] of the shaft line near `given_rad_s`, when one stands
/// out (see the module); `None` otherwise, and the given speed stands.
pub fn refined_speed(record: &Record, given_rad_s: f64) -> Option<f64> {
    let given_hz = given_rad_s.abs() / TAU;
    let spectrum = amplitude_spectrum(
        &mut Fourier::new(),
        &record.samples,
        record.sample_rate_hz,
        1.5 * given_hz,
    );
    let bin = |hz: f64| spectrum.nearest_bin(hz);
    let (low, high) = (
        bin(given_hz * (1.0 - SEARCH_FRACTION)),
        bin(given_hz * (1.0 + SEARCH_FRACTION)),
    );
    // A line needs a few resolution bins of window on either side.
    if high <= low + 2 || high + 1 >= spectrum.amplitude.len() {
        return None;
    }
    let (peak, height) =
        (low..=high)
            .map(|k| (k, spectrum.amplitude[k]))
            .fold(
                (low, f64::MIN),
                |best, kv| if kv.1 > best.1 { kv } else { best },
            );
    if peak == low || peak == high {
        return None;
    }
    let mut around: Vec<f64> = (bin(0.5 * given_hz)..bin(1.5 * given_hz))
        .filter(|k| !(low..=high).contains(k))
        .map(|k| spectrum.amplitude[k])
        .collect();
    if around.is_empty() {
        return None;
    }
    around.sort_by(f64::total_cmp);
    let median = around[around.len() / 2];
    if height <= PROMINENCE * median {
        return None;
    }
    // Parabolic interpolation of the peak between its neighbours.
    let (a, b, c) = (
        spectrum.amplitude[peak - 1],
        height,
        spectrum.amplitude[peak + 1],
    );
    let denominator = a - 2.0 * b + c;
    let offset = if denominator < 0.0 {
        0.5 * (a - c) / denominator
    } else {
        0.0
    };
    Some(TAU * spectrum.frequency(peak) + TAU * offset * spectrum.bin_hz)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A record with a line at `shaft_hz` over deterministic broadband noise.
    fn record(shaft_hz: f64, line: f64) -> Record {
        let fs = 12_000.0;
        let mut state = 12345u64;
        let samples = (0..60_000)
            .map(|k| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                line * (TAU * shaft_hz * k as f64 / fs).sin() + noise
            })
            .collect();
        Record::from_samples(samples, fs, 0.0).unwrap()
    }

    #[test]
    fn a_shaft_line_close_to_the_given_speed_refines_it() {
        // Nominal 1800 rpm, running 0.8 % slow.
        let given = 1800.0 * TAU / 60.0;
        let true_hz = 30.0 * 0.992;
        let refined = refined_speed(&record(true_hz, 0.5), given).unwrap();
        assert!((refined / TAU - true_hz).abs() < 0.02, "{}", refined / TAU);
    }

    #[test]
    fn without_a_line_the_given_speed_stands() {
        assert_eq!(refined_speed(&record(30.0, 0.0), 30.0 * TAU), None);
        // A line 5 % away is not the shaft's.
        assert_eq!(refined_speed(&record(31.5, 0.5), 30.0 * TAU), None);
    }
}
