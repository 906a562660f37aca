"""``massprop fill``: every link's inertial of a URDF, SDFormat or MJCF model computed
from its geometry (SI: the density is kg/m³); ``urdf-fill`` is its older name."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from .._core import MassPropError
from ._flags import add_policies, fail, policies, save
from ._text import num
from .doctor import add_model_flags, packages


def add(sub: Any) -> None:
    sp = sub.add_parser(
        "fill", help="compute every link's inertial of a URDF, SDF or MJCF model from its geometry"
    )
    sp.add_argument("model", metavar="MODEL")
    add_model_flags(sp)
    sp.add_argument("-o", "--output", metavar="OUT", help="write here instead of stdout")
    add_policies(sp)
    sp.set_defaults(run=run, body=False)


#: The density every link's geometry is taken at when none is given (water), kg/m³;
#: said on standard error whenever it is used.
DEFAULT_DENSITY = 1000.0


def density(args: argparse.Namespace) -> Any:
    """The density or material given, else :data:`DEFAULT_DENSITY`."""
    return args.material or args.density or DEFAULT_DENSITY


def checked(args: argparse.Namespace) -> dict[str, Any]:
    """The request keywords to validate before the model is read."""
    return {
        "density": density(args),
        "unit": "m",
        **policies(args),
    }


def run(args: argparse.Namespace) -> int:
    from .._robot.doctor import read_model
    from .._robot.fix import fill

    try:
        pk = packages(args.package_path)
    except ValueError as err:
        print(f"massprop: error: {err}", file=sys.stderr)
        return 2
    try:
        model = read_model(args.model, pk)
        if not (args.material or args.density or args.mass_from_model):
            print(
                f"massprop: warning: {args.model}: no --density or --material: every link's "
                f"geometry is taken at {DEFAULT_DENSITY:g} kg/m³ (water); give one, or "
                "--mass-from-model to keep the model's masses",
                file=sys.stderr,
            )
        editor, results = fill(
            model,
            density=density(args),
            mass_from_model=args.mass_from_model,
            source=args.source,
            **policies(args),
        )
    except (MassPropError, OSError) as err:
        fail(args.model, err)
        return 1
    for name, r, note, failed in results:
        if failed:
            print(f"massprop: warning: link '{name}': {note}", file=sys.stderr)
            continue
        what = f"mass {num(r.mass)} kg" if r is not None else "unchanged"
        print(f"massprop: link '{name}': {what} ({note})", file=sys.stderr)
        for w in r.notes if r is not None else []:
            print(f"massprop: warning: link '{name}': {w}", file=sys.stderr)
    if not save(editor, args.output):
        return 1
    # the file is written with what could be filled; a link left out is still bad input
    return 1 if any(f for *_, f in results) else 0
