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
    results, status = each(
        args.files, lambda path, mesh: (path, check(mesh, weld_tolerance=args.weld_tolerance))
    )
    validated = {path: _validation(path) for path, _ in results}
    if args.format == "json":
        docs = [{"file": path, **r.to_dict(), **validated[path][0]} for path, r in results]
        if docs:
            print(json.dumps(docs[0] if len(args.files) == 1 else docs, indent=2))
    else:
        print("\n".join(check_text(path, r) + validated[path][1] for path, r in results))
    if any(not r.ok for _, r in results):
        status = 1
    if any(validated[path][2] for path, _ in results):
        status = 1
    return status


def _validation(path: str) -> tuple[dict[str, Any], str, bool]:
    """A STEP file's validation properties against its B-rep: the JSON keys, the text
    lines and whether they disagree (nothing for another file)."""
    from .._step import is_step

    if not is_step(path):
        return {}, "", False
    from .._mesh import load
    from .._step.compare import validation, validation_failures

    model = load(path)
    rows = validation(model)  # type: ignore[arg-type]
    failures = validation_failures(model)  # type: ignore[arg-type]
    if not rows:
        text = "\n  validation properties: none in the file (nothing to compare)"
    elif failures:
        text = "".join(f"\n  FAILED: {line}" for line in failures)
    else:
        text = f"\n  validation properties: {len(rows)} solid(s) agree with the B-rep"
    return {"validation": rows}, text, bool(failures)
