"""What runs on the Dask workers: one case of a sweep (simulate, write its
Parquet file) and one diagnosis of a case. Plain functions of plain
arguments, importable on every worker that has the package installed;
each returns a small dict and raises only for a bug (a failed run, a
refused scenario and a failed write are results, so the driver decides
what they mean)."""

from __future__ import annotations

import math
import os
import time
import warnings
from typing import Any, Dict, List, Optional

import bearing_rotor


def _message(e: BaseException) -> str:
    if isinstance(e, KeyError) and e.args:
        return str(e.args[0])
    return str(e) or type(e).__name__


def run_case(case_id: str, scenario: Dict[str, Any], outputs: List[str], path: str, guid: str) -> Dict[str, Any]:
    """Simulates one case and writes ``path`` (a Parquet file, by the
    package's Rust writer: written to ``path + ".partial"`` and renamed when
    complete).

    Returns ``{"case_id", "status", "error", ...}``: status ``done`` (with
    ``parameters``, ``steps``, ``wall_time_s`` -- the simulation's own wall
    time -- ``write_time_s``, ``task_time_s`` and ``warning``), ``failed``
    (the scenario was refused or the integration failed; ``error`` says
    why) or ``write-error`` (the file could not be written; ``error`` is
    the operating system's message).
    """
    start = time.perf_counter()
    out: Dict[str, Any] = {"case_id": case_id, "status": "failed", "error": None, "warning": None,
                           "host": os.uname().nodename, "pid": os.getpid()}
    if bearing_rotor.GUID != guid:
        out["error"] = (f"this worker has bearing_rotor {bearing_rotor.__version__} (model GUID "
                        f"{bearing_rotor.GUID}); the sweep was started with model GUID {guid}")
        return out
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = bearing_rotor.simulate(scenario, outputs=outputs)
    except bearing_rotor.SimulationError as e:
        out["error"] = _message(e)
        out["task_time_s"] = time.perf_counter() - start
        return out
    except (KeyError, TypeError, ValueError) as e:
        out["error"] = f"refused: {_message(e)}"
        out["task_time_s"] = time.perf_counter() - start
        return out
    written = time.perf_counter()
    try:
        result.to_parquet(path)
    except OSError as e:
        reason = _message(e)
        out.update(status="write-error", error=reason if path in reason else f"cannot write {path}: {reason}")
        return out
    finish = time.perf_counter()
    out.update(
        status="done",
        parameters=dict(result.parameters),
        steps=int(result.stats["accepted_steps"]),
        wall_time_s=float(result.stats["wall_time_s"]),
        write_time_s=finish - written,
        task_time_s=finish - start,
        warning="; ".join(str(w.message) for w in caught) or None,
    )
    return out


def signature_db(report: Dict[str, Any]) -> float:
    """How much the defect changed the signal [dB]: 20 log10 of the
    diagnosis report's ``twin_difference_ratio`` (the rms of the record
    minus its simulated defect-free twin over the twin's rms), -inf when
    they are equal. Below about -90 dB the two differ by rounding only: the
    defect never met a loaded ball."""
    ratio = float(report["analysed"]["twin_difference_ratio"])
    return 20.0 * math.log10(ratio) if ratio > 0.0 else -math.inf


def score_case(case_id: str, path: str, signal: str, sample_rate: float, scenario: Dict[str, Any],
               has_defect: bool = False) -> Dict[str, Any]:
    """Diagnoses one case: reads ``signal`` from its Parquet file and runs
    :func:`bearing_rotor.diagnose` with the case's scenario (which simulates
    the defect-free twin of the same length: one more simulation). For a
    case with a defect (``has_defect``) the report's comparison with that
    twin gives ``signature_db`` (:func:`signature_db`).

    Returns ``{"case_id", "status": "scored", "report": {...}, "signature_db"}``,
    or status ``refused`` with ``reason`` when the diagnosis raises (a record
    too short, a signal the file lacks)."""
    start = time.perf_counter()
    out: Dict[str, Any] = {"case_id": case_id, "signal": signal, "status": "refused", "reason": None, "report": None,
                           "signature_db": None}
    try:
        import pyarrow.parquet as pq

        names = pq.read_schema(path).names
        if signal not in names:
            raise KeyError(f"{signal} is not in the case file (its columns: {', '.join(names)})")
        samples = pq.read_table(path, columns=[signal]).column(signal).to_numpy()
        out["report"] = bearing_rotor.diagnose(samples, sample_rate, scenario=scenario, signal_name=signal)
        out["status"] = "scored"
        if has_defect:
            out["signature_db"] = signature_db(out["report"])
    except (KeyError, TypeError, ValueError, OSError, bearing_rotor.SimulationError) as e:
        out["reason"] = _message(e)
    out["score_time_s"] = time.perf_counter() - start
    return out


def worker_identity() -> Dict[str, Optional[str]]:
    """The package version and model GUID of this worker (``client.run``)."""
    return {"version": bearing_rotor.__version__, "guid": bearing_rotor.GUID}
