"""Docstrings that say the units; a Rust panic is a Python exception, not an
aborted interpreter."""

import pydoc
import subprocess
import sys

import pytest

import bearing_rotor


@pytest.mark.parametrize(
    "function, units",
    [
        (bearing_rotor.simulate, ["[s]", "rad/s", "[N]", " m,"]),
        (bearing_rotor.simulate_many, ["in s", "rad/s", "in N", "in m"]),
        (bearing_rotor.frequencies, ["[Hz]", "[m]", "[rad/s]"]),
        (bearing_rotor.diagnose, ["[Hz]", "[s]", "[rad]", "rad/s"]),
    ],
)
def test_help_names_the_units(function, units):
    text = pydoc.render_doc(function, renderer=pydoc.plaintext)
    for unit in units:
        assert unit in text, (function.__name__, unit)
    assert "Arguments:" in text and "Returns:" in text


def test_the_module_and_result_are_documented():
    assert "simulate_many" in bearing_rotor.__doc__
    assert "wall_time_s" in bearing_rotor.Result.__doc__
    assert "SimulationError" in pydoc.render_doc(bearing_rotor, renderer=pydoc.plaintext)


PROBE = """
import bearing_rotor, bearing_rotor._native as native
for in_worker in (False, True):
    try:
        native._panic_for_test(in_worker=in_worker)
    except BaseException as e:
        print("caught", type(e).__name__, isinstance(e, Exception), e)
print("interpreter alive")
"""


def test_a_rust_panic_is_a_panicexception_and_the_interpreter_survives():
    run = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert lines[0].startswith("caught PanicException False ") and "deliberate panic" in lines[0]
    assert lines[1].startswith("caught PanicException False ") and "in a worker" in lines[1]
    assert lines[2] == "interpreter alive"
