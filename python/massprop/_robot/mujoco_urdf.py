"""What MuJoCo loads for a URDF (``xml_urdf.cc`` and ``mjCModel::FuseStatic`` in
MuJoCo's sources): every link becomes a body with its ``<inertial>`` as written (an
all-zero tensor stays zero), or, without one, weighed from its collision geoms at 1000
kg/m³ (a URDF's visuals are discarded; meshes by MuJoCo's default legacy inertia);
a file's root link is static (``mj_loadXML`` parses a URDF with ``static_body``: no free
joint); then, with ``fusestatic`` (the default for URDF, ``<mujoco><compiler
fusestatic>`` to change it), every body without a joint (a link on a fixed joint, and
the root) is fused into its parent, its mass added there: the root and what hangs from
it by fixed joints into the world, where nothing is simulated."""

from __future__ import annotations

from typing import Optional

import numpy as np

from .._core import MassPropError
from .compute import Geometry
from .loaded import Loaded, _bounded
from .model import Link, Model, relative
from .rigid import Rigid
from .rules import Options

#: where a static root's mass goes
WORLD = "world"


def loaded(model: Model, geometry: Geometry, opts: Options) -> Loaded:
    """MuJoCo's bodies of a URDF model, per link (a fused link: None, with where)."""
    g = Geometry(1000.0)
    g.legacy = True
    g._meshes = geometry._meshes
    fuse = opts.fusestatic
    by_name = {link.name: link for link in model.links}
    own = {link.name: _bounded(_own(link, g), opts) for link in model.links}
    host = {link.name: _host(link, by_name, fuse) for link in model.links}
    out: Loaded = []
    for link in model.links:
        where = host[link.name]
        if where == WORLD:
            out.append(
                (
                    None,
                    "static (MuJoCo loads a URDF's root without a free joint): fused into the world, where its mass is not simulated",
                )
            )
            continue
        if where != link.name:
            out.append((None, f"fused into '{where}' by MuJoCo's fusestatic (a fixed joint)"))
            continue
        out.append(
            _fused(
                link,
                [by_name[n] for n, h in host.items() if h == link.name and n != link.name],
                own,
            )
        )
    return out


def _host(link: Link, by_name: dict[str, Link], fuse: bool) -> str:
    """The body ``link``'s mass ends in."""
    seen = set()
    cur = link
    while fuse and cur.name not in seen:
        seen.add(cur.name)
        if cur.parent_link is None:
            return WORLD
        if cur.joint_type != "fixed":
            return cur.name
        parent = by_name.get(cur.parent_link)
        if parent is None:
            return cur.name
        cur = parent
    return cur.name


def _own(link: Link, g: Geometry) -> tuple[Optional[Rigid], str]:
    """The link's own inertial as MuJoCo reads it."""
    if link.authored is not None:
        return link.authored.rigid, "its <inertial>"
    if link.unread:
        return None, "not known: " + "; ".join(link.unread)
    total: Optional[Rigid] = None
    try:
        for s in link.shapes:
            if s.role != "collision":
                continue
            r = g.shape(s)
            if r is not None:
                total = r if total is None else total + r
    except MassPropError as err:
        return None, f"not known: {err}"
    if total is None:
        return Rigid(
            0.0, np.zeros(3), np.zeros((3, 3))
        ), "no <inertial> and no collision geometry: mass 0"
    return total, "no <inertial>: its collision geoms at 1000 kg/m³"


def _fused(
    link: Link, extra: list[Link], own: dict[str, tuple[Optional[Rigid], str]]
) -> tuple[Optional[Rigid], str]:
    """``link``'s body with the links fused into it, in its frame."""
    total, why = own[link.name]
    if not extra:
        return total, why
    if total is None or link.pose is None:
        return None, f"not known: {why if total is None else 'the link cannot be placed'}"
    names = []
    for e in extra:
        r, w = own[e.name]
        if r is None or e.pose is None:
            return None, f"not known: '{e.name}', fused into it: {w}"
        total = total + r.moved(*relative(link.pose, e.pose))
        names.append(e.name)
    return total, f"{why}, with {', '.join(names)} fused into it (fusestatic)"
