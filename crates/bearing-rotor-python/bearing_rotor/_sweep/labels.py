"""The labels of a case, derived from its parameter values (at t = 0).

* ``defect``: ``none`` (every depth 0), ``outer``, ``inner`` or ``ball``
  (exactly one of the six defect slots ``bearing{1,2}.{outer,inner,ball}.depth``
  > 0), or ``several`` (two or more);
* ``bearing``: ``"1"``, ``"2"``, ``"both"`` or ``"none"`` -- which bearings
  carry a defect;
* ``depth``: the defect depth [m], the largest if several (0 for none);
* ``unbalance_ratio``: the unbalance force over the static load,
  ``m_u e_u w^2 / |m_s g + F_ext|`` (``unbalance.mass`` x
  ``unbalance.eccentricity`` x ``shaft.speed``^2 over the norm of
  ``rotor.mass`` x (``gravity.x``, ``gravity.y``) + (``load.Fx``,
  ``load.Fy``), plus a gear mesh's mean force); infinite when there is
  unbalance and no static load, NaN when there is neither;
* ``load``: ``unbalance-dominant`` when the ratio is above 1 (the load
  zone turns with the shaft), else ``external-load-dominant`` when
  ``|F_ext| > m_s |g|``, else ``weight-dominant``; ``unloaded`` when the
  ratio is NaN. The threshold 1 is where the rotating force equals the
  fixed one: below it the resultant always points within 90 degrees of the
  static load (the load zone wobbles about a fixed centre), above it the
  resultant turns through every angle once per revolution.

Inputs that follow a time table (run-ups) are labelled by their values at
t = 0.
"""

from __future__ import annotations

import math
from typing import Any, Dict, Mapping, Optional, Sequence, Union

Number = Union[int, float]

SLOTS = tuple((bearing, part) for bearing in (1, 2) for part in ("outer", "inner", "ball"))

#: The label columns, in manifest order.
COLUMNS = ("defect", "bearing", "depth", "load", "unbalance_ratio")

#: The threshold of unbalance_ratio above which a load is unbalance-dominant.
RATIO_THRESHOLD = 1.0


def labels(values: Mapping[str, Number], gear_mesh: Optional[Mapping[str, Any]] = None) -> Dict[str, Any]:
    """The labels (module docstring) of a case whose every parameter and input
    value at t = 0 is in ``values`` (``Result.parameters``); ``gear_mesh``
    the scenario's ``gear_mesh`` object, if any (its mean force is a static
    load)."""
    active = [(b, part, float(values[f"bearing{b}.{part}.depth"])) for b, part in SLOTS
              if float(values.get(f"bearing{b}.{part}.depth", 0.0)) > 0]
    if not active:
        defect, bearing, depth = "none", "none", 0.0
    else:
        defect = active[0][1] if len(active) == 1 else "several"
        bearings = sorted({b for b, _, _ in active})
        bearing = str(bearings[0]) if len(bearings) == 1 else "both"
        depth = max(d for _, _, d in active)
    mean: Sequence[float] = (0.0, 0.0)
    if gear_mesh:
        mean = tuple(float(x) for x in (gear_mesh.get("mean") or (0.0, 0.0)))
    mass = float(values["rotor.mass"])
    gx, gy = float(values["gravity.x"]), float(values["gravity.y"])
    fx, fy = float(values["load.Fx"]) + mean[0], float(values["load.Fy"]) + mean[1]
    static = math.hypot(mass * gx + fx, mass * gy + fy)
    speed = float(values["shaft.speed"])
    unbalance = float(values["unbalance.mass"]) * float(values["unbalance.eccentricity"]) * speed * speed
    if static > 0:
        ratio = unbalance / static
    else:
        ratio = math.inf if unbalance > 0 else math.nan
    if math.isnan(ratio):
        load = "unloaded"
    elif ratio > RATIO_THRESHOLD:
        load = "unbalance-dominant"
    elif math.hypot(fx, fy) > mass * math.hypot(gx, gy):
        load = "external-load-dominant"
    else:
        load = "weight-dominant"
    return {"defect": defect, "bearing": bearing, "depth": depth, "load": load, "unbalance_ratio": ratio}
