"""The FMU with a ball defect against an independent solution: Eqs. 1-4 of
the paper with the ball defect of docs/design/MODEL.md#ball-defect, written
here from the equations (absolute resonator coordinates, angles from the
constant speed, every ball summed), integrated by scipy's DOP853 at a
tight tolerance between the defect's window edges. The FMU runs at its
default solver settings. Every output agrees within 0.5 % relative rms,
raw over the whole run and band-passed to 8-20 kHz after 15 ms: the band
of the resonator (14.2 kHz) that the envelope diagnosis reads, after the
start-up impact has rung down, so that it holds the ball defect's impact.
The shaft angle, a ramp with nothing in any band, is compared raw only."""

import json
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.integrate import solve_ivp
from scipy.signal import butter, sosfiltfilt

from conftest import ROOT

STOP_TIME = 0.04
INTERVAL = 2e-5
#: The load along +x puts ball 0 (at angle 0 at t = 0) in the load zone
#: for the whole run; the defect faces the outer race at 0.02 s.
CASE = {
    "unbalance.mass": 0.0,
    "gravity.x": 9.81,
    "gravity.y": 0.0,
    "bearing1.outer.depth": 0.0,
    "bearing1.ball.depth": 1e-4,
    "bearing1.ball.width": 0.05,
    # psi_0 = 2 pi - 0.02 s x k_psi omega_c: the outer face at 0.02 s.
    "bearing1.ball.angle": 5.06803,
}
OUTPUTS = ["pedestal1.ax", "pedestal1.ay", "pedestal2.ax", "pedestal2.ay", "resonator1.ay", "resonator2.ay",
           "bearing1.Fx", "bearing1.Fy", "bearing2.Fx", "bearing2.Fy", "rotor.x", "rotor.y", "shaft.angle"]
BAND = [name for name in OUTPUTS if name != "shaft.angle"]
BAND_HZ = (8000, 20000)
#: The band comparison starts after the start-up impact (the rotor falls
#: through the clearance at about 1.4 ms) has decayed.
BAND_FROM = 0.015
TOLERANCE = 5e-3


def parameters():
    table = json.loads((ROOT / "modelDescription" / "variables.json").read_text())
    p = {v["name"]: v["start"] for v in table["variables"] if "start" in v}
    p.update(CASE)
    return p


class Reference:
    """Eq. 4 with the contact forces of Eqs. 1-3 and the ball dip."""

    def __init__(self, p):
        self.p = p
        self.n = int(p["bearing.ballCount"])
        self.speed = p["shaft.speed"]
        ratio = p["bearing.ballDiameter"] / p["bearing.pitchDiameter"]
        self.cage_speed = 0.5 * (1 - ratio) * self.speed
        # Rolling on the outer race: the spin turns (1 + d/D) D/d times the cage.
        self.spin_per_cage = (1 + ratio) / ratio
        self.offsets = 2 * math.pi * np.arange(self.n) / self.n
        self.psi0 = p["bearing1.ball.angle"]

    def spin(self, t):
        return self.psi0 + self.spin_per_cage * self.cage_speed * t

    def ball_dip(self, t):
        h, width = self.p["bearing1.ball.depth"], self.p["bearing1.ball.width"]
        u = self.spin(t) % math.pi
        return h * math.sin(math.pi * u / width) if u < width else 0.0

    def window_edges(self, t_end):
        """Times at which the spin phase passes k pi or k pi + width."""
        width = self.p["bearing1.ball.width"]
        rate = self.spin_per_cage * self.cage_speed
        edges = []
        for offset in (0.0, width):
            k = math.floor((self.psi0 - offset) / math.pi) + 1
            while True:
                t = (k * math.pi + offset - self.psi0) / rate
                if t >= t_end:
                    break
                if t > 0:
                    edges.append(t)
                k += 1
        return sorted(edges)

    def bearing_force(self, t, rel, bearing):
        p = self.p
        theta = self.cage_speed * t + self.offsets
        c, s = np.cos(theta), np.sin(theta)
        delta = rel[0] * c + rel[1] * s - p["bearing.clearance"]
        if bearing == 0:
            delta[0] -= self.ball_dip(t)
        q = p["bearing.contactStiffness"] * np.where(delta > 0, delta, 0.0) ** 1.5
        return np.array([np.sum(q * c), np.sum(q * s)])

    def accelerations(self, t, y):
        """y = (x_s, y_s, x_p1, y_p1, y_r1, x_p2, y_p2, y_r2, then their rates)."""
        p = self.p
        x, v = y[:8], y[8:]
        forces = []
        a = np.zeros(8)
        for i, (px, py, ry) in enumerate(((2, 3, 4), (5, 6, 7))):
            k = str(i + 1)
            f = self.bearing_force(t, (x[0] - x[px], x[1] - x[py]), i)
            forces.append(f)
            spring = p[f"resonator{k}.stiffness"] * (x[ry] - x[py]) + p[f"resonator{k}.damping"] * (v[ry] - v[py])
            mp = p[f"pedestal{k}.mass"]
            a[px] = (f[0] - p[f"pedestal{k}.damping"] * v[px] - p[f"pedestal{k}.stiffness"] * x[px]) / mp
            a[py] = (f[1] - p[f"pedestal{k}.damping"] * v[py] - p[f"pedestal{k}.stiffness"] * x[py] + spring) / mp
            a[ry] = -spring / p[f"resonator{k}.mass"]
        ms = p["rotor.mass"]
        for axis, g in ((0, "gravity.x"), (1, "gravity.y")):
            a[axis] = (ms * p[g] - p["rotor.damping"] * v[axis] - p["rotor.stiffness"] * x[axis]
                       - forces[0][axis] - forces[1][axis]) / ms
        return a, forces

    def rhs(self, t, y):
        a, _ = self.accelerations(t, y)
        return np.concatenate([y[8:], a])

    def outputs(self, t, y):
        a, forces = self.accelerations(t, y)
        return {
            "pedestal1.ax": a[2], "pedestal1.ay": a[3], "pedestal2.ax": a[5], "pedestal2.ay": a[6],
            "resonator1.ay": a[4], "resonator2.ay": a[7],
            "bearing1.Fx": forces[0][0], "bearing1.Fy": forces[0][1],
            "bearing2.Fx": forces[1][0], "bearing2.Fy": forces[1][1],
            "rotor.x": y[0], "rotor.y": y[1], "shaft.angle": self.speed * t,
        }


def reference_run(p):
    model = Reference(p)
    times = np.arange(round(STOP_TIME / INTERVAL) + 1) * INTERVAL
    # Integrate piecewise between the window edges (where the dip's slope
    # jumps) and read the samples from the dense output.
    cuts = [0.0, *model.window_edges(STOP_TIME), STOP_TIME]
    # Displacements are micrometres and the resonator deflection, here the
    # difference of two absolute coordinates, a nanometre: their absolute
    # tolerance sits far below both, so that the reference's error stays
    # well under the FMU's in every output, bearing 2's band too.
    atol = np.concatenate([np.full(8, 1e-19), np.full(8, 1e-15)])
    y = np.zeros(16)
    rows = {}
    for a, b in zip(cuts[:-1], cuts[1:]):
        sol = solve_ivp(model.rhs, (a, b), y, method="DOP853", rtol=1e-13, atol=atol, dense_output=True)
        assert sol.success, sol.message
        for k in np.nonzero((times >= a) & (times <= b))[0]:
            rows.setdefault(k, model.outputs(times[k], sol.sol(times[k])))
        y = sol.y[:, -1]
    return times, {name: np.array([rows[k][name] for k in range(len(times))]) for name in OUTPUTS}, model


def relative_rms(a, b):
    return float(np.sqrt(np.mean((a - b) ** 2) / np.mean(b ** 2)))


@pytest.fixture(scope="module")
def runs(fmu_path):
    p = parameters()
    times, reference, model = reference_run(p)
    result = simulate_fmu(fmu_path, start_values=CASE, stop_time=STOP_TIME, output_interval=INTERVAL,
                          output=OUTPUTS)
    assert np.allclose(result["time"], times, rtol=0, atol=1e-12)
    healthy = simulate_fmu(fmu_path, start_values={**CASE, "bearing1.ball.depth": 0.0}, stop_time=STOP_TIME,
                           output_interval=INTERVAL, output=["resonator1.ay"])
    return times, reference, result, model, healthy


def test_the_reference_passes_a_loaded_window(runs):
    """The case meets the defect with ball 0 loaded: the reference's ball
    loses its load over the window."""
    times, reference, _, model, _ = runs
    edges = model.window_edges(STOP_TIME)
    assert 0.015 < edges[0] < 0.025, edges
    middle = 0.5 * (edges[0] + edges[1])
    assert model.ball_dip(middle) > 9e-5


@pytest.mark.parametrize("name", OUTPUTS)
def test_every_output_agrees_raw(runs, name):
    _, reference, result, _, _ = runs
    error = relative_rms(result[name], reference[name])
    assert error < TOLERANCE, f"{name}: {error:.2e}"


def band(times, signal):
    sos = butter(4, BAND_HZ, btype="bandpass", fs=1 / INTERVAL, output="sos")
    return sosfiltfilt(sos, signal)[times >= BAND_FROM]


def test_the_defect_carries_the_band(runs):
    """The comparison is one of the defect's impact: the resonator's band
    holds far more than in the same run without the defect."""
    times, reference, result, _, healthy = runs
    with_defect = np.sqrt(np.mean(band(times, reference["resonator1.ay"]) ** 2))
    without = np.sqrt(np.mean(band(times, healthy["resonator1.ay"]) ** 2))
    assert with_defect > 1000 * without, (with_defect, without)
    assert np.sqrt(np.mean(band(times, result["resonator1.ay"]) ** 2)) > 1000 * without


@pytest.mark.parametrize("name", BAND)
def test_every_output_agrees_in_band(runs, name):
    times, reference, result, _, _ = runs
    error = relative_rms(band(times, result[name]), band(times, reference[name]))
    assert error < TOLERANCE, f"{name}: {error:.2e} in {BAND_HZ[0]}-{BAND_HZ[1]} Hz"
