//! Why slip matters for envelope analysis (README, Randall & Antoni 2011):
//! under pure rolling the impacts of the weight-dominant outer-race case
//! repeat exactly every 1/f_o, so even the raw resonator signal has a line
//! spectrum, harmonics n f_o around the 14.8 kHz resonance (n ≈ 1400).
//! With 1.5 % random slip those harmonics are gone — the raw spectrum is a
//! smeared band — while the envelope spectrum keeps its line at f_o: the
//! signal is cyclostationary, not periodic.

mod diagnosis_common;

use bearing_rotor::model::FaultFrequencies;
use bearing_rotor_diagnosis::envelope_spectrum::amplitude_spectrum;
use bearing_rotor_diagnosis::fourier::Fourier;
use bearing_rotor_diagnosis::{analyse, Record, Settings};
use diagnosis_common::scenario;

const FS: f64 = 50_000.0;

/// resonator1.ay of the weight/outer case, 2 s, with `slip`; the first
/// 0.5 s (start-up) dropped.
fn resonator(slip: f64) -> Vec<f64> {
    let mut s = scenario("weight_outer");
    s.stop_time = 2.0;
    s.parameters.push(("bearing.slip".into(), slip));
    s.parameters.push(("bearing.slipSeed".into(), 3.0));
    let mut x = Vec::new();
    s.run(
        |t, sim| {
            if t >= 0.5 {
                x.push(sim.get_by_name("resonator1.ay").unwrap());
            }
        },
        |_| {},
    )
    .unwrap();
    x
}

/// The fraction of the raw spectrum's power in 13-16.5 kHz that lies
/// within 2 Hz (the Hann main lobe of the 1.5 s record is ±1.3 Hz) of a
/// harmonic of f_o.
fn harmonic_fraction(x: &[f64], f_o: f64) -> f64 {
    let s = amplitude_spectrum(&mut Fourier::new(), x, FS, 16_500.0);
    let (mut near, mut total) = (0.0, 0.0);
    for (k, a) in s.amplitude.iter().enumerate() {
        let f = s.frequency(k);
        if f < 13_000.0 {
            continue;
        }
        let p = a * a;
        total += p;
        if (f - f_o * (f / f_o).round()).abs() <= 2.0 {
            near += p;
        }
    }
    near / total
}

fn envelope_line(x: &[f64], frequencies: &FaultFrequencies) -> f64 {
    let record = Record {
        sample_rate_hz: FS,
        start_time_s: 0.0,
        samples: x.to_vec(),
    };
    let settings = Settings {
        skip_s: Some(0.0),
        band_hz: Some((12_500.0, 16_667.0)),
        // The plain envelope of the given band: what slip does to it.
        prewhiten: false,
        ..Settings::default()
    };
    analyse(&record, None, frequencies, &settings)
        .unwrap()
        .evidence
        .outer
        .carrier
}

#[test]
fn slip_smears_the_raw_spectrum_but_not_the_envelope_spectrum() {
    let mut sim = scenario("weight_outer").instantiate().unwrap();
    let model = sim.model().unwrap().clone();
    let frequencies = FaultFrequencies::new(&model.parameters().bearing, 20.0);
    let f_o = frequencies.outer_race_hz;
    let rolling = resonator(0.0);
    let slipping = resonator(0.015);
    let (raw_rolling, raw_slipping) = (
        harmonic_fraction(&rolling, f_o),
        harmonic_fraction(&slipping, f_o),
    );
    let (env_rolling, env_slipping) = (
        envelope_line(&rolling, &frequencies),
        envelope_line(&slipping, &frequencies),
    );
    println!(
        "raw power within 2 Hz of n f_o (13-16.5 kHz): rolling {raw_rolling:.3}, slip 1.5 % {raw_slipping:.3} \
         (4 Hz of every {f_o:.2} Hz: {:.3}); envelope f_o line: rolling {env_rolling:.3e}, slip {env_slipping:.3e}",
        4.0 / f_o
    );
    assert!(raw_rolling > 0.9, "{raw_rolling}");
    // A spectrum without lines puts 4 Hz / f_o = 0.374 of its power there.
    assert!(raw_slipping < 1.2 * 4.0 / f_o, "{raw_slipping}");
    assert!(
        (env_slipping / env_rolling - 1.0).abs() < 0.1,
        "{env_slipping} vs {env_rolling}"
    );
}
