"""Writes small_v5.mat: a one-second synthetic bearing record in the layout
of the public drive-end records (MATLAB level 5; variables X001_DE_time,
X001_FE_time and X001RPM), for the tests of the .mat reader and of
`bearing-rotor diagnose` on .mat files. Run once with scipy installed:

    python make_small_v5_mat.py

The signal: outer-race impacts of a 9-ball bearing (ball 7.94 mm, pitch
39.04 mm) at 1797 rpm, each ringing a 3 kHz resonance, over white noise,
sampled at 12 kHz; stored as float32 (the reader widens it).
"""

import numpy as np
import scipy.io

RATE_HZ = 12_000.0
RPM = 1797.0
BALLS, BALL_M, PITCH_M = 9, 0.007940, 0.039040

rng = np.random.default_rng(7)
t = np.arange(int(RATE_HZ)) / RATE_HZ
shaft_hz = RPM / 60.0
bpfo_hz = BALLS / 2.0 * shaft_hz * (1.0 - BALL_M / PITCH_M)
signal = 0.05 * rng.standard_normal(t.size)
for impact in np.arange(0.0, t[-1], 1.0 / bpfo_hz):
    after = t >= impact
    dt = t[after] - impact
    signal[after] += np.exp(-dt * 600.0) * np.sin(2.0 * np.pi * 3000.0 * dt)
fan_end = 0.05 * rng.standard_normal(t.size)

scipy.io.savemat(
    "small_v5.mat",
    {
        "X001_DE_time": signal.astype(np.float32).reshape(-1, 1),
        "X001_FE_time": fan_end.astype(np.float32).reshape(-1, 1),
        "X001RPM": np.array([[RPM]]),
    },
    format="5",
)
