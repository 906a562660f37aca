"""Batch results on disk: Parquet (via pyarrow), JSON Lines or CSV, by extension.

Records are written as they complete. JSON Lines and CSV are appended and flushed record
by record; Parquet, whose footer is only written at the end, is journaled to
``OUT.partial.jsonl`` first and converted when the run ends, so an interrupted run keeps
every finished record in all three cases. ``resume`` reads what is there (dropping a last
line cut short by a crash) and appends the rest.
"""

from __future__ import annotations

import csv
import json
import os
from collections import Counter
from collections.abc import Sequence
from typing import Any, Optional

from .._core import MassPropError
from . import batch, columns, discover, normalized, record_key, stat
from .progress import Progress

FORMATS = {
    ".parquet": "parquet",
    ".pq": "parquet",
    ".jsonl": "jsonl",
    ".ndjson": "jsonl",
    ".csv": "csv",
}


def format_of(path: str) -> str:
    ext = os.path.splitext(path)[1].lower()
    if ext not in FORMATS:
        raise MassPropError(
            f"{path}: results must be .parquet, .jsonl or .csv (by extension), not '{ext}'"
        )
    return FORMATS[ext]


def _complete_lines(path: str) -> list[str]:
    """The file's complete lines; a last line without its newline (a crash) is cut off."""
    if not os.path.exists(path):
        return []
    with open(path, "rb") as fh:
        data = fh.read()
    end = data.rfind(b"\n") + 1
    if end < len(data):
        with open(path, "r+b") as fh:
            fh.truncate(end)
    return data[:end].decode("utf-8").splitlines()


def _typed(rec: dict[str, str], order: Optional[int]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name, kind in columns(order):
        v = rec.get(name, "")
        if v == "" or v is None:
            out[name] = [] if kind == "list" else None
        elif kind == "float":
            out[name] = float(v)
        elif kind == "int":
            out[name] = int(v)
        elif kind == "bool":
            out[name] = v == "True"
        elif kind == "list":
            out[name] = json.loads(v)
        else:
            out[name] = v
    return out


def _arrow_schema(order: Optional[int]) -> Any:
    import pyarrow as pa

    kinds = {
        "str": pa.string(),
        "float": pa.float64(),
        "int": pa.int64(),
        "bool": pa.bool_(),
        "list": pa.list_(pa.string()),
    }
    return pa.schema([(name, kinds[kind]) for name, kind in columns(order)])


class ResultsWriter:
    """Appends records to a results file as they come."""

    def __init__(self, path: str, order: Optional[int] = None, resume: bool = False) -> None:
        self.path = path
        self.order = order
        self.format = format_of(path)
        self.names = [n for n, _ in columns(order)]
        if self.format == "parquet":
            try:
                import pyarrow  # noqa: F401
            except ImportError:
                raise MassPropError(
                    f"{path}: Parquet needs pyarrow (pip install pyarrow), or use .jsonl/.csv"
                ) from None
        self.previous: list[dict[str, Any]] = self._read() if resume else []
        journal = self._journal_path()
        mode = "a" if resume else "w"
        if self.format == "parquet":
            self._fh = open(journal, mode, encoding="utf-8")
        else:
            fresh = not resume or not os.path.exists(path) or os.path.getsize(path) == 0
            self._fh = open(path, mode, encoding="utf-8", newline="")
            if self.format == "csv":
                self._csv = csv.DictWriter(self._fh, fieldnames=self.names)
                if fresh:
                    self._csv.writeheader()
                    self._fh.flush()

    def forget(self, files: set[str]) -> None:
        """Drops the previous records of ``files`` (changed since, so done again): the
        results keep one record per file."""
        stale = [r for r in self.previous if r["file"] in files]
        if not stale:
            return
        self.previous = [r for r in self.previous if r["file"] not in files]
        if self.format == "parquet":
            return  # the file is written whole at close, from self.previous
        self._fh.close()
        self._rewrite(self.previous)
        self._fh = open(self.path, "a", encoding="utf-8", newline="")
        if self.format == "csv":
            self._csv = csv.DictWriter(self._fh, fieldnames=self.names)

    def _rewrite(self, records: list[dict[str, Any]]) -> None:
        """Replaces the (JSON Lines or CSV) file by ``records``, atomically."""
        tmp = self.path + ".tmp"
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            if self.format == "csv":
                out = csv.DictWriter(fh, fieldnames=self.names)
                out.writeheader()
                for rec in records:
                    out.writerow(_csv_row(normalized(rec, self.order)))
            else:
                fh.writelines(json.dumps(normalized(r, self.order)) + "\n" for r in records)
        os.replace(tmp, self.path)

    def _journal_path(self) -> str:
        return journal_path(self.path)

    def _read(self) -> list[dict[str, Any]]:
        return read_results(self.path, self.order)

    def write(self, rec: dict[str, Any]) -> None:
        rec = normalized(rec, self.order)
        if self.format == "csv":
            self._csv.writerow(_csv_row(rec))
        else:
            self._fh.write(json.dumps(rec) + "\n")
        self._fh.flush()

    def close(self) -> None:
        self._fh.close()
        if self.format != "parquet":
            # a finished run leaves one record per file: its `started` lines go
            self._rewrite(read_results(self.path, self.order))
            return
        import pyarrow as pa
        import pyarrow.parquet as pq

        journal = self._journal_path()
        lines = _complete_lines(journal)
        new = [normalized(json.loads(line), self.order) for line in lines if line.strip()]
        # the previous file's rows were read at start; the journal holds this run's rows
        # and those of a crashed run before it, minus those already in the file
        done = {r["file"] for r in self.previous}
        newest = {r["file"]: r for r in new if r["file"] not in done}
        rows = self.previous + list(newest.values())
        table = pa.Table.from_pylist(rows, schema=_arrow_schema(self.order))
        tmp = self.path + ".tmp"
        pq.write_table(table, tmp)
        os.replace(tmp, self.path)
        os.remove(journal)


def _csv_row(rec: dict[str, Any]) -> dict[str, Any]:
    """A record as CSV cells: lists as JSON, None as empty."""
    return {
        k: (json.dumps(v) if isinstance(v, list) else ("" if v is None else v))
        for k, v in rec.items()
    }


def journal_path(path: str) -> str:
    """Where records go before they are in the results file (Parquet only)."""
    return path + ".partial.jsonl" if format_of(path) == "parquet" else path


def read_results(path: str, order: Optional[int] = None) -> list[dict[str, Any]]:
    """Every record of a results file, typed (Parquet: the file and a leftover journal of
    an interrupted run); one per file, the newest."""
    fmt = format_of(path)
    out: list[dict[str, Any]] = []
    if fmt == "parquet":
        if os.path.exists(path):
            import pyarrow.parquet as pq

            out += pq.read_table(path).to_pylist()
        lines = _complete_lines(journal_path(path))
        out += [normalized(json.loads(line), order) for line in lines if line.strip()]
    elif fmt == "jsonl":
        lines = _complete_lines(path)
        out += [normalized(json.loads(line), order) for line in lines if line.strip()]
    else:
        names = [n for n, _ in columns(order)]
        rows = list(csv.DictReader(_complete_lines(path)))
        out += [_typed(r, order) for r in rows if len(r) == len(names)]
    # one record per file, the newest (a file redone after it changed), in first order
    newest: dict[str, dict[str, Any]] = {}
    for r in out:
        newest[r["file"]] = r
    return list(newest.values())


def write_batch(
    paths: Sequence[str],
    out: str,
    *,
    resume: bool = False,
    progress: bool = True,
    summary: bool = False,
    **options: Any,
) -> Counter[str]:
    """Runs :func:`massprop.batch` and writes every record to ``out`` (.parquet, .jsonl or
    .csv) as it completes; returns the counts by status. With ``resume``, files already
    recorded (same path, size and modification time) are skipped and the rest appended.
    An interruption (Ctrl-C) keeps every finished record. Each file gets a ``started``
    record as its work begins, so a run that dies (memory exhausted, killed) blames its
    file; ``resume`` retries such a file first, in a process of its own. ``progress``
    prints a live line and a closing summary on stderr, ``summary`` the summary alone."""
    writer = ResultsWriter(out, options.get("order"), resume=resume)
    # a file whose newest record is `started` was being worked on when a run died
    crashed = {r["file"] for r in writer.previous if r["status"] == "started"}
    skip = {record_key(r) for r in writer.previous if r["status"] != "started"}
    files = discover(paths)
    todo = [f for f in files if not resume or (f, *stat(f)) not in skip]
    writer.forget(set(todo))
    bar = Progress(len(todo), live=progress)
    counts: Counter[str] = Counter()
    # those are retried first, one at a time, each in a process of its own: if one kills
    # its worker again it gets an error record and the run goes on
    retry = [f for f in todo if f in crashed]
    # options are batch()'s keywords, typed there
    isolated: dict[str, Any] = {**options, "workers": "processes", "jobs": 1, "client": None}
    runs = [batch(retry, announce=True, **isolated)] if retry else []
    runs.append(batch([f for f in todo if f not in crashed], announce=True, **options))
    try:
        for rec in (r for run in runs for r in run):
            writer.write(rec)
            if rec["status"] == "started":
                continue
            counts[rec["status"]] += 1
            bar.update(rec["status"])
    finally:
        writer.close()
        if progress or summary:
            bar.close()
    return counts
