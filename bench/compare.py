"""Mass properties side by side: massprop and every peer installed from PyPI, on the same
meshes in the same process, median of several runs; with the memory roofline (a plain
copy of the same bytes) and massprop's peak resident memory (in a child process).

    pip install '.[bench]'      # trimesh, numpy-stl, libigl, manifold3d (mujoco: tests)
    python bench/compare.py     # or: make bench

Prints one table per mesh size: triangles/s and the ratio to massprop (unchecked).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from typing import Any, Callable

import numpy as np

import massprop

RUNS = int(os.environ.get("COMPARE_RUNS", "5"))
SIZES = [int(x) for x in os.environ.get("COMPARE_SIZES", "10000,200000,2000000").split(",")]


def grid(nu: int, nv: int, point: Callable[[Any, Any], Any]) -> tuple[np.ndarray, np.ndarray]:
    """A closed (u, v)-periodic surface: 2 nu nv triangles."""
    u, v = np.meshgrid(
        np.linspace(0, 2 * np.pi, nu, endpoint=False),
        np.linspace(0, 2 * np.pi, nv, endpoint=False),
        indexing="ij",
    )
    pts = point(u, v).reshape(-1, 3)
    idx = np.arange(nu * nv).reshape(nu, nv)
    a, b = idx, np.roll(idx, -1, 0)
    c, d = np.roll(idx, -1, 1), np.roll(np.roll(idx, -1, 0), -1, 1)
    f = np.concatenate(
        [np.stack([a, b, d], -1).reshape(-1, 3), np.stack([a, d, c], -1).reshape(-1, 3)]
    )
    return np.ascontiguousarray(pts), f.astype(np.uint32)


def torus(n: int, noise: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    nu = max(8, int(np.sqrt(n / 2 * 2)))
    nv = max(4, n // (2 * nu))
    rng = np.random.default_rng(0)

    def point(u: Any, v: Any) -> Any:
        r = 0.6 * (1 + noise * rng.standard_normal(u.shape))
        return np.stack(
            [(2 + r * np.cos(v)) * np.cos(u), (2 + r * np.cos(v)) * np.sin(u), r * np.sin(v)], -1
        )

    return grid(nu, nv, point)


def sphere(n: int) -> tuple[np.ndarray, np.ndarray]:
    """A sphere as a pinched torus-like grid would be open at the poles, so use a
    subdivided icosahedron-free construction: a cube projected onto the sphere."""
    k = max(2, int(np.sqrt(n / 12)))
    t = np.linspace(-1, 1, k + 1)
    verts, faces, index = [], [], {}

    def vid(p: tuple[float, float, float]) -> int:
        key = tuple(round(x, 12) for x in p)
        if key not in index:
            index[key] = len(verts)
            verts.append(p)
        return index[key]

    for axis in range(3):
        for sign in (-1.0, 1.0):
            for i in range(k):
                for j in range(k):
                    quad = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = sign
                        p[(axis + 1) % 3] = t[i + di]
                        p[(axis + 2) % 3] = t[j + dj]
                        quad.append(vid(tuple(p)))
                    if sign < 0:
                        quad = quad[::-1]
                    faces += [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]]
    v = np.array(verts)
    return v / np.linalg.norm(v, axis=1, keepdims=True), np.array(faces, dtype=np.uint32)


def median_time(fn: Callable[[], Any]) -> float:
    fn()  # warm up (imports, caches)
    times = []
    for _ in range(RUNS):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return float(np.median(times))


def peers(v: np.ndarray, f: np.ndarray) -> dict[str, Callable[[], Any]]:
    out: dict[str, Callable[[], Any]] = {
        "massprop (unchecked)": lambda: massprop.mass_properties((v, f), check=False),
        "massprop (checked)": lambda: massprop.mass_properties((v, f)),
    }
    f64 = f.astype(np.int64)
    try:
        import trimesh

        tm = trimesh.Trimesh(v, f64, process=False)
        out["trimesh"] = lambda: trimesh.triangles.mass_properties(tm.triangles)
    except ImportError:
        pass
    try:
        from stl import mesh as stl_mesh

        data = np.zeros(len(f), dtype=stl_mesh.Mesh.dtype)
        data["vectors"] = v[f]
        m = stl_mesh.Mesh(data)
        out["numpy-stl"] = m.get_mass_properties
    except ImportError:
        pass
    try:
        import igl

        out["libigl moments"] = lambda: igl.moments(v, f64)
    except ImportError:
        pass
    try:
        import manifold3d

        mm = manifold3d.Mesh(v.astype(np.float32), f)
        out["manifold3d volume (float32)"] = lambda: manifold3d.Manifold(mm).volume()
    except ImportError:
        pass
    return out


def roofline(v: np.ndarray, f: np.ndarray) -> float:
    """Seconds to stream the mesh's bytes once (a copy reads and writes them: halve)."""
    buf = np.concatenate([v.view(np.uint8).ravel(), f.view(np.uint8).ravel()])
    out = np.empty_like(buf)
    return median_time(lambda: np.copyto(out, buf)) / 2


def peak_memory(n: int) -> float:
    """Peak RSS (MiB) above the arrays of a child computing massprop's properties."""
    code = (
        "import resource, numpy as np, massprop, sys; sys.path.insert(0, 'bench');"
        "from compare import torus;"
        f"v, f = torus({n}); base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss;"
        "massprop.mass_properties((v, f));"
        "peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss;"
        "print((peak - base) / 1024, (v.nbytes + f.nbytes) / 2**20)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    extra, arrays = (float(x) for x in r.stdout.split())
    return extra


def main() -> None:
    print(f"{os.cpu_count()} CPUs; medians of {RUNS} runs; {time.strftime('%Y-%m-%d')}")
    results = []
    for name, make in (
        ("sphere", sphere),
        ("torus", torus),
        ("noisy blob", lambda n: torus(n, 0.05)),
    ):
        for n in SIZES:
            v, f = make(n)
            tools = peers(v, f)
            base = median_time(tools["massprop (unchecked)"])
            floor = roofline(v, f)
            print(
                f"\n{name}, {len(f)} triangles; memory floor {floor * 1e3:.2f} ms, massprop "
                f"{base / floor:.1f}x the floor"
            )
            print("| tool | M triangles/s | time vs massprop |")
            print("| --- | ---: | ---: |")
            for tool, fn in tools.items():
                t = base if tool == "massprop (unchecked)" else median_time(fn)
                print(f"| {tool} | {len(f) / t / 1e6:.1f} | {t / base:.2f}x |")
                results.append({"mesh": name, "triangles": len(f), "tool": tool, "seconds": t})
    big = max(SIZES)
    print(
        f"\nmassprop peak memory above the input arrays, {big}-triangle torus: "
        f"{peak_memory(big):.1f} MiB"
    )
    with open(os.environ.get("COMPARE_JSON", os.devnull), "w") as fh:
        json.dump(results, fh)


if __name__ == "__main__":
    main()
