"""The batch record: one flat row per file, whatever happens to it, and its columns.

The record is a published format (Parquet, JSON Lines, CSV columns): the core lists its
columns once and reads each from its result records (``massprop::record::flat``); this
module runs one file and adds the file's own columns (name, size, time, error).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any, Optional

from .. import _core
from .._core import MassPropError, MeshError
from .._request import request_of
from .._step import EXTENSIONS as STEP_EXTENSIONS
from .._step import is_step, read_options
from .discovery import is_url, read_mesh, stat

#: A record's status: "ok" and "repaired" for a computed file, "refused" (not a solid),
#: "error" and "timeout"; "started" marks a file whose run died.
STATUSES: tuple[str, ...] = tuple(_core.batch_statuses)


def columns(order: Optional[int] = None) -> list[tuple[str, str]]:
    """Every record field and its type (str, float, int, bool, list), in order: the
    core's list (``massprop::record::flat``), the moment columns with ``order``."""
    return list(_core.batch_columns(order))


@dataclass(frozen=True)
class Options:
    """What to compute for every file (picklable, sent to the workers): the keywords of
    :func:`massprop.mass_properties`, the moment order and the timeout."""

    request: dict[str, Any] = field(default_factory=dict)
    order: Optional[int] = None
    timeout: float = 60.0
    #: how STEP files are read (``read_step``'s keywords: ``--from``, ``--deflection``)
    step: dict[str, Any] = field(default_factory=read_options)


def process_file(path: str, options: Options) -> dict[str, Any]:
    """The record of one file: one read and one call into the core. Never raises: every
    failure is a status and a message."""
    size, mtime = stat(path)
    rec: dict[str, Any] = {"file": path, "size": size, "mtime": mtime, "warnings": []}
    moments: dict[str, Any] = {}
    if options.order is not None:
        moments = {"order": options.order, "about": "centroid"}
    request = {**options.request, "error_bounds": True, **moments}
    try:
        if is_url(path) or is_step(path.removeprefix("file://")):
            mesh = _step_or_url(path, options)
            p, m, report, _ = _core.compute(
                mesh.vertices, mesh.faces, **request_of(mesh, **request)
            )
        else:
            # read by the core: a scene that places its meshes many times is integrated
            # mesh by mesh, never expanded into arrays
            p, m, report, _ = compute_file(path, request_of(None, **request))
    except MeshError as err:
        # a refusal carries the check that found the problem
        report = getattr(err, "report", None)
        if report is not None:
            rec.update(_core.batch_fields(report=report))
        return {**rec, "status": "refused", "error": str(err)}
    except (MassPropError, OSError) as err:
        return {**rec, "status": "error", "error": _message(path, err)}
    except Exception as err:  # noqa: BLE001 - a record, never a dead run
        return {**rec, "status": "error", "error": f"{type(err).__name__}: {err}"}
    # every column of the result, its check and its moments, read by the core from its
    # records (the status "ok" or "repaired" with them)
    rec.update(_core.batch_fields(p, report, m))
    return rec


def _step_or_url(path: str, options: Options) -> Any:
    """A STEP file as ``read_step`` reads it (local only: OpenCASCADE reads paths), or a
    remote mesh as the discovery reads it."""
    local = path.removeprefix("file://")
    if is_step(local):
        from .._step.model import read_step

        return read_step(local, **options.step)
    if "://" in path and local.lower().endswith(STEP_EXTENSIONS):
        raise MassPropError(f"{path}: STEP files are read from local paths only")
    return read_mesh(path)


def compute_file(path: str, request: dict[str, Any]) -> Any:
    """The core's reading and computing of a local file (``file://`` or a path)."""
    return _core.compute_file(path.removeprefix("file://"), **request)


def _message(path: str, err: BaseException) -> str:
    if isinstance(err, FileNotFoundError):
        return f"{path}: no such file"
    if isinstance(err, OSError) and err.strerror:
        return f"{path}: {err.strerror}"
    return str(err)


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


def started_record(path: str) -> dict[str, Any]:
    """The record written when a file's work begins: the newest record of a file whose
    run died (a crash, a kill, memory exhausted) stays ``started``, so the file is blamed
    and ``--resume`` retries it in a process of its own."""
    return failure_record(path, "started", "")


def timeout_record(path: str, options: Options, fate: str) -> dict[str, Any]:
    """The record of a file past the timeout; ``fate`` says what became of its work (a
    killed process, an abandoned thread), as it is."""
    return failure_record(
        path,
        "timeout",
        f"no result after {options.timeout:g} s (a hostile or huge file?); {fate}",
    )


def normalized(rec: dict[str, Any], order: Optional[int] = None) -> dict[str, Any]:
    """The record with every column present (None where it does not apply)."""
    return {name: rec.get(name) for name, _ in columns(order)}


def record_key(rec: dict[str, Any]) -> tuple[str, int, float]:
    return (rec["file"], int(rec["size"]), float(rec["mtime"]))


def to_json_line(rec: dict[str, Any]) -> str:
    return json.dumps(rec, allow_nan=True)
