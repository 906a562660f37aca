"""Many parts: time and peak memory of `massprop props` on files of 1 k, 10 k and 100 k
unit cubes (OBJ objects) that are disjoint (a grid with gaps), touching (a grid sharing
faces) or coincident (every copy at one place), and of 10 k and 100 k glTF nodes
instancing one cube mesh (integrated once, carried to each node); beside trimesh's mass
properties of the same file loaded as one mesh, in the same run. Each command runs in a
process of its own that reports its peak (VmHWM). Run by `make bench`; prints a table."""

from __future__ import annotations

import base64
import json
import os
import struct
import subprocess
import sys
import tempfile
import time

CORNERS = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
# outward triangles of the unit cube over CORNERS
FACES = [
    (0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4),
    (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5),
]  # fmt: skip


def grid(n: int, step: float) -> list[tuple[float, float, float]]:
    side = round(n ** (1 / 3)) + 1
    return [
        (step * (k % side), step * (k // side % side), step * (k // side // side)) for k in range(n)
    ]


def cubes_obj(path: str, places) -> None:
    with open(path, "w") as fh:
        for k, (ox, oy, oz) in enumerate(places):
            fh.write(f"o c{k}\n")
            for x, y, z in CORNERS:
                fh.write(f"v {x + ox} {y + oy} {z + oz}\n")
            for f in FACES:
                fh.write("f {} {} {}\n".format(*(8 * k + i + 1 for i in f)))


def instances_gltf(path: str, n: int) -> None:
    positions = struct.pack(f"<{3 * len(CORNERS)}f", *(c for p in CORNERS for c in p))
    indices = struct.pack(f"<{3 * len(FACES)}H", *(i for f in FACES for i in f))
    data = positions + indices
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data), "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices)},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "nodes": [{"mesh": 0, "translation": list(p)} for p in grid(n, 2.0)],
        "scenes": [{"nodes": list(range(n))}],
        "scene": 0,
    }
    with open(path, "w") as fh:
        json.dump(doc, fh, separators=(",", ":"))


# a child that runs `code` on argv[1] and prints its answer and its own peak memory
CHILD = """
import json, sys, time
t = time.perf_counter()
{body}
with open("/proc/self/status") as s:
    peak = next(int(l.split()[1]) for l in s if l.startswith("VmHWM:"))
print(json.dumps({{"volume": volume, "seconds": time.perf_counter() - t, "peak_mib": peak / 1024}}))
"""
MASSPROP = CHILD.format(
    body="import contextlib, io\nfrom massprop.cli import main\nout = io.StringIO()\n"
    "with contextlib.redirect_stdout(out):\n"
    "    main(['props', sys.argv[1], '--format', 'json'])\n"
    "volume = json.loads(out.getvalue())['volume']"
)
TRIMESH = CHILD.format(
    body="import trimesh\nvolume = trimesh.load(sys.argv[1], force='mesh').mass_properties.volume"
)


def measure(code: str, path: str) -> dict:
    start = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", code, path], capture_output=True, text=True)
    wall = time.perf_counter() - start
    if r.returncode != 0:
        return {"error": (r.stderr.strip().splitlines() or ["?"])[-1][:60], "wall": wall}
    out = json.loads(r.stdout.strip().splitlines()[-1])
    out["wall"] = wall
    return out


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        cases = []
        for n in (1_000, 10_000, 100_000):
            for kind, places in (
                ("disjoint", grid(n, 2.0)),
                ("touching", grid(n, 1.0)),
                ("coincident", [(0.0, 0.0, 0.0)] * n),
            ):
                path = os.path.join(tmp, f"{kind}-{n}.obj")
                cubes_obj(path, places)
                cases.append((f"{n} cubes, {kind}", path, n))
        for n in (10_000, 100_000):
            path = os.path.join(tmp, f"instances-{n}.gltf")
            instances_gltf(path, n)
            cases.append((f"{n} glTF nodes, one mesh", path, n))
        for name, path, n in cases:
            mp = measure(MASSPROP, path)
            tm = measure(TRIMESH, path)
            rows.append((name, os.path.getsize(path) / 1e6, n, mp, tm))
    print("many parts: massprop props (whole process) beside trimesh.load(force='mesh')")
    print("exact volume = number of cubes (each 1); times are wall seconds of the process")
    head = f"{'file':32} {'MB':>6} | {'massprop s':>10} {'MiB':>6} {'volume':>10} |"
    print(head + f" {'trimesh s':>9} {'MiB':>6} {'volume':>10}")
    for name, mb, _n, mp, tm in rows:

        def cells(r: dict) -> str:
            if "error" in r:
                return f"{r['wall']:>10.2f} {'':>6} {r['error'][:10]:>10}"
            return f"{r['wall']:>10.2f} {r['peak_mib']:>6.0f} {r['volume']:>10.6g}"

        print(f"{name:32} {mb:>6.1f} | {cells(mp)} | {cells(tm)}")


if __name__ == "__main__":
    main()
