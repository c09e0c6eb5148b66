//! With a varying speed the shaft and cage angles are the
//! integrals of the kinematics (φ_s = ∫ω_s dt, θ_c = ∫ω_bc dt), never ω t.

use bearing_rotor::model::state::{CAGE_ANGLE, SHAFT_ANGLE};
use bearing_rotor::variables as var;
use bearing_rotor_scenario::Scenario;
use bearing_rotor_test_support::scenario_file;

const RATIO: f64 = 0.5 * (1.0 - 0.0072 / 0.0449);

#[test]
fn speed_ramp_angles_are_the_integrals_of_the_kinematics() {
    // 20 → 300 rad/s over 0.5 s, then held: φ_s = 20 t + 280 t²/(2·0.5).
    let scenario = Scenario::parse(
        r#"{"parameters": {"unbalance.mass": 0.01},
            "stop_time": 0.8, "output_interval": 1e-3,
            "inputs": {"time": [0, 0.5], "shaft.speed": [20, 300]}}"#,
    )
    .unwrap();
    let alpha = 280.0 / 0.5;
    let expected_shaft_angle = |t: f64| {
        if t <= 0.5 {
            20.0 * t + 0.5 * alpha * t * t
        } else {
            20.0 * 0.5 + 0.5 * alpha * 0.25 + 300.0 * (t - 0.5)
        }
    };
    let mut checked = 0;
    scenario
        .run(
            |t, sim| {
                let phi = sim.state()[SHAFT_ANGLE];
                let cage = sim.state()[CAGE_ANGLE];
                let expected = expected_shaft_angle(t);
                assert!(
                    (phi - expected).abs() < 1e-9 * expected.max(1.0),
                    "t = {t}: φ_s = {phi}, ∫ω = {expected}"
                );
                assert!(
                    (cage - RATIO * expected).abs() < 1e-9 * expected.max(1.0),
                    "t = {t}: θ_c = {cage}"
                );
                assert_eq!(sim.get_real(var::SHAFT_ANGLE).unwrap(), phi);
                checked += 1;
            },
            |_| {},
        )
        .unwrap();
    assert_eq!(checked, 801);
}

#[test]
fn held_speed_steps_integrate_piecewise() {
    // The FMU's way: the master sets a new speed at each communication point.
    let mut sim = Scenario::load(&scenario_file("weight_outer"))
        .unwrap()
        .instantiate()
        .unwrap();
    let mut integral = 0.0;
    for k in 0..200 {
        let speed = 20.0 + 3.0 * (k as f64 * 0.1).sin() * k as f64;
        let h = 1e-4 * (1.0 + (k % 7) as f64);
        sim.set_real(var::SHAFT_SPEED, speed).unwrap();
        sim.do_step(h).unwrap();
        integral += speed * h;
        let phi = sim.state()[SHAFT_ANGLE];
        assert!((phi - integral).abs() < 1e-12 * integral.max(1.0));
        assert!((sim.state()[CAGE_ANGLE] - RATIO * integral).abs() < 1e-12 * integral.max(1.0));
    }
}

#[test]
fn unbalance_force_includes_the_angular_acceleration_term() {
    // A free rotor (no gravity, nothing touching yet) at φ_s = 0, ω = 0,
    // α = 1000 rad/s²: the unbalance force is m_u e_u (0, −α), docs/design/MODEL.md.
    let mut sim = bearing_rotor::Simulation::new();
    sim.set_by_name("gravity.y", 0.0).unwrap();
    sim.set_by_name("shaft.speed", 0.0).unwrap();
    sim.set_by_name("rotor.damping", 0.0).unwrap();
    sim.initialize(0.0).unwrap();
    sim.set_speed_rate(1000.0).unwrap();
    let h = 1e-5;
    sim.do_step(h).unwrap();
    // Over a short step from rest: v_y ≈ −m_u e_u α h / m_s (ω² term is O(h²) here).
    let expected = -0.01 * 5e-4 * 1000.0 * h / 3.0;
    let vy =
        sim.state()[bearing_rotor::model::state::ROTOR_Y + bearing_rotor::model::state::VELOCITY];
    assert!(
        (vy - expected).abs() < 1e-3 * expected.abs(),
        "v_y = {vy}, expected {expected}"
    );
}
