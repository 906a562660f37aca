"""Mesh writers, by extension: binary STL (with normals, float32 as the format stores),
OBJ, OFF and ASCII PLY (coordinates written to round-trip exactly), GLB and 3MF (metres)."""

from __future__ import annotations

import os
from typing import Union

from .. import _core
from .._mesh import Mesh

#: The extensions the core writes.
WRITABLE: tuple[str, ...] = tuple(_core.writable_extensions())


def save(mesh: Mesh, path: Union[str, os.PathLike[str]]) -> None:
    """Writes ``mesh`` in the format its extension names (.stl, .obj, .ply, .off, .glb,
    .3mf)."""
    p = os.fspath(path)
    data = _core.encode(mesh.vertices, mesh.faces, p)
    with open(p, "wb") as fh:
        fh.write(data)
