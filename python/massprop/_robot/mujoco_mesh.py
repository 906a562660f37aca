"""MuJoCo's ``inertia="legacy"`` mesh inertia, its default, as MuJoCo computes it
(``src/user/user_mesh.cc``: ``ComputeFaceCentroid``, ``ComputeVolume``,
``ComputeInertia``): every face makes a pyramid with a centre, and the pyramid's volume
counts with its absolute value. For a closed mesh that is star-shaped about the centre
this is the exact solid; for any other (a non-convex part, an open or inside-out mesh)
it is more, which is what MuJoCo then simulates. The vertices are rounded to float32
first, as MuJoCo stores them."""

from __future__ import annotations

import numpy as np

from .._core import MassPropError
from .rigid import Rigid


def legacy(vertices: np.ndarray, faces: np.ndarray, scale: np.ndarray, density: float) -> Rigid:
    """The inertial MuJoCo gives a mesh of ``density`` (kg/m³) with legacy inertia.

    vertices : (n, 3) float, as the file stores them; faces : (m, 3) int; scale : (3,)
    float, the model's scale to metres (a mirroring scale turns the faces, as MuJoCo
    does).
    """
    scale = np.asarray(scale, dtype=np.float64)
    v = np.asarray(vertices, dtype=np.float32).astype(np.float64) * scale
    f = np.asarray(faces, dtype=np.int64)
    if np.prod(np.sign(scale)) < 0:
        f = f[:, ::-1]
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    area, normal, centre = _triangles(a, b, c)
    total_area = float(area.sum())
    if total_area < 1e-15:
        raise MassPropError("mesh surface area is too small (MuJoCo refuses it)")
    facecen = (area[:, None] * centre).sum(axis=0) / total_area
    # the pyramids from the face centroid give the volume and the centre of mass
    vol = np.abs(np.einsum("ij,ij->i", centre - facecen, normal) * area / 3)
    volume = float(vol.sum())
    if volume < 1e-15:
        raise MassPropError("mesh volume is too small (MuJoCo refuses it)")
    com = (vol[:, None] * (centre * 0.75 + facecen * 0.25)).sum(axis=0) / volume
    # the inertia from pyramids with their apex at that centre of mass
    d, e, g = a - com, b - com, c - com
    vol = np.abs(np.einsum("ij,ij->i", centre - com, normal) * area / 3)
    p = np.zeros((3, 3))
    for i in range(3):
        for j in range(i, 3):
            s = 2 * (d[:, i] * d[:, j] + e[:, i] * e[:, j] + g[:, i] * g[:, j])
            s += d[:, i] * e[:, j] + d[:, j] * e[:, i] + d[:, i] * g[:, j]
            s += d[:, j] * g[:, i] + e[:, i] * g[:, j] + e[:, j] * g[:, i]
            p[i, j] = p[j, i] = float((vol / 20 * s).sum())
    inertia = np.trace(p) * np.eye(3) - p
    volume = float(vol.sum())
    return Rigid(density * volume, com, density * inertia, volume, "legacy mesh inertia")


def _triangles(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, ...]:
    """Area, unit normal and centroid of each triangle (a zero normal for a degenerate
    one, as MuJoCo's ``triangle`` gives it no weight)."""
    cross = np.cross(b - a, c - a)
    norm = np.linalg.norm(cross, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        normal = np.where(norm[:, None] > 0, cross / norm[:, None], 0.0)
    return norm / 2, normal, (a + b + c) / 3
