"""The Result object and the module constants."""

import json

import numpy as np
import pytest

import bearing_rotor
from conftest import SCENARIOS, bits


def test_module_constants():
    assert bearing_rotor.__version__ == "0.1.0" or bearing_rotor.__version__.count(".") == 2
    assert bearing_rotor.GUID.startswith("{") and bearing_rotor.GUID.endswith("}")
    assert "resonator1.ay" in bearing_rotor.OUTPUTS and "shaft.angle" in bearing_rotor.OUTPUTS
    assert "rotor.mass" in bearing_rotor.PARAMETERS and "shaft.speed" not in bearing_rotor.PARAMETERS
    assert bearing_rotor.INPUTS == ("shaft.speed", "load.Fx", "load.Fy")
    assert issubclass(bearing_rotor.SimulationError, RuntimeError)


def test_result_holds_time_outputs_parameters_and_stats(weight_outer_short, weight_outer_short_result):
    result = weight_outer_short_result
    n = round(weight_outer_short["stop_time"] / weight_outer_short["output_interval"]) + 1
    assert len(result) == n == len(result.time)
    assert result.time.dtype == np.float64 and result.time[0] == 0.0
    assert result.time[-1] == weight_outer_short["stop_time"]
    assert list(result.keys()) == list(result.outputs) == list(bearing_rotor.OUTPUTS)
    assert "resonator1.ay" in result and "time" not in result and "rotor.mass" not in result
    for name in result.outputs:
        column = result[name]
        assert column.dtype == np.float64 and column.shape == (n,) and np.all(np.isfinite(column))
    # Every parameter and input, defaults included; Integer variables as int.
    assert set(result.parameters) == set(bearing_rotor.PARAMETERS) | set(bearing_rotor.INPUTS)
    for name, value in weight_outer_short["parameters"].items():
        assert result.parameters[name] == value, name
    assert result.parameters["rotor.mass"] == 3.0
    assert isinstance(result.parameters["bearing.ballCount"], int)
    assert isinstance(result.parameters["solver.method"], int)
    assert result.parameters["shaft.speed"] == 20.0
    stats = result.stats
    assert set(stats) == {
        "accepted_steps", "rejected_steps", "derivative_evaluations",
        "defect_entries", "defect_exits", "contact_switches", "wall_time_s",
    }
    assert stats["accepted_steps"] > 1000 and stats["defect_entries"] > 0
    assert 0 < stats["wall_time_s"] < 60
    assert result.scenario == weight_outer_short
    assert result.guid == bearing_rotor.GUID
    assert repr(result).startswith("<bearing_rotor.Result: 10001 samples")


def test_missing_output_is_a_keyerror_naming_the_outputs(weight_outer_short_result):
    with pytest.raises(KeyError, match="resonator1.ay"):
        weight_outer_short_result["rotor.mass"]
    with pytest.raises(KeyError, match="Result.time"):
        weight_outer_short_result["time"]


def test_chosen_outputs_in_the_order_asked_and_equal_to_the_full_run(weight_outer_short, weight_outer_short_result):
    chosen = bearing_rotor.simulate(weight_outer_short, outputs=["shaft.angle", "resonator1.ay"])
    assert chosen.outputs == ("shaft.angle", "resonator1.ay")
    for name in chosen.outputs:
        assert np.array_equal(bits(chosen[name]), bits(weight_outer_short_result[name]))


def test_a_path_and_a_dict_give_the_same_run(tmp_path):
    scenario = json.loads((SCENARIOS / "healthy.json").read_text())
    scenario["stop_time"] = 0.02
    path = tmp_path / "healthy.json"
    path.write_text(json.dumps(scenario))
    by_path = bearing_rotor.simulate(path, outputs=["resonator1.ay"])
    by_str = bearing_rotor.simulate(str(path), outputs=["resonator1.ay"])
    by_dict = bearing_rotor.simulate(scenario, outputs=["resonator1.ay"])
    assert by_path.scenario_json == path.read_text()
    for other in (by_str, by_dict):
        assert np.array_equal(bits(other["resonator1.ay"]), bits(by_path["resonator1.ay"]))


def test_numpy_scalars_and_arrays_are_accepted():
    plain = {
        "parameters": {"unbalance.mass": 0.0, "bearing.ballCount": 9, "bearing1.outer.depth": 0.001},
        "stop_time": 0.01,
        "output_interval": 1e-4,
        "inputs": {"time": [0.0, 0.005], "shaft.speed": [20.0, 25.0]},
        "gear_mesh": {"teeth": 23, "mean": [0.0, -30.0], "ripple": [0.0, 10.0]},
    }
    with_numpy = {
        "parameters": {
            "unbalance.mass": np.float64(0.0),
            "bearing.ballCount": np.int64(9),
            "bearing1.outer.depth": np.float64(0.001),
        },
        "stop_time": np.float64(0.01),
        "output_interval": np.float64(1e-4),
        "inputs": {"time": np.array([0.0, 0.005]), "shaft.speed": np.array([20, 25], dtype=np.int32)},
        "gear_mesh": {"teeth": np.int32(23), "mean": np.array([0.0, -30.0]), "ripple": (np.float64(0), 10)},
    }
    a = bearing_rotor.simulate(plain, outputs=["resonator1.ay", "rotor.y"])
    b = bearing_rotor.simulate(with_numpy, outputs=["resonator1.ay", "rotor.y"])
    assert b.parameters["bearing.ballCount"] == 9
    for name in a.outputs:
        assert np.array_equal(bits(a[name]), bits(b[name])), name


def test_every_python_float_arrives_exactly():
    # Python's repr is the shortest text that reads back to the same float;
    # the scenario parser (serde_json with float_roundtrip) reads it exactly.
    rng = np.random.default_rng(7)
    values = [float(x) for x in rng.uniform(0.0, 1.0, 40)]
    for x in values:
        result = bearing_rotor.simulate(
            {"parameters": {"bearing1.inner.angle": x}, "stop_time": 1e-5, "output_interval": 1e-5},
            outputs=["rotor.x"],
        )
        assert result.parameters["bearing1.inner.angle"] == x, x


def test_the_arrays_are_the_rust_vectors_handed_over_without_a_copy(weight_outer_short_result):
    for array in (weight_outer_short_result.time, weight_outer_short_result["resonator1.ay"]):
        assert not array.flags.owndata and type(array.base).__name__ == "PySliceContainer"
        assert array.flags.c_contiguous


def test_a_bearing_past_the_models_range_is_the_clis_warning():
    with pytest.warns(RuntimeWarning, match="bearing 1 is deformed by"):
        bearing_rotor.simulate(
            {"parameters": {"load.Fy": -1e7}, "stop_time": 0.01, "output_interval": 1e-3}, outputs=["rotor.y"]
        )
