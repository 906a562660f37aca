"""``massprop view`` (a PNG picture) and ``massprop report`` (a self-contained HTML
report) of one file with its mass properties."""

from __future__ import annotations

import argparse
import os
from typing import Any

from .._core import MassPropError
from ._flags import add_body, add_report_units, fail, mesh_or_fail, request


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not WIDTHxHEIGHT, e.g. 900x700") from None
    # the picture's time and memory follow its pixels: 4096 x 4096 is about 5 s, 1 GB
    if not (64 <= w <= 4096 and 120 <= h <= 4096):
        raise argparse.ArgumentTypeError(f"{w}x{h} is outside 64x120 .. 4096x4096")
    return w, h


def add(sub: Any) -> None:
    sp = sub.add_parser("view", help="a picture: mesh, centre of mass, principal axes, primitive")
    sp.add_argument("file", metavar="FILE")
    sp.add_argument("-o", "--output", required=True, metavar="OUT.png")
    sp.add_argument("--shape", choices=["box", "ellipsoid", "none"], default="ellipsoid")
    sp.add_argument("--size", type=_size, default=(900, 700), metavar="WxH")
    sp.add_argument("--views", choices=["iso", "three"], default="iso")
    add_body(sp)
    sp.set_defaults(run=run_view, body=True)

    sp = sub.add_parser("report", help="a self-contained HTML report with an interactive 3D view")
    sp.add_argument("file", metavar="FILE")
    sp.add_argument("-o", "--output", required=True, metavar="OUT.html")
    sp.add_argument("--shape", choices=["box", "ellipsoid", "none"], default="ellipsoid")
    add_report_units(sp)
    add_body(sp)
    sp.set_defaults(run=run_report, body=True)


def run_view(args: argparse.Namespace) -> int:
    from .._props import view

    mesh = mesh_or_fail(args.file)
    if mesh is None:
        return 1
    try:
        pic = view(
            mesh,
            out=args.output,
            shape=args.shape,
            size=args.size,
            views=args.views,
            title=os.path.basename(args.file),
            **request(args),
        )
    except (MassPropError, OSError) as err:
        fail(args.file, err)
        return 1
    note = "" if pic.properties is not None else " (not a closed solid: mesh and holes only)"
    print(f"{args.output}: {pic.image.shape[1]}x{pic.image.shape[0]} picture{note}")
    return 0


def run_report(args: argparse.Namespace) -> int:
    from .._pictures.report import write_report

    mesh = mesh_or_fail(args.file)
    if mesh is None:
        return 1
    try:
        write_report(
            mesh,
            args.output,
            name=args.file,
            shape=args.shape,
            report_units=args.report_units,
            **request(args),
        )
    except (MassPropError, OSError) as err:
        fail(args.file, err)
        return 1
    print(f"{args.output}: report of {args.file}")
    return 0
