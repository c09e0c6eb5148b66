//! Random cage slip: the ball set does not roll exactly at the kinematic
//! cage speed ω_bc of Section 2.1, so the balls reach a defect a little
//! early or late. The paper assumes pure rolling; real bearings show a
//! random 1–2 % jitter of the ball passes (Randall & Antoni, "Rolling
//! element bearing diagnostics — a tutorial", 2011), which is what makes
//! bearing signals cyclostationary rather than periodic.
//!
//! The jitter is a pure function of (seed, bearing, pass index), so it
//! carries no state: a restored FMU state continues it bit for bit. Knots
//! sit on the lattice θ_c = kΔ of the cage-angle state (Δ = 2π / N_b, one
//! ball pass per knot interval); knot k offsets the cage by
//! o_k = σ Δ g_k, with g_k of zero mean, unit variance and |g_k| ≤ 2√3.
//! Between knots the offset is linear in θ_c, so the cage angle the balls
//! sit at is θ_c + o(θ_c): continuous, piecewise linear in θ_c, with slope
//! 1 + (o_{k+1} − o_k)/Δ ≥ 1 − 4√3 σ > 0 for σ ≤ 0.1 (monotonic). Each
//! ball pass is then early or late by σ g_k of the pass period (rms σ),
//! the spacing between consecutive passes varies by √2 σ rms, and the mean
//! cage speed, hence the line at BPFO, is unchanged. Because the ball
//! angle stays linear in θ_c inside a knot interval, the defect edges stay
//! on an exact lattice there (see [`super::defect_edges`]); the integrator
//! ends steps on the knots, where the cage speed changes.

use std::f64::consts::TAU;

/// The largest relative slip the model accepts (keeps the cage monotonic).
pub const MAX_SLIP: f64 = 0.1;

/// splitmix64's finalizer: a bijective 64-bit mix (Steele, Lea & Flood 2014).
#[inline]
pub fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A zero-mean, unit-variance number in [−2√3, 2√3] from 64 random bits:
/// the sum of four 16-bit uniforms (Irwin–Hall), centred and scaled.
#[inline]
pub fn bounded_unit_normal(bits: u64) -> f64 {
    let sum = (bits & 0xFFFF) + ((bits >> 16) & 0xFFFF) + ((bits >> 32) & 0xFFFF) + (bits >> 48);
    (sum as f64 / 65535.0 - 2.0) * 3f64.sqrt()
}

/// The slip of both bearings' cages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CageSlip {
    /// σ: rms of each pass's deviation, as a fraction of the pass period.
    relative_rms: f64,
    /// Per bearing, the seed mixed with the bearing index.
    keys: [u64; 2],
    /// Δ = 2π / N_b.
    spacing: f64,
    /// σ Δ: the knot offset per unit g [rad].
    scale: f64,
}

/// Where the cage stands inside one knot interval: the balls sit at
/// `angle` + 2πj/N_b, and the angle moves `slope` times as fast as θ_c.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlippedCage {
    pub angle: f64,
    pub slope: f64,
}

impl CageSlip {
    /// Slip of rms `relative_rms` (0 = pure rolling, the paper) for balls
    /// `ball_count` apart, from `seed`.
    pub fn new(relative_rms: f64, seed: u64, ball_count: usize) -> Self {
        let spacing = TAU / ball_count as f64;
        let keys = [0u64, 1].map(|bearing| splitmix64(splitmix64(seed) ^ bearing));
        CageSlip {
            relative_rms,
            keys,
            spacing,
            scale: relative_rms * spacing,
        }
    }

    /// Whether there is any slip.
    #[inline]
    pub fn is_active(&self) -> bool {
        self.relative_rms > 0.0
    }

    /// o_k [rad] of bearing 0 or 1.
    #[inline]
    pub fn knot_offset(&self, bearing: usize, k: i64) -> f64 {
        self.scale * bounded_unit_normal(splitmix64(self.keys[bearing] ^ k as u64))
    }

    /// Knot spacing Δ in θ_c [rad].
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// The index of the knot interval [kΔ, (k+1)Δ] that θ_c moves through:
    /// `forward` (θ_c increasing) takes a θ_c within `eps` below a knot to
    /// the interval above it, backward one within `eps` above a knot to
    /// the interval below.
    #[inline]
    pub fn interval(&self, theta_c: f64, forward: bool, eps: f64) -> i64 {
        if forward {
            super::angle::floor((theta_c + eps) / self.spacing) as i64
        } else {
            -(super::angle::floor(-(theta_c - eps) / self.spacing) as i64) - 1
        }
    }

    /// The slipped cage of `bearing` at θ_c, linear inside knot interval `k`.
    #[inline]
    pub fn in_interval(&self, bearing: usize, theta_c: f64, k: i64) -> SlippedCage {
        let (lo, hi) = (
            self.knot_offset(bearing, k),
            self.knot_offset(bearing, k + 1),
        );
        let fraction = theta_c / self.spacing - k as f64;
        SlippedCage {
            angle: theta_c + (lo + (hi - lo) * fraction),
            slope: 1.0 + (hi - lo) / self.spacing,
        }
    }

    /// The slipped cage of `bearing` at θ_c (the interval holding θ_c).
    #[inline]
    pub fn at(&self, bearing: usize, theta_c: f64) -> SlippedCage {
        self.in_interval(bearing, theta_c, self.interval(theta_c, true, 0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knot_values_have_unit_variance_and_stay_bounded() {
        let slip = CageSlip::new(1.0, 7, 8);
        let n = 200_000;
        let g: Vec<f64> = (0..n)
            .map(|k| slip.knot_offset(0, k) / slip.spacing)
            .collect();
        let mean = g.iter().sum::<f64>() / n as f64;
        let var = g.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((var - 1.0).abs() < 0.01, "{var}");
        assert!(g.iter().all(|x| x.abs() <= 2.0 * 3f64.sqrt()));
        // Bearings and seeds give different sequences.
        let other = CageSlip::new(1.0, 8, 8);
        assert_ne!(slip.knot_offset(0, 5), other.knot_offset(0, 5));
        assert_ne!(slip.knot_offset(0, 5), slip.knot_offset(1, 5));
    }

    #[test]
    fn the_slipped_cage_is_continuous_and_monotonic() {
        let slip = CageSlip::new(MAX_SLIP, 3, 8);
        let d = slip.spacing();
        for k in -50i64..50 {
            let knot = k as f64 * d;
            let below = slip.in_interval(0, knot, k - 1);
            let above = slip.in_interval(0, knot, k);
            assert!((below.angle - above.angle).abs() < 1e-12);
            assert!(above.slope > 1.0 - 4.0 * 3f64.sqrt() * MAX_SLIP - 1e-12);
            assert!(above.slope > 0.0);
            let mid = slip.at(0, knot + 0.5 * d);
            assert_eq!(mid, slip.in_interval(0, knot + 0.5 * d, k));
        }
        // Within eps of a knot, the direction of motion picks the interval.
        assert_eq!(slip.interval(3.0 * d - 1e-14, true, 1e-12), 3);
        assert_eq!(slip.interval(3.0 * d + 1e-14, false, 1e-12), 2);
        assert_eq!(slip.interval(3.5 * d, false, 1e-12), 3);
        assert_eq!(slip.interval(-0.5 * d, true, 1e-12), -1);
        assert_eq!(slip.interval(-0.5 * d, false, 1e-12), -1);
    }

    #[test]
    fn no_slip_is_pure_rolling() {
        let slip = CageSlip::new(0.0, 99, 8);
        assert!(!slip.is_active());
        let c = slip.at(1, 12.345);
        assert_eq!((c.angle, c.slope), (12.345, 1.0));
    }
}
