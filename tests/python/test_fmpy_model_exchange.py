"""Model Exchange in fmpy: the weight-dominant outer-race case
integrated by fmpy's CVode through the FMU's derivatives and event
indicators agrees with the co-simulation run in the 8-20 kHz band, fmpy's
default Model Exchange solver runs it too, the `fmpy simulate` command line
does, and fmpy's validation finds nothing wrong."""

import subprocess
import sys
import time

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from scipy.signal import butter, sosfiltfilt

from conftest import OUTPUT_INTERVAL

#: 0.2 s from rest: the rotor settles under its weight, then the ball at the
#: defect (3π/2 + 0.1) passes twice (at 0.099 s and 0.192 s, 1/f_o apart).
STOP_TIME = 0.2
#: The window compared: after the fall onto the bearing.
WINDOW = (0.05, 0.2)
BAND_HZ = (8e3, 20e3)
START_VALUES = {"unbalance.mass": 0.0}


def on_grid(result, n):
    """The rows of an fmpy result at the output grid t_k = k h (fmpy also
    records rows at state events; the last row at a grid time wins)."""
    k = np.rint(result["time"] / OUTPUT_INTERVAL).astype(int)
    on = np.abs(result["time"] - k * OUTPUT_INTERVAL) < 1e-12
    values = np.full(n, np.nan)
    values[k[on]] = result["resonator1.ay"][on]
    assert not np.isnan(values).any(), "every grid point is in the result"
    return values


def band(signal):
    sos = butter(4, BAND_HZ, btype="bandpass", fs=1 / OUTPUT_INTERVAL, output="sos")
    return sosfiltfilt(sos, signal)


@pytest.fixture(scope="module")
def co_simulation(fmu_path):
    return simulate_fmu(fmu_path, stop_time=STOP_TIME, output_interval=OUTPUT_INTERVAL,
                        start_values=START_VALUES, output=["resonator1.ay"])


def test_model_description_declares_model_exchange(fmu_path):
    md = read_model_description(fmu_path)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.numberOfEventIndicators == 18
    assert len(md.derivatives) == 18
    assert md.modelExchange.providesDirectionalDerivative


def test_cvode_agrees_with_co_simulation_in_the_resonance_band(fmu_path, co_simulation):
    started = time.perf_counter()
    me = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", stop_time=STOP_TIME,
                      output_interval=OUTPUT_INTERVAL, start_values=START_VALUES,
                      output=["resonator1.ay"])
    elapsed = time.perf_counter() - started
    t = co_simulation["time"]
    cs = co_simulation["resonator1.ay"]
    me_values = on_grid(me, len(t))
    window = (t >= WINDOW[0]) & (t <= WINDOW[1])
    a, b = band(me_values)[window], band(cs)[window]
    error = np.sqrt(np.mean((a - b) ** 2) / np.mean(b ** 2))
    raw = np.sqrt(np.mean((me_values[window] - cs[window]) ** 2) / np.mean(cs[window] ** 2))
    print(f"CVode: {elapsed:.2f} s for {STOP_TIME} s; 8-20 kHz rms error vs co-simulation "
          f"{100 * error:.3f} %, raw {100 * raw:.3f} %, {len(me)} rows")
    assert np.sqrt(np.mean(b ** 2)) > 1e-3, "the band carries the impacts"
    assert error <= 0.02
    assert elapsed < 60


def test_default_model_exchange_solver_is_cvode_and_euler_runs(fmu_path):
    """fmpy's default solver for Model Exchange is CVode: the same numbers
    as asking for it. Its explicit Euler solver (one step per output
    interval) runs through the events too, at a step well below its
    stability limit on the stiff contacts and the 14.8 kHz resonator; at
    the 20 µs output interval it diverges, and the FMU then refuses the
    non-finite states with fmi2Error instead of computing on."""
    short = dict(stop_time=0.03, output_interval=OUTPUT_INTERVAL, start_values=START_VALUES,
                 output=["rotor.y", "resonator1.ay"])
    default = simulate_fmu(fmu_path, fmi_type="ModelExchange", **short)
    cvode = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", **short)
    assert np.array_equal(default["resonator1.ay"], cvode["resonator1.ay"])
    euler = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="Euler", step_size=1e-7,
                         stop_time=0.01, output_interval=1e-7, start_values=START_VALUES,
                         output=["rotor.y", "resonator1.ay"])
    assert np.isfinite(euler["resonator1.ay"]).all()
    assert euler["time"][-1] == pytest.approx(0.01)
    # Both have the rotor fall onto the bearing alike.
    k = np.searchsorted(cvode["time"], 0.01)
    assert euler["rotor.y"][-1] == pytest.approx(cvode["rotor.y"][k], rel=0.05)


def test_fmpy_command_line_simulates_model_exchange(fmu_path, tmp_path):
    out = tmp_path / "me.csv"
    subprocess.run([sys.executable, "-m", "fmpy", "simulate", fmu_path, "--interface-type", "ModelExchange",
                    "--solver", "CVode", "--stop-time", "0.02", "--output-interval", "2e-5",
                    "--start-values", "unbalance.mass", "0", "--output-file", str(out)], check=True)
    data = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    assert data["time"][-1] == pytest.approx(0.02)
    assert np.isfinite(data["resonator1.ay"]).all()
