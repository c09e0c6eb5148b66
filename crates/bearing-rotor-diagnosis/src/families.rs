//! The fault families |n f_b + m f_s| and the labelling of lines with them.
//!
//! A defect on race b ∈ {outer, inner} makes impacts at the ball-pass
//! frequency f_b; when the load on the defect changes once per revolution
//! the impact train is modulated by the shaft frequency f_s, which puts
//! lines at |n f_b + m f_s| (paper Sections 3.1–3.2). n = 0 gives the shaft
//! harmonics |m| f_s, common to both families.

use bearing_rotor::model::FaultFrequencies;

use crate::peaks::Peak;

/// Which family a combination belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Family {
    /// n f_o + m f_s with n ≥ 1.
    Outer,
    /// n f_i + m f_s with n ≥ 1.
    Inner,
    /// m f_s (n = 0).
    Shaft,
}

impl Family {
    /// "outer", "inner" or "shaft".
    pub fn name(self) -> &'static str {
        match self {
            Family::Outer => "outer",
            Family::Inner => "inner",
            Family::Shaft => "shaft",
        }
    }
}

/// One member |n f_b + m f_s| of a family.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Combination {
    pub family: Family,
    pub n: u32,
    pub m: i32,
    pub frequency_hz: f64,
}

impl Combination {
    /// The combination at the frequencies `f`.
    pub fn new(family: Family, n: u32, m: i32, f: &FaultFrequencies) -> Combination {
        let base = match family {
            Family::Outer => f.outer_race_hz,
            Family::Inner => f.inner_race_hz,
            Family::Shaft => 0.0,
        };
        Combination {
            family,
            n,
            m,
            frequency_hz: (n as f64 * base + m as f64 * f.shaft_hz).abs(),
        }
    }

    /// A label such as `f_o`, `2f_i-f_s`, `3f_s` (the line is at the
    /// absolute value of the combination).
    pub fn label(&self) -> String {
        let carrier = match self.family {
            Family::Outer => "f_o",
            Family::Inner => "f_i",
            Family::Shaft => "",
        };
        let mut text = String::new();
        if self.n > 0 {
            if self.n > 1 {
                text.push_str(&self.n.to_string());
            }
            text.push_str(carrier);
        }
        if self.m != 0 {
            if self.n > 0 {
                text.push(if self.m > 0 { '+' } else { '-' });
            }
            let magnitude = self.m.unsigned_abs();
            if magnitude > 1 {
                text.push_str(&magnitude.to_string());
            }
            text.push_str("f_s");
        }
        text
    }
}

/// Every combination with a frequency in (0, `max_hz`]: all shaft
/// harmonics m f_s, and per race n ≥ 1 (as far as n f_b − max_m f_s stays
/// within `max_hz`) with |m| ≤ `max_m`.
pub fn combinations(f: &FaultFrequencies, max_m: i32, max_hz: f64) -> Vec<Combination> {
    let mut out = Vec::new();
    if f.shaft_hz > 0.0 {
        for m in 1..=(max_hz / f.shaft_hz).floor() as i32 {
            out.push(Combination::new(Family::Shaft, 0, m, f));
        }
    }
    for (family, base) in [
        (Family::Outer, f.outer_race_hz),
        (Family::Inner, f.inner_race_hz),
    ] {
        if base <= 0.0 {
            continue;
        }
        let max_n = ((max_hz + max_m as f64 * f.shaft_hz) / base).floor() as u32;
        for n in 1..=max_n {
            for m in -max_m..=max_m {
                out.push(Combination::new(family, n, m, f));
            }
        }
    }
    out.retain(|c| c.frequency_hz > 0.0 && c.frequency_hz <= max_hz);
    out
}

/// The combination nearest to `frequency_hz`, if one lies within
/// `tolerance_hz`; ties go to the lower order (|n| + |m|).
pub fn label(
    frequency_hz: f64,
    candidates: &[Combination],
    tolerance_hz: f64,
) -> Option<Combination> {
    candidates
        .iter()
        .filter(|c| (c.frequency_hz - frequency_hz).abs() <= tolerance_hz)
        .min_by(|a, b| {
            let da = (a.frequency_hz - frequency_hz).abs();
            let db = (b.frequency_hz - frequency_hz).abs();
            da.total_cmp(&db)
                .then((a.n + a.m.unsigned_abs()).cmp(&(b.n + b.m.unsigned_abs())))
        })
        .copied()
}

/// A labelled line of the envelope spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LabelledLine {
    pub peak: Peak,
    /// The family member it matches, or `None` when unexplained.
    pub combination: Option<Combination>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use bearing_rotor::model::BearingGeometry;

    fn at_20_rad_s() -> FaultFrequencies {
        let geometry = BearingGeometry {
            pitch_diameter_m: 0.0449,
            ball_diameter_m: 0.0072,
            ball_count: 8,
            contact_stiffness: 8e9,
            clearance_m: 1e-5,
        };
        FaultFrequencies::new(&geometry, 20.0)
    }

    #[test]
    fn labels_read_as_the_paper_writes_them() {
        let f = at_20_rad_s();
        assert_eq!(Combination::new(Family::Outer, 1, 0, &f).label(), "f_o");
        assert_eq!(
            Combination::new(Family::Inner, 2, -1, &f).label(),
            "2f_i-f_s"
        );
        assert_eq!(
            Combination::new(Family::Inner, 1, 2, &f).label(),
            "f_i+2f_s"
        );
        assert_eq!(Combination::new(Family::Shaft, 0, 3, &f).label(), "3f_s");
    }

    #[test]
    fn nearest_combination_wins() {
        let f = at_20_rad_s();
        let all = combinations(&f, 4, 75.0);
        // 6 f_o = 64.146 Hz lies 0.18 Hz from 5 f_i − 3 f_s.
        let six_f_o = 6.0 * f.outer_race_hz;
        let c = label(six_f_o + 0.01, &all, 0.33).unwrap();
        assert_eq!((c.family, c.n, c.m), (Family::Outer, 6, 0));
        let c = label(f.inner_race_hz - f.shaft_hz, &all, 0.33).unwrap();
        assert_eq!((c.family, c.n, c.m), (Family::Inner, 1, -1));
        // 0.5 Hz is 0.64 Hz from the nearest member, f_o − 3 f_s.
        assert_eq!(label(0.5, &all, 0.33), None);
    }
}
