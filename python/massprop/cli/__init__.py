"""The ``massprop`` command: ``props``, ``parts``, ``moments``, ``fit``, ``check``, ``view``,
``report``, ``batch``, ``doctor``, ``fill`` (``urdf-fill``) and ``examples``, one module
each; the flags they share are in ``_flags`` and the text they print in ``_text``.

Units: with ``--unit`` (or a unit the file declares: glTF, 3MF) every figure is SI
(m, kg, kg*m^2) and ``--density`` is kg/m^3; otherwise figures are in mesh units.

Exit codes: 0 success; 1 bad input (one line ``massprop: error: FILE: reason`` on stderr
per bad file, the other files still processed); 2 usage error (a flag's value included:
the core checks every value before any file is read).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from typing import Any, Optional

from .._core import MassPropError, __version__, parse_report_units
from .._step import set_read_options
from .._units import MATERIALS, UNITS
from . import (
    batch,
    check,
    doctor,
    examples,
    fill,
    fit,
    moments,
    parts,
    picture,
    props,
    urdf_fill,
)
from ._flags import add_step, request, validate

EPILOG = (
    "Without --unit, L = mesh length unit and M = mass unit of the density (M/L^3); with "
    f"--unit ({', '.join(UNITS)}) results are SI and densities kg/m^3. Materials for "
    "--density: " + ", ".join(sorted(MATERIALS)) + "."
)

#: The subcommands, in the order ``--help`` lists them.
COMMANDS = (props, parts, moments, fit, picture, batch, doctor, fill, urdf_fill, check, examples)


def parser() -> tuple[argparse.ArgumentParser, dict[str, argparse.ArgumentParser]]:
    """The command's parser, and each subcommand's by name."""
    p = argparse.ArgumentParser(
        prog="massprop",
        description="Exact mass properties and moments of solids given as triangle meshes.",
        epilog=EPILOG,
    )
    p.add_argument("--version", action="version", version=f"massprop {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        command.add(sub)
    for name, sp in sub.choices.items():
        if name != "examples":
            add_step(sp)
    return p, sub.choices


def _checked(args: argparse.Namespace) -> dict[str, Any]:
    """The request keywords of the command's flags, for the core to validate."""
    if args.command == "urdf-fill":
        return urdf_fill.checked(args)
    if args.command == "doctor":
        return doctor.checked(args)
    if args.command == "fill":
        return fill.checked(args)
    if args.command == "examples":
        return {}
    if args.body:
        out = request(args)
    else:
        out = {k: getattr(args, k) for k in ("close_holes", "hull") if hasattr(args, k)}
        out["weld_tolerance"] = args.weld_tolerance
    if getattr(args, "order", None) is not None:
        out["order"] = args.order
    return out


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Runs the command line; returns the exit code."""
    # file names need not be UTF-8 (Linux): print them back as the bytes they are
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            reconfigure(errors="surrogateescape")
    p, subcommands = parser()
    args = p.parse_args(argv)
    sp = subcommands[args.command]
    try:
        checked = _checked(args)
        if getattr(args, "report_units", None) is not None:
            parse_report_units(args.report_units)
    except MassPropError as err:
        sp.error(str(err))
    validate(sp, **checked)
    set_read_options(
        source=getattr(args, "step_from", None), deflection=getattr(args, "deflection", None)
    )
    try:
        code: int = args.run(args)
        return code
    except KeyboardInterrupt:
        print("massprop: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
