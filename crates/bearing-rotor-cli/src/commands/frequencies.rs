//! `bearing-rotor frequencies SCENARIO.json [--json]`: the characteristic
//! frequencies of the scenario's bearings at its shaft speed.

use std::path::PathBuf;

use bearing_rotor::variables::names;
use bearing_rotor_diagnosis::report::frequencies_json;
use bearing_rotor_diagnosis::simulated::scenario_frequencies;
use bearing_rotor_scenario::Scenario;

/// Print the shaft, cage (FTF), ball-pass (BPFO, BPFI) and ball-spin (BSF)
/// frequencies of the scenario's bearings at its shaft speed.
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (its bearing geometry and shaft speed are used; a
    /// speed table is read at t = 0).
    pub scenario: PathBuf,
    /// Print one JSON object (Hz) instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Prints the table (or JSON).
pub fn run(args: Args) -> Result<(), String> {
    let scenario = Scenario::load(&args.scenario)?;
    let f = scenario_frequencies(&scenario)?;
    if scenario.inputs.is_some() {
        eprintln!("note: the speed follows an input table; frequencies are at t = 0");
    }
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&frequencies_json(&f)).expect("JSON of numbers")
        );
        return Ok(());
    }
    let speed = scenario.value_of(names::SHAFT_SPEED).unwrap_or(0.0);
    println!("shaft speed {speed} rad/s (contact angle 0)");
    for (name, symbol, hz) in [
        ("shaft", "f_s", f.shaft_hz),
        ("cage (FTF)", "f_c", f.cage_hz),
        ("ball pass, outer race (BPFO)", "f_o", f.outer_race_hz),
        ("ball pass, inner race (BPFI)", "f_i", f.inner_race_hz),
        ("ball spin (BSF)", "f_bsf", f.ball_spin_hz),
    ] {
        println!(
            "  {name:<30} {symbol:<5} {hz:>12.4} Hz  {:>10.4} x f_s",
            hz / f.shaft_hz.max(f64::MIN_POSITIVE)
        );
    }
    Ok(())
}
