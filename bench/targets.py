"""The performance targets of the checked path, each measured in this run and printed
with "met" or "not met": the checked path against the unchecked kernel at every size,
small meshes against libigl, the certified bounds against the checked call, a thin body
against a thick one, the command line, batch runs over a generated dataset, and
the cost per triangle from 1 k to 10 M triangles.

    python bench/targets.py     # or: make bench (after the other benchmarks)

Every figure is min / median / max over the runs (TARGET_RUNS, default 9). Set
TARGET_FILES (default 1000) for the size of the batch dataset.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from typing import Any

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from compare import torus  # noqa: E402

import massprop  # noqa: E402

RUNS = int(os.environ.get("TARGET_RUNS", "9"))
FILES = int(os.environ.get("TARGET_FILES", "1000"))
verdicts: list[tuple[str, str, bool]] = []


def spread(fn: Callable[[], Any], runs: int = RUNS) -> tuple[float, float, float]:
    """(min, median, max) seconds of ``fn()`` after one warm-up run."""
    fn()
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times), float(np.median(times)), max(times)


def ms(t: tuple[float, float, float]) -> str:
    return " / ".join(f"{x * 1e3:.3g}" for x in t)


def verdict(target: str, measured: str, met: bool) -> None:
    verdicts.append((target, measured, met))


def paths(v: np.ndarray, f: np.ndarray, runs: int) -> tuple[tuple[float, float, float], ...]:
    """The unchecked kernel, the checked path and the check alone on one mesh."""
    u = spread(lambda: massprop.mass_properties((v, f), check=False), runs)
    c = spread(lambda: massprop.mass_properties((v, f)), runs)
    k = spread(lambda: massprop.check((v, f)), runs)
    return u, c, k


def libigl(igl: Any, v: np.ndarray, f: np.ndarray, runs: int) -> tuple[float, float, float]:
    f64 = f.astype(np.int64)
    return spread(lambda: igl.moments(v, f64), runs)


def checked_against_unchecked() -> None:
    """Targets 1 and 2: the checked path within 3x of the kernel at every size; at 10 k
    the kernel as fast as libigl and the checked path at least half as fast."""
    try:
        import igl
    except ImportError:
        igl = None
    print("\n## 1-2. Checked against unchecked (torus), ms: min / median / max\n")
    print("| triangles | unchecked | checked | check alone | checked / unchecked | libigl |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: |")
    for n in (1_000, 10_000, 200_000, 2_000_000):
        v, f = torus(n)
        runs = RUNS if n < 2_000_000 else max(3, RUNS // 2)
        u, c, k = paths(v, f, runs)
        g = libigl(igl, v, f, runs) if igl else None
        ratio = c[1] / u[1]
        print(f"| {len(f)} | {ms(u)} | {ms(c)} | {ms(k)} | {ratio:.2f}x | {ms(g) if g else '-'} |")
        verdict(f"checked within 3x of unchecked, {len(f)} triangles", f"{ratio:.2f}x", ratio <= 3)
        if n == 10_000 and g:
            verdict(
                "10 k: unchecked at least as fast as libigl",
                f"{g[1] / u[1]:.2f}x libigl's speed",
                u[1] <= g[1],
            )
            verdict(
                "10 k: checked at least half as fast as libigl",
                f"{g[1] / c[1]:.2f}x libigl's speed",
                c[1] <= 2 * g[1],
            )


def call(v: np.ndarray, f: np.ndarray, **options: Any) -> Callable[[], Any]:
    """``mass_properties`` of one mesh with ``options``, to be timed."""
    return lambda: massprop.mass_properties((v, f), **options)


def bounds_and_thin_parts() -> None:
    """The double-double pass: error_bounds=True within 1.5x of the checked call from 1 k
    to 10 M triangles, and a body past the thin-part threshold (the noisy blob, whose
    determinants cancel: Σ|det| = 9.3 V) within 3x of one below it (1 % noise)."""
    print("\n## Certified bounds against the checked call (torus), ms: min / median / max\n")
    print("| triangles | checked | error_bounds=True | bounds / checked |")
    print("| ---: | ---: | ---: | ---: |")
    for n in (1_000, 10_000, 200_000, 2_000_000, 10_000_000):
        v, f = torus(n)
        runs = RUNS if n < 2_000_000 else max(3, RUNS // (2 + n // 2_000_000))
        c = spread(call(v, f), runs)
        b = spread(call(v, f, error_bounds=True), runs)
        ratio = b[1] / c[1]
        print(f"| {len(f)} | {ms(c)} | {ms(b)} | {ratio:.2f}x |")
        verdict(
            f"error bounds within 1.5x of the checked call, {len(f)} triangles",
            f"{ratio:.2f}x",
            ratio <= 1.5,
        )
    print("\n## Past the thin-part threshold, 2 M triangles, unchecked, ms\n")
    print("| torus | time |")
    print("| --- | ---: |")
    times = {}
    for label, noise in (("1 % noise (below the threshold)", 0.01), ("5 % noise (past it)", 0.05)):
        v, f = torus(2_000_000, noise)
        times[noise] = spread(call(v, f, check=False), RUNS)
        print(f"| {label} | {ms(times[noise])} |")
    ratio = times[0.05][1] / times[0.01][1]
    verdict("a thin body within 3x of one below the threshold, 2 M", f"{ratio:.2f}x", ratio <= 3)


def wall(cmd: list[str], runs: int = RUNS) -> tuple[float, float, float]:
    return spread(lambda: subprocess.run(cmd, capture_output=True, check=True), runs)


def command_line(folder: str) -> None:
    """Target 3: `massprop props` on a 2 M-triangle binary STL at >= 400 MB/s end to
    end, and on a 1 k-triangle OBJ in <= 80 ms, without importing numpy."""
    print("\n## 3. The command line, wall time of a new process, ms: min / median / max\n")
    exe = [sys.executable, "-m", "massprop", "props"]
    small = os.path.join(folder, "torus-1k.obj")
    massprop.save(massprop.Mesh(*torus(1_000)), small)
    big = os.path.join(folder, "blob-2m.stl")
    massprop.save(massprop.Mesh(*torus(2_000_000, 0.05)), big)
    size = os.path.getsize(big)
    bare = wall([sys.executable, "-c", "pass"])
    t_small = wall([*exe, small])
    t_big = wall([*exe, big, "--format", "json"], max(3, RUNS // 2))
    code = (
        f"import sys; from massprop.cli import main; main(['props', {small!r}]); "
        "print('numpy' in sys.modules)"
    )
    numpy_loaded = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True
    ).stdout.split()[-1]
    print("| run | ms | note |")
    print("| --- | ---: | --- |")
    print(f"| `python -c pass` | {ms(bare)} | the interpreter alone |")
    print(f"| `massprop props` 1 k-triangle OBJ | {ms(t_small)} | numpy imported: {numpy_loaded} |")
    print(
        f"| `massprop props --format json` 2 M-triangle binary STL, {size / 2**20:.0f} MiB | "
        f"{ms(t_big)} | {size / t_big[1] / 1e6:.0f} MB/s |"
    )
    verdict("props, 1 k-triangle OBJ, <= 80 ms", f"{t_small[1] * 1e3:.0f} ms", t_small[1] <= 0.08)
    verdict(
        "props prints without importing numpy",
        f"numpy imported: {numpy_loaded}",
        numpy_loaded == "False",
    )
    rate = size / t_big[1] / 1e6
    verdict("props, 2 M-triangle STL, >= 400 MB/s end to end", f"{rate:.0f} MB/s", rate >= 400)


def dataset(folder: str) -> tuple[list[str], int]:
    """FILES meshes of 1 k-100 k triangles (log-uniform), in STL, OBJ, PLY and GLB,
    one in ten broken (one in twenty has a face removed, another the file cut short)."""
    rng = np.random.default_rng(1)
    paths, size = [], 0
    for k in range(FILES):
        n = int(np.exp(rng.uniform(np.log(1_000), np.log(100_000))))
        v, f = torus(n, 0.02)
        v = v * rng.uniform(0.5, 2.0, 3)
        ext = ("stl", "obj", "ply", "glb")[k % 4]
        path = os.path.join(folder, f"m{k:04d}.{ext}")
        if k % 20 == 7:
            f = f[1:]  # open: refused
        massprop.save(massprop.Mesh(v, f), path)
        if k % 20 == 13:
            with open(path, "r+b") as fh:  # cut short: an error
                fh.truncate(os.path.getsize(path) // 2)
        paths.append(path)
        size += os.path.getsize(path)
    return paths, size


def batch_runs(folder: str) -> None:
    """Target 4: `massprop batch --jobs 2` at >= 1.7x its one-job rate, and at >= 20x a
    plain loop of trimesh.load + mass_properties over the same files."""
    data = os.path.join(folder, "dataset")
    os.makedirs(data)
    t = time.perf_counter()
    paths, size = dataset(data)
    made = time.perf_counter() - t
    print(
        f"\n## 4. Batch over {len(paths)} generated meshes (1 k-100 k triangles, STL/OBJ/"
        f"PLY/GLB, 1 in 10 broken), {size / 2**20:.0f} MiB, made in {made:.0f} s\n"
    )
    print("| run | s | files/s | MB/s |")
    print("| --- | ---: | ---: | ---: |")
    rates = {}
    for jobs in (1, 2):
        out = os.path.join(folder, f"results-{jobs}.jsonl")
        cmd = [sys.executable, "-m", "massprop", "batch", data, "--out", out, "--overwrite"]
        t = time.perf_counter()
        subprocess.run([*cmd, "--jobs", str(jobs), "--no-progress"], capture_output=True)
        dt = time.perf_counter() - t
        rates[jobs] = len(paths) / dt
        print(
            f"| `massprop batch --jobs {jobs}` | {dt:.1f} | {rates[jobs]:.0f} | "
            f"{size / dt / 1e6:.0f} |"
        )
    try:
        import trimesh
    except ImportError:
        trimesh = None
    if trimesh is not None:
        t = time.perf_counter()
        for p in paths:
            try:
                m = trimesh.load(p, force="mesh")
                _ = m.mass_properties
            except Exception:  # a broken file: skipped, as a loop would
                pass
        dt = time.perf_counter() - t
        rates[0] = len(paths) / dt
        print(
            f"| loop of `trimesh.load` + `mass_properties` | {dt:.1f} | {rates[0]:.0f} | "
            f"{size / dt / 1e6:.0f} |"
        )
    verdict(
        "batch --jobs 2 >= 1.7x --jobs 1", f"{rates[2] / rates[1]:.2f}x", rates[2] >= 1.7 * rates[1]
    )
    if 0 in rates:
        verdict(
            "batch --jobs 2 >= 20x a trimesh loop",
            f"{rates[2] / rates[0]:.1f}x",
            rates[2] >= 20 * rates[0],
        )


def cost_table() -> None:
    """Target 5: time per triangle from 1 k to 10 M triangles, checked and unchecked."""
    print("\n## 5. Cost per triangle (torus), ns, median of the runs\n")
    print("| triangles | unchecked | checked | check alone |")
    print("| ---: | ---: | ---: | ---: |")
    for n in (1_000, 3_000, 10_000, 30_000, 100_000, 300_000, 1_000_000, 3_000_000, 10_000_000):
        v, f = torus(n)
        runs = max(3, RUNS // (1 + n // 1_000_000))
        u, c, k = (t[1] for t in paths(v, f, runs))
        m = len(f)
        print(f"| {m} | {u / m * 1e9:.1f} | {c / m * 1e9:.1f} | {k / m * 1e9:.1f} |")
    verdict("a cost table from 1 k to 10 M triangles", "printed above", True)


def main() -> None:
    print(
        f"{os.cpu_count()} CPUs, {time.strftime('%Y-%m-%d %H:%M')}, kernel path "
        f"{massprop.simd_path()}, {RUNS} runs per figure"
    )
    checked_against_unchecked()
    bounds_and_thin_parts()
    with tempfile.TemporaryDirectory() as folder:
        command_line(folder)
        batch_runs(folder)
    cost_table()
    print("\n## Targets\n")
    print("| target | measured | |")
    print("| --- | --- | --- |")
    for target, measured, met in verdicts:
        print(f"| {target} | {measured} | {'met' if met else 'not met'} |")


if __name__ == "__main__":
    main()
