"""diagnose and frequencies on arrays and geometry alone: a record loaded with
scipy.io.loadmat gives the CLI's report of the same .mat file; speed, rpm and
the contact angle; refusals name the keyword; the native functions and their
stubs take keyword-only arguments."""

import ast
import inspect
import json
import math
import pathlib
import subprocess

import numpy as np
import pytest
import scipy.io

import bearing_rotor
import bearing_rotor._native as native
from conftest import ROOT

#: 1 s at 12 kHz of synthetic outer-race impacts (see the generating script
#: beside it): 9 balls of 7.94 mm on a 39.04 mm pitch circle at 1797 rpm.
MAT = ROOT / "crates" / "bearing-rotor-scenario" / "tests" / "data" / "small_v5.mat"
BEARING = dict(balls=9, ball_diameter=0.00794, pitch_diameter=0.03904)
RATE = 12_000.0
RPM = 1797.0


@pytest.fixture(scope="module")
def record():
    return scipy.io.loadmat(MAT)["X001_DE_time"][:, 0]


def cli_json(cli, *args):
    run = subprocess.run([cli, *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(run.stdout)


def bearing_options():
    return ["--balls", "9", "--ball-diameter", "0.00794", "--pitch-diameter", "0.03904"]


def test_a_loadmat_record_gives_the_clis_report(cli, record):
    report = bearing_rotor.diagnose(record, RATE, signal_name="X001_DE_time", rpm=RPM, **BEARING)
    expected = cli_json(
        cli, "diagnose", str(MAT), "--signal", "X001_DE_time", "--sample-rate", "12000",
        "--rpm", "1797", *bearing_options(),
    )
    assert report == expected
    by_speed = bearing_rotor.diagnose(
        record, RATE, signal_name="X001_DE_time", speed=RPM * 2 * math.pi / 60, **BEARING
    )
    assert by_speed == report
    assert math.isclose(report["frequencies"]["shaft_hz"], RPM / 60)


def test_the_contact_angle_enters_the_frequencies(cli, record):
    f = bearing_rotor.frequencies(rpm=RPM, contact_angle=40.0, **BEARING)
    d_over_D = 0.00794 / 0.03904 * math.cos(math.radians(40.0))
    f_s = RPM / 60
    assert math.isclose(f["cage_hz"], f_s / 2 * (1 - d_over_D))
    assert math.isclose(f["bpfo_hz"], 9 * f["cage_hz"])
    assert math.isclose(f["bpfi_hz"], 9 * (f_s - f["cage_hz"]))
    assert math.isclose(f["bsf_hz"], 0.03904 / (2 * 0.00794) * f_s * (1 - d_over_D**2))
    assert f == cli_json(cli, "frequencies", *bearing_options(), "--rpm", "1797", "--contact-angle", "40")
    report = bearing_rotor.diagnose(record, RATE, rpm=RPM, contact_angle=40.0, **BEARING)
    assert report["frequencies"] == f


def test_refusals_name_the_keyword_and_value(record):
    with pytest.raises(ValueError, match=r"speed=-5: is negative"):
        bearing_rotor.diagnose(record, RATE, speed=-5.0, **BEARING)
    with pytest.raises(ValueError, match=r"speed=1796: implies a shaft frequency of 285.8"):
        bearing_rotor.diagnose(record, RATE, speed=1796.0, **BEARING)
    with pytest.raises(ValueError, match=r"rpm=17970 \(1881.8"):
        bearing_rotor.diagnose(record, RATE, rpm=17970.0, **BEARING)
    with pytest.raises(ValueError, match=r"contact_angle=95: must lie in"):
        bearing_rotor.diagnose(record, RATE, rpm=RPM, contact_angle=95.0, **BEARING)
    with pytest.raises(ValueError, match=r"baseline: lasts 0.5 s"):
        bearing_rotor.diagnose(record, RATE, rpm=RPM, baseline=record[:6000], **BEARING)
    with pytest.raises(TypeError, match="not both"):
        bearing_rotor.diagnose(record, RATE, rpm=RPM, speed=188.0, **BEARING)
    with pytest.raises(ValueError, match=r"rpm=-1 \(-0.1047 rad/s\): is negative"):
        bearing_rotor.frequencies(rpm=-1.0, **BEARING)


def test_a_longer_baseline_is_cut_to_the_record(record):
    longer = np.concatenate([record, record])
    report = bearing_rotor.diagnose(record, RATE, rpm=RPM, baseline=longer, **BEARING)
    assert report["analysed"]["baseline"].startswith("the given healthy record")


def test_the_native_functions_take_keywords_only():
    stubs = ast.parse(pathlib.Path(native.__file__).with_name("_native.pyi").read_text())
    stubbed = {f.name: f for f in stubs.body if isinstance(f, ast.FunctionDef)}
    public = {name for name, f in vars(native).items() if callable(f) and inspect.isbuiltin(f)}
    assert set(stubbed) == public
    for name, stub in stubbed.items():
        assert not stub.args.args, f"{name} has positional arguments in the stub"
        parameters = inspect.signature(getattr(native, name)).parameters.values()
        assert all(p.kind is inspect.Parameter.KEYWORD_ONLY for p in parameters), name
        assert [a.arg for a in stub.args.kwonlyargs] == [p.name for p in parameters], name
    with pytest.raises(TypeError):
        native.diagnose(np.zeros(100), RATE)  # type: ignore[misc]
