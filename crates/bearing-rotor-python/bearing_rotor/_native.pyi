"""Type stubs of the extension module bearing_rotor._native (crates/bearing-rotor-python/src/*.rs).
Use the functions of `bearing_rotor`; these take scenarios as JSON text."""

from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
GUID: str
OUTPUTS: Tuple[str, ...]
PARAMETERS: Tuple[str, ...]
INPUTS: Tuple[str, ...]

class SimulationError(RuntimeError):
    """The integration of a scenario failed."""

    time: float
    """The last good time [s]."""
    reason: str
    index: Optional[int]
    """The position of the failed scenario in `simulate_many`, else None."""

def read_scenario_file(*, path: Union[str, PathLike[str]]) -> str: ...
def check_scenario(*, json: str, origin: Optional[str] = None) -> int: ...
def simulate(
    *, json: str, origin: Optional[str] = None, outputs: Optional[List[str]] = None
) -> Dict[str, Any]: ...
def simulate_many(
    *,
    scenarios: Sequence[Tuple[str, Optional[str]]],
    outputs: Optional[List[str]] = None,
    threads: int = 1,
) -> List[Dict[str, Any]]: ...
def write_parquet(
    *,
    path: Union[str, PathLike[str]],
    names: List[str],
    time: npt.NDArray[np.float64],
    columns: List[npt.NDArray[np.float64]],
    scenario_json: str,
) -> None: ...
def scenario_frequencies(*, json: str, origin: Optional[str] = None) -> Dict[str, float]: ...
def geometry_frequencies(
    *,
    balls: Optional[float],
    ball_diameter: Optional[float],
    pitch_diameter: Optional[float],
    contact_angle: Optional[float] = None,
    speed: Optional[float] = None,
    rpm: Optional[float] = None,
) -> Dict[str, float]: ...
def diagnose(
    *,
    signal: npt.NDArray[np.float64],
    sample_rate: float,
    signal_name: str,
    scenario_json: Optional[str] = None,
    origin: Optional[str] = None,
    baseline: Optional[npt.NDArray[np.float64]] = None,
    band: Optional[Tuple[float, float]] = None,
    start_time: float = 0.0,
    shaft_angle: Optional[npt.NDArray[np.float64]] = None,
    skip: Optional[float] = None,
    orders: Optional[bool] = None,
    balls: Optional[float] = None,
    ball_diameter: Optional[float] = None,
    pitch_diameter: Optional[float] = None,
    contact_angle: Optional[float] = None,
    speed: Optional[Union[float, npt.NDArray[np.float64]]] = None,
    rpm: Optional[float] = None,
    unit: Optional[str] = None,
) -> Dict[str, Any]: ...
def _panic_for_test(*, in_worker: bool = False) -> None:
    """Panics on purpose (exists for the test suite): a PanicException,
    never an aborted interpreter."""
