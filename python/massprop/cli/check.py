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
    if args.format == "json":
        docs = [{"file": path, **r.to_dict()} for path, r in results]
        if docs:
            print(json.dumps(docs[0] if len(args.files) == 1 else docs, indent=2))
    else:
        print("\n".join(check_text(path, r) for path, r in results))
    if any(not r.ok for _, r in results):
        status = 1
    return status
