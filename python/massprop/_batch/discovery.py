"""Which files a batch run reads, and how: local paths, folders (walked for mesh
extensions), globs, and fsspec URLs read by the workers."""

from __future__ import annotations

import glob
import os
from collections.abc import Sequence

from .. import _core
from .._core import MassPropError
from .._mesh import Mesh, load, parse
from .._step import EXTENSIONS as STEP_EXTENSIONS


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


def is_url(path: str) -> bool:
    """Whether ``path`` is an fsspec URL rather than a local file (``file://`` is local)."""
    return "://" in path and not path.startswith("file://")


def read_mesh(path: str) -> Mesh:
    """The mesh at a local path or an fsspec URL."""
    if is_url(path):
        try:
            import fsspec
        except ImportError:
            raise MassPropError(
                f"{path}: reading URLs needs fsspec (pip install massprop[dask])"
            ) from None
        with fsspec.open(path, "rb") as fh:
            return parse(path, fh.read())
    return load(path.removeprefix("file://"))


def discover(inputs: Sequence[str]) -> list[str]:
    """Files named, matched by a glob, or found (recursively, by known mesh extension)
    under a directory; URLs are passed through. Sorted within each input, deduplicated."""
    exts = tuple(_core.supported_extensions()) + STEP_EXTENSIONS
    out: list[str] = []
    seen = set()

    def add(p: str) -> None:
        if p not in seen:
            seen.add(p)
            out.append(p)

    empty = []
    for item in inputs:
        if "://" in item and not item.startswith("file://"):
            add(item)
        elif any(c in item for c in "*?["):
            matched = [p for p in sorted(glob.glob(item, recursive=True)) if not os.path.isdir(p)]
            if not matched:
                empty.append(f"the pattern '{item}' matches no file")
            for p in matched:
                add(p)
        elif os.path.isdir(item):
            found = []
            for root, dirs, files in os.walk(item):
                dirs.sort()
                found += [os.path.join(root, f) for f in files if f.lower().endswith(exts)]
            if not found:
                empty.append(f"the folder '{item}' holds no mesh file ({', '.join(exts)})")
            for p in sorted(found):
                add(p)
        else:
            add(item)
    if empty:
        # a typo in a pattern would otherwise be a run that did nothing, reported as done
        raise MassPropError("; ".join(empty))
    return out
