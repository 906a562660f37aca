"""The user-facing mesh object and the coercion of anything mesh-like to arrays."""

from __future__ import annotations

import os
import sys
from typing import Any, Optional, Union

import numpy as np
import numpy.typing as npt

from . import _core
from ._core import MeshError, Part

_INDEX_DTYPES = (np.dtype(np.uint32), np.dtype(np.int32), np.dtype(np.int64), np.dtype(np.uint64))

FloatArray = npt.NDArray[np.float64]
IndexArray = npt.NDArray[Any]


def _vertices(v: Any) -> FloatArray:
    a = np.asarray(v)
    if a.ndim != 2 or a.shape[1] != 3:
        raise MeshError(f"vertices must have shape (n, 3), got {a.shape}")
    if a.dtype.kind not in "fiu":
        raise MeshError(f"vertices must be numbers, got dtype {a.dtype}")
    return np.ascontiguousarray(a, dtype=np.float64)


def _faces(f: Any) -> IndexArray:
    a = np.asarray(f)
    if a.ndim != 2 or a.shape[1] != 3:
        raise MeshError(f"faces must have shape (m, 3) (triangles), got {a.shape}")
    if a.dtype in _INDEX_DTYPES:
        return np.ascontiguousarray(a)
    if a.dtype.kind == "f":
        if not np.all(np.isfinite(a)) or np.any(a != np.round(a)):
            raise MeshError("faces must hold integer vertex indices")
        return np.ascontiguousarray(a, dtype=np.int64)
    if a.dtype.kind in "iu":
        return np.ascontiguousarray(a, dtype=np.int64)
    raise MeshError(f"faces must be integers, got dtype {a.dtype}")


class Mesh:
    """A triangle mesh: the boundary of a solid, faces wound counter-clockwise seen from
    outside (outward normals).

    Parameters
    ----------
    vertices : (n, 3) float
        Vertex positions, in the mesh's length unit ``L``.
    faces : (m, 3) int
        Vertex indices of each triangle (any integer dtype; ``uint32``, ``int32``,
        ``int64`` and ``uint64`` are used without a copy).
    parts : list of Part, optional
        Named face ranges (as read from a file).
    unit : str, optional
        The length unit the file declares (``"m"`` for glTF, the 3MF model's unit).
    storage : {"float32", "float64", "text"}, optional
        How the file stored the coordinates (set by :func:`load`): the precision
        ``input_sensitivity=True`` measures the results against.

    Raises
    ------
    MeshError
        For a wrong shape, an index out of range or a non-finite coordinate.
    """

    __slots__ = ("_vertices", "_faces", "parts", "unit", "storage")

    def __init__(
        self,
        vertices: Any,
        faces: Any,
        *,
        parts: Optional[list[Part]] = None,
        unit: Optional[str] = None,
        storage: Optional[str] = None,
    ) -> None:
        self._vertices = _vertices(vertices)
        self._faces = _faces(faces)
        _core.validate(self._vertices, self._faces)
        self.parts: list[Part] = list(parts or [])
        self.unit: Optional[str] = unit
        self.storage: Optional[str] = storage
        for p in self.parts:
            if not 0 <= p.start <= p.end <= len(self._faces):
                raise MeshError(
                    f"part '{p.name}' covers faces {p.start}:{p.end} but there are "
                    f"{len(self._faces)} faces"
                )

    @classmethod
    def _of_core(
        cls,
        vertices: FloatArray,
        faces: IndexArray,
        *,
        parts: Optional[list[Part]] = None,
        unit: Optional[str] = None,
        storage: Optional[str] = None,
    ) -> Mesh:
        """A mesh of arrays the core made (a reader, the hull, a primitive): valid by
        construction, so not validated again."""
        m = cls.__new__(cls)
        m._vertices, m._faces = vertices, faces
        m.parts, m.unit, m.storage = list(parts or []), unit, storage
        return m

    @property
    def vertices(self) -> FloatArray:
        """(n, 3) float64: vertex positions."""
        return self._vertices

    @property
    def faces(self) -> IndexArray:
        """(m, 3) int: vertex indices of each triangle."""
        return self._faces

    def submesh(self, faces: Any) -> Mesh:
        """The mesh of the given faces (a slice or an index array), sharing the vertices."""
        return Mesh(self._vertices, self._faces[faces], unit=self.unit, storage=self.storage)

    def __repr__(self) -> str:
        extra = f", {len(self.parts)} parts" if self.parts else ""
        return f"Mesh({len(self._vertices)} vertices, {len(self._faces)} faces{extra})"


MeshLike = Union[Mesh, "tuple[Any, Any]", Any]


def as_arrays(mesh: MeshLike) -> tuple[FloatArray, IndexArray]:
    """The (vertices, faces) arrays of a Mesh, a ``(vertices, faces)`` pair, any object
    with ``.vertices`` and ``.faces`` (a ``trimesh.Trimesh``, say), without copying where
    the dtypes allow, or of a mesh file's path (``str`` or ``os.PathLike``, read by
    :func:`load`), so that every function taking a mesh takes a file as well."""
    if isinstance(mesh, (str, os.PathLike)):
        mesh = load(mesh)
    if isinstance(mesh, Mesh):
        return mesh.vertices, mesh.faces
    if isinstance(mesh, tuple) and len(mesh) == 2:
        return _vertices(mesh[0]), _faces(mesh[1])
    if hasattr(mesh, "vertices") and hasattr(mesh, "faces"):
        return _vertices(mesh.vertices), _faces(mesh.faces)
    raise MeshError(
        f"expected a Mesh, a (vertices, faces) pair or an object with .vertices and .faces, "
        f"got {type(mesh).__name__}"
    )


def convex_hull(mesh: MeshLike) -> Mesh:
    """The convex hull of the vertices the faces use: a closed, outward mesh (what many
    simulators fall back to for collision). Built by quickhull with exact orientation
    tests, so it is watertight even for nearly coplanar points.

    Raises
    ------
    MeshError
        When the points are coplanar (the hull would be flat).
    """
    v, f = as_arrays(mesh)
    hv, hf = _core.convex_hull(v, f)
    return Mesh._of_core(hv, hf, unit=getattr(mesh, "unit", None))


def load(path: Union[str, os.PathLike[str]]) -> Mesh:
    """Reads a mesh file: STL (binary or ASCII, several solids), OBJ, PLY (ASCII or
    binary), OFF, glTF 2.0 (``.gltf`` with its buffers, or ``.glb``), 3MF or COLLADA
    (``.dae``); STEP (``.step``, ``.stp``) with the ``step`` extra, as
    :func:`massprop.read_step` reads it (a :class:`StepModel`).

    The content decides the format when it is recognisable (a PLY file named ``.stl`` is
    read as PLY), else the extension. Polygons are fan-triangulated; equal positions in
    an STL file are welded into shared vertices; glTF node, 3MF build and COLLADA node
    transforms are applied (COLLADA's ``up_axis`` is not: the file's axes are kept, as
    RViz and Gazebo keep them). Parts (OBJ objects, groups and materials, PLY and STL
    colours, STL solids, glTF nodes, 3MF objects, COLLADA nodes) become
    :attr:`Mesh.parts`; glTF (metres), 3MF (its ``unit``) and COLLADA (``<unit meter>``)
    set :attr:`Mesh.unit`. ``"-"`` reads standard input.

    Raises
    ------
    FileNotFoundError
        When the file does not exist.
    MeshFormatError
        When it cannot be parsed; the message names the file, the problem and where.
    """
    name = os.fspath(path)
    if name == "-":
        # standard input: the content alone decides the format
        return parse("-", sys.stdin.buffer.read())
    from ._step import is_step, read_options

    if is_step(name):
        from ._step.model import read_step

        # a StepModel carries the arrays, parts and unit every mesh reader uses
        return read_step(name, **read_options())  # type: ignore[return-value]
    return _from_reader(*_core.load(name))


def parse(name: str, data: bytes) -> Mesh:
    """As :func:`load`, from a file's bytes (``name`` is used for messages and, when the
    content is not recognisable, for its extension)."""
    return _from_reader(*_core.parse(name, data))


def _from_reader(
    v: Any, f: Any, parts: list[Part], unit: Optional[str], storage: Optional[str]
) -> Mesh:
    """The Mesh of what a core reader returned."""
    return Mesh._of_core(v, f, parts=parts, unit=unit, storage=storage)
