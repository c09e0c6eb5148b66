"""Shared fixtures of the Python package's tests. They run on the installed
wheel (scripts/test.sh builds and installs it), against the CLI
(target/release/bearing-rotor) and the packed FMU (target/fmu)."""

import json
import os
import pathlib
import subprocess

import pytest

import bearing_rotor

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIOS = ROOT / "scenarios"
#: The command line to compare with: $BEARING_ROTOR_CLI when set (the test
#: command points it at the binary `cargo test` built), else the release
#: build, built here if needed.
CLI = pathlib.Path(os.environ.get("BEARING_ROTOR_CLI", ROOT / "target" / "release" / "bearing-rotor"))
FMU = ROOT / "target" / "fmu" / "BearingRotor.fmu"

#: The weight-dominant outer-race case, shortened for the comparisons.
SHORT_STOP_TIME = 0.2

if (ROOT / "crates" / "bearing-rotor-python" / "bearing_rotor") in pathlib.Path(bearing_rotor.__file__).resolve().parents:
    raise RuntimeError(
        f"bearing_rotor was imported from the source tree ({bearing_rotor.__file__}), not from the "
        "installed wheel: run the tests from the repository root (bash scripts/test.sh)"
    )


def load_scenario(name):
    return json.loads((SCENARIOS / name).read_text())


@pytest.fixture(scope="session")
def cli():
    """The command line, built if needed (as tests/python does)."""
    if "BEARING_ROTOR_CLI" not in os.environ:
        subprocess.run(
            ["cargo", "build", "--release", "--quiet", "--bin", "bearing-rotor"], cwd=ROOT, check=True
        )
    assert CLI.is_file(), f"{CLI} is missing"
    return str(CLI)


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU.is_file(), f"{FMU} is missing: run `cargo run --release -p fmu-pack` first"
    return str(FMU)


@pytest.fixture(scope="session")
def weight_outer_short():
    scenario = load_scenario("weight_outer.json")
    scenario["stop_time"] = SHORT_STOP_TIME
    return scenario


@pytest.fixture(scope="session")
def weight_outer_short_file(weight_outer_short, tmp_path_factory):
    """The shortened scenario as a file (what the CLI reads)."""
    path = tmp_path_factory.mktemp("scenario") / "weight_outer_short.json"
    path.write_text(json.dumps(weight_outer_short, indent=2))
    return path


@pytest.fixture(scope="session")
def weight_outer_short_result(weight_outer_short_file):
    return bearing_rotor.simulate(weight_outer_short_file)


def bits(values):
    """The float64 values as their bit patterns (-0.0 differs from 0.0, NaN from NaN)."""
    import numpy as np

    return np.ascontiguousarray(values, dtype=np.float64).view(np.uint64)


@pytest.fixture
def failing_scenario():
    """A load no bearing survives from t = 4 ms: the state overflows within
    the step, the integration fails at the 5 ms breakpoint (crates/bearing-rotor-fmu/tests/fmu_calls.rs
    provokes the FMU's failure the same way)."""
    return {
        "parameters": {"unbalance.mass": 0.0},
        "stop_time": 0.01,
        "output_interval": 1e-3,
        "inputs": {"time": [0.0, 0.004, 0.005], "load.Fy": [0.0, 0.0, -1e300]},
    }


@pytest.fixture(scope="module")
def cluster():
    """A real Dask LocalCluster of 2 worker processes, one per test module
    that asks for it."""
    import logging

    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.ERROR) as local:
        yield local
