"""Every refusal and failure: the exception type of the scenario error's kind,
the CLI's message naming the field, SimulationError for a failed run."""

import json
import subprocess

import numpy as np
import pytest

import bearing_rotor

BASE = {"stop_time": 0.01, "output_interval": 1e-3}


def scenario(**parameters):
    return {**BASE, "parameters": parameters}


def cli_message(cli, tmp_path, content):
    """What `bearing-rotor simulate` prints for the same scenario."""
    path = tmp_path / "s.json"
    path.write_text(content if isinstance(content, str) else json.dumps(content))
    run = subprocess.run([cli, "simulate", str(path), "-o", str(tmp_path / "out.csv")], capture_output=True, text=True)
    assert run.returncode == 1
    prefix = f"bearing-rotor simulate: {path}: "
    assert run.stderr.startswith(prefix), run.stderr
    return run.stderr[len(prefix):].strip()


def test_unknown_parameter_is_a_keyerror_with_the_clis_message(cli, tmp_path):
    bad = scenario(**{"rotor.mas": 3})
    with pytest.raises(KeyError) as info:
        bearing_rotor.simulate(bad)
    message = info.value.args[0]
    assert "parameters.rotor.mas" in message
    assert message == cli_message(cli, tmp_path, bad)


def test_unknown_field_is_a_keyerror():
    with pytest.raises(KeyError, match="stoptime"):
        bearing_rotor.simulate({**BASE, "stoptime": 1})


def test_wrong_type_is_a_typeerror(cli, tmp_path):
    bad = scenario(**{"bearing.ballCount": 8.5})
    with pytest.raises(TypeError, match=r"parameters\.bearing\.ballCount") as info:
        bearing_rotor.simulate(bad)
    assert info.value.args[0] == cli_message(cli, tmp_path, bad)
    with pytest.raises(TypeError, match=r"parameters\.rotor\.mass"):
        bearing_rotor.simulate(scenario(**{"rotor.mass": "3"}))


def test_out_of_range_value_is_a_valueerror_naming_the_field(cli, tmp_path):
    bad = scenario(**{"rotor.mass": -3})
    with pytest.raises(ValueError, match=r"^parameters\.rotor\.mass: ") as info:
        bearing_rotor.simulate(bad)
    assert info.value.args[0] == cli_message(cli, tmp_path, bad)
    with pytest.raises(ValueError, match="bearing.ballDiameter"):
        bearing_rotor.simulate(scenario(**{"bearing.ballDiameter": 0.1}))
    with pytest.raises(ValueError, match="output_interval"):
        bearing_rotor.simulate({"stop_time": 1, "output_interval": 0})


def test_missing_stop_time_is_a_keyerror():
    with pytest.raises(KeyError, match="stop_time: missing"):
        bearing_rotor.simulate({"output_interval": 1e-3})


def test_bad_json_file_is_a_valueerror_naming_the_file(cli, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"stop_time": 1, ')
    with pytest.raises(ValueError, match="not valid JSON") as info:
        bearing_rotor.simulate(path)
    assert info.value.args[0].startswith(f"{path}: ")
    assert info.value.args[0] == f"{path}: " + cli_message(cli, tmp_path, '{"stop_time": 1, ')
    path.write_text(json.dumps(scenario(**{"rotor.mass": 0})))
    with pytest.raises(ValueError, match=f"^{path}: parameters.rotor.mass"):
        bearing_rotor.simulate(path)


def test_missing_file_is_a_filenotfounderror(tmp_path):
    missing = tmp_path / "nope.json"
    with pytest.raises(FileNotFoundError, match=f"cannot read {missing}"):
        bearing_rotor.simulate(missing)
    with pytest.raises(OSError, match="cannot read"):
        bearing_rotor.simulate(tmp_path)


def test_a_scenario_of_another_type_is_a_typeerror():
    with pytest.raises(TypeError, match="dict .* or a path"):
        bearing_rotor.simulate(42)


def test_unknown_output_name_is_a_keyerror_listing_the_outputs():
    with pytest.raises(KeyError) as info:
        bearing_rotor.simulate(BASE, outputs=["resonator3.ay"])
    message = info.value.args[0]
    assert "resonator3.ay" in message and all(name in message for name in bearing_rotor.OUTPUTS)
    with pytest.raises(KeyError, match="rotor.mass"):
        bearing_rotor.simulate(BASE, outputs=["rotor.mass"])  # a parameter, not an output
    with pytest.raises(TypeError, match="list of output names"):
        bearing_rotor.simulate(BASE, outputs="resonator1.ay")
    with pytest.raises(ValueError, match="twice"):
        bearing_rotor.simulate(BASE, outputs=["rotor.x", "rotor.x"])


def test_a_value_json_cannot_hold_is_a_typeerror_naming_its_path():
    with pytest.raises(TypeError, match=r"^parameters\.rotor\.mass: a set is not JSON-serializable"):
        bearing_rotor.simulate(scenario(**{"rotor.mass": {3}}))
    with pytest.raises(TypeError, match=r"^inputs\.time\[1\]: "):
        bearing_rotor.simulate({**BASE, "inputs": {"time": [0, object()], "shaft.speed": [1, 2]}})
    with pytest.raises(TypeError, match=r"^parameters: key 3"):
        bearing_rotor.simulate({**BASE, "parameters": {3: 1.0}})
    with pytest.raises(ValueError, match=r"^parameters\.rotor\.mass: must be a finite number"):
        bearing_rotor.simulate(scenario(**{"rotor.mass": float("nan")}))
    with pytest.raises(ValueError, match=r"^stop_time: must be a finite number"):
        bearing_rotor.simulate({**BASE, "stop_time": np.inf})


def test_a_numerical_failure_raises_simulationerror_with_the_time(failing_scenario, cli, tmp_path):
    with pytest.raises(bearing_rotor.SimulationError) as info:
        bearing_rotor.simulate(failing_scenario)
    error = info.value
    assert isinstance(error, RuntimeError)
    assert 0.004 <= error.time <= 0.005
    assert error.index is None
    assert error.reason
    assert str(error) == f"integration failed at t = {error.time} s: {error.reason}"
    path = tmp_path / "failing.json"
    path.write_text(json.dumps(failing_scenario))
    out = tmp_path / "failing.csv"
    run = subprocess.run([cli, "simulate", str(path), "-o", str(out)], capture_output=True, text=True)
    assert run.returncode == 1 and not out.exists()
    assert run.stderr.strip().endswith(f"bearing-rotor simulate: {error}")
