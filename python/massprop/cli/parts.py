"""``massprop parts``: the parts of each file (its named parts, else its solid bodies),
each checked and integrated on its own: the names ``--density NAME=...`` takes."""

from __future__ import annotations

import argparse
import json
from typing import Any

from .._units import UNITS
from ._flags import add_format, add_policies, each
from ._text import parts_text


def add(sub: Any) -> None:
    sp = sub.add_parser(
        "parts",
        help="list the parts (name, faces, closed, volume, bounding box) for --density NAME=",
    )
    sp.add_argument("files", nargs="+", metavar="FILE")
    sp.add_argument("--unit", choices=list(UNITS), help="the mesh's length unit; results are SI")
    add_policies(sp)
    add_format(sp)
    sp.set_defaults(run=run, body=False)


def run(args: argparse.Namespace) -> int:
    from .._parts import mass_properties_per_part

    options = {
        "unit": args.unit,
        "close_holes": args.close_holes,
        "hull": args.hull,
        "weld_tolerance": args.weld_tolerance,
    }
    results, status = each(
        args.files, lambda path, mesh: (path, mesh, mass_properties_per_part(mesh, **options))
    )
    if args.format == "json":
        docs = [{"file": path, "parts": [p.to_dict() for p in parts]} for path, _, parts in results]
        if docs:
            print(json.dumps(docs[0] if len(args.files) == 1 else docs, indent=2))
    else:
        texts = []
        for path, mesh, parts in results:
            unit = "m" if (args.unit or mesh.unit) else "mesh units"
            texts.append(parts_text(path, parts, unit))
        print("\n\n".join(texts))
    return status
