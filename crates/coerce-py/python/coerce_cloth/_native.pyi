"""Type stubs of the Rust extension (`coerce-py`); the documented API is in `coerce_cloth`."""

from os import PathLike
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

class SolverError(RuntimeError):
    """A physics solve failed."""
    status: str
    iterations: Optional[int]
    residual: Optional[float]
    example: Optional[int]

def read_obj(path: str) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]:
    """An OBJ file's positions (n, 3) and triangles (f, 3)."""

class InextensibleResult:
    @property
    def r_star(self) -> npt.NDArray[np.float64]: ...
    @property
    def stats(self) -> Union[dict, list]: ...
    @property
    def multipliers(self) -> npt.NDArray[np.float64]: ...
    def vjp(self, g: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
    def jvp(self, dr_hat: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...

class InextensibilityLayer:
    def __init__(
        self,
        rest: npt.NDArray[np.float64],
        faces: npt.NDArray[np.int64],
        *,
        eps: float = 0.1,
        density: float = 1.0,
        tolerance: float = 1e-8,
        working_set: bool = True,
        active_set: bool = True,
        max_iterations: int = 80,
    ) -> None: ...
    @staticmethod
    def from_obj(
        path: str,
        *,
        eps: float = 0.1,
        density: float = 1.0,
        tolerance: float = 1e-8,
        working_set: bool = True,
        active_set: bool = True,
        max_iterations: int = 80,
    ) -> "InextensibilityLayer": ...
    @property
    def n_vertices(self) -> int: ...
    @property
    def edges(self) -> npt.NDArray[np.float64]: ...
    @property
    def edge_bounds(self) -> npt.NDArray[np.float64]: ...
    def forward(self, r_hat: npt.NDArray[np.float64]) -> InextensibleResult: ...

class QuasistaticResult:
    @property
    def r_star(self) -> npt.NDArray[np.float64]: ...
    @property
    def stats(self) -> Union[dict, list]: ...
    def vjp(
        self, g: npt.NDArray[np.float64]
    ) -> Tuple[npt.NDArray[np.float64], Any, npt.NDArray[np.float64]]: ...
    def jvp(
        self, dr_hat: npt.NDArray[np.float64], dmu: Optional[npt.NDArray[np.float64]] = None
    ) -> npt.NDArray[np.float64]: ...

class QuasistaticLayer:
    def __init__(
        self,
        rest: npt.NDArray[np.float64],
        faces: npt.NDArray[np.int64],
        *,
        density: float = 1.0,
        k_edge: Optional[float] = None,
        k_bend: Optional[float] = None,
        k_axial: Optional[float] = None,
        tolerance: float = 1e-10,
        solver: str = "auto",
        max_iterations: int = 200,
        preconditioner: str = "jacobi",
    ) -> None: ...
    @staticmethod
    def from_obj(
        path: str,
        *,
        density: float = 1.0,
        k_edge: Optional[float] = None,
        k_bend: Optional[float] = None,
        k_axial: Optional[float] = None,
        tolerance: float = 1e-10,
        solver: str = "auto",
        max_iterations: int = 200,
        preconditioner: str = "jacobi",
    ) -> "QuasistaticLayer": ...
    @property
    def n_vertices(self) -> int: ...
    @property
    def masses(self) -> npt.NDArray[np.float64]: ...
    @property
    def warm_starts(self) -> int: ...
    def clear_warm_starts(self) -> None: ...
    def forward(
        self,
        r_hat: npt.NDArray[np.float64],
        mu: Union[float, npt.NDArray[np.float64]],
        init: Optional[npt.NDArray[np.float64]] = None,
        ids: Optional[Sequence[int]] = None,
    ) -> QuasistaticResult: ...
