"""``massprop doctor``: every link's authored inertial beside the one computed from its
geometry, each simulator's verdict, and the likely causes of what is wrong."""

from __future__ import annotations

import os
from dataclasses import dataclass, field, replace
from typing import Any, Optional

import numpy as np

from .._core import MassPropError
from . import mjcf, sdf, urdf
from .cause import Cause
from .causes import diagnose
from .compute import Density, Geometry
from .loaded import Loaded
from .loaded import mujoco as mujoco_loaded
from .model import Link, Model, numbers
from .rigid import Rigid
from .rules import MJ_MINVAL, Options, Verdict, physically_valid, verdicts
from .twins import mirror_mismatches
from .whole import Total, total
from .xmlfile import parse_xml, read_xml

KINDS = {"robot": "urdf", "sdf": "sdf", "mujoco": "mjcf"}


def read_model(path: str, packages: Optional[dict[str, str]] = None) -> Model:
    """A URDF, SDFormat or MJCF file, told apart by its root element, or a USD stage."""
    from . import usd

    if path.lower().endswith(usd.EXTENSIONS):
        return usd.read(path)
    text, root = read_xml(path, path, parse_xml)
    kind = KINDS.get(root.tag)
    if kind is None:
        raise MassPropError(
            f"{path}: the root element is <{root.tag}>: not a URDF (<robot>), SDFormat (<sdf>) or MJCF (<mujoco>) model"
        )
    reader = {"urdf": urdf.read, "sdf": sdf.read, "mjcf": mjcf.read}[kind]
    try:
        model = reader(path, text, root, packages or {})
        _unique_names(model)
    except MassPropError as err:
        raise MassPropError(f"{path}: {err}") from None
    return model


def _unique_names(model: Model) -> None:
    """Simulators refuse two links of one name (MuJoCo: "repeated name"; urdfdom); an
    SDFormat world may hold two models with links of one name."""
    if model.kind not in ("urdf", "mjcf"):
        return
    seen: set[str] = set()
    for link in model.links:
        if link.name in seen:
            raise MassPropError(
                f"two links are named '{link.name}' (the simulators refuse a repeated name)"
            )
        seen.add(link.name)


def options(model: Model) -> Options:
    """MuJoCo's compiler settings the model carries (MJCF, or a URDF's <mujoco>)."""
    o = Options()
    c = model.compiler
    if c is not None:
        return Options(c.balanceinertia, c.boundmass, c.boundinertia)
    if model.root is None:
        return o
    for c in model.root.iter("compiler"):
        o.balanceinertia = c.get("balanceinertia", "false") == "true" or o.balanceinertia
        o.boundmass = numbers(c.get("boundmass"), 1, "<compiler boundmass>", o.boundmass)[0]
        o.boundinertia = numbers(
            c.get("boundinertia"), 1, "<compiler boundinertia>", o.boundinertia
        )[0]
        if c.get("fusestatic") is not None:
            o.fusestatic = c.get("fusestatic") != "false"
    return o


#: the exit code when nothing is wrong but something could not be checked
UNCHECKED_EXIT = 3


@dataclass
class LinkReport:
    """One link's examination. ``consistent`` is None when it could not be checked:
    ``unchecked`` says why, ``checkable`` what would make it checkable."""

    link: Link
    computed: Optional[Rigid]
    valid: bool
    consistent: Optional[bool]
    causes: list[Cause]
    simulators: dict[str, Verdict]
    notes: list[str] = field(default_factory=list)
    unchecked: list[str] = field(default_factory=list)
    checkable: list[str] = field(default_factory=list)
    #: simulator → what it loads for the link (None with why when not known)
    as_loaded: dict[str, tuple[Optional[Rigid], str]] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """Valid, and checked and consistent with its geometry."""
        return self.valid and self.consistent is True

    @property
    def status(self) -> str:
        """The worst of ``invalid``, ``inconsistent``, ``unchecked``, else ``ok``."""
        if not self.valid:
            return "invalid"
        if self.consistent is False:
            return "inconsistent"
        return "unchecked" if self.consistent is None else "ok"

    def to_dict(self) -> dict[str, Any]:
        a = self.link.authored
        authored = None
        if a is not None:
            authored = a.rigid.to_dict()
            del authored["volume"], authored["source"]
            authored["written"] = {
                "layout": a.layout,
                "numbers": list(a.numbers),
                "frame_rotation": [[float(x) for x in row] for row in a.rotation],
            }
        return {
            "link": self.link.name,
            "status": self.status,
            "authored": authored,
            "computed": self.computed.to_dict() if self.computed is not None else None,
            "valid": self.valid,
            "consistent": self.consistent,
            "unchecked": self.unchecked,
            "checkable": self.checkable,
            "as_loaded": {
                sim: {"inertial": _rigid_dict(r), "from": why}
                for sim, (r, why) in self.as_loaded.items()
            },
            "causes": [c.to_dict() for c in self.causes],
            "simulators": {k: v.action for k, v in self.simulators.items()},
            "why": {k: v.why for k, v in self.simulators.items() if v.why},
            "notes": self.link.notes + self.notes,
        }


@dataclass
class Report:
    """The whole model's examination."""

    model: Model
    links: list[LinkReport]
    mass_from_model: bool
    source: str
    #: what was not read beyond the model's own list (a scale that is not known)
    also_unread: list[str] = field(default_factory=list)

    @property
    def unread(self) -> list[str]:
        """What the simulator creates that was not read, and an empty model."""
        if not self.links and not self.model.unread:
            return [f"the {self.model.kind.upper()} has no links: nothing was checked"]
        return self.model.unread + self.also_unread

    def totals(self) -> list[Total]:
        """The whole robot, per column: authored, computed, and each simulator's."""
        links = [r.link for r in self.links]
        out = [
            total(
                "authored",
                links,
                [
                    (r.link.authored.rigid, "")
                    if r.link.authored is not None
                    else (None, "no inertial")
                    for r in self.links
                ],
            ),
            total(
                "computed",
                links,
                [
                    (r.computed, "")
                    if r.computed is not None
                    else (None, "; ".join(r.unchecked) or "no geometry")
                    for r in self.links
                ],
            ),
        ]
        sims = {s for r in self.links for s in r.as_loaded}
        for sim in sorted(sims):
            out.append(
                total(
                    f"{sim} as loaded",
                    links,
                    [r.as_loaded.get(sim, (None, "not known")) for r in self.links],
                )
            )
        return out

    @property
    def ok(self) -> bool:
        """Every link ok and nothing left unread."""
        return not self.unread and all(r.ok for r in self.links)

    def exit_code(self) -> int:
        """0: all checked and right; 1: something is wrong; 3: nothing found wrong, but
        something was not checked (:data:`UNCHECKED_EXIT`)."""
        if any(r.status in ("invalid", "inconsistent") for r in self.links):
            return 1
        return 0 if self.ok else UNCHECKED_EXIT

    def counts(self) -> dict[str, int]:
        """Links by status."""
        out = {k: 0 for k in ("ok", "invalid", "inconsistent", "unchecked")}
        for r in self.links:
            out[r.status] += 1
        return out

    def to_dict(self) -> dict[str, Any]:
        return {
            "model": self.model.path,
            "format": self.model.kind,
            "mass": "from the model" if self.mass_from_model else "from the density",
            "geometry": self.source,
            "ok": self.ok,
            "counts": self.counts(),
            "unread": self.unread,
            "whole": {t.column: t.to_dict() for t in self.totals()},
            "links": [r.to_dict() for r in self.links],
        }


def examine(
    model: Model,
    *,
    density: Optional[Density] = None,
    mass_from_model: Optional[bool] = None,
    source: str = "collision",
    **policies: object,
) -> Report:
    """Examines every link. Without ``density``, masses are the model's own
    (``mass_from_model``): only the centre of mass and the tensor are compared, and a
    mass is judged by the density it implies."""
    by_mass = density is None if mass_from_model is None else mass_from_model
    geometry = Geometry(density, **policies)
    # MJCF bodies weigh by their own densities unless one is given
    reports = []
    computed: dict[str, Rigid] = {}
    opts = options(model)
    loaded, also_unread = _as_loaded(model, geometry, opts)
    loaded = _finite_rows(loaded)
    for i, link in enumerate(model.links):
        scaled = model.total_mass is not None and link.from_geoms and "mujoco" in loaded
        own = loaded["mujoco"][i][0] if scaled else None
        r, c = _examine_link(
            model, link, geometry, source, by_mass, opts, own.mass if own is not None else None
        )
        r.as_loaded = {sim: rows[i] for sim, rows in loaded.items()}
        if model.kind == "mjcf":
            _mujoco_weighs(r, opts)
        if c is not None and not r.unchecked:
            computed[link.name] = c
        reports.append(r)
    # twins that disagree: when one of them already disagrees with its geometry, it is
    # the culprit; when neither does, the difference is only seen between them
    twins = mirror_mismatches(model.links, computed)
    by_name = {r.link.name: r for r in reports}
    ok = {r.link.name: r.ok for r in reports}
    for name, (twin, cause) in twins.items():
        if ok[twin] or not ok[name]:
            by_name[name].causes.append(cause)
            by_name[name].consistent = False
    return Report(model, reports, by_mass, source, also_unread)


def _as_loaded(
    model: Model, geometry: Geometry, opts: Options
) -> tuple[dict[str, Loaded], list[str]]:
    """What each simulator modelled loads, per link; MJCF's settotalmass applied to the
    authored inertials (what MuJoCo uses), with a note on each."""
    if model.kind == "urdf":
        from .bullet import loaded as bullet_loaded
        from .mujoco_urdf import loaded as mujoco_urdf

        return {
            "mujoco": mujoco_urdf(model, geometry, opts),
            "pybullet": [bullet_loaded(link, False) for link in model.links],
            "pybullet_inertia_from_file": [bullet_loaded(link, True) for link in model.links],
        }, []
    if model.kind != "mjcf":
        return {}, []
    rows, k = mujoco_loaded(model, geometry, opts)
    if model.total_mass is None:
        return {"mujoco": rows}, []
    if k is None:
        return {"mujoco": rows}, [
            f'<compiler settotalmass="{model.total_mass:g}">: the scale MuJoCo applies to every body is not known (a body could not be weighed), so no mass is checked'
        ]
    for link in model.links:
        # the file's numbers are checked as written (what --fix writes back); what MuJoCo
        # uses, scaled, is its column
        link.notes.append(
            f'<compiler settotalmass="{model.total_mass:g}">: MuJoCo scales every body by {k:.6g} (its "as loaded" column)'
        )
    return {"mujoco": rows}, []


def _finite_rows(loaded: dict[str, Loaded]) -> dict[str, Loaded]:
    """Each column with its rows out of float range said as not known."""
    out: dict[str, Loaded] = {}
    for sim, rows in loaded.items():
        out[sim] = [
            (r, why)
            if r is None or finite(r)
            else (
                None,
                "not known: its numbers are out of float range (sizes or scales too large?)",
            )
            for r, why in rows
        ]
    return out


def _mujoco_weighs(r: LinkReport, opts: Options) -> None:
    """A moving MJCF body MuJoCo weighs from its geoms is refused when what it weighs is
    below mjMINVAL (no geom with mass, or only weightless ones)."""
    loaded, _ = r.as_loaded.get("mujoco", (None, ""))
    if loaded is None or not r.link.moving or not r.link.from_geoms:
        return
    lam = np.linalg.eigvalsh((loaded.inertia + loaded.inertia.T) / 2)
    if loaded.mass < MJ_MINVAL or lam[0] < MJ_MINVAL:
        r.simulators["mujoco"] = Verdict(
            "reject",
            f"weighed from its geoms: mass {loaded.mass:.6g} kg, smallest moment {lam[0]:.6g} kg·m²; mass and inertia of moving bodies must be larger than mjMINVAL = {MJ_MINVAL:g}",
        )
        r.valid = False


def _rigid_dict(r: Optional[Rigid]) -> Optional[dict[str, Any]]:
    if r is None:
        return None
    d = r.to_dict()
    del d["volume"], d["source"]
    return d


def _examine_link(
    model: Model,
    link: Link,
    geometry: Geometry,
    source: str,
    by_mass: bool,
    opts: Options,
    model_mass: Optional[float] = None,
) -> tuple[LinkReport, Optional[Rigid]]:
    """One link's report, and its computed inertial at the density (for the twins).
    ``model_mass``: the mass the simulator gives a body it weighs from its geoms (MJCF
    with settotalmass), kept when masses come from the model."""
    notes: list[str] = []
    unchecked = [f"not read: {u}" for u in link.unread]
    checkable: list[str] = []
    c: Optional[Rigid] = None
    if not unchecked:
        try:
            c = geometry.link(link, source)
        except MassPropError as err:
            unchecked.append(f"not computed: {err}")
            checkable = _checkable(link, source, geometry, str(err))
        if c is not None and not finite(c):
            unchecked.append(
                "not computed: its geometry gives numbers too large for a float (sizes or scales out of range?)"
            )
            c = None
    # the other geometry and all of it only serve as evidence: unreadable, it is noted
    other = everything = None
    if c is not None:
        try:
            role = "visual" if source == "collision" else "collision"
            if _has(link, "visual") and _has(link, "collision"):
                other = geometry.link(link, role)
                everything = geometry.link(link, everything=True)
            elif model.kind == "mjcf" and link.from_geoms:
                everything = geometry.link(link, everything=True)
        except MassPropError as err:
            notes.append(f"the {role} geometry was not read (it only serves as evidence): {err}")
    if c is None and not unchecked and model.kind == "mjcf" and link.from_geoms:
        # the collision geoms weigh nothing: MuJoCo weighs what else there is
        try:
            everything = geometry.link(link, everything=True)
        except MassPropError as err:
            unchecked.append(f"not computed: {err}")
    if c is not None and model.kind == "mjcf" and link.from_geoms:
        notes.extend(_legacy_meshes(link, geometry))
    at_density = c
    a = link.authored
    if c is not None:
        notes.extend(c.notes)
        if by_mass and model_mass and c.mass > 0:
            # MuJoCo weighs every geom: the whole is scaled to its mass, the parts with it
            k = model_mass / (everything.mass if everything is not None else c.mass)
            c, other, everything = (_scaled(x, k) for x in (c, other, everything))
            if c is not None:
                c.notes.append(
                    f"mass scaled by {k:.6g} to what MuJoCo loads (settotalmass applied)"
                )
        if c is not None and by_mass and a is not None and a.rigid.mass > 0 and c.mass > 0:
            own = c.mass
            c, other, everything = (_same_mass(x, a.rigid.mass) for x in (c, other, everything))
            if c is None:
                # a volume so small (a size that underflows) that scaling it to the
                # authored mass overflows: nothing left to compare
                unchecked.append(
                    f"not computed: its geometry's mass at the density ({own:.3g} kg) is too small to scale to the authored {a.rigid.mass:.6g} kg (a size that underflows?)"
                )
    if a is not None and not unchecked and (c is None or c.mass <= 0):
        unchecked.append(
            "no geometry to compare the authored inertial with"
            if c is None
            else "its geometry weighs nothing (mass or density 0): nothing to compare the authored inertial with"
        )
    sims = verdicts(link, model.kind, opts)
    if a is not None:
        valid, why = physically_valid(a.rigid.mass, a.rigid.inertia)
        if not valid and massless_frame(link):
            valid = True  # a massless fixed frame (a URDF "world" or sensor link)
        if not valid:
            notes.append(f"invalid: {why}")
    else:
        valid = (model.kind in ("mjcf", "sdf", "usd") and link.from_geoms) or (
            not link.moving and not link.shapes
        )
    consistent, causes, said = diagnose(
        link, c, with_mass=not by_mass, other=other, everything=everything, kind=model.kind
    )
    notes.extend(said)
    if link.refused:
        sims["mujoco"] = Verdict(
            "reject", f"MuJoCo's compiler refuses the model: {link.refused[0]}"
        )
    valid = valid and all(v.action != "reject" for v in sims.values())
    # a disagreement found without the geometry (a placeholder) stands; agreement does not
    state: Optional[bool] = consistent if consistent is False or not unchecked else None
    report = LinkReport(link, c, valid, state, causes, sims, notes, unchecked, checkable)
    return report, at_density


def massless_frame(link: Link) -> bool:
    """A fixed link with mass 0 and no inertia: a frame (a URDF ``world``, a tool or
    sensor frame), which every simulator takes (see :mod:`.rules`)."""
    a = link.authored
    return (
        a is not None
        and not link.moving
        and a.rigid.mass == 0
        and not bool(np.any(a.rigid.inertia))
    )


#: what may make an open mesh closed, tried in this order when one fails
REMEDIES = (
    (
        {"weld_tolerance": 1e-6},
        "--weld-tolerance 1e-6 (its holes are seams of vertices apart by less than 1 µm)",
    ),
    ({"close_holes": True}, "--close-holes (its holes are filled by fans of triangles)"),
    ({"hull": True}, "--hull (its convex hull is used instead)"),
)


def _checkable(link: Link, source: str, geometry: Geometry, error: str) -> list[str]:
    """What makes a link whose mesh is not closed checkable: each remedy the user did
    not ask for is tried, and the first that works is said (a missing file is said as
    it is)."""
    if "closed surface" not in error:
        return []
    for extra, said in REMEDIES:
        key = next(iter(extra))
        if geometry.policies.get(key):
            continue
        trial = geometry.with_policies(**extra)
        try:
            if trial.link(link, source) is not None:
                return [f"checkable with {said}"]
        except MassPropError:
            continue
    return []


def _legacy_meshes(link: Link, geometry: Geometry) -> list[str]:
    """MuJoCo weighs a mesh geom by its "legacy" inertia unless told otherwise: the
    |volume| of pyramids from a centre, which overcounts a non-convex mesh. Said when the
    mesh is not convex (its hull is larger), since MuJoCo's number then is not this."""
    out = []
    for s in link.shapes:
        if s.kind != "mesh" or s.inertia != "legacy" or s.mass == 0 or s.density == 0:
            continue
        try:
            solid = geometry.shape(s)
            hull = geometry.shape(replace(s, inertia="convex"))
        except MassPropError:
            continue
        if (
            solid is not None
            and hull is not None
            and solid.volume
            and hull.volume
            and hull.volume > 1.001 * solid.volume
        ):
            name = os.path.basename(s.mesh or "")
            out.append(
                f'MuJoCo weighs {name} by its default "legacy" mesh inertia, which overcounts a non-convex mesh (its volume is {solid.volume:.6g} m³, its hull\'s {hull.volume:.6g} m³): give the <mesh> inertia="exact"'
            )
    return out


def finite(r: Rigid) -> bool:
    """Every number of the inertial is finite (a geometry out of float range is not)."""
    return bool(
        np.isfinite(r.mass) and np.all(np.isfinite(r.com)) and np.all(np.isfinite(r.inertia))
    )


def _same_mass(r: Optional[Rigid], mass: float) -> Optional[Rigid]:
    """``r`` scaled to ``mass``; None when the scaling leaves the floats (a mass that
    underflows)."""
    if r is None or r.mass <= 0:
        return r
    with np.errstate(over="ignore", invalid="ignore"):
        out = r.with_mass(mass)
    if not finite(out):
        return None
    out.source = r.source
    return out


def _scaled(r: Optional[Rigid], k: float) -> Optional[Rigid]:
    """``r`` with its mass times ``k``."""
    return None if r is None else _same_mass(r, r.mass * k)


def _has(link: Link, role: str) -> bool:
    return any(s.role == role for s in link.shapes)
