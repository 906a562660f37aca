"""``massprop props``: volume, mass, centre of mass, inertia and principal frame of each
file (text, JSON, or a URDF/SDF/MJCF inertial)."""

from __future__ import annotations

import argparse
import json
import os
import sys
from typing import Any, Optional

from .._core import MassPropError
from .._props import mass_properties
from .._result import MassProperties, PartProperties
from ._flags import add_body, add_format, add_report_units, emit, fail, request
from ._text import parts_alone_text, props_text, report_units


def add(sub: Any) -> None:
    sp = sub.add_parser("props", help="volume, mass, centre of mass, inertia, principal frame")
    sp.add_argument("files", nargs="+", metavar="FILE")
    add_body(sp)
    sp.add_argument(
        "--per-part",
        action="store_true",
        help="also list each part (OBJ object/material, PLY or STL colour, glTF node, 3MF "
        "object, STL solid) or solid body, each integrated on its own",
    )
    sp.add_argument(
        "--digits",
        action="store_true",
        help="print each number only to the digits that are meaningful: to the decimal place "
        "of the larger of its certified error bound and of how far the file's own precision "
        "(float32 in binary STL and glTF, the printed digits of text formats) can move it; "
        "JSON gains the *_input_sensitivity keys",
    )
    add_report_units(sp)
    sp.add_argument(
        "--ascii",
        action="store_true",
        help="units as mm^3 and g*mm^2 (the default when the output is not a terminal)",
    )
    add_format(sp, ("tsv", "urdf", "sdf", "mjcf"))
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
        "-o",
        "--output",
        metavar="OUT",
        help="write the output here instead of stdout (for a robot file: one input, and "
        "--full meshes are referenced from it)",
    )
    g.add_argument(
        "--collision",
        choices=["mesh", "box", "ellipsoid"],
        default="mesh",
        help="collision geometry of --full: the mesh or the equivalent primitive",
    )
    sp.set_defaults(run=run, body=True)


def run(args: argparse.Namespace) -> int:
    if args.format in ("urdf", "sdf", "mjcf"):
        return _robot(args)
    opts = request(args)
    # a mass for the whole with --per-part was refused with the request (exit 2)
    per_part = args.per_part or any(isinstance(opts.get(k), dict) for k in ("density", "mass"))
    opts["parts"] = per_part
    # the input sensitivity is measured on the surface as stored, not on a repaired one
    sensitive = bool(getattr(args, "digits", False)) and not (opts["close_holes"] or opts["hull"])
    docs: list[dict[str, Any]] = []
    texts: list[str] = []
    unicode = not args.ascii and args.output is None and sys.stdout.isatty()
    status = 0
    for path in args.files:
        whole: Optional[MassProperties] = None
        parts: Optional[list[PartProperties]] = None
        try:
            # the file is read by the core: printing the numbers needs no arrays
            whole = mass_properties(path, **opts, error_bounds=True, input_sensitivity=sensitive)
            parts = whole.parts if per_part else None
        except (MassPropError, OSError) as err:
            fail(path, err)
            status = 1
            if not args.per_part:
                continue
            try:
                # the whole has no answer: each part on its own still may
                from .._mesh import load
                from .._parts import mass_properties_per_part

                parts = mass_properties_per_part(load(path), **opts)
            except (MassPropError, OSError):
                continue
        as_json = args.format == "json"
        # only what is printed is made: a 200 000-part file's text and JSON each cost
        # seconds
        doc: dict[str, Any] = {}
        text = ""
        try:
            if as_json:
                doc = {"file": path, **(whole.to_dict() if whole is not None else {})}
                if whole is not None:
                    # the units the text would print: the JSON's figures stay SI
                    doc["report_units"] = report_units(whole, args.report_units)
                    doc.update(_step_record(path, opts))
            elif whole is not None:
                # the core's table lists the parts, when the whole has them
                text = props_text(
                    path, whole, bool(args.digits), args.report_units, unicode, args.format
                )
            elif args.format == "tsv":
                # the parts that have figures, when the whole has none
                text = parts_alone_text(parts or [], args.report_units, True, "tsv")
            else:
                text = f"{path}: whole not integrated"
                if parts is not None:
                    text += "\n" + parts_alone_text(parts, args.report_units, unicode)
            if args.format == "text" and whole is not None:
                text += _step_text(path, opts)
            if args.format == "tsv" and len(args.files) > 1:
                text = f"file\t{path}\n{text}"  # which file each table is of
        except MassPropError as err:
            # --report-units given for a file in mesh units (no unit given or declared)
            fail(path, err)
            status = 1
            continue
        if parts is not None:
            if as_json:
                doc["parts"] = [p.to_dict() for p in parts]
            failed = [p for p in parts if p.properties is None]
            if failed and whole is not None:
                # the exit code says a part was not integrated: so does one line (when the
                # whole failed, its line said so already)
                first = failed[0]
                print(
                    f"massprop: error: {path}: {len(failed)} of {len(parts)} parts have no "
                    f"properties (part '{first.name}': {first.error})",
                    file=sys.stderr,
                )
            if failed:
                status = 1
        elif (
            args.format == "text"
            and whole is not None
            and whole.check is not None
            and whole.check.components > 1
        ):
            text += (
                f"\n  note: {whole.check.components} connected components (--per-part lists them)"
            )
        docs.append(doc)
        texts.append(text)
    out = ""
    if args.format == "json":
        if docs:
            out = json.dumps(docs[0] if len(args.files) == 1 else docs, indent=2) + "\n"
    elif texts:
        out = "\n\n".join(texts) + "\n"
    return status if emit(out, args.output) else 1


def _robot(args: argparse.Namespace) -> int:
    """props --format urdf|sdf|mjcf: one element (or file) per input file; an
    assembly's parts are listed in a comment above its one inertial. With ``--full``,
    a mesh the simulator cannot load (PLY, glTF, 3MF, OFF) is written beside the output
    as STL, and with ``--output`` the mesh is referenced relative to the output file."""
    if args.output and len(args.files) > 1:
        print("massprop: error: --output takes one input file", file=sys.stderr)
        return 2
    from .._export.robot import document
    from .._mesh import load

    status = 0
    for path in args.files:
        try:
            mesh = load(path)
            p = mass_properties(mesh, **request(args))
            if p.unit is None:
                print(
                    f"massprop: warning: {path}: no --unit given; the mesh units are written "
                    "as metres (URDF, SDF and MJCF are SI)",
                    file=sys.stderr,
                )
            link = args.link or os.path.splitext(os.path.basename(path))[0]
            frame = "principal" if (args.principal or args.frame == "principal") else "mesh"
            mesh_file, keep = (path, False) if not args.full else _loadable(args, path, mesh)
            text = document(
                p,
                args.format,
                mesh_file,
                link=link,
                frame=frame,
                collision=args.collision,
                full=args.full,
                keep_path=keep,
            )
        except (MassPropError, OSError) as err:
            fail(path, err)
            status = 1
            continue
        if not emit(text, args.output):
            return 1
    return status


def _loadable(args: argparse.Namespace, path: str, mesh: Any) -> tuple[str, bool]:
    """The mesh file a full robot file refers to, and whether that path is relative to
    the output: the input when the simulator reads its format, else an STL copy written
    beside the output (the working folder for standard output)."""
    from .._export.robot import SIMULATOR_MESHES
    from ..formats import save

    out_dir = os.path.dirname(os.path.abspath(args.output)) if args.output else os.getcwd()
    target = os.path.abspath(path)
    if os.path.splitext(path)[1].lower() not in SIMULATOR_MESHES[args.format]:
        stem = os.path.splitext(os.path.basename(path))[0]
        target = os.path.join(out_dir, stem + ".stl")
        save(mesh, target)
        print(
            f"massprop: note: {path}: {args.format.upper()} loaders do not read "
            f"{os.path.splitext(path)[1] or 'this format'}; wrote {target} for the robot file",
            file=sys.stderr,
        )
    if args.output:
        return os.path.relpath(target, out_dir), True
    return (target if target != os.path.abspath(path) else path), False


def _step_model(path: str) -> Any:
    """The STEP file's model (read once: the reader keeps the last file), None for
    another file."""
    from .._step import is_step

    if not is_step(path):
        return None
    from .._mesh import load

    return load(path)


def _step_text(path: str, opts: dict[str, Any]) -> str:
    """For a STEP file, where the figures come from and how far the other source is."""
    model = _step_model(path)
    if model is None:
        return ""
    from .._step.compare import text

    return "\n" + text(model, opts)


def _step_record(path: str, opts: dict[str, Any]) -> dict[str, Any]:
    """For a STEP file, the JSON's ``step`` key (see ``_step.compare.record``)."""
    model = _step_model(path)
    if model is None:
        return {}
    from .._step.compare import record

    return {"step": record(model, opts)}
