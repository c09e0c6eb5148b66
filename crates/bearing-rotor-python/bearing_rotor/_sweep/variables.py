"""The variable table as the installed package reports it.

The package exposes the names (``PARAMETERS``, ``INPUTS``, ``OUTPUTS``) but
not the start values or the types; :attr:`bearing_rotor.Result.parameters`
has both (every parameter and input at t = 0, ``int`` for Integer
variables). One run of two samples with no parameters set gives them
(about 1 ms), once per process.
"""

from __future__ import annotations

import functools
import types
from typing import Dict, FrozenSet, Mapping, Union

import bearing_rotor

Number = Union[int, float]


@functools.lru_cache(maxsize=1)
def _defaults() -> Dict[str, Number]:
    result = bearing_rotor.simulate({"stop_time": 1e-4, "output_interval": 1e-4}, outputs=["shaft.angle"])
    return dict(result.parameters)


def defaults() -> Mapping[str, Number]:
    """Every parameter's and input's start value (read-only mapping, table
    order: inputs first, then parameters), ``int`` for Integer variables."""
    return types.MappingProxyType(_defaults())


def integer_names() -> FrozenSet[str]:
    """The Integer variables (``bearing.ballCount``, ``bearing.slipSeed``,
    ``noise.seed``, ``solver.method`` in this model)."""
    return frozenset(name for name, value in _defaults().items() if isinstance(value, int))


def settable_names() -> FrozenSet[str]:
    """The names a sweep may set: the parameters and the inputs (a constant
    input value is the input's start value)."""
    return frozenset(bearing_rotor.PARAMETERS) | frozenset(bearing_rotor.INPUTS)
