"""``doctor --fix``: the model with its wrong inertials replaced, and ``fill``: every
link's inertial computed from its geometry."""

from __future__ import annotations

from typing import Optional, Union

import numpy as np

from .doctor import LinkReport, Report, finite
from .model import Model
from .rigid import Rigid
from .rules import MJ_MINVAL, physically_valid
from .usd import UsdEditor
from .write import Editor, nearest_valid

Edits = Union[Editor, UsdEditor]


def editor_of(model: Model) -> Edits:
    """The editor of the model's format: XML text edits, or a USD stage's MassAPI."""
    return UsdEditor(model) if model.kind == "usd" else Editor(model)


def repaired(report: Report, *, minimal: bool = False) -> tuple[Edits, list[str]]:
    """The model with every link that is not right replaced by its computed inertial
    (``minimal``: every invalid tensor moved to the nearest valid one), and a note per
    change; ``save`` the editor to write it."""
    from .._core import MassPropError

    editor = editor_of(report.model)
    notes = []
    seen: set[int] = set()
    for r in report.links:
        if r.ok:
            continue
        if r.link.element is not None and not isinstance(r.link.element, str):
            # the copies a <replicate> makes share one element: one edit, one note
            if id(r.link.element) in seen:
                continue
            seen.add(id(r.link.element))
        try:
            note = _repair(editor, report, r, minimal)
        except MassPropError as err:
            note = f"link '{r.link.name}': left as it is: {err}"
        if note:
            notes.append(note)
    return editor, notes


def _repair(editor: Edits, report: Report, r: LinkReport, minimal: bool) -> Optional[str]:
    """One link repaired, and what was done (None: nothing to say)."""
    name = r.link.name
    a = r.link.authored
    if r.link.file is not None:
        return f"link '{name}': left as it is: it is written in {r.link.file} (an <include> or <attach>), which --fix does not write: run massprop doctor --fix on that file"
    if minimal:
        if r.valid or a is None:
            return None
        if a.rigid.mass <= 0:
            return f"link '{name}': mass {a.rigid.mass:g} is not positive: --minimal keeps the mass, so it is left as it is"
        if not np.any(a.written):
            return _zero_tensor(editor, r)
        new, change = nearest_valid(a.written)
        editor.minimal(r.link, new)
        return f"link '{name}': tensor moved to the nearest valid one (principal moments changed by {change:.3g} of the tensor's Frobenius norm)"
    if r.computed is None:
        if r.link.from_geoms and report.model.kind in ("mjcf", "sdf", "usd"):
            return None
        why = "; ".join(r.unchecked) or "no geometry to compute it from"
        if not r.valid and a is not None and a.rigid.mass > 0 and np.any(a.written):
            # nothing to compute it from, but an invalid tensor must not stay: the model
            # would not load; the nearest valid one keeps mass, centre of mass and axes
            new, change = nearest_valid(a.written)
            editor.minimal(r.link, new)
            return f"link '{name}': not computed ({why}): its invalid tensor is moved to the nearest valid one instead (principal moments changed by {change:.3g} of the tensor's Frobenius norm)"
        return f"link '{name}': left as it is ({why})"
    if report.model.kind == "mjcf" and r.link.from_geoms:
        return f"link '{name}': left as it is (MuJoCo weighs it from its geoms: give its visual geoms density=\"0\")"
    ok, why = physically_valid(r.computed.mass, r.computed.inertia)
    if not ok:
        return f"link '{name}': left as it is: the computed inertial is not valid either ({why}: check its meshes)"
    editor.replace(r.link, r.computed)
    return f"link '{name}': inertial replaced by the computed one ({r.computed.source})"


def _zero_tensor(editor: Edits, r: LinkReport) -> str:
    """--minimal on a zero tensor: no valid tensor is nearest (every positive multiple of
    the identity is nearer than the last), so the geometry's tensor at the authored mass
    is written when there is one; a tiny one would be subnormal, which simulators
    refuse as they refuse zero."""
    name = r.link.name
    a = r.link.authored
    if a is not None and r.link.moving and a.rigid.mass < MJ_MINVAL:
        return f"link '{name}': left as it is: its tensor is zero and its mass {a.rigid.mass:.3g} kg is below what simulators take for a moving body (MuJoCo's mjMINVAL, {MJ_MINVAL:g}): give it a mass (or fix with --density)"
    if r.computed is None or not physically_valid(r.computed.mass, r.computed.inertia)[0]:
        return f"link '{name}': left as it is: its tensor is zero, which has no nearest valid tensor, and there is no geometry to compute one from"
    editor.replace(r.link, r.computed)
    return f"link '{name}': its tensor is zero, which has no nearest valid tensor: the inertial computed from its geometry at the authored mass is written ({r.computed.source})"


def filled(model: Model, computed: dict[str, Optional[Rigid]]) -> Edits:
    """The model with every link that has a computed inertial given it."""
    editor = editor_of(model)
    for link in model.links:
        r = computed.get(link.name)
        if r is not None:
            editor.replace(link, r)
    return editor


def fill(
    model: Model,
    *,
    density: Optional[object] = None,
    mass_from_model: bool = False,
    source: str = "collision",
    **policies: object,
) -> tuple[Edits, list[tuple[str, Optional[Rigid], str, bool]]]:
    """``massprop fill``: every link with geometry gets the inertial computed from it.
    Returns the editor (``save`` writes it) and, per link, (name, inertial or None,
    note, failed)."""
    from .._core import MassPropError
    from .compute import Geometry

    geometry = Geometry(density if density is not None else 1000.0, **policies)  # type: ignore[arg-type]
    computed: dict[str, Optional[Rigid]] = {}
    results: list[tuple[str, Optional[Rigid], str, bool]] = []
    for link in model.links:
        if link.unread:
            results.append((link.name, None, f"left as it is: {link.unread[0]}", True))
            continue
        try:
            r = geometry.link(link, source)
        except MassPropError as err:
            results.append((link.name, None, f"left as it is: {err}", True))
            continue
        if r is None:
            results.append((link.name, None, "no geometry; left as it is", False))
            continue
        if not finite(r):
            note = "left as it is: its geometry gives numbers too large for a float (sizes or scales out of range?)"
            results.append((link.name, None, note, True))
            continue
        note = r.source
        a = link.authored
        if mass_from_model:
            if a is None or a.rigid.mass <= 0:
                note += ", no mass in the model to keep: mass from the density"
            else:
                source_note = r.source
                r = r.with_mass(a.rigid.mass)
                r.source = source_note
                note += f", mass {a.rigid.mass!r} kept from the model"
        computed[link.name] = r
        results.append((link.name, r, note, False))
    return filled(model, computed), results
