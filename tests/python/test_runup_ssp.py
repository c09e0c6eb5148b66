"""The run-up example (examples/runup, target/fmu/RunUp.ssp written by
`cargo run --release -p fmu-pack`): simulated headless by
fmpy.ssp.simulate_ssp and, as a container FMU built with
fmpy.container_fmu from the same package, by fmpy.simulate_fmu.

Both masters are fixed-step Jacobi masters: in the step [t_k, t_k + h]
the bearing holds the drive's outputs of t_k. They differ in two details
of fmpy 0.3.32's simulate_ssp, which the comparisons follow exactly:

* simulate_ssp starts every connector at 0.0 and does not pass the
  drive's initial outputs on before the first step, so in the first step
  the bearing turns at 0 rad/s with no load; the container passes them on
  after initialization;
* simulate_ssp labels each row with the time at the start of the step
  although the row holds the values at its end; the container's rows are
  labelled with their own time.

The equality test feeds the stand-alone BearingRotor.fmu the very input
sequence the bearing got in the system and asks for identical outputs,
bit for bit: the system adds nothing to the bearing but its inputs. (Slip
and noise do not exist on this branch; the bearing's defaults have
neither.)

The run-up's parameters are the package's; the tests simulate its first
STOP_TIME seconds at a 10 kHz communication rate to stay short.
"""

import pathlib
import sys
import time

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

ROOT = pathlib.Path(__file__).resolve().parents[2]
SSP = ROOT / "target" / "fmu" / "RunUp.ssp"
BEARING_FMU = ROOT / "target" / "fmu" / "BearingRotor.fmu"
sys.path.insert(0, str(ROOT / "examples" / "runup"))
import container  # noqa: E402  (examples/runup/container.py)

STOP_TIME = 1.0
STEP = 1e-4
#: The ramp of the parameter set: 20 -> 300 rad/s over 5 s from t = 0.
START_SPEED, END_SPEED, RAMP_TIME = 20.0, 300.0, 5.0
ACCELERATION = (END_SPEED - START_SPEED) / RAMP_TIME
BEARING_OUTPUTS = [
    "pedestal1.ax", "pedestal1.ay", "pedestal2.ax", "pedestal2.ay", "resonator1.ay", "resonator2.ay",
    "bearing1.Fx", "bearing1.Fy", "bearing2.Fx", "bearing2.Fy", "rotor.x", "rotor.y", "shaft.angle",
]
INPUTS = ["shaft.speed", "load.Fx", "load.Fy"]


def drive_speed(t):
    return START_SPEED + ACCELERATION * np.clip(t, 0.0, RAMP_TIME)


def drive_angle(t):
    return START_SPEED * t + 0.5 * ACCELERATION * t**2


@pytest.fixture(scope="module")
def ssd():
    assert SSP.is_file(), f"{SSP} is missing: run `cargo run --release -p fmu-pack` first"
    return read_ssd(str(SSP))


@pytest.fixture(scope="module")
def parameters(ssd):
    """The package's parameter set (simulate_ssp is given it: fmpy 0.3.32
    reads the SSD's ParameterBindings but does not apply them itself)."""
    (binding,) = ssd.system.parameterBindings
    (parameter_set,) = binding.parameterValues
    return parameter_set


@pytest.fixture(scope="module")
def ssp_run(parameters):
    started = time.perf_counter()
    result = simulate_ssp(str(SSP), stop_time=STOP_TIME, step_size=STEP, parameter_set=parameters)
    print(f"simulate_ssp of {STOP_TIME} s at h = {STEP}: {time.perf_counter() - started:.2f} s")
    return result


@pytest.fixture(scope="module")
def container_run(tmp_path_factory):
    workdir = tmp_path_factory.mktemp("container")
    (workdir / "container").mkdir()
    fmu = container.build_container(SSP, workdir / "RunUp.fmu", STEP, workdir)
    started = time.perf_counter()
    result = simulate_fmu(str(fmu), stop_time=STOP_TIME, step_size=STEP, output_interval=STEP,
                          output=None)
    print(f"container FMU of {STOP_TIME} s at h = {STEP}: {time.perf_counter() - started:.2f} s")
    return fmu, result


def standalone(parameters, inputs):
    """BearingRotor.fmu alone with the package's bearing parameters, one
    step of STEP per row of `inputs` (speed, Fx, Fy held over the step);
    returns the outputs after each step."""
    description = read_model_description(str(BEARING_FMU))
    variables = {v.name: v for v in description.modelVariables}
    unzip_dir = extract(str(BEARING_FMU))
    fmu = FMU2Slave(guid=description.guid, unzipDirectory=unzip_dir,
                    modelIdentifier=description.coSimulation.modelIdentifier, instanceName="alone")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    for p in parameters.parameters:
        component, name = p.name.split(".", 1)
        if component == "bearing":
            v = variables[name]
            if v.type == "Integer":
                fmu.setInteger([v.valueReference], [int(p.value)])
            else:
                fmu.setReal([v.valueReference], [float(p.value)])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    input_vrs = [variables[n].valueReference for n in INPUTS]
    output_vrs = [variables[n].valueReference for n in BEARING_OUTPUTS]
    rows = []
    t = 0.0
    for row in inputs:
        fmu.setReal(input_vrs, list(map(float, row)))
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        t += STEP
        rows.append(fmu.getReal(output_vrs))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


def columns(result, prefix, names):
    return np.column_stack([result[f"{prefix}{n}"] for n in names])


def test_the_ssp_simulates_headless_and_its_drive_runs_up(ssp_run):
    # Row k holds the values at t_k + h (see the module docstring).
    end_of_step = ssp_run["time"] + STEP
    # simulate_ssp steps while time < stop_time with time accumulated by
    # additions, so rounding may add one step.
    assert len(ssp_run) in (round(STOP_TIME / STEP), round(STOP_TIME / STEP) + 1)
    np.testing.assert_allclose(ssp_run["drivetrain.shaft.speed"], drive_speed(end_of_step), rtol=0, atol=1e-9)
    np.testing.assert_allclose(ssp_run["drivetrain.shaft.angle"], drive_angle(end_of_step), rtol=0, atol=1e-9)
    # The package's gear: 40 N + 8 N sin(19 angle) along the line of action.
    force = np.hypot(ssp_run["drivetrain.mesh.Fx"], ssp_run["drivetrain.mesh.Fy"])
    expected = 40.0 + 8.0 * np.sin(19.0 * drive_angle(end_of_step))
    np.testing.assert_allclose(force, expected, rtol=0, atol=1e-9)
    for name in BEARING_OUTPUTS:
        assert np.all(np.isfinite(ssp_run[f"bearing.{name}"])), name
    assert np.max(np.abs(ssp_run["bearing.resonator1.ay"])) > 0


def test_in_the_ssp_the_bearing_speed_input_follows_the_drive(ssp_run):
    # What the master gave the bearing for the next step is the drive's speed ...
    np.testing.assert_array_equal(ssp_run["bearing.shaft.speed"], ssp_run["drivetrain.shaft.speed"])
    np.testing.assert_array_equal(ssp_run["bearing.load.Fx"], ssp_run["drivetrain.mesh.Fx"])
    # ... and the bearing turned at it: its tachometer is the sum of the held
    # speeds (0 in the first step, then the drive's speed at each step's start)
    held = np.concatenate([[0.0], ssp_run["drivetrain.shaft.speed"][:-1]])
    np.testing.assert_allclose(ssp_run["bearing.shaft.angle"], np.cumsum(held) * STEP, rtol=1e-12, atol=1e-12)
    # which stays within the hold error of the drive's exact angle: the lost
    # first step plus half a step's speed increase per step.
    t = ssp_run["time"] + STEP
    bound = START_SPEED * STEP + 0.5 * ACCELERATION * STEP * t + 1e-9
    assert np.all(np.abs(ssp_run["bearing.shaft.angle"] - ssp_run["drivetrain.shaft.angle"]) <= bound)


def test_the_bearing_in_the_ssp_equals_the_standalone_fmu(ssp_run, parameters):
    # The bearing's input in step k is the connector value recorded in row
    # k - 1, zeros in the first step.
    recorded = columns(ssp_run, "bearing.", INPUTS)
    inputs = np.vstack([np.zeros((1, 3)), recorded[:-1]])
    alone = standalone(parameters, inputs)
    in_system = columns(ssp_run, "bearing.", BEARING_OUTPUTS)
    for i, name in enumerate(BEARING_OUTPUTS):
        np.testing.assert_array_equal(in_system[:, i], alone[:, i], err_msg=name)


def test_the_container_simulates_the_same_system(container_run, ssp_run, parameters):
    fmu, result = container_run
    assert len(result) == round(STOP_TIME / STEP) + 1
    t = result["time"]
    np.testing.assert_allclose(result["drivetrain.shaft.speed"], drive_speed(t), rtol=0, atol=1e-9)
    # The drive is a closed form of time: the same numbers as in the SSP run
    # (whose row k is the container's row k + 1).
    n = min(len(result) - 1, len(ssp_run))
    for name in ["shaft.speed", "shaft.angle", "mesh.Fx", "mesh.Fy"]:
        np.testing.assert_array_equal(result[f"drivetrain.{name}"][1:n + 1], ssp_run[f"drivetrain.{name}"][:n],
                                      err_msg=name)
    # The bearing's speed input follows the drive (passed on after each
    # step and after initialization) ...
    np.testing.assert_array_equal(result["bearing.shaft.speed"], result["drivetrain.shaft.speed"])
    # ... and equals the stand-alone FMU given the same inputs: in step k
    # the container's recorded input of row k.
    inputs = columns(result, "bearing.", INPUTS)[:-1]
    alone = standalone(parameters, inputs)
    in_container = columns(result, "bearing.", BEARING_OUTPUTS)[1:]
    for i, name in enumerate(BEARING_OUTPUTS):
        np.testing.assert_array_equal(in_container[:, i], alone[:, i], err_msg=name)
    # The container applied the package's parameters to its components.
    values = simulate_fmu(str(fmu), stop_time=STEP, step_size=STEP, output_interval=STEP,
                          output=["bearing.bearing1.outer.depth", "drivetrain.gear.teeth"])
    assert values["bearing.bearing1.outer.depth"][0] == 5e-4
    assert values["drivetrain.gear.teeth"][0] == 19
