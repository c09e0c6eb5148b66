//! Diagnosis of a simulated scenario: its fault frequencies and geometry
//! from the scenario's parameters, its signals simulated, and the
//! defect-free baseline the decision compares band energy against — the
//! same scenario with every defect depth set to 0, on the record's time
//! grid.

use std::borrow::Cow;
use std::f64::consts::TAU;

use bearing_rotor::model::{BearingGeometry, FaultFrequencies, RollingKinematics};
use bearing_rotor::variables::{self, names, Causality};
use bearing_rotor::SimError;
use bearing_rotor_scenario::Scenario;

use thiserror::Error;

use crate::analysis::Baseline;
use crate::comb::CombFamily;
use crate::decision::{decide_by_combs, Grounds};
use crate::fourier::Fourier;
use crate::measurement::Measurement;
use crate::{
    analyse_orders_skipping, analyse_with, Analysis, AnalysisError, Defect, OrderAnalysis, Record,
    RecordError, Settings, Skip,
};

/// Why a simulated scenario could not be diagnosed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimulatedError {
    /// A parameter the diagnosis reads has no start value.
    #[error("the variable table has no start value for {name}")]
    NoStartValue { name: String },
    /// The signal to diagnose is not one of the model's outputs.
    #[error("'{signal}' is not an output of the model; outputs are {}", outputs.join(", "))]
    NotAnOutput {
        signal: String,
        outputs: Vec<&'static str>,
    },
    /// The simulation refused a value or failed to integrate.
    #[error("simulation failed: {0}")]
    Simulation(#[source] SimError),
    /// The simulated signal is not a record the analysis takes.
    #[error(transparent)]
    Record(#[from] RecordError),
    /// The defect-free twin could not be simulated.
    #[error("defect-free baseline: {0}")]
    Baseline(#[source] Box<SimulatedError>),
    /// The analysis of the record refused it.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// The analysis of the record's difference from its twin refused it.
    #[error("the residual from the simulated twin: {0}")]
    Residual(#[source] AnalysisError),
}

/// The defect depth parameters, set to 0 for the baseline: both races and
/// the ball of each bearing.
pub const DEFECT_DEPTHS: [&str; 6] = [
    names::BEARING1_OUTER_DEPTH,
    names::BEARING1_INNER_DEPTH,
    names::BEARING2_OUTER_DEPTH,
    names::BEARING2_INNER_DEPTH,
    names::BEARING1_BALL_DEPTH,
    names::BEARING2_BALL_DEPTH,
];

/// The start value `scenario` gives parameter `name`, or the error naming it.
fn start_value(scenario: &Scenario, name: &str) -> Result<f64, SimulatedError> {
    scenario
        .value_of(name)
        .ok_or_else(|| SimulatedError::NoStartValue {
            name: name.to_string(),
        })
}

/// The bearing geometry a scenario sets (both bearings share it,
/// `docs/design/MODEL.md`).
pub fn scenario_geometry(scenario: &Scenario) -> Result<BearingGeometry, SimulatedError> {
    let value = |name: &str| start_value(scenario, name);
    Ok(BearingGeometry {
        pitch_diameter_m: value(names::BEARING_PITCH_DIAMETER)?,
        ball_diameter_m: value(names::BEARING_BALL_DIAMETER)?,
        ball_count: value(names::BEARING_BALL_COUNT)? as usize,
        contact_stiffness: value(names::BEARING_CONTACT_STIFFNESS)?,
        clearance_m: value(names::BEARING_CLEARANCE)?,
    })
}

/// The fault frequencies at the scenario's shaft speed (at t = 0 when the
/// speed follows an input table), shifted by its cage lag and contact angle.
pub fn scenario_frequencies(scenario: &Scenario) -> Result<FaultFrequencies, SimulatedError> {
    let value = |name: &str| start_value(scenario, name);
    let kinematics = RollingKinematics {
        cage_lag: value(names::BEARING_CAGE_LAG)?,
        contact_angle_rad: value(names::BEARING_CONTACT_ANGLE)?,
    };
    Ok(FaultFrequencies::with_kinematics(
        &scenario_geometry(scenario)?,
        &kinematics,
        value(names::SHAFT_SPEED)?,
    ))
}

/// `scenario` without defects, recording every 1/`sample_rate_hz` s up to
/// `stop_time_s`.
pub fn defect_free(scenario: &Scenario, sample_rate_hz: f64, stop_time_s: f64) -> Scenario {
    let mut baseline = scenario.clone();
    baseline
        .parameters
        .retain(|(name, _)| !DEFECT_DEPTHS.contains(&name.as_str()));
    for name in DEFECT_DEPTHS {
        baseline.parameters.push((name.to_string(), 0.0));
    }
    baseline.output_interval = 1.0 / sample_rate_hz;
    baseline.stop_time = stop_time_s;
    baseline
}

/// Refuses a signal name that is not an output of the model, listing them.
pub fn check_signal_name(signal: &str) -> Result<(), SimulatedError> {
    match variables::by_name(signal) {
        Some(v) if v.causality == Causality::Output => Ok(()),
        _ => Err(SimulatedError::NotAnOutput {
            signal: signal.to_string(),
            outputs: variables::outputs().map(|v| v.name).collect(),
        }),
    }
}

/// Simulates `scenario` and returns output `signal` as a record.
pub fn simulate_signal(scenario: &Scenario, signal: &str) -> Result<Record, SimulatedError> {
    check_signal_name(signal)?;
    let mut time = Vec::with_capacity(scenario.sample_count());
    let mut values = Vec::with_capacity(scenario.sample_count());
    scenario
        .run(
            |t, sim| {
                time.push(t);
                values.push(sim.get_by_name(signal).unwrap_or(f64::NAN));
            },
            |_| {},
        )
        .map_err(SimulatedError::Simulation)?;
    let exact = vec![0.0; time.len()];
    Ok(Record::from_time_series(&time, &exact, &values)?)
}

/// `signal` of `scenario` without defects, on the grid of `record`.
pub fn simulate_baseline(
    scenario: &Scenario,
    record: &Record,
    signal: &str,
) -> Result<Record, SimulatedError> {
    let end = record.start_time_s + (record.samples.len() - 1) as f64 / record.sample_rate_hz;
    let reference = defect_free(scenario, record.sample_rate_hz, end);
    simulate_signal(&reference, signal).map_err(|e| SimulatedError::Baseline(Box::new(e)))
}

/// The masses and dampings whose decay times bound the start-up transient:
/// the rotor and the two pedestals and resonators.
const DECAYING_PARTS: [(&str, &str); 5] = [
    (names::ROTOR_MASS, names::ROTOR_DAMPING),
    (names::PEDESTAL1_MASS, names::PEDESTAL1_DAMPING),
    (names::PEDESTAL2_MASS, names::PEDESTAL2_DAMPING),
    (names::RESONATOR1_MASS, names::RESONATOR1_DAMPING),
    (names::RESONATOR2_MASS, names::RESONATOR2_DAMPING),
];

/// The slowest decay time of `scenario`'s parts [s]: 2m/c of a mass m on
/// its damping c (the envelope of a damped mode decays as e^(−c t / 2m));
/// infinite when a part has no damping. With Table 1 the pedestals' is
/// the slowest, 2 · 12.638 / 2210 = 11.4 ms.
pub fn slowest_decay_time_s(scenario: &Scenario) -> f64 {
    DECAYING_PARTS
        .iter()
        .map(|(mass, damping)| {
            let m = scenario.value_of(mass).unwrap_or(f64::NAN);
            let c = scenario.value_of(damping).unwrap_or(0.0);
            if c > 0.0 {
                2.0 * m / c
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max)
}

/// What to drop from the start of a record of `scenario`: the `skip_s` of
/// `settings` when given, else the model's start-up transient.
pub fn scenario_skip(scenario: &Scenario, settings: &Settings) -> Skip {
    match settings.skip_s {
        Some(seconds) => Skip::given(seconds),
        None => Skip::startup(slowest_decay_time_s(scenario)),
    }
}

/// The baseline to compare `record` with: `given` (borrowed), or
/// `scenario`'s defect-free twin simulated on the record's grid (owned).
fn baseline_or_twin<'a>(
    scenario: &Scenario,
    record: &Record,
    given: Option<&'a Record>,
    signal: &str,
) -> Result<Cow<'a, Record>, SimulatedError> {
    Ok(match given {
        Some(b) => Cow::Borrowed(b),
        None => Cow::Owned(simulate_baseline(scenario, record, signal)?),
    })
}

/// The rms of `record` − `twin` over the rms of `twin`, both without their
/// first `skip_s` seconds (0 when they are equal, also for a silent twin).
pub fn twin_difference_ratio(record: &Record, twin: &Record, skip_s: f64) -> f64 {
    let (x, y) = (record.without_first(skip_s), twin.without_first(skip_s));
    let (difference, reference) = x
        .samples
        .iter()
        .zip(&y.samples)
        .fold((0.0, 0.0), |(d, r), (a, b)| {
            (d + (a - b) * (a - b), r + b * b)
        });
    if difference == 0.0 {
        0.0
    } else {
        (difference / reference).sqrt()
    }
}

/// What [`baseline_or_twin`] chose, as the report says it.
fn source(record: &Record, baseline: Cow<'_, Record>, skip: &Skip) -> Baseline {
    match baseline {
        Cow::Owned(twin) => Baseline::SimulatedTwin {
            difference_ratio: twin_difference_ratio(record, &twin, skip.seconds),
        },
        Cow::Borrowed(_) => Baseline::Given,
    }
}

/// Diagnoses `record` (output `signal` of `scenario`'s machine) against a
/// simulated defect-free baseline, or against `baseline` when given. The
/// start-up transient is dropped unless `settings` say otherwise
/// ([`scenario_skip`]).
pub fn diagnose_record(
    scenario: &Scenario,
    record: &Record,
    baseline: Option<&Record>,
    settings: &Settings,
    signal: &str,
) -> Result<Analysis, SimulatedError> {
    let frequencies = scenario_frequencies(scenario)?;
    let baseline = baseline_or_twin(scenario, record, baseline, signal)?;
    let skip = scenario_skip(scenario, settings);
    // The record, its twin and the residual share their lengths: each
    // transform is planned once for the three.
    let mut fourier = Fourier::new();
    let mut analysis = analyse_with(
        &mut fourier,
        record,
        Some(&baseline),
        &frequencies,
        settings,
        skip,
    )?;
    let twin = match &baseline {
        Cow::Owned(twin) => Some(twin.clone()),
        Cow::Borrowed(_) => None,
    };
    analysis.baseline = source(record, baseline, &skip);
    let differs = analysis
        .baseline
        .twin_difference_ratio()
        .is_some_and(|ratio| ratio > TWIN_ROUNDING);
    if let (Some(twin), true) = (twin, differs) {
        // What the defect added is the record minus its twin. When neither
        // the band energy nor the lines showed it, the residual's comb is
        // the evidence; when they did, their decision weighs the outer
        // against the inner family only (the lines labelled with a race's
        // frequencies), and a ball defect's impacts raise those lines too:
        // the residual's comb tells a ball from a race.
        let residual = Record {
            samples: record
                .samples
                .iter()
                .zip(&twin.samples)
                .map(|(a, b)| a - b)
                .collect(),
            ..record.clone()
        };
        let of_residual =
            match analyse_with(&mut fourier, &residual, None, &frequencies, settings, skip) {
                Ok(of_residual) => of_residual,
                // A race verdict stands on the record's own evidence; the
                // residual would only refine it (a residual whose kurtogram
                // finds no usable band must not turn a verdict into a refusal).
                Err(_) if !matches!(analysis.decision.defect, Defect::None) => return Ok(analysis),
                Err(e) => return Err(SimulatedError::Residual(e)),
            };
        let combs = of_residual.evidence.combs;
        match analysis.decision.defect {
            Defect::None => {
                analysis.decision = decide_by_combs(&combs, Grounds::TwinResidual);
            }
            Defect::Outer | Defect::Inner => {
                if combs
                    .significant()
                    .is_some_and(|comb| comb.family == CombFamily::Ball)
                {
                    let grounds = analysis.decision.grounds.unwrap_or(Grounds::TwinResidual);
                    analysis.decision = decide_by_combs(&combs, grounds);
                }
            }
            Defect::Ball => {}
        }
        analysis.residual_combs = Some(combs);
    }
    Ok(analysis)
}

/// A record differs from its simulated twin beyond rounding when the rms
/// of the difference exceeds this fraction of the twin's rms (−80 dB in
/// mean square, the line the sweep's scoring draws between silent and
/// audible defects): the twin is the same computation without the defect,
/// and a defect no loaded ball meets changes the record only through the
/// solver's different steps, by 1e-5 of it or less.
pub const TWIN_ROUNDING: f64 = 1e-4;

/// Order-analyses `record` with its shaft `angle`, against a simulated
/// defect-free baseline of `scenario` unless `baseline` is given.
pub fn diagnose_orders(
    scenario: &Scenario,
    record: &Record,
    angle: &[f64],
    baseline: Option<&Record>,
    settings: &Settings,
    signal: &str,
) -> Result<OrderAnalysis, SimulatedError> {
    let geometry = scenario_geometry(scenario)?;
    let baseline = baseline_or_twin(scenario, record, baseline, signal)?;
    let skip = scenario_skip(scenario, settings);
    let mut analysis = analyse_orders_skipping(
        record,
        angle,
        Some(&baseline),
        &FaultFrequencies::new(&geometry, TAU),
        settings,
        skip,
    )?;
    analysis.baseline = source(record, baseline, &skip);
    Ok(analysis)
}

/// Why a record is not of the scenario it is diagnosed with.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MismatchError {
    #[error(
        "the record is sampled at {record_hz:.3} Hz, the scenario records at {scenario_hz:.3} Hz \
         (output_interval {output_interval_s} s)"
    )]
    SampleRate {
        record_hz: f64,
        scenario_hz: f64,
        output_interval_s: f64,
    },
    #[error(
        "the record spans {record_span_s:.6} s, the scenario simulates {stop_time_s} s (its \
         stop_time)"
    )]
    Duration {
        record_span_s: f64,
        stop_time_s: f64,
    },
    #[error(
        "the record's shaft turns at {record_rad_s:.4} rad/s (its shaft.angle), the \
         scenario's at shaft.speed {scenario_rad_s} rad/s"
    )]
    Speed {
        record_rad_s: f64,
        scenario_rad_s: f64,
    },
    #[error(
        "the record was simulated from another scenario (the one its file carries): \
         {what} is {record} there, {given} in the scenario given"
    )]
    OtherScenario {
        what: String,
        record: String,
        given: String,
    },
}

/// Relative tolerance of the sample-rate and speed comparisons: above the
/// rounding of a six-digit time column, far below any real mismatch.
const MATCH_TOLERANCE: f64 = 1e-4;

/// Refuses a record that `scenario` cannot have produced: another sample
/// rate, another duration (by more than one output interval), or, when
/// the record carries its shaft angle and the speed is constant, another
/// speed.
pub fn check_record_matches(
    scenario: &Scenario,
    measurement: &Measurement,
) -> Result<(), MismatchError> {
    let record = &measurement.record;
    let scenario_hz = 1.0 / scenario.output_interval;
    if (record.sample_rate_hz - scenario_hz).abs() > MATCH_TOLERANCE * scenario_hz {
        return Err(MismatchError::SampleRate {
            record_hz: record.sample_rate_hz,
            scenario_hz,
            output_interval_s: scenario.output_interval,
        });
    }
    // The span, not the end time: fmpy records from its own start time.
    let record_span_s = (record.samples.len() - 1) as f64 / record.sample_rate_hz;
    if (record_span_s - scenario.stop_time).abs() > 1.5 * scenario.output_interval {
        return Err(MismatchError::Duration {
            record_span_s,
            stop_time_s: scenario.stop_time,
        });
    }
    let constant_speed = scenario.inputs.as_ref().is_none_or(|table| {
        !table
            .columns
            .iter()
            .any(|(name, _)| name == names::SHAFT_SPEED)
    });
    if let (Some(speed), Some(scenario_rad_s), true) = (
        &measurement.speed,
        scenario.value_of(names::SHAFT_SPEED),
        constant_speed,
    ) {
        let record_rad_s = speed.mean_rad_s(record.sample_rate_hz);
        if (record_rad_s - scenario_rad_s).abs() > MATCH_TOLERANCE * scenario_rad_s.abs().max(1.0) {
            return Err(MismatchError::Speed {
                record_rad_s,
                scenario_rad_s,
            });
        }
    }
    Ok(())
}

/// Refuses `given` when the scenario a result file carries (`recorded`)
/// differs from it: in a parameter, the stop time or the output interval.
pub fn check_same_scenario(recorded: &Scenario, given: &Scenario) -> Result<(), MismatchError> {
    let differ = |what: &str, record: String, given: String| {
        Err(MismatchError::OtherScenario {
            what: what.to_string(),
            record,
            given,
        })
    };
    for (name, value) in &given.parameters {
        let there = recorded.value_of(name);
        if there != Some(*value) {
            let there = there.map_or("not set".to_string(), |v| v.to_string());
            return differ(name, there, value.to_string());
        }
    }
    for (name, value) in &recorded.parameters {
        if given.value_of(name) != Some(*value) {
            let here = given
                .value_of(name)
                .map_or("not set".into(), |v| v.to_string());
            return differ(name, value.to_string(), here);
        }
    }
    if recorded.stop_time != given.stop_time {
        return differ(
            "stop_time",
            recorded.stop_time.to_string(),
            given.stop_time.to_string(),
        );
    }
    if recorded.output_interval != given.output_interval {
        return differ(
            "output_interval",
            recorded.output_interval.to_string(),
            given.output_interval.to_string(),
        );
    }
    if recorded.inputs != given.inputs {
        return differ("the input table", "one table".into(), "another".into());
    }
    if recorded.gear_mesh != given.gear_mesh {
        return differ(
            "the gear mesh",
            format!("{:?}", recorded.gear_mesh),
            format!("{:?}", given.gear_mesh),
        );
    }
    Ok(())
}
