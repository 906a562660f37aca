"""The doctor's report as text."""

from __future__ import annotations

from .cause import vector
from .doctor import LinkReport, Report
from .rigid import Rigid
from .rules import moments


def _rigid(r: Rigid) -> str:
    return f"mass {r.mass:.6g} kg, centre of mass {vector(r.com)} m, principal moments {vector(moments(r.inertia))} kg·m²"


def _link(r: LinkReport) -> list[str]:
    state = (
        "ok"
        if r.ok
        else ", ".join(
            w
            for w, bad in (
                ("INVALID", not r.valid),
                ("INCONSISTENT", r.consistent is False),
                ("UNCHECKED", r.consistent is None),
            )
            if bad
        )
    )
    lines = [f"link '{r.link.name}': {state}"]
    a = r.link.authored
    lines.append(f"  authored   {_rigid(a.rigid) if a is not None else 'none'}")
    if r.computed is not None:
        lines.append(f"  computed   {_rigid(r.computed)}")
        lines.append(f"             from {r.computed.source}")
    for sim, (inertial, why) in r.as_loaded.items():
        if inertial is None:
            lines.append(f"  as loaded  by {sim}: {why}")
            continue
        lines.append(f"  as loaded  by {sim}: {_rigid(inertial)}")
        lines.append(f"             {why}")
    sims = " · ".join(f"{k} {v.action}" for k, v in r.simulators.items())
    lines.append(f"  simulators {sims}")
    for k, v in r.simulators.items():
        if v.action != "accept" and v.why:
            lines.append(f"    {k}: {v.why}")
    for c in r.causes:
        lines.append(f"  cause {c.cause}: {c.evidence}")
    for u in r.unchecked:
        lines.append(f"  unchecked: {u}")
    for remedy in r.checkable:
        lines.append(f"  {remedy}")
    for n in r.link.notes + r.notes:
        lines.append(f"  note: {n}")
    return lines


def _whole(report: Report) -> list[str]:
    """The whole robot, a line per column, and the heaviest links' shares."""
    if not report.links:
        return []
    out = ["whole robot (root frame, every joint at zero):"]
    heaviest: dict[str, float] = {}
    totals = report.totals()
    width = max(len(t.column) for t in totals)
    for t in totals:
        if not t.counted:
            out.append(f"  {t.column:<{width}} none of the {len(report.links)} links has one")
            continue
        com = (
            vector(t.com) + " m"
            if t.com is not None
            else ("none (no mass)" if t.mass <= 0 else "not known (a link cannot be placed)")
        )
        line = f"  {t.column:<{width}} mass {t.mass:.6g} kg, centre of mass {com}"
        if t.left_out:
            line += f"; {len(t.left_out)} of {len(report.links)} links left out"
        out.append(line)
        heaviest = heaviest or t.shares
    if heaviest:
        top = sorted(heaviest.items(), key=lambda kv: -kv[1])[:5]
        out.append("  heaviest: " + ", ".join(f"{k} {100 * v:.1f} %" for k, v in top))
    return out


def render(report: Report) -> str:
    """The report, a paragraph per link that is not right and a line per link that is."""
    m = report.model
    mass = "masses from the model" if report.mass_from_model else "masses from the density"
    out = [
        f"{m.path}: {m.kind.upper()}, {len(report.links)} links; {mass}; computed from {report.source} geometry"
    ]
    for r in report.links:
        out.extend(_link(r) if not r.ok else [f"link '{r.link.name}': ok"])
    out.extend(_whole(report))
    for u in report.unread:
        out.append(f"not read: {u}")
    bad = [r for r in report.links if not r.ok]
    n = report.counts()
    if bad:
        out.append(
            f"{len(bad)} of {len(report.links)} links need attention: {n['invalid']} invalid, "
            f"{n['inconsistent']} inconsistent with their geometry, {n['unchecked']} unchecked"
        )
    elif report.links:
        out.append(f"all {len(report.links)} links are valid and consistent with their geometry")
    if report.unread:
        out.append(
            f"the model was not fully read ({len(report.unread)} thing(s) not read): not every body was checked"
        )
    return "\n".join(out) + "\n"
