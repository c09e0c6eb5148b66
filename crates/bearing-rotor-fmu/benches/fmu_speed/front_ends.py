"""The Python side of the front-end benchmark (`cargo bench -p bearing-rotor-fmu --bench fmu_speed`):
times `bearing_rotor.simulate`, `bearing_rotor.simulate_many` on one and two
threads, and fmpy's `simulate_fmu` on one scenario file, and prints the
figures as one JSON object on stdout.

Usage: python front_ends.py SCENARIO.json FMU STOP_TIME OUTPUT_INTERVAL REPEATS
"""

import json
import sys
import time


def best_of(repeats, run):
    """The shortest wall time of `repeats` calls of `run`, in seconds."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    scenario_path, fmu_path, stop_time, interval, repeats = sys.argv[1:6]
    stop_time, interval, repeats = float(stop_time), float(interval), int(repeats)
    import bearing_rotor
    from fmpy import simulate_fmu

    with open(scenario_path) as f:
        scenario = json.load(f)
    figures = {}
    figures["python_simulate_s"] = best_of(repeats, lambda: bearing_rotor.simulate(scenario))
    # A batch of 1 s cases, on one thread and on two: the GIL is released
    # for the whole batch, so two threads run two simulations at once.
    batch = [dict(scenario, stop_time=1.0) for _ in range(8)]
    figures["batch_cases"] = len(batch)
    figures["batch_case_s"] = 1.0
    for threads in (1, 2):
        figures[f"simulate_many_{threads}_threads_s"] = best_of(
            max(1, repeats // 2), lambda: bearing_rotor.simulate_many(batch, threads=threads)
        )
    start_values = dict(scenario.get("parameters", {}))
    figures["fmpy_simulate_fmu_s"] = best_of(
        1,
        lambda: simulate_fmu(
            fmu_path,
            stop_time=stop_time,
            output_interval=interval,
            start_values=start_values,
        ),
    )
    json.dump(figures, sys.stdout)


if __name__ == "__main__":
    main()
