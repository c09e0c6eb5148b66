//! Diagnoses a raw little-endian f32 sample file of a measured record:
//! `cargo run --release --example diagnose_raw -- FILE RATE_HZ RPM BALLS
//! BALL_DIAMETER_M PITCH_DIAMETER_M` prints the report's JSON. For trying
//! the analysis on records converted from other formats.

use bearing_rotor_diagnosis::measured::diagnose_measured;
use bearing_rotor_diagnosis::report::diagnosis_json;
use bearing_rotor_diagnosis::{Geometry, Measurement, Record, Settings, Speed, DEFAULT_UNIT};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 6 {
        eprintln!("usage: diagnose_raw FILE RATE_HZ RPM BALLS BALL_DIAMETER_M PITCH_DIAMETER_M");
        std::process::exit(2);
    }
    let number = |i: usize| -> f64 {
        args[i].parse().unwrap_or_else(|_| {
            eprintln!("argument {} ({}) is not a number", i + 1, args[i]);
            std::process::exit(2)
        })
    };
    let bytes = std::fs::read(&args[0]).unwrap_or_else(|e| {
        eprintln!("{}: {e}", args[0]);
        std::process::exit(1)
    });
    let samples: Vec<f64> = bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64)
        .collect();
    let record = Record::from_samples(samples, number(1), 0.0).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let geometry = Geometry {
        balls: number(3) as usize,
        ball_diameter_m: number(4),
        pitch_diameter_m: number(5),
        contact_angle_rad: 0.0,
    };
    let speed = Speed::Constant(number(2) * std::f64::consts::TAU / 60.0);
    let measurement = Measurement::new(record, DEFAULT_UNIT, Some(speed)).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let started = std::time::Instant::now();
    match diagnose_measured(&measurement, &geometry, None, &Settings::default()) {
        Ok(analysis) => {
            let mut json = diagnosis_json(&analysis, "signal");
            json["seconds"] = started.elapsed().as_secs_f64().into();
            println!("{json}");
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1)
        }
    }
}
