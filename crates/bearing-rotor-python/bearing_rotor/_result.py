"""The result of a simulation: the time column and the recorded outputs as
numpy arrays, with the parameters, solver statistics and scenario of the run."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Iterator, KeysView, Tuple, Union

import numpy as np

from . import _native


class Result:
    """A finished run of a scenario.

    * ``time`` -- the output times [s] (float64 array, one per output interval,
      t = 0 included);
    * ``result["resonator1.ay"]`` -- an output's samples (float64 array, in the
      variable's unit, see ``docs/reference/VARIABLES.md``); ``keys()``, ``in`` and
      ``outputs`` list the recorded outputs, ``len(result)`` is the number of
      samples;
    * ``parameters`` -- every parameter's value used, defaults included, and the
      inputs' values at t = 0 (int for Integer variables);
    * ``stats`` -- the integrator's work: accepted_steps, rejected_steps,
      derivative_evaluations, defect_entries, defect_exits, contact_switches,
      and wall_time_s, the run's wall time in Rust [s];
    * ``scenario`` (dict) and ``scenario_json`` (the exact text that was run),
      ``guid`` (the model's GUID, as in the FMU's modelDescription.xml);
    * ``to_pandas()``, ``to_parquet(path)``.
    """

    __slots__ = ("time", "_columns", "outputs", "parameters", "stats", "scenario_json", "guid")

    def __init__(self, native: Dict[str, Any], scenario_json: str):
        self.time: np.ndarray = native["time"]
        self.outputs: Tuple[str, ...] = tuple(native["outputs"])
        self._columns: Dict[str, np.ndarray] = dict(zip(self.outputs, native["columns"]))
        self.parameters: Dict[str, Union[int, float]] = native["parameters"]
        self.stats: Dict[str, Union[int, float]] = native["stats"]
        self.scenario_json: str = scenario_json
        self.guid: str = _native.GUID

    @property
    def scenario(self) -> Dict[str, Any]:
        """The scenario that was run, as a dict (parsed from ``scenario_json``)."""
        return json.loads(self.scenario_json)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._columns[name]
        except (KeyError, TypeError):
            hint = " (the time column is Result.time)" if name == "time" else ""
            raise KeyError(
                f"{name!r} is not an output of this result{hint}; its outputs are "
                + ", ".join(self.outputs)
            ) from None

    def keys(self) -> KeysView[str]:
        """The recorded outputs' names, in the order asked for."""
        return self._columns.keys()

    def __contains__(self, name: object) -> bool:
        return name in self._columns

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        """The number of samples (rows), t = 0 included."""
        return len(self.time)

    def __repr__(self) -> str:
        duration = float(self.time[-1]) if len(self.time) else 0.0
        return (
            f"<bearing_rotor.Result: {len(self)} samples over {duration:g} s, "
            f"{len(self.outputs)} outputs>"
        )

    def to_pandas(self):
        """A pandas DataFrame with a ``time`` column [s] and one column per
        output (needs pandas: ``pip install bearing-rotor[pandas]``)."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError(
                "Result.to_pandas() needs pandas: pip install bearing-rotor[pandas]"
            ) from e
        data = {"time": self.time}
        data.update(self._columns)
        return pd.DataFrame(data, columns=["time", *self.outputs])

    def to_parquet(self, path: Union[str, os.PathLike[str]]) -> None:
        """Writes the result as Apache Parquet, the format and metadata of
        ``bearing-rotor simulate -o FILE.parquet``: a ``time`` column [s] and one
        float64 column per output (snappy), the scenario JSON, the model's GUID
        and version in the key-value metadata (``bearing_rotor.scenario``,
        ``bearing_rotor.guid``, ``bearing_rotor.version``). Written to
        ``path + ".partial"`` and renamed, so a failed write leaves no file that
        looks complete."""
        columns = [np.ascontiguousarray(self._columns[n], dtype=np.float64) for n in self.outputs]
        _native.write_parquet(
            path=os.fspath(path),
            names=list(self.outputs),
            time=np.ascontiguousarray(self.time, dtype=np.float64),
            columns=columns,
            scenario_json=self.scenario_json,
        )
