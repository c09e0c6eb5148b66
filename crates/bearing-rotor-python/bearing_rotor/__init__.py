"""bearing_rotor: an 8-degree-of-freedom rotor on two ball bearings with
localized raceway defects (the model of the BearingRotor FMU and the
``bearing-rotor`` command line), from Python.

* :func:`simulate` -- run a scenario (a dict of the scenario-file schema, or a
  path to a scenario JSON file) into numpy arrays: a :class:`Result`;
* :func:`simulate_many` -- run many scenarios on a pool of OS threads;
* :func:`frequencies` -- the characteristic bearing frequencies [Hz];
* :func:`diagnose` -- envelope diagnosis of a vibration signal (the CLI's
  ``diagnose --json`` report as a dict).

Scenarios name variables exactly as the FMU does (``docs/VARIABLES.md``)::

    {"parameters": {"unbalance.mass": 0, "bearing1.outer.depth": 0.001},
     "stop_time": 2.0, "output_interval": 2e-5,
     "inputs": {"time": [0, 5], "shaft.speed": [20, 300]}}

Every run happens in Rust with the GIL released. A refused scenario raises
KeyError (unknown or missing name), TypeError (wrong type), ValueError (bad
value, bad JSON) or OSError (unreadable file) with the CLI's message, naming
the field; a failed integration raises :class:`SimulationError`.

Module constants: ``__version__``, ``GUID`` (the model's GUID), ``OUTPUTS``
(the output names, in table order), ``PARAMETERS`` (the parameter names),
``INPUTS`` (the input names).
"""

from __future__ import annotations

import math
import numbers
import os
import warnings
from collections.abc import Mapping
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native, _scenario
from ._native import GUID, INPUTS, OUTPUTS, PARAMETERS, SimulationError
from ._result import Result
from ._scenario import ScenarioLike

__version__: str = _native.__version__

__all__ = [
    "simulate",
    "simulate_many",
    "frequencies",
    "diagnose",
    "Result",
    "SimulationError",
    "GUID",
    "OUTPUTS",
    "PARAMETERS",
    "INPUTS",
    "__version__",
]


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
        scenario: a dict of the scenario-file schema (``docs/SCENARIOS.md``):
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
    native = _native.simulate(text, origin, _output_names(outputs))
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
    natives = _native.simulate_many(sources, _output_names(outputs), count)
    results = []
    for i, (native, (text, _)) in enumerate(zip(natives, sources)):
        _warn_overload(native, f"scenarios[{i}]: ")
        results.append(Result(native, text))
    return results


def _positive(name: str, value: Any) -> float:
    if value is None:
        raise ValueError(f"{name} is missing: without a scenario, give balls, ball_diameter, pitch_diameter and speed")
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {value!r}")
    x = float(value)
    if not (math.isfinite(x) and x > 0):
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return x


def frequencies(
    scenario: Optional[ScenarioLike] = None,
    *,
    balls: Optional[int] = None,
    ball_diameter: Optional[float] = None,
    pitch_diameter: Optional[float] = None,
    speed: Optional[float] = None,
) -> Dict[str, float]:
    """The characteristic frequencies of a ball bearing [Hz] (contact angle 0).

    Either from a scenario (dict or path, as for :func:`simulate`): its
    bearings' geometry and its shaft speed (at t = 0 under a speed table) --
    the object ``bearing-rotor frequencies --json`` prints. Or, without a
    scenario, from the geometry and speed given (all four required):

    Arguments:
        balls: the number of balls (a positive whole number).
        ball_diameter: the ball diameter d_b [m], below pitch_diameter.
        pitch_diameter: the pitch diameter D_b [m].
        speed: the shaft speed [rad/s].

    Returns:
        ``{"shaft_hz": f_s, "cage_hz": FTF, "bpfo_hz": ball pass outer race,
        "bpfi_hz": ball pass inner race, "bsf_hz": ball spin}``, all in Hz.

    Raises:
        ValueError: a missing or non-positive value, ball_diameter not below
            pitch_diameter; the scenario errors of :func:`simulate`.
        TypeError: a scenario and geometry together, or a non-number.
    """
    geometry = {"balls": balls, "ball_diameter": ball_diameter, "pitch_diameter": pitch_diameter, "speed": speed}
    if scenario is not None:
        given = [k for k, v in geometry.items() if v is not None]
        if given:
            raise TypeError(
                f"frequencies() takes a scenario or the geometry, not both (got {', '.join(given)})"
            )
        text, origin = _scenario.source(scenario)
        return _native.scenario_frequencies(text, origin)
    values = {k: _positive(k, v) for k, v in geometry.items()}
    if not float(values["balls"]).is_integer():
        raise ValueError(f"balls must be a whole number, got {balls!r}")
    if values["ball_diameter"] >= values["pitch_diameter"]:
        raise ValueError(
            f"ball_diameter ({ball_diameter!r} m) must be below pitch_diameter ({pitch_diameter!r} m)"
        )
    return _native.geometry_frequencies(
        int(values["balls"]), values["ball_diameter"], values["pitch_diameter"], values["speed"]
    )


def _samples(name: str, values: Any) -> np.ndarray:
    """A 1-D float64 array of real numbers (TypeError otherwise)."""
    try:
        array = np.asarray(values)
    except ValueError as e:  # a ragged list
        raise TypeError(f"{name} must be a 1-D array of numbers: {e}") from None
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be a 1-D array of real numbers, got dtype {array.dtype}")
    if array.ndim != 1:
        raise TypeError(f"{name} must be a 1-D array, got shape {array.shape}")
    return np.ascontiguousarray(array, dtype=np.float64)


def _finite(name: str, value: Any, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {value!r}")
    x = float(value)
    if not math.isfinite(x) or (positive and x <= 0):
        kind = "a positive finite" if positive else "a finite"
        raise ValueError(f"{name} must be {kind} number, got {value!r}")
    return x


def diagnose(
    signal: Union[np.ndarray, Sequence[float]],
    sample_rate: float,
    *,
    scenario: Optional[ScenarioLike] = None,
    signal_name: str = "resonator1.ay",
    baseline: Optional[Union[np.ndarray, Sequence[float]]] = None,
    band: Optional[Tuple[float, float]] = None,
    start_time: float = 0.0,
    shaft_angle: Optional[Union[np.ndarray, Sequence[float]]] = None,
    orders: Optional[bool] = None,
    skip: Optional[float] = None,
    balls: Optional[int] = None,
    ball_diameter: Optional[float] = None,
    pitch_diameter: Optional[float] = None,
    speed: Optional[Union[float, np.ndarray, Sequence[float]]] = None,
) -> Dict[str, Any]:
    """Envelope diagnosis of a bearing vibration signal: the defect (outer /
    inner / none) and the load (stationary / rotating), with the evidence.

    The band is chosen by the kurtogram (the ~14.8 kHz resonance of the
    model) unless ``band`` is given, then band-passed, demodulated, and the
    envelope spectrum's lines are labelled with the fault frequencies
    (``docs/diagnosis.md``).

    Two kinds of signal:

    * simulated (``scenario`` given): the geometry and speed are the
      scenario's; the band energy is compared with the same scenario
      simulated without defects (unless ``baseline`` is given); the model's
      start-up transient is dropped (ten times its slowest decay time, 0.11 s
      with Table 1) unless ``skip`` says otherwise;
    * measured (no ``scenario``): ``balls``, ``ball_diameter`` and
      ``pitch_diameter`` give the bearing, ``speed`` or ``shaft_angle`` the
      shaft's motion. There is no simulated baseline: the decision rests on
      the envelope evidence alone, or on a measured healthy ``baseline``.
      Nothing is dropped unless ``skip``.

    Arguments:
        signal: the samples, a 1-D array of real numbers (a list is accepted),
            e.g. an acceleration [m/s^2].
        sample_rate: samples per second [Hz] (for a result of
            ``output_interval`` dt: ``1 / dt``).
        scenario: the scenario (dict or path) whose machine the signal comes
            from.
        signal_name: for a simulated signal, the output it is (default
            ``resonator1.ay``; the baseline simulates it); for a measured
            one, a name for the report.
        baseline: the same signal of the healthy machine, at the same sample
            rate (1-D array).
        band: ``(low_hz, high_hz)``, the band to demodulate [Hz].
        start_time: the time of the first sample [s] (reported only).
        shaft_angle: the shaft angle [rad] at each sample (a tachometer; as
            long as ``signal``). For a simulated signal it switches on order
            tracking (the report of ``diagnose --orders --json``); for a
            measured one it gives the speed.
        orders: order tracking on or off (default: on for a simulated signal
            with ``shaft_angle``, off for a measured one).
        skip: seconds to drop from the start [s].
        balls: measured bearing: the number of balls.
        ball_diameter: measured bearing: the ball diameter [m].
        pitch_diameter: measured bearing: the pitch diameter [m].
        speed: measured bearing: the shaft speed [rad/s], a number or one
            value per sample.

    Returns:
        The dict ``bearing-rotor diagnose ... --json`` prints (``--orders
        --json`` with order tracking): band [Hz], labelled envelope-spectrum
        lines [Hz, or shaft orders], evidence, what was dropped and what the
        band energy was compared with, and the decision.

    Raises:
        TypeError: neither a scenario nor the bearing geometry; a measured
            signal without speed or shaft_angle; a signal that is not a 1-D
            array of real numbers.
        ValueError: a NaN or infinite sample (the message names its index), a
            non-positive sample rate, a bad geometry (named), a record too
            short for the decision (the message says how long it must be), a
            bad band or skip.
        KeyError: ``signal_name`` is not an output of a simulated signal; the
            scenario errors of :func:`simulate`.

    Runs in Rust with the GIL released.
    """
    if not isinstance(signal_name, str):
        raise TypeError(f"signal_name must be a name (str), got {signal_name!r}")
    geometry = (balls, ball_diameter, pitch_diameter)
    measured = any(g is not None for g in geometry) or speed is not None
    if scenario is not None and measured:
        raise TypeError(
            "give scenario= for a simulated signal, or balls=, ball_diameter=, "
            "pitch_diameter= and speed= (or shaft_angle=) for a measured one, not both"
        )
    if scenario is None:
        missing = [n for n, g in zip(("balls", "ball_diameter", "pitch_diameter"), geometry) if g is None]
        if missing:
            raise TypeError(
                "diagnose() needs scenario=... (a dict or a path) for a simulated signal, or the "
                f"bearing of a measured one: missing {', '.join(missing)}"
            )
        if isinstance(balls, bool) or not isinstance(balls, numbers.Integral):
            raise TypeError(f"balls must be an integer, got {balls!r}")
        geometry_values = (
            int(balls),
            _finite("ball_diameter", ball_diameter),
            _finite("pitch_diameter", pitch_diameter),
        )
    samples = _samples("signal", signal)
    rate = _finite("sample_rate", sample_rate, positive=True)
    start = _finite("start_time", start_time)
    base = None if baseline is None else _samples("baseline", baseline)
    angle = None if shaft_angle is None else _samples("shaft_angle", shaft_angle)
    band_hz = None
    if band is not None:
        try:
            low, high = band
        except (TypeError, ValueError):
            raise TypeError(f"band must be (low_hz, high_hz), got {band!r}") from None
        band_hz = (_finite("band[0]", low), _finite("band[1]", high))
    skip_s = None if skip is None else _finite("skip", skip)
    if orders is not None and not isinstance(orders, bool):
        raise TypeError(f"orders must be True or False, got {orders!r}")
    if scenario is None:
        speed_value = None
        if speed is not None:
            if isinstance(speed, numbers.Real) and not isinstance(speed, bool):
                speed_value = _finite("speed", speed)
            else:
                speed_value = _samples("speed", speed)
        return _native.diagnose(
            samples, rate, None, None, signal_name, base, band_hz, start, angle, skip_s,
            orders, geometry_values, speed_value,
        )
    text, origin = _scenario.source(scenario)
    return _native.diagnose(
        samples, rate, text, origin, signal_name, base, band_hz, start, angle, skip_s, orders,
        None, None,
    )
