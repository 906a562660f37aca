"""``massprop fit``: the box or ellipsoid with the same principal moments as a file."""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING, Any

from .._props import mass_properties
from ._flags import add_body, add_format, each, request
from ._text import num, vec

if TYPE_CHECKING:
    from .._mesh import Mesh


def add(sub: Any) -> None:
    sp = sub.add_parser("fit", help="the box or ellipsoid with the same principal moments")
    sp.add_argument("file", metavar="FILE")
    sp.add_argument("--shape", choices=["box", "ellipsoid"], required=True)
    sp.add_argument("--match", choices=["density", "mass"], default="density")
    add_body(sp)
    add_format(sp)
    sp.add_argument("-o", "--output", metavar="OUT", help="also write the primitive (.stl or .obj)")
    sp.set_defaults(run=run, body=True)


def run(args: argparse.Namespace) -> int:
    from .._primitives import equivalent_box, equivalent_ellipsoid
    from ..formats import save

    symbols: dict[str, dict[str, str]] = {}

    def work(path: str, mesh: Mesh) -> dict[str, Any]:
        props = mass_properties(mesh, **request(args))
        fit = (equivalent_box if args.shape == "box" else equivalent_ellipsoid)(
            props, match=args.match
        )
        if args.output:
            save(fit.mesh, args.output)
        symbols[path] = props.unit_symbols()
        return {"file": path, **fit.to_dict(), "units": props.units()}

    results, status = each([args.file], work)
    for doc in results:
        if args.format == "json":
            print(json.dumps(doc, indent=2))
            continue
        dims = "size (full edges)" if doc["shape"] == "box" else "semi-axes"
        print(
            f"{doc['file']}: equivalent {doc['shape']} (same principal moments, "
            f"same {doc['match']})"
        )
        L, M = symbols[doc["file"]]["length"], symbols[doc["file"]]["mass"]
        print(f"  centre      {vec(doc['center'])}  {L}")
        print(f"  {dims:<11} {vec(doc.get('size') or doc.get('semi_axes'))}  {L}")
        print(f"  mass        {num(doc['mass'])} {M}")
        print("  axes (one per row, along the dimensions above):")
        for axis in doc["rotation"]:
            print(f"    {vec(axis)}")
        if args.output:
            print(f"  written to {args.output}")
    return status
