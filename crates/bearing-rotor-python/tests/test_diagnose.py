"""diagnose: the CLI's `diagnose --json` object for the same record, and the
refusals of bad signals."""

import json
import subprocess

import numpy as np
import pytest

import bearing_rotor
from conftest import SCENARIOS

SCENARIO = SCENARIOS / "weight_outer.json"  # 2 s at 50 kHz: the least the recipe needs


@pytest.fixture(scope="module")
def weight_outer():
    return bearing_rotor.simulate(SCENARIO, outputs=["resonator1.ay", "shaft.angle"])


@pytest.fixture(scope="module")
def cli_csv(cli, tmp_path_factory):
    csv = tmp_path_factory.mktemp("diagnose") / "weight_outer.csv"
    subprocess.run([cli, "simulate", str(SCENARIO), "-o", str(csv)], check=True)
    return csv


def cli_report(cli, csv, *options):
    run = subprocess.run(
        [cli, "diagnose", str(SCENARIO), str(csv), "--signal", "resonator1.ay", "--json", *options],
        check=True, capture_output=True, text=True,
    )
    return json.loads(run.stdout)


def test_the_same_report_as_the_cli(cli, cli_csv, weight_outer):
    # The CLI's rate is 1 / ((t_last - t_0) / (n - 1)) of its CSV: 1 / 2e-5.
    rate = 1 / weight_outer.scenario["output_interval"]
    report = bearing_rotor.diagnose(weight_outer["resonator1.ay"], rate, scenario=SCENARIO)
    assert report == cli_report(cli, cli_csv)
    assert report["defect"] == "outer"


def test_the_same_order_report_as_the_cli(cli, cli_csv, weight_outer):
    rate = 1 / weight_outer.scenario["output_interval"]
    report = bearing_rotor.diagnose(
        weight_outer["resonator1.ay"], rate, scenario=SCENARIO, shaft_angle=weight_outer["shaft.angle"]
    )
    assert report == cli_report(cli, cli_csv, "--orders")
    assert report["mode"] == "orders" and report["tracking"]["tachometer"] == "shaft.angle"


def test_a_given_baseline_band_and_a_list(weight_outer):
    rate = 1 / weight_outer.scenario["output_interval"]
    signal = weight_outer["resonator1.ay"]
    baseline = bearing_rotor.simulate(
        {**weight_outer.scenario, "parameters": {**weight_outer.scenario["parameters"], "bearing1.outer.depth": 0.0}},
        outputs=["resonator1.ay"],
    )["resonator1.ay"]
    simulated = bearing_rotor.diagnose(signal, rate, scenario=SCENARIO)
    given = bearing_rotor.diagnose(signal, rate, scenario=SCENARIO, baseline=baseline)
    # The simulated baseline is this very run: the same report but for the
    # words saying where the baseline came from.
    assert simulated["analysed"].pop("baseline") == "a defect-free simulation of the same scenario"
    assert given["analysed"].pop("baseline") == "the given healthy record (--baseline)"
    # Only the twin is compared sample by sample: how much the defect changed the signal.
    assert given["analysed"].pop("twin_difference_ratio") is None
    assert simulated["analysed"].pop("twin_difference_ratio") > 0.1
    # The residual from the twin exists only against the twin; it holds
    # the outer defect's comb (the twin carries none).
    assert given["evidence"].pop("twin_residual_combs") is None
    residual = simulated["evidence"].pop("twin_residual_combs")
    assert max(residual["families"], key=lambda f: -f["log10_p_value"])["family"] == "outer"
    assert given == simulated
    banded = bearing_rotor.diagnose(list(signal), rate, scenario=weight_outer.scenario, band=(10000.0, 18000.0))
    assert banded["band"]["low_hz"] == 10000.0 and banded["band"]["high_hz"] == 18000.0


def test_a_bad_shaft_angle_is_refused(weight_outer):
    rate = 1 / weight_outer.scenario["output_interval"]
    angle = weight_outer["shaft.angle"].copy()
    angle[77] = np.nan
    with pytest.raises(ValueError, match="shaft_angle: is NaN or infinite at sample 77"):
        bearing_rotor.diagnose(weight_outer["resonator1.ay"], rate, scenario=SCENARIO, shaft_angle=angle)
    with pytest.raises(ValueError, match="shaft_angle: has 10 samples"):
        bearing_rotor.diagnose(weight_outer["resonator1.ay"], rate, scenario=SCENARIO, shaft_angle=np.zeros(10))


def test_bad_signals_are_refused():
    x = np.zeros(1000)
    x[123] = np.nan
    with pytest.raises(ValueError, match="sample 123"):
        bearing_rotor.diagnose(x, 50_000.0, scenario=SCENARIO)
    x[123] = np.inf
    with pytest.raises(ValueError, match="sample 123"):
        bearing_rotor.diagnose(x, 50_000.0, scenario=SCENARIO)
    with pytest.raises(TypeError, match="1-D"):
        bearing_rotor.diagnose(np.zeros((100, 2)), 50_000.0, scenario=SCENARIO)
    with pytest.raises(TypeError, match="real numbers"):
        bearing_rotor.diagnose(["a", "b"], 50_000.0, scenario=SCENARIO)
    with pytest.raises(TypeError, match="1-D array of numbers"):
        bearing_rotor.diagnose([[1.0], [1.0, 2.0]], 50_000.0, scenario=SCENARIO)
    with pytest.raises(ValueError, match="sample_rate"):
        bearing_rotor.diagnose(np.zeros(1000), 0.0, scenario=SCENARIO)
    with pytest.raises(ValueError, match="sample_rate"):
        bearing_rotor.diagnose(np.zeros(1000), -5.0, scenario=SCENARIO)
    with pytest.raises(KeyError, match="rotor.mass"):
        bearing_rotor.diagnose(np.zeros(1000), 50_000.0, scenario=SCENARIO, signal_name="rotor.mass")


def test_too_short_a_record_is_the_diagnosis_message():
    signal = np.random.default_rng(1).normal(size=50_000)  # 1 s at 50 kHz
    one_second = {**json.loads(SCENARIO.read_text()), "stop_time": 1.0}
    with pytest.raises(ValueError, match="the decision needs at least .* simulate or measure longer"):
        bearing_rotor.diagnose(signal, 50_000.0, scenario=one_second, baseline=signal)
    with pytest.raises(ValueError, match="signal: the record spans 0.999980 s"):
        bearing_rotor.diagnose(signal, 50_000.0, scenario=SCENARIO, baseline=signal)
    with pytest.raises(ValueError, match="at least 64 are needed"):
        bearing_rotor.diagnose(np.zeros(10), 50_000.0, scenario=SCENARIO)


def test_a_scenario_or_a_measured_bearing_is_required():
    with pytest.raises(TypeError, match="scenario=.*missing balls, ball_diameter, pitch_diameter"):
        bearing_rotor.diagnose(np.zeros(1000), 50_000.0)
    with pytest.raises(TypeError):
        bearing_rotor.diagnose(np.zeros(1000), 50_000.0, SCENARIO)  # keyword-only
    with pytest.raises(TypeError, match="not both"):
        bearing_rotor.diagnose(np.zeros(1000), 50_000.0, scenario=SCENARIO, balls=8)


# The Table 1 bearing at 20 rad/s: f_s = 3.183 Hz, f_o = 10.691 Hz, f_i = 14.774 Hz.
GEOMETRY = dict(balls=8, ball_diameter=0.0072, pitch_diameter=0.0449)
RATE = 20_000.0


def impact_train(fault_hz, seconds=3.0, slip=0.01, noise=1.0, zone=None, seed=3):
    """Impacts every 1/fault_hz (jittered by slip of the period), each
    ringing a 4 kHz resonance, amplitude zone(t), plus white noise of
    `noise` times the ringing's rms: a signal the project's solver did not
    make."""
    rng = np.random.default_rng(seed)
    n = int(seconds * RATE)
    t = np.arange(n) / RATE
    x = np.zeros(n)
    w = 2 * np.pi * 4000.0
    ring = np.arange(int(5 / (0.05 * w) * RATE))
    for k in range(int(seconds * fault_hz) + 1):
        t_k = (k + slip * np.clip(rng.normal(), -3, 3)) / fault_hz
        if not 0 <= t_k < seconds:
            continue
        first = int(np.ceil(t_k * RATE))
        tau = (first + ring) / RATE - t_k
        stop = min(n, first + len(ring))
        a = 1.0 if zone is None else zone(t_k)
        x[first:stop] += a * (np.exp(-0.05 * w * tau) * np.sin(w * tau))[: stop - first]
    return x + noise * np.sqrt(np.mean(x**2)) * rng.normal(size=n), t


def test_a_measured_outer_race_signal_is_diagnosed_from_its_geometry_and_speed():
    f_o = 10.690955  # BPFO of the Table 1 bearing at 20 rad/s
    x, t = impact_train(f_o)
    for speed in (20.0, np.full(len(x), 20.0)):
        report = bearing_rotor.diagnose(x, RATE, speed=speed, signal_name="accel", **GEOMETRY)
        assert (report["defect"], report["load"]) == ("outer", "stationary"), report
        # Pre-whitening flattens the envelope spectrum: the strongest line is
        # a member of the outer comb, f_o or one of its first harmonics.
        strongest = report["lines"][0]
        harmonic = round(strongest["frequency_hz"] / f_o)
        assert strongest["label"] == ("f_o" if harmonic == 1 else f"{harmonic}f_o") and harmonic <= 3
        assert abs(strongest["frequency_hz"] - harmonic * f_o) <= harmonic * report["analysed"]["resolution_hz"]
        assert report["analysed"]["skipped_s"] == 0.0
        assert report["analysed"]["baseline"].startswith("none")
    # A tachometer angle gives the speed, and the order spectrum.
    report = bearing_rotor.diagnose(x, RATE, shaft_angle=20.0 * t, orders=True, **GEOMETRY)
    assert report["mode"] == "orders" and report["defect"] == "outer"
    assert abs(report["lines"][0]["order"] - f_o / (20.0 / (2 * np.pi))) < 0.02


def test_a_measured_inner_race_signal_under_a_fixed_load():
    f_s, f_i = 20.0 / (2 * np.pi), 14.774
    x, _ = impact_train(f_i, noise=0.5, zone=lambda t: 0.5 * (1 + np.cos(2 * np.pi * f_s * t)))
    report = bearing_rotor.diagnose(x, RATE, speed=20.0, skip=0.2, **GEOMETRY)
    assert (report["defect"], report["load"]) == ("inner", "stationary"), report
    assert report["analysed"]["skipped_s"] == 0.2


def test_a_measured_bearing_is_checked():
    x = np.zeros(70_000)
    with pytest.raises(ValueError, match="balls=2: a bearing has at least 3 balls"):
        bearing_rotor.diagnose(x, RATE, speed=20.0, balls=2, ball_diameter=0.0072, pitch_diameter=0.0449)
    with pytest.raises(ValueError, match="ball_diameter=0.05: must be smaller than the pitch diameter"):
        bearing_rotor.diagnose(x, RATE, speed=20.0, balls=8, ball_diameter=0.05, pitch_diameter=0.0449)
    with pytest.raises(TypeError, match="speed="):
        bearing_rotor.diagnose(x, RATE, **GEOMETRY)
    with pytest.raises(ValueError, match="speed: has 3 samples"):
        bearing_rotor.diagnose(x, RATE, speed=[20.0, 20.0, 20.0], **GEOMETRY)


def test_a_short_spindle_record_is_diagnosed():
    spindle = SCENARIOS / "spindle_outer.json"
    scenario = {**json.loads(spindle.read_text()), "stop_time": 0.4}
    result = bearing_rotor.simulate(scenario, outputs=["resonator1.ay"])
    report = bearing_rotor.diagnose(result["resonator1.ay"], 1e5, scenario=scenario)
    assert (report["defect"], report["load"]) == ("outer", "rotating"), report
    assert abs(report["analysed"]["skipped_s"] - 10 * 2 * 12.638 / 2210) < 1e-9
