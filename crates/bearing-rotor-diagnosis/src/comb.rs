//! Fault families as combs: a fundamental searched in a window that the
//! bearing's physics allows, and its multiples, tested for standing out of
//! the squared envelope spectrum's background ([`crate::significance`]).
//!
//! **The window.** The nominal frequencies assume pure rolling at the given
//! speed and contact angle. A real bearing departs from them in three ways,
//! each bounded ([`Uncertainty`]):
//! - the speed: the given one may be off by a fraction u (every frequency
//!   scales with it);
//! - slip: the cage and the balls turn up to a fraction s slower than pure
//!   rolling (f_c → (1 − s) f_c, BSF → (1 − s) BSF), which lowers BPFO and
//!   BSF and raises BPFI = N_b (f_s − f_c);
//! - the contact angle: a bearing's real angle lies within ± Δα of the
//!   given one (an axial load turns a deep-groove bearing's 0° into some
//!   degrees), which moves r = (d_b / D_b) cos α.
//!
//! The window spans the lowest and the highest value of the family's
//! fundamental over every corner of these bounds (each frequency is
//! monotonic in each). The fundamental is searched there; its multiples
//! must then sit at the *observed* fundamental's multiples within half a
//! resolution bin: a family is a comb, and a wide window alone would let
//! any noise line match.
//!
//! **Why an outer comb cannot be read as an inner one.** f_o = N_b f_s
//! (1 − r)/2 and f_i = N_b f_s (1 + r)/2 lie a relative (f_i − f_o)/
//! (f_i + f_o) = r apart, 0.1–0.3 for real bearings, while the window's
//! half-width is a few percent. Where two windows would still overlap
//! (a very small r, or large bounds) both are cut at the geometric mean of
//! the two nominal frequencies, so that a fundamental belongs to exactly
//! one family; the same holds between either race and the ball family.
//! The comb's members are the observed fundamental's multiples, so an
//! outer comb's 3 f_o near 2 f_i does not carry the inner family: the inner
//! comb needs its own fundamental in its own window.
//!
//! **The significance.** Each member's power over the local background is
//! turned into a p-value (the largest of the independent bins it was
//! searched in, under exponential noise), the first K members' p-values
//! are combined (Fisher), the best K from 2 on is taken, and the result is
//! multiplied by the number of distinguishable combs tried: the window's
//! width over the resolution of the highest member used, times the
//! truncations tried (Bonferroni). This is the probability that noise
//! alone makes some comb in the window look as regular; compared with the
//! per-record false-alarm probability over all families tried.
//!
//! Members within two resolution bins of a shaft harmonic k f_s are left
//! out (neither for nor against): a shaft line is not a bearing's, and a
//! family whose multiple falls there cannot be told by that member.
//!
//! **A ball comb does not count what a race explains.** The ball family's
//! members can fall on a race fault's lines: in a 6203 (8 balls, d/D =
//! 0.237) 2 BSF and 3 BSF lie within 1 % of f_i − f_s and f_i + f_s, the
//! first sidebands an inner defect under a fixed load puts beside f_i. So
//! an inner record whose f_i sidebands stand out would make a ball comb of
//! them. Once a race family's fundamental line stands out on its own (its
//! p, times the bins of its window, below the per-family threshold), its
//! multiples of the observed fundamental and their ± f_s sidebands are left
//! out of the ball search as shaft harmonics are: a ball defect must show
//! lines the race does not explain. A race comb needs no such rule in
//! return: it is made of its own fundamental's multiples in its own window.

use bearing_rotor::model::FaultFrequencies;

use crate::envelope_spectrum::AmplitudeSpectrum;
use crate::significance::{fisher_combined, line_p_value, log10_line_p_value, PowerSpectrum};

/// The bounds on how a real bearing departs from its nominal frequencies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Uncertainty {
    /// Largest relative slip of the cage and the balls (1–3 % are common
    /// in loaded ball bearings; the upper end is taken).
    pub max_slip: f64,
    /// Relative uncertainty of the given shaft speed (a nominal speed
    /// where the machine runs 0.5–1 % below it).
    pub speed: f64,
    /// How far the real contact angle may lie from the given one [rad].
    pub contact_angle_rad: f64,
}

impl Default for Uncertainty {
    fn default() -> Self {
        Uncertainty {
            max_slip: 0.03,
            speed: 0.01,
            contact_angle_rad: 15f64.to_radians(),
        }
    }
}

/// The bearing families tested as combs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CombFamily {
    /// Multiples of BPFO.
    Outer,
    /// Multiples of BPFI.
    Inner,
    /// Multiples of 2 BSF (a defect on a ball strikes both races once per
    /// spin), and in a second comb the multiples of BSF (the two strikes
    /// differ).
    Ball,
}

impl CombFamily {
    pub fn name(self) -> &'static str {
        match self {
            CombFamily::Outer => "outer",
            CombFamily::Inner => "inner",
            CombFamily::Ball => "ball",
        }
    }
    /// The symbol of the fundamental in the reports.
    pub fn symbol(self) -> &'static str {
        match self {
            CombFamily::Outer => "f_o",
            CombFamily::Inner => "f_i",
            CombFamily::Ball => "2BSF",
        }
    }
}

/// The interval a family's fundamental is searched in [Hz].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    pub nominal_hz: f64,
    pub low_hz: f64,
    pub high_hz: f64,
}

/// The bearing's kinematics recovered from its nominal frequencies.
#[derive(Debug, Clone, Copy)]
struct Kinematics {
    shaft_hz: f64,
    balls: f64,
    /// d_b / D_b.
    diameter_ratio: f64,
    /// The given contact angle [rad].
    contact_angle_rad: f64,
}

impl Kinematics {
    fn of(f: &FaultFrequencies) -> Option<Kinematics> {
        if !(f.shaft_hz > 0.0 && f.cage_hz > 0.0 && f.ball_spin_hz > 0.0) {
            return None;
        }
        let r_cos = 1.0 - 2.0 * f.cage_hz / f.shaft_hz;
        let diameter_ratio = f.shaft_hz * (1.0 - r_cos * r_cos) / (2.0 * f.ball_spin_hz);
        Some(Kinematics {
            shaft_hz: f.shaft_hz,
            balls: f.outer_race_hz / f.cage_hz,
            diameter_ratio,
            contact_angle_rad: (r_cos / diameter_ratio).clamp(-1.0, 1.0).acos(),
        })
    }

    /// The family's fundamental at speed factor `speed`, contact angle
    /// `angle` and slip `slip`.
    fn fundamental(&self, family: CombFamily, speed: f64, angle: f64, slip: f64) -> f64 {
        let shaft = speed * self.shaft_hz;
        let r = self.diameter_ratio * angle.cos();
        let cage = (1.0 - slip) * 0.5 * (1.0 - r) * shaft;
        match family {
            CombFamily::Outer => self.balls * cage,
            CombFamily::Inner => self.balls * (shaft - cage),
            CombFamily::Ball => (1.0 - slip) * shaft / self.diameter_ratio * (1.0 - r * r),
        }
    }

    fn window(&self, family: CombFamily, u: &Uncertainty) -> Window {
        let angles = [
            (self.contact_angle_rad - u.contact_angle_rad).max(0.0),
            (self.contact_angle_rad + u.contact_angle_rad).min(std::f64::consts::FRAC_PI_2),
            self.contact_angle_rad,
        ];
        let mut low = f64::INFINITY;
        let mut high = 0.0f64;
        for speed in [1.0 - u.speed, 1.0 + u.speed] {
            for angle in angles {
                for slip in [0.0, u.max_slip] {
                    let f = self.fundamental(family, speed, angle, slip);
                    low = low.min(f);
                    high = high.max(f);
                }
            }
        }
        Window {
            nominal_hz: self.fundamental(family, 1.0, self.contact_angle_rad, 0.0),
            low_hz: low,
            high_hz: high,
        }
    }
}

/// The windows of the three families, cut where they would overlap (see
/// the module documentation).
pub fn windows(f: &FaultFrequencies, u: &Uncertainty) -> Option<[(CombFamily, Window); 3]> {
    let k = Kinematics::of(f)?;
    let mut w = [
        (CombFamily::Outer, k.window(CombFamily::Outer, u)),
        (CombFamily::Inner, k.window(CombFamily::Inner, u)),
        (CombFamily::Ball, k.window(CombFamily::Ball, u)),
    ];
    for i in 0..3 {
        for j in 0..3 {
            let (a, b) = (w[i].1, w[j].1);
            if i == j || a.nominal_hz >= b.nominal_hz {
                continue;
            }
            // a lies below b: a's top and b's bottom meet at most at the
            // geometric mean of the nominal frequencies.
            if a.high_hz > b.low_hz {
                let cut = (a.nominal_hz * b.nominal_hz).sqrt();
                w[i].1.high_hz = a.high_hz.min(cut);
                w[j].1.low_hz = b.low_hz.max(cut);
            }
        }
    }
    Some(w)
}

/// One member of a matched comb.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CombLine {
    /// The multiple of the family's fundamental (0.5 for BSF in the ball
    /// family, whose fundamental is 2 BSF).
    pub order: f64,
    /// Where the line was found [Hz].
    pub frequency_hz: f64,
    /// Its power over the local background.
    pub power_ratio: f64,
    /// log10 of the probability that noise alone gives a line this strong
    /// where it was searched.
    pub log10_p: f64,
}

/// The best comb of one family.
#[derive(Debug, Clone, PartialEq)]
pub struct CombMatch {
    pub family: CombFamily,
    pub window: Window,
    /// The observed fundamental [Hz].
    pub observed_hz: f64,
    /// The members tested, in order (leaving out those at shaft harmonics).
    pub lines: Vec<CombLine>,
    /// How many of `lines` the significance rests on (the best K ≥ 2).
    pub members_used: usize,
    /// log10 of the probability that noise makes each of the first K
    /// members at least as strong as the weakest of them: K times the
    /// weakest member's log10 p (a comb stands out by all its members, a
    /// lone strong line does not make one).
    pub log10_comb_p: f64,
    /// The number of distinguishable combs tried in the window.
    pub trials: f64,
    /// log10 of `trials` × the comb's p, at most 0: the probability that
    /// noise alone gives some comb in the window as regular as this one.
    pub log10_p: f64,
    /// The sidebands the load moves into the comb (for the races at
    /// ± f_s; for the ball at ± f_c); set by [`search_combs`].
    pub modulation: Option<Modulation>,
    /// For the ball only: the sidebands at ± (f_s − f_c), which a load
    /// turning with the shaft gives.
    pub counter_modulation: Option<Modulation>,
}

/// Sidebands at ± `frequency_hz` around the comb's used members.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Modulation {
    pub frequency_hz: f64,
    /// Σ stronger sideband / Σ carrier over the used members, in the
    /// envelope's amplitude spectrum (the ratio the rule of
    /// [`crate::decision`] is stated for).
    pub amplitude_ratio: f64,
    /// Fisher's combined p-value of the stronger sideband of each member.
    pub p_value: f64,
}

/// Sidebands are significant at this level (per comb, after the comb
/// itself was found).
pub const MODULATION_P_VALUE: f64 = 1e-3;

/// Modulation at f_s counts when the stronger of f_b ± f_s exceeds this
/// fraction of f_b: half, the sideband of an impact train whose strength
/// follows 1 + cos(2π f_s t), i.e. a load on the defect that falls to zero
/// once per revolution. A fixed and a rotating load add to a load that
/// vanishes at the defect only when the one that moves relative to it is
/// the larger, so 0.5 divides the two conditions. On the sweep
/// `sweeps/diagnosis.json` (docs/design/DIAGNOSIS.md) the outer family's ratio is
/// at most 0.30 under weight-dominant loads (unbalance up to 0.3 of the
/// weight) and at least 0.75 under unbalance-dominant ones; the inner
/// family's is at least 0.93 under stationary loads and below 0.5 once the
/// unbalance exceeds 2.2 times the static load (between 1 and 2.2 the fixed
/// part still modulates the impacts almost fully, and the load reads as
/// stationary).
pub const SIDEBAND_THRESHOLD: f64 = 0.5;

impl Modulation {
    /// The sidebands stand out of the background.
    pub fn significant(&self) -> bool {
        self.p_value < MODULATION_P_VALUE
    }

    /// Significant and at least [`SIDEBAND_THRESHOLD`] of the carrier (the
    /// rule of [`crate::decision`]).
    pub fn modulated(&self) -> bool {
        self.significant() && self.amplitude_ratio > SIDEBAND_THRESHOLD
    }
}

impl CombMatch {
    /// (observed − nominal) / nominal [%].
    pub fn offset_percent(&self) -> f64 {
        100.0 * (self.observed_hz / self.window.nominal_hz - 1.0)
    }
}

/// The combs of all families in one spectrum, and the threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct CombEvidence {
    pub uncertainty: Uncertainty,
    /// The per-record false-alarm probability the decision was asked for.
    pub false_alarm_probability: f64,
    /// Outer, inner and ball (each `None` when no comb member fits below
    /// the examined range).
    pub matches: Vec<CombMatch>,
    /// The number of comb searches (families × member sequences): the
    /// false-alarm probability is shared among them.
    pub searches: usize,
}

impl CombEvidence {
    /// The p-value a family must stay below: the false-alarm probability
    /// shared among the searches.
    pub fn threshold(&self) -> f64 {
        per_family_threshold(self.false_alarm_probability, self.searches)
    }

    /// log10 of [`Self::threshold`].
    pub fn log10_threshold(&self) -> f64 {
        self.threshold().log10()
    }

    /// The match of `family`, if it was searched.
    pub fn of(&self, family: CombFamily) -> Option<&CombMatch> {
        self.matches.iter().find(|m| m.family == family)
    }

    /// The most significant family below the threshold, if any.
    pub fn significant(&self) -> Option<&CombMatch> {
        self.most_regular()
            .filter(|m| m.log10_p < self.log10_threshold())
    }

    /// The most significant family, significant or not.
    pub fn most_regular(&self) -> Option<&CombMatch> {
        self.matches
            .iter()
            .min_by(|a, b| a.log10_p.total_cmp(&b.log10_p))
    }
}

/// Most members tried per comb.
pub const MAX_MEMBERS: usize = 8;

/// Searches the combs of every family in `spectrum` (power of the squared
/// envelope with its background) up to `max_hz`.
pub fn search_combs(
    spectrum: &PowerSpectrum,
    envelope: &AmplitudeSpectrum,
    frequencies: &FaultFrequencies,
    uncertainty: &Uncertainty,
    false_alarm_probability: f64,
    max_hz: f64,
) -> CombEvidence {
    let mut matches: Vec<CombMatch> = Vec::new();
    let windows = windows(frequencies, uncertainty);
    let searches: usize = windows
        .iter()
        .flatten()
        .map(|(f, _)| sequences(*f).len())
        .sum();
    let log10_threshold = per_family_threshold(false_alarm_probability, searches).log10();
    let top = max_hz.min(spectrum.max_frequency());
    let resolution = spectrum.resolution_hz;
    let shaft_hz = frequencies.shaft_hz;
    let near = |f: f64, line: f64| (f - line).abs() < 2.0 * resolution;
    let near_shaft_harmonic = |f: f64| {
        let k = (f / shaft_hz).round();
        k >= 1.0 && near(f, k * shaft_hz)
    };
    if let Some(windows) = windows {
        for (family, window) in windows {
            // The windows come races first, so the ball search knows which
            // lines a race explains.
            let explained = match family {
                CombFamily::Ball => {
                    explained_by_races(&matches, shaft_hz, resolution, log10_threshold)
                }
                _ => Vec::new(),
            };
            let left_out =
                |f: f64| near_shaft_harmonic(f) || explained.iter().any(|&line| near(f, line));
            let mut best: Option<CombMatch> = None;
            for orders in sequences(family) {
                let orders: Vec<f64> = orders
                    .iter()
                    .copied()
                    .filter(|o| o * window.high_hz <= top)
                    .collect();
                if let Some(m) = search_window(spectrum, family, window, &orders, &left_out) {
                    if best.as_ref().is_none_or(|b| m.log10_p < b.log10_p) {
                        best = Some(m);
                    }
                }
            }
            if let Some(mut m) = best {
                let cage = frequencies.cage_hz * m.observed_hz / m.window.nominal_hz;
                let (primary, counter) = match family {
                    CombFamily::Ball => (cage, Some(frequencies.shaft_hz - cage)),
                    _ => (frequencies.shaft_hz, None),
                };
                m.modulation = modulation(spectrum, envelope, &m, primary);
                m.counter_modulation = counter.and_then(|f| modulation(spectrum, envelope, &m, f));
                matches.push(m);
            }
        }
    }
    CombEvidence {
        uncertainty: *uncertainty,
        false_alarm_probability,
        matches,
        searches,
    }
}

/// The p-value each family must stay below: the per-record false-alarm
/// probability shared among `searches` comb searches (Bonferroni).
fn per_family_threshold(false_alarm_probability: f64, searches: usize) -> f64 {
    false_alarm_probability / searches.max(1) as f64
}

/// BSF, 2 BSF, 3 BSF, … as multiples of the ball family's fundamental 2 BSF.
const HALF_ORDERS: [f64; 8] = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0];

/// The member sequences searched for `family`: the multiples of its
/// fundamental, and for the ball also the multiples of BSF.
fn sequences(family: CombFamily) -> &'static [&'static [f64]] {
    const ORDERS: [f64; 8] = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
    match family {
        CombFamily::Ball => &[&ORDERS, &HALF_ORDERS],
        _ => &[&ORDERS],
    }
}

/// The lines a race family explains, which a ball comb may not count
/// (module documentation): the multiples of the observed fundamental of
/// every race whose fundamental line stands out on its own (its p, times
/// the window's bins it was searched in, below the per-family threshold),
/// and their first sidebands at ± f_s.
fn explained_by_races(
    races: &[CombMatch],
    shaft_hz: f64,
    resolution_hz: f64,
    log10_threshold: f64,
) -> Vec<f64> {
    let mut lines = Vec::new();
    for race in races {
        let Some(fundamental) = race.lines.iter().find(|l| l.order == 1.0) else {
            continue;
        };
        let bins_searched = ((race.window.high_hz - race.window.low_hz) / resolution_hz).max(1.0);
        if fundamental.log10_p + bins_searched.log10() >= log10_threshold {
            continue;
        }
        for k in 1..=MAX_MEMBERS {
            let centre = k as f64 * race.observed_hz;
            lines.extend([centre - shaft_hz, centre, centre + shaft_hz]);
        }
    }
    lines
}

/// The best comb with members at `orders` × a fundamental in `window`.
fn search_window(
    spectrum: &PowerSpectrum,
    family: CombFamily,
    window: Window,
    orders: &[f64],
    left_out: &dyn Fn(f64) -> bool,
) -> Option<CombMatch> {
    let resolution = spectrum.resolution_hz;
    let tolerance = 0.5 * resolution;
    // Bins searched per member: the tolerance spans one resolution bin,
    // and neighbouring Hann bins are correlated, so about 2 independent.
    let independent = 2.0;
    let highest = orders.last().copied()?;
    let step = spectrum.bin_hz / highest;
    let points = ((window.high_hz - window.low_hz) / step).ceil().max(0.0) as usize + 1;
    let mut best: Option<(f64, f64, usize, Vec<CombLine>)> = None;
    for i in 0..points {
        let fundamental = (window.low_hz + i as f64 * step).min(window.high_hz);
        let mut lines = Vec::with_capacity(orders.len());
        for &order in orders {
            let centre = order * fundamental;
            if left_out(centre) {
                continue;
            }
            let (ratio, at) = spectrum.strongest_near(centre, tolerance);
            lines.push(CombLine {
                order,
                frequency_hz: at,
                power_ratio: ratio,
                log10_p: log10_line_p_value(ratio, independent),
            });
        }
        if lines.len() < 2 {
            continue;
        }
        let mut weakest = lines[0].log10_p;
        let (p, used) = (2..=lines.len())
            .map(|k| {
                weakest = weakest.max(lines[k - 1].log10_p);
                (k as f64 * weakest, k)
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))?;
        if best.as_ref().is_none_or(|b| p < b.0) {
            best = Some((p, fundamental, used, lines));
        }
    }
    let (log10_comb_p, fundamental, members_used, lines) = best?;
    // Distinguishable combs: the highest member moves by one resolution bin
    // per resolution/highest of the fundamental; times the truncations.
    let trials = ((window.high_hz - window.low_hz) * highest / resolution).max(1.0)
        * (orders.len() - 1).max(1) as f64;
    // The observed fundamental: from the strongest used member's position,
    // which the parabola-free grid locates to a padded bin.
    let observed_hz = refine_fundamental(&lines[..members_used], fundamental);
    Some(CombMatch {
        family,
        window,
        observed_hz,
        lines,
        members_used,
        log10_comb_p,
        trials,
        log10_p: (log10_comb_p + trials.log10()).min(0.0),
        modulation: None,
        counter_modulation: None,
    })
}

/// The sidebands at ± `frequency_hz` around the used members of `comb`
/// placed at the observed fundamental's multiples.
fn modulation(
    spectrum: &PowerSpectrum,
    envelope: &AmplitudeSpectrum,
    comb: &CombMatch,
    frequency_hz: f64,
) -> Option<Modulation> {
    let tolerance = 0.5 * spectrum.resolution_hz;
    let (mut carrier, mut side) = (0.0, 0.0);
    let mut p_values = Vec::new();
    for line in &comb.lines[..comb.members_used] {
        let centre = line.order * comb.observed_hz;
        if centre - frequency_hz <= tolerance || centre + frequency_hz > spectrum.max_frequency() {
            continue;
        }
        let (lower, _) = spectrum.strongest_near(centre - frequency_hz, tolerance);
        let (upper, _) = spectrum.strongest_near(centre + frequency_hz, tolerance);
        let stronger = lower.max(upper);
        carrier += envelope.max_near(centre, tolerance);
        side += envelope
            .max_near(centre - frequency_hz, tolerance)
            .max(envelope.max_near(centre + frequency_hz, tolerance));
        // The stronger of two sidebands, each the largest of about 2 bins.
        p_values.push(line_p_value(stronger, 4.0));
    }
    if p_values.is_empty() || carrier <= 0.0 {
        return None;
    }
    Some(Modulation {
        frequency_hz,
        amplitude_ratio: side / carrier,
        p_value: fisher_combined(&p_values),
    })
}

/// The fundamental that best explains the used members' positions: the
/// least-squares fit of frequency = order × f through them, weighted by
/// their power ratios (the strong lines are located best).
fn refine_fundamental(lines: &[CombLine], fallback: f64) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for l in lines {
        let w = l.power_ratio;
        num += w * l.order * l.frequency_hz;
        den += w * l.order * l.order;
    }
    if den > 0.0 {
        num / den
    } else {
        fallback
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use bearing_rotor::model::BearingGeometry;

    fn deep_groove_6205(speed_rad_s: f64) -> FaultFrequencies {
        let bearing = BearingGeometry {
            pitch_diameter_m: 0.03904,
            ball_diameter_m: 0.00794,
            ball_count: 9,
            contact_stiffness: f64::NAN,
            clearance_m: f64::NAN,
        };
        FaultFrequencies::new(&bearing, speed_rad_s)
    }

    #[test]
    fn windows_hold_the_nominal_frequency_and_do_not_overlap() {
        let f = deep_groove_6205(188.0);
        let w = windows(&f, &Uncertainty::default()).unwrap();
        let nominal = [f.outer_race_hz, f.inner_race_hz, 2.0 * f.ball_spin_hz];
        for ((_, window), nominal) in w.iter().zip(nominal) {
            assert!((window.nominal_hz - nominal).abs() < 1e-9 * nominal);
            assert!(
                window.low_hz < nominal && nominal < window.high_hz,
                "{window:?}"
            );
            // A few percent, not the separation of the families.
            assert!(window.high_hz / window.low_hz < 1.08, "{window:?}");
        }
        let mut sorted: Vec<Window> = w.iter().map(|(_, w)| *w).collect();
        sorted.sort_by(|a, b| a.nominal_hz.total_cmp(&b.nominal_hz));
        assert!(sorted[0].high_hz <= sorted[1].low_hz && sorted[1].high_hz <= sorted[2].low_hz);
    }

    #[test]
    fn overlapping_windows_are_cut_between_the_families() {
        let f = deep_groove_6205(188.0);
        let wide = Uncertainty {
            max_slip: 0.3,
            speed: 0.2,
            contact_angle_rad: 0.5,
        };
        let w = windows(&f, &wide).unwrap();
        let (outer, inner) = (w[0].1, w[1].1);
        assert!(outer.high_hz <= inner.low_hz, "{outer:?} {inner:?}");
        assert!(outer.low_hz < outer.nominal_hz && inner.nominal_hz < inner.high_hz);
    }
}
