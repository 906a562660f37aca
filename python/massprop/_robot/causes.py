"""Why an authored inertial disagrees with the computed one: :func:`diagnose`.

Most causes are mistakes modelled forward, here: the mistake applied to the computed
inertial predicts what the author would have written; when the prediction matches what
the file says much better than the computed inertial does, that mistake is the likely
cause, and the evidence gives the numbers. The others are read from the authored numbers
alone (``signs``). The cause IDs (``cause.CAUSES``) are documented in ``docs/robots.md``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from typing import Optional

import numpy as np

from . import signs
from .cause import (
    CAUSES,
    MATCH,
    TOLERANCE,
    Cause,
    Written,
    compared,
    distance,
    expected,
    gyration_radius,
    vector,
    written_of,
)
from .model import Authored, Link
from .rigid import Rigid
from .rules import moments

__all__ = ["CAUSES", "Cause", "diagnose"]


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
            ok, causes = signs.geoms_counted(link, computed, everything)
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
    place = signs.placeholder(a, computed)
    if place:
        return False, [place], []
    if computed is None or computed.mass <= 0:
        return True, [], []
    implied = signs.implied_density(a, computed, other)
    if implied:
        causes.append(implied)
    length = gyration_radius(computed)
    got = written_of(a)
    base = distance(got, expected(a, computed), length, with_mass)
    if base <= 1:
        return not causes, causes, []
    counted = math.inf
    if everything is not None and everything.mass > 0:
        counted = distance(got, expected(a, everything), gyration_radius(everything), with_mass)
    if other is not None and other.mass > 0:
        d = distance(got, expected(a, other), gyration_radius(other), with_mass)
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
        dens = signs.density(a, computed, length)
        if dens:
            causes.append(dens)
    if not causes:
        fit = signs.primitive_fit(a, computed)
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


def _mistakes(
    a: Authored, c: Rigid
) -> list[tuple[str, Callable[[], Optional[Written]], Callable[[Written], str]]]:
    want = expected(a, c)
    t = want.tensor
    out: list[tuple[str, Callable[[], Optional[Written]], Callable[[Written], str]]] = []
    length = gyration_radius(c)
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
                bits.append(f"mass ×1e{km:+d} ({compared(a.rigid.mass, want.mass)} kg)")
            if ki:
                bits.append(
                    f"inertia ×1e{ki:+d} (trace {compared(float(np.trace(a.written)), float(np.trace(t)))} kg·m²)"
                )
            if kl:
                bits.append(
                    f"centre of mass ×1e{kl:+d} ({compared(float(np.linalg.norm(a.rigid.com)), float(np.linalg.norm(want.com)))} m from the origin: lengths in {'mm' if kl == 3 else 'km'}?)"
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
            say = f"the diagonal {vector(np.diag(a.written))} is the computed {what} {vector(values)} in another axis order"
            out.append(("axis_order", _const(Written(want.mass, want.com, d)), _text(say)))
    return out


def _const(w: Written) -> Callable[[], Optional[Written]]:
    return lambda: w


def _text(say: str) -> Callable[[Written], str]:
    return lambda p: say


def _sym(xx: float, yy: float, zz: float, xy: float, xz: float, yz: float) -> np.ndarray:
    """The tensor a URDF reader makes of six numbers written ixx iyy izz ixy ixz iyz in
    its ixx ixy ixz iyy iyz izz slots."""
    # slots: ixx=xx, ixy=yy, ixz=zz, iyy=xy, iyz=xz, izz=yz
    return np.array([[xx, yy, zz], [yy, xy, xz], [zz, xz, yz]], dtype=float)


def _from_mjcf_six(six: tuple[float, ...]) -> np.ndarray:
    xx, yy, zz, xy, xz, yz = six
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], dtype=float)
