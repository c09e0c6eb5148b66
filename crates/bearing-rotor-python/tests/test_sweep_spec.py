"""The sweep file: every refusal names its field before anything runs; the
cases (values, order, ids, scenarios) depend on the file only; labels and
the manifest's values at t = 0. No cluster here."""

import json
import math
import subprocess
import sys

import pytest

import bearing_rotor
from bearing_rotor import sweep
from bearing_rotor._sweep import labels, manifest, variables
from bearing_rotor._sweep.spec import SpecError, load

BASE = {"parameters": {"unbalance.mass": 0}, "stop_time": 0.05, "output_interval": 5e-5}

EXAMPLE = {
    "base": BASE,
    "grid": {"shaft.speed": [20, 100, 500], "bearing1.outer.depth": [0, 1e-4, 1e-3]},
    "random": {"draws": 2, "seed": 7,
               "parameters": {"load.Fy": {"uniform": [-50, 0]}, "bearing.slip": {"uniform": [0, 0.02]},
                              "noise.seed": {"integers": [1, 1000000]}}},
    "outputs": ["resonator1.ay", "resonator2.ay", "shaft.angle"],
}


def spec_with(**changes):
    spec = json.loads(json.dumps(EXAMPLE))
    for key, value in changes.items():
        if value is None:
            spec.pop(key, None)
        else:
            spec[key] = value
    return spec


def refused(spec, match):
    with pytest.raises(SpecError) as info:
        load(spec)
    assert match in str(info.value), str(info.value)
    return str(info.value)


def test_the_example_expands_to_the_product_times_the_draws():
    spec = load(EXAMPLE)
    assert len(spec) == 18 and spec.grid_points == 9 and spec.draws == 2
    assert spec.swept == ("bearing.slip", "bearing1.outer.depth", "load.Fy", "noise.seed", "shaft.speed")
    # Names in sorted order, the last (shaft.speed) fastest; a grid point's draws follow each other.
    points = [(spec.values(i)["bearing1.outer.depth"], spec.values(i)["shaft.speed"]) for i in range(0, 18, 2)]
    assert points == [(d, s) for d in (0, 1e-4, 1e-3) for s in (20, 100, 500)]
    for i in range(18):
        values = spec.values(i)
        assert -50 <= values["load.Fy"] <= 0 and 0 <= values["bearing.slip"] <= 0.02
        assert isinstance(values["noise.seed"], int) and 1 <= values["noise.seed"] <= 1000000
    assert spec.values(0)["load.Fy"] != spec.values(1)["load.Fy"]
    assert [spec.case_id(i) for i in (0, 17)] == ["c000000", "c000017"]
    assert spec.index("c000017") == 17
    assert spec.outputs == ("resonator1.ay", "resonator2.ay", "shaft.angle")


def test_values_depend_on_the_file_and_the_index_only():
    spec = load(EXAMPLE)
    forward = [spec.values(i) for i in range(len(spec))]
    backward = [load(EXAMPLE).values(i) for i in reversed(range(len(spec)))][::-1]
    assert forward == backward
    import numpy as np

    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([7, 5])))
    drawn = {}
    for name in ("bearing.slip", "load.Fy", "noise.seed"):  # sorted name order
        dist = EXAMPLE["random"]["parameters"][name]
        kind, args = next(iter(dist.items()))
        drawn[name] = rng.uniform(*args) if kind == "uniform" else int(rng.integers(args[0], args[1], endpoint=True))
    assert {k: forward[5][k] for k in drawn} == drawn


def test_the_hash_is_of_the_canonical_json():
    reordered = {"outputs": EXAMPLE["outputs"], "random": EXAMPLE["random"], "grid": dict(reversed(list(EXAMPLE["grid"].items()))), "base": BASE}
    assert load(reordered).sha256 == load(EXAMPLE).sha256
    assert [load(reordered).values(i) for i in range(18)] == [load(EXAMPLE).values(i) for i in range(18)]
    changed = spec_with(random={**EXAMPLE["random"], "seed": 8})
    assert load(changed).sha256 != load(EXAMPLE).sha256


def test_a_file_and_its_errors_name_the_file(tmp_path):
    path = tmp_path / "s.json"
    path.write_text(json.dumps(EXAMPLE, indent=1))
    assert load(path).sha256 == load(EXAMPLE).sha256 and load(str(path)).origin == str(path)
    path.write_text('{"base": ')
    refused(path, f"{path}: not valid JSON")
    path.write_text('{"base": {"stop_time": 1, "output_interval": 0.1}, "grid": {"shaft.speed": [1], "shaft.speed": [2]}}')
    refused(path, "shaft.speed: given twice")
    path.write_text('{"base": {"stop_time": NaN, "output_interval": 0.1}}')
    refused(path, "NaN is not valid JSON")
    refused(tmp_path / "missing.json", "cannot read")


def test_a_grid_list_is_the_union_and_repeats_are_replicates():
    spec = load({"base": BASE, "grid": [{"shaft.speed": [20, 30]}, {"shaft.speed": [40], "bearing1.outer.depth": [0, 0]}],
                 "random": {"draws": 1, "seed": 1, "parameters": {"noise.seed": {"integers": [1, 10**9]}}}})
    assert len(spec) == 4
    assert [spec.values(i).get("shaft.speed") for i in range(4)] == [20, 30, 40, 40]
    assert "bearing1.outer.depth" not in spec.values(0) and spec.values(3)["bearing1.outer.depth"] == 0
    assert spec.values(2)["noise.seed"] != spec.values(3)["noise.seed"]  # replicates draw their own values


def test_without_grid_or_random_there_is_one_case():
    spec = load({"base": BASE})
    assert len(spec) == 1 and spec.values(0) == {} and spec.outputs == bearing_rotor.OUTPUTS
    assert len(load(spec_with(grid=None))) == 2 and len(load(spec_with(random=None))) == 9


@pytest.mark.parametrize("changes, message", [
    ({"grid": {"shaft.speed": []}}, "grid.shaft.speed: must be a non-empty list of numbers"),
    ({"grid": {"shaft.speed": 20}}, "grid.shaft.speed: must be a non-empty list of numbers"),
    ({"grid": {"shaft.sped": [20]}}, "grid.shaft.sped: unknown variable name"),
    ({"grid": {"rotor.x": [0]}}, "grid.rotor.x: is an output"),
    ({"grid": {"shaft.speed": [20, "fast"]}}, "grid.shaft.speed[1]: must be a finite number"),
    ({"grid": {"shaft.speed": [True]}}, "grid.shaft.speed[0]: must be a finite number"),
    ({"grid": {"bearing.ballCount": [8, 9.5]}}, "grid.bearing.ballCount[1]: bearing.ballCount is an Integer variable"),
    ({"grid": {"bearing.ballCount": [8.0]}}, "needs an integer, got 8.0"),
    ({"grid": {}}, "grid: names no variable"),
    ({"grid": []}, "grid: an empty list"),
    ({"grid": [{"shaft.speed": [1]}, {"load.Fx": []}]}, "grid[1].load.Fx: must be a non-empty list"),
    ({"grid": "speed"}, "grid: must be an object"),
    ({"random": {"draws": 2, "seed": 7, "parameters": {"shaft.speed": {"uniform": [1, 2]}}}},
     "random.parameters.shaft.speed: also in grid"),
    ({"random": {"draws": 0, "parameters": {"load.Fy": {"uniform": [-1, 0]}}}}, "random.draws: must be a whole number >= 1"),
    ({"random": {"parameters": {"load.Fy": {"uniform": [-1, 0]}}}}, "random.draws: missing"),
    ({"random": {"draws": 1, "seed": -1, "parameters": {"load.Fy": {"uniform": [-1, 0]}}}}, "random.seed"),
    ({"random": {"draws": 1, "parameters": {}}}, "random.parameters: must name at least one variable"),
    ({"random": {"draws": 1, "parameter": {}}}, "random.parameter: unknown field"),
    ({"random": {"draws": 1, "parameters": {"load.Fy": {"uniform": [0, -50]}}}},
     "random.parameters.load.Fy.uniform: needs [low, high] with low < high"),
    ({"random": {"draws": 1, "parameters": {"load.Fy": {"uniform": [0]}}}}, "load.Fy.uniform: needs [low, high]"),
    ({"random": {"draws": 1, "parameters": {"load.Fy": {"normal": [0, 1]}}}}, "load.Fy.normal: unknown distribution"),
    ({"random": {"draws": 1, "parameters": {"load.Fy": {"uniform": [0, 1], "choice": [1]}}}}, "load.Fy: must be one distribution"),
    ({"random": {"draws": 1, "parameters": {"noise.acceleration": {"loguniform": [0, 1]}}}},
     "noise.acceleration.loguniform: needs [low, high] with 0 < low < high"),
    ({"random": {"draws": 1, "parameters": {"noise.seed": {"integers": [5, 1]}}}}, "noise.seed.integers: needs [low, high] of integers"),
    ({"random": {"draws": 1, "parameters": {"noise.seed": {"integers": [1.5, 3]}}}}, "noise.seed.integers: needs [low, high] of integers"),
    ({"random": {"draws": 1, "parameters": {"noise.seed": {"uniform": [1, 3]}}}}, "noise.seed is an Integer variable: draw it with integers or choice"),
    ({"random": {"draws": 1, "parameters": {"noise.seed": {"choice": [1, 2.5]}}}}, "noise.seed.choice[1]: noise.seed is an Integer variable"),
    ({"random": {"draws": 1, "parameters": {"load.Fx": {"choice": []}}}}, "load.Fx.choice: needs a non-empty list"),
    ({"outputs": []}, "outputs: must be a non-empty list"),
    ({"outputs": ["resonator1.ay", "resonator3.ay"]}, "outputs[1]: \"resonator3.ay\" is not an output"),
    ({"outputs": ["rotor.x", "rotor.x"]}, "outputs[1]: rotor.x is listed twice"),
    ({"base": None}, "base: missing"),
    ({"base": [1]}, "base: must be an object"),
    ({"base": {"stop_time": 1}}, "base: output_interval: missing"),
    ({"base": {**BASE, "parameters": {"rotor.mas": 1}}}, "base: parameters.rotor.mas: unknown variable name"),
    ({"base": {**BASE, "parameters": {"bearing.ballCount": 8.5}}}, "base: parameters.bearing.ballCount"),
    ({"gird": {}}, "gird: unknown field"),
    ({"description": 3}, "description: must be a string"),
])
def test_a_bad_spec_is_refused_naming_the_field(changes, message):
    refused(spec_with(**changes), message)


def test_a_swept_input_that_the_base_table_sets_is_refused():
    base = {**BASE, "inputs": {"time": [0, 1], "shaft.speed": [20, 30]}}
    refused(spec_with(base=base), "grid.shaft.speed: the base's inputs table sets shaft.speed")
    assert len(load(spec_with(base={**BASE, "inputs": {"time": [0, 1], "load.Fx": [0, -5]}}))) == 18


def test_any_parameter_or_input_may_be_swept_and_integers_stay_integers():
    spec = load({"base": BASE, "grid": {"bearing.ballCount": [8, 10], "solver.method": [0, 2], "load.Fx": [-5]},
                 "random": {"draws": 1, "parameters": {"bearing.slipSeed": {"choice": [3, 4]}}}})
    values = spec.values(3)
    assert values == {"bearing.ballCount": 10, "bearing.slipSeed": values["bearing.slipSeed"], "load.Fx": -5, "solver.method": 2}
    assert all(isinstance(values[n], int) for n in ("bearing.ballCount", "solver.method", "bearing.slipSeed"))


def test_distributions_stay_in_their_ranges():
    spec = load({"base": BASE, "random": {"draws": 400, "seed": 3, "parameters": {
        "noise.acceleration": {"loguniform": [1e-4, 1e-1]}, "noise.seed": {"integers": [1, 3]},
        "load.Fx": {"choice": [-1, -2.5]}, "load.Fy": {"uniform": [-2, -1]}}}})
    draws = [spec.values(i) for i in range(len(spec))]
    assert all(1e-4 <= d["noise.acceleration"] <= 1e-1 for d in draws)
    assert {d["noise.seed"] for d in draws} == {1, 2, 3}
    assert {d["load.Fx"] for d in draws} == {-1, -2.5}
    logs = [math.log10(d["noise.acceleration"]) for d in draws]
    assert sum(x < -2.5 for x in logs) > 120 and sum(x > -2.5 for x in logs) > 120  # log-uniform, not uniform


def test_the_case_scenario_is_the_base_with_the_values():
    spec = load(EXAMPLE)
    scenario = spec.scenario(5)
    assert scenario["stop_time"] == 0.05 and scenario["parameters"]["unbalance.mass"] == 0
    assert {k: scenario["parameters"][k] for k in spec.swept} == spec.values(5)
    assert "c000005" in scenario["description"] and spec.sha256[:16] in scenario["description"]
    assert bearing_rotor._native.check_scenario(json=spec.scenario_json(5)) == 1001


def test_values_at_zero_are_what_the_run_reports():
    scenarios = [
        load(EXAMPLE).scenario(7),
        {"stop_time": 1e-3, "output_interval": 1e-3, "parameters": {"load.Fx": 5, "bearing.ballCount": 9, "rotor.mass": 4},
         "inputs": {"time": [-1.0, 0.5, 1.0], "shaft.speed": [10.0, 40.0, 50.0], "load.Fy": [-3.0, -7.0, -9.0]},
         "gear_mesh": {"teeth": 23, "mean": [1, -30], "ripple": [2, 10]}},
        {"stop_time": 1e-3, "output_interval": 1e-3, "inputs": {"time": [0.5, 1.0], "shaft.speed": [30.0, 40.0]}},
    ]
    for scenario in scenarios:
        reported = bearing_rotor.simulate(scenario, outputs=["shaft.angle"]).parameters
        computed = manifest.values_at_zero(scenario)
        assert computed == reported
        assert [type(v) for v in computed.values()] == [type(v) for v in reported.values()]
    assert list(manifest.values_at_zero(scenarios[0])) == [*bearing_rotor.INPUTS, *bearing_rotor.PARAMETERS]


def test_labels():
    defaults = dict(manifest.values_at_zero({"stop_time": 1, "output_interval": 1}))
    base = {**defaults, "bearing1.outer.depth": 0.0}
    assert labels.labels(base) == {"defect": "none", "bearing": "none", "depth": 0.0, "load": "weight-dominant",
                                   "unbalance_ratio": pytest.approx(0.01 * 5e-4 * 400 / (3 * 9.81))}
    assert labels.labels(defaults)["defect"] == "outer" and labels.labels(defaults)["bearing"] == "1"  # the start values
    inner2 = labels.labels({**base, "bearing2.inner.depth": 2e-5})
    assert (inner2["defect"], inner2["bearing"], inner2["depth"]) == ("inner", "2", 2e-5)
    several = labels.labels({**base, "bearing1.inner.depth": 1e-4, "bearing2.outer.depth": 1e-3})
    assert (several["defect"], several["bearing"], several["depth"]) == ("several", "both", 1e-3)
    same = labels.labels({**base, "bearing1.inner.depth": 1e-4, "bearing1.outer.depth": 1e-3})
    assert (same["defect"], same["bearing"]) == ("several", "1")
    # 29.4 N rotating at 20 rad/s against the weight: just at the threshold (0.0735 kg m x 400 = 29.4 N < 29.43 N)
    equal = labels.labels({**base, "unbalance.mass": 0.147, "unbalance.eccentricity": 0.5})
    assert equal["load"] == "weight-dominant" and equal["unbalance_ratio"] == pytest.approx(29.4 / 29.43)
    fast = labels.labels({**base, "unbalance.mass": 0.147, "unbalance.eccentricity": 0.5, "shaft.speed": 30.0})
    assert fast["load"] == "unbalance-dominant" and fast["unbalance_ratio"] == pytest.approx(0.0735 * 900 / 29.43)
    assert labels.labels({**base, "gravity.y": 0.0, "unbalance.mass": 0.147})["unbalance_ratio"] == math.inf
    unloaded = labels.labels({**base, "gravity.y": 0.0, "unbalance.mass": 0.0})
    assert unloaded["load"] == "unloaded" and math.isnan(unloaded["unbalance_ratio"])
    external = labels.labels({**base, "load.Fy": -40.0})
    assert external["load"] == "external-load-dominant"
    assert external["unbalance_ratio"] == pytest.approx(0.01 * 5e-4 * 400 / (29.43 + 40))
    meshed = labels.labels({**base, "load.Fy": 0.0}, gear_mesh={"teeth": 20, "mean": [0, -50], "ripple": [0, 5]})
    assert meshed["load"] == "external-load-dominant"


def run_cli(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "bearing_rotor.sweep", *map(str, args)],
                          capture_output=True, text=True, timeout=120, **kwargs)


def test_the_command_refuses_a_bad_spec_with_one_line_and_status_2(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(spec_with(grid={"shaft.speed": []})))
    run = run_cli(path, "-o", tmp_path / "ds")
    assert run.returncode == 2
    assert run.stderr.strip() == f"bearing_rotor.sweep: error: {path}: grid.shaft.speed: must be a non-empty list of numbers"
    assert not (tmp_path / "ds").exists()
    run = run_cli(tmp_path / "missing.json", "-o", tmp_path / "ds")
    assert run.returncode == 2 and "cannot read" in run.stderr and "Traceback" not in run.stderr
    run = run_cli(path)  # no -o
    assert run.returncode == 2 and "-o" in run.stderr
    run = run_cli(path, "-o", tmp_path / "ds", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1")
    assert run.returncode == 2 and "--workers" in run.stderr


def test_help_describes_every_option():
    run = run_cli("--help")
    assert run.returncode == 0
    for option in ("SWEEP.json", "-o DATASET", "--workers N", "--scheduler ADDRESS", "--dry-run", "--no-progress", "Exit status"):
        assert option in run.stdout, option
    for function in (sweep.run, sweep.estimate, sweep.dry_run, bearing_rotor.sweep.load):
        assert function.__doc__


def test_dry_run_counts_and_estimates_without_writing(tmp_path):
    path = tmp_path / "s.json"
    spec = spec_with(grid={"shaft.speed": [20, 100, 500], "bearing.ballDiameter": [0.0072, 0.05]})
    path.write_text(json.dumps(spec))
    run = run_cli(path, "-o", tmp_path / "ds", "--dry-run", "--workers", "2")
    assert run.returncode == 0, run.stderr
    out = run.stdout
    assert "12 cases (6 grid points x 2 random draws each)" in out
    assert "6 cases are refused by the package's checks" in out  # a ball as large as the pitch diameter
    assert "1001 samples x 4 columns" in out and "disk:" in out and "time: about" in out and "on 2 workers" in out
    assert "calibration: 5 case(s) run here" in out
    assert not (tmp_path / "ds").exists()
    estimate = sweep.estimate(spec, workers=1)
    assert estimate.cases == 12 and estimate.refused == 6 and estimate.to_run == 12
    assert 0.3 < estimate.compression < 1.2 and estimate.disk_bytes == pytest.approx(6 * 1001 * 4 * 8 * estimate.compression)


def test_ball_defects_are_labelled_ball_with_their_bearing_and_depth():
    base = dict(variables.defaults())
    base["bearing1.outer.depth"] = 0.0
    ball = labels.labels({**base, "bearing2.ball.depth": 5e-5})
    assert (ball["defect"], ball["bearing"], ball["depth"]) == ("ball", "2", 5e-5)
    mixed = labels.labels({**base, "bearing1.ball.depth": 5e-5, "bearing1.inner.depth": 1e-4})
    assert (mixed["defect"], mixed["bearing"]) == ("several", "1")


def test_a_sweep_base_is_healthy_unless_it_sets_a_defect():
    """The table's start values carry a 1 mm outer defect on bearing 1; a
    sweep base that sets no depth gets none, so that its cases are
    labelled by what the sweep sets."""
    spec = sweep.load({"base": {"stop_time": 0.01, "output_interval": 1e-4},
                       "grid": {"bearing1.ball.depth": [0, 1e-4]}})
    scenarios = [spec.scenario(i)["parameters"] for i in range(len(spec))]
    assert scenarios[0]["bearing1.outer.depth"] == 0.0 and scenarios[1]["bearing1.ball.depth"] == 1e-4
    assert labels.labels({**variables.defaults(), **scenarios[0]})["defect"] == "none"
    assert labels.labels({**variables.defaults(), **scenarios[1]})["defect"] == "ball"
    kept = sweep.load({"base": {"parameters": {"bearing1.outer.depth": 1e-3}, "stop_time": 0.01,
                                "output_interval": 1e-4}})
    assert kept.scenario(0)["parameters"]["bearing1.outer.depth"] == 1e-3


def test_the_dry_run_names_cases_too_short_to_diagnose():
    spec = sweep.load({"base": {"stop_time": 1.0, "output_interval": 1e-4},
                       "grid": {"shaft.speed": [10, 300]}})
    short = sweep.too_short_to_diagnose(spec)
    assert [(c, s) for c, s, _ in short] == [("c000000", 10.0)]
    assert short[0][2] == pytest.approx(4 * 2 * math.pi / 10)
