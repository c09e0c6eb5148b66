//! The shaft speed refined from the signal's own shaft line.
//!
//! A given speed is a nameplate or a tachometer reading rounded to some
//! rpm; real machines run a fraction of a percent away from it, and every
//! fault frequency is off by the same fraction. Unbalance and
//! misalignment put a line at f_s into nearly every vibration spectrum: when
//! one stands out within [`SEARCH_FRACTION`] of the given f_s, its
//! frequency is the better speed. When several lines stand out there, the
//! strongest is taken only if it is [`DOMINANCE`] times the next: otherwise
//! the spectrum does not tell which one is the shaft's (the other may be
//! another machine's, or an electrical line), and the given speed stands.

use std::f64::consts::TAU;

use crate::envelope_spectrum::amplitude_spectrum;
use crate::fourier::Fourier;
use crate::Record;

/// The search window around the given shaft frequency, as a fraction of
/// it. It spans what a given speed is commonly off by: the full-load slip
/// of a small induction motor (3–4 % below its synchronous speed, which a
/// user may give instead of the running speed), a tachometer reading taken
/// at another moment than the record, and the rounding of a speed
/// reading. A line further away is another machine's. This window does not
/// widen the fault-frequency windows: those are set around the refined
/// speed (the given one when no shaft line stands out) with the speed
/// uncertainty of [`crate::comb::Uncertainty`].
pub const SEARCH_FRACTION: f64 = 0.04;

/// How many times the median amplitude around it (0.5 to 1.5 f_s, the
/// window excluded) the shaft line must reach to count as a line rather
/// than noise.
pub const PROMINENCE: f64 = 8.0;

/// How many times the next line in the window the strongest must reach to
/// be taken for the shaft's: 6 dB, twice the amplitude. A shaft line over
/// a few weaker lines (sidebands, neighbours) clears it by far; two lines
/// of like height do not, and neither is taken.
pub const DOMINANCE: f64 = 2.0;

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
    let mut around: Vec<f64> = (bin(0.5 * given_hz)..bin(1.5 * given_hz))
        .filter(|k| !(low..=high).contains(k))
        .map(|k| spectrum.amplitude[k])
        .collect();
    if around.is_empty() {
        return None;
    }
    around.sort_by(f64::total_cmp);
    let floor = PROMINENCE * around[around.len() / 2];
    let amplitude = &spectrum.amplitude;
    // A line is a local maximum strictly inside the window (one on its
    // edge may be the flank of a line outside).
    let mut lines: Vec<usize> = (low + 1..high)
        .filter(|&k| amplitude[k] > floor)
        .filter(|&k| amplitude[k] > amplitude[k - 1] && amplitude[k] >= amplitude[k + 1])
        .collect();
    lines.sort_by(|&a, &b| amplitude[b].total_cmp(&amplitude[a]));
    let peak = *lines.first()?;
    if lines
        .get(1)
        .is_some_and(|&next| amplitude[peak] < DOMINANCE * amplitude[next])
    {
        return None;
    }
    let height = amplitude[peak];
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
        record_with_lines(&[(shaft_hz, line)])
    }

    /// A record with lines (frequency [Hz], amplitude) over the same noise.
    fn record_with_lines(lines: &[(f64, f64)]) -> Record {
        let fs = 12_000.0;
        let mut state = 12345u64;
        let samples = (0..60_000)
            .map(|k| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                let t = k as f64 / fs;
                lines
                    .iter()
                    .map(|(hz, a)| a * (TAU * hz * t).sin())
                    .sum::<f64>()
                    + noise
            })
            .collect();
        Record::from_samples(samples, fs, 0.0).unwrap()
    }

    #[test]
    fn a_shaft_line_close_to_the_given_speed_refines_it() {
        // Nominal 1800 rpm, running 0.8 % slow; the synchronous speed
        // given for a motor at 3.5 % slip.
        let given = 1800.0 * TAU / 60.0;
        for true_hz in [30.0 * 0.992, 30.0 * 0.965] {
            let refined = refined_speed(&record(true_hz, 0.5), given).unwrap();
            assert!((refined / TAU - true_hz).abs() < 0.02, "{}", refined / TAU);
        }
    }

    #[test]
    fn a_line_that_dominates_its_neighbours_is_the_shaft() {
        // The shaft 2.5 % above the given 30 Hz, 10 times a line 0.5 %
        // below it (a speed read at another moment than the record).
        let lines = [(29.85, 0.1), (30.75, 1.0)];
        let refined = refined_speed(&record_with_lines(&lines), 30.0 * TAU).unwrap();
        // Within a quarter of the 0.2 Hz bin; the other line is 4 bins away.
        assert!((refined / TAU - 30.75).abs() < 0.05, "{}", refined / TAU);
    }

    #[test]
    fn of_two_lines_of_like_height_neither_is_taken() {
        let lines = [(29.85, 0.6), (30.45, 0.9)];
        assert_eq!(refined_speed(&record_with_lines(&lines), 30.0 * TAU), None);
    }

    #[test]
    fn without_a_line_the_given_speed_stands() {
        assert_eq!(refined_speed(&record(30.0, 0.0), 30.0 * TAU), None);
        // A line 5 % away is not the shaft's.
        assert_eq!(refined_speed(&record(31.5, 0.5), 30.0 * TAU), None);
    }
}
