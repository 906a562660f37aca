"""``massprop urdf-fill``: every link's ``<inertial>`` of a URDF, computed from its
meshes (URDF is SI, so the density is kg/m³)."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from .._core import MassPropError
from ._flags import add_policies, density, emit, fail
from ._text import num


def add(sub: Any) -> None:
    sp = sub.add_parser(
        "urdf-fill", help="compute every link's <inertial> of a URDF from its meshes"
    )
    sp.add_argument("urdf", metavar="ROBOT.urdf")
    g = sp.add_mutually_exclusive_group()
    g.add_argument(
        "--density", type=density, default=1000.0, help="kg/m^3 or material (default water, 1000)"
    )
    g.add_argument("--material", type=density, help="a material name (same as --density NAME)")
    sp.add_argument(
        "--mass-from-urdf",
        action="store_true",
        help="keep each link's mass from the URDF; only fix the centre of mass and inertia",
    )
    sp.add_argument(
        "--package-path",
        action="append",
        default=[],
        metavar="NAME=DIR",
        help="where package://NAME/ meshes are (repeatable)",
    )
    sp.add_argument("-o", "--output", metavar="OUT", help="write here instead of stdout")
    add_policies(sp)
    sp.set_defaults(run=run, body=False)


def checked(args: argparse.Namespace) -> dict[str, Any]:
    """The request keywords to validate before the URDF is read."""
    return {
        "density": args.material or args.density,
        "unit": "m",
        "close_holes": args.close_holes,
        "hull": args.hull,
        "weld_tolerance": args.weld_tolerance,
    }


def run(args: argparse.Namespace) -> int:
    from .._urdf_fill import fill

    packages = {}
    for item in args.package_path:
        name, sep, folder = item.partition("=")
        if not sep or not folder:
            # NAME may be empty: `=DIR` is where `package:///...` meshes are
            print(f"massprop: error: --package-path wants NAME=DIR, got '{item}'", file=sys.stderr)
            return 2
        packages[name] = folder
    try:
        text, results = fill(
            args.urdf,
            density=args.material or args.density,
            mass_from_urdf=args.mass_from_urdf,
            packages=packages,
            close_holes=args.close_holes,
            hull=args.hull,
            weld_tolerance=args.weld_tolerance,
        )
    except (MassPropError, OSError) as err:
        fail(args.urdf, err)
        return 1
    for r in results:
        if r.failed:
            print(f"massprop: warning: link '{r.name}': {r.note}", file=sys.stderr)
            continue
        what = f"mass {num(r.properties.mass)} kg" if r.properties is not None else "unchanged"
        print(f"massprop: link '{r.name}': {what} ({r.note})", file=sys.stderr)
        for w in r.properties.warnings if r.properties is not None else []:
            print(f"massprop: warning: link '{r.name}': {w}", file=sys.stderr)
    if not emit(text, args.output):
        return 1
    # the file is written with what could be filled; a link left out is still bad input
    return 1 if any(r.failed for r in results) else 0
