"""Where batch records are made: local threads (the core releases the GIL), local
processes (a file past the timeout has its process killed), or Dask tasks."""

from __future__ import annotations

import multiprocessing as mp
import os
import threading
import time
from collections import deque
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from typing import Any, Optional

from .records import Options, failure_record, process_file, started_record, timeout_record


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
class LocalPool:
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

    def run(self, paths: Iterable[str], announce: bool = False) -> Iterator[dict[str, Any]]:
        """The records of ``paths`` (``announce``: a ``started`` record as each begins)."""
        todo = deque(paths)
        self.slots = [self._spawn() for _ in range(max(1, min(self.jobs, len(todo))))]
        try:
            while True:
                for s in self.slots:
                    if s.path is None and todo:
                        s.path, s.started = todo.popleft(), time.monotonic()
                        s.conn.send(s.path)
                        if announce:
                            yield started_record(s.path)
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
                        yield timeout_record(
                            path or "", self.options, "its worker process was killed"
                        )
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


def threaded(
    jobs: int, options: Options, paths: Iterable[str], announce: bool = False
) -> Iterator[dict[str, Any]]:
    """``jobs`` worker threads take files from a queue (the GIL is released while the
    core reads and integrates). A file past the timeout gets its record; its thread is
    abandoned (it stops at its next file) and a fresh one takes its place. ``announce``:
    also a ``started`` record as each file begins."""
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
                if announce:
                    done.put((me, started_record(path)))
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
                yield timeout_record(
                    path,
                    options,
                    "its thread was left to finish in the background (--isolate kills "
                    "such a file's process instead)",
                )
                spawn()
            continue
        with lock:
            if me in abandoned:
                continue
        if rec["status"] != "started":
            remaining -= 1
        yield rec


def dask_task(path: str, options: Options) -> dict[str, Any]:
    """On a Dask worker: the record, or a timeout record after ``options.timeout``."""
    box: list[dict[str, Any]] = []
    t = threading.Thread(target=lambda: box.append(process_file(path, options)), daemon=True)
    t.start()
    t.join(options.timeout)
    return (
        box[0]
        if box
        else timeout_record(path, options, "the task stopped waiting; its thread may run on")
    )
