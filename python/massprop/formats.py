"""Mesh writers (binary STL, OBJ), used by ``massprop fit -o``."""

from __future__ import annotations

import os
from typing import Union

import numpy as np

from ._core import MassPropError
from ._mesh import Mesh


def save(mesh: Mesh, path: Union[str, os.PathLike[str]]) -> None:
    """Writes ``mesh`` as binary STL (``.stl``, float32 as the format stores) or OBJ
    (``.obj``, coordinates written to round-trip exactly), by the extension."""
    p = os.fspath(path)
    ext = os.path.splitext(p)[1].lower()
    if ext == ".stl":
        _write_stl(mesh, p)
    elif ext == ".obj":
        _write_obj(mesh, p)
    else:
        raise MassPropError(f"{p}: cannot write '{ext}' files (use .stl or .obj)")


def _write_stl(mesh: Mesh, path: str) -> None:
    tri = mesh.vertices[mesh.faces]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    lengths = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = np.divide(normals, lengths, out=np.zeros_like(normals), where=lengths > 0)
    record = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    data = np.zeros(len(tri), dtype=record)
    data["n"] = normals
    data["v"] = tri
    header = b"binary STL written by massprop".ljust(80, b" ")
    with open(path, "wb") as fh:
        fh.write(header)
        fh.write(np.uint32(len(tri)).tobytes())
        fh.write(data.tobytes())


def _write_obj(mesh: Mesh, path: str) -> None:
    with open(path, "w", encoding="ascii") as fh:
        fh.write("# written by massprop\n")
        for x, y, z in mesh.vertices.tolist():
            fh.write(f"v {x!r} {y!r} {z!r}\n")
        for a, b, c in (mesh.faces.astype(np.int64) + 1).tolist():
            fh.write(f"f {a} {b} {c}\n")
