"""The text the commands print: numbers to 12 digits with their units."""

from __future__ import annotations

from typing import Any

from .._core import CheckReport
from .._result import MassProperties, PartProperties
from ._digits import Uncertainty, meaningful, note


def num(x: float) -> str:
    return f"{x:.12g}"


def vec(v: Any) -> str:
    return "  ".join(f"{x:>19.12g}" for x in v)


def spaced(v: Any, uncertainty: float) -> str:
    """:func:`vec` with every entry to the decimal place of one uncertainty."""
    return "  ".join(f"{meaningful(x, uncertainty):>19}" for x in v)


def props_lines(p: MassProperties, digits: bool = False) -> list[str]:
    """The report's lines; ``digits``: each figure to the decimal place of its
    uncertainty (``--digits``, see ``_digits``)."""
    # the figures as plain lists: printing them needs no numpy
    d = p.to_dict()
    u, s = p.units(), p.unit_symbols()
    err = Uncertainty(p) if digits else None

    def fig(x: float, name: str, index: Any = ()) -> str:
        return num(x) if err is None else meaningful(x, err.of(name, index))

    def figs(values: Any, name: str, row: Any = None) -> str:
        return "  ".join(
            f"{fig(x, name, k if row is None else (row, k)):>19}" for k, x in enumerate(values)
        )

    L, M, inertia = s["length"], s["mass"], u["inertia"]
    what = "convex hull of the vertices" if p.hull else p.mode
    if p.input_unit is not None:
        src = "declared by the file" if p.unit_source == "file" else "--unit"
        unit_note = f"; mesh unit {p.input_unit} ({src}), results in SI"
    else:
        unit_note = "; mesh units (no --unit given)"
    lines = [f"  body               {what}{unit_note}"]
    if p.volume is not None:
        label = "material volume" if p.mode == "shell" else "volume"
        lines.append(f"  {label:<18} {fig(p.volume, 'volume')} {u['volume']}")
    lines += [
        f"  surface area       {num(p.area)} {u['area']}",
    ]
    if p.thickness is not None:
        lines.append(f"  wall thickness     {num(p.thickness)} {L}")
    if p.mode == "shell":
        made_of = ""
        if p.thickness is not None:
            made_of = f" (= density {num(p.density / p.thickness)} x thickness)"
        lines.append(f"  areal density      {num(p.density)} {u['density']}{made_of}")
    elif len({q.properties.density for q in p.parts if q.properties is not None}) > 1:
        lines.append(f"  mean density       {num(p.density)} {u['density']} (parts below)")
    else:
        lines.append(f"  density            {num(p.density)} {u['density']}")
    lines += [
        f"  mass               {fig(p.mass, 'mass')} {M}",
        f"  centre of mass     {figs(d['center_of_mass'], 'center_of_mass')}  {L}",
        f"  inertia about the centre of mass, mesh axes, {inertia} (off-diagonal = -∫xy dm):",
        *[f"    {figs(row, 'inertia', i)}" for i, row in enumerate(d["inertia"])],
        f"  principal moments  {figs(d['principal_moments'], 'principal_moments')}  {inertia} "
        "(ascending)",
        "  principal axes (one per row, a right-handed frame):",
        *[
            f"    {vec(axis) if err is None else spaced(axis, err.axis(p, k))}"
            for k, axis in enumerate(d["principal_axes"])
        ],
        "  radii of gyration  "
        + (
            vec(d["radii_of_gyration"])
            if err is None
            else "  ".join(
                f"{meaningful(r, err.radius(p, k)):>19}"
                for k, r in enumerate(d["radii_of_gyration"])
            )
        )
        + f"  {L}",
    ]
    if any(p.repeated):
        lines.append(
            "  note: repeated principal moments; their axes are any basis of the eigenspace"
        )
    if not (p.positive_definite and p.triangle_inequality):
        lines.append("  WARNING: the inertia is not physically valid")
    lines += [f"  warning: {w}" for w in p.warnings]
    return lines


def props_text(path: str, p: MassProperties, digits: bool = False) -> str:
    c = p.check
    state = ""
    if c is not None:
        state = f" ({c.vertices} vertices, {c.faces} faces, {c.components} component(s))"
    lines = [f"{path}{state}", *props_lines(p, digits)]
    if digits:
        lines += note(p)
    return "\n".join(lines)


def part_text(part: PartProperties) -> str:
    made_of = f", {part.material}" if part.material else ""
    head = f"  part '{part.name}' ({part.faces} faces{made_of})"
    if part.properties is None:
        return f"{head}: not integrated: {part.error}"
    p = part.properties
    u, s = p.units(), p.unit_symbols()
    L, M = s["length"], s["mass"]
    vol = f"volume {num(p.volume)} {u['volume']}, " if p.volume is not None else ""
    return (
        f"{head}: density {num(p.density)} {u['density']}, {vol}mass {num(p.mass)} {M}, "
        f"centre of mass {' '.join(num(x) for x in p.to_dict()['center_of_mass'])} {L}"
    )


def parts_text(path: str, parts: list[PartProperties], unit: str) -> str:
    """The table of ``massprop parts``: name, faces, closed, volume, bounding box."""
    rows = [f"{path}: {len(parts)} part(s)"]
    rows.append(f"  {'name':<24} {'faces':>8}  closed  {'volume':>19}  bounding box ({unit})")
    for p in parts:
        vol = "-"
        if p.properties is not None and p.properties.volume is not None:
            vol = num(p.properties.volume)
        lo, hi = p.bounds or ((), ())
        box = " .. ".join("(" + ", ".join(num(x) for x in c) + ")" for c in (lo, hi))
        closed = "yes" if p.closed else "no"
        rows.append(f"  {p.name:<24} {p.faces:>8}  {closed:<6}  {vol:>19}  {box}")
        if p.properties is None and p.error:
            rows.append(f"    {p.error}")
    return "\n".join(rows)


def check_text(path: str, r: CheckReport) -> str:
    head = (
        f"{path}: {'ok' if r.ok else 'NOT OK'} ({r.vertices} vertices, {r.faces} faces, "
        f"{r.components} component(s))"
    )
    flags = (
        f"  closed={r.closed} watertight={r.watertight} "
        f"consistently_oriented={r.consistently_oriented} outward={r.outward} "
        f"manifold={r.manifold}"
    )
    return "\n".join([head, flags, *[f"  - {p}" for p in r.problems]])
