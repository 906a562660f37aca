"""``massprop doctor A --against B``: one robot in two descriptions (URDF, SDFormat,
MJCF, USD in any pair, as converters and hand ports make them) compared link by link.

Links are matched by name (exactly, then ignoring case and a ``_link`` suffix), or by a
mapping file. Each side's inertial is what its simulator takes (the authored one; for a
body MuJoCo weighs from its geoms, what MuJoCo loads; else the computed one). B's is
turned into A's link axes (the two root frames aligned on the first matched link, each
link placed at the zero configuration), so a link frame that is rotated in one
description does not read as a different tensor; a link frame that moved is said
separately. Each difference gets the cause whose forward model explains it."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from typing import Any, Optional

import numpy as np

from .._core import MassPropError
from .cause import Cause, vector
from .doctor import LinkReport, Report
from .model import Pose, compose, relative
from .rigid import Rigid
from .rules import moments

#: relative mass difference taken as equal
MASS_TOL = 1e-3
#: centre-of-mass difference taken as equal (m), or this fraction of the link's gyration
COM_TOL = 1e-4
#: relative tensor difference (Frobenius) taken as equal
TENSOR_TOL = 1e-3
#: a link frame moved by more than this (m) or turned by more than this (rad) is said
FRAME_TOL = (1e-6, 1e-6)


@dataclass
class Pair:
    """One link in both descriptions: their inertials (B's in A's link axes)."""

    a: str
    b: str
    mass: tuple[float, float]
    com: tuple[np.ndarray, np.ndarray]
    inertia: tuple[np.ndarray, np.ndarray]
    differences: list[Cause] = field(default_factory=list)
    frame: Optional[str] = None
    #: the links of one side merged into this one to match the other: (side, names)
    merged: Optional[tuple[str, list[str]]] = None

    @property
    def same(self) -> bool:
        return not self.differences

    def to_dict(self) -> dict[str, Any]:
        return {
            "a": self.a,
            "b": self.b,
            "same": self.same,
            "mass": list(self.mass),
            "center_of_mass": [[float(x) for x in c] for c in self.com],
            "inertia": [[[float(x) for x in row] for row in t] for t in self.inertia],
            "differences": [d.to_dict() for d in self.differences],
            "frame": self.frame,
            "merged": None
            if self.merged is None
            else {"side": self.merged[0], "links": self.merged[1]},
        }


@dataclass
class Comparison:
    """The two descriptions compared."""

    a: Report
    b: Report
    pairs: list[Pair]
    only_a: dict[str, Optional[float]]
    only_b: dict[str, Optional[float]]
    #: matched links one side has no inertial for, with why
    unknown: dict[str, str]

    def totals(self) -> tuple[float, float]:
        """Each description's total of the inertials used (kg)."""
        return (_sum(self.a), _sum(self.b))

    def merged_into(self) -> dict[str, str]:
        """Links found on one side only, merged into a matched link: name → that link."""
        return {n: p.a for p in self.pairs if p.merged for n in p.merged[1]}

    def unread(self) -> list[str]:
        """What either description's simulator creates that was not read."""
        return [f"A: {u}" for u in self.a.unread] + [f"B: {u}" for u in self.b.unread]

    def exit_code(self) -> int:
        """0: they agree and all was compared; 1: they differ; 3: nothing found to
        differ, but something was not compared (a link without an inertial, a body not
        read)."""
        if not self.same_compared():
            return 1
        return 3 if self.unknown or self.unread() else 0

    def same_compared(self) -> bool:
        """Every compared link agrees and no link with mass is in one only."""
        merged = self.merged_into()
        heavy = [
            m for n, m in (*self.only_a.items(), *self.only_b.items()) if m and n not in merged
        ]
        return all(p.same for p in self.pairs) and not heavy

    @property
    def same(self) -> bool:
        """The two agree, and everything was compared."""
        return self.exit_code() == 0

    def to_dict(self) -> dict[str, Any]:
        ta, tb = self.totals()
        return {
            "a": self.a.model.path,
            "b": self.b.model.path,
            "same": self.same,
            "total_mass": [ta, tb],
            "links": [p.to_dict() for p in self.pairs],
            "only_in_a": self.only_a,
            "only_in_b": self.only_b,
            "not_compared": self.unknown,
            "unread": self.unread(),
        }


def read_mapping(path: str) -> dict[str, str]:
    """A renaming of A's links to B's: a JSON object, or lines ``A_NAME B_NAME``
    (``#`` starts a comment)."""
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except OSError as err:
        raise MassPropError(f"{path}: {err.strerror or err}") from None
    if text.lstrip().startswith("{"):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as err:
            raise MassPropError(f"{path}: not valid JSON: {err}") from None
        if not all(isinstance(k, str) and isinstance(v, str) for k, v in data.items()):
            raise MassPropError(f"{path}: the mapping maps names to names")
        return dict(data)
    out = {}
    for n, line in enumerate(text.splitlines(), start=1):
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        if len(words) != 2:
            raise MassPropError(f"{path}: line {n}: want 'A_NAME B_NAME', got '{line.strip()}'")
        out[words[0]] = words[1]
    return out


def compare(a: Report, b: Report, mapping: Optional[dict[str, str]] = None) -> Comparison:
    """A's and B's links matched and compared."""
    matched = _match(a, b, mapping or {})
    by_a = {r.link.name: r for r in a.links}
    by_b = {r.link.name: r for r in b.links}
    align = _alignment(a, b, matched)
    seen_a = {x for x, _ in matched}
    seen_b = {y for _, y in matched}
    only_a = {r.link.name: _mass(r) for r in a.links if r.link.name not in seen_a}
    only_b = {r.link.name: _mass(r) for r in b.links if r.link.name not in seen_b}
    pairs, unknown = [], {}
    zero = Rigid(0.0, np.zeros(3), np.zeros((3, 3)))
    for na, nb in matched:
        ra, rb = by_a[na], by_b[nb]
        ia, ib = used(ra), used(rb)
        p = _pair(ra, rb, ia or zero, ib or zero, align, b)
        if ia is None or ib is None:
            # no inertial of its own: its mass may be in links the other side fused
            if not _merged(p, by_a, by_b, set(only_a), set(only_b), partial=True):
                unknown[na] = f"no inertial in {'A' if ia is None else 'B'}"
                continue
        elif not p.same:
            _merged(p, by_a, by_b, set(only_a), set(only_b))
        pairs.append(p)
    return Comparison(a, b, pairs, only_a, only_b, unknown)


def _merged(
    p: Pair,
    by_a: dict[str, LinkReport],
    by_b: dict[str, LinkReport],
    only_a: set[str],
    only_b: set[str],
    partial: bool = False,
) -> bool:
    """Whether a difference disappears when one side's links found only on that side,
    hanging below the link, are added to it: the other description fused them (fixed
    joints merged, as MuJoCo's fusestatic and the URDF→SDF conversion do). ``partial``
    (a side with no inertial of its own): the merged inertial is compared whatever
    the outcome. The pair is updated when the merge is taken."""
    for side, own, others, only in (("A", by_a, by_b, only_a), ("B", by_b, by_a, only_b)):
        name = p.a if side == "A" else p.b
        # in the description's order (the set of names has none)
        below = [n for n in own if n in only and _hangs_from(own, n, name, only)]
        base = own[name]
        if not below or base.link.pose is None:
            continue
        merged = used(base) or Rigid(0.0, np.zeros(3), np.zeros((3, 3)))
        for n in below:
            extra, pose = used(own[n]), own[n].link.pose
            if extra is None:
                continue  # no inertial: it adds nothing
            if pose is None:
                break
            merged = merged + extra.moved(*relative(base.link.pose, pose))
        else:
            k = 0 if side == "A" else 1
            theirs = Rigid(p.mass[1 - k], p.com[1 - k], p.inertia[1 - k])
            other = others[p.b if side == "A" else p.a]
            left = causes(merged, theirs, other) if k == 0 else causes(theirs, merged, other)
            if left and not partial:
                continue
            # the same mass distribution, cut into bodies differently
            mass, com, inertia = list(p.mass), list(p.com), list(p.inertia)
            mass[k], com[k], inertia[k] = merged.mass, merged.com, merged.inertia
            p.mass, p.com, p.inertia = (
                (mass[0], mass[1]),
                (com[0], com[1]),
                (inertia[0], inertia[1]),
            )
            p.differences, p.merged = left, (side, below)
            return True
    return False


def _hangs_from(links: dict[str, LinkReport], name: str, ancestor: str, only: set[str]) -> bool:
    """``name`` hangs from ``ancestor`` through links found on this side only (a
    matched link between them is a body of its own in both descriptions)."""
    seen = set()
    cur = links[name].link.parent_link if name in links else None
    while cur is not None and cur not in seen:
        if cur == ancestor:
            return True
        if cur not in only:
            return False
        seen.add(cur)
        cur = links[cur].link.parent_link if cur in links else None
    return False


def used(r: LinkReport) -> Optional[Rigid]:
    """The inertial the link's simulator takes: the authored one; for a body its format
    weighs from its geometry (MJCF without <inertial>, SDFormat auto, USD without mass),
    what MuJoCo loads, else the computed one; None for a link without an inertial
    (each simulator then does something else: see the verdicts)."""
    if r.link.authored is not None and not r.link.from_geoms:
        return r.link.authored.rigid
    if not r.link.from_geoms:
        return None
    loaded = r.as_loaded.get("mujoco", (None, ""))[0]
    return loaded if loaded is not None else r.computed


def _mass(r: LinkReport) -> Optional[float]:
    i = used(r)
    return None if i is None else i.mass


def _sum(report: Report) -> float:
    return float(sum(m for m in (_mass(r) for r in report.links) if m))


def _key(name: str) -> str:
    k = name.lower()
    return k[: -len("_link")] if k.endswith("_link") else k


def _match(a: Report, b: Report, mapping: dict[str, str]) -> list[tuple[str, str]]:
    names_b = [r.link.name for r in b.links]
    exact = set(names_b)
    loose: dict[str, str] = {}
    for n in names_b:
        loose.setdefault(_key(n), n)
    names_a = {r.link.name for r in a.links}
    unknown = sorted(set(mapping) - names_a)
    if unknown:
        raise MassPropError(f"the mapping names '{unknown[0]}', which A has no link called")
    targets = list(mapping.values())
    twice = sorted({t for t in targets if targets.count(t) > 1})
    if twice:
        raise MassPropError(f"the mapping maps two links of A to '{twice[0]}'")
    out, taken = [], set()
    for r in a.links:
        n = r.link.name
        if n in mapping:
            target = mapping[n]
            if target not in exact:
                raise MassPropError(f"the mapping names '{target}', which B has no link called")
        elif n in exact:
            target = n
        else:
            target = loose.get(_key(n), "")
        if target and target not in taken:
            out.append((n, target))
            taken.add(target)
    return out


def _alignment(a: Report, b: Report, matched: list[tuple[str, str]]) -> Optional[Pose]:
    """The map from B's root frame to A's that makes the first matched link with known
    poses coincide; None when no matched link is placed in both."""
    pa = {r.link.name: r.link.pose for r in a.links}
    pb = {r.link.name: r.link.pose for r in b.links}
    for na, nb in matched:
        x, y = pa.get(na), pb.get(nb)
        if x is not None and y is not None:
            rot = x[0] @ y[0].T
            return rot, x[1] - rot @ y[1]
    return None


def _pair(
    ra: LinkReport, rb: LinkReport, ia: Rigid, ib: Rigid, align: Optional[Pose], b: Report
) -> Pair:
    rel = np.eye(3)
    frame = None
    pa, pb = ra.link.pose, rb.link.pose
    if align is not None and pa is not None and pb is not None:
        # B's link frame in A's: root B → root A → link A
        rel, offset = relative(pa, compose(align, pb))
        moved = float(np.linalg.norm(offset))
        turned = _angle(rel)
        if moved > FRAME_TOL[0] or turned > FRAME_TOL[1]:
            frame = f"B's link frame is {1000 * moved:.4g} mm and {math.degrees(turned):.4g}° from A's at the zero configuration"
    com_b = rel @ ib.com
    inertia_b = rel @ ib.inertia @ rel.T
    p = Pair(
        ra.link.name,
        rb.link.name,
        (ia.mass, ib.mass),
        (ia.com, com_b),
        (ia.inertia, inertia_b),
        frame=frame,
    )
    b_in_a = Rigid(ib.mass, com_b, inertia_b, ib.volume)
    p.differences = causes(ia, b_in_a, rb)
    if p.differences:
        hull = _hull_or_mesh(ra, rb, ia, ib)
        if hull is not None:
            p.differences = [hull]
    return p


def _hull_or_mesh(ra: LinkReport, rb: LinkReport, ia: Rigid, ib: Rigid) -> Optional[Cause]:
    """One side's inertial is the link's meshes as solids and the other's their convex
    hulls' (MuJoCo's convex mesh inertia, a converter that fits hulls, a tool that
    integrates the collision hull): each side compared, in its own link frame, with its
    own link's geometry integrated both ways at its own mass."""
    from .compute import Geometry

    def both(r: LinkReport, mass: float) -> Optional[tuple[Rigid, Rigid]]:
        if not any(s.kind == "mesh" for s in r.link.shapes):
            return None
        # the meshes as solids whatever the model asks (an MJCF mesh may say "convex")
        link = replace(r.link, shapes=[replace(s, inertia="exact") for s in r.link.shapes])
        g = Geometry(None)
        try:
            solid, hull = g.link(link), g.with_policies(hull=True).link(link)
        except MassPropError:
            return None
        if solid is None or hull is None or solid.mass <= 0 or hull.mass <= 0:
            return None
        return solid.with_mass(mass), hull.with_mass(mass)

    got_a, got_b = both(ra, ia.mass), both(rb, ib.mass)
    if got_a is None or got_b is None:
        return None
    (solid_a, hull_a), (solid_b, hull_b) = got_a, got_b

    def agree(x: Rigid, y: Rigid) -> bool:
        return not causes(x, y, rb)

    if agree(ia, solid_a) and agree(ib, hull_b) and not agree(ib, solid_b):
        return Cause(
            "hull_against_mesh",
            "A's inertial is its meshes' as solids, B's their convex hulls' (a convex mesh inertia or fitted hulls): the hull is larger than a part that is not convex",
        )
    if agree(ib, solid_b) and agree(ia, hull_a) and not agree(ia, solid_a):
        return Cause(
            "hull_against_mesh",
            "B's inertial is its meshes' as solids, A's their convex hulls' (a convex mesh inertia or fitted hulls): the hull is larger than a part that is not convex",
        )
    return None


def _angle(r: np.ndarray) -> float:
    return math.acos(max(-1.0, min(1.0, (float(np.trace(r)) - 1) / 2)))


def _rel(x: np.ndarray, y: np.ndarray) -> float:
    scale = max(float(np.linalg.norm(x)), float(np.linalg.norm(y)), 1e-300)
    return float(np.linalg.norm(x - y)) / scale


def causes(a: Rigid, b: Rigid, rb: LinkReport) -> list[Cause]:
    """What differs between A's inertial and B's (in A's axes), with the cause whose
    forward model makes one from the other; empty when they agree."""
    dm = abs(a.mass - b.mass) / max(abs(a.mass), abs(b.mass), 1e-300)
    gyration = math.sqrt(max(float(np.trace(a.inertia)), 0.0) / max(a.mass, 1e-300))
    dc = float(np.linalg.norm(a.com - b.com))
    com_same = dc <= max(COM_TOL, 1e-3 * gyration)
    dt = _rel(a.inertia, b.inertia)
    per_kg = _rel(a.inertia / max(a.mass, 1e-300), b.inertia / max(b.mass, 1e-300))
    if dm <= MASS_TOL and com_same and dt <= TENSOR_TOL:
        return []
    out: list[Cause] = []
    said = f"mass {a.mass:.6g} → {b.mass:.6g} kg ({100 * (b.mass / a.mass - 1) if a.mass else math.inf:+.3g} %)"
    unit = _unit(a, b)
    if unit:
        return [unit]
    if dm > MASS_TOL:
        if dt <= TENSOR_TOL:
            out.append(
                Cause(
                    "mass_only",
                    f"{said} with the tensor unchanged (within {dt:.2g}): one side's mass was edited without its tensor",
                )
            )
        elif per_kg <= TENSOR_TOL:
            out.append(
                Cause(
                    "same_shape_other_mass",
                    f"{said}, the tensor scaled with it (per kg within {per_kg:.2g}): the same shape at another density or total mass",
                )
            )
        else:
            out.append(Cause("mass", said))
        density = _default_density(rb, b)
        if density:
            out.append(density)
    if not com_same:
        out.append(
            Cause(
                "center_of_mass",
                f"centre of mass {vector(a.com)} → {vector(b.com)} m ({1000 * dc:.4g} mm apart)",
            )
        )
    if dt > TENSOR_TOL and not (dm > MASS_TOL and per_kg <= TENSOR_TOL):
        la, lb = moments(a.inertia), moments(b.inertia)
        ka, kb = la / max(a.mass, 1e-300), lb / max(b.mass, 1e-300)
        if _rel(ka, kb) <= TENSOR_TOL or _rel(la, lb) <= TENSOR_TOL:
            out.append(
                Cause(
                    "inertial_rotation",
                    f"the same principal moments {vector(la)} and {vector(lb)} kg·m² about other axes ({100 * dt:.3g} % apart in the link axes): an inertial frame's rotation dropped or changed",
                )
            )
        else:
            out.append(
                Cause(
                    "tensor",
                    f"principal moments {vector(la)} → {vector(lb)} kg·m² ({100 * dt:.3g} % apart)",
                )
            )
    return out


def _unit(a: Rigid, b: Rigid) -> Optional[Cause]:
    """A unit slip: B is A with its mass ×1e±3 (g), or its lengths ×1e±3 (mm), or its
    tensor ×1e±3/±6/±9 (g·mm², kg·mm²), every other number equal."""
    if a.mass <= 0 or b.mass <= 0:
        return None
    for km in (1.0, 1e3, 1e-3):
        for kl in (1.0, 1e3, 1e-3):
            for kt in (1.0, 1e3, 1e-3, 1e6, 1e-6, 1e9, 1e-9):
                if km == kl == kt == 1.0:
                    continue
                if kl != 1.0 and not np.any(a.com):
                    continue  # a length factor cannot show at the origin: not named
                ok = abs(a.mass * km - b.mass) <= MASS_TOL * b.mass
                if np.any(a.com) or np.any(b.com):
                    ok = ok and _rel(a.com * kl, b.com) <= 1e-3
                ok = ok and _rel(a.inertia * km * kt, b.inertia) <= TENSOR_TOL
                if ok:
                    return Cause(
                        "units",
                        f"B is A with its mass ×{km:g}, lengths ×{kl:g} and tensor ×{km * kt:g}: a unit slip (g, mm, g·mm² or kg·mm²)",
                    )
    return None


def _default_density(rb: LinkReport, b: Rigid) -> Optional[Cause]:
    """B's mass is its geometry's volume at 1000 kg/m³ (water: a tool's default)."""
    c = rb.computed
    volume = c.volume if c is not None else None
    if not volume or volume <= 0:
        return None
    rho = b.mass / volume
    if abs(rho - 1000.0) <= 1e-6 * 1000.0:
        return Cause(
            "default_density",
            f"B's mass is its geometry's volume ({volume:.6g} m³) at exactly {rho:.9g} kg/m³: a default density (water), not the part's material",
        )
    return None


def render(c: Comparison) -> str:
    """The comparison as text: a line per link that agrees, a paragraph per one that
    does not, the links in one description only, and the totals."""
    a, b = c.a.model, c.b.model
    out = [
        f"A {a.path} ({a.kind.upper()}, {len(c.a.links)} links) against B {b.path} "
        f"({b.kind.upper()}, {len(c.b.links)} links): {len(c.pairs) + len(c.unknown)} matched"
    ]
    for p in c.pairs:
        name = p.a if p.a == p.b else f"{p.a} = {p.b}"
        if p.same:
            fused = ""
            if p.merged:
                other = "B" if p.merged[0] == "A" else "A"
                fused = f", once {p.merged[0]}'s {', '.join(p.merged[1])} is merged into it as {other} does"
            out.append(f"link '{name}': same{fused}" + (f" ({p.frame})" if p.frame else ""))
            continue
        out.append(f"link '{name}': DIFFERS")
        if p.merged:
            out.append(
                f"  compared with {p.merged[0]}'s {len(p.merged[1])} link(s) below it merged in "
                f"({', '.join(p.merged[1][:6])}{', ...' if len(p.merged[1]) > 6 else ''}), as the other description fuses them"
            )
        for d in p.differences:
            out.append(f"  {d.cause}: {d.evidence}")
        if p.frame:
            out.append(f"  frame: {p.frame}")
    for name, why in c.unknown.items():
        out.append(f"link '{name}': not compared ({why})")
    merged = c.merged_into()
    for side, only in (("A", c.only_a), ("B", c.only_b)):
        rest = {k: m for k, m in only.items() if k not in merged}
        if rest:
            items = ", ".join(
                f"{k} ({'no inertial' if m is None else f'{m:.6g} kg'})" for k, m in rest.items()
            )
            out.append(f"only in {side}: {items}")
    ta, tb = c.totals()
    diff = f" ({100 * (tb / ta - 1):+.3g} %)" if ta else ""
    out.append(f"total mass: A {ta:.6g} kg, B {tb:.6g} kg{diff}")
    for u in c.unread():
        out.append(f"not read: {u}")
    n = sum(not p.same for p in c.pairs)
    code = c.exit_code()
    if code == 0:
        out.append("the two descriptions agree")
    elif code == 3:
        out.append(
            f"no difference found in what was compared, but {len(c.unknown)} matched link(s) were not compared and {len(c.unread())} thing(s) not read"
        )
    else:
        out.append(f"{n} of {len(c.pairs)} compared links differ")
    return "\n".join(out) + "\n"
