"""The ``massprop`` command: ``props``, ``moments``, ``fit`` and ``check``.

Units: with ``--unit`` (or a unit the file declares: glTF, 3MF) every figure is SI
(m, kg, kg*m^2) and ``--density`` is kg/m^3; otherwise figures are in mesh units.

Exit codes: 0 success; 1 bad input (one line ``massprop: error: FILE: reason`` on stderr
per bad file, the other files still processed); 2 usage error.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from typing import Any, Callable, Optional

import numpy as np

from . import __version__
from ._core import MassPropError
from ._mesh import Mesh, load
from ._parts import PartProperties, mass_properties_per_part
from ._primitives import equivalent_box, equivalent_ellipsoid
from ._props import (
    MODES,
    CheckReport,
    MassProperties,
    check,
    mass_properties,
    moments_with_warnings,
)
from ._results import write_batch
from ._sim import document
from ._units import MATERIALS, UNITS, material_density
from ._urdf_fill import fill
from .formats import save

EPILOG = (
    "Without --unit, L = mesh length unit and M = mass unit of the density (M/L^3); with "
    f"--unit ({', '.join(UNITS)}) results are SI and densities kg/m^3. Materials for "
    "--density: " + ", ".join(sorted(MATERIALS)) + "."
)


def _positive(text: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not (np.isfinite(x) and x > 0):
        raise argparse.ArgumentTypeError(f"must be positive and finite, got {text}")
    return x


def _density(text: str) -> Any:
    """A positive number, or a material name from the table."""
    try:
        float(text)
    except ValueError:
        try:
            material_density(text)
        except MassPropError as err:
            raise argparse.ArgumentTypeError(str(err)) from None
        return text
    return _positive(text)


def _length(text: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not (np.isfinite(x) and x >= 0):
        raise argparse.ArgumentTypeError(f"must be a finite length >= 0, got {text}")
    return x


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not WIDTHxHEIGHT, e.g. 900x700") from None
    if not (64 <= w <= 8000 and 120 <= h <= 8000):
        raise argparse.ArgumentTypeError(f"{w}x{h} is outside 64x120 .. 8000x8000")
    return w, h


def _order(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if not 0 <= n <= 40:
        raise argparse.ArgumentTypeError(f"must be between 0 and 40, got {n}")
    return n


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="massprop",
        description="Exact mass properties and moments of solids given as triangle meshes.",
        epilog=EPILOG,
    )
    p.add_argument("--version", action="version", version=f"massprop {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def policies(sp: argparse.ArgumentParser) -> None:
        sp.add_argument(
            "--close-holes",
            action="store_true",
            help="close each hole by a fan of triangles around its centroid",
        )
        sp.add_argument("--hull", action="store_true", help="use the convex hull of the vertices")
        sp.add_argument(
            "--weld-tolerance",
            type=_length,
            default=0.0,
            metavar="D",
            help="vertices closer than D count as one for the checks (default 0: equal only)",
        )

    def material(sp: argparse.ArgumentParser) -> None:
        g = sp.add_mutually_exclusive_group()
        g.add_argument(
            "--density",
            type=_density,
            default=1.0,
            help="M/L^3 (kg/m^3 with --unit), or a material name (default 1)",
        )
        g.add_argument("--mass", type=_positive, help="sets the mass; density = mass / volume")
        sp.add_argument(
            "--unit",
            choices=list(UNITS),
            help="the mesh's length unit; results are then SI",
        )
        sp.add_argument(
            "--mode",
            choices=list(MODES),
            default="solid",
            help="shell: the mass lies on the surface (thin walls, open meshes)",
        )
        sp.add_argument("--thickness", type=_positive, help="shell wall thickness, L")
        sp.add_argument("--areal-density", type=_positive, help="shell mass per area, M/L^2")
        policies(sp)

    def fmt(sp: argparse.ArgumentParser, extra: Sequence[str] = ()) -> None:
        sp.add_argument("--format", choices=["text", "json", *extra], default="text")

    sp = sub.add_parser("props", help="volume, mass, centre of mass, inertia, principal frame")
    sp.add_argument("files", nargs="+", metavar="FILE")
    material(sp)
    sp.add_argument(
        "--per-part",
        action="store_true",
        help="also list each file part (OBJ object, glTF node, 3MF item) or solid body",
    )
    fmt(sp, ("urdf", "sdf", "mjcf"))
    g = sp.add_argument_group("robot description output (--format urdf|sdf|mjcf)")
    g.add_argument(
        "--frame",
        choices=["mesh", "principal"],
        default="mesh",
        help="URDF/SDF inertial frame axes: the mesh's, or the principal axes (rpy)",
    )
    g.add_argument(
        "--principal", action="store_true", help="MJCF: quat + diaginertia instead of fullinertia"
    )
    g.add_argument(
        "--link", default=None, metavar="NAME", help="link/body name (default: file stem)"
    )
    g.add_argument(
        "--full", action="store_true", help="a complete one-link file using the mesh as geometry"
    )
    g.add_argument(
        "--collision",
        choices=["mesh", "box", "ellipsoid"],
        default="mesh",
        help="collision geometry of --full: the mesh or the equivalent primitive",
    )

    sp = sub.add_parser("moments", help="the moments m_pqr = ∫ x^p y^q z^r dV up to an order")
    sp.add_argument("file", metavar="FILE")
    sp.add_argument("--order", type=_order, required=True)
    sp.add_argument("--about", choices=["origin", "centroid"], default="origin")
    policies(sp)
    fmt(sp)

    sp = sub.add_parser("fit", help="the box or ellipsoid with the same principal moments")
    sp.add_argument("file", metavar="FILE")
    sp.add_argument("--shape", choices=["box", "ellipsoid"], required=True)
    sp.add_argument("--match", choices=["density", "mass"], default="density")
    material(sp)
    fmt(sp)
    sp.add_argument("-o", "--output", metavar="OUT", help="also write the primitive (.stl or .obj)")

    sp = sub.add_parser("view", help="a picture: mesh, centre of mass, principal axes, primitive")
    sp.add_argument("file", metavar="FILE")
    sp.add_argument("-o", "--output", required=True, metavar="OUT.png")
    sp.add_argument("--shape", choices=["box", "ellipsoid", "none"], default="ellipsoid")
    sp.add_argument("--size", type=_size, default=(900, 700), metavar="WxH")
    sp.add_argument("--views", choices=["iso", "three"], default="iso")
    material(sp)

    sp = sub.add_parser("report", help="a self-contained HTML report with an interactive 3D view")
    sp.add_argument("file", metavar="FILE")
    sp.add_argument("-o", "--output", required=True, metavar="OUT.html")
    sp.add_argument("--shape", choices=["box", "ellipsoid", "none"], default="ellipsoid")
    material(sp)

    sp = sub.add_parser(
        "batch",
        help="mass properties of many files into a results table (resumable, parallel, Dask)",
        description="One record per file (status ok, repaired, refused, error or timeout), "
        "written as it completes. Exit 0 when the run completed (the statuses are in the "
        "results), 1 when it could not run, 2 for a usage error.",
    )
    sp.add_argument("inputs", nargs="+", metavar="PATH_OR_GLOB", help="files, folders, globs, URLs")
    sp.add_argument("--out", required=True, metavar="RESULTS", help=".parquet, .jsonl or .csv")
    sp.add_argument("--jobs", type=int, default=None, metavar="N", help="files in flight locally")
    sp.add_argument(
        "--isolate",
        action="store_true",
        help="one process per worker (a file past --timeout has its process killed) "
        "instead of threads",
    )
    sp.add_argument("--resume", action="store_true", help="skip files already in RESULTS")
    sp.add_argument("--timeout", type=_positive, default=60.0, metavar="S", help="seconds per file")
    sp.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask scheduler (tcp://...)")
    g = sp.add_mutually_exclusive_group()
    g.add_argument("--density", type=_density, default=1.0, help="number or material name")
    g.add_argument("--material", type=_density, help="a material name (needs --unit)")
    sp.add_argument("--unit", choices=list(UNITS))
    sp.add_argument("--close-holes", action="store_true")
    sp.add_argument("--order", type=_order, default=None, help="also central moments to this order")
    sp.add_argument("--no-progress", action="store_true", help="only the closing summary")

    sp = sub.add_parser(
        "urdf-fill", help="compute every link's <inertial> of a URDF from its meshes"
    )
    sp.add_argument("urdf", metavar="ROBOT.urdf")
    g = sp.add_mutually_exclusive_group()
    g.add_argument(
        "--density", type=_density, default=1000.0, help="kg/m^3 or material (default water, 1000)"
    )
    g.add_argument("--material", type=_density, help="a material name (same as --density NAME)")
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
    policies(sp)

    sp = sub.add_parser("check", help="is the mesh the closed, outward surface of a solid?")
    sp.add_argument("files", nargs="+", metavar="FILE")
    sp.add_argument("--weld-tolerance", type=_length, default=0.0, metavar="D")
    fmt(sp)
    return p


def _fail(path: str, err: BaseException) -> None:
    msg = str(err)
    if isinstance(err, FileNotFoundError):
        msg = "no such file"
    elif isinstance(err, OSError) and err.strerror:
        msg = err.strerror
    prefix = f"{path}: "
    if msg.startswith(prefix):
        msg = msg[len(prefix) :]
    print(f"massprop: error: {path}: {msg}", file=sys.stderr)


def _each(paths: Sequence[str], work: Callable[[str, Mesh], Any]) -> tuple[list[Any], int]:
    """Runs ``work`` on every file; a bad file costs one error line, not the run."""
    out, status = [], 0
    for path in paths:
        try:
            out.append(work(path, load(path)))
        except (MassPropError, OSError) as err:
            _fail(path, err)
            status = 1
    return out, status


def _num(x: float) -> str:
    return f"{x:.12g}"


def _vec(v: Any) -> str:
    return "  ".join(f"{x:>19.12g}" for x in v)


def _options(args: argparse.Namespace) -> dict[str, Any]:
    """The mass_properties keywords of the material and policy flags."""
    return {
        "density": args.density,
        "mass": args.mass,
        "unit": args.unit,
        "mode": args.mode,
        "thickness": args.thickness,
        "areal_density": args.areal_density,
        "close_holes": args.close_holes,
        "hull": args.hull,
        "weld_tolerance": args.weld_tolerance,
    }


def _props_lines(p: MassProperties) -> list[str]:
    u = p.units()
    L, M, inertia = u["length"].split(" ")[0], u["mass"].split(" ")[0], u["inertia"]
    what = "convex hull of the vertices" if p.hull else p.mode
    if p.input_unit is not None:
        src = "declared by the file" if p.unit_source == "file" else "--unit"
        unit_note = f"; mesh unit {p.input_unit} ({src}), results in SI"
    else:
        unit_note = "; mesh units (no --unit given)"
    lines = [f"  body               {what}{unit_note}"]
    if p.volume is not None:
        label = "material volume" if p.mode == "shell" else "volume"
        lines.append(f"  {label:<18} {_num(p.volume)} {u['volume']}")
    lines += [
        f"  surface area       {_num(p.area)} {u['area']}",
    ]
    if p.thickness is not None:
        lines.append(f"  wall thickness     {_num(p.thickness)} {L}")
    if p.mode == "shell":
        made_of = ""
        if p.thickness is not None:
            made_of = f" (= density {_num(p.density / p.thickness)} x thickness)"
        lines.append(f"  areal density      {_num(p.density)} {u['density']}{made_of}")
    else:
        lines.append(f"  density            {_num(p.density)} {u['density']}")
    lines += [
        f"  mass               {_num(p.mass)} {M}",
        f"  centre of mass     {_vec(p.center_of_mass)}  {L}",
        f"  inertia about the centre of mass, mesh axes, {inertia} (off-diagonal = -∫xy dm):",
        *[f"    {_vec(row)}" for row in p.inertia],
        f"  principal moments  {_vec(p.principal_moments)}  {inertia} (ascending)",
        "  principal axes (one per row, a right-handed frame):",
        *[f"    {_vec(axis)}" for axis in p.principal_axes.T],
        f"  radii of gyration  {_vec(p.radii_of_gyration)}  {L}",
    ]
    if any(p.repeated):
        lines.append(
            "  note: repeated principal moments; their axes are any basis of the eigenspace"
        )
    if not (p.positive_definite and p.triangle_inequality):
        lines.append("  WARNING: the inertia is not physically valid")
    lines += [f"  warning: {w}" for w in p.warnings]
    return lines


def _props_text(path: str, p: MassProperties) -> str:
    c = p.check
    state = ""
    if c is not None:
        state = f" ({c.vertices} vertices, {c.faces} faces, {c.components} component(s))"
    return "\n".join([f"{path}{state}", *_props_lines(p)])


def _part_text(part: PartProperties) -> str:
    head = f"  part '{part.name}' ({part.faces} faces)"
    if part.properties is None:
        return f"{head}: not integrated: {part.error}"
    p = part.properties
    u = p.units()
    L, M = u["length"].split(" ")[0], u["mass"].split(" ")[0]
    vol = f"volume {_num(p.volume)} {u['volume']}, " if p.volume is not None else ""
    return (
        f"{head}: {vol}mass {_num(p.mass)} {M}, centre of mass "
        f"{' '.join(_num(x) for x in p.center_of_mass)} {L}"
    )


def _cmd_props(args: argparse.Namespace) -> int:
    opts = _options(args)
    if args.per_part and args.mass is not None:
        print(
            "massprop: error: --mass sets one body's mass; it cannot go with --per-part",
            file=sys.stderr,
        )
        return 2
    docs: list[dict[str, Any]] = []
    texts: list[str] = []
    status = 0
    for path in args.files:
        try:
            mesh = load(path)
            parts = mass_properties_per_part(mesh, **opts) if args.per_part else None
            whole: Optional[MassProperties] = None
            try:
                whole = mass_properties(mesh, **opts)
            except MassPropError as err:
                if parts is None:
                    raise
                _fail(path, err)
                status = 1
        except (MassPropError, OSError) as err:
            _fail(path, err)
            status = 1
            continue
        doc: dict[str, Any] = {"file": path, **(whole.to_dict() if whole is not None else {})}
        text = _props_text(path, whole) if whole is not None else f"{path}: whole not integrated"
        if parts is not None:
            doc["parts"] = [p.to_dict() for p in parts]
            text += f"\n  {len(parts)} part(s):\n" + "\n".join(_part_text(p) for p in parts)
            if any(p.properties is None for p in parts):
                status = 1
        elif whole is not None and whole.check is not None and whole.check.components > 1:
            text += (
                f"\n  note: {whole.check.components} connected components (--per-part lists them)"
            )
        docs.append(doc)
        texts.append(text)
    if args.format == "json":
        if docs:
            print(json.dumps(docs[0] if len(args.files) == 1 else docs, indent=2))
    elif texts:
        print("\n\n".join(texts))
    return status


def _cmd_props_robot(args: argparse.Namespace) -> int:
    """props --format urdf|sdf|mjcf: one element (or file) per input file."""
    status = 0
    for path in args.files:
        try:
            p = mass_properties(load(path), **_options(args))
            if p.unit is None:
                print(
                    f"massprop: warning: {path}: no --unit given; the mesh units are written "
                    "as metres (URDF, SDF and MJCF are SI)",
                    file=sys.stderr,
                )
            link = args.link or os.path.splitext(os.path.basename(path))[0]
            frame = "principal" if (args.principal or args.frame == "principal") else "mesh"
            print(
                document(
                    p,
                    args.format,
                    path,
                    link=link,
                    frame=frame,
                    collision=args.collision,
                    full=args.full,
                ),
                end="",
            )
        except (MassPropError, OSError) as err:
            _fail(path, err)
            status = 1
    return status


def _mesh_or_fail(path: str) -> Optional[Mesh]:
    try:
        return load(path)
    except (MassPropError, OSError) as err:
        _fail(path, err)
        return None


def _cmd_view(args: argparse.Namespace) -> int:
    from ._props import view

    mesh = _mesh_or_fail(args.file)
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
            **_options(args),
        )
    except (MassPropError, OSError) as err:
        _fail(args.file, err)
        return 1
    note = "" if pic.properties is not None else " (not a closed solid: mesh and holes only)"
    print(f"{args.output}: {pic.image.shape[1]}x{pic.image.shape[0]} picture{note}")
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from ._report import write_report

    mesh = _mesh_or_fail(args.file)
    if mesh is None:
        return 1
    try:
        write_report(mesh, args.output, name=args.file, shape=args.shape, **_options(args))
    except (MassPropError, OSError) as err:
        _fail(args.file, err)
        return 1
    print(f"{args.output}: report of {args.file}")
    return 0


def _cmd_batch(args: argparse.Namespace) -> int:
    if args.jobs is not None and args.jobs < 1:
        print(f"massprop: error: --jobs must be at least 1, got {args.jobs}", file=sys.stderr)
        return 2
    client = None
    try:
        if args.scheduler:
            try:
                from dask.distributed import Client
            except ImportError:
                raise MassPropError(
                    "--scheduler needs Dask: pip install 'massprop[dask]'"
                ) from None
            try:
                client = Client(args.scheduler, timeout=30)  # type: ignore[no-untyped-call]
            except OSError as err:
                raise MassPropError(f"cannot reach the scheduler {args.scheduler}: {err}") from None
        counts = write_batch(
            args.inputs,
            args.out,
            resume=args.resume,
            progress=not args.no_progress,
            density=args.material or args.density,
            unit=args.unit,
            close_holes=args.close_holes,
            order=args.order,
            timeout=args.timeout,
            jobs=args.jobs,
            workers="processes" if args.isolate else "threads",
            client=client,
        )
    except (MassPropError, OSError) as err:
        _fail(args.out, err)
        return 1
    finally:
        if client is not None:
            client.close()  # type: ignore[no-untyped-call]
    if not counts and args.no_progress:
        print("massprop: nothing to do", file=sys.stderr)
    return 0


def _cmd_urdf_fill(args: argparse.Namespace) -> int:
    packages = {}
    for item in args.package_path:
        name, sep, folder = item.partition("=")
        if not sep or not name:
            print(f"massprop: error: --package-path wants NAME=DIR, got '{item}'", file=sys.stderr)
            return 2
        packages[name] = folder
    try:
        density = args.material or args.density
        text, results = fill(
            args.urdf,
            density=density,
            mass_from_urdf=args.mass_from_urdf,
            packages=packages,
            close_holes=args.close_holes,
            hull=args.hull,
            weld_tolerance=args.weld_tolerance,
        )
    except (MassPropError, OSError) as err:
        _fail(args.urdf, err)
        return 1
    for r in results:
        what = f"mass {_num(r.properties.mass)} kg" if r.properties is not None else "unchanged"
        print(f"massprop: link '{r.name}': {what} ({r.note})", file=sys.stderr)
        for w in r.properties.warnings if r.properties is not None else []:
            print(f"massprop: warning: link '{r.name}': {w}", file=sys.stderr)
    if args.output:
        with open(args.output, "w", encoding="utf-8") as fh:
            fh.write(text)
    else:
        sys.stdout.write(text)
    return 0


def _cmd_moments(args: argparse.Namespace) -> int:
    def work(path: str, mesh: Mesh) -> dict[str, Any]:
        m, notes = moments_with_warnings(
            mesh,
            args.order,
            about=args.about,
            close_holes=args.close_holes,
            hull=args.hull,
            weld_tolerance=args.weld_tolerance,
        )
        return {
            "file": path,
            "order": args.order,
            "about": args.about,
            "moments": [[p, q, r, v] for (p, q, r), v in m.items()],
            "warnings": notes,
        }

    results, status = _each([args.file], work)
    for doc in results:
        if args.format == "json":
            print(json.dumps(doc, indent=2))
        else:
            print(
                f"{doc['file']}: moments ∫ x^p y^q z^r dV about the {doc['about']}, "
                f"units L^(3+p+q+r)"
            )
            for p, q, r, v in doc["moments"]:
                print(f"  {p:>2} {q:>2} {r:>2}  {v!r}")
            for w in doc["warnings"]:
                print(f"  warning: {w}")
    return status


def _cmd_fit(args: argparse.Namespace) -> int:
    def work(path: str, mesh: Mesh) -> dict[str, Any]:
        props = mass_properties(mesh, **_options(args))
        fit = (equivalent_box if args.shape == "box" else equivalent_ellipsoid)(
            props, match=args.match
        )
        if args.output:
            save(fit.mesh, args.output)
        return {"file": path, **fit.to_dict(), "units": props.units()}

    results, status = _each([args.file], work)
    for doc in results:
        if args.format == "json":
            print(json.dumps(doc, indent=2))
        else:
            dims = "size (full edges)" if doc["shape"] == "box" else "semi-axes"
            print(
                f"{doc['file']}: equivalent {doc['shape']} (same principal moments, "
                f"same {doc['match']})"
            )
            L, M = doc["units"]["length"].split(" ")[0], doc["units"]["mass"].split(" ")[0]
            print(f"  centre      {_vec(doc['center'])}  {L}")
            print(f"  {dims:<11} {_vec(doc.get('size') or doc.get('semi_axes'))}  {L}")
            print(f"  mass        {_num(doc['mass'])} {M}")
            print("  axes (one per row, along the dimensions above):")
            for axis in np.asarray(doc["rotation"]).T:
                print(f"    {_vec(axis)}")
            if args.output:
                print(f"  written to {args.output}")
    return status


def _check_text(path: str, r: CheckReport) -> str:
    head = (
        f"{path}: {'ok' if r.ok else 'NOT OK'} ({r.vertices} vertices, {r.faces} faces, "
        f"{r.components} component(s))"
    )
    flags = (
        f"  watertight={r.watertight} consistently_oriented={r.consistently_oriented} "
        f"outward={r.outward} manifold={r.manifold}"
    )
    return "\n".join([head, flags, *[f"  - {p}" for p in r.problems]])


def _cmd_check(args: argparse.Namespace) -> int:
    results, status = _each(
        args.files, lambda path, mesh: (path, check(mesh, weld_tolerance=args.weld_tolerance))
    )
    if args.format == "json":
        docs = [{"file": path, **r.to_dict()} for path, r in results]
        if docs:
            print(json.dumps(docs[0] if len(args.files) == 1 else docs, indent=2))
    else:
        print("\n".join(_check_text(path, r) for path, r in results))
    if any(not r.ok for _, r in results):
        status = 1
    return status


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Runs the command line; returns the exit code."""
    args = _parser().parse_args(argv)
    commands = {
        "props": _cmd_props,
        "moments": _cmd_moments,
        "fit": _cmd_fit,
        "check": _cmd_check,
        "urdf-fill": _cmd_urdf_fill,
        "batch": _cmd_batch,
        "view": _cmd_view,
        "report": _cmd_report,
    }
    if args.command == "props" and args.format in ("urdf", "sdf", "mjcf"):
        if args.per_part:
            print(
                "massprop: error: --per-part does not go with --format " + args.format,
                file=sys.stderr,
            )
            return 2
        commands["props"] = _cmd_props_robot
    try:
        return commands[args.command](args)
    except KeyboardInterrupt:
        print("massprop: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
