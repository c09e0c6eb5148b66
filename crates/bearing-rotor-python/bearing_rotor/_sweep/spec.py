"""The sweep file: its checks, its canonical hash and its cases.

A sweep file is a JSON object::

    {"description": "free text",
     "base": {"parameters": {"unbalance.mass": 0}, "stop_time": 1.0, "output_interval": 2e-5},
     "grid": {"shaft.speed": [20, 100, 500], "bearing1.outer.depth": [0, 1e-4, 1e-3]},
     "random": {"draws": 2, "seed": 7,
                "parameters": {"load.Fy": {"uniform": [-50, 0]}, "noise.seed": {"integers": [1, 1000000]}}},
     "outputs": ["resonator1.ay", "resonator2.ay", "shaft.angle"]}

* ``base`` (required): a scenario as ``bearing_rotor.simulate`` takes it;
  it must pass the package's checks on its own. Unlike a scenario, a sweep
  base is healthy by default: every defect depth the base does not set
  (``bearing{1,2}.{outer,inner,ball}.depth``) is 0, not the variable
  table's start value (whose 1 mm outer defect on bearing 1 would label
  every case with another defect "several").
* ``grid`` (optional): name -> non-empty list of values; the cases are the
  cartesian product. Or a list of such objects: the union of their
  products, in list order (as scikit-learn's ParameterGrid). A value
  repeated in a list gives replicates, each with its own random draws.
* ``random`` (optional): ``draws`` cases per grid point, each with the
  listed variables drawn from ``uniform [lo, hi]``, ``loguniform [lo, hi]``
  (0 < lo < hi), ``integers [lo, hi]`` (inclusive) or ``choice [v, ...]``,
  by ``numpy.random.Generator(PCG64(SeedSequence([seed, case_index])))``:
  a case's values depend on the sweep file and its index only.
* ``outputs`` (optional): the outputs to record, default every output.

Order, fixed by the canonical form (so that equal hashes mean equal cases):
within a grid object the names are taken in sorted order, the last one
varying fastest; the grid point's ``draws`` cases follow each other; the
random variables are drawn in sorted name order. Case ``i`` is
``c{i:06d}`` (wider when there are a million cases or more).
"""

from __future__ import annotations

import bisect
import copy
import hashlib
import json
import math
import numbers
import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Dict, Iterator, List, Optional, Tuple, Union

import numpy as np

import bearing_rotor
from bearing_rotor import _native, _scenario

from . import variables

Number = Union[int, float]

TOP_FIELDS = ("description", "base", "grid", "random", "outputs")
#: The defect depths a sweep base sets to 0 unless it sets them itself.
DEFECT_DEPTHS = tuple(f"bearing{b}.{part}.depth" for b in (1, 2) for part in ("outer", "inner", "ball"))
RANDOM_FIELDS = ("draws", "seed", "parameters")
DISTRIBUTIONS = ("uniform", "loguniform", "integers", "choice")


class SpecError(ValueError):
    """A sweep file (or its use) refused before anything runs; the message
    names the field, e.g. ``grid.shaft.speed: must be a non-empty list of
    numbers``."""


def _is_number(x: Any) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, bool) and math.isfinite(float(x))


def _is_integer(x: Any) -> bool:
    return isinstance(x, numbers.Integral) and not isinstance(x, bool)


def _reject_duplicate_keys(pairs: List[Tuple[str, Any]]) -> Dict[str, Any]:
    out: Dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise SpecError(f"{key}: given twice in one object")
        out[key] = value
    return out


def _reject_constant(name: str) -> None:
    raise SpecError(f"{name} is not valid JSON (write numbers as numbers)")


def canonical_json(value: Any) -> str:
    """The canonical JSON text of a sweep file: keys sorted, no spaces, UTF-8
    text, no NaN. Its SHA-256 identifies a sweep (``dataset.json``)."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False)


def sha256(value: Any) -> str:
    """The hex SHA-256 of :func:`canonical_json` of ``value``."""
    return hashlib.sha256(canonical_json(value).encode("utf-8")).hexdigest()


@dataclass(frozen=True)
class Distribution:
    """One random variable of the ``random`` block: ``kind`` is uniform,
    loguniform, integers or choice; ``args`` its list from the file."""

    kind: str
    args: Tuple[Number, ...]

    def draw(self, rng: np.random.Generator) -> Number:
        """One value from ``rng`` (a Python int or float)."""
        if self.kind == "uniform":
            return float(rng.uniform(self.args[0], self.args[1]))
        if self.kind == "loguniform":
            return float(math.exp(rng.uniform(math.log(self.args[0]), math.log(self.args[1]))))
        if self.kind == "integers":
            return int(rng.integers(int(self.args[0]), int(self.args[1]), endpoint=True))
        return self.args[int(rng.integers(len(self.args)))]  # choice


@dataclass(frozen=True)
class SubGrid:
    """One grid object: sorted names and each name's values; ``size`` is
    the number of points of their product."""

    names: Tuple[str, ...]
    values: Tuple[Tuple[Number, ...], ...]

    @property
    def size(self) -> int:
        """Points of the product."""
        return math.prod(len(v) for v in self.values)

    def point(self, k: int) -> Dict[str, Number]:
        """The k-th point (the last name varies fastest)."""
        out: Dict[str, Number] = {}
        for name, values in zip(reversed(self.names), reversed(self.values)):
            k, r = divmod(k, len(values))
            out[name] = values[r]
        return {name: out[name] for name in self.names}


class Spec:
    """A checked sweep file. ``len(spec)`` cases; :meth:`values`,
    :meth:`scenario` and :meth:`case_id` of case ``i``; ``raw`` (the JSON
    object), ``sha256`` (of its canonical JSON), ``base``, ``grids``,
    ``draws``, ``seed``, ``distributions``, ``outputs``, ``swept`` (every
    name the sweep sets, sorted)."""

    def __init__(self, raw: Dict[str, Any], origin: Optional[str] = None):
        if not isinstance(raw, Mapping):
            raise SpecError("the sweep file must be a JSON object with base, grid, random, outputs")
        self.raw: Dict[str, Any] = raw
        self.origin: Optional[str] = origin
        self.sha256: str = sha256(raw)
        for key in raw:
            if key not in TOP_FIELDS:
                raise SpecError(f"{key}: unknown field (a sweep file has {', '.join(TOP_FIELDS)})")
        if "description" in raw and not isinstance(raw["description"], str):
            raise SpecError("description: must be a string")
        self.base: Dict[str, Any] = _check_base(raw.get("base"))
        table_inputs = set((self.base.get("inputs") or {}).keys()) - {"time"}
        self.grids: Tuple[SubGrid, ...] = _check_grid(raw.get("grid"), table_inputs) if "grid" in raw else (SubGrid((), ()),)
        grid_names = {name for g in self.grids for name in g.names}
        self.draws, self.seed, self.distributions = _check_random(raw["random"], grid_names, table_inputs) if "random" in raw else (1, 0, ())
        self.outputs: Tuple[str, ...] = _check_outputs(raw["outputs"]) if "outputs" in raw else tuple(bearing_rotor.OUTPUTS)
        self.swept: Tuple[str, ...] = tuple(sorted(grid_names | {name for name, _ in self.distributions}))
        self._offsets: List[int] = []
        total = 0
        for g in self.grids:
            self._offsets.append(total)
            total += g.size
        self.grid_points: int = total
        self._count: int = total * self.draws
        self._width: int = max(6, len(str(max(self._count - 1, 0))))

    def __len__(self) -> int:
        return self._count

    def __repr__(self) -> str:
        return f"<bearing_rotor sweep {self.sha256[:12]}: {len(self)} cases, {len(self.swept)} swept variables>"

    def case_id(self, i: int) -> str:
        """The case's id: ``c`` and the zero-padded index."""
        return f"c{i:0{self._width}d}"

    def index(self, case_id: str) -> int:
        """The index of a case id (ValueError for an id of no case)."""
        if not (isinstance(case_id, str) and case_id.startswith("c") and case_id[1:].isdigit()):
            raise ValueError(f"{case_id!r} is not a case id (c000123)")
        i = int(case_id[1:])
        if not 0 <= i < len(self) or self.case_id(i) != case_id:
            raise ValueError(f"{case_id!r} is not a case of this sweep ({len(self)} cases)")
        return i

    def values(self, i: int) -> Dict[str, Number]:
        """The swept values of case ``i``, by sorted name: its grid point's
        and its random draws."""
        if not 0 <= i < len(self):
            raise IndexError(f"case {i} of {len(self)}")
        g, _ = divmod(i, self.draws)
        s = bisect.bisect_right(self._offsets, g) - 1
        out = self.grids[s].point(g - self._offsets[s])
        if self.distributions:
            rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([self.seed, i])))
            for name, dist in self.distributions:
                out[name] = dist.draw(rng)
        return {name: out[name] for name in sorted(out)}

    def scenario(self, i: int, values: Optional[Mapping[str, Number]] = None) -> Dict[str, Any]:
        """The scenario of case ``i``: ``base`` with the case's values set in
        its ``parameters`` (``values`` instead of :meth:`values` when given)
        and a description naming the case and the sweep."""
        scenario = copy.deepcopy(self.base)
        parameters = dict(scenario.get("parameters") or {})
        parameters.update(self.values(i) if values is None else values)
        scenario["parameters"] = parameters
        text = f"case {self.case_id(i)} of bearing_rotor.sweep {self.sha256[:16]}"
        if self.base.get("description"):
            text += f"; {self.base['description']}"
        scenario["description"] = text
        return scenario

    def scenario_json(self, i: int) -> str:
        """The scenario of case ``i`` as the JSON text simulate() runs."""
        return _scenario.source(self.scenario(i))[0]

    def case_ids(self) -> Iterator[str]:
        """Every case id, in index order."""
        return (self.case_id(i) for i in range(len(self)))

    def describe(self) -> str:
        """One line: cases, grid points, draws."""
        parts = [f"{len(self)} cases"]
        if self.grid_points > 1 or len(self.grids) > 1:
            blocks = f" in {len(self.grids)} grid blocks" if len(self.grids) > 1 else ""
            parts.append(f"{self.grid_points} grid points{blocks}")
        if self.distributions:
            parts.append(f"{self.draws} random draw{'s' if self.draws != 1 else ''} each")
        return " = ".join(parts[:1]) + (" (" + " x ".join(parts[1:]) + ")" if parts[1:] else "")


def _check_base(base: Any) -> Dict[str, Any]:
    if base is None:
        raise SpecError("base: missing (the scenario every case starts from: parameters, stop_time, output_interval, ...)")
    if not isinstance(base, Mapping):
        raise SpecError("base: must be an object (a scenario, as bearing_rotor.simulate takes it)")
    try:
        _native.check_scenario(json=_scenario.source(base)[0])
    except (KeyError, TypeError, ValueError) as e:
        message = e.args[0] if e.args else str(e)
        raise SpecError(f"base: {message}") from None
    healthy = dict(base)
    parameters = dict(healthy.get("parameters") or {})
    for name in DEFECT_DEPTHS:
        parameters.setdefault(name, 0.0)
    healthy["parameters"] = parameters
    return healthy


def _check_name(field: str, name: Any) -> str:
    if name not in variables.settable_names():
        if name in bearing_rotor.OUTPUTS:
            raise SpecError(f"{field}: is an output and cannot be set (a sweep sets parameters and inputs)")
        raise SpecError(f"{field}: unknown variable name (a sweep sets the parameters and inputs: "
                        "bearing_rotor.PARAMETERS, bearing_rotor.INPUTS, docs/reference/VARIABLES.md)")
    return name


def _check_value(field: str, name: str, x: Any) -> Number:
    if name in variables.integer_names():
        if not _is_integer(x):
            raise SpecError(f"{field}: {name} is an Integer variable: needs an integer, got {json.dumps(x)}")
        return int(x)
    if not _is_number(x):
        raise SpecError(f"{field}: must be a finite number, got {json.dumps(x)}")
    return x


def _check_table_conflict(field: str, name: str, table_inputs: set) -> None:
    if name in table_inputs:
        raise SpecError(f"{field}: the base's inputs table sets {name} over time; "
                        "a sweep cannot also set it (drop the column from base.inputs)")


def _check_grid(grid: Any, table_inputs: set) -> Tuple[SubGrid, ...]:
    if isinstance(grid, Mapping):
        return (_check_subgrid("grid", grid, table_inputs),)
    if isinstance(grid, list):
        if not grid:
            raise SpecError("grid: an empty list (leave grid out for a single grid point)")
        return tuple(_check_subgrid(f"grid[{k}]", g, table_inputs) for k, g in enumerate(grid))
    raise SpecError("grid: must be an object of variable name -> list of values, or a list of such objects")


def _check_subgrid(field: str, grid: Any, table_inputs: set) -> SubGrid:
    if not isinstance(grid, Mapping):
        raise SpecError(f"{field}: must be an object of variable name -> list of values")
    if not grid:
        raise SpecError(f"{field}: names no variable (leave grid out for a single grid point)")
    names, values = [], []
    for name in sorted(grid):
        item = f"{field}.{name}"
        _check_name(item, name)
        _check_table_conflict(item, name, table_inputs)
        listed = grid[name]
        kind = "integers" if name in variables.integer_names() else "numbers"
        if not isinstance(listed, list) or not listed:
            raise SpecError(f"{item}: must be a non-empty list of {kind}")
        names.append(name)
        values.append(tuple(_check_value(f"{item}[{k}]", name, x) for k, x in enumerate(listed)))
    return SubGrid(tuple(names), tuple(values))


def _check_random(block: Any, grid_names: set, table_inputs: set) -> Tuple[int, int, Tuple[Tuple[str, Distribution], ...]]:
    if not isinstance(block, Mapping):
        raise SpecError("random: must be an object with draws, seed and parameters")
    for key in block:
        if key not in RANDOM_FIELDS:
            raise SpecError(f"random.{key}: unknown field (random has {', '.join(RANDOM_FIELDS)})")
    draws = block.get("draws")
    if draws is None:
        raise SpecError("random.draws: missing (the number of cases drawn per grid point)")
    if not _is_integer(draws) or draws < 1:
        raise SpecError(f"random.draws: must be a whole number >= 1, got {json.dumps(draws)}")
    seed = block.get("seed", 0)
    if not _is_integer(seed) or seed < 0:
        raise SpecError(f"random.seed: must be a whole number >= 0, got {json.dumps(seed)}")
    parameters = block.get("parameters")
    if not isinstance(parameters, Mapping) or not parameters:
        raise SpecError("random.parameters: must name at least one variable, e.g. "
                        '{"load.Fy": {"uniform": [-50, 0]}}')
    out = []
    for name in sorted(parameters):
        field = f"random.parameters.{name}"
        _check_name(field, name)
        if name in grid_names:
            raise SpecError(f"{field}: also in grid; a name is either swept on the grid or drawn")
        _check_table_conflict(field, name, table_inputs)
        out.append((name, _check_distribution(field, name, parameters[name])))
    return int(draws), int(seed), tuple(out)


def _check_distribution(field: str, name: str, spec: Any) -> Distribution:
    if not isinstance(spec, Mapping) or len(spec) != 1:
        raise SpecError(f'{field}: must be one distribution, e.g. {{"uniform": [low, high]}} '
                        f"({', '.join(DISTRIBUTIONS)})")
    (kind, args), = spec.items()
    item = f"{field}.{kind}"
    if kind not in DISTRIBUTIONS:
        raise SpecError(f"{item}: unknown distribution ({', '.join(DISTRIBUTIONS)})")
    integer = name in variables.integer_names()
    if kind in ("uniform", "loguniform") and integer:
        raise SpecError(f"{item}: {name} is an Integer variable: draw it with integers or choice")
    if kind == "choice":
        if not isinstance(args, list) or not args:
            raise SpecError(f"{item}: needs a non-empty list of {'integers' if integer else 'numbers'}")
        return Distribution(kind, tuple(_check_value(f"{item}[{k}]", name, x) for k, x in enumerate(args)))
    pair = isinstance(args, list) and len(args) == 2
    if kind == "integers":
        if not (pair and all(_is_integer(x) for x in args) and args[0] <= args[1]):
            raise SpecError(f"{item}: needs [low, high] of integers with low <= high (both included)")
        return Distribution(kind, (int(args[0]), int(args[1])))
    if not (pair and all(_is_number(x) for x in args) and args[0] < args[1]):
        raise SpecError(f"{item}: needs [low, high] with low < high")
    if kind == "loguniform" and not args[0] > 0:
        raise SpecError(f"{item}: needs [low, high] with 0 < low < high")
    return Distribution(kind, (args[0], args[1]))


def _check_outputs(outputs: Any) -> Tuple[str, ...]:
    if not isinstance(outputs, list) or not outputs:
        raise SpecError("outputs: must be a non-empty list of output names (or left out for every output)")
    seen = []
    for k, name in enumerate(outputs):
        if name not in bearing_rotor.OUTPUTS:
            raise SpecError(f"outputs[{k}]: {json.dumps(name)} is not an output "
                            f"(the outputs are {', '.join(bearing_rotor.OUTPUTS)})")
        if name in seen:
            raise SpecError(f"outputs[{k}]: {name} is listed twice")
        seen.append(name)
    return tuple(seen)


SpecLike = Union[Spec, Mapping, str, "os.PathLike[str]"]


def load(spec: SpecLike) -> Spec:
    """A checked :class:`Spec` from a Spec, a dict of the sweep file's schema
    (numpy values accepted) or a path to a sweep JSON file.

    Raises:
        SpecError: the file cannot be read, is not JSON, or breaks a rule;
            the message names the field (and the file).
    """
    if isinstance(spec, Spec):
        return spec
    if isinstance(spec, Mapping):
        try:
            raw = _scenario.jsonable(spec)
        except (TypeError, ValueError) as e:
            raise SpecError(str(e.args[0] if e.args else e)) from None
        return Spec(raw)
    if isinstance(spec, (str, os.PathLike)):
        path = os.fspath(spec)
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except (OSError, UnicodeDecodeError) as e:
            reason = e.strerror if isinstance(e, OSError) and e.strerror else str(e)
            raise SpecError(f"cannot read {path}: {reason}") from None
        try:
            raw = json.loads(text, object_pairs_hook=_reject_duplicate_keys, parse_constant=_reject_constant)
        except json.JSONDecodeError as e:
            raise SpecError(f"{path}: not valid JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
        except SpecError as e:
            raise SpecError(f"{path}: {e}") from None
        try:
            return Spec(raw, origin=path)
        except SpecError as e:
            raise SpecError(f"{path}: {e}") from None
    raise SpecError(f"a sweep is a dict (the sweep file's schema) or a path to a sweep JSON file, not {type(spec).__name__}")
