"""Mass properties of many files: one flat record per file, whatever happens to it.

Each file is read and integrated in a worker (a local process, or a task on a Dask
cluster); a file that fails costs one record with its status and message, a file that
takes longer than the timeout costs one ``timeout`` record (a local worker is killed and
replaced; on Dask the task stops waiting and its thread is abandoned), never the run.
"""

from __future__ import annotations

import glob
import json
import math
import multiprocessing as mp
import os
import threading
import time
from collections import deque
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from typing import Any, Optional

from . import _core
from ._core import MassPropError, MeshError
from ._mesh import Mesh, load, parse
from ._props import check, mass_properties, moments_with_warnings

STATUSES = ("ok", "repaired", "refused", "error", "timeout")

CHECK_FIELDS = (
    "vertices",
    "faces",
    "welded_vertices",
    "watertight",
    "consistently_oriented",
    "outward",
    "manifold",
    "boundary_edges",
    "nonmanifold_edges",
    "nonmanifold_vertices",
    "inconsistent_edges",
    "degenerate_faces",
    "components",
)
REPAIR_FIELDS = (
    "holes_closed",
    "faces_added",
    "area_added",
    "faces_reoriented",
    "components_flipped",
)
AXES = ("x", "y", "z")


def moment_columns(order: Optional[int]) -> list[str]:
    """The moment columns ``m_p_q_r`` (central moments, per unit density)."""
    if order is None:
        return []
    out = []
    for n in range(order + 1):
        for p in range(n, -1, -1):
            for q in range(n - p, -1, -1):
                out.append(f"m_{p}_{q}_{n - p - q}")
    return out


def columns(order: Optional[int] = None) -> list[tuple[str, str]]:
    """Every record field and its type (str, float, int, bool, list)."""
    cols = [
        ("file", "str"),
        ("size", "int"),
        ("mtime", "float"),
        ("status", "str"),
        ("error", "str"),
        ("warnings", "list"),
        ("check_ok", "bool"),
    ]
    cols += [
        (
            c,
            "bool"
            if c in ("watertight", "consistently_oriented", "outward", "manifold")
            else "int",
        )
        for c in CHECK_FIELDS
    ]
    cols += [
        ("unit", "str"),
        ("volume", "float"),
        ("area", "float"),
        ("mass", "float"),
        ("density", "float"),
    ]
    cols += [(f"com_{a}", "float") for a in AXES]
    cols += [(f"i{a}{b}", "float") for a, b in ("xx", "yy", "zz", "xy", "xz", "yz")]
    cols += [(f"principal_{k}", "float") for k in (1, 2, 3)]
    cols += [(f"axis_{k}_{a}", "float") for k in (1, 2, 3) for a in AXES]
    cols += [(f"radius_{k}", "float") for k in (1, 2, 3)]
    cols += [("positive_definite", "bool"), ("triangle_inequality", "bool")]
    cols += [(r, "float" if r == "area_added" else "int") for r in REPAIR_FIELDS]
    cols += [(m, "float") for m in moment_columns(order)]
    return cols


@dataclass(frozen=True)
class Options:
    """What to compute for every file (picklable, sent to the workers)."""

    density: Any = 1.0
    unit: Optional[str] = None
    close_holes: bool = False
    order: Optional[int] = None
    timeout: float = 60.0


def stat(path: str) -> tuple[int, float]:
    """Size and modification time of a local path or an fsspec URL (0, 0.0 if unknown)."""
    if "://" in path and not path.startswith("file://"):
        try:
            import fsspec

            info = fsspec.open(path).fs.info(path)
            mtime = info.get("mtime") or info.get("LastModified") or 0.0
            if hasattr(mtime, "timestamp"):
                mtime = mtime.timestamp()
            return int(info.get("size") or 0), float(mtime)
        except Exception:  # noqa: BLE001 - any filesystem error: unknown
            return 0, 0.0
    try:
        st = os.stat(path.removeprefix("file://"))
    except OSError:
        return 0, 0.0
    return st.st_size, st.st_mtime


def _read(path: str) -> Mesh:
    if "://" in path and not path.startswith("file://"):
        try:
            import fsspec
        except ImportError:
            raise MassPropError(
                f"{path}: reading URLs needs fsspec (pip install massprop[dask])"
            ) from None
        with fsspec.open(path, "rb") as fh:
            return parse(path, fh.read())
    return load(path.removeprefix("file://"))


def process_file(path: str, options: Options) -> dict[str, Any]:
    """The record of one file. Never raises: every failure is a status and a message."""
    size, mtime = stat(path)
    rec: dict[str, Any] = {"file": path, "size": size, "mtime": mtime, "warnings": []}
    try:
        mesh = _read(path)
    except (MassPropError, OSError) as err:
        return {**rec, "status": "error", "error": _message(path, err)}
    except Exception as err:  # noqa: BLE001 - a record, never a dead run
        return {**rec, "status": "error", "error": f"{type(err).__name__}: {err}"}
    try:
        p = mass_properties(
            mesh, density=options.density, unit=options.unit, close_holes=options.close_holes
        )
    except MassPropError as err:
        # the surface check is part of mass_properties; a refused mesh gets its own
        status = "refused" if isinstance(err, MeshError) else "error"
        try:
            rec.update(_check_fields(check(mesh)))
        except MassPropError:
            pass
        return {**rec, "status": status, "error": str(err)}
    if p.check is not None:
        rec.update(_check_fields(p.check))
    rec.update(_props_fields(p))
    if options.order is not None:
        m, _ = moments_with_warnings(
            mesh, options.order, about="centroid", close_holes=options.close_holes
        )
        rec.update({f"m_{a}_{b}_{c}": v for (a, b, c), v in m.items()})
    repaired = bool(p.warnings) or any(p.repairs.get(k) for k in REPAIR_FIELDS)
    rec["status"] = "repaired" if repaired else "ok"
    return rec


def _message(path: str, err: BaseException) -> str:
    if isinstance(err, FileNotFoundError):
        return f"{path}: no such file"
    if isinstance(err, OSError) and err.strerror:
        return f"{path}: {err.strerror}"
    return str(err)


def _check_fields(r: Any) -> dict[str, Any]:
    d = {k: getattr(r, k) for k in CHECK_FIELDS}
    d["check_ok"] = r.ok
    return d


def _props_fields(p: Any) -> dict[str, Any]:
    d: dict[str, Any] = {
        "unit": p.unit,
        "volume": p.volume,
        "area": p.area,
        "mass": p.mass,
        "density": p.density,
        "warnings": list(p.warnings),
        "positive_definite": p.positive_definite,
        "triangle_inequality": p.triangle_inequality,
    }
    for k, a in enumerate(AXES):
        d[f"com_{a}"] = float(p.center_of_mass[k])
    i = p.inertia
    d.update(ixx=i[0, 0], iyy=i[1, 1], izz=i[2, 2], ixy=i[0, 1], ixz=i[0, 2], iyz=i[1, 2])
    for k in range(3):
        d[f"principal_{k + 1}"] = float(p.principal_moments[k])
        d[f"radius_{k + 1}"] = float(p.radii_of_gyration[k])
        for j, a in enumerate(AXES):
            d[f"axis_{k + 1}_{a}"] = float(p.principal_axes[j, k])
    for r in REPAIR_FIELDS:
        d[r] = p.repairs.get(r)
    return {k: (float(v) if hasattr(v, "dtype") else v) for k, v in d.items()}


def failure_record(path: str, status: str, error: str) -> dict[str, Any]:
    """The record of a file whose worker gave no result."""
    size, mtime = stat(path)
    return {
        "file": path,
        "size": size,
        "mtime": mtime,
        "warnings": [],
        "status": status,
        "error": error,
    }


def timeout_record(path: str, options: Options) -> dict[str, Any]:
    return failure_record(
        path,
        "timeout",
        f"no result after {options.timeout:g} s (a hostile or huge file?); its worker was stopped",
    )


def discover(inputs: Sequence[str]) -> list[str]:
    """Files named, matched by a glob, or found (recursively, by known mesh extension)
    under a directory; URLs are passed through. Sorted within each input, deduplicated."""
    exts = tuple(_core.supported_extensions())
    out: list[str] = []
    seen = set()

    def add(p: str) -> None:
        if p not in seen:
            seen.add(p)
            out.append(p)

    for item in inputs:
        if "://" in item and not item.startswith("file://"):
            add(item)
        elif any(c in item for c in "*?["):
            for p in sorted(glob.glob(item, recursive=True)):
                if not os.path.isdir(p):
                    add(p)
        elif os.path.isdir(item):
            found = []
            for root, dirs, files in os.walk(item):
                dirs.sort()
                found += [os.path.join(root, f) for f in files if f.lower().endswith(exts)]
            for p in sorted(found):
                add(p)
        else:
            add(item)
    return out


def _worker(conn: Connection, options: Options) -> None:
    os.environ.setdefault("RAYON_NUM_THREADS", "1")
    while True:
        try:
            path = conn.recv()
        except EOFError:
            return
        if path is None:
            return
        conn.send(process_file(path, options))


@dataclass
class _Slot:
    proc: Any
    conn: Connection
    path: Optional[str] = None
    started: float = 0.0


@dataclass
class _LocalPool:
    jobs: int
    options: Options
    slots: list[_Slot] = field(default_factory=list)

    def _spawn(self) -> _Slot:
        ctx = mp.get_context("spawn")
        parent, child = ctx.Pipe()
        proc = ctx.Process(target=_worker, args=(child, self.options), daemon=True)
        proc.start()
        child.close()
        return _Slot(proc, parent)

    def _replace(self, slot: _Slot) -> None:
        slot.proc.kill()
        slot.proc.join()
        slot.conn.close()
        self.slots[self.slots.index(slot)] = self._spawn()

    def run(self, paths: Iterable[str]) -> Iterator[dict[str, Any]]:
        todo = deque(paths)
        self.slots = [self._spawn() for _ in range(max(1, min(self.jobs, len(todo))))]
        try:
            while True:
                for s in self.slots:
                    if s.path is None and todo:
                        s.path, s.started = todo.popleft(), time.monotonic()
                        s.conn.send(s.path)
                busy = [s for s in self.slots if s.path is not None]
                if not busy:
                    return
                now = time.monotonic()
                wait_for = min(s.started + self.options.timeout - now for s in busy)
                ready = wait([s.conn for s in busy], timeout=max(0.0, wait_for))
                for s in busy:
                    if s.conn in ready:
                        path = s.path
                        try:
                            rec = s.conn.recv()
                        except (EOFError, OSError):
                            rec = failure_record(
                                path or "",
                                "error",
                                "the worker process died while reading this file",
                            )
                            self._replace(s)
                        s.path = None
                        yield rec
                    elif time.monotonic() - s.started >= self.options.timeout:
                        path = s.path
                        self._replace(s)
                        yield timeout_record(path or "", self.options)
        finally:
            for s in self.slots:
                if s.path is None:
                    try:
                        s.conn.send(None)
                        s.proc.join(timeout=2)
                    except OSError:
                        pass
                if s.proc.is_alive():
                    s.proc.kill()
                    s.proc.join()


def _threaded(jobs: int, options: Options, paths: Iterable[str]) -> Iterator[dict[str, Any]]:
    """``jobs`` worker threads take files from a queue (the GIL is released while the
    core reads and integrates). A file past the timeout gets its record; its thread is
    abandoned (it stops at its next file) and a fresh one takes its place."""
    import queue

    todo: queue.Queue[str] = queue.Queue()
    for p in paths:
        todo.put(p)
    remaining = todo.qsize()
    done: queue.Queue[tuple[int, dict[str, Any]]] = queue.Queue()
    lock = threading.Lock()
    running: dict[int, tuple[str, float]] = {}  # live thread id -> its file and start
    abandoned: set[int] = set()
    ids = iter(range(1 << 62))

    def work(me: int) -> None:
        while True:
            with lock:
                if me in abandoned:
                    return
                try:
                    path = todo.get_nowait()
                except queue.Empty:
                    running.pop(me, None)
                    return
                running[me] = (path, time.monotonic())
            rec = process_file(path, options)
            with lock:
                if me in abandoned:
                    return
                # off the running list before the record is seen, so a file that ends
                # just at the timeout is not also declared late
                running.pop(me, None)
                done.put((me, rec))

    def spawn() -> None:
        threading.Thread(target=work, args=(next(ids),), daemon=True).start()

    for _ in range(min(jobs, remaining)):
        spawn()
    while remaining:
        with lock:
            starts = [start for _, start in running.values()]
        wait_for = (min(starts) + options.timeout - time.monotonic()) if starts else 0.05
        try:
            me, rec = done.get(timeout=max(0.01, wait_for))
        except queue.Empty:
            now = time.monotonic()
            with lock:
                late = [
                    (t, p) for t, (p, start) in running.items() if now - start >= options.timeout
                ]
                for t, _ in late:
                    del running[t]
                    abandoned.add(t)
            for _, path in late:
                remaining -= 1
                yield timeout_record(path, options)
                spawn()
            continue
        with lock:
            if me in abandoned:
                continue
        remaining -= 1
        yield rec


def _dask_task(path: str, options: Options) -> dict[str, Any]:
    """On a Dask worker: the record, or a timeout record after ``options.timeout``."""
    box: list[dict[str, Any]] = []
    t = threading.Thread(target=lambda: box.append(process_file(path, options)), daemon=True)
    t.start()
    t.join(options.timeout)
    return box[0] if box else timeout_record(path, options)


def batch(
    paths: Sequence[str],
    *,
    density: Any = 1.0,
    unit: Optional[str] = None,
    close_holes: bool = False,
    order: Optional[int] = None,
    timeout: float = 60.0,
    jobs: Optional[int] = None,
    workers: str = "threads",
    client: Any = None,
    skip: Optional[set[tuple[str, int, float]]] = None,
) -> Iterator[dict[str, Any]]:
    """Records of the mass properties of many files, as they complete.

    Parameters
    ----------
    paths : sequence of str
        Files, directories (walked recursively for mesh extensions), globs, or fsspec URLs
        (``s3://...``, read by the workers).
    density, unit, close_holes
        As :func:`mass_properties`.
    order : int, optional
        Also the central moments up to this order (columns ``m_p_q_r``, mesh units, per
        unit density).
    timeout : float
        Seconds a file may take; then it gets a ``timeout`` record.
    jobs : int, optional
        Files in flight locally (default: the number of CPUs).
    workers : {"threads", "processes"}
        Local threads (faster: the core releases the GIL; a file past the timeout has its
        thread abandoned) or processes (isolated: a file past the timeout has its
        process killed and replaced).
    client : dask.distributed.Client, optional
        Run on this Dask cluster instead: tasks are file paths, workers read the files.
    skip : set of (file, size, mtime), optional
        Files already done (``resume``).

    Yields
    ------
    dict
        One flat record per file: ``file``, ``size``, ``mtime``, ``status`` (ok,
        repaired, refused, error, timeout), ``error``, ``warnings``, the check fields and
        every mass-property field (see :func:`columns`).
    """
    if workers not in ("threads", "processes"):
        raise MassPropError(f"workers must be 'threads' or 'processes', got {workers!r}")
    if not (timeout > 0 and math.isfinite(timeout)):
        raise MassPropError(f"timeout must be a positive number of seconds, got {timeout}")
    options = Options(density, unit, close_holes, order, float(timeout))
    files = discover(paths)
    if skip:
        files = [f for f in files if (f, *stat(f)) not in skip]
    if not files:
        return
    if client is not None:
        from dask.distributed import as_completed

        futures = client.map(_dask_task, files, options=options, pure=False)
        for fut in as_completed(futures):  # type: ignore[no-untyped-call]
            yield fut.result()
        return
    n = jobs or os.cpu_count() or 1
    if workers == "threads":
        yield from _threaded(n, options, files)
    else:
        yield from _LocalPool(n, options).run(files)


def normalized(rec: dict[str, Any], order: Optional[int] = None) -> dict[str, Any]:
    """The record with every column present (None where it does not apply)."""
    return {name: rec.get(name) for name, _ in columns(order)}


def record_key(rec: dict[str, Any]) -> tuple[str, int, float]:
    return (rec["file"], int(rec["size"]), float(rec["mtime"]))


def to_json_line(rec: dict[str, Any]) -> str:
    return json.dumps(rec, allow_nan=True)
