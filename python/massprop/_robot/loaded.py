"""What a simulator loads for each link, beside what the file authors and what the
geometry gives: MuJoCo's compiled body inertial for an MJCF model (``mjCBody::Compile``
and ``mj_setTotalmass`` in MuJoCo's sources): the ``<inertial>`` as written, or the geoms
it counts (their own densities and masses, groups in ``inertiagrouprange``, meshes by
their ``inertia`` mode, "legacy" as MuJoCo computes it); then ``boundmass`` and
``boundinertia`` on the mass and principal moments, ``balanceinertia`` when the triangle
inequality fails, and ``settotalmass`` scaling every body."""

from __future__ import annotations

from typing import Optional

import numpy as np

from .._core import MassPropError
from .compute import Geometry
from .model import Link, Model
from .rigid import Rigid
from .rules import MJ_MINVAL, Options, moments

#: per link (in the model's order): the inertial loaded, or None with why
Loaded = list[tuple[Optional[Rigid], str]]


def mujoco(model: Model, geometry: Geometry, opts: Options) -> tuple[Loaded, Optional[float]]:
    """MuJoCo's body inertials of an MJCF model, and the settotalmass scale (None: not
    set, or not known because a body could not be weighed)."""
    g = Geometry(None)
    g.legacy = True
    g._meshes = geometry._meshes
    out: Loaded = [_bounded(_body(link, g), opts) for link in model.links]
    if model.total_mass is None:
        return out, None
    if any(r is None for r, _ in out):
        why = "settotalmass scales every body by the total, which is not known (a body was not weighed)"
        return [(None, why if r is not None else w) for r, w in out], None
    total = sum(r.mass for r, _ in out if r is not None)
    k = max(MJ_MINVAL, model.total_mass / max(MJ_MINVAL, total))
    scaled: Loaded = []
    for r, why in out:
        assert r is not None
        s = Rigid(r.mass * k, r.com, r.inertia * k, r.volume, r.source)
        scaled.append((s, f"{why}, scaled by {k:.6g} (settotalmass {model.total_mass:g} kg)"))
    return scaled, k


def _body(link: Link, g: Geometry) -> tuple[Optional[Rigid], str]:
    if link.unread:
        return None, "not known: " + "; ".join(link.unread)
    if not link.from_geoms:
        if link.authored is None:
            return _zero(), 'no inertial and inertiafromgeom="false": mass 0'
        return link.authored.rigid, "its <inertial>"
    try:
        r = g.link(link, everything=True)
    except MassPropError as err:
        return None, f"not known: {err}"
    if r is None:
        return _zero(), "no geom with mass"
    return r, "from its geoms"


def _zero() -> Rigid:
    return Rigid(0.0, np.zeros(3), np.zeros((3, 3)))


def _bounded(loaded: tuple[Optional[Rigid], str], o: Options) -> tuple[Optional[Rigid], str]:
    """boundmass, boundinertia and balanceinertia, on the mass and principal moments."""
    r, why = loaded
    if r is None or not (o.boundmass or o.boundinertia or o.balanceinertia):
        return loaded
    lam, axes = np.linalg.eigh((r.inertia + r.inertia.T) / 2)
    mass = max(r.mass, o.boundmass)
    lam = np.maximum(lam, o.boundinertia)
    changed = mass != r.mass or bool(np.any(lam != moments(r.inertia)))
    s = np.sort(lam)
    if o.balanceinertia and s[0] + s[1] < s[2]:
        lam = np.full(3, float(lam.mean()))
        changed = True
    if not changed:
        return loaded
    inertia = axes @ np.diag(lam) @ axes.T
    return Rigid(mass, r.com, inertia, r.volume, r.source), f"{why}, bounded by <compiler>"
