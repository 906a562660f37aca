"""``doctor --fix``: the model with its wrong inertials replaced, and ``fill``: every
link's inertial computed from its geometry."""

from __future__ import annotations

from typing import Optional, Union

from .doctor import Report, finite
from .model import Model
from .rigid import Rigid
from .rules import physically_valid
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
    editor = editor_of(report.model)
    notes = []
    for r in report.links:
        name = r.link.name
        if r.ok:
            continue
        a = r.link.authored
        if minimal:
            if r.valid or a is None:
                continue
            if a.rigid.mass <= 0:
                notes.append(
                    f"link '{name}': mass {a.rigid.mass:g} is not positive: --minimal keeps the mass, so it is left as it is"
                )
                continue
            new, change = nearest_valid(a.written)
            editor.minimal(r.link, new)
            notes.append(
                f"link '{name}': tensor moved to the nearest valid one (principal moments changed by {change:.3g} of the tensor's Frobenius norm)"
            )
            continue
        if r.computed is None:
            if not (r.link.from_geoms and report.model.kind in ("mjcf", "sdf", "usd")):
                notes.append(f"link '{name}': left as it is (no geometry to compute it from)")
            continue
        if report.model.kind == "mjcf" and r.link.from_geoms:
            notes.append(
                f"link '{name}': left as it is (MuJoCo weighs it from its geoms: give its visual geoms density=\"0\")"
            )
            continue
        ok, why = physically_valid(r.computed.mass, r.computed.inertia)
        if not ok:
            notes.append(
                f"link '{name}': left as it is: the computed inertial is not valid either ({why}: check its meshes)"
            )
            continue
        editor.replace(r.link, r.computed)
        notes.append(f"link '{name}': inertial replaced by the computed one ({r.computed.source})")
    return editor, notes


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
