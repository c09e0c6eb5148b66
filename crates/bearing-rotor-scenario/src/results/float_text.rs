//! Numbers as CSV text: the shortest digits that parse back to the same
//! f64 (Ryū, the `ryu` crate), laid out as Rust's `{:e}` prints them
//! (`-1.5e-3`, `2e0`) for the signals and as its `{}` does (`0.00002`) for
//! the time. Rust's own formatting gives the same digits but is several
//! times slower; where two shortest digit strings are equally close to the
//! binary value (a tie, about 1 in 16 000 random numbers), the two may
//! differ in the last digit, and both parse back to the same f64.

/// The decimal digits and exponent of a finite f64: value =
/// 0.d₁d₂… × 10^`point`, with no leading or trailing zeros (empty for 0).
struct Decimal {
    negative: bool,
    digits: [u8; 24],
    count: usize,
    point: i32,
}

fn decimal(x: f64, buffer: &mut ryu::Buffer) -> Decimal {
    let text = buffer.format_finite(x).as_bytes();
    let (negative, text) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, text),
    };
    let (mantissa, exponent) = match text.iter().position(|&c| c == b'e' || c == b'E') {
        Some(i) => (&text[..i], parse_exponent(&text[i + 1..])),
        None => (text, 0),
    };
    let mut all = [0u8; 24];
    let mut n = 0;
    let mut point = mantissa.len() as i32;
    for (i, &c) in mantissa.iter().enumerate() {
        if c == b'.' {
            point = i as i32;
        } else {
            all[n] = c;
            n += 1;
        }
    }
    let first = all[..n].iter().take_while(|&&c| c == b'0').count();
    let last = n - all[first..n]
        .iter()
        .rev()
        .take_while(|&&c| c == b'0')
        .count();
    let mut digits = [0u8; 24];
    digits[..last - first].copy_from_slice(&all[first..last]);
    Decimal {
        negative,
        digits,
        count: last - first,
        point: point + exponent - first as i32,
    }
}

fn parse_exponent(text: &[u8]) -> i32 {
    let (negative, digits) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        Some((b'+', rest)) => (false, rest),
        _ => (false, text),
    };
    let value = digits
        .iter()
        .fold(0i32, |v, &c| v * 10 + i32::from(c - b'0'));
    if negative {
        -value
    } else {
        value
    }
}

fn push_integer(out: &mut Vec<u8>, value: i32) {
    if value < 0 {
        out.push(b'-');
    }
    let mut digits = [0u8; 10];
    let mut start = digits.len();
    let mut rest = value.unsigned_abs();
    loop {
        start -= 1;
        digits[start] = b'0' + (rest % 10) as u8;
        rest /= 10;
        if rest == 0 {
            break;
        }
    }
    out.extend_from_slice(&digits[start..]);
}

/// Appends `x` laid out as `{:e}`: `d.ddde±x`, `0e0` for zero.
pub fn push_exponential(out: &mut Vec<u8>, x: f64, buffer: &mut ryu::Buffer) {
    if !x.is_finite() {
        out.extend_from_slice(format!("{x:e}").as_bytes());
        return;
    }
    let d = decimal(x, buffer);
    if d.negative {
        out.push(b'-');
    }
    if d.count == 0 {
        out.extend_from_slice(b"0e0");
        return;
    }
    out.push(d.digits[0]);
    if d.count > 1 {
        out.push(b'.');
        out.extend_from_slice(&d.digits[1..d.count]);
    }
    out.push(b'e');
    push_integer(out, d.point - 1);
}

/// Appends `x` laid out as `{}`: plain decimal, never an exponent.
pub fn push_plain(out: &mut Vec<u8>, x: f64, buffer: &mut ryu::Buffer) {
    if !x.is_finite() {
        out.extend_from_slice(format!("{x}").as_bytes());
        return;
    }
    let d = decimal(x, buffer);
    if d.negative {
        out.push(b'-');
    }
    let digits = &d.digits[..d.count];
    if d.count == 0 {
        out.push(b'0');
    } else if d.point <= 0 {
        out.extend_from_slice(b"0.");
        out.extend(std::iter::repeat_n(b'0', (-d.point) as usize));
        out.extend_from_slice(digits);
    } else if d.point as usize >= d.count {
        out.extend_from_slice(digits);
        out.extend(std::iter::repeat_n(b'0', d.point as usize - d.count));
    } else {
        let (whole, fraction) = digits.split_at(d.point as usize);
        out.extend_from_slice(whole);
        out.push(b'.');
        out.extend_from_slice(fraction);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Numbers of every magnitude: random bit patterns, signal-like values,
    /// sample times, and the edges.
    fn samples() -> Vec<f64> {
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut xs = vec![
            0.0,
            -0.0,
            1.0,
            -1.5e-3,
            1e21,
            1e-7,
            123456789.0,
            5e-324,
            f64::MAX,
            f64::MIN_POSITIVE,
            0.1,
            1e16,
            1e15,
            2e-5,
            0.00002,
        ];
        for k in 0..200_000u64 {
            let bits = next();
            xs.push(f64::from_bits(bits));
            xs.push(((bits >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 1e-3);
            xs.push(k as f64 / 50_000.0);
            xs.push(k as f64 * 1e-5);
        }
        xs.retain(|x| x.is_finite());
        xs
    }

    #[test]
    fn every_number_parses_back_and_is_laid_out_as_rust_prints_it() {
        let mut buffer = ryu::Buffer::new();
        let mut ties = 0;
        for x in samples() {
            for (layout, rust) in [
                (
                    push_exponential as fn(&mut Vec<u8>, f64, &mut ryu::Buffer),
                    format!("{x:e}"),
                ),
                (push_plain, format!("{x}")),
            ] {
                let mut out = Vec::new();
                layout(&mut out, x, &mut buffer);
                let text = std::str::from_utf8(&out).unwrap();
                assert_eq!(
                    text.parse::<f64>().unwrap().to_bits(),
                    x.to_bits(),
                    "{text}"
                );
                if text != rust {
                    // A tie between two shortest digit strings: same
                    // length, same layout, last digit apart.
                    assert_eq!(text.len(), rust.len(), "{text} vs {rust}");
                    ties += 1;
                }
            }
        }
        assert!(ties < 200, "{ties} ties");
    }

    #[test]
    fn sample_times_and_signals_print_as_before() {
        let mut buffer = ryu::Buffer::new();
        for (x, exponential, plain) in [
            (2e-5, "2e-5", "0.00002"),
            (1.5, "1.5e0", "1.5"),
            (-0.0012345, "-1.2345e-3", "-0.0012345"),
            (0.0, "0e0", "0"),
            (300.0, "3e2", "300"),
        ] {
            let mut out = Vec::new();
            push_exponential(&mut out, x, &mut buffer);
            assert_eq!(std::str::from_utf8(&out).unwrap(), exponential);
            out.clear();
            push_plain(&mut out, x, &mut buffer);
            assert_eq!(std::str::from_utf8(&out).unwrap(), plain);
        }
    }
}
