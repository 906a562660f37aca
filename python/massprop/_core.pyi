"""Type stubs of the compiled core (``massprop._core``). Use the functions of
:mod:`massprop` instead: they accept meshes in every form and return typed objects."""

from collections.abc import Sequence
from typing import Any, Union

import numpy as np
import numpy.typing as npt

__version__: str

class MassPropError(ValueError): ...
class MeshError(MassPropError): ...
class MeshFormatError(MassPropError): ...

_Faces = Union[
    npt.NDArray[np.uint32], npt.NDArray[np.int32], npt.NDArray[np.int64], npt.NDArray[np.uint64]
]

def validate(vertices: npt.NDArray[np.float64], faces: _Faces) -> None: ...
def check(
    vertices: npt.NDArray[np.float64], faces: _Faces, weld_tolerance: float = 0.0
) -> dict[str, Any]: ...
def mass_properties(
    vertices: npt.NDArray[np.float64],
    faces: _Faces,
    density: float,
    check: bool = True,
    close_holes: bool = False,
    hull: bool = False,
    weld_tolerance: float = 0.0,
    shell: bool = False,
) -> tuple[dict[str, Any], dict[str, Any] | None]: ...
def combine(parts: list[dict[str, Any]]) -> dict[str, Any]: ...
def rescaled(props: dict[str, Any], s: float, density: float) -> dict[str, Any]: ...
def unit(name: str) -> tuple[str, float]: ...
def body_labels(
    vertices: npt.NDArray[np.float64], faces: _Faces, weld_tolerance: float = 0.0
) -> tuple[npt.NDArray[np.uint32], int]: ...
def boundary_edges(
    vertices: npt.NDArray[np.float64], faces: _Faces, weld_tolerance: float = 0.0
) -> npt.NDArray[np.uint32]: ...
def convex_hull(
    vertices: npt.NDArray[np.float64], faces: _Faces
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.uint32]]: ...
def encode(vertices: npt.NDArray[np.float64], faces: _Faces, format: str) -> bytes: ...
def moments(
    vertices: npt.NDArray[np.float64],
    faces: _Faces,
    order: int,
    about: Union[str, Sequence[float], npt.NDArray[np.float64]],
    surface: bool = False,
    check: bool = True,
    close_holes: bool = False,
    hull: bool = False,
    weld_tolerance: float = 0.0,
) -> tuple[npt.NDArray[np.uint32], npt.NDArray[np.float64], npt.NDArray[np.float64], list[str]]: ...
def equivalent_primitive(
    moments: Sequence[float],
    axes: npt.NDArray[np.float64],
    center: Sequence[float],
    mass: float,
    density: float,
    shape: str,
    matched: str,
    segments: int,
) -> dict[str, Any]: ...
def inertia_wrt_point(
    inertia: npt.NDArray[np.float64],
    mass: float,
    center: Sequence[float],
    point: npt.NDArray[np.float64],
) -> npt.NDArray[np.float64]: ...
def load(
    path: str,
) -> tuple[
    npt.NDArray[np.float64], npt.NDArray[np.uint32], list[tuple[str, int, int]], str | None
]: ...
def parse(
    name: str, data: bytes
) -> tuple[
    npt.NDArray[np.float64], npt.NDArray[np.uint32], list[tuple[str, int, int]], str | None
]: ...
def supported_extensions() -> list[str]: ...
def simd_path() -> str: ...
