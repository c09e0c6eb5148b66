"""The characteristic bearing frequencies: :func:`frequencies` (re-exported
by :mod:`bearing_rotor`)."""

from __future__ import annotations

from typing import Dict, Optional

from . import _native, _scenario
from ._scenario import ScenarioLike


def frequencies(
    scenario: Optional[ScenarioLike] = None,
    *,
    balls: Optional[int] = None,
    ball_diameter: Optional[float] = None,
    pitch_diameter: Optional[float] = None,
    contact_angle: Optional[float] = None,
    speed: Optional[float] = None,
    rpm: Optional[float] = None,
) -> Dict[str, float]:
    """The characteristic frequencies of a ball bearing [Hz].

    Either from a scenario (dict or path, as for :func:`simulate`): its
    bearings' geometry and its shaft speed (at t = 0 under a speed table),
    contact angle 0 -- the object ``bearing-rotor frequencies --json`` prints.
    Or, without a scenario, from the geometry and speed given -- the object
    ``bearing-rotor frequencies --balls ... --json`` prints:

    Arguments:
        balls: the number of balls (a whole number, at least 3).
        ball_diameter: the ball diameter d [m], below pitch_diameter.
        pitch_diameter: the pitch diameter D [m].
        contact_angle: the contact angle alpha [degrees] (default 0; angular-
            contact ball bearings and spherical roller bearings have one).
        speed: the shaft speed [rad/s], or
        rpm: the shaft speed [rpm].

    Returns:
        ``{"shaft_hz": f_s, "cage_hz": FTF, "bpfo_hz": ball pass outer race,
        "bpfi_hz": ball pass inner race, "bsf_hz": ball spin}``, all in Hz:
        FTF = f_s/2 (1 - d/D cos alpha), BPFO = n FTF, BPFI = n (f_s - FTF),
        BSF = D/(2d) f_s (1 - (d/D)^2 cos^2 alpha).

    Raises:
        ValueError: a missing or refused value (the message names the keyword
            and the value: ``balls=2: a bearing has at least 3 balls``); the
            scenario errors of :func:`simulate`.
        TypeError: a scenario and geometry together, speed and rpm together, or
            a value that is not a number.
    """
    geometry = {
        "balls": balls,
        "ball_diameter": ball_diameter,
        "pitch_diameter": pitch_diameter,
        "contact_angle": contact_angle,
        "speed": speed,
        "rpm": rpm,
    }
    if scenario is not None:
        given = [k for k, v in geometry.items() if v is not None]
        if given:
            raise TypeError(f"frequencies() takes a scenario or the geometry, not both (got {', '.join(given)})")
        text, origin = _scenario.source(scenario)
        return _native.scenario_frequencies(json=text, origin=origin)
    return _native.geometry_frequencies(**geometry)
