"""Envelope diagnosis of a vibration signal given as arrays: :func:`diagnose`
(re-exported by :mod:`bearing_rotor`). The arrays become the same record the
command line reads from a file; every value is checked in Rust, once."""

from __future__ import annotations

import numbers
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _native, _scenario
from ._scenario import ScenarioLike

ArrayLike = Union[npt.NDArray[Any], Sequence[float]]


def _samples(name: str, values: Any) -> npt.NDArray[np.float64]:
    """`values` as a contiguous 1-D float64 array (TypeError otherwise)."""
    try:
        array = np.asarray(values)
    except ValueError as e:  # a ragged list
        raise TypeError(f"{name} must be a 1-D array of numbers: {e}") from None
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be a 1-D array of real numbers, got dtype {array.dtype}")
    if array.ndim != 1:
        raise TypeError(f"{name} must be a 1-D array, got shape {array.shape}")
    return np.ascontiguousarray(array, dtype=np.float64)


def _optional_samples(name: str, values: Any) -> Optional[npt.NDArray[np.float64]]:
    return None if values is None else _samples(name, values)


def diagnose(
    signal: ArrayLike,
    sample_rate: float,
    *,
    scenario: Optional[ScenarioLike] = None,
    signal_name: str = "resonator1.ay",
    baseline: Optional[ArrayLike] = None,
    band: Optional[Tuple[float, float]] = None,
    start_time: float = 0.0,
    shaft_angle: Optional[ArrayLike] = None,
    orders: Optional[bool] = None,
    skip: Optional[float] = None,
    balls: Optional[int] = None,
    ball_diameter: Optional[float] = None,
    pitch_diameter: Optional[float] = None,
    contact_angle: Optional[float] = None,
    speed: Optional[Union[float, ArrayLike]] = None,
    rpm: Optional[float] = None,
    unit: Optional[str] = None,
) -> Dict[str, Any]:
    """Envelope diagnosis of a bearing vibration signal: the defect and the
    load, with the evidence (``docs/design/DIAGNOSIS.md``).

    Two kinds of signal:

    * simulated (``scenario`` given): the geometry and speed are the
      scenario's; the band energy is compared with the same scenario
      simulated without defects (unless ``baseline`` is given); the model's
      start-up transient is dropped unless ``skip`` says otherwise. A signal
      the scenario cannot have produced (another sample rate or duration, or
      a ``shaft_angle`` turning at another speed) is refused;
    * measured (no ``scenario``), e.g. a record loaded with
      ``scipy.io.loadmat``: ``balls``, ``ball_diameter``, ``pitch_diameter``
      and ``contact_angle`` give the bearing, ``speed``, ``rpm`` or
      ``shaft_angle`` the shaft's motion. There is no simulated baseline: the
      decision rests on the envelope evidence alone, or on a measured healthy
      ``baseline``. Nothing is dropped unless ``skip``.

    Arguments:
        signal: the samples, a 1-D array of real numbers (a list is accepted),
            e.g. an acceleration [m/s^2].
        sample_rate: samples per second [Hz].
        scenario: the scenario (dict or path) whose machine the signal comes
            from.
        signal_name: for a simulated signal, the output it is (default
            ``resonator1.ay``; the baseline simulates it); for a measured
            one, a name for the report.
        baseline: the same signal of the healthy machine, at the same sample
            rate and at least as long (a longer one is cut to the signal's
            length, so that both spectra have one resolution).
        band: ``(low_hz, high_hz)``, the band to demodulate [Hz].
        start_time: the time of the first sample [s] (reported only).
        shaft_angle: the shaft angle [rad] at each sample (a tachometer). For
            a simulated signal it switches on order tracking (the report of
            ``diagnose --orders --json``); for a measured one it gives the
            speed.
        orders: order tracking on or off (default: on for a simulated signal
            with ``shaft_angle``, off for a measured one).
        skip: seconds to drop from the start [s].
        balls: measured bearing: the number of balls.
        ball_diameter: measured bearing: the ball diameter [m].
        pitch_diameter: measured bearing: the pitch diameter [m].
        contact_angle: measured bearing: the contact angle [degrees], default 0.
        speed: measured bearing: the shaft speed [rad/s], a number (refined
            from the signal's shaft line when one stands out within 2 %) or
            one value per sample.
        rpm: measured bearing: a constant shaft speed [rpm], instead of speed.
        unit: the unit of the signal (default ``m/s^2``), carried with the
            record.

    Returns:
        The dict ``bearing-rotor diagnose ... --json`` prints (``--orders
        --json`` with order tracking).

    Raises:
        TypeError: neither a scenario nor the bearing geometry, or both; a
            measured signal without speed, rpm or shaft_angle; a signal that is
            not a 1-D array of real numbers; a value of the wrong type.
        ValueError: a refused value, named with its keyword (``speed=-5.0: is
            negative ...``, ``balls=2: ...``, ``shaft_angle: is NaN or infinite
            at sample 77``), an implausible speed (its fault frequencies beyond
            the band or below the resolution), a record too short for the
            decision, a bad band or skip, a signal that does not match its
            scenario.
        KeyError: ``signal_name`` is not an output of a simulated signal; the
            scenario errors of :func:`simulate`.

    Runs in Rust with the GIL released.
    """
    text, origin = (None, None) if scenario is None else _scenario.source(scenario)
    speed_value: Union[None, float, npt.NDArray[np.float64]]
    if speed is None:
        speed_value = None
    elif isinstance(speed, numbers.Real):
        speed_value = float(speed)  # checked in Rust
    else:
        speed_value = _samples("speed", speed)
    return _native.diagnose(
        signal=_samples("signal", signal),
        sample_rate=sample_rate,
        signal_name=signal_name,
        scenario_json=text,
        origin=origin,
        baseline=_optional_samples("baseline", baseline),
        band=band,
        start_time=start_time,
        shaft_angle=_optional_samples("shaft_angle", shaft_angle),
        skip=skip,
        orders=orders,
        balls=balls,
        ball_diameter=ball_diameter,
        pitch_diameter=pitch_diameter,
        contact_angle=contact_angle,
        speed=speed_value,
        rpm=rpm,
        unit=unit,
    )
