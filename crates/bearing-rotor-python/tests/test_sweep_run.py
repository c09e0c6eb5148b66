"""Sweeps on a real Dask LocalCluster of worker processes (shared by the
tests of this file): failed cases recorded while the others complete,
resuming, refusing another sweep's dataset, a full disk and unwritable
folders, and reading the dataset back (bearing_rotor.dataset, pyarrow,
dask.dataframe)."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import bearing_rotor
import bearing_rotor.dataset
from bearing_rotor import sweep
from conftest import bits

BASE = {"parameters": {"unbalance.mass": 0}, "stop_time": 0.05, "output_interval": 5e-5}
OUTPUTS = ["resonator1.ay", "resonator2.ay", "shaft.angle"]
SMALL = {
    "base": BASE,
    "grid": {"shaft.speed": [20, 100], "bearing1.outer.depth": [0, 1e-3]},
    "random": {"draws": 2, "seed": 7, "parameters": {"load.Fy": {"uniform": [-50, 0]},
                                                      "noise.seed": {"integers": [1, 1000000]},
                                                      "noise.acceleration": {"choice": [0, 0.01]}}},
    "outputs": OUTPUTS,
}
#: Two good cases, two that fail numerically (-1e300 N from t = 0: the state
#: overflows in the first step), four with a ball as large as the pitch circle.
FAILING = {
    "base": BASE,
    "grid": {"bearing.ballDiameter": [0.0072, 0.05], "load.Fy": [0, -1e300], "shaft.speed": [20, 40]},
    "outputs": OUTPUTS,
}


@pytest.fixture(scope="module")
def small(cluster, tmp_path_factory):
    """SMALL, run once: (dataset folder, summary)."""
    folder = tmp_path_factory.mktemp("small") / "ds"
    return folder, sweep.run(SMALL, folder, scheduler=cluster.scheduler_address, progress=False)


def case_file(folder, case_id):
    return folder / "cases" / f"{case_id}.parquet"


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "bearing_rotor.sweep", *map(str, args)],
                          capture_output=True, text=True, timeout=300)


def test_a_sweep_writes_the_dataset(small):
    folder, summary = small
    assert (summary.cases, summary.done, summary.failed, summary.pending, summary.ran) == (8, 8, 0, 0, 8)
    assert summary.workers == 2
    info = json.loads((folder / "dataset.json").read_text())
    assert info["sweep"] == SMALL and info["sweep_sha256"] == sweep.load(SMALL).sha256
    assert info["model_guid"] == bearing_rotor.GUID and info["bearing_rotor_version"] == bearing_rotor.__version__
    assert info["created"].endswith("+00:00")
    assert sorted(os.listdir(folder / "cases")) == [f"c00000{i}.parquet" for i in range(8)]


def test_the_dataset_reads_back(small):
    import pyarrow.parquet as pq

    folder, _ = small
    ds = bearing_rotor.dataset.open(folder)
    spec = sweep.load(SMALL)
    assert ds.spec == SMALL and ds.guid == bearing_rotor.GUID and ds.sha256 == spec.sha256 and len(ds) == 8
    m = ds.manifest
    assert list(m.columns) == ["case_id", *bearing_rotor.INPUTS, *bearing_rotor.PARAMETERS, "defect", "bearing",
                               "depth", "load", "unbalance_ratio", "status", "error", "warning", "wall_time_s",
                               "task_time_s", "steps"]
    assert list(m["case_id"]) == [f"c00000{i}" for i in range(8)] and set(m["status"]) == {"done"}
    assert (m["steps"] > 0).all() and (m["wall_time_s"] > 0).all() and (m["task_time_s"] >= m["wall_time_s"]).all()
    assert list(m["defect"]) == ["none"] * 4 + ["outer"] * 4 and set(m["bearing"]) == {"none", "1"}
    assert m.loc[7, "depth"] == 1e-3 and m.loc[0, "rotor.mass"] == 3.0 and m.loc[0, "bearing.ballCount"] == 8
    for i in range(8):
        values = spec.values(i)
        assert all(m.loc[i, name] == value for name, value in values.items())
        assert m.loc[i, "load"] == ("external-load-dominant" if values["load.Fy"] < -29.43 else "weight-dominant")
    # A case file holds exactly what simulate gives for the case's scenario, with the CLI's metadata.
    frame = ds.load("c000005")
    reference = bearing_rotor.simulate(spec.scenario(5), outputs=OUTPUTS)
    assert list(frame.columns) == ["time", *OUTPUTS]
    assert np.array_equal(bits(frame["time"]), bits(reference.time))
    for name in OUTPUTS:
        assert np.array_equal(bits(frame[name]), bits(reference[name])), name
    meta = ds.metadata("c000005")
    assert json.loads(meta["bearing_rotor.scenario"]) == spec.scenario(5) == ds.scenario("c000005")
    assert meta["bearing_rotor.guid"] == bearing_rotor.GUID
    assert list(ds.load("c000005", columns=["resonator1.ay"]).columns) == ["resonator1.ay"]
    with pytest.raises(KeyError, match="c000099"):
        ds.load("c000099")
    # Other readers take the files as they are.
    import dask.dataframe as dd

    every = dd.read_parquet(str(folder / "cases" / "*.parquet")).compute()
    assert len(every) == 8 * 1001 and list(every.columns) == ["time", *OUTPUTS]
    assert pq.read_table(folder / "manifest.parquet").num_rows == 8
    assert "8 done" in repr(ds)


def test_failed_cases_are_recorded_and_the_others_complete(cluster, tmp_path):
    folder = tmp_path / "ds"
    summary = sweep.run(FAILING, folder, scheduler=cluster, progress=False)
    assert (summary.done, summary.failed, summary.ran) == (2, 6, 8)
    m = bearing_rotor.dataset.open(folder).manifest
    refused = m[m["bearing.ballDiameter"] == 0.05]
    assert len(refused) == 4 and set(refused["status"]) == {"failed"}
    assert all(e.startswith("refused before running: parameters: bearing.ballDiameter = 0.05: must be smaller than "
                            "bearing.pitchDiameter") for e in refused["error"])
    assert refused["steps"].isna().all() and refused["wall_time_s"].isna().all()
    numerical = m[(m["bearing.ballDiameter"] == 0.0072) & (m["load.Fy"] == -1e300)]
    assert len(numerical) == 2 and set(numerical["status"]) == {"failed"}
    assert all(e.startswith("integration failed at t = 0 s: ") for e in numerical["error"])
    good = m[m["status"] == "done"]
    assert list(good["load.Fy"]) == [0.0, 0.0] and list(good["shaft.speed"]) == [20.0, 40.0]
    assert sorted(os.listdir(folder / "cases")) == [f"{c}.parquet" for c in good["case_id"]]
    # The failed rows carry every value and the labels all the same (the
    # base sets no defect, and a sweep's base is defect-free by default).
    assert (refused["rotor.mass"] == 3.0).all() and set(refused["defect"]) == {"none"}
    assert {c for c, _ in summary.failures} == set(m.loc[m["status"] == "failed", "case_id"])
    # Rerunning runs the failed cases again, and only them.
    again = sweep.run(FAILING, folder, scheduler=cluster, progress=False)
    assert (again.ran, again.skipped, again.done, again.failed) == (6, 2, 2, 6)


def test_resume_runs_only_the_missing_cases(cluster, small, tmp_path):
    import shutil

    folder = tmp_path / "ds"
    shutil.copytree(small[0], folder)
    before = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in (folder / "cases").iterdir()}
    removed = case_file(folder, "c000003")
    content = removed.read_bytes()
    removed.unlink()
    summary = sweep.run(SMALL, folder, scheduler=cluster.scheduler_address, progress=False)
    assert (summary.ran, summary.skipped, summary.done) == (1, 7, 8)
    assert removed.read_bytes() == content
    after = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in (folder / "cases").iterdir()}
    assert {k: v for k, v in after.items() if k != "c000003.parquet"} == {k: v for k, v in before.items() if k != "c000003.parquet"}
    # Nothing left to do: nothing runs.
    assert sweep.run(SMALL, folder, scheduler=cluster.scheduler_address, progress=False).ran == 0


def test_another_sweeps_dataset_is_refused(small, tmp_path):
    folder, _ = small
    other = {**SMALL, "random": {**SMALL["random"], "seed": 8}}
    with pytest.raises(sweep.DatasetMismatch, match="another sweep file .* never mixed"):
        sweep.run(other, folder, progress=False)
    path = tmp_path / "other.json"
    path.write_text(json.dumps(other))
    run = run_cli(path, "-o", folder)
    assert run.returncode == 2 and run.stderr.startswith("bearing_rotor.sweep: error: ") and len(run.stderr.splitlines()) == 1
    stranger = tmp_path / "stranger"
    stranger.mkdir()
    (stranger / "notes.txt").write_text("mine")
    with pytest.raises(sweep.DatasetMismatch, match="no dataset.json"):
        sweep.run(SMALL, stranger, progress=False)
    assert os.listdir(stranger) == ["notes.txt"]


def test_a_full_disk_stops_the_sweep_and_keeps_the_done_cases(cluster, small, tmp_path):
    import shutil

    folder = tmp_path / "ds"
    shutil.copytree(small[0], folder)
    for case_id in ("c000002", "c000006"):
        case_file(folder, case_id).unlink()
    # The worker writes c000002 to c000002.parquet.partial, here /dev/full: ENOSPC.
    os.symlink("/dev/full", folder / "cases" / "c000002.parquet.partial")
    with pytest.raises(sweep.SweepStopped) as info:
        sweep.run(SMALL, folder, scheduler=cluster.scheduler_address, progress=False)
    message = str(info.value)
    assert "c000002.parquet" in message and "No space left on device" in message
    assert "the sweep stopped" in message and "rerun the same command to resume" in message
    assert not case_file(folder, "c000002").exists()
    ds = bearing_rotor.dataset.open(folder)
    status = dict(zip(ds.manifest["case_id"], ds.manifest["status"]))
    assert status["c000002"] == "pending"
    for case_id, state in status.items():
        if state == "done":
            assert len(ds.load(case_id)) == 1001
    assert info.value.summary.done == sum(s == "done" for s in status.values()) >= 6
    # The same through the command line: one line, status 1; then resuming completes.
    if os.path.lexists(folder / "cases" / "c000002.parquet.partial"):
        os.remove(folder / "cases" / "c000002.parquet.partial")
    os.symlink("/dev/full", folder / "cases" / "c000002.parquet.partial")
    spec_path = tmp_path / "small.json"
    spec_path.write_text(json.dumps(SMALL))
    run = run_cli(spec_path, "-o", folder, "--scheduler", cluster.scheduler_address)
    assert run.returncode == 1, run.stderr
    assert run.stderr.startswith("bearing_rotor.sweep: error: ") and "No space left on device" in run.stderr
    assert "Traceback" not in run.stderr
    if os.path.lexists(folder / "cases" / "c000002.parquet.partial"):
        os.remove(folder / "cases" / "c000002.parquet.partial")
    summary = sweep.run(SMALL, folder, scheduler=cluster.scheduler_address, progress=False)
    assert summary.done == 8 and summary.ran >= 1
    assert case_file(folder, "c000002").read_bytes() == case_file(small[0], "c000002").read_bytes()


def test_a_folder_that_cannot_be_written_stops_with_a_clear_message(cluster, small, tmp_path):
    import shutil

    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    with pytest.raises(sweep.SweepFailed, match=f"cannot create the dataset in {blocker}/x: Not a directory"):
        sweep.run(SMALL, blocker / "x", progress=False)
    spec_path = tmp_path / "small.json"
    spec_path.write_text(json.dumps(SMALL))
    run = run_cli(spec_path, "-o", blocker / "x")
    assert run.returncode == 1
    assert run.stderr.strip() == f"bearing_rotor.sweep: error: cannot create the dataset in {blocker}/x: Not a directory"
    # A dataset whose cases/ folder the workers cannot write into (a file in its place, which stops root too).
    folder = tmp_path / "ds"
    shutil.copytree(small[0], folder)
    shutil.rmtree(folder / "cases")
    (folder / "cases").write_text("")
    with pytest.raises(sweep.SweepStopped, match=r"cases/c00000\d\.parquet.*Not a directory.*the sweep stopped: 0 cases done"):
        sweep.run(SMALL, folder, scheduler=cluster.scheduler_address, progress=False)
    assert set(bearing_rotor.dataset.open(folder).manifest["status"]) == {"pending"}


def test_bad_arguments_of_run(small):
    with pytest.raises(ValueError, match="workers must be at least 1"):
        sweep.run(SMALL, small[0], workers=0)
    with pytest.raises(sweep.SpecError, match="grid.shaft.speed"):
        sweep.run({**SMALL, "grid": {"shaft.speed": []}}, small[0])
