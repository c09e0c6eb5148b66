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
    assert given == simulated  # the simulated baseline is this very run
    banded = bearing_rotor.diagnose(list(signal), rate, scenario=weight_outer.scenario, band=(10000.0, 18000.0))
    assert banded["band"]["low_hz"] == 10000.0 and banded["band"]["high_hz"] == 18000.0


def test_a_bad_shaft_angle_is_refused(weight_outer):
    rate = 1 / weight_outer.scenario["output_interval"]
    angle = weight_outer["shaft.angle"].copy()
    angle[77] = np.nan
    with pytest.raises(ValueError, match="shaft_angle: sample 77"):
        bearing_rotor.diagnose(weight_outer["resonator1.ay"], rate, scenario=SCENARIO, shaft_angle=angle)
    with pytest.raises(ValueError, match="shaft_angle has 10 samples"):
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
    with pytest.raises(ValueError, match="the decision needs at least .* simulate or measure longer"):
        bearing_rotor.diagnose(signal, 50_000.0, scenario=SCENARIO, baseline=signal)
    with pytest.raises(ValueError, match="at least 64 are needed"):
        bearing_rotor.diagnose(np.zeros(10), 50_000.0, scenario=SCENARIO)


def test_scenario_is_required_for_now():
    with pytest.raises(TypeError, match="scenario="):
        bearing_rotor.diagnose(np.zeros(1000), 50_000.0)
    with pytest.raises(TypeError):
        bearing_rotor.diagnose(np.zeros(1000), 50_000.0, SCENARIO)  # keyword-only
