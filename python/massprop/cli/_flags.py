"""Flags every computing subcommand shares, and how a command reports a bad file.

Argparse reads the syntax of a number; the core validates every value (one rule and one
message, the ones the Python API gives), before any file is read: a bad value is a usage
error (exit 2). The unit, material and mode lists come from the core.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, Optional

from .. import _core
from .._core import MassPropError
from .._request import request_of
from .._units import MODES, UNITS

if TYPE_CHECKING:
    from .._mesh import Mesh


def number(text: str) -> float:
    """A number (its range is the core's to check)."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None


def positive(text: str) -> float:
    """A positive, finite number."""
    x = number(text)
    if not (x > 0 and x != float("inf")):
        raise argparse.ArgumentTypeError(f"'{text}' is not a positive number")
    return x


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
    """A number, or a material name (the core checks it, once, with the request)."""
    try:
        return float(text)
    except ValueError:
        return text


def _named(text: str, value: Callable[[str], Any], spelled: str) -> tuple[Optional[str], Any]:
    """``VALUE`` (the body's) or ``NAME=VALUE`` (part NAME's), the value read by
    ``value``; ``spelled`` is how the usage writes the pair."""
    name, eq, given = text.rpartition("=")
    if not eq:
        return None, value(text)
    if not name:
        raise argparse.ArgumentTypeError(f"'{text}': {spelled} needs a part name")
    return name, value(given)


def named_density(text: str) -> tuple[Optional[str], Any]:
    """``VALUE`` (the body's density) or ``NAME=VALUE`` (part NAME's): a number or a
    material."""
    return _named(text, density, "NAME=VALUE")


def named_mass(text: str) -> tuple[Optional[str], float]:
    """``KG`` (the body's mass) or ``NAME=KG`` (part NAME's)."""
    name, kg = _named(text, number, "NAME=KG")
    return name, float(kg)


def density_file(path: str) -> dict[str, Any]:
    """A parts file (TOML or JSON): ``default`` (a density), a ``density`` table of part
    names to numbers or materials, and a ``mass`` table of part names to masses."""
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as err:
        raise MassPropError(f"{path}: {err.strerror or err}") from None
    try:
        if path.lower().endswith(".json"):
            doc = json.loads(data)
        else:
            try:
                import tomllib  # type: ignore[import-not-found, unused-ignore]
            except ModuleNotFoundError:  # Python < 3.11
                raise MassPropError(f"{path}: TOML needs Python 3.11; write it as JSON") from None
            doc = tomllib.loads(data.decode("utf-8"))
    except (ValueError, UnicodeDecodeError) as err:
        raise MassPropError(f"{path}: not a valid parts file: {err}") from None
    if not isinstance(doc, dict) or set(doc) - {"default", "density", "mass"}:
        raise MassPropError(
            f"{path}: a parts file has 'default', a 'density' table and a 'mass' table, "
            f"got {sorted(doc) if isinstance(doc, dict) else type(doc).__name__}"
        )
    for table in ("density", "mass"):
        if not isinstance(doc.get(table, {}), dict):
            raise MassPropError(f"{path}: '{table}' must map part names to values")
    for name, value in doc.get("density", {}).items():
        if not isinstance(value, (int, float, str)) or isinstance(value, bool):
            raise MassPropError(f"{path}: density of '{name}' must be a number or a material")
    for name, value in doc.get("mass", {}).items():
        if not isinstance(value, (int, float)) or isinstance(value, bool):
            raise MassPropError(f"{path}: mass of '{name}' must be a number")
    return doc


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


def policies(args: argparse.Namespace) -> dict[str, Any]:
    """The keywords the policy flags (:func:`add_policies`) give."""
    return {
        "close_holes": args.close_holes,
        "hull": args.hull,
        "weld_tolerance": args.weld_tolerance,
    }


def add_body(sp: argparse.ArgumentParser, *, material: bool = False) -> None:
    """The flags of what the body is: density or mass (or, with ``material``, a
    --material alias), unit, mode, shell thickness or areal density, and the policies."""
    sp.add_argument(
        "--density",
        type=named_density,
        action="append",
        metavar="[NAME=]VALUE",
        help="M/L^3 (kg/m^3 with --unit), or a material name (default 1); NAME=VALUE "
        "gives part NAME its own (repeatable; `massprop parts FILE` lists the names)",
    )
    if material:
        sp.add_argument("--material", type=density, help="a material name (needs --unit)")
    sp.add_argument(
        "--mass",
        type=named_mass,
        action="append",
        metavar="[NAME=]KG",
        help="sets the mass (density = mass / volume); NAME=KG sets part NAME's (repeatable)",
    )
    sp.add_argument(
        "--density-file",
        metavar="FILE",
        help="densities and masses per part (TOML or JSON: default, [density], [mass])",
    )
    sp.add_argument(
        "--unit",
        metavar="UNIT",
        help=f"the mesh's length unit ({', '.join(UNITS)}); results are SI",
    )
    sp.add_argument(
        "--mode",
        choices=list(MODES),
        default="solid",
        help="shell: the mass lies on the surface (thin walls, open meshes)",
    )
    sp.add_argument("--thickness", type=number, help="shell wall thickness, L")
    sp.add_argument("--areal-density", type=number, help="shell mass per area, M/L^2")
    add_policies(sp)


def add_step(sp: argparse.ArgumentParser) -> None:
    """How a STEP file is read (``massprop.read_step``): the source of the figures and
    the tessellation's deflection."""
    from .._step import SOURCES

    g = sp.add_argument_group("STEP files (.step, .stp; pip install 'massprop[step]')")
    # the robot commands' --from is the collision or visual geometry: there, --step-from
    taken = "--from" in sp._option_string_actions
    g.add_argument(
        *(("--step-from",) if taken else ("--from", "--step-from")),
        dest="step_from",
        choices=list(SOURCES),
        default=None,
        help="the source of volume, area, centre of mass and inertia: the B-rep's integral "
        "by OpenCASCADE (default) or massprop's exact one of the tessellation; the other is "
        "shown beside it",
    )
    from .._step import ANGULAR, DEFLECTION

    g.add_argument(
        "--deflection",
        type=positive,
        default=None,
        metavar="FRACTION",
        help="the tessellation's largest distance from the B-rep, as a fraction of each "
        f"solid's size (default {DEFLECTION:g}; the angular deflection is {ANGULAR:g} rad)",
    )


def add_report_units(sp: argparse.ArgumentParser) -> None:
    """``--report-units``: the units a person reads (the core checks the value)."""
    sp.add_argument(
        "--report-units",
        metavar="UNITS",
        help="the units the figures are shown in: a length (m, cm, mm, um, in, ft) and a "
        "mass (kg, g, lb), as 'mm,g' (default: the mesh's unit, and g below 1 kg, else kg; "
        "needs a unit for the mesh); JSON stays SI and names them under report_units",
    )


def add_format(sp: argparse.ArgumentParser, extra: Sequence[str] = ()) -> None:
    sp.add_argument("--format", choices=["text", "json", *extra], default="text")


def densities(args: argparse.Namespace) -> dict[str, Any]:
    """``density``, ``default`` and ``mass`` for :func:`massprop.mass_properties`: one
    value each, or a mapping of part names (from --density NAME=..., --mass NAME=... and
    --density-file; the command line wins over the file). The rules between them (a
    mass with a density) are the core's, checked with the request."""
    doc = density_file(args.density_file) if getattr(args, "density_file", None) else {}
    given = [v for n, v in args.density or [] if n is None]
    masses = [v for n, v in args.mass or [] if n is None]
    body = getattr(args, "material", None) or (given[-1] if given else doc.get("default"))
    per_density = {**doc.get("density", {}), **{n: v for n, v in args.density or [] if n}}
    per_mass = {**doc.get("mass", {}), **{n: v for n, v in args.mass or [] if n}}
    if masses and per_mass:
        # one key carries both forms of the flag: this is its syntax, not a rule
        raise MassPropError(
            "--mass KG is the whole body's mass and --mass NAME=KG a part's: give one form"
        )
    mass = per_mass or (masses[-1] if masses else None)
    if per_density:
        return {"density": per_density, "default": body, "mass": mass}
    return {"density": body, "mass": mass}


def request(args: argparse.Namespace) -> dict[str, Any]:
    """The keywords of :func:`massprop.mass_properties` the body flags give, made once
    per call (a --density-file is read once)."""
    made: Optional[dict[str, Any]] = getattr(args, "_request", None)
    if made is None:
        made = {
            **densities(args),
            "unit": args.unit,
            "mode": args.mode,
            "thickness": args.thickness,
            "areal_density": args.areal_density,
            **policies(args),
        }
        if hasattr(args, "per_part"):
            made["parts"] = args.per_part
        args._request = made
    return dict(made)


def validate(parser: argparse.ArgumentParser, **req: Any) -> None:
    """A usage error (exit 2) for a value the core would refuse."""
    try:
        _core.validate_request("cli", **request_of(None, **req))
    except MassPropError as err:
        parser.error(str(err))


def fail(path: str, err: BaseException, *, writing: bool = False) -> None:
    """One line on stderr: ``massprop: error: FILE: reason``. ``writing``: ``path`` is an
    output; an error of another file than ``path`` (the output being written while the
    input is processed) is blamed on that file."""
    msg = str(err)
    culprit = getattr(err, "filename", None) if isinstance(err, OSError) else None
    if culprit is not None and os.fspath(culprit) != path:
        path, writing = os.fspath(culprit), True
    if writing and isinstance(err, OSError):
        if not os.path.isdir(os.path.dirname(os.path.abspath(path))):
            msg = "cannot write it: its folder does not exist"
        else:
            msg = f"cannot write it: {err.strerror or err}"
    elif isinstance(err, FileNotFoundError):
        msg = "no such file"
    elif isinstance(err, OSError) and err.strerror:
        msg = err.strerror
    prefix = f"{path}: "
    if msg.startswith(prefix):
        msg = msg[len(prefix) :]
    print(f"massprop: error: {path}: {msg}", file=sys.stderr)


def save(editor: Any, output: Optional[str]) -> bool:
    """Writes an edited model (``editor.save``) to ``output`` (standard output when None);
    False, after one error line blaming the output, when it cannot be written."""
    try:
        editor.save(output)
    except (OSError, MassPropError) as err:
        fail(output or "-", err, writing=True)
        return False
    return True


def emit(text: str, output: Optional[str]) -> bool:
    """Writes ``text`` to ``output`` (standard output when None); False, after one error
    line blaming the output, when it cannot be written."""
    if output is None:
        sys.stdout.write(text)
        return True
    try:
        with open(output, "w", encoding="utf-8") as fh:
            fh.write(text)
    except OSError as err:
        fail(output, err, writing=True)
        return False
    return True


def each(paths: Sequence[str], work: Callable[[str, Mesh], Any]) -> tuple[list[Any], int]:
    """Runs ``work`` on every file; a bad file costs one error line, not the run."""
    from .._mesh import load

    out, status = [], 0
    for path in paths:
        try:
            out.append(work(path, load(path)))
        except (MassPropError, OSError) as err:
            fail(path, err)
            status = 1
    return out, status


def mesh_or_fail(path: str) -> Mesh | None:
    from .._mesh import load

    try:
        return load(path)
    except (MassPropError, OSError) as err:
        fail(path, err)
        return None
