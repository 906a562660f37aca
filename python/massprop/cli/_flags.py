"""Flags every computing subcommand shares, and how a command reports a bad file.

Argparse reads the syntax of a number; the core validates every value (one rule and one
message, the ones the Python API gives), before any file is read: a bad value is a usage
error (exit 2). The unit, material and mode lists come from the core.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from typing import Any, Callable

from .. import _core
from .._core import MassPropError
from .._mesh import Mesh, load
from .._units import MODES, UNITS, material_density


def number(text: str) -> float:
    """A number (its range is the core's to check)."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None


def whole(text: str) -> int:
    """A whole number ≥ 0 (its upper bound is the core's to check)."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if n < 0:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 0, got {n}")
    return n


def density(text: str) -> Any:
    """A number, or a material name the core knows."""
    try:
        return float(text)
    except ValueError:
        try:
            material_density(text)
        except MassPropError as err:
            raise argparse.ArgumentTypeError(str(err)) from None
        return text


def add_policies(sp: argparse.ArgumentParser) -> None:
    """--close-holes, --hull, --weld-tolerance."""
    sp.add_argument(
        "--close-holes",
        action="store_true",
        help="close each hole by a fan of triangles around its centroid",
    )
    sp.add_argument("--hull", action="store_true", help="use the convex hull of the vertices")
    sp.add_argument(
        "--weld-tolerance",
        type=number,
        default=0.0,
        metavar="D",
        help="vertices closer than D count as one for the checks (default 0: equal only)",
    )


def add_body(sp: argparse.ArgumentParser, *, material: bool = False) -> None:
    """The flags of what the body is: density or mass (or, with ``material``, a
    --material alias), unit, mode, shell thickness or areal density, and the policies."""
    g = sp.add_mutually_exclusive_group()
    g.add_argument(
        "--density",
        type=density,
        default=1.0,
        help="M/L^3 (kg/m^3 with --unit), or a material name (default 1)",
    )
    if material:
        g.add_argument("--material", type=density, help="a material name (needs --unit)")
    g.add_argument("--mass", type=number, help="sets the mass; density = mass / volume")
    sp.add_argument("--unit", choices=list(UNITS), help="the mesh's length unit; results are SI")
    sp.add_argument(
        "--mode",
        choices=list(MODES),
        default="solid",
        help="shell: the mass lies on the surface (thin walls, open meshes)",
    )
    sp.add_argument("--thickness", type=number, help="shell wall thickness, L")
    sp.add_argument("--areal-density", type=number, help="shell mass per area, M/L^2")
    add_policies(sp)


def add_format(sp: argparse.ArgumentParser, extra: Sequence[str] = ()) -> None:
    sp.add_argument("--format", choices=["text", "json", *extra], default="text")


def request(args: argparse.Namespace) -> dict[str, Any]:
    """The keywords of :func:`massprop.mass_properties` the body flags give."""
    return {
        "density": getattr(args, "material", None) or args.density,
        "mass": args.mass,
        "unit": args.unit,
        "mode": args.mode,
        "thickness": args.thickness,
        "areal_density": args.areal_density,
        "close_holes": args.close_holes,
        "hull": args.hull,
        "weld_tolerance": args.weld_tolerance,
    }


def validate(parser: argparse.ArgumentParser, **req: Any) -> None:
    """A usage error (exit 2) for a value the core would refuse."""
    try:
        _core.validate_request(**req)
    except MassPropError as err:
        parser.error(str(err))


def fail(path: str, err: BaseException) -> None:
    """One line on stderr: ``massprop: error: FILE: reason``."""
    msg = str(err)
    if isinstance(err, FileNotFoundError):
        msg = "no such file"
    elif isinstance(err, OSError) and err.strerror:
        msg = err.strerror
    prefix = f"{path}: "
    if msg.startswith(prefix):
        msg = msg[len(prefix) :]
    print(f"massprop: error: {path}: {msg}", file=sys.stderr)


def each(paths: Sequence[str], work: Callable[[str, Mesh], Any]) -> tuple[list[Any], int]:
    """Runs ``work`` on every file; a bad file costs one error line, not the run."""
    out, status = [], 0
    for path in paths:
        try:
            out.append(work(path, load(path)))
        except (MassPropError, OSError) as err:
            fail(path, err)
            status = 1
    return out, status


def mesh_or_fail(path: str) -> Mesh | None:
    try:
        return load(path)
    except (MassPropError, OSError) as err:
        fail(path, err)
        return None
