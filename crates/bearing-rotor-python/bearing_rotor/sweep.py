"""Sweeps: many labelled runs of the model, on Dask, into a dataset.

::

    python -m bearing_rotor.sweep SWEEP.json -o DATASET/ [--workers N] [--scheduler ADDRESS] [--dry-run]

or from Python::

    from bearing_rotor import sweep
    summary = sweep.run("sweeps/diagnosis.json", "target/diagnosis", workers=2)

A sweep file (``docs/guide/SWEEPS.md``; the rules in :mod:`bearing_rotor._sweep.spec`)
names a base scenario, a grid (a cartesian product of values) and random
draws per grid point; every case is one simulation. The cases run on a Dask
cluster: by default an embedded ``LocalCluster`` with one worker process per
core; ``scheduler=`` (``--scheduler``) sends them to a running cluster
instead (its workers need the same bearing_rotor installed and must see
the dataset folder, e.g. on a network file system).

The dataset::

    DATASET/dataset.json              the sweep file, its sha256, package version, model GUID, creation time
    DATASET/manifest.parquet          one row per case: values, labels, status, error, timings, steps
    DATASET/cases/<case_id>.parquet   time + the outputs (the CLI's Parquet format and metadata)

Each case file is written by its worker under a temporary name and renamed
when complete. Running the same command again on a dataset runs only the
cases that are not done (missing, failed, or not run by a stopped sweep);
a dataset of another sweep file is refused. Read a dataset with
:func:`bearing_rotor.dataset.open`.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys
import tempfile
import time
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import bearing_rotor
from bearing_rotor import _native, _scenario

from ._sweep import cluster, manifest, require, tasks
from ._sweep.cluster import ClusterError
from ._sweep.spec import Spec, SpecError, SpecLike, load

__all__ = ["run", "dry_run", "estimate", "load", "Spec", "SweepSummary", "Estimate", "SpecError",
           "DatasetMismatch", "SweepFailed", "SweepStopped", "ClusterError", "main"]

#: Seconds between manifest updates during a sweep (and one at the end).
MANIFEST_EVERY_S = 20.0


class DatasetMismatch(ValueError):
    """The dataset folder holds another sweep's dataset (or something else):
    refused, never mixed."""


class SweepFailed(RuntimeError):
    """The sweep could not run or finish (an unwritable folder, a cluster
    that cannot be reached). ``summary`` is the :class:`SweepSummary` so far,
    or None if nothing ran."""

    def __init__(self, message: str, summary: Optional[SweepSummary] = None):
        super().__init__(message)
        self.summary = summary


class SweepStopped(SweepFailed):
    """The sweep stopped part-way (a case file or the manifest could not be
    written: a full disk, a folder the workers cannot see); the completed
    cases stay readable and rerunning resumes."""


@dataclasses.dataclass
class SweepSummary:
    """What a sweep did.

    Attributes:
        dataset: the dataset folder (absolute path).
        cases: cases in the sweep.
        done, failed, pending: cases in each state in the dataset now.
        ran: cases this call ran (or refused before running).
        skipped: cases already done before this call (resumed).
        wall_time_s: this call's wall time [s].
        workers: worker threads at the start (0 for an empty adaptive cluster).
        failures: ``(case_id, error)`` of the cases that failed in this call.
    """

    dataset: str
    cases: int
    done: int = 0
    failed: int = 0
    pending: int = 0
    ran: int = 0
    skipped: int = 0
    wall_time_s: float = 0.0
    workers: int = 0
    failures: List[Tuple[str, str]] = dataclasses.field(default_factory=list)

    def __str__(self) -> str:
        text = (f"{self.cases} cases: {self.done} done, {self.failed} failed"
                + (f", {self.pending} not run" if self.pending else "")
                + f"; ran {self.ran} in {self.wall_time_s:.1f} s"
                + (f", {self.skipped} were already done" if self.skipped else "")
                + f" -> {self.dataset}")
        return text


def _message(e: BaseException) -> str:
    if isinstance(e, KeyError) and e.args:
        return str(e.args[0])
    return str(e) or type(e).__name__


def _os_reason(e: OSError) -> str:
    return e.strerror or str(e)


def _prepare_folder(spec: Spec, dataset: str) -> Dict[str, Dict[str, Any]]:
    """Creates or checks the dataset folder; returns the existing manifest's
    rows (empty for a new dataset). DatasetMismatch for another sweep's
    folder, SweepFailed for a folder that cannot be made."""
    info_path = os.path.join(dataset, manifest.DATASET_JSON)
    if os.path.exists(dataset) and not os.path.isdir(dataset):
        raise SweepFailed(f"cannot use {dataset} as the dataset folder: it is a file")
    if os.path.isdir(dataset) and os.listdir(dataset) and not os.path.exists(info_path):
        raise DatasetMismatch(f"{dataset} is not empty and has no {manifest.DATASET_JSON}: it is no dataset of "
                              "bearing_rotor.sweep; give a new or empty folder")
    if os.path.exists(info_path):
        try:
            with open(info_path, encoding="utf-8") as f:
                info = json.load(f)
        except (OSError, ValueError) as e:
            raise DatasetMismatch(f"{info_path}: cannot be read ({e}); give a new folder") from None
        if info.get("sweep_sha256") != spec.sha256:
            raise DatasetMismatch(
                f"{dataset} holds the dataset of another sweep file (sha256 {str(info.get('sweep_sha256'))[:12]}..., "
                f"this one {spec.sha256[:12]}...): refused, datasets are never mixed; give a new folder")
        if info.get("model_guid") != bearing_rotor.GUID or info.get("bearing_rotor_version") != bearing_rotor.__version__:
            raise DatasetMismatch(
                f"{dataset} was made with bearing_rotor {info.get('bearing_rotor_version')} (model GUID "
                f"{info.get('model_guid')}), this is {bearing_rotor.__version__} ({bearing_rotor.GUID}): "
                "its cases would not match; give a new folder")
        path = os.path.join(dataset, manifest.MANIFEST)
        rows = manifest.read_rows(path) if os.path.exists(path) else {}
        return rows
    try:
        os.makedirs(os.path.join(dataset, manifest.CASES), exist_ok=True)
        manifest.write_json(info_path, manifest.dataset_info(spec))
    except OSError as e:
        raise SweepFailed(f"cannot create the dataset in {dataset}: {_os_reason(e)}"
                          + (f" ({e.filename})" if e.filename and e.filename != dataset else "")) from None
    return {}


def _case_path(dataset: str, case_id: str) -> str:
    return os.path.join(dataset, manifest.CASES, f"{case_id}.parquet")


def _check_case(spec: Spec, i: int) -> Tuple[Dict[str, Any], Optional[str]]:
    """The case's scenario and, if the package's checks refuse it, why."""
    scenario = spec.scenario(i)
    try:
        _native.check_scenario(json=_scenario.source(scenario)[0])
    except (KeyError, TypeError, ValueError) as e:
        return scenario, f"refused before running: {_message(e)}"
    return scenario, None


def _check_resumed(spec: Spec, i: int, old: Dict[str, Any]) -> None:
    for name, value in spec.values(i).items():
        if old.get(name) != value:
            raise DatasetMismatch(
                f"case {old['case_id']} has {name} = {old.get(name)!r} in the manifest but {value!r} in this "
                "sweep's expansion (another numpy draws differently?): refused; give a new folder")


def _identities(client: Any, remote: bool) -> None:
    try:
        identities = client.run(tasks.worker_identity)
    except Exception as e:  # noqa: BLE001
        raise ClusterError(f"the workers cannot run bearing_rotor ({_message(e)}): install the package on every worker") from None
    for address, identity in identities.items():
        if identity["guid"] != bearing_rotor.GUID:
            raise ClusterError(f"worker {address} has bearing_rotor {identity['version']} (model GUID {identity['guid']}), "
                               f"this driver {bearing_rotor.__version__} ({bearing_rotor.GUID}): install the same package on every worker")


def run(
    spec_or_path: SpecLike,
    dataset_dir: Union[str, os.PathLike[str]],
    workers: Optional[int] = None,
    scheduler: Any = None,
    progress: bool = True,
) -> SweepSummary:
    """Runs a sweep into a dataset folder (or resumes it); returns a summary.

    Arguments:
        spec_or_path: the sweep (a path to a sweep JSON file, a dict of its
            schema, or a :class:`Spec`).
        dataset_dir: the dataset folder; created if missing. A folder of the
            same sweep is resumed (only cases not done run); another sweep's
            dataset, or a non-empty folder that is no dataset, is refused.
        workers: worker processes of the embedded LocalCluster (default: one
            per core); ignored with ``scheduler``.
        scheduler: None for an embedded LocalCluster; else a running Dask
            scheduler's address (``"tcp://host:8786"``), a
            ``distributed.Client`` or a cluster object (e.g. dask-jobqueue's
            ``SLURMCluster``). Its workers need bearing_rotor (the same model
            GUID) and must see ``dataset_dir`` under the same path.
        progress: show a progress bar on stderr (when it is a terminal).

    Returns:
        A :class:`SweepSummary` (cases done / failed / not run, timings).
        Cases whose values the package refuses (non-physical) or whose
        integration fails are recorded as failed with the reason, and the
        others run.

    Raises:
        SpecError: a bad sweep file (the message names the field).
        DatasetMismatch: the folder holds another sweep's dataset.
        SweepStopped: a case file or the manifest could not be written (a
            full disk, an unwritable or unshared folder); the cases done stay
            readable and rerunning resumes.
        SweepFailed, ClusterError: the folder cannot be created, the cluster
            cannot be started or reached.
    """
    require("distributed", "pandas", "pyarrow", "tqdm")
    from tqdm.auto import tqdm

    started = time.perf_counter()
    spec = load(spec_or_path)
    workers = cluster.check_workers(workers)
    dataset = os.path.abspath(os.fspath(dataset_dir))
    old_rows = _prepare_folder(spec, dataset)
    gear_mesh = spec.base.get("gear_mesh")
    rows: Dict[str, Dict[str, Any]] = {}
    jobs: List[Tuple[str, tuple]] = []
    summary = SweepSummary(dataset=dataset, cases=len(spec))
    for i in range(len(spec)):
        case_id = spec.case_id(i)
        old = old_rows.get(case_id)
        if old is not None and old["status"] == "done" and os.path.exists(_case_path(dataset, case_id)):
            _check_resumed(spec, i, old)
            rows[case_id] = old
            summary.skipped += 1
            continue
        scenario, refused = _check_case(spec, i)
        values = manifest.values_at_zero(scenario)
        if refused:
            rows[case_id] = manifest.row(case_id, values, gear_mesh, "failed", refused)
            summary.ran += 1
            summary.failures.append((case_id, refused))
            continue
        rows[case_id] = manifest.row(case_id, values, gear_mesh, "pending")
        jobs.append((case_id, (case_id, scenario, list(spec.outputs), _case_path(dataset, case_id), bearing_rotor.GUID)))
    manifest_path = os.path.join(dataset, manifest.MANIFEST)

    def save() -> None:
        manifest.write(manifest_path, list(rows.values()), spec.sha256)

    def count() -> None:
        states = [r["status"] for r in rows.values()]
        summary.done, summary.failed, summary.pending = (states.count(s) for s in ("done", "failed", "pending"))
        summary.wall_time_s = time.perf_counter() - started

    try:
        save()
    except OSError as e:
        raise SweepFailed(f"cannot write {manifest_path}: {_os_reason(e)}") from None
    stop: Dict[str, str] = {}
    if jobs:
        with cluster.client_for(workers, scheduler) as (client, where):
            _identities(client, scheduler is not None)
            summary.workers = cluster.worker_threads(client)
            bar = tqdm(total=len(jobs), unit="case", file=sys.stderr, disable=None if progress else True,
                       dynamic_ncols=True, desc="sweep")
            tally = {"done": 0, "failed": len(summary.failures)}
            last_save = time.monotonic()

            def on_result(case_id: str, value: Any) -> bool:
                nonlocal last_save
                old = rows[case_id]
                values = {n: old[n] for n in manifest.variable_names()}
                if isinstance(value, BaseException):
                    from distributed.scheduler import KilledWorker

                    error = (f"its worker died {cluster.ATTEMPTS} times while running it (KilledWorker)"
                             if isinstance(value, KilledWorker) else f"the task raised {type(value).__name__}: {_message(value)}")
                    value = {"status": "failed", "error": error}
                status = value["status"]
                if status == "write-error":
                    hint = ("; the workers must see the dataset folder under the same path (a shared file system)"
                            if scheduler is not None and "No such file or directory" in value["error"] else "")
                    stop["message"] = f"{value['error']}{hint}"
                    return False
                summary.ran += 1
                if status == "done":
                    tally["done"] += 1
                    rows[case_id] = manifest.row(case_id, value["parameters"], gear_mesh, "done", None,
                                                 warning=value.get("warning"), wall_time_s=value["wall_time_s"],
                                                 task_time_s=value["task_time_s"], steps=value["steps"])
                else:
                    tally["failed"] += 1
                    summary.failures.append((case_id, value["error"]))
                    rows[case_id] = manifest.row(case_id, values, gear_mesh, "failed", value["error"],
                                                 task_time_s=value.get("task_time_s"))
                bar.update(1)
                bar.set_postfix_str(f"done {tally['done']}, failed {tally['failed']}, left {bar.total - bar.n}", refresh=False)
                if time.monotonic() - last_save > MANIFEST_EVERY_S:
                    try:
                        save()
                    except OSError as e:
                        stop["message"] = f"cannot write {manifest_path}: {_os_reason(e)}"
                        return False
                    last_save = time.monotonic()
                return True

            try:
                cluster.run_tasks(client, tasks.run_case, jobs, on_result, prefix="case")
            finally:
                bar.close()
                count()
                try:
                    save()
                except OSError as e:
                    stop.setdefault("message", "")
                    stop["manifest"] = f"cannot write {manifest_path}: {_os_reason(e)}"
    count()
    if stop:
        parts = [m for m in (stop.get("message"), stop.get("manifest")) if m]
        readable = f"{summary.done} cases done are readable in {dataset}"
        if "manifest" in stop:
            readable += " (their files; the manifest is not up to date)"
        raise SweepStopped(f"{'; '.join(parts)}; the sweep stopped: {readable}; rerun the same command to resume", summary)
    return summary


@dataclasses.dataclass
class Estimate:
    """What a sweep will cost, from a calibration in this process.

    Attributes:
        cases: cases in the sweep; to_run: those not done yet in the dataset
            folder; refused: those the package's checks refuse (recorded as
            failed, never run).
        samples: output rows per case; columns: time + outputs.
        seconds_per_simulated_second: the calibration's simulation wall time
            per simulated second (mean of the calibrated cases).
        write_s_per_case: the calibration's writing time, scaled to a case.
        compression: the Parquet file's bytes over the raw float64 bytes.
        disk_bytes: samples x columns x 8 x compression x cases to run.
        time_s: the cases' cost over ``workers`` (perfect scaling assumed).
        workers: the worker count assumed.
        calibration: what was measured.
    """

    cases: int
    to_run: int
    refused: int
    samples: int
    columns: int
    seconds_per_simulated_second: float
    write_s_per_case: float
    compression: float
    disk_bytes: float
    time_s: float
    workers: int
    calibration: str


def estimate(spec_or_path: SpecLike, dataset_dir: Optional[str] = None, workers: Optional[int] = None,
             calibration_cases: int = 5, calibration_time: float = 0.2) -> Estimate:
    """Estimates time and disk of a sweep without running it: calibrates on
    up to ``calibration_cases`` cases (spread over the sweep) simulated for
    ``calibration_time`` seconds [s] each (less if the scenario is shorter)
    in this process, and written to a temporary Parquet file for the
    compression ratio. The cost per simulated second grows with the shaft
    speed (about 0.04 s per simulated second at 20 rad/s, 0.3 s at 1000 rad/s
    on one core, docs/guide/SWEEPS.md), so the figure is as good as the cases
    sampled. ``dataset_dir``: count cases already done there."""
    require("pyarrow")
    spec = load(spec_or_path)
    workers = cluster.check_workers(workers) or cluster._default_workers()
    done = set()
    if dataset_dir is not None:
        path = os.path.join(os.fspath(dataset_dir), manifest.MANIFEST)
        info = os.path.join(os.fspath(dataset_dir), manifest.DATASET_JSON)
        if os.path.exists(path) and os.path.exists(info):
            with open(info, encoding="utf-8") as f:
                if json.load(f).get("sweep_sha256") == spec.sha256:
                    done = {c for c, r in manifest.read_rows(path).items() if r["status"] == "done"
                            and os.path.exists(_case_path(os.fspath(dataset_dir), c))}
                else:
                    raise DatasetMismatch(f"{dataset_dir} holds the dataset of another sweep file: refused")
    valid, refused = [], 0
    for i in range(len(spec)):
        if spec.case_id(i) in done:
            continue
        _, why = _check_case(spec, i)
        if why:
            refused += 1
        else:
            valid.append(i)
    stop_time = float(spec.base["stop_time"])
    interval = float(spec.base["output_interval"])
    samples = _native.check_scenario(json=_scenario.source(spec.base)[0])
    columns = len(spec.outputs) + 1
    k = min(calibration_cases, len(valid))
    picks = sorted({valid[round(j * (len(valid) - 1) / max(k - 1, 1))] for j in range(k)}) if k else []
    per_s, write_s, ratio = [], [], []
    short = min(calibration_time, stop_time)
    with tempfile.TemporaryDirectory() as tmp:
        for i in picks:
            scenario = spec.scenario(i)
            scenario["stop_time"] = max(short, interval)
            try:
                result = bearing_rotor.simulate(scenario, outputs=list(spec.outputs))
            except (bearing_rotor.SimulationError, ValueError):
                continue
            per_s.append(result.stats["wall_time_s"] / scenario["stop_time"])
            path = os.path.join(tmp, "c.parquet")
            t0 = time.perf_counter()
            result.to_parquet(path)
            write_s.append((time.perf_counter() - t0) * samples / len(result))
            ratio.append(os.path.getsize(path) / (len(result) * columns * 8))
    if per_s:
        rate = sum(per_s) / len(per_s)
        write = sum(write_s) / len(write_s)
        compression = sum(ratio) / len(ratio)
        how = (f"{len(per_s)} case(s) run here for {short:g} s each (cases {', '.join(spec.case_id(i) for i in picks)}): "
               f"{rate:.3f} s per simulated second, writing {write:.3f} s per case, compression {compression:.2f}")
    else:
        rate, write, compression = 0.3, 0.02, 1.0
        how = "no case could be calibrated: 0.3 s per simulated second assumed (1000 rad/s on one core)"
    to_run = len(valid) + refused
    disk = samples * columns * 8 * compression * len(valid)
    cost = len(valid) * (rate * stop_time + write) / workers
    return Estimate(cases=len(spec), to_run=to_run, refused=refused, samples=samples, columns=columns,
                    seconds_per_simulated_second=rate, write_s_per_case=write, compression=compression,
                    disk_bytes=disk, time_s=cost, workers=workers, calibration=how)


def _size(n: float) -> str:
    for unit in ("B", "kB", "MB", "GB", "TB"):
        if abs(n) < 1000 or unit == "TB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1000
    return f"{n:.1f} TB"


def _duration(s: float) -> str:
    if s < 10:
        return f"{s:.1f} s"
    if s < 120:
        return f"{s:.0f} s"
    if s < 7200:
        return f"{s / 60:.1f} min"
    return f"{s / 3600:.1f} h"


def dry_run(spec_or_path: SpecLike, dataset_dir: Optional[str] = None, workers: Optional[int] = None) -> str:
    """The text ``--dry-run`` prints: the case count and the estimate of
    :func:`estimate`. Nothing is written."""
    spec = load(spec_or_path)
    e = estimate(spec, dataset_dir, workers)
    stop_time = float(spec.base["stop_time"])
    lines = [
        f"sweep {spec.origin or '(dict)'} (sha256 {spec.sha256[:16]}): {spec.describe()}",
        f"  each case: {stop_time:g} s simulated, {e.samples} samples x {e.columns} columns (time + {', '.join(spec.outputs)})",
    ]
    if e.to_run != e.cases:
        lines.append(f"  {e.cases - e.to_run} cases already done in {dataset_dir}; {e.to_run} to run")
    if e.refused:
        lines.append(f"  {e.refused} cases are refused by the package's checks (recorded as failed, not run)")
    lines.append(f"  disk: {_size(e.disk_bytes)} ({_size(e.disk_bytes / max(e.to_run - e.refused, 1))} per case: "
                 f"samples x columns x 8 bytes x compression {e.compression:.2f})")
    lines.append(f"  time: about {_duration(e.time_s)} on {e.workers} worker{'s' if e.workers != 1 else ''} "
                 f"({_duration(e.time_s * e.workers / max(e.to_run - e.refused, 1))} per case on one)")
    lines.append(f"  calibration: {e.calibration}")
    short = too_short_to_diagnose(spec)
    if short:
        slowest = min(speed for _, speed, _ in short)
        needed = max(need for _, _, need in short)
        lines.append(f"  too short to diagnose: {len(short)} case{'s' if len(short) != 1 else ''} (e.g. "
                     f"{short[0][0]} at {short[0][1]:g} rad/s): the envelope diagnosis needs 4 shaft revolutions "
                     f"after the start-up it drops (4/f_s = {needed:.3g} s at {slowest:g} rad/s) and each case "
                     f"records {stop_time:g} s; raise base.stop_time or the speeds")
    return "\n".join(lines)


def too_short_to_diagnose(spec: Spec) -> List[Tuple[str, float, float]]:
    """The cases whose record is shorter than the 4 shaft revolutions the
    envelope diagnosis needs (4/f_s, so that the sidebands at the shaft
    frequency lie 4 bins from their carrier), not counting the start-up
    transient it drops first: ``(case_id, speed [rad/s], 4/f_s [s])``.
    Cases whose speed follows the base's input table are judged by its
    slowest speed."""
    stop_time = float(spec.base["stop_time"])
    table = (spec.base.get("inputs") or {}).get("shaft.speed")
    base_speed = spec.base.get("parameters", {}).get("shaft.speed", bearing_rotor_defaults()["shaft.speed"])
    out = []
    for i in range(len(spec)):
        values = spec.values(i)
        if table:
            speed = min(abs(float(v)) for v in table)
        else:
            speed = abs(float(values.get("shaft.speed", base_speed)))
        needed = math.inf if speed == 0 else 4.0 * 2.0 * math.pi / speed
        if stop_time < needed:
            out.append((spec.case_id(i), speed, needed))
    return out


def bearing_rotor_defaults() -> Dict[str, Any]:
    """The variable table's start values."""
    from ._sweep import variables

    return dict(variables.defaults())


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m bearing_rotor.sweep",
        description="Runs a sweep file's cases on a Dask cluster into a dataset folder: "
                    "dataset.json, manifest.parquet (one row per case: values, labels, status) and "
                    "cases/<case_id>.parquet (time + outputs). Rerunning on the same folder runs only "
                    "the cases not done; a dataset of another sweep file is refused (docs/guide/SWEEPS.md).",
        epilog="Exit status: 0 when every case ran (cases the model refuses or fails on are recorded as "
               "failed), 1 when the sweep could not run or stopped (unwritable folder, full disk, "
               "unreachable cluster), 2 for a bad sweep file or usage.",
    )
    parser.add_argument("sweep", metavar="SWEEP.json", help="the sweep file: base scenario, grid, random draws, outputs")
    parser.add_argument("-o", "--output", metavar="DATASET", required=True,
                        help="the dataset folder (created; an existing one of the same sweep is resumed)")
    cluster.add_arguments(parser, "DATASET")
    parser.add_argument("--dry-run", action="store_true",
                        help="print the case count and an estimate of time and disk (from a short calibration "
                             "run in this process), run nothing")
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    """The command line; returns the exit status (0, 1 runtime failure, 2 bad
    sweep file or usage)."""
    parser = _parser()
    args = parser.parse_args(argv)
    prog = "bearing_rotor.sweep"
    cluster.check_arguments(parser, args)
    try:
        if args.dry_run:
            print(dry_run(args.sweep, args.output, args.workers))
            return 0
        summary = run(args.sweep, args.output, workers=args.workers, scheduler=args.scheduler,
                      progress=not args.no_progress)
    except (SpecError, DatasetMismatch) as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2
    except (SweepFailed, ClusterError) as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 1
    except ImportError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{prog}: interrupted; rerun the same command to resume", file=sys.stderr)
        return 130
    print(f"{prog}: {summary}")
    for case_id, error in summary.failures[:10]:
        print(f"  {case_id} failed: {error}")
    if len(summary.failures) > 10:
        print(f"  ... and {len(summary.failures) - 10} more (manifest.parquet, column error)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
