//! The pedestal-resonator pair vibrates freely at the
//! frequencies and damping ratios of its 2-DOF eigenvalues (Eq. 4, rows 4-5,
//! with the bearing force absent). The matrix is written here from Eq. 4 in
//! absolute coordinates, independently of the model's relative resonator
//! coordinate; each mode is started from its own eigenvector, so the
//! response is one damped sinusoid whose frequency (zero crossings) and
//! decay (successive peaks) are measured from the simulated signal.

use bearing_rotor::model::state::{PEDESTAL_X, PEDESTAL_Y, RESONATOR_DEFLECTION, VELOCITY};
use bearing_rotor::model::State;
use bearing_rotor::Simulation;
use nalgebra::{Complex, Matrix4, Vector4};

const PEDESTAL_MASS: f64 = 12.638;
const PEDESTAL_STIFFNESS: f64 = 15e6;
const PEDESTAL_DAMPING: f64 = 2210.0;
const RESONATOR_MASS: f64 = 1.0;
const RESONATOR_STIFFNESS: f64 = 8e9;
const RESONATOR_DAMPING: f64 = 9500.0;

/// d/dt [y_p, y_r, ẏ_p, ẏ_r] of Eq. 4 rows 4-5 with F_by = 0.
fn system_matrix() -> Matrix4<f64> {
    let (mp, kp, cp) = (PEDESTAL_MASS, PEDESTAL_STIFFNESS, PEDESTAL_DAMPING);
    let (mr, kr, cr) = (RESONATOR_MASS, RESONATOR_STIFFNESS, RESONATOR_DAMPING);
    #[rustfmt::skip]
    let a = Matrix4::new(
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0,
        -(kp + kr) / mp, kr / mp, -(cp + cr) / mp, cr / mp,
        kr / mr, -kr / mr, cr / mr, -cr / mr,
    );
    a
}

/// The eigenvalue with positive imaginary part near `omega` and its eigenvector,
/// by inverse iteration on (A − λ I) in complex arithmetic.
fn mode_near(omega: f64) -> (Complex<f64>, Vector4<Complex<f64>>) {
    let a = system_matrix().map(|x| Complex::new(x, 0.0));
    let eigenvalues = system_matrix().complex_eigenvalues();
    let lambda = *eigenvalues
        .iter()
        .filter(|l| l.im > 0.0)
        .min_by(|x, y| (x.im - omega).abs().total_cmp(&(y.im - omega).abs()))
        .unwrap();
    let shifted = a - Matrix4::identity().map(|x: f64| Complex::new(x, 0.0))
        * (lambda * Complex::new(1.0 + 1e-9, 0.0));
    let lu = shifted.lu();
    let mut v = Vector4::from_element(Complex::new(1.0, 0.0));
    for _ in 0..4 {
        v = lu.solve(&v).unwrap();
        v /= Complex::new(v.norm(), 0.0);
    }
    (lambda, v)
}

/// Zero crossings (upward) by linear interpolation, and the peak values.
fn crossings_and_peaks(signal: &[f64], h: f64) -> (Vec<f64>, Vec<f64>) {
    let mut crossings = Vec::new();
    let mut peaks = Vec::new();
    for k in 1..signal.len() - 1 {
        let (a, b) = (signal[k - 1], signal[k]);
        if a < 0.0 && b >= 0.0 {
            crossings.push((k as f64 - 1.0 + a / (a - b)) * h);
        }
        let c = signal[k + 1];
        if b > a && b >= c && b > 0.0 {
            // Parabolic interpolation of the peak value.
            let curvature = a - 2.0 * b + c;
            let offset = 0.5 * (a - c) / curvature;
            peaks.push(b - 0.25 * (a - c) * offset);
        }
    }
    (crossings, peaks)
}

/// Simulates free vibration from the real part of the mode's eigenvector and
/// returns the measured (damped angular frequency, damping ratio).
fn measure(
    lambda: Complex<f64>,
    v: Vector4<Complex<f64>>,
    periods: usize,
    samples_per_period: usize,
) -> (f64, f64) {
    let mut sim = Simulation::new();
    for (name, value) in [
        ("gravity.y", 0.0),
        ("unbalance.mass", 0.0),
        ("bearing1.outer.depth", 0.0),
        ("shaft.speed", 0.0),
    ] {
        sim.set_by_name(name, value).unwrap();
    }
    sim.initialize(0.0).unwrap();
    // Scale so that the pedestal moves 0.1 µm: far inside the 10 µm
    // clearance, so no ball touches and F_b = 0.
    let scale = Complex::new(1e-7 / v[0].norm().max(v[1].norm()), 0.0);
    let x = (v * scale).map(|c| c.re);
    let mut state = State::zeros();
    state[PEDESTAL_Y[0]] = x[0];
    state[RESONATOR_DEFLECTION[0]] = x[1] - x[0];
    state[PEDESTAL_Y[0] + VELOCITY] = x[2];
    state[RESONATOR_DEFLECTION[0] + VELOCITY] = x[3] - x[2];
    sim.set_state(state).unwrap();
    let period = std::f64::consts::TAU / lambda.im;
    let h = period / samples_per_period as f64;
    let mut signal = Vec::new();
    for _ in 0..periods * samples_per_period {
        sim.do_step(h).unwrap();
        // The resonator's absolute displacement y_r = y_p + r.
        signal.push(sim.state()[PEDESTAL_Y[0]] + sim.state()[RESONATOR_DEFLECTION[0]]);
        assert_eq!(
            sim.state()[PEDESTAL_X[0]],
            0.0,
            "no force reaches the x direction"
        );
    }
    let (crossings, peaks) = crossings_and_peaks(&signal, h);
    let n = crossings.len() - 1;
    let measured_period = (crossings[n] - crossings[0]) / n as f64;
    let omega_d = std::f64::consts::TAU / measured_period;
    let m = peaks.len() - 1;
    let sigma = (peaks[m] / peaks[0]).ln() / (m as f64 * measured_period);
    // λ = σ ± i ω_d, ζ = −σ / |λ|.
    let zeta = -sigma / (sigma * sigma + omega_d * omega_d).sqrt();
    (omega_d, zeta)
}

fn check_mode(omega_guess: f64, periods: usize) {
    let (lambda, v) = mode_near(omega_guess);
    let expected_zeta = -lambda.re / lambda.norm();
    let (omega_d, zeta) = measure(lambda, v, periods, 200);
    eprintln!(
        "mode {:.1} Hz: measured {:.3} Hz, zeta {zeta:.5} (eigenvalue zeta {expected_zeta:.5})",
        lambda.im / std::f64::consts::TAU,
        omega_d / std::f64::consts::TAU
    );
    assert!((omega_d - lambda.im).abs() < 5e-3 * lambda.im);
    assert!((zeta - expected_zeta).abs() < 5e-3 * expected_zeta);
}

#[test]
fn pedestal_mode_matches_eigenvalue() {
    // ~167 Hz: pedestal and resonator moving together on k_p.
    check_mode(2.0 * std::f64::consts::PI * 167.0, 8);
}

#[test]
fn resonator_mode_matches_eigenvalue() {
    // ~14.8 kHz (docs/design/MODEL.md#numerical-facts-that-shape-the-solver): the resonator against the pedestal.
    let (lambda, _) = mode_near(2.0 * std::f64::consts::PI * 14_800.0);
    assert!((lambda.im / std::f64::consts::TAU - 14_800.0).abs() < 100.0);
    check_mode(lambda.im, 8);
}
