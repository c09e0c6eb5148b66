"""bearing_rotor.simulate gives the FMU's outputs bit for bit when fmpy's
FMU2Slave steps to the same communication points (t_k = k / rate), as the
scenario runner does; fmpy's simulate_fmu puts its points at start + n *
interval, which differ from k / rate in the last bit at some points, so it
agrees within the integrator's tolerance only."""

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from conftest import SHORT_STOP_TIME, bits


def run_fmu2slave(fmu_path, parameters, output_interval, stop_time, tmp_path):
    description = read_model_description(fmu_path)
    variables = {v.name: v for v in description.modelVariables}
    outputs = [v.name for v in description.modelVariables if v.causality == "output"]
    directory = extract(fmu_path, str(tmp_path / "fmu"))
    slave = FMU2Slave(
        guid=description.guid,
        unzipDirectory=directory,
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName="identity",
    )
    slave.instantiate()
    for name, value in parameters.items():
        if variables[name].type == "Integer":
            slave.setInteger([variables[name].valueReference], [int(value)])
        else:
            slave.setReal([variables[name].valueReference], [float(value)])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    vrs = [variables[n].valueReference for n in outputs]
    rate = round(1 / output_interval)
    samples = round(stop_time * rate) + 1
    rows = [slave.getReal(vrs)]
    t = 0.0
    for k in range(1, samples):
        h = k / rate - t
        slave.doStep(t, h)
        t = t + h
        rows.append(slave.getReal(vrs))
    slave.terminate()
    slave.freeInstance()
    return description.guid, outputs, np.array(rows)


def test_outputs_equal_the_fmu_on_the_same_grid_bit_for_bit(fmu_path, weight_outer_short, weight_outer_short_result, tmp_path):
    guid, outputs, rows = run_fmu2slave(
        fmu_path, weight_outer_short["parameters"], weight_outer_short["output_interval"], SHORT_STOP_TIME, tmp_path
    )
    result = weight_outer_short_result
    assert guid == result.guid
    assert tuple(outputs) == result.outputs
    assert rows.shape == (len(result), len(outputs))
    for i, name in enumerate(outputs):
        assert np.array_equal(bits(rows[:, i]), bits(result[name])), name


def test_simulate_fmu_agrees_within_the_solver_tolerance(fmu_path, weight_outer_short, weight_outer_short_result):
    fmpy_result = simulate_fmu(
        fmu_path,
        stop_time=SHORT_STOP_TIME,
        output_interval=weight_outer_short["output_interval"],
        start_values=weight_outer_short["parameters"],
    )
    result = weight_outer_short_result
    assert len(fmpy_result) == len(result)
    assert np.max(np.abs(fmpy_result["time"] - result.time)) < 1e-12
    tolerance = result.parameters["solver.tolerance"]
    for name in result.outputs:
        scale = np.max(np.abs(result[name]))
        assert np.max(np.abs(fmpy_result[name] - result[name])) <= tolerance * scale, name
