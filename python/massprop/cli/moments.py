"""``massprop moments``: the moments ∫ x^p y^q z^r dV of a file up to an order."""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING, Any

from .._props import moments_with_warnings
from ._flags import add_format, add_policies, each, whole

if TYPE_CHECKING:
    from .._mesh import Mesh


def add(sub: Any) -> None:
    sp = sub.add_parser("moments", help="the moments m_pqr = ∫ x^p y^q z^r dV up to an order")
    sp.add_argument("file", metavar="FILE")
    sp.add_argument("--order", type=whole, required=True)
    sp.add_argument("--about", choices=["origin", "centroid"], default="origin")
    add_policies(sp)
    add_format(sp)
    sp.set_defaults(run=run, body=False)


def run(args: argparse.Namespace) -> int:
    def work(path: str, mesh: Mesh) -> dict[str, Any]:
        m, notes = moments_with_warnings(
            mesh,
            args.order,
            about=args.about,
            close_holes=args.close_holes,
            hull=args.hull,
            weld_tolerance=args.weld_tolerance,
        )
        return {
            "file": path,
            "order": args.order,
            "about": args.about,
            "moments": [[p, q, r, v] for (p, q, r), v in m.items()],
            "warnings": notes,
        }

    results, status = each([args.file], work)
    for doc in results:
        if args.format == "json":
            print(json.dumps(doc, indent=2))
        else:
            print(
                f"{doc['file']}: moments ∫ x^p y^q z^r dV about the {doc['about']}, "
                f"units L^(3+p+q+r)"
            )
            for p, q, r, v in doc["moments"]:
                print(f"  {p:>2} {q:>2} {r:>2}  {v!r}")
            for w in doc["warnings"]:
                print(f"  warning: {w}")
    return status
