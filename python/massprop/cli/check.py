"""``massprop check``: is each file the closed, outward surface of a solid?"""

from __future__ import annotations

import argparse
import json
from typing import Any

from .._props import check
from ._flags import add_format, each, number
from ._text import check_text


def add(sub: Any) -> None:
    sp = sub.add_parser("check", help="is the mesh the closed, outward surface of a solid?")
    sp.add_argument("files", nargs="+", metavar="FILE")
    sp.add_argument("--weld-tolerance", type=number, default=0.0, metavar="D")
    add_format(sp)
    sp.set_defaults(run=run, body=False)


def run(args: argparse.Namespace) -> int:
    def work(path: str, mesh: Any) -> tuple[str, Any, tuple[dict[str, Any], str, bool]]:
        return path, check(mesh, weld_tolerance=args.weld_tolerance), _validation(mesh)

    # each file's check and, for a STEP file, its validation properties: a bad file
    # costs one error line
    results, status = each(args.files, work)
    if args.format == "json":
        docs = [{"file": path, **r.to_dict(), **v[0]} for path, r, v in results]
        if docs:
            print(json.dumps(docs[0] if len(args.files) == 1 else docs, indent=2))
    else:
        print("\n".join(check_text(path, r) + v[1] for path, r, v in results))
    if any(not r.ok or v[2] for _, r, v in results):
        status = 1
    return status


def _validation(mesh: Any) -> tuple[dict[str, Any], str, bool]:
    """A STEP file's validation properties against its B-rep: the JSON keys, the text
    lines and whether they disagree (nothing for another file's mesh)."""
    from .._step.model import StepModel

    if not isinstance(mesh, StepModel):
        return {}, "", False
    from .._step.compare import validation, validation_failures

    rows = validation(mesh)
    failures = validation_failures(mesh)
    if not rows:
        text = "\n  validation properties: none in the file (nothing to compare)"
    elif failures:
        text = "".join(f"\n  FAILED: {line}" for line in failures)
    else:
        text = f"\n  validation properties: {len(rows)} solid(s) agree with the B-rep"
    return {"validation": rows}, text, bool(failures)
