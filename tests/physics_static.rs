//! The settled response under weight alone equals the
//! static solution of the force balance of Eq. 3, solved here by Newton's
//! method independently of the model code; and with zero clearance the
//! most loaded ball carries Stribeck's discrete-sum share of the load.

use std::f64::consts::{PI, TAU};

use bearing_rotor::model::state::{CAGE_ANGLE, PEDESTAL_Y, ROTOR_X, ROTOR_Y};
use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use nalgebra::{Matrix2, Vector2};

const ROTOR_MASS: f64 = 3.0;
const GRAVITY: f64 = 9.81;
const CONTACT_STIFFNESS: f64 = 8e9;
const PEDESTAL_STIFFNESS: f64 = 15e6;
const BALLS: usize = 8;

/// Weight only, no defect, no unbalance, at `speed`.
fn weight_only(speed: f64, clearance: f64) -> Simulation {
    // (weight only: gravity.y at its start value, -9.81)
    let mut sim = Simulation::new();
    sim.set_by_name("unbalance.mass", 0.0).unwrap();
    sim.set_by_name("bearing1.outer.depth", 0.0).unwrap();
    sim.set_by_name("bearing.clearance", clearance).unwrap();
    sim.set_by_name("shaft.speed", speed).unwrap();
    sim.initialize(0.0).unwrap();
    sim
}

fn settle(sim: &mut Simulation, duration: f64) {
    let h = 1e-4;
    let steps = (duration / h).round() as usize;
    for _ in 0..steps {
        sim.do_step(h).unwrap();
    }
}

/// The ball angles for a cage angle.
fn ball_angles(cage: f64) -> Vec<f64> {
    (0..BALLS)
        .map(|j| cage + TAU * j as f64 / BALLS as f64)
        .collect()
}

/// Eq. 3 for a rotor displacement d relative to the pedestal, with its Jacobian.
fn bearing_force(d: Vector2<f64>, angles: &[f64], clearance: f64) -> (Vector2<f64>, Matrix2<f64>) {
    let mut force = Vector2::zeros();
    let mut jacobian = Matrix2::zeros();
    for &theta in angles {
        let e = Vector2::new(theta.cos(), theta.sin());
        let delta = d.dot(&e) - clearance;
        if delta > 0.0 {
            force += CONTACT_STIFFNESS * delta.powf(1.5) * e;
            jacobian += 1.5 * CONTACT_STIFFNESS * delta.sqrt() * e * e.transpose();
        }
    }
    (force, jacobian)
}

/// Solves F_b(d) = target by damped Newton iteration from a displacement
/// along the load that already closes the clearance.
fn static_displacement(target: Vector2<f64>, angles: &[f64], clearance: f64) -> Vector2<f64> {
    let direction = target.normalize();
    let mut d = direction * (clearance.max(0.0) + 2e-6);
    for _ in 0..200 {
        let (f, j) = bearing_force(d, angles, clearance);
        let residual = f - target;
        if residual.norm() < 1e-10 * target.norm() {
            return d;
        }
        // With a single loaded ball the bearing has no stiffness across the
        // load; the pseudo-inverse then keeps that component unchanged.
        let step = j
            .pseudo_inverse(1e-6 * j.norm())
            .expect("SVD of a 2x2 matrix")
            * residual;
        let mut scale = 1.0;
        while scale > 1e-6 {
            let candidate = d - scale * step;
            if (bearing_force(candidate, angles, clearance).0 - target).norm() < residual.norm() {
                d = candidate;
                break;
            }
            scale *= 0.5;
        }
    }
    panic!("Newton iteration did not converge");
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Turns the shaft at 20 rad/s until the cage has turned by `cage_angle`,
/// stops it and lets the system settle under weight alone.
fn settled_at_cage_angle(cage_angle: f64, clearance: f64) -> Simulation {
    let mut sim = weight_only(20.0, clearance);
    let cage_speed = 20.0 * 0.5 * (1.0 - 0.0072 / 0.0449);
    sim.do_step(cage_angle / cage_speed).unwrap();
    sim.set_real(var::SHAFT_SPEED, 0.0).unwrap();
    settle(&mut sim, 0.4);
    assert!((sim.state()[CAGE_ANGLE] - cage_angle).abs() < 1e-12);
    sim
}

fn check_static_solution(cage_angle: f64, tolerance: f64) -> f64 {
    let clearance = 1e-5;
    let mut sim = settled_at_cage_angle(cage_angle, clearance);
    let state = *sim.state();
    let angles = ball_angles(state[CAGE_ANGLE]);
    // Each bearing carries half the weight (F_b1 = F_b2 = m_s g / 2); the
    // pedestal spring carries it to ground.
    let target = Vector2::new(0.0, -ROTOR_MASS * GRAVITY / 2.0);
    let d = static_displacement(target, &angles, clearance);
    let pedestal_y = target.y / PEDESTAL_STIFFNESS;
    let rotor = Vector2::new(state[ROTOR_X], state[ROTOR_Y]);
    eprintln!(
        "cage {cage_angle}: rotor ({:e}, {:e}), static ({:e}, {:e}); pedestal y {:e}, static {pedestal_y:e}",
        rotor.x,
        rotor.y,
        d.x,
        pedestal_y + d.y,
        state[PEDESTAL_Y[0]]
    );
    assert!(relative(state[PEDESTAL_Y[0]], pedestal_y) < tolerance);
    assert!(relative(state[PEDESTAL_Y[1]], pedestal_y) < tolerance);
    assert!(relative(rotor.y, pedestal_y + d.y) < tolerance);
    // The figure of docs/design/MODEL.md#gravity-on-the-rotor for the pedestal.
    assert!(relative(pedestal_y, -9.81e-7) < 1e-9);
    let loads = sim.ball_loads(0).unwrap();
    let q_max = loads.forces().iter().cloned().fold(0.0, f64::max);
    let mut loaded = 0;
    for (j, &theta) in angles.iter().enumerate() {
        let e = Vector2::new(theta.cos(), theta.sin());
        let expected = CONTACT_STIFFNESS * (d.dot(&e) - clearance).max(0.0).powf(1.5);
        let simulated = loads.forces()[j];
        loaded += usize::from(expected > 0.0);
        assert!(
            (simulated - expected).abs() < tolerance * q_max,
            "ball {j}: simulated {simulated} N, static {expected} N"
        );
    }
    assert!(loaded >= 1);
    // With one loaded ball the bearing has no stiffness across the load:
    // the rotor's x position is neutral (it keeps wherever the spin-up left
    // it), so x is compared only when two or more balls carry the load.
    if loaded >= 2 {
        assert!((rotor.x - d.x).abs() < tolerance * d.norm());
    }
    let (fx, fy) = (
        sim.get_real(var::BEARING1_FX).unwrap(),
        sim.get_real(var::BEARING1_FY).unwrap(),
    );
    assert!(relative(fy, target.y) < tolerance && fx.abs() < tolerance * target.y.abs());
    rotor.y
}

#[test]
fn settled_state_with_two_balls_straddling_the_load_equals_static_force_balance() {
    // Cage turned by π/8: balls at 3π/2 ± π/8 share the weight.
    let rotor_y = check_static_solution(PI / 8.0, 1e-6);
    // docs/design/MODEL.md#gravity-on-the-rotor: the settled rotor sits at y_s ≈ −1.28e-5 m.
    assert!(relative(rotor_y, -1.28e-5) < 0.01, "rotor y {rotor_y}");
}

#[test]
fn settled_state_with_one_ball_under_the_load_equals_static_force_balance() {
    // Cage turned by π/4 (one ball spacing): one ball straight under the load.
    check_static_solution(PI / 4.0, 1e-6);
}

#[test]
fn zero_clearance_load_share_is_stribecks_discrete_sum() {
    // Zero clearance, Z = 8, one ball (ball 7, at 3π/2) straight under the
    // load: δ_ψ = δ_max cos ψ, so F_r = Q_max Σ cos^{5/2} ψ_j over the loaded
    // balls, and Z Q_max / F_r = 8 / (1 + 2 cos^{5/2}(π/4)) = 4.3457.
    let expected: f64 = BALLS as f64 / (1.0 + 2.0 * (PI / 4.0).cos().powf(2.5));
    assert!((expected - 4.346).abs() < 5e-4);
    let mut sim = weight_only(0.0, 0.0);
    settle(&mut sim, 0.4);
    let loads = sim.ball_loads(0).unwrap();
    let q_max = loads.forces().iter().cloned().fold(0.0, f64::max);
    let radial_load = ROTOR_MASS * GRAVITY / 2.0;
    let ratio = BALLS as f64 * q_max / radial_load;
    eprintln!("Z Q_max / F_r = {ratio} (Stribeck {expected})");
    assert!(relative(ratio, expected) < 5e-3);
    // The most loaded ball is the one at the bottom.
    let bottom = loads.forces().iter().position(|&q| q == q_max).unwrap();
    assert!((loads.angle_rad[bottom] - 1.5 * PI).abs() < 1e-9);
}
