//! `bearing-rotor frequencies`: the characteristic frequencies of a
//! bearing at a shaft speed, from a scenario (`frequencies SCENARIO.json`)
//! or from the geometry and speed alone (`frequencies --balls N
//! --ball-diameter M --pitch-diameter M [--contact-angle DEG] (--rpm RPM |
//! --speed RAD_S)`).

use std::f64::consts::TAU;
use std::path::PathBuf;

use bearing_rotor::model::FaultFrequencies;
use bearing_rotor::variables::names;
use bearing_rotor_diagnosis::report::frequencies_json;
use bearing_rotor_diagnosis::simulated::scenario_frequencies;
use bearing_rotor_diagnosis::{Field, Geometry, Speed};
use bearing_rotor_scenario::Scenario;

use super::record_files::flag;
use crate::Failure;

/// Print the shaft, cage (FTF), ball-pass (BPFO, BPFI) and ball-spin (BSF)
/// frequencies of a bearing: the scenario's at its shaft speed, or the
/// given geometry's at the given speed.
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (its bearing geometry and shaft speed are used; a
    /// speed table is read at t = 0). Omit it to give the geometry and
    /// speed instead.
    #[arg(required_unless_present = "balls")]
    pub scenario: Option<PathBuf>,
    /// Print one JSON object (Hz) instead of the table.
    #[arg(long)]
    pub json: bool,
    /// The number of balls.
    #[arg(long, value_name = "N", help_heading = "Without a scenario",
          conflicts_with = "scenario",
          requires_all = ["ball_diameter", "pitch_diameter"])]
    pub balls: Option<usize>,
    /// The ball diameter [m].
    #[arg(
        long,
        value_name = "M",
        help_heading = "Without a scenario",
        requires = "balls"
    )]
    pub ball_diameter: Option<f64>,
    /// The pitch diameter [m].
    #[arg(
        long,
        value_name = "M",
        help_heading = "Without a scenario",
        requires = "balls"
    )]
    pub pitch_diameter: Option<f64>,
    /// The contact angle [degrees] (default 0).
    #[arg(
        long,
        value_name = "DEG",
        help_heading = "Without a scenario",
        requires = "balls",
        allow_negative_numbers = true
    )]
    pub contact_angle: Option<f64>,
    /// The shaft speed [rad/s].
    #[arg(
        long,
        value_name = "RAD_S",
        help_heading = "Without a scenario",
        requires = "balls",
        conflicts_with = "rpm",
        allow_negative_numbers = true
    )]
    pub speed: Option<f64>,
    /// The shaft speed [rpm].
    #[arg(
        long,
        value_name = "RPM",
        help_heading = "Without a scenario",
        requires = "balls",
        allow_negative_numbers = true
    )]
    pub rpm: Option<f64>,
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
            (f, scenario.value_of(names::SHAFT_SPEED).unwrap_or(0.0), 0.0)
        }
        None => geometry_frequencies(&args)?,
    };
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&frequencies_json(&f)).expect("JSON of numbers")
        );
        return Ok(());
    }
    println!("shaft speed {speed} rad/s (contact angle {contact_angle_deg}°)");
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

/// The frequencies of the geometry and speed the options give, each
/// checked and a refusal naming its option.
fn geometry_frequencies(args: &Args) -> Result<(FaultFrequencies, f64, f64), Failure> {
    let speed = match (args.speed, args.rpm) {
        (Some(w), _) => w,
        (None, Some(rpm)) => rpm * TAU / 60.0,
        (None, None) => {
            return Err(Failure::Usage(
                "without a scenario the speed is needed: --rpm RPM or --speed RAD_S".into(),
            ))
        }
    };
    let contact_angle_deg = args.contact_angle.unwrap_or(0.0);
    let geometry = Geometry {
        balls: args.balls.unwrap_or_default(),
        ball_diameter_m: args.ball_diameter.unwrap_or_default(),
        pitch_diameter_m: args.pitch_diameter.unwrap_or_default(),
        contact_angle_rad: contact_angle_deg.to_radians(),
    }
    .checked()
    .map_err(|e| {
        let value = match e.field {
            Field::ContactAngle => contact_angle_deg,
            _ => e.value,
        };
        Failure::Usage(format!("{} {value}: {}", flag(e.field), e.problem))
    })?;
    Speed::Constant(speed).check(1).map_err(|e| {
        let given = match (args.speed, args.rpm) {
            (Some(w), _) => format!("--speed {w}"),
            (None, rpm) => format!("--rpm {}", rpm.unwrap_or_default()),
        };
        Failure::Usage(format!("{given}: {}", e.problem))
    })?;
    Ok((geometry.frequencies(speed), speed, contact_angle_deg))
}
