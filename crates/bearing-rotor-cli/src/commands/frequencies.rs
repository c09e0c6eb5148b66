//! `bearing-rotor frequencies`: the characteristic frequencies of a
//! bearing at a shaft speed, from a scenario (`frequencies SCENARIO.json`)
//! or from the geometry and speed alone (`frequencies --balls N
//! --ball-diameter M --pitch-diameter M [--contact-angle DEG] (--rpm RPM |
//! --speed RAD_S)`).

use std::path::PathBuf;

use bearing_rotor::model::FaultFrequencies;
use bearing_rotor::variables::names;
use bearing_rotor_diagnosis::report::frequencies_json;
use bearing_rotor_diagnosis::simulated::scenario_frequencies;
use bearing_rotor_diagnosis::{Field, Speed};
use bearing_rotor_scenario::Scenario;

use super::bearing_options::BearingOptions;
use super::record_files::flag;
use crate::standard_output::print_line;
use crate::Failure;

/// Print the shaft, cage (FTF), ball-pass (BPFO, BPFI) and ball-spin (BSF)
/// frequencies of a bearing: the scenario's at its shaft speed, or the
/// given geometry's at the given speed.
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (its bearing geometry and shaft speed are used; a
    /// speed table is read at t = 0). Omit it to give the geometry and
    /// speed instead.
    #[arg(required_unless_present_any = ["balls", "ball_diameter", "pitch_diameter",
                                         "contact_angle", "speed", "rpm"],
          conflicts_with_all = ["balls", "ball_diameter", "pitch_diameter",
                                "contact_angle", "speed", "rpm"])]
    pub scenario: Option<PathBuf>,
    /// Print one JSON object (Hz) instead of the table.
    #[arg(long)]
    pub json: bool,
    /// The bearing and its speed, when no scenario gives them.
    #[command(flatten, next_help_heading = "Without a scenario")]
    pub bearing: BearingOptions,
}

/// Prints the table (or JSON).
pub fn run(args: Args) -> Result<(), Failure> {
    let (f, speed, contact_angle_deg) = match &args.scenario {
        Some(path) => {
            let scenario = Scenario::load(path).map_err(String::from)?;
            let f = scenario_frequencies(&scenario)?;
            if scenario.inputs.is_some() {
                eprintln!("note: the speed follows an input table; frequencies are at t = 0");
            }
            let speed = scenario.value_of(names::SHAFT_SPEED).unwrap_or(0.0);
            let contact_angle_rad = scenario
                .value_of(names::BEARING_CONTACT_ANGLE)
                .unwrap_or(0.0);
            (f, speed, contact_angle_rad.to_degrees())
        }
        None => geometry_frequencies(&args.bearing)?,
    };
    if args.json {
        let json = serde_json::to_string_pretty(&frequencies_json(&f)).expect("JSON of numbers");
        return Ok(print_line(&json)?);
    }
    let mut table = format!("shaft speed {speed} rad/s (contact angle {contact_angle_deg}°)");
    for (name, symbol, hz) in [
        ("shaft", "f_s", f.shaft_hz),
        ("cage (FTF)", "f_c", f.cage_hz),
        ("ball pass, outer race (BPFO)", "f_o", f.outer_race_hz),
        ("ball pass, inner race (BPFI)", "f_i", f.inner_race_hz),
        ("ball spin (BSF)", "f_bsf", f.ball_spin_hz),
    ] {
        table += &format!(
            "\n  {name:<30} {symbol:<5} {hz:>12.4} Hz  {:>10.4} x f_s",
            hz / f.shaft_hz.max(f64::MIN_POSITIVE)
        );
    }
    Ok(print_line(&table)?)
}

/// The frequencies of the geometry and speed the options give, each
/// checked and a refusal naming its option.
fn geometry_frequencies(options: &BearingOptions) -> Result<(FaultFrequencies, f64, f64), Failure> {
    let missing = options.missing_geometry();
    if !missing.is_empty() {
        return Err(Failure::Usage(format!(
            "without a scenario the bearing is needed: {}",
            missing.join(", ")
        )));
    }
    let Some(speed) = options.speed_rad_s() else {
        return Err(Failure::Usage(
            "without a scenario the speed is needed: --rpm RPM or --speed RAD_S".into(),
        ));
    };
    let contact_angle_deg = options.contact_angle_deg();
    let geometry = options.geometry().checked().map_err(|e| {
        let value = match e.field {
            Field::ContactAngle => contact_angle_deg,
            _ => e.value,
        };
        Failure::Usage(format!("{} {value}: {}", flag(e.field), e.problem))
    })?;
    Speed::Constant(speed)
        .check(1)
        .map_err(|e| Failure::Usage(format!("{}: {}", options.speed_as_given(), e.problem)))?;
    Ok((geometry.frequencies(speed), speed, contact_angle_deg))
}
