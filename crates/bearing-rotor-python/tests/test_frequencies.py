"""frequencies: of a scenario (the CLI's `frequencies --json`) or of a geometry."""

import json
import math
import subprocess

import pytest

import bearing_rotor
from conftest import SCENARIOS


def test_a_scenario_gives_the_clis_object(cli):
    path = SCENARIOS / "weight_outer.json"
    run = subprocess.run([cli, "frequencies", str(path), "--json"], check=True, capture_output=True, text=True)
    expected = json.loads(run.stdout)
    assert bearing_rotor.frequencies(path) == expected
    assert bearing_rotor.frequencies(json.loads(path.read_text())) == expected
    assert set(expected) == {"shaft_hz", "cage_hz", "bpfo_hz", "bpfi_hz", "bsf_hz"}


def test_geometry_and_speed():
    f = bearing_rotor.frequencies(balls=8, ball_diameter=0.0072, pitch_diameter=0.0449, speed=20.0)
    assert f == bearing_rotor.frequencies(SCENARIOS / "weight_outer.json")  # Table 1, 20 rad/s
    assert math.isclose(f["shaft_hz"], 20 / (2 * math.pi))
    assert math.isclose(f["bpfo_hz"] + f["bpfi_hz"], 8 * f["shaft_hz"])


def test_bad_geometry_is_refused():
    good = dict(balls=8, ball_diameter=0.0072, pitch_diameter=0.0449, speed=20.0)
    for name in good:
        with pytest.raises(ValueError, match=name):
            bearing_rotor.frequencies(**{**good, name: None})
        with pytest.raises(ValueError, match=name):
            bearing_rotor.frequencies(**{**good, name: 0})
        with pytest.raises(ValueError, match=name):
            bearing_rotor.frequencies(**{**good, name: -1})
    with pytest.raises(ValueError, match="ball_diameter=0.05: must be smaller than the pitch diameter"):
        bearing_rotor.frequencies(**{**good, "ball_diameter": 0.05})
    with pytest.raises(ValueError, match="whole number"):
        bearing_rotor.frequencies(**{**good, "balls": 8.5})
    with pytest.raises(TypeError, match="not both"):
        bearing_rotor.frequencies(SCENARIOS / "weight_outer.json", speed=20.0)
    with pytest.raises(TypeError, match="number"):
        bearing_rotor.frequencies(**{**good, "speed": "20"})
