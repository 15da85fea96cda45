"""Types of the extension module `amdm._amdm` (python/src/); use the
package `amdm`, which wraps it."""

from typing import List, Optional, Tuple

__version__: str

class EngineError(Exception):
    """args: (kind, parameter or None, message); kind is input, limit,
    cancelled, proof, internal or engine."""

class CancelToken:
    def __init__(self) -> None: ...
    def cancel(self) -> None: ...
    @property
    def cancelled(self) -> bool: ...

class PresetBeam:
    def __init__(self, taper: str, alpha: Optional[str] = None, beta: Optional[str] = None) -> None: ...
    @property
    def taper(self) -> str: ...
    @property
    def beta(self) -> str: ...

class Vehicle:
    @staticmethod
    def parse(text: str, format: str = "toml", path: Optional[str] = None) -> "Vehicle": ...
    @staticmethod
    def read(path: str) -> "Vehicle": ...
    @property
    def name(self) -> Optional[str]: ...
    @property
    def units(self) -> str: ...
    @property
    def frequency_scale(self) -> str: ...

_Beam = PresetBeam | Vehicle

def solve(
    beam: _Beam,
    modes: int = 3,
    digits: int = 20,
    max_terms: Optional[int] = None,
    model: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    thrust_at: Optional[str] = None,
    load: Optional[str] = None,
    thrust: Optional[str] = None,
    thrust_pl2: Optional[str] = None,
    thrust_newtons: Optional[str] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> Tuple[str, List[Tuple[int, str, str, str, str]]]: ...
def critical(
    beam: _Beam,
    digits: int = 20,
    max_thrust: str = "100",
    modes: int = 3,
    max_terms: Optional[int] = None,
    model: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    thrust_at: Optional[str] = None,
    load: Optional[str] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> Tuple[str, Optional[Tuple[str, str]]]: ...
def sweep(
    beam: _Beam,
    thrust_from: str,
    thrust_to: str,
    steps: int,
    modes: int = 4,
    digits: int = 10,
    max_terms: Optional[int] = None,
    model: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    thrust_at: Optional[str] = None,
    load: Optional[str] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> str: ...
def mode_shape(
    beam: _Beam,
    mode: int = 1,
    samples: int = 101,
    digits: int = 16,
    terms: Optional[int] = None,
    max_terms: Optional[int] = None,
    model: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    thrust_at: Optional[str] = None,
    load: Optional[str] = None,
    thrust: Optional[str] = None,
    thrust_pl2: Optional[str] = None,
    thrust_newtons: Optional[str] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> str: ...
def modal(
    beam: _Beam,
    modes: int = 3,
    digits: int = 10,
    normalise: str = "nose",
    extra: List[Tuple[str, str]] = ...,
    listed: Optional[List[str]] = None,
    model: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    thrust_at: Optional[str] = None,
    load: Optional[str] = None,
    thrust: Optional[str] = None,
    thrust_pl2: Optional[str] = None,
    thrust_newtons: Optional[str] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> str: ...
def flight(
    vehicle: Vehicle,
    modes: int = 4,
    digits: int = 10,
    between: Optional[Tuple[str, str, int]] = None,
    max_terms: Optional[int] = None,
    margins: bool = False,
    max_thrust: str = "100",
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> str: ...
