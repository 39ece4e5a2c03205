"""Type stubs of ortho3r (see the module docstring)."""
from typing import Any, Dict, List, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = Union[float, npt.ArrayLike]
__version__: str

def wt_label(wt: int) -> str: ...
def classify(d3: ArrayLike, d4: ArrayLike, r2: ArrayLike, alpha2: ArrayLike = ..., alpha3: ArrayLike = ..., r3: ArrayLike = ...) -> Dict[str, Any]: ...
def indices(d3: ArrayLike, d4: ArrayLike, r2: ArrayLike, alpha2: ArrayLike = ..., alpha3: ArrayLike = ..., r3: ArrayLike = ...) -> Dict[str, Any]: ...
def kinv(d3: ArrayLike, d4: ArrayLike, r2: ArrayLike) -> Dict[str, Any]: ...
def ik(
    d3: float, d4: float, r2: float, x: float, y: float, z: float,
    alpha2: float = ..., alpha3: float = ..., r3: float = ...
) -> Tuple[npt.NDArray[np.float64], List[Tuple[str, str, List[int]]]]: ...
def analysis(d3: float, d4: float, r2: float) -> Dict[str, Any]: ...
def solution_count(d3: float, d4: float, r2: float, rho: ArrayLike, z: ArrayLike) -> Any: ...
def map(
    index: str,
    r2: float,
    d3: Tuple[float, float] = ...,
    d4: Tuple[float, float] = ...,
    shape: Tuple[int, int] = ...,
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def circle(rho: float, z: float, radius: float, samples: int = ...) -> npt.NDArray[np.float64]: ...
def line(rho0: float, z0: float, rho1: float, z1: float, samples: int = ...) -> npt.NDArray[np.float64]: ...
def track_path(d3: float, d4: float, r2: float, points: npt.ArrayLike) -> Dict[str, Any]: ...
def design(
    maximize: Union[str, Sequence[str]] = ...,
    minimize: Union[str, Sequence[str]] = ...,
    wt: Union[str, Sequence[str]] = ...,
    cuspidal: str = ...,
    no_cavity: bool = ...,
    no_axial_void: bool = ...,
    min: Union[str, Sequence[str]] = ...,
    max: Union[str, Sequence[str]] = ...,
    task: str = ...,
    d3: Union[str, float, Tuple[float, float]] = ...,
    d4: Union[str, float, Tuple[float, float]] = ...,
    r2: Union[str, float, Tuple[float, float]] = ...,
    tolerance: Union[str, float] = ...,
) -> Dict[str, Any]: ...
