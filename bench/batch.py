"""Batch throughput: files/s and MB/s on a folder of many small meshes and on one of
fewer large ones, for the in-process loop, `batch` with threads and with processes (1 and
2 jobs), and a Dask LocalCluster with 1 and 2 workers. Run by `make bench`; prints
tables."""

from __future__ import annotations

import os
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import massprop
from massprop._batch.discovery import discover
from massprop._batch.records import Options, process_file

SETS = [("small", 600, 8, 32), ("large", 30, 150, 160)]  # name, files, rings from, to


def sphere(rings: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    seg = 2 * rings
    th = np.pi * np.arange(1, rings)[:, None] / rings
    ph = 2 * np.pi * np.arange(seg)[None, :] / seg
    ring = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th) + 0 * ph], -1)
    v = np.vstack([[0, 0, 1], ring.reshape(-1, 3), [0, 0, -1]]) * rng.uniform(0.5, 2.0, 3)
    south = len(v) - 1

    def at(i: int, j: int) -> int:
        return 1 + (i - 1) * seg + j % seg

    f = [[0, at(1, j), at(1, j + 1)] for j in range(seg)]
    f += [[south, at(rings - 1, j + 1), at(rings - 1, j)] for j in range(seg)]
    for i in range(1, rings - 1):
        for j in range(seg):
            a, b, c, d = at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)
            f += [[a, c, d], [a, d, b]]
    return v, np.array(f)


def build(folder: str, n: int, lo: int, hi: int) -> int:
    size = 0
    for k in range(n):
        v, f = sphere(lo + k % (hi - lo), k)
        path = os.path.join(folder, f"m{k:05d}.{['stl', 'obj', 'ply', 'glb'][k % 4]}")
        massprop.save(massprop.Mesh(v, f), path.replace(".glb", ".glb"))
        size += os.path.getsize(path)
    return size


def timed(label: str, run, files: int, size: int) -> None:  # type: ignore[no-untyped-def]
    t = time.perf_counter()
    n = sum(1 for _ in run())
    dt = time.perf_counter() - t
    assert n == files, (label, n, files)
    print(f"| {label:<30} | {files / dt:>8.0f} | {size / dt / 1e6:>7.1f} | {dt:>6.2f} |")


def main() -> None:
    for name, n, lo, hi in SETS:
        with tempfile.TemporaryDirectory() as folder:
            run_set(name, folder, build(folder, n, lo, hi), lo, hi)


def run_set(name: str, folder: str, size: int, lo: int, hi: int) -> None:
    files = discover([folder])
    opts = Options(timeout=600.0)
    print(
        f"\n{name}: {len(files)} files, {size / 1e6:.1f} MB (STL, OBJ, PLY, GLB spheres of "
        f"{4 * lo * (lo - 1)}-{4 * (hi - 1) * (hi - 2)} triangles), {os.cpu_count()} CPUs\n"
    )
    print("| run                            |  files/s |    MB/s |      s |")
    print("| --- | ---: | ---: | ---: |")
    timed("in process, serial", lambda: (process_file(f, opts) for f in files), len(files), size)

    def threaded():  # type: ignore[no-untyped-def]
        with ThreadPoolExecutor(2) as ex:
            yield from ex.map(lambda f: process_file(f, opts), files)

    timed("in process, 2 threads", threaded, len(files), size)
    for workers in ("threads", "processes"):
        for jobs in (1, 2):
            timed(
                f"batch {workers}, --jobs {jobs}",
                lambda jobs=jobs, w=workers: massprop.batch([folder], jobs=jobs, workers=w),
                len(files),
                size,
            )
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        print("(dask not installed: pip install 'massprop[dask]')")
        return
    for workers in (1, 2):
        with (
            LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
            ) as cluster,
            Client(cluster) as client,
        ):
            client.submit(lambda: 0).result()  # workers up before timing
            timed(
                f"dask LocalCluster, {workers} worker(s)",
                lambda client=client: massprop.batch([folder], client=client),
                len(files),
                size,
            )


if __name__ == "__main__":
    sys.exit(main())
