"""The dataset's tables: ``manifest.parquet`` (one row per case) and
``dataset.json`` (what made the dataset).

Manifest columns, in order: ``case_id``; every input and parameter at
t = 0, defaults included (``Result.parameters`` for a case that ran; for
one that did not, the same values computed from the scenario: start
values, then ``base.parameters``, then the case's values, then an inputs
table's value at t = 0); the labels (:mod:`.labels`: ``defect``,
``bearing``, ``depth``, ``load``, ``unbalance_ratio``); ``status``
(``done``, ``failed``, or ``pending`` for a case a stopped sweep has not
run yet); ``error`` (why a case failed); ``warning`` (the model's warning,
e.g. a bearing past its range); ``wall_time_s`` (the simulation's own wall
time in the worker [s]); ``task_time_s`` (the whole task in the worker:
simulation and writing [s]); ``steps`` (accepted integrator steps).
"""

from __future__ import annotations

import datetime
import json
import os
from typing import Callable, Any, Dict, List, Mapping, Optional, Sequence

import bearing_rotor

from . import labels as labelling
from . import variables
from .spec import Spec

FORMAT = "bearing_rotor.dataset/1"
MANIFEST = "manifest.parquet"
DATASET_JSON = "dataset.json"
CASES = "cases"

STATUS_COLUMNS = ("status", "error", "warning", "wall_time_s", "task_time_s", "steps")
#: Columns that differ from run to run of the same sweep (timings).
TIMING_COLUMNS = ("wall_time_s", "task_time_s")


def variable_names() -> List[str]:
    """The inputs and parameters, in the order of ``Result.parameters``."""
    return list(variables.defaults().keys())


def columns() -> List[str]:
    """Every manifest column, in order."""
    return ["case_id", *variable_names(), *labelling.COLUMNS, *STATUS_COLUMNS]


def _table_value_at_zero(time: Sequence[float], values: Sequence[float]) -> float:
    """An inputs table's value at t = 0, as the scenario runner computes it
    (linear between rows, held outside the table)."""
    n = len(time)
    t = 0.0
    if t < time[0] or n == 1:
        return float(values[0])
    if t >= time[n - 1]:
        return float(values[n - 1])
    k = max(i for i in range(n) if time[i] <= t)
    slope = (values[k + 1] - values[k]) / (time[k + 1] - time[k])
    return float(values[k] + slope * (t - time[k]))


def values_at_zero(scenario: Mapping[str, Any]) -> Dict[str, Any]:
    """Every input's and parameter's value at t = 0 for ``scenario`` without
    running it (equal to what ``Result.parameters`` reports when it runs)."""
    integers = variables.integer_names()
    out = dict(variables.defaults())
    for name, value in (scenario.get("parameters") or {}).items():
        out[name] = int(value) if name in integers else float(value)
    table = scenario.get("inputs") or {}
    for name, column in table.items():
        if name != "time":
            out[name] = _table_value_at_zero(table["time"], column)
    return out


def row(case_id: str, values: Mapping[str, Any], gear_mesh: Optional[Mapping[str, Any]], status: str,
        error: Optional[str] = None, **facts: Any) -> Dict[str, Any]:
    """One manifest row: the values, their labels, the status and the
    facts of the run (``warning``, ``wall_time_s``, ``task_time_s``,
    ``steps``)."""
    out: Dict[str, Any] = {"case_id": case_id}
    out.update((name, values[name]) for name in variable_names())
    out.update(labelling.labels(values, gear_mesh))
    out.update(status=status, error=error, warning=facts.get("warning"), wall_time_s=facts.get("wall_time_s"),
               task_time_s=facts.get("task_time_s"), steps=facts.get("steps"))
    return out


def _schema():
    import pyarrow as pa

    integers = variables.integer_names()
    fields = [pa.field("case_id", pa.string(), nullable=False)]
    fields += [pa.field(n, pa.int64() if n in integers else pa.float64(), nullable=False) for n in variable_names()]
    fields += [pa.field("defect", pa.string()), pa.field("bearing", pa.string()), pa.field("depth", pa.float64()),
               pa.field("load", pa.string()), pa.field("unbalance_ratio", pa.float64())]
    fields += [pa.field("status", pa.string()), pa.field("error", pa.string()), pa.field("warning", pa.string()),
               pa.field("wall_time_s", pa.float64()), pa.field("task_time_s", pa.float64()),
               pa.field("steps", pa.int64())]
    return pa.schema(fields)


def write(path: str, rows: Sequence[Mapping[str, Any]], sha256: str) -> None:
    """Writes the manifest (rows sorted by case id) to ``path + ".partial"``
    and renames it, so a reader never sees half a manifest. OSError when it
    cannot be written."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    schema = _schema().with_metadata({"bearing_rotor.sweep_sha256": sha256, "bearing_rotor.guid": bearing_rotor.GUID})
    ordered = sorted(rows, key=lambda r: r["case_id"])
    arrays = [pa.array([r[f.name] for r in ordered], type=f.type) for f in schema]
    table = pa.Table.from_arrays(arrays, schema=schema)
    _write_then_rename(path, lambda partial: pq.write_table(table, partial))


def read(path: str):
    """The manifest as a pandas DataFrame (Integer columns and ``steps`` as
    pandas' nullable Int64)."""
    import pandas as pd
    import pyarrow as pa
    import pyarrow.parquet as pq

    return pq.read_table(path).to_pandas(types_mapper={pa.int64(): pd.Int64Dtype()}.get)


def read_rows(path: str) -> Dict[str, Dict[str, Any]]:
    """The manifest's rows as dicts by case id (Python values, None for
    nulls)."""
    import pyarrow.parquet as pq

    return {r["case_id"]: r for r in pq.read_table(path).to_pylist()}


def dataset_info(spec: Spec) -> Dict[str, Any]:
    """The content of ``dataset.json`` for a new dataset of ``spec``."""
    return {
        "format": FORMAT,
        "sweep": spec.raw,
        "sweep_sha256": spec.sha256,
        "sweep_file": spec.origin,
        "cases": len(spec),
        "outputs": list(spec.outputs),
        "case_files": f"{CASES}/<case_id>.parquet",
        "bearing_rotor_version": bearing_rotor.__version__,
        "model_guid": bearing_rotor.GUID,
        "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }


def write_json(path: str, content: Mapping[str, Any]) -> None:
    """Writes JSON to ``path + ".partial"`` and renames it."""

    def dump(partial: str) -> None:
        with open(partial, "w", encoding="utf-8") as f:
            json.dump(content, f, indent=2, ensure_ascii=False, allow_nan=False)
            f.write("\n")

    _write_then_rename(path, dump)


def _write_then_rename(path: str, write: Callable[[str], None]) -> None:
    """``write(path + ".partial")``, then renames it to ``path``, so a reader
    never sees half a file; the partial file is removed if writing fails."""
    partial = path + ".partial"
    try:
        write(partial)
        os.replace(partial, path)
    except BaseException:
        try:
            os.remove(partial)
        except OSError:
            pass
        raise
