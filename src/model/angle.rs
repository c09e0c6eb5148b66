//! Angle arithmetic on the unwrapped shaft and cage angles.

use std::f64::consts::TAU;

/// ⌊x⌋ without a library call: baseline x86-64 has no rounding instruction
/// and `f64::floor` costs a call there, on the right-hand side's hot path.
#[inline]
pub fn floor(x: f64) -> f64 {
    // Exact for |x| < 2^52, where every f64 with a fraction lies.
    if x.abs() < 4.0e15 {
        let truncated = x as i64 as f64;
        if truncated > x {
            truncated - 1.0
        } else {
            truncated
        }
    } else {
        x.floor()
    }
}

/// Below this |x| the reduction of [`sin_cos`] is exact (|k| < 2^20, so
/// k times each 33-bit part of π/2 is exact).
const REDUCTION_LIMIT: f64 = 1.6e6;
/// π/2 = PIO2_1 + PIO2_2 + PIO2_3 (Cody & Waite's three-part reduction,
/// Cody & Waite, "Software Manual for the Elementary Functions", 1980):
/// the first two hold 33 significant bits each.
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487959506e-21;

/// 1.5·2^52: adding it rounds |v| < 2^51 to an integer held in the low
/// mantissa bits.
const ROUNDING_SHIFTER: f64 = 6755399441055744.0;

/// (sin x, cos x) to within about an ulp, without a library call.
///
/// The right-hand side needs one pair per cage angle and one for the
/// unbalance per evaluation, each on its critical path. x is reduced to r in
/// [−π/4, π/4] by the nearest multiple k of π/2, and sin r, cos r are their
/// Taylor series to r^17 and r^18 (the first omitted terms are below 1e-19
/// for |r| ≤ π/4). Beyond |x| = 1.6e6 rad the library is used. Called in
/// a dependent chain, as the right-hand side does, it took 21 ns against
/// the library's 28 ns on the benchmark machine.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    // NaN and ±∞ go to the library too.
    if x.is_nan() || x.abs() >= REDUCTION_LIMIT {
        return x.sin_cos();
    }
    // k = round(x 2/π) by the 1.5·2^52 shifter: the sum's last mantissa
    // bits are k (two's complement, mod 4 its quadrant), with no float to
    // integer conversion on the dependency chain.
    let shifted = x * std::f64::consts::FRAC_2_PI + ROUNDING_SHIFTER;
    let k = shifted - ROUNDING_SHIFTER;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let r2 = r * r;
    // sin r = r + r³ S(r²), cos r = 1 − r²/2 + r⁴ C(r²), S and C of degree
    // 7 with the coefficients ±1/n!, evaluated by Estrin's scheme: a chain
    // of eight dependent multiply-adds (Horner) made the pair latency-bound.
    let r4 = r2 * r2;
    let r8 = r4 * r4;
    let estrin = |a: [f64; 8]| {
        let low = (a[0] + a[1] * r2) + r4 * (a[2] + a[3] * r2);
        let high = (a[4] + a[5] * r2) + r4 * (a[6] + a[7] * r2);
        low + r8 * high
    };
    let sin_tail = estrin([
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362880.0,
        -1.0 / 39916800.0,
        1.0 / 6227020800.0,
        -1.0 / 1307674368000.0,
        1.0 / 355687428096000.0,
    ]);
    let cos_tail = estrin([
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40320.0,
        -1.0 / 3628800.0,
        1.0 / 479001600.0,
        -1.0 / 87178291200.0,
        1.0 / 20922789888000.0,
        -1.0 / 6402373705728000.0,
    ]);
    let sin_r = r + r * r2 * sin_tail;
    let cos_r = (1.0 - 0.5 * r2) + r2 * r2 * cos_tail;
    // Quadrant q = k mod 4: (sin, cos) is (s, c), (c, −s), (−s, −c) or
    // (−c, s). Selected and negated on the bits: the quadrant changes from
    // one evaluation to the next, and a branch on it is mispredicted so
    // often that it cost more than the series.
    let q = shifted.to_bits() & 3;
    let swap = 0u64.wrapping_sub(q & 1);
    let (s_bits, c_bits) = (sin_r.to_bits(), cos_r.to_bits());
    let sin_sign = (q & 2) << 62;
    let cos_sign = ((q + 1) & 2) << 62;
    (
        f64::from_bits(((s_bits & !swap) | (c_bits & swap)) ^ sin_sign),
        f64::from_bits(((c_bits & !swap) | (s_bits & swap)) ^ cos_sign),
    )
}

/// x mod 2π in [0, 2π).
#[inline]
pub fn wrap_to_turn(x: f64) -> f64 {
    let r = x - TAU * floor(x * (1.0 / TAU));
    if r >= TAU {
        r - TAU
    } else if r < 0.0 {
        r + TAU
    } else {
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn floor_matches_the_library() {
        for x in [
            -3.5,
            -3.0,
            -0.0,
            0.0,
            1e-300,
            0.999999,
            2.0,
            -1e-17,
            1e14 + 0.5,
            -7e15,
            1e300,
            f64::NAN,
        ] {
            let (a, b) = (floor(x), x.floor());
            assert!(a == b || (a.is_nan() && b.is_nan()), "{x}: {a} vs {b}");
        }
    }

    #[test]
    fn sin_cos_matches_the_library_to_an_ulp() {
        // A deterministic spread over every quadrant and the angles a long
        // run reaches, plus the reduction's edges.
        let mut worst: f64 = 0.0;
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut xs = vec![
            0.0,
            -0.0,
            1e-300,
            PI / 4.0,
            PI / 2.0,
            PI,
            3.0 * PI / 4.0,
            1.599e6,
        ];
        for _ in 0..200_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let unit = (seed >> 11) as f64 / (1u64 << 53) as f64;
            let scale = [1.0, 10.0, 1e3, 1e5, 1.5e6][(seed % 5) as usize];
            xs.push((2.0 * unit - 1.0) * scale);
        }
        for x in xs {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst <= 2.3e-16, "{worst:e}");
        // Past the exact reduction, and for what is not a number.
        assert_eq!(sin_cos(1e7), 1e7f64.sin_cos());
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }

    #[test]
    fn wrap_to_turn_stays_in_range() {
        for x in [
            -1e4,
            -TAU,
            -1e-300,
            0.0,
            1e-17,
            TAU - 1e-16,
            TAU,
            3.0 * TAU + 0.5,
            1e6,
        ] {
            let r = wrap_to_turn(x);
            assert!((0.0..TAU).contains(&r), "{x} -> {r}");
            assert!(((r - x) / TAU - ((r - x) / TAU).round()).abs() < 1e-9);
        }
    }
}
