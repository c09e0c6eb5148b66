"""Shared fixtures: the packed FMU, the weight-dominant scenario and its
native reference run (the CLI `bearing-rotor simulate`, i.e. the same Rust
library without the FMI layer)."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "BearingRotor.fmu"
#: The FMI 3.0 FMU of the same model, packed by the same fmu-pack run.
FMU3 = ROOT / "target" / "fmu" / "fmi3" / "BearingRotor.fmu"
#: The command line to compare with: $BEARING_ROTOR_CLI when set (the test
#: command points it at the binary `cargo test` built), else the release
#: build, built here if needed.
CLI = pathlib.Path(os.environ.get("BEARING_ROTOR_CLI", ROOT / "target" / "release" / "bearing-rotor"))

#: The weight-dominant case of docs/design/MODEL.md, shortened to 0.5 s.
WEIGHT_OUTER_STOP_TIME = 0.5
OUTPUT_INTERVAL = 2e-5


@pytest.fixture(autouse=True)
def working_directory_is_kept():
    """A test must leave the process where it found it. fmpy loads an FMU's
    library with a chdir into the FMU folder and back, which a failed load or
    a construction in threads can leave undone; the folder is deleted when
    the test ends, and every later test would then fail on a missing
    working directory. This names the test that moved it and moves back."""
    before = os.getcwd()
    yield
    try:
        after = os.getcwd()
    except FileNotFoundError:
        after = "a deleted directory"
    if after != before:
        os.chdir(before)
        pytest.fail(f"the test left the working directory in {after} (it was {before})")


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU.is_file(), f"{FMU} is missing: run `cargo run --release -p fmu-pack` first"
    return str(FMU)


@pytest.fixture(scope="session")
def fmu3_path():
    assert FMU3.is_file(), f"{FMU3} is missing: run `cargo run --release -p fmu-pack` first"
    return str(FMU3)


@pytest.fixture(scope="session")
def weight_outer():
    """The scenario file's content, with the stop time of the test."""
    scenario = json.loads((ROOT / "scenarios" / "weight_outer.json").read_text())
    scenario["stop_time"] = WEIGHT_OUTER_STOP_TIME
    assert scenario["output_interval"] == OUTPUT_INTERVAL
    return scenario


@pytest.fixture(scope="session")
def native_run(weight_outer, tmp_path_factory):
    """The native CLI's CSV of the scenario as a numpy record array."""
    if "BEARING_ROTOR_CLI" not in os.environ:
        subprocess.run(
            ["cargo", "build", "--release", "--quiet", "--bin", "bearing-rotor"],
            cwd=ROOT,
            check=True,
        )
    assert CLI.is_file(), f"{CLI} is missing"
    directory = tmp_path_factory.mktemp("native")
    scenario_file = directory / "weight_outer.json"
    scenario_file.write_text(json.dumps(weight_outer))
    csv = directory / "native.csv"
    subprocess.run([str(CLI), "simulate", str(scenario_file), "-o", str(csv)], check=True)
    return np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
