"""Reading a dataset made by :mod:`bearing_rotor.sweep`.

::

    import bearing_rotor.dataset
    ds = bearing_rotor.dataset.open("target/diagnosis")
    ds.manifest                        # pandas DataFrame: one row per case (values, labels, status, timings)
    ds.manifest.query("status == 'done' and defect == 'outer'")
    frame = ds.load("c000012")         # pandas DataFrame: time + the outputs
    ds.spec, ds.guid, ds.sha256        # the sweep file, the model's GUID, the sweep's hash

The files are plain Parquet, so other readers take them directly::

    import dask.dataframe as dd
    dd.read_parquet("target/diagnosis/cases/*.parquet")   # every case (add a case_id column yourself)
    import polars as pl
    pl.read_parquet("target/diagnosis/manifest.parquet")

Each case file carries the CLI's key-value metadata: the case's scenario
(``bearing_rotor.scenario``), the model GUID and the package version.
"""

from __future__ import annotations

import builtins
import json
import os
from typing import Any, Dict, List, Optional, Sequence, Union

from ._sweep import manifest as _manifest
from ._sweep.spec import Spec

__all__ = ["open", "Dataset"]


class Dataset:
    """A dataset folder (``dataset.json``, ``manifest.parquet``,
    ``cases/<case_id>.parquet``).

    Attributes:
        path: the folder (absolute).
        info: ``dataset.json`` as a dict.
        spec: the sweep file (dict), as it made the dataset.
        sha256: the sweep's hash (of its canonical JSON).
        guid: the model GUID the cases were simulated with.
        version: the bearing_rotor version that made the dataset.
        created: the creation time (ISO 8601, UTC).
        manifest: the manifest (pandas DataFrame, read when opened): one row
            per case, ``case_id``, every parameter and input at t = 0, the
            labels ``defect``, ``bearing``, ``depth`` [m], ``load``,
            ``unbalance_ratio``, and ``status``, ``error``, ``warning``,
            ``wall_time_s`` [s], ``task_time_s`` [s], ``steps``.
    """

    def __init__(self, path: Union[str, os.PathLike[str]]):
        self.path: str = os.path.abspath(os.fspath(path))
        info_path = os.path.join(self.path, _manifest.DATASET_JSON)
        if not os.path.isdir(self.path):
            raise FileNotFoundError(f"{self.path}: no such dataset folder")
        if not os.path.exists(info_path):
            raise FileNotFoundError(f"{self.path} has no {_manifest.DATASET_JSON}: not a dataset of bearing_rotor.sweep")
        with builtins.open(info_path, encoding="utf-8") as f:
            self.info: Dict[str, Any] = json.load(f)
        self.spec: Dict[str, Any] = self.info["sweep"]
        self.sha256: str = self.info["sweep_sha256"]
        self.guid: str = self.info["model_guid"]
        self.version: str = self.info["bearing_rotor_version"]
        self.created: str = self.info["created"]
        manifest_path = os.path.join(self.path, _manifest.MANIFEST)
        if not os.path.exists(manifest_path):
            raise FileNotFoundError(f"{self.path} has no {_manifest.MANIFEST} (a sweep that never started?)")
        self.manifest = _manifest.read(manifest_path)
        self._spec: Optional[Spec] = None

    def __repr__(self) -> str:
        counts = self.manifest["status"].value_counts().to_dict()
        states = ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))
        return f"<bearing_rotor dataset {self.path}: {len(self.manifest)} cases ({states})>"

    def __len__(self) -> int:
        return len(self.manifest)

    @property
    def case_ids(self) -> List[str]:
        """The ids of the cases that are done (their files exist), in order."""
        return self.manifest.loc[self.manifest["status"] == "done", "case_id"].tolist()

    def case_path(self, case_id: str) -> str:
        """The path of a case's Parquet file."""
        return os.path.join(self.path, _manifest.CASES, f"{case_id}.parquet")

    def _row(self, case_id: str):
        rows = self.manifest.index[self.manifest["case_id"] == case_id]
        if len(rows) == 0:
            raise KeyError(f"{case_id!r} is not a case of this dataset ({len(self.manifest)} cases, "
                           f"{self.manifest['case_id'].iloc[0]} ... {self.manifest['case_id'].iloc[-1]})")
        return self.manifest.loc[rows[0]]

    def load(self, case_id: str, columns: Optional[Sequence[str]] = None):
        """A case's signals as a pandas DataFrame: ``time`` [s] and the
        outputs (or ``columns``), float64, exactly as simulated.

        Raises:
            KeyError: no such case, or the case is not done (the message
                gives its status and error).
        """
        import pyarrow.parquet as pq

        row = self._row(case_id)
        if row["status"] != "done":
            why = f": {row['error']}" if isinstance(row["error"], str) and row["error"] else ""
            raise KeyError(f"{case_id} has no signals: its status is {row['status']}{why}")
        return pq.read_table(self.case_path(case_id), columns=list(columns) if columns else None).to_pandas()

    def metadata(self, case_id: str) -> Dict[str, str]:
        """A case file's key-value metadata: ``bearing_rotor.scenario`` (the
        case's scenario JSON), ``bearing_rotor.guid``, ``bearing_rotor.version``."""
        import pyarrow.parquet as pq

        meta = pq.read_schema(self.case_path(case_id)).metadata or {}
        return {k.decode(): v.decode() for k, v in meta.items() if k.decode().startswith("bearing_rotor.")}

    def sweep(self) -> Spec:
        """The sweep as a checked :class:`bearing_rotor._sweep.spec.Spec`."""
        if self._spec is None:
            self._spec = Spec(self.spec, origin=self.info.get("sweep_file"))
        return self._spec

    def scenario(self, case_id: str) -> Dict[str, Any]:
        """A case's scenario, rebuilt from the sweep file: the base with the
        case's swept values (checked against the manifest's), the scenario
        its worker ran. ValueError if the manifest disagrees."""
        spec = self.sweep()
        i = spec.index(case_id)
        row = self._row(case_id)
        values = spec.values(i)
        for name, value in values.items():
            if float(row[name]) != float(value):
                raise ValueError(f"{case_id}: {name} is {row[name]!r} in the manifest but {value!r} in the sweep's expansion")
        return spec.scenario(i, values)


def open(path: Union[str, os.PathLike[str]]) -> Dataset:  # noqa: A001 -- the module's reader
    """Opens a dataset folder made by :mod:`bearing_rotor.sweep` (see
    :class:`Dataset`). FileNotFoundError for a folder that is no dataset."""
    return Dataset(path)
