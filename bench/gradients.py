"""The derivatives' cost beside the forward pass, measured in the same run: the
unchecked and checked mass properties, the vector-Jacobian product (one pass over the
faces, the Jacobians never formed) and the full Jacobians, on meshes of 20 k to 2 M
triangles (a UV sphere). Best of five, seconds, and the ratio to the unchecked forward
pass."""

from __future__ import annotations

import time

import numpy as np

import massprop


def sphere(rings: int) -> tuple[np.ndarray, np.ndarray]:
    segs = 2 * rings
    t = np.linspace(0, np.pi, rings + 1)[1:-1]
    p = np.linspace(0, 2 * np.pi, segs, endpoint=False)
    tt, pp = np.meshgrid(t, p, indexing="ij")
    v = np.stack([np.sin(tt) * np.cos(pp), np.sin(tt) * np.sin(pp), np.cos(tt)], axis=-1).reshape(
        -1, 3
    )
    v = np.vstack([[0, 0, 1], v, [0, 0, -1]])
    faces = []
    n = len(v) - 1
    for j in range(segs):
        faces.append([0, 1 + j, 1 + (j + 1) % segs])
        faces.append([n, 1 + (rings - 2) * segs + (j + 1) % segs, 1 + (rings - 2) * segs + j])
    for i in range(rings - 2):
        for j in range(segs):
            a, b = 1 + i * segs + j, 1 + i * segs + (j + 1) % segs
            c, d = a + segs, b + segs
            faces += [[a, c, b], [b, c, d]]
    return v, np.asarray(faces, dtype=np.uint32)


def best(fn, n: int = 5) -> float:
    out = float("inf")
    for _ in range(n):
        t = time.perf_counter()
        fn()
        out = min(out, time.perf_counter() - t)
    return out


def main() -> None:
    print(
        f"{'triangles':>10} {'forward':>9} {'checked':>9} {'vjp':>9} {'jacobians':>10}  vjp/forward"
    )
    for rings in (100, 316, 1000):
        v, f = sphere(rings)
        mesh = (v, f)
        fwd = best(lambda m=mesh: massprop.mass_properties(m, check=False))
        chk = best(lambda m=mesh: massprop.mass_properties(m))
        w = {"d_volume": 1.0, "d_center_of_mass": [1, 0, 0], "d_inertia": np.eye(3)}
        vjp = best(lambda m=mesh, w=w: massprop.vjp(m, **w))
        jac = best(lambda m=mesh: massprop.gradients(m), n=1 if rings > 500 else 3)
        print(f"{len(f):>10} {fwd:>9.4f} {chk:>9.4f} {vjp:>9.4f} {jac:>10.4f}  {vjp / fwd:>6.1f}×")


if __name__ == "__main__":
    main()
