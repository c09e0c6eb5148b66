"""Ctrl-C stops a long run: the runs look for a pending signal a few times
a second and raise the KeyboardInterrupt, for one simulation and for a
batch on worker threads."""

import signal
import subprocess
import sys
import time

import pytest

LONG = '{"parameters": {"unbalance.mass": 0}, "stop_time": 1000, "output_interval": 1e-3}'


@pytest.mark.parametrize(
    "call",
    [
        f"bearing_rotor.simulate(json.loads({LONG!r}))",
        f"bearing_rotor.simulate_many([json.loads({LONG!r})] * 2, threads=2)",
    ],
)
def test_ctrl_c_interrupts_a_run(call):
    code = f"import json, bearing_rotor\nprint('started', flush=True)\n{call}\n"
    child = subprocess.Popen(
        [sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    assert child.stdout.readline().strip() == "started"
    time.sleep(1.0)  # well inside the run (1000 s at ~150x real time)
    child.send_signal(signal.SIGINT)
    sent = time.monotonic()
    _, stderr = child.communicate(timeout=30)
    assert time.monotonic() - sent < 5.0, "the run did not stop promptly"
    assert child.returncode != 0
    assert "KeyboardInterrupt" in stderr, stderr
