"""The GIL is released while Rust runs: another Python thread keeps running."""

import threading
import time

import pytest

import bearing_rotor
from conftest import load_scenario


def largest_pause_of_this_thread_while(work):
    """Runs `work` on a thread; returns (its result, the longest stretch [s]
    in which this thread could not run meanwhile)."""
    done = threading.Event()
    box = {}

    def target():
        try:
            box["result"] = work()
        finally:
            done.set()

    worker = threading.Thread(target=target)
    largest = 0.0
    last = time.perf_counter()
    worker.start()  # the worker may take the GIL at once: measure from here
    while True:
        now = time.perf_counter()
        largest = max(largest, now - last)
        last = now
        if done.is_set():
            break
    worker.join()
    return box["result"], largest


@pytest.fixture(scope="module")
def one_second():
    scenario = load_scenario("weight_outer.json")
    scenario["stop_time"] = 1.0
    return scenario


def test_simulate_releases_the_gil(one_second):
    result, pause = largest_pause_of_this_thread_while(lambda: bearing_rotor.simulate(one_second))
    assert pause < 0.5 * result.stats["wall_time_s"], (pause, result.stats["wall_time_s"])


def test_simulate_many_releases_the_gil(one_second):
    results, pause = largest_pause_of_this_thread_while(
        lambda: bearing_rotor.simulate_many([one_second] * 2, threads=1)
    )
    assert pause < 0.5 * sum(r.stats["wall_time_s"] for r in results), pause
