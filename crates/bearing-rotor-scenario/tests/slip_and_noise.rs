//! Random cage slip and measurement noise, the realism the
//! paper leaves out. Off by default (the paper's case is unchanged); when
//! on, a seed reproduces a run exactly, an FMU state carries them, and the
//! solver still ends its steps exactly on every defect edge.

use bearing_rotor_test_support as common;

use std::f64::consts::TAU;

use bearing_rotor::model::slip::CageSlip;
use bearing_rotor::model::state::{CAGE_ANGLE, SHAFT_ANGLE};
use bearing_rotor::model::{EdgeCrossing, Inputs, State};
use bearing_rotor::variables::{self as var, ValueReference};
use bearing_rotor::Simulation;
use bearing_rotor_scenario::Scenario;

/// Loads `scenarios/NAME.json`.
fn scenario(name: &str) -> Scenario {
    Scenario::load(&common::scenario_file(name)).unwrap()
}

const H: f64 = 2e-5;

fn outputs() -> Vec<ValueReference> {
    var::outputs().map(|v| v.value_reference).collect()
}

/// The weight/outer case with `settings` (name, value), `steps` outputs.
fn run(settings: &[(&str, f64)], steps: usize) -> Vec<Vec<f64>> {
    let mut sim = scenario("weight_outer").instantiate().unwrap();
    for (name, value) in settings {
        sim.set_by_name(name, *value).unwrap();
    }
    sim.initialize(0.0).unwrap();
    common::record(&mut sim, H, steps, &outputs())
}

fn bits(columns: &[Vec<f64>]) -> Vec<u64> {
    columns.iter().flatten().map(|x| x.to_bits()).collect()
}

/// The column of output `name` in a [`common::record`] result.
fn column(columns: &[Vec<f64>], name: &str) -> Vec<f64> {
    let vr = var::by_name(name).unwrap().value_reference;
    let i = outputs().iter().position(|&v| v == vr).unwrap();
    columns[i].clone()
}

const STEPS: usize = 10_000; // 0.2 s

#[test]
fn slip_and_noise_off_leave_the_paper_case_bit_for_bit() {
    let default = run(&[], STEPS);
    let off = run(
        &[
            ("bearing.slip", 0.0),
            ("bearing.slipSeed", 12345.0),
            ("noise.acceleration", 0.0),
            ("noise.seed", 999.0),
        ],
        STEPS,
    );
    assert_eq!(bits(&default), bits(&off));
}

#[test]
fn seeds_reproduce_runs_exactly_and_differ_between_seeds() {
    let on = |slip_seed: f64, noise_seed: f64| {
        run(
            &[
                ("bearing.slip", 0.02),
                ("bearing.slipSeed", slip_seed),
                ("noise.acceleration", 0.05),
                ("noise.seed", noise_seed),
            ],
            STEPS,
        )
    };
    let a = on(3.0, 4.0);
    assert_eq!(bits(&a), bits(&on(3.0, 4.0)), "same seeds, same run");
    assert!(a.iter().flatten().all(|x| x.is_finite()));
    let clean = run(&[], STEPS);
    // Slip moves the impacts: the bearing force differs from pure rolling.
    assert_ne!(column(&a, "bearing1.Fy"), column(&clean, "bearing1.Fy"));
    // Another slip seed moves them elsewhere.
    let b = on(5.0, 4.0);
    assert_ne!(column(&a, "bearing1.Fy"), column(&b, "bearing1.Fy"));
    // Another noise seed changes the accelerations only.
    let c = on(3.0, 6.0);
    assert_eq!(column(&a, "bearing1.Fy"), column(&c, "bearing1.Fy"));
    assert_eq!(column(&a, "shaft.angle"), column(&c, "shaft.angle"));
    assert_ne!(column(&a, "resonator1.ay"), column(&c, "resonator1.ay"));
    // The noise has the rms set: the difference of two noise seeds is √2 σ.
    let d: Vec<f64> = column(&a, "pedestal2.ax")
        .iter()
        .zip(column(&c, "pedestal2.ax"))
        .map(|(x, y)| x - y)
        .collect();
    let rms = (d.iter().map(|v| v * v).sum::<f64>() / d.len() as f64).sqrt();
    assert!((rms / (0.05 * 2f64.sqrt()) - 1.0).abs() < 0.03, "{rms}");
}

#[test]
fn a_restored_state_continues_slip_and_noise_bit_for_bit() {
    let mut sim = scenario("weight_outer").instantiate().unwrap();
    for (name, value) in [
        ("bearing.slip", 0.02),
        ("bearing.slipSeed", 11.0),
        ("noise.acceleration", 0.1),
        ("noise.seed", 12.0),
    ] {
        sim.set_by_name(name, value).unwrap();
    }
    sim.initialize(0.0).unwrap();
    common::record(&mut sim, H, 3000, &outputs());
    let saved = sim.to_bytes(bearing_rotor::generated::GUID);
    let first = common::record(&mut sim, H, 5000, &outputs());
    let mut restored = Simulation::from_bytes(&saved, bearing_rotor::generated::GUID).unwrap();
    assert_eq!(restored.get_by_name("bearing.slipSeed").unwrap(), 11.0);
    assert_eq!(restored.get_by_name("noise.seed").unwrap(), 12.0);
    let again = common::record(&mut restored, H, 5000, &outputs());
    assert_eq!(bits(&first), bits(&again));
}

#[test]
fn bad_slip_and_noise_values_are_refused_with_the_name() {
    let mut sim = Simulation::new();
    for (name, value) in [
        ("bearing.slip", -0.01),
        ("bearing.slip", 0.2),
        ("bearing.slip", f64::NAN),
        ("noise.acceleration", -1.0),
        ("noise.acceleration", f64::INFINITY),
        ("noise.seed", -1.0),
        ("bearing.slipSeed", 0.5),
    ] {
        let e = sim.set_by_name(name, value).unwrap_err();
        assert!(e.to_string().contains(name), "{name} = {value}: {e}");
    }
}

/// The ball angles of bearing 1 past an outer defect at `edge`, with slip.
fn slipped_ball_angles(slip: &CageSlip, cage: f64, edge: f64, balls: usize) -> Vec<f64> {
    let angle = slip.at(0, cage).angle;
    (0..balls)
        .map(|j| (angle + TAU * j as f64 / balls as f64 - edge).rem_euclid(TAU))
        .collect()
}

#[test]
fn with_slip_the_next_defect_edge_is_still_exact() {
    // Outer and inner defects on bearing 1, the largest slip (10 %), a speed ramp.
    let mut sim = Simulation::new();
    for (name, value) in [
        ("bearing.slip", 0.1),
        ("bearing.slipSeed", 21.0),
        ("bearing1.outer.width", 0.05),
        ("bearing1.outer.angle", 1.0),
        ("bearing1.inner.depth", 1e-3),
        ("bearing1.inner.width", 0.05),
    ] {
        sim.set_by_name(name, value).unwrap();
    }
    let model = sim.model().unwrap().clone();
    let ratio = model.cage_speed_ratio();
    let slip = CageSlip::new(0.1, 21, 8);
    let mut inputs = Inputs::held(200.0, [0.0; 2]);
    inputs.speed_rate = 3000.0;
    let (mut outer_hits, mut knots, mut inner_hits) = (0, 0, 0);
    for k in 0..400 {
        let mut y = State::zeros();
        y[CAGE_ANGLE] = 0.37 + 0.173 * k as f64;
        y[SHAFT_ANGLE] = 1.1 * k as f64;
        // No contact: the rotor is centred, so only edges and knots count.
        let (tau, kind) = model.next_defect_edge(0.0, &y, &inputs, 1e-2).unwrap();
        let advance = |tau: f64| {
            let d_phi = inputs.speed_rad_s * tau + 0.5 * inputs.speed_rate * tau * tau;
            (y[CAGE_ANGLE] + ratio * d_phi, y[SHAFT_ANGLE] + d_phi)
        };
        let (cage, shaft) = advance(tau);
        let outer = slipped_ball_angles(&slip, cage, 1.0, 8);
        let inner = slipped_ball_angles(&slip, cage, shaft + 0.1, 8);
        let on_edge = |angles: &[f64]| {
            angles
                .iter()
                .any(|&u| [0.0, 0.05, TAU].iter().any(|e| (u - e).abs() < 1e-9))
        };
        match kind {
            EdgeCrossing::SlipKnot => {
                let q = cage / slip.spacing();
                assert!((q - q.round()).abs() < 1e-9, "knot at θ_c = {cage}");
                knots += 1;
            }
            EdgeCrossing::Entry | EdgeCrossing::Exit => {
                let (o, i) = (on_edge(&outer), on_edge(&inner));
                assert!(o || i, "state {k}: τ = {tau} ends on no edge ({kind:?})");
                outer_hits += o as usize;
                inner_hits += i as usize;
            }
            EdgeCrossing::ContactSwitch => panic!("no ball is loaded"),
        }
        // No ball crosses an edge before τ: sample the passage finely.
        let inside = |tau: f64| {
            let (cage, shaft) = advance(tau);
            let o = slipped_ball_angles(&slip, cage, 1.0, 8);
            let i = slipped_ball_angles(&slip, cage, shaft + 0.1, 8);
            (
                o.iter().map(|&u| u < 0.05).collect::<Vec<_>>(),
                i.iter().map(|&u| u < 0.05).collect::<Vec<_>>(),
            )
        };
        let before = inside(1e-12 * tau);
        for s in 1..200 {
            assert_eq!(
                inside(tau * s as f64 / 200.0),
                before,
                "state {k}, step {s}"
            );
        }
    }
    println!("{outer_hits} outer and {inner_hits} inner edges, {knots} knots landed");
    assert!(outer_hits > 20 && inner_hits > 20 && knots > 20);
}

#[test]
fn with_slip_every_defect_passage_at_1000_rad_s_ends_solver_steps() {
    // The vertical spindle (2.4 µs passages) with 2 % slip, 0.05 s: the
    // passages counted from the slipped kinematics alone, by a 10 ns scan,
    // against the steps the solver ended on defect edges.
    let duration = 0.05;
    let mut sim = scenario("spindle_outer").instantiate().unwrap();
    sim.set_by_name("bearing.slip", 0.02).unwrap();
    sim.set_by_name("bearing.slipSeed", 17.0).unwrap();
    sim.initialize(0.0).unwrap();
    let speed = sim.get_real(var::SHAFT_SPEED).unwrap();
    let width = sim.get_real(var::BEARING1_OUTER_WIDTH).unwrap();
    let edge = sim.get_real(var::BEARING1_OUTER_ANGLE).unwrap();
    let ratio = sim.model().unwrap().cage_speed_ratio();
    let slip = CageSlip::new(0.02, 17, 8);
    let scan = 5_000_000;
    let mut inside = [false; 8];
    let mut passages = 0;
    for k in 0..=scan {
        let t = duration * k as f64 / scan as f64;
        let angles = slipped_ball_angles(&slip, ratio * speed * t, edge, 8);
        for (j, u) in angles.iter().enumerate() {
            let now = *u < width;
            if now && !inside[j] && k > 0 {
                passages += 1;
            }
            inside[j] = now;
        }
    }
    common::record(&mut sim, 1e-5, (duration / 1e-5).round() as usize, &[]);
    let stats = sim.solver_stats();
    println!(
        "{passages} passages with slip; solver: {} entries, {} exits, {} steps",
        stats.defect_entries, stats.defect_exits, stats.accepted_steps
    );
    // Without slip there are 27 (tests/physics_defect_passages.rs).
    assert!((25..=29).contains(&passages), "{passages}");
    assert_eq!(stats.defect_entries as usize, passages);
    assert_eq!(stats.defect_exits as usize, passages);
}
