//! A defect on ball 0 (`docs/design/MODEL.md#ball-defect`): its contact force
//! dips every half spin turn, alternately where the defect faces the outer
//! and the inner race, 1/(2 BSF) apart; the dips' heights follow ball 0
//! through the load zone, at the cage frequency under a fixed load and at
//! f_s − FTF under a load turning with the shaft; the envelope spectrum of
//! the resonator shows 2 BSF with FTF sidebands; at 1000 rad/s no window is
//! stepped over; a state saved inside a window continues bit for bit; bad
//! values are refused naming the variable.

use std::f64::consts::{PI, TAU};

use bearing_rotor::model::state::CAGE_ANGLE;
use bearing_rotor::model::{Face, FaultFrequencies, RollingKinematics};
use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use bearing_rotor_diagnosis::butterworth::BandPass;
use bearing_rotor_diagnosis::envelope::envelope;
use bearing_rotor_diagnosis::envelope_spectrum::{amplitude_spectrum, AmplitudeSpectrum};
use bearing_rotor_diagnosis::fourier::Fourier;

/// Depth and width of the test's ball defect: deep enough to unload a
/// loaded ball completely at the middle of each window.
const DEPTH: f64 = 1e-4;
const WIDTH: f64 = 0.05;

/// The table's defaults with the outer-race defect removed, a defect on
/// ball 0 of bearing 1 and the `extra` values, initialized at t = 0.
fn ball_case(extra: &[(&str, f64)]) -> Simulation {
    let mut sim = Simulation::new();
    sim.set_by_name("unbalance.mass", 0.0).unwrap();
    sim.set_by_name("bearing1.outer.depth", 0.0).unwrap();
    sim.set_by_name("bearing1.ball.depth", DEPTH).unwrap();
    sim.set_by_name("bearing1.ball.width", WIDTH).unwrap();
    for (name, value) in extra {
        sim.set_by_name(name, *value).unwrap();
    }
    sim.initialize(0.0).unwrap();
    sim
}

fn frequencies(sim: &mut Simulation) -> FaultFrequencies {
    let speed = sim.get_real(var::SHAFT_SPEED).unwrap();
    let p = *sim.model().unwrap().parameters();
    FaultFrequencies::with_kinematics(&p.bearing, &p.kinematics, speed)
}

/// One dip of ball 0's contact force: where it went to zero from a load.
#[derive(Debug, Clone, Copy)]
struct Dip {
    /// The middle of the run of unloaded samples [s].
    time: f64,
    /// The load just before it [N].
    height: f64,
    /// The race the defect faced at the middle.
    face: Option<Face>,
    /// Ball 0's angle at the middle, wrapped to [0, 2π).
    ball_angle: f64,
}

/// Steps `sim` by `h` up to `duration`, and finds ball 0's dips after
/// `skip`: runs of zero force shorter than `longest` between loaded
/// samples (a ball leaving the load zone is unloaded for far longer).
fn dips(sim: &mut Simulation, h: f64, duration: f64, skip: f64, longest: f64) -> Vec<Dip> {
    let steps = (duration / h).round() as usize;
    let mut samples = Vec::with_capacity(steps);
    for k in 1..=steps {
        sim.do_step(k as f64 * h - sim.time()).unwrap();
        let q = sim.ball_loads(0).unwrap().force_n[0];
        let y = *sim.state();
        let face = sim.model().unwrap().ball_defect_face(&y, 0);
        samples.push((sim.time(), q, face, y[CAGE_ANGLE].rem_euclid(TAU)));
    }
    let mut out = Vec::new();
    let mut k = 1;
    while k < samples.len() {
        if samples[k].1 == 0.0 && samples[k - 1].1 > 0.0 && samples[k].0 > skip {
            let start = k;
            while k < samples.len() && samples[k].1 == 0.0 {
                k += 1;
            }
            if k < samples.len() && samples[k].0 - samples[start].0 < longest {
                let middle = samples[(start + k - 1) / 2];
                let before = samples[start.saturating_sub((0.002 / h) as usize)..start]
                    .iter()
                    .fold(0.0f64, |a, s| a.max(s.1));
                out.push(Dip {
                    time: 0.5 * (samples[start].0 + samples[k - 1].0),
                    height: before,
                    face: middle.2,
                    ball_angle: middle.3,
                });
            }
        }
        k += 1;
    }
    out
}

/// Splits the dips into passages of ball 0 through the load zone: a new
/// passage starts after a gap of more than two dip spacings.
fn passages(dips: &[Dip], spacing: f64) -> Vec<Vec<Dip>> {
    let mut out: Vec<Vec<Dip>> = Vec::new();
    for d in dips {
        match out.last_mut() {
            Some(p) if d.time - p.last().unwrap().time < 2.5 * spacing => p.push(*d),
            _ => out.push(vec![*d]),
        }
    }
    out
}

#[test]
fn dips_alternate_races_every_half_spin_and_follow_the_load_zone_at_ftf() {
    let h = 2e-5;
    // Without clearance half the balls carry load: a passage through the
    // load zone holds several half spin turns.
    let mut sim = ball_case(&[("bearing.clearance", 0.0)]);
    let f = frequencies(&mut sim);
    let spacing = 1.0 / (2.0 * f.ball_spin_hz);
    let found = dips(&mut sim, h, 2.2, 0.3, 5e-3);
    let groups = passages(&found, spacing);
    assert!(groups.len() >= 2, "{found:?}");
    for g in &groups {
        assert!(
            g.len() >= 3,
            "a passage through the load zone holds several dips: {g:?}"
        );
        for pair in g.windows(2) {
            let dt = pair[1].time - pair[0].time;
            assert!(
                (dt - spacing).abs() < 2.0 * h,
                "dips {dt} s apart, 1/(2 BSF) = {spacing} s"
            );
            assert!(pair[0].face.is_some() && pair[1].face.is_some());
            assert_ne!(pair[0].face, pair[1].face, "faces alternate: {pair:?}");
        }
        // The highest dip lies near the bottom of the load zone (gravity
        // along −y: θ = 3π/2), where ball 0 carries the most load.
        let top = g
            .iter()
            .max_by(|a, b| a.height.total_cmp(&b.height))
            .unwrap();
        let spin_step = PI / sim.model().unwrap().spin_ratio();
        assert!(
            (top.ball_angle - 1.5 * PI).abs() < 0.6 * spin_step + 0.05,
            "highest dip at ball angle {}",
            top.ball_angle
        );
    }
    // Ball 0 comes back to the load zone once per cage turn.
    for pair in groups.windows(2) {
        let dt = pair[1][0].time - pair[0][0].time;
        assert!(
            (dt - 1.0 / f.cage_hz).abs() < 1.01 * spacing,
            "passages {dt} s apart, 1/FTF = {} s",
            1.0 / f.cage_hz
        );
    }
}

#[test]
fn under_a_rotating_load_the_dips_follow_fs_minus_ftf() {
    let h = 2e-5;
    let mut sim = ball_case(&[
        ("gravity.y", 0.0),
        ("unbalance.mass", 0.147),
        ("unbalance.eccentricity", 0.5),
        ("bearing.clearance", 0.0),
    ]);
    let f = frequencies(&mut sim);
    let spacing = 1.0 / (2.0 * f.ball_spin_hz);
    let period = 1.0 / (f.shaft_hz - f.cage_hz);
    let found = dips(&mut sim, h, 0.3 + 3.2 * period, 0.3, 5e-3);
    let groups = passages(&found, spacing);
    assert!(groups.len() >= 3, "{groups:?}");
    for pair in groups.windows(2) {
        let dt = pair[1][0].time - pair[0][0].time;
        assert!(
            (dt - period).abs() < 1.01 * spacing,
            "passages {dt} s apart, 1/(f_s - FTF) = {period} s"
        );
    }
}

/// The envelope spectrum (8-20 kHz band, 3 s at 50 kHz after 0.5 s) of
/// `resonator1.ay` of `sim`.
fn envelope_spectrum_of(mut sim: Simulation) -> AmplitudeSpectrum {
    let fs = 50_000.0;
    let (skip, duration) = (0.5, 3.0);
    let n = (duration * fs) as usize;
    let mut x = Vec::with_capacity(n);
    for k in 1..=n {
        sim.do_step(k as f64 / fs - sim.time()).unwrap();
        if sim.time() > skip {
            x.push(sim.get_real(var::RESONATOR1_AY).unwrap());
        }
    }
    let band = BandPass::butterworth(4, 8000.0, 20000.0, fs).unwrap();
    let mut fourier = Fourier::new();
    let envelope = envelope(&mut fourier, &band.filtfilt(&x));
    amplitude_spectrum(&mut fourier, &envelope, fs, 60.0)
}

#[test]
fn the_envelope_spectrum_shows_twice_bsf_with_ftf_sidebands() {
    let mut sim = ball_case(&[("bearing.clearance", 0.0)]);
    let f = frequencies(&mut sim);
    let spectrum = envelope_spectrum_of(sim);
    // The same machine without the ball defect: its lines are the
    // varying compliance's, and whatever the solver's steps leave.
    let twin = envelope_spectrum_of(ball_case(&[
        ("bearing.clearance", 0.0),
        ("bearing1.ball.depth", 0.0),
    ]));
    let mut floor: Vec<f64> = spectrum.amplitude[spectrum.nearest_bin(1.0)..].to_vec();
    floor.sort_by(f64::total_cmp);
    let median = floor[floor.len() / 2];
    let line = 2.0 * f.ball_spin_hz;
    for (name, hz) in [
        ("2 BSF", line),
        ("2 BSF - FTF", line - f.cage_hz),
        ("2 BSF + FTF", line + f.cage_hz),
    ] {
        let a = spectrum.max_near(hz, 0.3);
        assert!(
            a > 5.0 * median,
            "{name} = {hz} Hz: {a} against a median {median}"
        );
        // The defect made the line, through the contact forces: 20 dB over
        // the twin's at the same place, and of the size of impacts. The
        // twin's envelope is silent (about 1e-12 m/s², no clearance, no
        // noise), and a defect that changed only the solver's steps (its
        // windows are step boundaries) leaves lines of about 1e-9 m/s²
        // there; the impacts of this defect ring at 3e-3 m/s².
        let without = twin.max_near(hz, 0.3);
        assert!(
            a > 10.0 * without && a > 1e-5,
            "{name} = {hz} Hz: {a} m/s² with the ball defect, {without} m/s² without"
        );
        // A line there: the highest point within 0.3 FTF is on it (the comb
        // n FTF of the load-zone passages lies 0.47 and 0.53 FTF away).
        let (lo, hi) = (
            spectrum.nearest_bin(hz - 0.3 * f.cage_hz),
            spectrum.nearest_bin(hz + 0.3 * f.cage_hz),
        );
        let top = (lo..=hi)
            .max_by(|&i, &j| spectrum.amplitude[i].total_cmp(&spectrum.amplitude[j]))
            .unwrap();
        let peak_hz = spectrum.frequency(top);
        assert!(
            (peak_hz - hz).abs() < 0.15,
            "{name} = {hz} Hz: the peak is at {peak_hz} Hz"
        );
    }
}

/// The windows of the ball defect over [0, T] from kinematics alone:
/// (entries, exits) of ψ = ψ₀ + k_ψ ω_c t through the lattices nπ and nπ + φ.
fn kinematic_windows(psi0: f64, rate: f64, width: f64, duration: f64) -> (u64, u64) {
    let end = psi0 + rate * duration;
    let count = |offset: f64| ((end - offset) / PI).floor() - ((psi0 - offset) / PI).floor();
    (count(0.0) as u64, count(width) as u64)
}

#[test]
fn no_window_is_stepped_over_at_1000_rad_s() {
    for method in [0, 1] {
        let mut sim = ball_case(&[
            ("shaft.speed", 1000.0),
            ("gravity.y", 0.0),
            ("unbalance.mass", 0.001),
            ("bearing.clearance", 0.0),
            ("bearing1.ball.width", 0.01),
            ("bearing1.ball.angle", 0.3),
        ]);
        sim.set_integer(var::SOLVER_METHOD, method).unwrap();
        let duration: f64 = 0.05;
        let h: f64 = 1e-5;
        for k in 1..=(duration / h).round() as usize {
            sim.do_step(k as f64 * h - sim.time()).unwrap();
        }
        let model = sim.model().unwrap();
        let rate = model.spin_ratio() * model.cage_speed_ratio() * 1000.0;
        let (entries, exits) = kinematic_windows(0.3, rate, 0.01, sim.time());
        assert!(entries > 30, "{entries}");
        let stats = sim.solver_stats();
        assert_eq!(
            (stats.defect_entries, stats.defect_exits),
            (entries, exits),
            "method {method}: steps ended on window edges"
        );
        assert!(stats.contact_switches > 0, "method {method}: {stats:?}");
    }
}

#[test]
fn a_state_saved_inside_a_window_continues_bit_for_bit() {
    let h = 2e-5;
    let mut sim = ball_case(&[]);
    let mut k = 0;
    loop {
        k += 1;
        sim.do_step(k as f64 * h - sim.time()).unwrap();
        let y = *sim.state();
        let inside = sim.model().unwrap().ball_defect_face(&y, 0).is_some();
        if inside && sim.ball_loads(0).unwrap().force_n[0] == 0.0 {
            break;
        }
        assert!(sim.time() < 2.0, "no loaded window met");
    }
    // Mid-window, and mid-step: half a communication step further.
    sim.do_step(0.5 * h).unwrap();
    let guid = "{ball-defect-test}";
    let bytes = sim.to_bytes(guid);
    let mut restored = Simulation::from_bytes(&bytes, guid).unwrap();
    let copy = sim.snapshot();
    let mut in_memory = Simulation::new();
    in_memory.restore(&copy);
    for j in 1..=400 {
        let target = sim.time() + h * (1.0 + (j % 3) as f64);
        for s in [&mut sim, &mut restored, &mut in_memory] {
            s.do_step(target - s.time()).unwrap();
        }
        for v in var::outputs() {
            let a = sim.get_real(v.value_reference).unwrap().to_bits();
            assert_eq!(
                a,
                restored.get_real(v.value_reference).unwrap().to_bits(),
                "{}",
                v.name
            );
            assert_eq!(
                a,
                in_memory.get_real(v.value_reference).unwrap().to_bits(),
                "{}",
                v.name
            );
        }
    }
    assert_eq!(sim.state(), restored.state());
}

#[test]
fn bad_values_are_refused_naming_the_variable() {
    // The table's ball is 7.2 mm: a dip of 4 mm reaches past its centre.
    let mut sim = Simulation::new();
    sim.set_by_name("bearing2.ball.depth", 0.004).unwrap();
    let e = sim.initialize(0.0).unwrap_err().to_string();
    assert!(
        e.contains("bearing2.ball.depth") && e.contains("radius"),
        "{e}"
    );
    let mut sim = Simulation::new();
    for (name, value) in [
        ("bearing1.ball.width", 0.0),
        ("bearing1.ball.width", -0.1),
        ("bearing2.ball.width", 4.0),
        ("bearing1.ball.depth", -1e-6),
        ("bearing.cageLag", 0.06),
        ("bearing.cageLag", -0.01),
        ("bearing.contactAngle", 1.0),
    ] {
        let e = sim.set_by_name(name, value).unwrap_err().to_string();
        assert!(e.contains(name), "{name} = {value}: {e}");
    }
    for value in [f64::NAN, f64::INFINITY] {
        let e = sim
            .set_by_name("bearing.cageLag", value)
            .unwrap_err()
            .to_string();
        assert!(e.contains("bearing.cageLag"), "{e}");
    }
    // In range, the lag shifts every frequency the model integrates.
    let mut sim = Simulation::new();
    sim.set_by_name("bearing.cageLag", 0.02).unwrap();
    sim.initialize(0.0).unwrap();
    let model = sim.model().unwrap();
    let p = *model.parameters();
    let nominal = FaultFrequencies::new(&p.bearing, 20.0);
    let lagging = FaultFrequencies::with_kinematics(&p.bearing, &p.kinematics, 20.0);
    assert_eq!(
        p.kinematics,
        RollingKinematics {
            cage_lag: 0.02,
            contact_angle_rad: 0.0
        }
    );
    assert!((lagging.cage_hz / nominal.cage_hz - 0.98).abs() < 1e-12);
    assert!((model.cage_speed_ratio() * 20.0 / TAU - lagging.cage_hz).abs() < 1e-12);
}
