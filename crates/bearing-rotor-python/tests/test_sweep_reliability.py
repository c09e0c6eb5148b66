"""The same sweep gives the same dataset whichever workers run it, and a
worker process killed mid-sweep loses nothing: real LocalClusters of worker
processes, each test its own."""

import logging
import os
import signal
import threading
import time

import numpy as np

import bearing_rotor
import bearing_rotor.dataset
from bearing_rotor import sweep
from conftest import bits

SPEC = {
    "base": {"parameters": {"unbalance.mass": 0}, "stop_time": 0.05, "output_interval": 5e-5},
    "grid": {"shaft.speed": [20, 100, 500], "bearing1.outer.depth": [0, 1e-4, 1e-3]},
    "random": {"draws": 2, "seed": 7,
               "parameters": {"load.Fy": {"uniform": [-50, 0]}, "bearing.slip": {"uniform": [0, 0.02]},
                              "noise.seed": {"integers": [1, 1000000]},
                              "noise.acceleration": {"choice": [0, 0.01]}}},
    "outputs": ["resonator1.ay", "resonator2.ay", "shaft.angle"],
}


def test_the_same_dataset_with_one_and_with_two_workers(tmp_path):
    one = sweep.run(SPEC, tmp_path / "one", workers=1, progress=False)
    two = sweep.run(SPEC, tmp_path / "two", workers=2, progress=False)
    assert one.workers == 1 and two.workers == 2
    assert one.done == two.done == 18
    a = bearing_rotor.dataset.open(tmp_path / "one").manifest
    b = bearing_rotor.dataset.open(tmp_path / "two").manifest
    timing = ["wall_time_s", "task_time_s"]
    import pandas as pd

    pd.testing.assert_frame_equal(a.drop(columns=timing), b.drop(columns=timing))
    names = sorted(os.listdir(tmp_path / "one" / "cases"))
    assert names == sorted(os.listdir(tmp_path / "two" / "cases")) and len(names) == 18
    for name in names:
        assert (tmp_path / "one" / "cases" / name).read_bytes() == (tmp_path / "two" / "cases" / name).read_bytes(), name


def test_a_killed_worker_loses_no_case(tmp_path):
    """SIGKILL one of two worker processes while cases run: Dask reschedules
    its work, the nanny starts a new process, the sweep completes, every case
    file under its final name is complete."""
    from distributed import Client, LocalCluster

    spec = {**SPEC, "base": {"parameters": {"unbalance.mass": 0, "shaft.speed": 1000.0}, "stop_time": 0.2,
                             "output_interval": 5e-5},
            "grid": {"bearing1.outer.depth": [0, 1e-3], "bearing1.inner.depth": [0, 1e-3]},
            "random": {"draws": 6, "seed": 3, "parameters": {"load.Fy": {"uniform": [-50, 0]}}}}
    folder = tmp_path / "ds"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.CRITICAL) as cluster, Client(cluster) as client:
        pids = client.run(os.getpid)
        assert len(pids) == 2
        outcome = {}

        def sweeping():
            try:
                outcome["summary"] = sweep.run(spec, folder, scheduler=cluster.scheduler_address, progress=False)
            except BaseException as e:  # noqa: BLE001 -- reported by the test
                outcome["error"] = e

        thread = threading.Thread(target=sweeping)
        thread.start()
        deadline = time.monotonic() + 60
        while not (folder / "cases").is_dir() or not any(p.suffix == ".parquet" for p in (folder / "cases").iterdir()):
            assert time.monotonic() < deadline, "no case finished within 60 s"
            time.sleep(0.01)
        victim = sorted(pids.values())[0]
        busy = {w: len(keys) for w, keys in client.processing().items()}
        os.kill(victim, signal.SIGKILL)
        thread.join(timeout=180)
        assert not thread.is_alive(), "the sweep did not finish"
        assert "error" not in outcome, outcome.get("error")
        new_pids = set(client.run(os.getpid).values())
        # The scheduler took the killed worker's tasks back (processing -> released) and ran them elsewhere.
        rescheduled = [t for t in cluster.scheduler.transition_log if t[1] == "processing" and t[2] == "released"]
    summary = outcome["summary"]
    assert victim not in new_pids and any(busy.values())
    assert rescheduled, "no task was running on the killed worker"
    assert (summary.done, summary.failed, summary.pending) == (24, 0, 0), summary
    ds = bearing_rotor.dataset.open(folder)
    assert set(ds.manifest["status"]) == {"done"}
    finals = sorted(p.name for p in (folder / "cases").iterdir() if p.suffix == ".parquet")
    assert finals == [f"{c}.parquet" for c in ds.manifest["case_id"]]
    checked = sweep.load(spec)
    for i, case_id in enumerate(ds.manifest["case_id"]):
        frame = ds.load(case_id)
        assert len(frame) == 4001 and np.isfinite(frame.to_numpy()).all()
        if i % 8 == 0:  # a few against a fresh run, bit for bit
            reference = bearing_rotor.simulate(checked.scenario(i), outputs=SPEC["outputs"])
            assert np.array_equal(bits(frame["resonator1.ay"]), bits(reference["resonator1.ay"])), case_id
