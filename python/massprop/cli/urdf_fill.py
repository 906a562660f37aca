"""``massprop urdf-fill``: the older name of ``massprop fill`` (any model format), with
its ``--mass-from-urdf`` for ``--mass-from-model``."""

from __future__ import annotations

import argparse
from typing import Any

from ._flags import add_policies, density
from .fill import checked as fill_checked
from .fill import run as fill_run


def add(sub: Any) -> None:
    sp = sub.add_parser(
        "urdf-fill",
        help="compute every link's <inertial> of a URDF from its meshes (alias of fill)",
    )
    sp.add_argument("model", metavar="ROBOT.urdf")
    g = sp.add_mutually_exclusive_group()
    g.add_argument(
        "--density",
        type=density,
        help="kg/m^3 or material (without it: water, 1000, said on standard error)",
    )
    g.add_argument("--material", type=density, help="a material name (same as --density NAME)")
    sp.add_argument(
        "--mass-from-urdf",
        "--mass-from-model",
        dest="mass_from_model",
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
    sp.add_argument("--from", dest="source", choices=("collision", "visual"), default="collision")
    sp.add_argument("-o", "--output", metavar="OUT", help="write here instead of stdout")
    add_policies(sp)
    sp.set_defaults(run=run, body=False)


def checked(args: argparse.Namespace) -> dict[str, Any]:
    """The request keywords to validate before the URDF is read."""
    return fill_checked(args)


def run(args: argparse.Namespace) -> int:
    return fill_run(args)
