"""Why an authored inertial disagrees with the computed one.

Each cause is a mistake modelled forward: the mistake applied to the computed inertial
predicts what the author would have written; when the prediction matches what the file
says much better than the computed inertial does, that mistake is the likely cause, and
the evidence gives the numbers. The cause IDs are documented in ``docs/robots.md``.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from .model import Authored, Link
from .rigid import Rigid
from .rules import moments

#: how far an authored inertial may be from the computed one and still agree with it
#: (mass and tensor relative; COM relative to the body's radius of gyration): meshes
#: simplified for collision and CAD's own tessellation differ by a few per cent
TOLERANCE = {"mass": 0.1, "com": 0.25, "inertia": 0.25}
#: a mistake explains the difference when its prediction is within this share of the
#: tolerances and three times closer than the computed inertial
MATCH = 0.5

CAUSES = (
    "unit_factor",
    "layout_swap",
    "product_sign",
    "rpy",
    "about_origin",
    "axis_order",
    "mirror_mismatch",
    "missing",
    "placeholder",
    "visual_counted",
    "density",
    "geometry_not_body",
    "primitive_fit",
)


@dataclass
class Cause:
    """``cause`` is one of :data:`CAUSES` (for ``--against``, of its own table);
    ``evidence`` the numbers that show it."""

    cause: str
    evidence: str

    def to_dict(self) -> dict[str, str]:
        return {"cause": self.cause, "evidence": self.evidence}


@dataclass
class Written:
    """An inertial as a file writes it: mass, COM, and the tensor in the axes of the
    authored inertial frame."""

    mass: float
    com: np.ndarray
    tensor: np.ndarray


def _scale(r: Rigid) -> float:
    """The body's radius of gyration (m): the length COM errors are measured against."""
    return math.sqrt(max(float(np.trace(r.inertia)), 0.0) / (2 * r.mass)) if r.mass > 0 else 1.0


def distance(a: Written, b: Written, length: float, with_mass: bool) -> float:
    """How far ``a`` is from ``b``, each part over its tolerance (≤ 1: they agree)."""
    parts = [
        float(np.linalg.norm(a.com - b.com)) / max(length, 1e-300) / TOLERANCE["com"],
        float(np.linalg.norm(a.tensor - b.tensor))
        / max(float(np.linalg.norm(b.tensor)), 1e-300)
        / TOLERANCE["inertia"],
    ]
    if with_mass:
        parts.append(abs(a.mass - b.mass) / max(b.mass, 1e-300) / TOLERANCE["mass"])
    return max(parts)


def written_of(a: Authored) -> Written:
    return Written(a.rigid.mass, a.rigid.com, a.written)


def expected(a: Authored, c: Rigid) -> Written:
    """The computed inertial as the file should write it (in its inertial frame)."""
    r = a.rotation
    return Written(c.mass, c.com, r.T @ c.inertia @ r)


def diagnose(
    link: Link,
    computed: Optional[Rigid],
    *,
    with_mass: bool,
    other: Optional[Rigid] = None,
    everything: Optional[Rigid] = None,
    kind: str = "urdf",
) -> tuple[bool, list[Cause], list[str]]:
    """Whether ``link``'s authored inertial agrees with ``computed``, the likely causes
    when it does not, and notes. ``other`` is the link's other geometry (visual when
    computed from collision): an authored inertial that matches it is consistent (the
    collision meshes are often simplified); ``everything`` is all of it at once."""
    a = link.authored
    if a is None:
        if kind == "mjcf" and link.from_geoms:
            ok, causes = _geoms_counted(link, computed, everything)
            return ok, causes, []
        if kind in ("sdf", "usd") and link.from_geoms:
            return True, [], []
        if computed is None and not link.moving:
            return True, [], []
        what = (
            f"computed mass {computed.mass:.6g} kg"
            if computed is not None
            else "no geometry to compute it from"
        )
        return (
            False,
            [
                Cause(
                    "missing",
                    f"no inertial ({what}): PyBullet takes mass 1 and inertia diag(1, 1, 1), Drake mass 0, MuJoCo computes one from the collision geoms",
                )
            ],
            [],
        )
    causes = []
    place = _placeholder(a, computed)
    if place:
        return False, [place], []
    if computed is None or computed.mass <= 0:
        return True, [], []
    implied = _implied_density(a, computed, other)
    if implied:
        causes.append(implied)
    length = _scale(computed)
    got = written_of(a)
    base = distance(got, expected(a, computed), length, with_mass)
    if base <= 1:
        return not causes, causes, []
    counted = math.inf
    if everything is not None and everything.mass > 0:
        counted = distance(got, expected(a, everything), _scale(everything), with_mass)
    if other is not None and other.mass > 0:
        d = distance(got, expected(a, other), _scale(other), with_mass)
        if d <= 1 and not (counted <= MATCH and counted < d):
            note = f"the authored inertial matches the link's {other.source} (within the tolerances), not its {computed.source}: the latter is likely simplified (convex hulls)"
            return not causes, causes, [note]
    for name, predict, say in _mistakes(a, computed):
        p = predict()
        if p is None:
            continue
        d = distance(got, p, length, with_mass)
        if d <= MATCH and d < base / 3:
            causes.append(Cause(name, say(p)))
    if counted <= MATCH and counted < base / 3:
        causes.append(
            Cause(
                "visual_counted",
                f"the authored inertial is that of the collision and the visual geometry together (within {counted * TOLERANCE['inertia']:.0%}): the visual meshes were counted as mass too",
            )
        )
    if with_mass and not any(c.cause in ("unit_factor", "visual_counted") for c in causes):
        dens = _density(a, computed, length)
        if dens:
            causes.append(dens)
    if not causes:
        fit = _primitive_fit(a, computed)
        if fit:
            causes.append(fit)
    return False, _dedupe(causes), []


def _dedupe(causes: list[Cause]) -> list[Cause]:
    """One entry per cause, its pieces of evidence joined."""
    out: dict[str, Cause] = {}
    for c in causes:
        if c.cause in out:
            if c.evidence not in out[c.cause].evidence:
                out[c.cause].evidence += f"; {c.evidence}"
        else:
            out[c.cause] = Cause(c.cause, c.evidence)
    return list(out.values())


def _ratio(got: float, want: float) -> str:
    return f"{got:.6g} where {want:.6g} is expected"


def _mistakes(
    a: Authored, c: Rigid
) -> list[tuple[str, Callable[[], Optional[Written]], Callable[[Written], str]]]:
    want = expected(a, c)
    t = want.tensor
    out: list[tuple[str, Callable[[], Optional[Written]], Callable[[Written], str]]] = []
    length = _scale(c)
    # a length factor shows only in the centre of mass: when both centres are at the
    # origin (or close), every factor fits it, so none is named
    com_separates = float(np.linalg.norm(want.com)) * 999 > MATCH * TOLERANCE["com"] * length
    for km, ki, kl in itertools.product((0, 3, -3), (0, 3, -3, 6, -6, 9, -9), (0, 3, -3)):
        if (km, ki, kl) == (0, 0, 0) or (kl and not com_separates):
            continue

        def unit(km: int = km, ki: int = ki, kl: int = kl) -> Written:
            return Written(want.mass * 10.0**km, want.com * 10.0**kl, t * 10.0**ki)

        def say_unit(p: Written, km: int = km, ki: int = ki, kl: int = kl) -> str:
            bits = []
            if km:
                bits.append(f"mass ×1e{km:+d} ({_ratio(a.rigid.mass, want.mass)} kg)")
            if ki:
                bits.append(
                    f"inertia ×1e{ki:+d} (trace {_ratio(float(np.trace(a.written)), float(np.trace(t)))} kg·m²)"
                )
            if kl:
                bits.append(
                    f"centre of mass ×1e{kl:+d} ({_ratio(float(np.linalg.norm(a.rigid.com)), float(np.linalg.norm(want.com)))} m from the origin: lengths in {'mm' if kl == 3 else 'km'}?)"
                )
            return (
                "the numbers are "
                + ", ".join(bits)
                + " of the computed ones: a unit mix-up (g, g·mm², mm?)"
            )

        out.append(("unit_factor", unit, say_unit))
    six_urdf = (t[0, 0], t[0, 1], t[0, 2], t[1, 1], t[1, 2], t[2, 2])
    if a.layout in ("urdf", "sdf"):

        def mjcf_order() -> Written:
            xx, yy, zz, xy, xz, yz = t[0, 0], t[1, 1], t[2, 2], t[0, 1], t[0, 2], t[1, 2]
            return Written(want.mass, want.com, _sym(xx, yy, zz, xy, xz, yz))

        out.append(
            (
                "layout_swap",
                mjcf_order,
                lambda p: (
                    f"the six numbers are in MJCF fullinertia order (ixx iyy izz ixy ixz iyz) in slots read as {a.layout.upper()}'s (ixx ixy ixz iyy iyz izz): iyy slot holds {a.numbers[3]:.6g}, ixy of the computed tensor is {t[0, 1]:.6g}"
                ),
            )
        )

        def row_major() -> Written:
            return Written(
                want.mass, want.com, _sym(t[0, 0], t[0, 1], t[0, 2], t[1, 0], t[1, 1], t[1, 2])
            )

        out.append(
            (
                "layout_swap",
                row_major,
                lambda p: (
                    "the numbers are the first six entries of the matrix row by row (ixx ixy ixz iyx iyy iyz), read as the upper triangle"
                ),
            )
        )
    if a.layout == "mjcf-full":

        def urdf_order() -> Written:
            xx, xy, xz, yy, yz, zz = six_urdf
            # written in URDF order, read as ixx iyy izz ixy ixz iyz
            return Written(want.mass, want.com, _from_mjcf_six((xx, xy, xz, yy, yz, zz)))

        out.append(
            (
                "layout_swap",
                urdf_order,
                lambda p: (
                    f"fullinertia holds URDF's order (ixx ixy ixz iyy iyz izz) where MuJoCo reads ixx iyy izz ixy ixz iyz: its second number {a.numbers[1]:.6g} is the computed ixy {t[0, 1]:.6g}"
                ),
            )
        )
    if float(np.abs(t - np.diag(np.diag(t))).max()) > 0.05 * float(np.abs(np.diag(t)).max()):
        flip = t * (2 * np.eye(3) - 1)
        out.append(
            (
                "product_sign",
                lambda: Written(want.mass, want.com, flip),
                lambda p: (
                    f"the products of inertia have the wrong sign (CAD's +∫xy dm instead of the tensor's −∫xy dm): ixy {a.written[0, 1]:.6g} where {t[0, 1]:.6g} is expected"
                ),
            )
        )
    if a.rotated:
        r = a.rotation
        link_axes = c.inertia
        out.append(
            (
                "rpy",
                lambda: Written(want.mass, want.com, link_axes),
                lambda p: (
                    "the tensor is written in the link axes, yet the inertial frame is rotated: the rotation is applied on top (a tool that ignores the inertial rpy wrote it)"
                ),
            )
        )
        twice = r @ c.inertia @ r.T
        out.append(
            (
                "rpy",
                lambda: Written(want.mass, want.com, twice),
                lambda p: (
                    "the tensor was rotated by the inertial rotation already: a simulator that applies the rotation applies it twice"
                ),
            )
        )
    shifted = a.rotation.T @ c.about(np.zeros(3)) @ a.rotation
    out.append(
        (
            "about_origin",
            lambda: Written(want.mass, want.com, shifted),
            lambda p: (
                f"the tensor is about the link origin, not the centre of mass ({np.linalg.norm(c.com):.6g} m away): ixx {a.written[0, 0]:.6g}, the computed {t[0, 0]:.6g} about the COM and {shifted[0, 0]:.6g} about the origin"
            ),
        )
    )
    diag = np.diag(t)
    off = float(np.abs(t - np.diag(diag)).max())
    lam = moments(c.inertia)
    candidates = []
    if off <= 0.05 * float(np.abs(diag).max()):
        candidates.append(("diagonal", diag))
    candidates.append(("principal moments", lam))
    for what, values in candidates:
        for perm in itertools.permutations(range(3)):
            if what == "diagonal" and perm == (0, 1, 2):
                continue
            d = np.diag(values[list(perm)])
            if what == "principal moments" and np.allclose(d, np.diag(diag), rtol=0.02):
                continue
            say = f"the diagonal {_fmt(np.diag(a.written))} is the computed {what} {_fmt(values)} in another axis order"
            out.append(("axis_order", _const(Written(want.mass, want.com, d)), _text(say)))
    return out


def _const(w: Written) -> Callable[[], Optional[Written]]:
    return lambda: w


def _text(say: str) -> Callable[[Written], str]:
    return lambda p: say


def _fmt(v: np.ndarray) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in v) + ")"


def _sym(xx: float, yy: float, zz: float, xy: float, xz: float, yz: float) -> np.ndarray:
    """The tensor a URDF reader makes of six numbers written ixx iyy izz ixy ixz iyz in
    its ixx ixy ixz iyy iyz izz slots."""
    # slots: ixx=xx, ixy=yy, ixz=zz, iyy=xy, iyz=xz, izz=yz
    return np.array([[xx, yy, zz], [yy, xy, xz], [zz, xz, yz]], dtype=float)


def _from_mjcf_six(six: tuple[float, ...]) -> np.ndarray:
    xx, yy, zz, xy, xz, yz = six
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], dtype=float)


_ROUND = {1.0, 0.1, 0.01, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 10.0, 100.0}


def _placeholder(a: Authored, c: Optional[Rigid]) -> Optional[Cause]:
    w = a.written
    if w[0, 0] != 0 and bool(np.all(w == w[0, 0])):
        return Cause(
            "placeholder",
            f"all six entries are {w[0, 0]:g}: a tensor of rank one (principal moments {_fmt(moments(w))}), which no body has: a placeholder",
        )
    d = np.diag(w)
    iso = float(np.abs(w - np.diag(d)).max()) == 0 and d[0] == d[1] == d[2]
    if not iso or float(d[0]) not in _ROUND:
        return None
    if c is not None and c.mass > 0:
        lam = moments(c.inertia)
        ratio = lam[2] / lam[0] if lam[0] > 0 else math.inf
        expected_moment = float(np.trace(c.inertia)) / 3 * a.rigid.mass / c.mass
        scale = float(d[0]) / expected_moment if expected_moment > 0 else math.inf
        if ratio < 1.2 and 0.7 < scale < 1.4:
            return None  # a ball-like part whose inertia really is that
        return Cause(
            "placeholder",
            f"inertia = {d[0]:g} × identity with mass {a.rigid.mass:g}: a placeholder (the geometry gives principal moments {_fmt(lam * a.rigid.mass / c.mass)} kg·m² for that mass)",
        )
    return Cause(
        "placeholder", f"inertia = {d[0]:g} × identity with mass {a.rigid.mass:g}: a placeholder"
    )


#: the densities of solids (kg/m³): aerogels to osmium; a hollow part modelled as solid
#: weighs less than its material, but not a thousand times less
PLAUSIBLE = (1.0, 25000.0)


def _implied_density(a: Authored, c: Rigid, other: Optional[Rigid] = None) -> Optional[Cause]:
    """The mass for the computed volume gives a density no solid has: a unit factor,
    unless the geometry is not the body (the link's other geometry gives a density a
    solid has, or the authored tensor describes a body much larger than the geometry),
    which a unit slip in the mass would not explain."""
    if not c.volume or c.volume <= 0 or a.rigid.mass <= 0:
        return None
    rho = a.rigid.mass / c.volume
    if PLAUSIBLE[0] <= rho <= PLAUSIBLE[1]:
        return None
    said = f"mass {a.rigid.mass:.6g} kg over the computed volume {c.volume:.6g} m³ is a density of {rho:.6g} kg/m³, which no solid has"
    if other is not None and other.volume and other.volume > 0:
        rho_other = a.rigid.mass / other.volume
        if PLAUSIBLE[0] <= rho_other <= PLAUSIBLE[1]:
            return Cause(
                "geometry_not_body",
                f"{said}; over the {other.source} ({other.volume:.6g} m³) it is {rho_other:.6g} kg/m³: the {c.source} does not represent the body (contact shapes?): compute from the other geometry (--from visual)",
            )
    k_authored = math.sqrt(max(float(np.trace(a.rigid.inertia)), 0.0) / (2 * a.rigid.mass))
    k_geometry = _scale(c)
    if rho > PLAUSIBLE[1] and k_authored > 3 * k_geometry:
        return Cause(
            "geometry_not_body",
            f"{said}, and the authored tensor's radius of gyration ({k_authored:.3g} m) is {k_authored / k_geometry:.3g} times the geometry's ({k_geometry:.3g} m): the authored inertial is of a body much larger than the {c.source}, which does not represent it (a mass in grams would not change the shape)",
        )
    for k in (3, -3, 6, -6, 9, -9):
        fixed = rho * 10.0**-k
        if PLAUSIBLE[0] <= fixed <= PLAUSIBLE[1]:
            return Cause(
                "unit_factor",
                f"mass {a.rigid.mass:.6g} kg over the computed volume {c.volume:.6g} m³ is a density of {rho:.6g} kg/m³, which no solid has; ×1e{-k:+d} gives {fixed:.6g} kg/m³ (mass in {'g' if k == 3 else 'another unit'}, or lengths in the wrong unit?)",
            )
    return Cause(
        "unit_factor",
        f"mass {a.rigid.mass:.6g} kg over the computed volume {c.volume:.6g} m³ is a density of {rho:.6g} kg/m³, which no solid has",
    )


def _primitive_fit(a: Authored, c: Rigid) -> Optional[Cause]:
    """The authored tensor is a solid cylinder's or box's at the authored mass (what
    robot-description macros write), of a size far from the geometry's: a primitive
    approximation with a size off (a decimal slip in a radius or a length)."""
    m = a.rigid.mass
    if m <= 0 or c.mass <= 0:
        return None
    lam = moments(a.written)
    if lam[0] <= 0:
        return None
    geometry = _box_sides(moments(c.inertia), c.mass)
    if geometry is None:
        return None
    fits = []
    # a cylinder: two equal moments m(3r² + L²)/12 and the axial one m r²/2
    for axial, pair in ((0, (1, 2)), (2, (0, 1))):
        if abs(lam[pair[0]] - lam[pair[1]]) <= 1e-3 * lam[pair[1]]:
            r2 = 2 * lam[axial] / m
            l2 = 12 * lam[pair[0]] / m - 3 * r2
            if l2 >= -1e-12 * r2:
                r, length = math.sqrt(r2), math.sqrt(max(l2, 0.0))
                fits.append(
                    (
                        f"a solid cylinder of radius {r:.4g} m and length {length:.4g} m",
                        max(2 * r, length),
                    )
                )
    box = _box_sides(lam, m)
    if box is not None and not fits:
        fits.append((f"a solid box of {' × '.join(f'{x:.4g}' for x in box)} m", max(box)))
    for what, size in fits:
        ratio = size / max(geometry)
        if ratio > 3 or ratio < 1 / 3:
            return Cause(
                "primitive_fit",
                f"the authored tensor is exactly that of {what} at the authored mass, {ratio:.3g} times the size of the geometry (whose equivalent box is {' × '.join(f'{x:.4g}' for x in geometry)} m): a primitive approximation with a wrong size (a decimal slip in a radius or a length?)",
            )
    return None


def _box_sides(lam: np.ndarray, mass: float) -> Optional[list[float]]:
    """The solid box of ``mass`` with principal moments ``lam`` (m), or None."""
    sq = [6 * (lam[j] + lam[k] - lam[i]) / mass for i, j, k in ((0, 1, 2), (1, 0, 2), (2, 0, 1))]
    if min(sq) < -1e-12 * max(sq):
        return None
    return [math.sqrt(max(x, 0.0)) for x in sq]


def _density(a: Authored, c: Rigid, length: float) -> Optional[Cause]:
    """Same shape, another mass: the material (or a hollow part)."""
    shape_ok = (
        distance(
            Written(0, a.rigid.com, a.rigid.inertia / max(a.rigid.mass, 1e-300)),
            Written(0, c.com, c.inertia / c.mass),
            length,
            False,
        )
        <= 1
    )
    k = a.rigid.mass / c.mass
    if not shape_ok or abs(k - 1) <= TOLERANCE["mass"]:
        return None
    rho = a.rigid.mass / c.volume if c.volume else float("nan")
    nearest = _nearest_material(rho)
    hollow = " or a hollow part" if k < 1 else ""
    return Cause(
        "density",
        f"mass {_ratio(a.rigid.mass, c.mass)} kg for the stated material: the authored mass means {rho:.6g} kg/m³ ({nearest}{hollow})",
    )


def _nearest_material(rho: float) -> str:
    from .._core import materials

    best = min(materials(), key=lambda m: abs(math.log(m[1] / rho)) if rho > 0 else 0)
    return f"closest material: {best[0]}, {best[1]:g} kg/m³"


def _geoms_counted(
    link: Link, computed: Optional[Rigid], everything: Optional[Rigid]
) -> tuple[bool, list[Cause]]:
    """An MJCF body MuJoCo weighs from its geoms: wrong when visual geoms weigh too."""
    visual = [s for s in link.shapes if s.role == "visual" and s.mass != 0 and s.density != 0]
    names = ", ".join(sorted({s.mesh.rsplit("/", 1)[-1] if s.mesh else s.kind for s in visual}))
    collides = any(s.role == "collision" for s in link.shapes)
    if computed is None and everything is not None and everything.mass > 0 and collides:
        return False, [
            Cause(
                "visual_counted",
                f"MuJoCo weighs this body by its visual geoms alone ({names}: {everything.mass:.6g} kg): its collision geoms have mass or density 0, so the body weighs what its visual meshes weigh",
            )
        ]
    if computed is None or everything is None or everything.mass <= computed.mass * (1 + 1e-9):
        return True, []
    return False, [
        Cause(
            "visual_counted",
            f'MuJoCo weighs this body from every geom: the visual geoms ({names}) add {everything.mass - computed.mass:.6g} kg to the collision geoms\' {computed.mass:.6g} kg; give them density="0" (or mass="0")',
        )
    ]
