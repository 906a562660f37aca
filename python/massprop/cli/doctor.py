"""``massprop doctor``: audit every inertial of a URDF, SDFormat or MJCF model against
its geometry and each simulator's rules; ``--fix OUT`` writes the model repaired.

Exit codes: 0 every link valid and consistent with its geometry, and every body read; 1
something is wrong (or a file could not be read); 2 usage; 3 nothing found wrong, but a
link or a body could not be checked (the report says which and why)."""

from __future__ import annotations

import argparse
import json
import sys
from typing import TYPE_CHECKING, Any

from .._core import MassPropError
from ._flags import add_policies, density, fail, policies, save

if TYPE_CHECKING:
    from .._robot.doctor import Report


def add(sub: Any) -> None:
    sp = sub.add_parser(
        "doctor",
        help="audit the inertials of a URDF, SDF or MJCF model (and fix them)",
        description="Each link's authored inertial beside the one computed from its geometry, "
        "each simulator's verdict (MuJoCo, Drake, Bullet, PhysX, Gazebo) and the likely cause "
        "of what is wrong. Exit 0: all valid and consistent; 1: something is wrong; 2: usage; "
        "3: nothing found wrong, but something could not be checked.",
    )
    sp.add_argument("model", metavar="MODEL")
    add_model_flags(sp)
    sp.add_argument("--format", choices=("text", "json"), default="text")
    sp.add_argument(
        "--fix", metavar="OUT", help="write the model with every wrong inertial replaced"
    )
    sp.add_argument(
        "--against",
        metavar="OTHER",
        help="compare the model link by link with another description of the same robot "
        "(URDF, SDF, MJCF or USD): mass, centre of mass and tensor, with the cause of each "
        "difference; exit 0 when they agree",
    )
    sp.add_argument(
        "--map",
        metavar="FILE",
        help="with --against: link renames, lines 'NAME_IN_MODEL NAME_IN_OTHER' or a JSON object",
    )
    sp.add_argument(
        "--minimal",
        action="store_true",
        help="with --fix: only make invalid tensors valid, by the smallest change of their "
        "principal moments, keeping mass, centre of mass and axes",
    )
    add_policies(sp)
    sp.set_defaults(run=run, body=False)


def add_model_flags(sp: argparse.ArgumentParser) -> None:
    """The flags doctor and fill share."""
    sp.add_argument(
        "--package-path",
        action="append",
        default=[],
        metavar="NAME=DIR",
        help="where package://NAME/ (or model://NAME/) meshes are (repeatable)",
    )
    sp.add_argument(
        "--from",
        dest="source",
        choices=("collision", "visual"),
        default="collision",
        help="the geometry to compute from (default collision; visual when a link has none)",
    )
    g = sp.add_mutually_exclusive_group()
    g.add_argument("--density", type=density, help="kg/m^3 or a material, for every link")
    g.add_argument("--material", type=density, help="a material name (same as --density NAME)")
    g.add_argument(
        "--mass-from-model",
        action="store_true",
        help="keep each link's mass from the model (the default of doctor without --density)",
    )


def packages(items: list[str]) -> dict[str, str]:
    """--package-path NAME=DIR pairs; raises ValueError on a bad one."""
    out = {}
    for item in items:
        name, sep, folder = item.partition("=")
        if not sep or not folder:
            raise ValueError(f"--package-path wants NAME=DIR, got '{item}'")
        out[name] = folder
    return out


def checked(args: argparse.Namespace) -> dict[str, Any]:
    out: dict[str, Any] = {
        "unit": "m",
        **policies(args),
    }
    d = args.material or args.density
    if d is not None:
        out["density"] = d
    return out


def run(args: argparse.Namespace) -> int:
    from .._robot.text import render

    if args.minimal and not args.fix:
        print("massprop: error: --minimal goes with --fix OUT", file=sys.stderr)
        return 2
    if args.against and args.fix:
        print("massprop: error: --against compares two models; --fix repairs one", file=sys.stderr)
        return 2
    if args.map and not args.against:
        print("massprop: error: --map goes with --against OTHER", file=sys.stderr)
        return 2
    try:
        pk = packages(args.package_path)
    except ValueError as err:
        print(f"massprop: error: {err}", file=sys.stderr)
        return 2
    try:
        report = examined(args.model, args, pk)
    except (MassPropError, OSError) as err:
        fail(args.model, err)
        return 1
    if args.against:
        return _against(args, report, pk)
    if args.format == "json":
        sys.stdout.write(json.dumps(report.to_dict(), indent=1) + "\n")
    else:
        sys.stdout.write(render(report))
    if args.fix:
        from .._robot.fix import repaired

        try:
            editor, notes = repaired(report, minimal=args.minimal)
        except MassPropError as err:
            fail(args.model, err)
            return 1
        for n in notes:
            print(f"massprop: {n}", file=sys.stderr)
        if not save(editor, args.fix):
            return 1
        if not loads(args.fix, pk):
            return 1
    return report.exit_code()


def examined(path: str, args: argparse.Namespace, pk: dict[str, str]) -> Report:
    """The doctor's report on the model at ``path`` with the command line's flags."""
    from .._robot.doctor import examine, read_model

    return examine(
        read_model(path, pk),
        density=args.material or args.density,
        mass_from_model=True if args.mass_from_model else None,
        source=args.source,
        **policies(args),
    )


def _against(args: argparse.Namespace, report: Any, pk: dict[str, str]) -> int:
    """The model compared with --against OTHER: 0 when they agree, 1 when not."""
    from .._robot.against import compare, read_mapping, render

    try:
        mapping = read_mapping(args.map) if args.map else None
    except MassPropError as err:
        fail(args.map, err)
        return 1
    try:
        other = examined(args.against, args, pk)
    except (MassPropError, OSError) as err:
        fail(args.against, err)
        return 1
    try:
        result = compare(report, other, mapping)
    except MassPropError as err:
        fail(args.map or args.against, err)
        return 1
    if args.format == "json":
        sys.stdout.write(json.dumps(result.to_dict(), indent=1) + "\n")
    else:
        sys.stdout.write(render(result))
    return result.exit_code()


def loads(path: str, pk: dict[str, str]) -> bool:
    """Whether every simulator loads the model --fix wrote; each link that still makes
    one refuse it is said, with why."""
    from .._robot.doctor import options, read_model
    from .._robot.rules import verdicts

    try:
        model = read_model(path, pk)
    except MassPropError as err:
        fail(path, err)
        return False
    opts = options(model)
    refused = [
        (link.name, sim, v.why)
        for link in model.links
        for sim, v in verdicts(link, model.kind, opts).items()
        if v.action == "reject"
    ]
    for name, sim, why in refused:
        print(
            f"massprop: {path}: link '{name}' still makes {sim} refuse the model: {why}",
            file=sys.stderr,
        )
    return not refused
