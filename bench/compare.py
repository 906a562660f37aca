"""Mass properties side by side: massprop and every peer installed from PyPI, on the same
meshes in the same process, median of several runs; with the memory roofline (a plain
copy of the same bytes), the cost of higher orders, the file readers against PyPI's,
and peak resident memory (in child processes).

    pip install '.[bench]'      # trimesh, numpy-stl, libigl, manifold3d, drake, mujoco...
    python bench/compare.py     # or: make bench

Prints one table per mesh and size: triangles/s and each tool's time over massprop's
(unchecked: what the peers do, none of which checks the surface). A tool whose first
run takes longer than SLOW seconds is timed by that one run, and says so.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np

import massprop

RUNS = int(os.environ.get("COMPARE_RUNS", "5"))
SLOW = float(os.environ.get("COMPARE_SLOW", "10"))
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
    t = time.perf_counter()
    fn()  # warm up (imports, caches)
    first = time.perf_counter() - t
    if first > SLOW:
        return first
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
    try:
        from pydrake.geometry import SurfaceTriangle, TriangleSurfaceMesh
        from pydrake.multibody.tree import CalcSpatialInertia

        dm = TriangleSurfaceMesh([SurfaceTriangle(*t) for t in f.tolist()], list(v))
        out["drake CalcSpatialInertia"] = lambda: CalcSpatialInertia(dm, 1.0)
    except ImportError:
        pass
    try:
        import mujoco

        out["mujoco compile (exact mesh inertia)"] = lambda: mujoco_model(mujoco, v, f)
    except ImportError:
        pass
    return out


def mujoco_model(mujoco: Any, v: np.ndarray, f: np.ndarray) -> Any:
    """MuJoCo computes a mesh's inertia while compiling a model; the compile also builds
    the mesh's convex hull for collisions, which no option turns off."""
    spec = mujoco.MjSpec()
    m = spec.add_mesh()
    m.name = "m"
    m.uservert = v.ravel()
    m.userface = f.ravel().astype(np.int32)
    m.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_EXACT
    g = spec.worldbody.add_body().add_geom()
    g.type = mujoco.mjtGeom.mjGEOM_MESH
    g.meshname = "m"
    return spec.compile()


def orders(v: np.ndarray, f: np.ndarray, base: float) -> None:
    """The cost of moments of order 3 and 8, and of the check, over mass properties."""
    print("| moments (unchecked) | M triangles/s | time vs mass properties |")
    print("| --- | ---: | ---: |")
    for order in (3, 8):
        t = median_time(lambda n=order: massprop.moments((v, f), n, check=False))
        print(f"| order {order} | {len(f) / t / 1e6:.1f} | {t / base:.2f}x |")
    t = median_time(lambda: massprop.check((v, f)))
    print(f"| surface check alone ({t:.2f} s) | {len(f) / t / 1e6:.1f} | {t / base:.2f}x |")


def readers(v: np.ndarray, f: np.ndarray, folder: str) -> None:
    """Each format written once, read by massprop and by every PyPI reader installed."""
    from massprop.formats import save

    print("\n| file | reader | MB/s | time vs massprop |")
    print("| --- | --- | ---: | ---: |")
    for ext in ("stl", "obj", "ply"):
        path = os.path.join(folder, f"bench.{ext}")
        save(massprop.Mesh(v, f), path)
        size = os.path.getsize(path)
        tools: dict[str, Callable[[], Any]] = {"massprop.load": lambda p=path: massprop.load(p)}
        tools.update(peer_readers(ext, path))
        base = median_time(tools["massprop.load"])
        for tool, fn in tools.items():
            t = base if tool == "massprop.load" else median_time(fn)
            rate = size / t / 1e6
            print(f"| {ext} {size / 2**20:.0f} MiB | {tool} | {rate:.0f} | {t / base:.2f}x |")
        end_to_end(path, size)


def peer_readers(ext: str, path: str) -> dict[str, Callable[[], Any]]:
    out: dict[str, Callable[[], Any]] = {}
    try:
        import trimesh

        out["trimesh.load"] = lambda: trimesh.load(path, process=False, force="mesh")
    except ImportError:
        pass
    try:
        import meshio

        out["meshio.read"] = lambda: meshio.read(path)
    except ImportError:
        pass
    if ext == "stl":
        try:
            from stl import mesh as stl_mesh

            out["numpy-stl"] = lambda: stl_mesh.Mesh.from_file(path)
        except ImportError:
            pass
    if ext == "ply":
        try:
            import plyfile

            out["plyfile"] = lambda: plyfile.PlyData.read(path)
        except ImportError:
            pass
    return out


def end_to_end(path: str, size: int) -> None:
    """`massprop props FILE` as a user runs it: a new process, reading, checking,
    integrating and printing; with that process's peak memory over the file size."""
    cmd = [sys.executable, "-m", "massprop", "props", path, "--format", "json"]
    times = []
    for _ in range(max(1, RUNS // 2)):
        t = time.perf_counter()
        subprocess.run(cmd, capture_output=True, check=True)
        times.append(time.perf_counter() - t)
    code = (
        "import resource, subprocess, sys;"
        f"subprocess.run({cmd!r}, capture_output=True, check=True);"
        "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024)"
    )
    peak = int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout)
    t = float(np.median(times))
    print(
        f"| {os.path.splitext(path)[1][1:]} | `massprop props FILE` end to end | "
        f"{size / t / 1e6:.0f} | peak RSS {peak / size:.2f}x the file |"
    )


def roofline(v: np.ndarray, f: np.ndarray) -> float:
    """Seconds to stream the mesh's bytes once (a copy reads and writes them: halve)."""
    buf = np.concatenate([v.view(np.uint8).ravel(), f.view(np.uint8).ravel()])
    out = np.empty_like(buf)
    return median_time(lambda: np.copyto(out, buf)) / 2


def peak_memory(n: int, check: bool) -> float:
    """Peak RSS (MiB) of a child computing massprop's properties, above its resident
    memory once the arrays were loaded (conservative: a higher peak while loading
    counts against massprop)."""
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "mesh.npz")
        v, f = torus(n)
        np.savez(path, v=v, f=f)
        code = (
            "import numpy as np, massprop;"
            "kib = lambda key: int(next(line.split()[1] for line in open('/proc/self/status')"
            " if line.startswith(key)));"
            # the API is imported on first use, and its first call on more than a few
            # thousand faces starts the thread pool: both before the baseline, so the
            # figure is the mesh's
            "props = massprop.mass_properties;"
            "warm = (np.random.default_rng(0).random((60000, 3)), np.arange(60000).reshape(-1, 3));"
            "props(warm, check=False);"
            f"d = np.load({path!r}); v, f = d['v'], d['f']; base = kib('VmRSS:');"
            f"props((v, f), check={check});"
            "print((kib('VmHWM:') - base) / 1024)"
        )
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(r.stdout)


def main() -> None:
    print(
        f"{os.cpu_count()} CPUs; medians of {RUNS} runs; {time.strftime('%Y-%m-%d')}; "
        f"kernel path {massprop.simd_path()}"
    )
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
            if n == max(SIZES):
                orders(v, f, base)
    big = max(SIZES)
    for check in (False, True):
        print(
            f"\nmassprop peak memory above the input arrays, {big}-triangle torus, "
            f"check={check}: {peak_memory(big, check):.1f} MiB"
        )
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        readers(*torus(big, 0.05), folder)
    with open(os.environ.get("COMPARE_JSON", os.devnull), "w") as fh:
        json.dump(results, fh)


if __name__ == "__main__":
    main()
