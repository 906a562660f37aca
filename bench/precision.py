"""Precision side by side: massprop and other tools against exact arithmetic, for a
part placed ever farther from the origin.

Run: ``python bench/precision.py`` (``pip install .[bench]`` for trimesh and numpy-stl;
tools that are not installed are skipped). Prints a Markdown table of relative errors:
volume, centre of mass (relative to max(size, distance), the best a float can do) and
the central inertia tensor (Frobenius, relative to its norm).
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np

import massprop

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from oracle import exact_low_order  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def exact(v: np.ndarray, f: np.ndarray) -> tuple[Fraction, list[Fraction], np.ndarray]:
    """:func:`oracle.exact_low_order` with the tensor rounded to floats."""
    m0, c, inertia = exact_low_order(v, f)
    return m0, c, np.array([[float(x) for x in row] for row in inertia])


def seed_formulas(
    v: np.ndarray, f: np.ndarray, dtype: Any = np.float64
) -> tuple[float, np.ndarray, np.ndarray]:
    """The seed note's method as printed: moments about the file's origin, then eq. (19)."""
    a, b, c = (v[f[:, k]].astype(dtype) for k in range(3))
    det = np.einsum("ij,ij->i", a, np.cross(b, c))
    s = a + b + c
    m0 = det.sum() / 6
    m1 = (det[:, None] * s).sum(0) / 24
    q = (
        np.einsum("ni,nj->nij", a, a)
        + np.einsum("ni,nj->nij", b, b)
        + np.einsum("ni,nj->nij", c, c)
    )
    m2 = (det[:, None, None] * (np.einsum("ni,nj->nij", s, s) + q)).sum(0) / 120
    mu = m2 - np.outer(m1, m1) / m0
    return float(m0), m1 / m0, np.trace(mu) * np.eye(3) - mu


def with_trimesh(v: np.ndarray, f: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    import trimesh

    m = trimesh.Trimesh(v, f, process=False)
    return float(m.volume), np.asarray(m.center_mass), np.asarray(m.moment_inertia)


def with_numpy_stl(v: np.ndarray, f: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    from stl import mesh as stlmesh

    m = stlmesh.Mesh(np.zeros(len(f), dtype=stlmesh.Mesh.dtype))
    m.vectors[:] = v[f]  # numpy-stl stores float32, as the STL format does
    vol, cog, inertia = m.get_mass_properties()
    return float(vol), np.asarray(cog, dtype=float), np.asarray(inertia, dtype=float)


def with_massprop(v: np.ndarray, f: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    p = massprop.mass_properties((v, f))
    return p.volume, p.center_of_mass, p.inertia


TOOLS: dict[str, Callable[[np.ndarray, np.ndarray], tuple[float, np.ndarray, np.ndarray]]] = {
    "massprop": with_massprop,
    "seed formulas, f64": seed_formulas,
    "trimesh": with_trimesh,
    "numpy-stl (f32)": with_numpy_stl,
}


def main() -> int:
    mesh = massprop.load(ROOT / "data" / "meshes" / "rocker-arm.obj")
    v0, f = mesh.vertices, mesh.faces.astype(np.int64)
    size = 0.5 * float(np.linalg.norm(v0.max(0) - v0.min(0)))
    direction = np.array([0.6, -0.48, 0.64])
    print(
        f"rocker-arm.obj, {len(f)} triangles, size L = {size:.3g}; relative errors against "
        "exact rational arithmetic on the same float vertices\n"
    )
    print("| offset | tool | volume | centre of mass | inertia |")
    print("| ---: | --- | ---: | ---: | ---: |")
    for far in (0.0, 1e3, 1e6, 1e8):
        v = v0 + far * size * direction
        vol, com, inertia = exact(v, f)
        dist = max(size, float(np.linalg.norm([float(x) for x in com])))
        for name, tool in TOOLS.items():
            try:
                gv, gc, gi = tool(v, f)
            except ImportError:
                continue
            if not (np.isfinite(gv) and np.all(np.isfinite(gc)) and np.all(np.isfinite(gi))):
                print(f"| {far:.0e} L | {name} | NaN | NaN | NaN |")
                continue
            ev = abs(float(Fraction(gv) - vol)) / float(vol)
            ec = max(abs(float(Fraction(float(gc[k])) - com[k])) for k in range(3)) / dist
            ei = np.linalg.norm(gi - inertia) / np.linalg.norm(inertia)
            print(f"| {far:.0e} L | {name} | {ev:.1e} | {ec:.1e} | {ei:.1e} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
