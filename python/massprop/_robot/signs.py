"""The causes the authored numbers show on their own, without a mistake modelled
forward: a placeholder tensor, a density no solid has (a unit factor, or geometry that is
not the body), a primitive's tensor of the wrong size, a material's density, and MuJoCo's
geoms weighed when they should not be."""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from .cause import TOLERANCE, Cause, Written, compared, distance, gyration_radius, vector
from .model import Authored, Link
from .rigid import Rigid
from .rules import moments

_ROUND = {1.0, 0.1, 0.01, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 10.0, 100.0}


def placeholder(a: Authored, c: Optional[Rigid]) -> Optional[Cause]:
    w = a.written
    if w[0, 0] != 0 and bool(np.all(w == w[0, 0])):
        return Cause(
            "placeholder",
            f"all six entries are {w[0, 0]:g}: a tensor of rank one (principal moments {vector(moments(w))}), which no body has: a placeholder",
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
            f"inertia = {d[0]:g} × identity with mass {a.rigid.mass:g}: a placeholder (the geometry gives principal moments {vector(lam * a.rigid.mass / c.mass)} kg·m² for that mass)",
        )
    return Cause(
        "placeholder", f"inertia = {d[0]:g} × identity with mass {a.rigid.mass:g}: a placeholder"
    )


#: the densities of solids (kg/m³): aerogels to osmium; a hollow part modelled as solid
#: weighs less than its material, but not a thousand times less
PLAUSIBLE = (1.0, 25000.0)


def implied_density(a: Authored, c: Rigid, other: Optional[Rigid] = None) -> Optional[Cause]:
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
    k_geometry = gyration_radius(c)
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


def primitive_fit(a: Authored, c: Rigid) -> Optional[Cause]:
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


def density(a: Authored, c: Rigid, length: float) -> Optional[Cause]:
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
        f"mass {compared(a.rigid.mass, c.mass)} kg for the stated material: the authored mass means {rho:.6g} kg/m³ ({nearest}{hollow})",
    )


def _nearest_material(rho: float) -> str:
    from .._core import materials

    best = min(materials(), key=lambda m: abs(math.log(m[1] / rho)) if rho > 0 else 0)
    return f"closest material: {best[0]}, {best[1]:g} kg/m³"


def geoms_counted(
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
