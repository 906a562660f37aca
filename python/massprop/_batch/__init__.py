"""Mass properties of many files: one flat record per file, whatever happens to it.

Each file is read and integrated in a worker (a local thread or process, or a task on a
Dask cluster); a file that fails costs one record with its status and message, a file
that takes longer than the timeout costs one ``timeout`` record (a local worker is
killed and replaced; on Dask the task stops waiting and its thread is abandoned), never
the run. Discovery is in ``_discovery``, the record in ``_records``, the workers in
``_executors``.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterator, Sequence
from typing import Any, Optional

from .. import _core
from .._core import MassPropError
from .._request import request_of
from .discovery import discover, stat
from .executors import LocalPool, dask_task, threaded
from .records import STATUSES, Options, columns, normalized, record_key, to_json_line

__all__ = [
    "STATUSES",
    "batch",
    "columns",
    "discover",
    "normalized",
    "record_key",
    "stat",
    "to_json_line",
]


def batch(
    paths: Sequence[str],
    *,
    order: Optional[int] = None,
    timeout: float = 60.0,
    jobs: Optional[int] = None,
    workers: str = "threads",
    client: Any = None,
    skip: Optional[set[tuple[str, int, float]]] = None,
    announce: bool = False,
    **request: Any,
) -> Iterator[dict[str, Any]]:
    """Records of the mass properties of many files, as they complete.

    Parameters
    ----------
    paths : sequence of str
        Files, directories (walked recursively for mesh extensions), globs, or fsspec URLs
        (``s3://...``, read by the workers).
    **request
        The keywords of :func:`mass_properties` (``density``, ``mass``, ``unit``,
        ``mode``, ``thickness``, ``areal_density``, ``close_holes``, ``hull``,
        ``weld_tolerance``, ``check``), checked once before any file is read.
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
    announce : bool
        Also yield a ``started`` record as each local file begins (what
        :func:`write_batch` writes first, so a run that dies blames its file).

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
    _core.validate_request(**request_of(None, order=order, **request))
    options = Options(dict(request), order, float(timeout))
    files = discover(paths)
    if skip:
        files = [f for f in files if (f, *stat(f)) not in skip]
    if not files:
        return
    if client is not None:
        from dask.distributed import as_completed

        futures = client.map(dask_task, files, options=options, pure=False)
        for fut in as_completed(futures):  # type: ignore[no-untyped-call]
            yield fut.result()
        return
    n = jobs or os.cpu_count() or 1
    if workers == "threads":
        yield from threaded(n, options, files, announce)
    else:
        yield from LocalPool(n, options).run(files, announce)
