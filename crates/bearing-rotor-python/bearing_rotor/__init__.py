"""bearing_rotor: an 8-degree-of-freedom rotor on two ball bearings with
localized raceway defects (the model of the BearingRotor FMU and the
``bearing-rotor`` command line), from Python.

* :func:`simulate` -- run a scenario (a dict of the scenario-file schema, or a
  path to a scenario JSON file) into numpy arrays: a :class:`Result`;
* :func:`simulate_many` -- run many scenarios on a pool of OS threads;
* :func:`frequencies` -- the characteristic bearing frequencies [Hz];
* :func:`diagnose` -- envelope diagnosis of a vibration signal (the CLI's
  ``diagnose --json`` report as a dict).

Scenarios name variables exactly as the FMU does (``docs/reference/VARIABLES.md``)::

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

from . import _native
from ._diagnose import diagnose
from ._frequencies import frequencies
from ._native import GUID, INPUTS, OUTPUTS, PARAMETERS, SimulationError
from ._result import Result
from ._simulate import simulate, simulate_many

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
