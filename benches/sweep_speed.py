"""Sweep throughput: cases per second with 1 and 2 worker processes, and the
per-case overhead (scheduling, transfer, writing) against the simulation.

Run by hand on a quiet machine (no compiler running), after the wheel is
installed into the venv::

    .venv/bin/python benches/sweep_speed.py [--cases 120] [--out target/bench-sweep]

Two workloads of 1 s cases at 50 kHz output (resonator1.ay, resonator2.ay,
shaft.angle, as sweeps/diagnosis.json records): the weight-dominant
outer-race case at 20 rad/s (the cheapest simulation, so the worst case for
the overhead share) and a mix of speeds 10-1000 rad/s. For each worker count
a LocalCluster is started first and warmed up with a tiny sweep (its
start-up and the one-time imports, about 1 s per command, are not counted),
then ``bearing_rotor.sweep.run`` is timed from the driver. Figures:

* cases/s: cases over the sweep's wall time seen by the driver;
* speed-up: cases/s with 2 workers over cases/s with 1;
* simulation: the mean of the simulation's own wall time in the worker
  (``Result.stats["wall_time_s"]``, the manifest's ``wall_time_s``);
* per case (driver): the sweep's wall time x workers / cases;
* overhead: per case (driver) over simulation, minus 1 -- everything that is
  not the simulation: checking and submitting the case, Dask's scheduling
  and transfer, writing the Parquet file, the manifest;
* writing: the worker's task time minus the simulation (the Parquet file
  and Python around the run), as a share of the simulation.
"""

from __future__ import annotations

import argparse
import logging
import os
import shutil
import sys
import time


def workload(name: str, cases: int):
    base = {"parameters": {"unbalance.mass": 0}, "stop_time": 1.0, "output_interval": 2e-5}
    outputs = ["resonator1.ay", "resonator2.ay", "shaft.angle"]
    if name == "20 rad/s":
        return {"base": base, "random": {"draws": cases, "seed": 1, "parameters": {"noise.seed": {"integers": [1, 10**6]}}},
                "outputs": outputs}
    speeds = [10, 30, 100, 300, 1000]
    return {"base": base, "grid": {"shaft.speed": speeds},
            "random": {"draws": max(1, cases // len(speeds)), "seed": 1,
                       "parameters": {"load.Fy": {"uniform": [-40, 0]}, "noise.seed": {"integers": [1, 10**6]}}},
            "outputs": outputs}


def measure(spec, workers: int, folder: str):
    from distributed import LocalCluster

    import bearing_rotor.dataset
    from bearing_rotor import sweep

    shutil.rmtree(folder, ignore_errors=True)
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.ERROR) as cluster:
        # Warm-up: the one-time imports of the driver and the workers (about 1 s per command) are not counted.
        warm = {"base": {"stop_time": 0.01, "output_interval": 1e-3},
                "random": {"draws": 2 * workers, "seed": 1, "parameters": {"noise.seed": {"integers": [1, 9]}}}}
        sweep.run(warm, folder + "-warm-up", scheduler=cluster, progress=False)
        shutil.rmtree(folder + "-warm-up")
        start = time.perf_counter()
        summary = sweep.run(spec, folder, scheduler=cluster, progress=False)
        wall = time.perf_counter() - start
    m = bearing_rotor.dataset.open(folder).manifest
    assert summary.done == len(m), summary
    sizes = [os.path.getsize(os.path.join(folder, "cases", f)) for f in os.listdir(os.path.join(folder, "cases"))]
    sim = float(m["wall_time_s"].mean())
    task = float(m["task_time_s"].mean())
    per_case = wall * workers / len(m)
    return {"workers": workers, "cases": len(m), "wall_s": wall, "cases_per_s": len(m) / wall, "sim_s": sim,
            "task_s": task, "per_case_s": per_case, "overhead": per_case / sim - 1, "writing": task / sim - 1,
            "bytes_per_case": sum(sizes) / len(sizes)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=120, help="cases per run (default 120)")
    parser.add_argument("--out", default="target/bench-sweep", help="scratch folder for the datasets")
    args = parser.parse_args(argv)
    load = os.getloadavg()[0]
    print(f"load average {load:.2f} on {os.cpu_count()} cores" + ("  (not quiet: figures will be low)" if load > 0.7 else ""),
          file=sys.stderr)
    rows = []
    for name in ("20 rad/s", "10-1000 rad/s"):
        spec = workload(name, args.cases)
        for workers in (1, 2):
            r = measure(spec, workers, os.path.join(args.out, f"{name.split()[0]}-{workers}"))
            r["workload"] = name
            rows.append(r)
            print(f"{name:>14}, {workers} worker(s): {r['cases']} cases in {r['wall_s']:.2f} s = {r['cases_per_s']:.2f} cases/s; "
                  f"simulation {r['sim_s'] * 1e3:.1f} ms, per case {r['per_case_s'] * 1e3:.1f} ms, "
                  f"overhead {r['overhead']:.1%} (writing {r['writing']:.1%}), {r['bytes_per_case'] / 1e6:.2f} MB per case",
                  file=sys.stderr)
    shutil.rmtree(args.out, ignore_errors=True)
    print("| workload (1 s at 50 kHz, 3 outputs) | workers | cases/s | speed-up | simulation per case | "
          "wall per case x workers | overhead | of which writing | file per case |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        one = next(x for x in rows if x["workload"] == r["workload"] and x["workers"] == 1)
        print(f"| {r['workload']} | {r['workers']} | {r['cases_per_s']:.2f} | {r['cases_per_s'] / one['cases_per_s']:.2f}x | "
              f"{r['sim_s'] * 1e3:.1f} ms | {r['per_case_s'] * 1e3:.1f} ms | {r['overhead']:.1%} | {r['writing']:.1%} | "
              f"{r['bytes_per_case'] / 1e6:.2f} MB |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
