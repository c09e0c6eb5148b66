"""Simulating scenarios into numpy arrays: :func:`simulate` and
:func:`simulate_many` (re-exported by :mod:`bearing_rotor`)."""

from __future__ import annotations

import numbers
import os
import warnings
from collections.abc import Mapping
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

from . import _native, _scenario
from ._result import Result
from ._scenario import ScenarioLike


def _output_names(outputs: Optional[Iterable[str]]) -> Optional[List[str]]:
    if outputs is None:
        return None
    if isinstance(outputs, str):
        raise TypeError(f"outputs must be a list of output names, e.g. [{outputs!r}], not a str")
    names = list(outputs)
    for name in names:
        if not isinstance(name, str):
            raise TypeError(f"outputs: {name!r} is not a name (str)")
    return names


def _warn_overload(native: Dict[str, Any], prefix: str = "") -> None:
    if native.get("overload"):
        warnings.warn(f"{prefix}{native['overload']}", RuntimeWarning, stacklevel=3)


def simulate(scenario: ScenarioLike, outputs: Optional[Sequence[str]] = None) -> Result:
    """Simulates a scenario and returns its outputs as numpy arrays.

    Arguments:
        scenario: a dict of the scenario-file schema (``docs/guide/SCENARIOS.md``):
            ``parameters`` (variable name -> value, in the variable's unit:
            m, kg, N/m, rad, rad/s, ...; also the inputs' start values),
            ``stop_time`` [s] and ``output_interval`` [s] (required),
            optionally ``inputs`` (a time table: ``time`` [s] and columns of
            ``shaft.speed`` [rad/s], ``load.Fx``/``load.Fy`` [N]),
            ``gear_mesh`` (``teeth``, ``mean`` and ``ripple`` [N]) and
            ``description``; numpy scalars and arrays are accepted. Or a path
            (str or os.PathLike) to a scenario JSON file, exactly what
            ``bearing-rotor simulate`` reads.
        outputs: the output names to record (default: every output, in table
            order, ``bearing_rotor.OUTPUTS``), e.g. ``["resonator1.ay"]``
            (the sensor signal [m/s^2]).

    Returns:
        A :class:`Result`: ``result.time`` [s] (t = 0 and every
        ``output_interval`` up to ``stop_time``) and ``result[name]``, float64
        arrays bit-identical to the CLI's and the FMU's values; plus
        ``parameters``, ``stats`` (solver work and ``wall_time_s`` [s]),
        ``scenario`` and ``guid``.

    Raises:
        KeyError: an unknown or missing field or variable name, or a name in
            ``outputs`` that is not an output (the message lists the outputs).
        TypeError: a value of the wrong type (``parameters.bearing.ballCount``
            8.5), or a value JSON cannot hold (the message names its field).
        ValueError: a value out of range (``parameters.rotor.mass: ... must be
            > 0``), or a file that is not JSON.
        FileNotFoundError, OSError: the scenario file cannot be read.
        SimulationError: the integration failed (``.time`` [s], ``.reason``).

    The run happens in Rust with the GIL released; the output arrays are
    allocated once and handed to numpy without a copy. A bearing driven past
    the model's range gives a RuntimeWarning (the CLI's warning).
    """
    text, origin = _scenario.source(scenario)
    native = _native.simulate(json=text, origin=origin, outputs=_output_names(outputs))
    _warn_overload(native)
    return Result(native, text)


def _threads(threads: Optional[int]) -> int:
    if threads is None:
        return os.cpu_count() or 1
    if isinstance(threads, bool) or not isinstance(threads, numbers.Integral):
        raise TypeError(f"threads must be a whole number, got {threads!r}")
    if threads < 1:
        raise ValueError(f"threads must be at least 1, got {threads}")
    return int(threads)


def simulate_many(
    scenarios: Sequence[ScenarioLike],
    outputs: Optional[Sequence[str]] = None,
    threads: Optional[int] = None,
) -> List[Result]:
    """Simulates many scenarios on a pool of OS threads; the results in input order.

    Arguments:
        scenarios: a list of scenarios, each a dict or a path as for
            :func:`simulate` (times in s, speeds in rad/s, forces in N, lengths
            in m).
        outputs: the output names to record in every run (default: all).
        threads: how many OS threads run scenarios at once (default:
            ``os.cpu_count()``); each scenario runs on one thread.

    Returns:
        A list of :class:`Result`, ``results[i]`` of ``scenarios[i]``, each
        identical to ``simulate(scenarios[i], outputs)``.

    Every scenario is parsed and checked before any runs; a refused one
    raises as :func:`simulate` does, its message prefixed with its index
    (``scenarios[3]: parameters.rotor.mass: ...``). The GIL is released for the
    whole batch. If a run fails, the others still finish, then
    :class:`SimulationError` is raised for the first failed index (its message
    ``scenarios[i]: integration failed at t = ... s: ...``, with ``.index``,
    ``.time`` [s] and ``.reason``).
    """
    if isinstance(scenarios, (Mapping, str, os.PathLike)):
        raise TypeError("scenarios must be a list of scenarios; for one scenario use simulate()")
    sources: List[Tuple[str, Optional[str]]] = []
    for i, scenario in enumerate(scenarios):
        try:
            sources.append(_scenario.source(scenario, f"scenarios[{i}]"))
        except (TypeError, ValueError, KeyError, OSError) as e:
            message = e.args[0] if e.args else str(e)
            if not str(message).startswith(f"scenarios[{i}]"):
                message = f"scenarios[{i}]: {message}"
            raise type(e)(message) from None
    count = _threads(threads)
    natives = _native.simulate_many(scenarios=sources, outputs=_output_names(outputs), threads=count)
    results = []
    for i, (native, (text, _)) in enumerate(zip(natives, sources)):
        _warn_overload(native, f"scenarios[{i}]: ")
        results.append(Result(native, text))
    return results


