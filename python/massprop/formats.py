"""Mesh writers, by extension: binary STL (with normals, float32 as the format stores),
OBJ, OFF and ASCII PLY (coordinates written to round-trip exactly), GLB and 3MF (metres)."""

from __future__ import annotations

import os
from typing import Union

from . import _core
from ._core import MassPropError
from ._mesh import Mesh

_WRITERS = {
    ".stl": "stl",
    ".obj": "obj",
    ".ply": "ply",
    ".off": "off",
    ".glb": "glb",
    ".3mf": "3mf",
}


def save(mesh: Mesh, path: Union[str, os.PathLike[str]]) -> None:
    """Writes ``mesh`` in the format its extension names (.stl, .obj, .ply, .off, .glb,
    .3mf)."""
    p = os.fspath(path)
    ext = os.path.splitext(p)[1].lower()
    if ext not in _WRITERS:
        raise MassPropError(f"{p}: cannot write '{ext}' files (use {', '.join(_WRITERS)})")
    data = _core.encode(mesh.vertices, mesh.faces, _WRITERS[ext])
    with open(p, "wb") as fh:
        fh.write(data)
