"""simulate_many: the results of simulate, in input order, on 1 or 2 threads;
every scenario checked first; a failed run raised after the batch."""

import numpy as np
import pytest

import bearing_rotor
from conftest import bits, load_scenario


def batch():
    scenarios = []
    for name, speed in [("weight_outer.json", 20.0), ("weight_inner.json", 25.0), ("healthy.json", 30.0), ("unbalance_outer.json", 20.0)]:
        scenario = load_scenario(name)
        scenario["stop_time"] = 0.05
        scenario["parameters"]["shaft.speed"] = speed
        scenarios.append(scenario)
    return scenarios


@pytest.fixture(scope="module")
def singles():
    return [bearing_rotor.simulate(s) for s in batch()]


@pytest.mark.parametrize("threads", [1, 2])
def test_same_results_as_simulate_in_input_order(singles, threads):
    results = bearing_rotor.simulate_many(batch(), threads=threads)
    assert len(results) == len(singles)
    for i, (many, single) in enumerate(zip(results, singles)):
        assert many.scenario == single.scenario, i
        assert np.array_equal(bits(many.time), bits(single.time)), i
        for name in single.outputs:
            assert np.array_equal(bits(many[name]), bits(single[name])), (i, name)
        assert {k: v for k, v in many.stats.items() if k != "wall_time_s"} == {
            k: v for k, v in single.stats.items() if k != "wall_time_s"
        }


def test_outputs_default_threads_and_empty_batch():
    results = bearing_rotor.simulate_many(batch()[:2], outputs=["resonator1.ay"])
    assert [r.outputs for r in results] == [("resonator1.ay",)] * 2
    assert bearing_rotor.simulate_many([]) == []
    with pytest.raises(ValueError, match="threads"):
        bearing_rotor.simulate_many(batch(), threads=0)
    with pytest.raises(TypeError, match="list of scenarios"):
        bearing_rotor.simulate_many(batch()[0])


def test_every_scenario_is_checked_before_any_runs():
    scenarios = batch()
    scenarios[3]["parameters"]["rotor.mass"] = -1
    with pytest.raises(ValueError, match=r"^scenarios\[3\]: parameters\.rotor\.mass: "):
        bearing_rotor.simulate_many(scenarios)
    scenarios = batch()
    scenarios[1]["parameters"]["rotor.mas"] = 3
    with pytest.raises(KeyError, match=r"scenarios\[1\]: parameters\.rotor\.mas"):
        bearing_rotor.simulate_many(scenarios)
    scenarios = batch()
    scenarios[2]["parameters"]["rotor.mass"] = object()
    with pytest.raises(TypeError, match=r"scenarios\[2\]: parameters\.rotor\.mass"):
        bearing_rotor.simulate_many(scenarios)
    with pytest.raises(FileNotFoundError, match=r"scenarios\[1\]: cannot read"):
        bearing_rotor.simulate_many([batch()[0], "/nonexistent/scenario.json"])


def test_a_numerical_failure_is_raised_after_the_batch_naming_the_index(failing_scenario):
    scenarios = batch()[:3]
    scenarios.insert(1, failing_scenario)
    with pytest.raises(bearing_rotor.SimulationError) as info:
        bearing_rotor.simulate_many(scenarios, outputs=["rotor.y"], threads=2)
    error = info.value
    assert error.index == 1
    assert 0.004 <= error.time <= 0.005
    assert str(error).startswith(f"scenarios[1]: integration failed at t = {error.time} s: ")
    assert error.reason in str(error)
