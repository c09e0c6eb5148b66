//! The event indicators of Model Exchange change sign exactly where the
//! co-simulation solver ends a step on a defect edge or a contact switch
//! (`Model::next_defect_edge`, which the Dormand–Prince solver asks at the
//! start of every step).
//!
//! Walk from landing to landing: step to 99 % of the way to the next
//! predicted landing, ask the solver's own prediction from there, step
//! exactly onto it, then a little past it. At the landing the indicator of
//! that kind is zero (to rounding, or for a contact switch to the solver's
//! frozen-deformation estimate), and between just before and just after it
//! exactly that one indicator changes sign. Between landings no entry or
//! exit indicator changes sign; in the weight-dominant outer-race case
//! none at all.

use bearing_rotor_test_support as common;

use bearing_rotor::model::event_indicators::indicator_of;
use bearing_rotor::model::{EdgeCrossing, IndicatorKind, Inputs, EVENT_INDICATOR_COUNT};
use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use bearing_rotor_scenario::Scenario;

/// Loads `scenarios/NAME.json`.
fn scenario(name: &str) -> Scenario {
    Scenario::load(&common::scenario_file(name)).unwrap()
}

type Indicators = [f64; EVENT_INDICATOR_COUNT];

fn signs(z: &Indicators) -> [bool; EVENT_INDICATOR_COUNT] {
    z.map(|x| x > 0.0)
}

fn changed(a: &Indicators, b: &Indicators) -> Vec<usize> {
    (0..EVENT_INDICATOR_COUNT)
        .filter(|&k| signs(a)[k] != signs(b)[k])
        .collect()
}

#[derive(Debug, Default)]
struct Walk {
    landings: [usize; 3],
    /// Largest |z| at an entry or exit landing.
    worst_edge: f64,
    /// Largest |z| at a contact-switch landing [m].
    worst_contact: f64,
    /// Contact-indicator sign changes between landings (a ball entering or
    /// leaving the load zone between two passages).
    extra_contact_crossings: usize,
}

/// Walks the landings of `name` from `settle` to `end` seconds.
fn walk(name: &str, settle: f64, end: f64) -> Walk {
    let mut sim: Simulation = scenario(name).instantiate().unwrap();
    // The walk reads the state where the integrator's own steps end.
    sim.land_on_communication_points(true);
    let speed = sim.get_real(var::SHAFT_SPEED).unwrap();
    let force = [
        sim.get_real(var::LOAD_FX).unwrap(),
        sim.get_real(var::LOAD_FY).unwrap(),
    ];
    let inputs = Inputs::held(speed, force);
    let model = sim.model().unwrap().clone();
    sim.do_step(settle).unwrap();
    let mut walk = Walk::default();
    let mut previous = sim.event_indicators().unwrap();
    let predict = |sim: &Simulation| {
        model.next_defect_edge(sim.time(), sim.state(), &inputs, end - sim.time())
    };
    let check_between = |walk: &mut Walk, a: &Indicators, b: &Indicators, at: f64| {
        for k in changed(a, b) {
            let (_, kind) = indicator_of(k);
            assert!(
                kind == IndicatorKind::Contact && name != "weight_outer",
                "{name}: indicator {k} ({kind:?}) changed sign before t = {at} between two landings"
            );
            walk.extra_contact_crossings += 1;
        }
    };
    while let Some((tau, _)) = predict(&sim) {
        sim.do_step(0.99 * tau).unwrap();
        let before = sim.event_indicators().unwrap();
        check_between(&mut walk, &previous, &before, sim.time());
        let (mut tau, kind) = predict(&sim).expect("the edge is still ahead");
        sim.do_step(tau).unwrap();
        // A contact switch is landed on twice: first where the deformation
        // frozen at the step's start says, then, from there, where the
        // deformation of that point says (within nanoseconds).
        let mut estimates = 0;
        while let Some((next, EdgeCrossing::ContactSwitch)) = predict(&sim) {
            if kind != EdgeCrossing::ContactSwitch || next > 1e-3 * tau {
                break;
            }
            sim.do_step(next).unwrap();
            tau = next;
            estimates += 1;
            assert!(estimates < 4, "{name}: the switch estimates converge");
        }
        let at = sim.event_indicators().unwrap();
        let t_landing = sim.time();
        let after_gap = predict(&sim).map_or(end - sim.time(), |p| p.0);
        sim.do_step(0.01 * after_gap.min(tau)).unwrap();
        let after = sim.event_indicators().unwrap();
        let flipped = changed(&before, &after);
        assert_eq!(
            flipped.len(),
            1,
            "{name}: {kind:?} landing at t = {t_landing}: indicators {flipped:?} changed sign\n{before:?}\n{at:?}\n{after:?}"
        );
        let k = flipped[0];
        let (slot, indicator) = indicator_of(k);
        // Balls pass an inner-race defect backwards (slots 1 and 3).
        let backwards = slot % 2 == 1;
        let expected = match (kind, backwards) {
            (EdgeCrossing::Entry, false) | (EdgeCrossing::Exit, true) => IndicatorKind::LeadingEdge,
            (EdgeCrossing::Exit, false) | (EdgeCrossing::Entry, true) => {
                IndicatorKind::TrailingEdge
            }
            (EdgeCrossing::ContactSwitch, _) => IndicatorKind::Contact,
            (EdgeCrossing::SlipKnot, _) => panic!("{name}: these cases run without slip"),
        };
        assert_eq!(indicator, expected, "{name}: landing at t = {t_landing}");
        match indicator {
            IndicatorKind::Contact => {
                walk.landings[2] += 1;
                walk.worst_contact = walk.worst_contact.max(at[k].abs());
            }
            other => {
                walk.landings[(other == IndicatorKind::TrailingEdge) as usize] += 1;
                walk.worst_edge = walk.worst_edge.max(at[k].abs());
            }
        }
        previous = after;
    }
    sim.do_step(end - sim.time()).unwrap();
    let last = sim.event_indicators().unwrap();
    check_between(&mut walk, &previous, &last, end);
    println!("{name}: {walk:?}");
    walk
}

fn assert_exact(name: &str, w: &Walk) {
    assert!(w.worst_edge < 1e-11, "{name}: {w:?}");
    // The solver estimates a contact switch with the deformation without
    // the defect (~1.4 µm) frozen at the step's start, so it lands off the
    // true switch by what that deformation changes over the last step
    // (here up to 1.2 µs to the switch, the 1 % this walk leaves): the
    // indicator, the true deformation, is within 0.1 % of it there.
    assert!(w.worst_contact < 1.4e-9, "{name}: {w:?}");
}

#[test]
fn weight_outer_every_crossing_is_a_landing_and_every_landing_a_crossing() {
    // Three passages after the rotor has settled: 93.5 ms apart.
    let w = walk("weight_outer", 0.05, 0.35);
    assert_eq!(w.landings[0], w.landings[1]);
    assert!(w.landings[0] >= 3, "{w:?}");
    // A loaded ball loses and regains contact in every passage.
    assert_eq!(w.landings[2], 2 * w.landings[0], "{w:?}");
    assert_eq!(w.extra_contact_crossings, 0);
    assert_exact("weight_outer", &w);
}

#[test]
fn weight_inner_landings_are_crossings() {
    let w = walk("weight_inner", 0.05, 0.3);
    assert!(w.landings[0] >= 3 && w.landings[2] >= 2, "{w:?}");
    assert_exact("weight_inner", &w);
}

#[test]
fn spindle_landings_are_crossings() {
    let w = walk("spindle_outer", 0.01, 0.02);
    assert!(w.landings[0] >= 5, "{w:?}");
    assert_exact("spindle_outer", &w);
}
