"""Multi-part meshes: the properties of each file part (OBJ object or group, STL solid,
glTF node, 3MF build item) or, when the file names none, of each solid body (a connected
component with the cavities inside it)."""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _core
from ._mesh import Mesh, as_arrays
from ._request import request_of
from ._result import PartProperties

__all__ = ["PartProperties", "mass_properties_per_part", "split_parts"]


def split_parts(mesh: Mesh, *, weld_tolerance: float = 0.0) -> list[tuple[str, Mesh]]:
    """The parts of a mesh as (name, mesh): the file's parts when it has some, else its
    solid bodies (``body 0``, ``body 1``..., in order of first face; a body is a
    connected component with the cavities nested in it, so a hollow ball is one body)."""
    if mesh.parts:
        return [(p.name, _sub(mesh, slice(p.start, p.end))) for p in mesh.parts]
    labels, n = _core.body_labels(mesh.vertices, mesh.faces, float(weld_tolerance))
    if n <= 1:
        return [("body 0", mesh)]
    order = np.argsort(labels, kind="stable")
    bounds = np.searchsorted(labels[order], np.arange(n + 1))
    return [(f"body {k}", _sub(mesh, order[bounds[k] : bounds[k + 1]])) for k in range(n)]


def _sub(mesh: Mesh, faces: Any) -> Mesh:
    """The mesh of some faces, sharing the vertices (as :meth:`Mesh.submesh`, for any
    mesh with parts: a :class:`Mesh` or a STEP file's model)."""
    return Mesh(mesh.vertices, mesh.faces[faces], unit=mesh.unit, storage=mesh.storage)


def mass_properties_per_part(mesh: Mesh, **options: Any) -> list[PartProperties]:
    """Each part of the mesh (its file parts, else its solid bodies) checked and
    integrated on its own, with :func:`mass_properties`' options (``density`` may map
    part names to densities). A part that cannot be integrated (open, say) gets its error
    message; the others are still computed. One call into the core."""
    v, f = as_arrays(mesh)
    # each part is listed: a mass for the whole is refused by the core, as for parts=True
    rows = _core.parts(v, f, **request_of(mesh, **{**options, "parts": True}))
    return [PartProperties._of_row(r) for r in rows]
