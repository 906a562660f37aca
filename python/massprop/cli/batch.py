"""``massprop batch``: the mass properties of many files into a results table
(resumable, parallel, on Dask), with the body flags of every computing command."""

from __future__ import annotations

import argparse
import os
import sys
from typing import Any

from .._core import MassPropError
from ._flags import add_body, fail, number, request, whole


def add(sub: Any) -> None:
    sp = sub.add_parser(
        "batch",
        help="mass properties of many files into a results table (resumable, parallel, Dask)",
        description="One record per file (status ok, repaired, refused, error or timeout), "
        "written as it completes, then a summary on stderr. Exit 0 when the run completed "
        "with at least one result (the statuses are in the results), 1 when it could not "
        "run or no file gave a result, 2 for a usage error (an existing RESULTS without "
        "--resume or --overwrite included).",
    )
    sp.add_argument("inputs", nargs="+", metavar="PATH_OR_GLOB", help="files, folders, globs, URLs")
    sp.add_argument("--out", required=True, metavar="RESULTS", help=".parquet, .jsonl or .csv")
    sp.add_argument("--jobs", type=int, default=None, metavar="N", help="files in flight locally")
    sp.add_argument(
        "--isolate",
        action="store_true",
        help="one process per worker (a file past --timeout has its process killed) "
        "instead of threads",
    )
    sp.add_argument("--resume", action="store_true", help="skip files already in RESULTS")
    sp.add_argument(
        "--overwrite", action="store_true", help="replace an existing RESULTS (else refused)"
    )
    sp.add_argument("--timeout", type=number, default=60.0, metavar="S", help="seconds per file")
    sp.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask scheduler (tcp://...)")
    add_body(sp, material=True)
    sp.add_argument("--order", type=whole, default=None, help="also central moments to this order")
    sp.add_argument("--no-progress", action="store_true", help="only the closing summary")
    sp.set_defaults(run=run, body=True)


def run(args: argparse.Namespace) -> int:
    from .._batch.results import read_results, write_batch

    if args.jobs is not None and args.jobs < 1:
        print(f"massprop: error: --jobs must be at least 1, got {args.jobs}", file=sys.stderr)
        return 2
    if not 0 < args.timeout < float("inf"):
        print(f"massprop: error: --timeout must be positive, got {args.timeout}", file=sys.stderr)
        return 2
    if os.path.exists(args.out) and os.path.getsize(args.out) > 0:
        if not (args.resume or args.overwrite):
            print(
                f"massprop: error: {args.out} already exists: --resume continues it, "
                "--overwrite replaces it",
                file=sys.stderr,
            )
            return 2
    client = None
    try:
        if args.scheduler:
            try:
                from dask.distributed import Client
            except ImportError:
                raise MassPropError(
                    "--scheduler needs Dask: pip install 'massprop[dask]'"
                ) from None
            try:
                client = Client(args.scheduler, timeout=30)  # type: ignore[no-untyped-call]
            except OSError as err:
                raise MassPropError(f"cannot reach the scheduler {args.scheduler}: {err}") from None
        counts = write_batch(
            args.inputs,
            args.out,
            resume=args.resume,
            progress=not args.no_progress,
            summary=True,
            order=args.order,
            timeout=args.timeout,
            jobs=args.jobs,
            workers="processes" if args.isolate else "threads",
            client=client,
            **request(args),
        )
    except (MassPropError, OSError) as err:
        fail(args.out, err)
        return 1
    finally:
        if client is not None:
            client.close()  # type: ignore[no-untyped-call]
    good = counts["ok"] + counts["repaired"]
    if counts and not good:
        first = next((r["error"] for r in read_results(args.out) if r.get("error")), None)
        print(
            f"massprop: error: none of the {sum(counts.values())} files gave mass properties "
            f"(see {args.out}); the first error: {first}",
            file=sys.stderr,
        )
        return 1
    return 0
