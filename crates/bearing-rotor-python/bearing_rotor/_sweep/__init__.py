"""The parts of :mod:`bearing_rotor.sweep`, :mod:`bearing_rotor.dataset` and
:mod:`bearing_rotor.score` (use those modules; these are their insides):

* :mod:`.variables` -- the variable table as the package reports it (start
  values, which variables are Integer);
* :mod:`.spec` -- the sweep file: checks, the canonical hash, the cases;
* :mod:`.labels` -- the labels of a case (defect, bearing, depth, load);
* :mod:`.manifest` -- the manifest table and dataset.json;
* :mod:`.cluster` -- the Dask client (an embedded LocalCluster or a running
  scheduler) and the loop that keeps a window of tasks in flight;
* :mod:`.tasks` -- what runs on the workers: one case, one diagnosis.
"""

import importlib

#: What the sweep tools need beyond numpy (the package's "sweep" extra).
EXTRA = "pip install 'bearing-rotor[sweep]' (dask[distributed], pandas, pyarrow, tqdm, matplotlib)"


def require(*modules: str) -> None:
    """Imports ``modules`` or raises ImportError saying what to install."""
    for name in modules:
        try:
            importlib.import_module(name)
        except ImportError as e:
            raise ImportError(f"{name} is missing ({e}): {EXTRA}") from None
