//! Measured records without a baseline: short excerpts of real bearing
//! records (`tests/data/cwru/README.md`), and signals made here that do
//! to the lines what real machines do — a speed below the nominal one,
//! cage slip, random slip jitter, strong shaft harmonics, a gear mesh with
//! its sidebands, electrical lines, broadband and impulsive noise.

use std::f64::consts::TAU;

use bearing_rotor_diagnosis::comb::CombFamily;
use bearing_rotor_diagnosis::measured::diagnose_measured;
use bearing_rotor_diagnosis::{
    Analysis, Defect, Geometry, Load, Measurement, Record, Settings, Speed, DEFAULT_UNIT,
};

/// SKF 6205 (the CWRU drive-end bearing): 9 balls of 7.94 mm on 39.04 mm.
const BEARING: Geometry = Geometry {
    balls: 9,
    ball_diameter_m: 0.00794,
    pitch_diameter_m: 0.03904,
    contact_angle_rad: 0.0,
};

/// SKF 6203 (the CWRU fan-end bearing): 8 balls of 6.746 mm on 28.50 mm,
/// another size and ball count.
const FAN_END_BEARING: Geometry = Geometry {
    balls: 8,
    ball_diameter_m: 0.2656 * 0.0254,
    pitch_diameter_m: 1.122 * 0.0254,
    contact_angle_rad: 0.0,
};

fn diagnose(samples: Vec<f64>, rate_hz: f64, rpm: f64) -> Analysis {
    diagnose_bearing(&BEARING, samples, rate_hz, rpm)
}

fn diagnose_bearing(bearing: &Geometry, samples: Vec<f64>, rate_hz: f64, rpm: f64) -> Analysis {
    let record = Record::from_samples(samples, rate_hz, 0.0).unwrap();
    let speed = Speed::Constant(rpm * TAU / 60.0);
    let measurement = Measurement::new(record, DEFAULT_UNIT, Some(speed)).unwrap();
    diagnose_measured(&measurement, bearing, None, &Settings::default()).unwrap()
}

fn excerpt(name: &str) -> Vec<f64> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/cwru")
        .join(name);
    std::fs::read(path)
        .unwrap()
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64)
        .collect()
}

fn verdict(a: &Analysis) -> (Defect, Option<Load>) {
    (a.decision.defect, a.decision.load)
}

#[test]
fn real_race_records_are_named_by_their_race() {
    let inner = diagnose(excerpt("105_IR007_0hp_12k_DE_2s.f32"), 12_000.0, 1797.0);
    assert_eq!(
        verdict(&inner),
        (Defect::Inner, Some(Load::Stationary)),
        "{:?}",
        inner.evidence.combs
    );
    let outer = diagnose(excerpt("130_OR007at6_0hp_12k_DE_2s.f32"), 12_000.0, 1796.0);
    assert_eq!(
        verdict(&outer),
        (Defect::Outer, Some(Load::Stationary)),
        "{:?}",
        outer.evidence.combs
    );
    // The matched fundamental lies within its window, off the nominal
    // frequency by what real bearings show (well under 1 %).
    for a in [&inner, &outer] {
        let comb = a.evidence.combs.significant().unwrap();
        assert!(comb.window.low_hz <= comb.observed_hz && comb.observed_hz <= comb.window.high_hz);
        assert!(
            comb.offset_percent().abs() < 1.0,
            "{}",
            comb.offset_percent()
        );
        assert!(comb.members_used >= 2);
    }
}

#[test]
fn real_ball_and_normal_records_are_not_race_faults() {
    let ball = diagnose(excerpt("118_B007_0hp_12k_DE_2s.f32"), 12_000.0, 1796.0);
    assert!(
        matches!(ball.decision.defect, Defect::Ball | Defect::None),
        "{:?}",
        ball.evidence.combs
    );
    let normal = diagnose(excerpt("097_normal_0hp_48k_DE_1s.f32"), 48_000.0, 1796.0);
    assert_eq!(
        normal.decision.defect,
        Defect::None,
        "{:?}",
        normal.evidence.combs
    );
}

#[test]
fn another_bearings_race_records_are_named_by_their_race() {
    let fan_end =
        |name: &str, rpm: f64| diagnose_bearing(&FAN_END_BEARING, excerpt(name), 12_000.0, rpm);
    let inner = fan_end("281_IR007_3hp_12k_FE_2s.f32", 1732.0);
    let outer = fan_end("310_OR014at3_0hp_12k_FE_2s.f32", 1796.0);
    for (analysis, defect) in [(&inner, Defect::Inner), (&outer, Defect::Outer)] {
        assert_eq!(
            verdict(analysis),
            (defect, Some(Load::Stationary)),
            "{:?}",
            analysis.evidence.combs
        );
    }
}

#[test]
fn a_race_faults_sidebands_on_ball_frequencies_do_not_make_a_ball_comb() {
    // In the 6203, f_i − f_s and f_i + f_s lie within 1 % of 2 BSF and
    // 3 BSF. In this inner-race excerpt f_i stands out on its own (99
    // times its background) beside its two sidebands, while 2 f_i is weak:
    // the sidebands alone made a ball comb (log10 p −9) that outranked the
    // inner one. Lines the inner family explains do not count for the ball.
    let analysis = diagnose_bearing(
        &FAN_END_BEARING,
        excerpt("278_IR007_0hp_12k_FE_2s.f32"),
        12_000.0,
        1796.0,
    );
    assert_ne!(
        analysis.decision.defect,
        Defect::Ball,
        "{:?}",
        analysis.evidence.combs
    );
    let ball = analysis.evidence.combs.of(CombFamily::Ball).unwrap();
    assert!(ball.log10_p > -3.0, "{}", ball.log10_p);
}

#[test]
fn a_stated_speed_off_by_more_than_the_windows_is_refined_from_the_shaft_line() {
    // The file states 1732 rpm (the 3 hp speed); its shaft line stands at
    // 1775 rpm, 2.5 % above. Refined to the line, the inner comb sits at
    // the offset the other records show and its f_s sidebands are found
    // where they are: a stationary load.
    let stated_rpm = 1732.0;
    let analysis = diagnose_bearing(
        &FAN_END_BEARING,
        excerpt("279_IR007_1hp_12k_FE_2s.f32"),
        12_000.0,
        stated_rpm,
    );
    let shaft_rpm = 60.0 * analysis.frequencies.shaft_hz;
    assert!(
        (shaft_rpm - 1775.0).abs() < 10.0,
        "refined to {shaft_rpm} rpm"
    );
    assert_eq!(
        verdict(&analysis),
        (Defect::Inner, Some(Load::Stationary)),
        "{:?}",
        analysis.evidence.combs
    );
    let comb = analysis.evidence.combs.significant().unwrap();
    assert!(
        comb.offset_percent().abs() < 1.0,
        "{}",
        comb.offset_percent()
    );
}

/// xorshift64* with Box–Muller: reproducible noise without a crate.
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform().max(1e-300), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
    }
}

const RATE_HZ: f64 = 12_000.0;
const SECONDS: f64 = 3.0;
/// The speed the user gives [rpm]; the machine runs 0.7 % below it.
const GIVEN_RPM: f64 = 1797.0;
const TRUE_SPEED_FACTOR: f64 = 0.993;

/// The machine without a bearing defect: shaft harmonics 1-10 × f_s far
/// stronger than any impact, a 31-tooth gear mesh with ± f_s sidebands,
/// 60 Hz electrical lines and their harmonics, broadband noise, and
/// impulsive noise (isolated knocks at random times ringing a 2.5 kHz
/// mode).
fn machine(seed: u64) -> Vec<f64> {
    let n = (SECONDS * RATE_HZ) as usize;
    let f_s = GIVEN_RPM / 60.0 * TRUE_SPEED_FACTOR;
    let mut rng = Noise(seed);
    let phases: Vec<f64> = (0..16).map(|_| TAU * rng.uniform()).collect();
    let mut x: Vec<f64> = (0..n)
        .map(|k| {
            let t = k as f64 / RATE_HZ;
            let shaft: f64 = (1..=10)
                .map(|h| 3.0 / h as f64 * (TAU * h as f64 * f_s * t + phases[h]).cos())
                .sum();
            let mesh = 31.0 * f_s;
            let gear = (1.0 + 0.3 * (TAU * f_s * t).cos()) * (TAU * mesh * t + phases[11]).cos();
            let electrical = (1..=3)
                .map(|h| 0.5 * (TAU * 60.0 * h as f64 * t + phases[11 + h]).cos())
                .sum::<f64>();
            shaft + gear + electrical + 0.3 * rng.normal()
        })
        .collect();
    let knocks = (SECONDS * 3.0) as usize;
    for _ in 0..knocks {
        let t0 = SECONDS * rng.uniform();
        ring(&mut x, t0, 2.0, 2500.0);
    }
    x
}

/// Adds a decaying ring at `f_r` (ζ = 0.05) of peak `a` from `t0` on.
fn ring(x: &mut [f64], t0: f64, a: f64, f_r: f64) {
    let (zeta, w_r) = (0.05, TAU * f_r);
    let length = (5.0 / (zeta * w_r) * RATE_HZ) as usize;
    let first = (t0 * RATE_HZ).ceil() as usize;
    for (j, v) in x.iter_mut().enumerate().skip(first).take(length) {
        let tau = j as f64 / RATE_HZ - t0;
        *v += a * (-zeta * w_r * tau).exp() * (w_r * tau).sin();
    }
}

/// Impacts every 1/`fault_hz` with 1 % rms random slip jitter, of strength
/// `strength(t)`, ringing a 3.6 kHz resonance.
fn add_impacts(x: &mut [f64], fault_hz: f64, seed: u64, strength: impl Fn(f64) -> f64) {
    let mut rng = Noise(seed ^ 0x5DEE_CE66_D1CE_4E5B);
    let mut k = 0;
    loop {
        let t = (k as f64 + 0.01 * rng.normal().clamp(-3.0, 3.0)) / fault_hz;
        k += 1;
        if t >= SECONDS {
            break;
        }
        if t > 0.0 {
            ring(x, t, strength(t), 3600.0);
        }
    }
}

/// The real machine's frequencies: 0.7 % below the given speed and 1 %
/// cage slip.
fn real_frequencies() -> (f64, f64, f64, f64, f64) {
    let f_s = GIVEN_RPM / 60.0 * TRUE_SPEED_FACTOR;
    let r = BEARING.ball_diameter_m / BEARING.pitch_diameter_m;
    let cage = 0.99 * 0.5 * (1.0 - r) * f_s;
    let bsf = 0.99 * f_s / (2.0 * r) * (1.0 - r * r);
    (f_s, cage, 9.0 * cage, 9.0 * (f_s - cage), bsf)
}

/// A load zone fixed in space of ± 90° around the bottom: the load on a
/// point at angle θ from it, as (cos θ)^1.5 (Hertz) where positive.
fn fixed_zone(theta: f64) -> f64 {
    theta.cos().max(0.0).powf(1.5)
}

#[test]
fn synthetic_outer_race_defect_under_a_fixed_load() {
    let (_, _, f_o, _, _) = real_frequencies();
    let mut x = machine(1);
    add_impacts(&mut x, f_o, 1, |_| 1.5);
    let a = diagnose(x, RATE_HZ, GIVEN_RPM);
    assert_eq!(
        verdict(&a),
        (Defect::Outer, Some(Load::Stationary)),
        "{:?}",
        a.evidence.combs
    );
    let comb = a.evidence.combs.significant().unwrap();
    // Observed 1.7 % below the nominal (0.7 % speed, 1 % slip).
    assert!(
        (comb.observed_hz / f_o - 1.0).abs() < 0.002,
        "{} vs {f_o}",
        comb.observed_hz
    );
}

#[test]
fn synthetic_inner_race_defect_under_a_fixed_load() {
    let (f_s, _, _, f_i, _) = real_frequencies();
    let mut x = machine(2);
    // The defect turns with the shaft through the fixed load zone.
    add_impacts(&mut x, f_i, 2, |t| 3.0 * fixed_zone(TAU * f_s * t));
    let a = diagnose(x, RATE_HZ, GIVEN_RPM);
    assert_eq!(
        verdict(&a),
        (Defect::Inner, Some(Load::Stationary)),
        "{:?}",
        a.evidence.combs
    );
}

#[test]
fn synthetic_ball_defect_is_named_ball() {
    let (_, cage, _, _, bsf) = real_frequencies();
    let mut x = machine(3);
    // The defect strikes both races once per spin (2 BSF) and passes the
    // fixed load zone with the cage.
    add_impacts(&mut x, 2.0 * bsf, 3, |t| 3.0 * fixed_zone(TAU * cage * t));
    let a = diagnose(x, RATE_HZ, GIVEN_RPM);
    assert_eq!(a.decision.defect, Defect::Ball, "{:?}", a.evidence.combs);
}

#[test]
fn healthy_machines_stay_none() {
    for seed in 10..30 {
        let a = diagnose(machine(seed), RATE_HZ, GIVEN_RPM);
        assert_eq!(
            a.decision.defect,
            Defect::None,
            "seed {seed}: {:?}",
            a.evidence.combs
        );
    }
}

#[test]
fn a_contact_angle_moves_every_window() {
    // The same geometry at 40°: the outer window moves up, the inner down.
    let f0 = BEARING.frequencies(188.0);
    let bearing = BEARING.bearing();
    let f40 = bearing_rotor::model::FaultFrequencies::with_contact_angle(
        &bearing,
        188.0,
        40f64.to_radians(),
    );
    let u = bearing_rotor_diagnosis::comb::Uncertainty::default();
    let w0 = bearing_rotor_diagnosis::comb::windows(&f0, &u).unwrap();
    let w40 = bearing_rotor_diagnosis::comb::windows(&f40, &u).unwrap();
    assert!(w40[0].1.nominal_hz > w0[0].1.nominal_hz);
    assert!(w40[1].1.nominal_hz < w0[1].1.nominal_hz);
    assert!((w40[0].1.nominal_hz - f40.outer_race_hz).abs() < 1e-9);
    assert!((w40[2].1.nominal_hz - 2.0 * f40.ball_spin_hz).abs() < 1e-9);
}
