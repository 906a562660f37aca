"""The text the commands print. A result's figures are the core's table
(``massprop::record::readable``); the part lists and check summaries here."""

from __future__ import annotations

from typing import Any, Optional

from .. import _core
from .._core import CheckReport
from .._result import MassProperties, PartProperties


def num(x: float) -> str:
    return f"{x:.12g}"


def vec(v: Any) -> str:
    return "  ".join(f"{x:>19.12g}" for x in v)


def props_text(
    path: str,
    p: MassProperties,
    digits: bool = False,
    units: Optional[str] = None,
    unicode: bool = False,
    form: str = "text",
) -> str:
    """The report of one file: its counts, then the core's table (``record::readable``:
    report units, aligned figures, the parts when it has them); ``form="tsv"``: the
    table as tab-separated values (units written as on a terminal, the figures as
    numbers a spreadsheet reads)."""
    if form == "tsv":
        table = _core.readable(p, report_units=units, digits=digits, unicode=True)
        return str(table["tsv"]).rstrip("\n")
    c = p.check
    state = ""
    if c is not None:
        state = f" ({c.vertices} vertices, {c.faces} faces, {c.components} component(s))"
    table = _core.readable(p, report_units=units, digits=digits, unicode=unicode)
    return f"{path}{state}\n{table['text']}"


def parts_alone_text(
    parts: list[PartProperties], units: Optional[str], unicode: bool, form: str = "text"
) -> str:
    """The parts of a file whose whole has no properties, as the core's table (its
    ``text``, or its ``tsv``)."""
    records = [q.to_dict() for q in parts]
    table = _core.readable_parts(records, report_units=units, unicode=unicode)
    return str(table[form]).rstrip("\n")


def report_units(p: MassProperties, units: Optional[str]) -> dict[str, str]:
    """The length and mass units the text of ``p`` uses (``units`` given, or the
    defaults)."""
    length, mass = _core.report_units(p, units)
    return {"length": length, "mass": mass}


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
