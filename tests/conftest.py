"""Shared test meshes, written by the tests themselves."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
# `make test` (and so CI) sets MASSPROP_REQUIRE_ALL=1: there a test that would skip, for a
# missing dependency or browser, fails instead and says what is missing; a run by hand
# of a subset may still skip
REQUIRE_ALL = os.environ.get("MASSPROP_REQUIRE_ALL") == "1"
REQUIRE_ALL_HINT = (
    "MASSPROP_REQUIRE_ALL=1 (make test) runs every test, so this skip is a failure: "
    "`make test` installs every test dependency at its pin (pins/python.txt) and Chromium"
)
MESHES = ROOT / "data" / "meshes"
CLOSED = ["cow", "fandisk", "homer", "rocker-arm", "cheburashka", "spot"]
OPEN = ["stanford-bunny", "teapot", "suzanne", "beetle"]


def _skip_reason(report: pytest.CollectReport | pytest.TestReport) -> str:
    longrepr = report.longrepr
    return longrepr[2] if isinstance(longrepr, tuple) else str(longrepr)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if REQUIRE_ALL and report.skipped and not hasattr(report, "wasxfail"):
        report.outcome = "failed"
        report.longrepr = f"skipped: {_skip_reason(report)}\n{REQUIRE_ALL_HINT}"


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    # a module-level importorskip skips the whole file at collection
    outcome = yield
    report = outcome.get_result()
    if REQUIRE_ALL and report.skipped:
        report.outcome = "failed"
        report.longrepr = f"{collector.nodeid} skipped: {_skip_reason(report)}\n{REQUIRE_ALL_HINT}"


#: the address-space cap of :func:`props_capped`
CAP_BYTES = 1 << 30


# massprop props in a process that reports its own peak memory on its last line. The
# peak is VmHWM, this process image's own: getrusage's ru_maxrss keeps the peak of the
# image before exec, the forked copy of the test runner, which is hundreds of MiB once
# the simulators and frameworks are imported, and so measures the runner, not massprop.
# The cap is set by the child itself: a preexec_fn would fork the runner, which JAX (once
# imported) warns may deadlock.
_LAUNCH = """
import resource, sys
resource.setrlimit(resource.RLIMIT_AS, (int(sys.argv[1]), int(sys.argv[1])))
from massprop.cli import main
try:
    code = main(["props", *sys.argv[2:]])
finally:
    with open("/proc/self/status") as status:
        peak = next(int(line.split()[1]) for line in status if line.startswith("VmHWM:"))
    print(f"peak-rss-kib {peak}", file=sys.stderr)
sys.exit(code)
"""


def props_capped(path: str, *flags: str, timeout: float = 10) -> tuple[int, str, str, float]:
    """Exit code, stdout, stderr and peak memory (MiB) of ``massprop props path
    *flags``, under an address-space cap of :data:`CAP_BYTES` and ``timeout`` s."""
    r = subprocess.run(
        [sys.executable, "-c", _LAUNCH, str(CAP_BYTES), path, *flags],
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    *lines, last = r.stderr.rstrip("\n").split("\n")
    assert last.startswith("peak-rss-kib "), r.stderr[-500:]
    return r.returncode, r.stdout, "\n".join(lines), int(last.split()[1]) / 1024


def box(size=(1.0, 1.0, 1.0), center=(0.0, 0.0, 0.0)):
    """Axis-aligned box: 8 vertices, 12 outward triangles."""
    s = np.array(
        [
            [-1, -1, -1],
            [1, -1, -1],
            [-1, 1, -1],
            [1, 1, -1],
            [-1, -1, 1],
            [1, -1, 1],
            [-1, 1, 1],
            [1, 1, 1],
        ],
        dtype=float,
    )
    v = np.asarray(center) + 0.5 * s * np.asarray(size)
    quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    f = np.array([t for q in quads for t in ([q[0], q[1], q[2]], [q[0], q[2], q[3]])])
    return v, f


def tetrahedron():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return v, f


def rotation(seed: int) -> np.ndarray:
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def lumpy(n: int = 12, seed: int = 0):
    """An asymmetric closed body: a deformed octahedron-subdivided sphere."""
    rng = np.random.default_rng(seed)
    v, f = _icosphere(n)
    k = 1.0 + 0.25 * np.sin(3 * v[:, 0]) * np.cos(2 * v[:, 1] + 1) + 0.01 * rng.random(len(v))
    v = v * k[:, None] * np.array([1.3, 0.8, 0.6]) + np.array([0.1, 0.0, 0.2]) * v[:, :1] ** 2
    return v, f


def sheet(profile, thickness: float, width: float, slices: int = 6):
    """Sheet metal: a wall of ``thickness`` bent along the 2-D polyline ``profile``
    (mitred at the corners), extruded over ``width`` along z in ``slices`` slices (the big
    faces split, as CAD exporters do). Closed and outward; its volume is the profile's
    length × thickness × width."""
    pts = np.asarray(profile, dtype=float)
    m = len(pts)
    d = np.diff(pts, axis=0)
    d /= np.linalg.norm(d, axis=1)[:, None]
    normals = np.stack([-d[:, 1], d[:, 0]], 1)
    n = np.empty((m, 2))
    n[0], n[-1] = normals[0], normals[-1]
    for i in range(1, m - 1):
        s = normals[i - 1] + normals[i]
        s /= np.linalg.norm(s)
        n[i] = s / np.dot(s, normals[i])
    ring = np.concatenate([pts + 0.5 * thickness * n, (pts - 0.5 * thickness * n)[::-1]])
    k = len(ring)
    v = np.array([[x, y, z] for z in np.linspace(0.0, width, slices + 1) for x, y in ring])

    def at(s: int, i: int) -> int:
        return s * k + i % k

    f = []
    for s in range(slices):
        for i in range(k):
            a, b, c, e = at(s, i), at(s, i + 1), at(s + 1, i + 1), at(s + 1, i)
            f += [[a, e, c], [a, c, b]]
    for s, outward in ((0, True), (slices, False)):
        for i in range(m - 1):
            o0, o1, i0, i1 = at(s, i), at(s, i + 1), at(s, k - 1 - i), at(s, k - 2 - i)
            for t in ([o0, o1, i1], [o0, i1, i0]):
                f.append(t if outward else t[::-1])
    return v, np.array(f)


def bracket(thickness: float = 0.3, bend_segments: int = 8):
    """An L bracket of sheet metal (flanges 60 and 35, a 90° bend of inner radius
    2 × thickness), 40 wide: thin walls, ``Σ|det|`` tens of times the volume."""
    r = 2.0 * thickness
    pts = [(0.0, 0.0), (60.0, 0.0)]
    for k in range(1, bend_segments + 1):
        a = -np.pi / 2 + k * (np.pi / 2) / bend_segments
        pts.append((60.0 + r * np.cos(a), r + r * np.sin(a)))
    pts.append((60.0 + r, 35.0))
    return sheet(pts, thickness, 40.0, slices=12)


def hollow(v, f, wall: float):
    """The thin shell of a star-shaped solid: the surface and a copy shrunk towards its
    centroid by ``wall`` (as a fraction of the size), turned inside out."""
    c = v.mean(axis=0)
    inner = c + (v - c) * (1.0 - wall)
    return np.concatenate([v, inner]), np.concatenate([f, f[:, ::-1] + len(v)])


def _icosphere(subdivisions: int):
    """A UV sphere with `subdivisions` rings (closed, outward)."""
    rings, seg = max(subdivisions, 3), 2 * max(subdivisions, 3)
    pts = [[0.0, 0.0, 1.0]]
    for i in range(1, rings):
        th = np.pi * i / rings
        for j in range(seg):
            ph = 2 * np.pi * j / seg
            pts.append([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
    pts.append([0.0, 0.0, -1.0])
    south = len(pts) - 1

    def at(i, j):
        return 1 + (i - 1) * seg + j % seg

    tris = []
    for j in range(seg):
        tris.append([0, at(1, j), at(1, j + 1)])
        tris.append([south, at(rings - 1, j + 1), at(rings - 1, j)])
    for i in range(1, rings - 1):
        for j in range(seg):
            a, b, c, d = at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)
            tris += [[a, c, d], [a, d, b]]
    return np.array(pts), np.array(tris)


def write_ascii_stl(path: os.PathLike, v, f, name="part") -> None:
    with open(path, "w") as fh:
        fh.write(f"solid {name}\n")
        for t in f:
            fh.write("  facet normal 0 0 0\n    outer loop\n")
            for i in t:
                fh.write(f"      vertex {float(v[i][0])!r} {float(v[i][1])!r} {float(v[i][2])!r}\n")
            fh.write("    endloop\n  endfacet\n")
        fh.write(f"endsolid {name}\n")


def write_binary_stl(path: os.PathLike, v, f, header=b"binary") -> None:
    tri = np.asarray(v, dtype="<f4")[np.asarray(f)]
    rec = np.zeros(len(tri), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    rec["v"] = tri
    with open(path, "wb") as fh:
        fh.write(header.ljust(80, b" "))
        fh.write(np.uint32(len(tri)).tobytes())
        fh.write(rec.tobytes())


def write_obj(path: os.PathLike, v, f) -> None:
    with open(path, "w") as fh:
        for p in v:
            fh.write(f"v {float(p[0])!r} {float(p[1])!r} {float(p[2])!r}\n")
        for t in f:
            fh.write("f " + " ".join(str(int(i) + 1) for i in t) + "\n")


@pytest.fixture
def cube_stl(tmp_path):
    v, f = box((2.0, 3.0, 4.0), (1.0, 1.5, 2.0))
    p = tmp_path / "cube.stl"
    write_binary_stl(p, v, f)
    return p


# --- the doctor's models (tests/doctoring.py has its helpers) ----------------------------

_ROBOTS = Path(__file__).resolve().parent.parent / "data" / "robots"


def _cli_main(argv):
    from massprop.cli import main

    return main(argv)


@pytest.fixture()
def r2d2(tmp_path):
    """urdf_tutorial's 07-physics.urdf with its meshes, its inertials filled by massprop
    (aluminium): the model every URDF fault is planted in."""
    shutil.copytree(_ROBOTS / "urdf_tutorial", tmp_path / "urdf_tutorial")
    urdf = tmp_path / "urdf_tutorial" / "urdf" / "07-physics.urdf"
    filled = tmp_path / "filled.urdf"
    pk = f"urdf_tutorial={tmp_path / 'urdf_tutorial'}"
    assert (
        _cli_main(
            ["fill", str(urdf), "--package-path", pk, "--material", "aluminium", "-o", str(filled)]
        )
        == 0
    )
    return filled, pk


@pytest.fixture()
def omx(tmp_path):
    """ROBOTIS OpenMANIPULATOR-X (MJCF, MuJoCo Menagerie layout) filled by massprop."""
    shutil.copytree(_ROBOTS / "open_manipulator_x", tmp_path / "omx")
    xml = tmp_path / "omx" / "open_manipulator_x.xml"
    filled = tmp_path / "omx" / "filled.xml"
    assert _cli_main(["fill", str(xml), "--mass-from-model", "-o", str(filled)]) == 0
    return filled
