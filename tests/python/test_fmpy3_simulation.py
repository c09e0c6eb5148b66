"""The FMI 3.0 FMU in fmpy: schema and model-structure validation, and the
same numbers as the FMI 2.0 FMU to the last bit, in Co-Simulation
(simulate_fmu) and in Model Exchange (fmpy's CVode, with the event times)."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import OUTPUT_INTERVAL, WEIGHT_OUTER_STOP_TIME


def test_validate_fmu_reports_no_problem(fmu3_path):
    assert validate_fmu(fmu3_path) == []


def test_model_description_has_the_variables_of_the_2_0_fmu(fmu_path, fmu3_path):
    md2 = read_model_description(fmu_path)
    md3 = read_model_description(fmu3_path)
    assert md3.fmiVersion == "3.0"
    assert md3.modelExchange is not None and md3.coSimulation is not None
    assert md3.numberOfEventIndicators == md2.numberOfEventIndicators == 18
    assert md3.numberOfContinuousStates == 18
    types = {"Real": "Float64", "Integer": "Int32"}
    by_name = {v.name: v for v in md3.modelVariables}
    for v in md2.modelVariables:
        w = by_name[v.name]
        assert (w.valueReference, w.type, w.causality, w.variability, w.start, w.unit) == (
            v.valueReference, types[v.type], v.causality, v.variability, v.start, v.unit), v.name
    extra = {v.name for v in md3.modelVariables} - {v.name for v in md2.modelVariables}
    assert extra == {"time", "eventIndicators"}
    assert by_name["time"].causality == "independent"
    assert by_name["eventIndicators"].shape == (md2.numberOfEventIndicators,)
    units = {u.name: [d.name for d in u.displayUnits] for u in md3.unitDefinitions}
    assert units["rad/s"] == ["rpm"] and units["rad"] == ["deg"]


def results_equal(a, b):
    assert a.dtype.names == b.dtype.names
    assert len(a) == len(b)
    for name in a.dtype.names:
        assert np.array_equal(a[name], b[name]), name


def test_co_simulation_is_bit_identical_to_the_2_0_fmu(fmu_path, fmu3_path, weight_outer):
    """Every output at every one of the 25 001 communication points."""
    runs = [
        simulate_fmu(path, stop_time=WEIGHT_OUTER_STOP_TIME, output_interval=OUTPUT_INTERVAL,
                     start_values=weight_outer["parameters"])
        for path in (fmu_path, fmu3_path)
    ]
    assert len(runs[0]) == round(WEIGHT_OUTER_STOP_TIME / OUTPUT_INTERVAL) + 1
    results_equal(*runs)
    assert np.max(np.abs(runs[1]["resonator1.ay"])) > 0.1, "the defect impacts are in the run"


def test_model_exchange_with_cvode_is_bit_identical_to_the_2_0_fmu(fmu_path, fmu3_path):
    """fmpy's CVode through the derivatives and event indicators: the same
    rows, the state events at the same times."""
    runs = [
        simulate_fmu(path, fmi_type="ModelExchange", solver="CVode", stop_time=0.2,
                     output_interval=OUTPUT_INTERVAL, start_values={"unbalance.mass": 0.0},
                     output=["resonator1.ay", "bearing1.Fy", "rotor.y"], record_events=True)
        for path in (fmu_path, fmu3_path)
    ]
    results_equal(*runs)
    t = runs[1]["time"]
    off_grid = np.abs(t / OUTPUT_INTERVAL - np.rint(t / OUTPUT_INTERVAL)) > 1e-6
    assert off_grid.sum() > 0, "state events were located between output points"


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_the_command_line_runs_both_interfaces(fmu3_path, fmi_type):
    result = simulate_fmu(fmu3_path, fmi_type=fmi_type, stop_time=0.01, output_interval=1e-4,
                          output=["shaft.angle"])
    # The shaft turned at the default 20 rad/s.
    assert result["shaft.angle"][-1] == pytest.approx(0.2, rel=1e-9)


def test_drivetrain_3_0_is_valid_and_bit_identical_to_its_2_0_fmu():
    """The second FMU of the workspace, Co-Simulation only, from its own
    table: 1 s of the speed ramp and gear mesh at 1 kHz."""
    from conftest import ROOT

    fmu2 = ROOT / "target" / "fmu" / "Drivetrain.fmu"
    fmu3 = ROOT / "target" / "fmu" / "fmi3" / "Drivetrain.fmu"
    assert fmu3.is_file(), f"{fmu3} is missing: run `cargo run --release -p fmu-pack` first"
    assert validate_fmu(str(fmu3)) == []
    md3 = read_model_description(str(fmu3))
    assert md3.fmiVersion == "3.0" and md3.modelExchange is None
    runs = [simulate_fmu(str(path), stop_time=1.0, output_interval=1e-3) for path in (fmu2, fmu3)]
    results_equal(*runs)
    assert runs[1]["shaft.speed"][-1] > 0
