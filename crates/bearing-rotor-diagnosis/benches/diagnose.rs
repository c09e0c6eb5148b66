//! Benchmark: diagnosing 10 s of 50 kHz data (the target: well under a
//! second). Simulates case 1 of docs/design/MODEL.md for 10.5 s once (the first 0.5 s are
//! the dropped transient, so 10 s are analysed) and its defect-free
//! baseline, then times `diagnosis::analyse` — kurtogram, band-pass,
//! envelope, spectrum, lines, decision — over several runs, against the
//! baseline and without one (pre-whitening and the comb tests), and
//! without one with the FFT planner kept from run to run.
//!
//! Run with `cargo bench --bench diagnose`.

use std::time::Instant;

use bearing_rotor::variables::names;
use bearing_rotor_diagnosis::fourier::Fourier;
use bearing_rotor_diagnosis::simulated::scenario_frequencies;
use bearing_rotor_diagnosis::simulated::{defect_free, simulate_signal};
use bearing_rotor_diagnosis::{analyse, analyse_with, Settings, Skip};
use bearing_rotor_scenario::Scenario;

fn main() {
    let mut scenario =
        Scenario::parse(include_str!("../../../scenarios/weight_outer.json")).unwrap();
    scenario.stop_time = 10.5;
    let started = Instant::now();
    let record = simulate_signal(&scenario, names::RESONATOR1_AY).unwrap();
    let baseline = simulate_signal(
        &defect_free(&scenario, 50_000.0, 10.5),
        names::RESONATOR1_AY,
    )
    .unwrap();
    println!(
        "simulated 2 x {:.1} s at {:.0} Hz in {:.2} s (not part of the figure)",
        record.duration_s(),
        record.sample_rate_hz,
        started.elapsed().as_secs_f64()
    );
    let frequencies = scenario_frequencies(&scenario).unwrap();
    // The first 0.5 s dropped: 10 s analysed.
    let settings = Settings {
        skip_s: Some(0.5),
        ..Settings::default()
    };
    let analysed_s = analyse(&record, None, &frequencies, &settings)
        .unwrap()
        .duration_s;
    let (mut times, verdict) = timed(|| {
        analyse(&record, Some(&baseline), &frequencies, &settings)
            .unwrap()
            .decision
            .defect
            .name()
    });
    assert_eq!(verdict, "outer");
    report("against the defect-free twin", analysed_s, &mut times);
    // The same record as a measurement without a baseline: pre-whitened,
    // the combs searched and tested.
    let (mut times, verdict) = timed(|| {
        analyse(&record, None, &frequencies, &settings)
            .unwrap()
            .decision
            .defect
            .name()
    });
    report(
        &format!("without a baseline (pre-whitened, combs; verdict {verdict})"),
        analysed_s,
        &mut times,
    );
    // A caller that diagnoses many records of one length (a sweep's
    // scoring) can keep one planner: every transform is then planned once
    // for all of them, and each analysis only transforms.
    let mut fourier = Fourier::new();
    let skip = Skip::given(0.5);
    let (mut times, verdict) = timed(|| {
        analyse_with(&mut fourier, &record, None, &frequencies, &settings, skip)
            .unwrap()
            .decision
            .defect
            .name()
    });
    report(
        &format!("without a baseline, one planner kept across the runs (verdict {verdict})"),
        analysed_s,
        &mut times,
    );
}

/// Runs `analysis` 7 times: the wall time of each run [s], and the last
/// run's verdict.
fn timed(mut analysis: impl FnMut() -> &'static str) -> (Vec<f64>, &'static str) {
    let mut verdict = "";
    let times = (0..7)
        .map(|_| {
            let t = Instant::now();
            verdict = analysis();
            t.elapsed().as_secs_f64()
        })
        .collect();
    (times, verdict)
}

fn report(what: &str, analysed_s: f64, times: &mut [f64]) {
    times.sort_by(f64::total_cmp);
    println!(
        "diagnose 10 s of 50 kHz data {what} ({analysed_s:.3} s analysed): median {:.0} ms, min {:.0} ms, max {:.0} ms over {} runs",
        1e3 * times[times.len() / 2],
        1e3 * times[0],
        1e3 * times[times.len() - 1],
        times.len()
    );
}
