"""A scenario argument (a dict of the CLI's schema, or a path to a JSON file)
as the JSON text the native layer parses with the CLI's checks."""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from typing import Any, Optional, Tuple, Union

import numpy as np

from . import _native

ScenarioLike = Union[Mapping, str, "os.PathLike[str]"]


def _field(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def jsonable(value: Any, path: str = "") -> Any:
    """`value` with numpy scalars and arrays turned into Python numbers and
    lists; anything else that JSON cannot hold raises TypeError naming its
    field path (``parameters.rotor.mass``, ``inputs.time[3]``), a NaN or an
    infinity ValueError."""
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        x = float(value)
        if not math.isfinite(x):
            raise ValueError(f"{path or 'scenario'}: must be a finite number, got {x}")
        return x
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "biuf":
            raise TypeError(
                f"{path or 'scenario'}: a numpy array of dtype {value.dtype} is not JSON-serializable"
            )
        return [jsonable(v, f"{path}[{i}]") for i, v in enumerate(value.tolist())]
    if isinstance(value, Mapping):
        out = {}
        for key, item in value.items():
            if not isinstance(key, str):
                raise TypeError(
                    f"{path or 'scenario'}: key {key!r} is a {type(key).__name__}; keys must be str"
                )
            out[key] = jsonable(item, _field(path, key))
        return out
    if isinstance(value, (list, tuple)):
        return [jsonable(v, f"{path}[{i}]") for i, v in enumerate(value)]
    raise TypeError(
        f"{path or 'scenario'}: a {type(value).__name__} is not JSON-serializable "
        "(use numbers, strings, lists and dicts)"
    )


def source(scenario: Any, argument: str = "scenario") -> Tuple[str, Optional[str]]:
    """(JSON text, origin): a dict serialized here; a path read by the native
    layer (its errors are the CLI's, `origin` prefixes the scenario errors
    with the file name as the CLI does)."""
    if isinstance(scenario, Mapping):
        return json.dumps(jsonable(scenario), allow_nan=False), None
    if isinstance(scenario, (str, os.PathLike)):
        path = os.fspath(scenario)
        if isinstance(path, bytes):
            path = os.fsdecode(path)
        return _native.read_scenario_file(path=path), path
    raise TypeError(
        f"{argument} must be a dict (the scenario file's schema) or a path to a "
        f"scenario JSON file, got {type(scenario).__name__}"
    )
