"""SDFormat 1.6–1.11 (http://sdformat.org/spec): ``<link>``s with ``<inertial>``
(``pose`` of the inertial frame in the link frame, ``mass``, ``inertia/ixx..izz`` in that
frame's axes; 1.11: ``auto="true"`` to compute it from the collisions, each with its
``density``) and ``<collision>`` / ``<visual>`` geometry (``box/size``,
``cylinder/radius,length``, ``sphere/radius``, ``capsule``, ``ellipsoid/radii``,
``mesh/uri,scale``), each placed by its ``pose``. Poses are ``x y z roll pitch yaw``
(radians, or degrees with ``degrees="true"``) or, with ``rotation_format="quat_xyzw"``,
``x y z qx qy qz qw``; a pose ``relative_to`` another frame than the link's is not
read."""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from typing import Optional

import numpy as np

from .._core import MassPropError
from .model import Authored, Link, Model, Shape, numbers, quat_matrix, rpy_matrix, tensor
from .paths import resolve


def read(path: str, text: str, root: ET.Element, packages: dict[str, str]) -> Model:
    """The model of an SDFormat document already parsed."""
    base = os.path.dirname(os.path.abspath(path))
    for inc in root.iter("include"):
        # an included model's links would have no place in this file's text to fix
        raise MassPropError(
            f"<include> of '{(inc.findtext('uri') or '').strip()}' is not followed: run massprop doctor on the included model"
        )
    links: list[Link] = []
    for model in root.iter("model"):
        moving = set()
        for j in model.findall("joint"):
            if j.get("type") != "fixed" and j.findtext("child"):
                moving.add((j.findtext("child") or "").strip())
        for e in model.findall("link"):
            name = e.get("name", "?")
            link = Link(name, e, None)
            link.moving = name in moving
            try:
                link.pose = _link_pose(e, name)
            except MassPropError:
                link.pose = None
            try:
                link.authored = _inertial(e, name)
            except MassPropError as err:
                link.unread.append(f"its <inertial>: {err}")
            inertial = e.find("inertial")
            if inertial is not None and inertial.get("auto") in ("true", "1"):
                link.from_geoms = True
            # 1.11: the inertial's <density> is the default of the link's collisions
            default = inertial.findtext("density") if inertial is not None else None
            for role in ("collision", "visual"):
                for g in e.findall(role):
                    try:
                        shape = _shape(g, role, name, base, packages)
                    except MassPropError as err:
                        link.unread.append(f"{role} '{g.get('name', '?')}': {err}")
                        continue
                    if shape is not None:
                        if shape.density is None and default:
                            shape.density = numbers(default, 1, f"link '{name}' inertial density")[
                                0
                            ]
                        link.shapes.append(shape)
            links.append(link)
    return Model(path, "sdf", text, root, links, packages)


def _link_pose(e: ET.Element, name: str) -> Optional[tuple[np.ndarray, np.ndarray]]:
    """The link's pose in its model's frame (None: relative to another frame)."""
    p = e.find("pose")
    if p is not None and p.get("relative_to", "__model__") not in ("", "__model__"):
        return None
    rot, xyz, _ = pose(p, f"link '{name}'", name)
    return rot, xyz


def pose(e: Optional[ET.Element], what: str, frame: str) -> tuple[np.ndarray, np.ndarray, bool]:
    """A ``<pose>``: rotation, translation, and whether it rotates."""
    if e is None:
        return np.eye(3), np.zeros(3), False
    rel = e.get("relative_to", "")
    if rel not in ("", frame, "__model__") or (rel == "__model__" and what.endswith("inertial")):
        raise MassPropError(f"{what} pose relative_to '{rel}' is not read (only the link's frame)")
    if e.get("rotation_format") == "quat_xyzw":
        x, y, z, qx, qy, qz, qw = numbers(e.text, 7, f"{what} pose")
        try:
            r = quat_matrix(qw, qx, qy, qz)
        except ValueError as err:
            raise MassPropError(f"{what} pose: {err}") from None
        return r, np.array([x, y, z]), not np.allclose(r, np.eye(3), atol=0)
    x, y, z, roll, pitch, yaw = numbers(e.text, 6, f"{what} pose", 0.0)
    if e.get("degrees") in ("true", "1"):
        roll, pitch, yaw = (math.radians(a) for a in (roll, pitch, yaw))
    return (
        rpy_matrix(roll, pitch, yaw),
        np.array([x, y, z]),
        any(a != 0 for a in (roll, pitch, yaw)),
    )


def _value(e: ET.Element, path: str, what: str, default: Optional[float]) -> float:
    return numbers(e.findtext(path), 1, what, default)[0]


def _inertial(link: ET.Element, name: str) -> Optional[Authored]:
    e = link.find("inertial")
    if e is None or (e.get("auto") in ("true", "1") and e.find("mass") is None):
        return None
    what = f"link '{name}' inertial"
    rot, com, rotated = pose(e.find("pose"), what, name)
    mass = _value(e, "mass", f"{what} mass", 1.0)  # SDFormat's default mass is 1
    keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
    defaults = (1.0, 0.0, 0.0, 1.0, 0.0, 1.0)
    six = tuple(
        _value(e, f"inertia/{k}", f"{what} {k}", d) for k, d in zip(keys, defaults, strict=True)
    )
    written = tensor(*six)
    return Authored.of(mass, com, written, six, "sdf", rot, rotated, e, "the SDF")


def _shape(
    g: ET.Element, role: str, name: str, base: str, packages: dict[str, str]
) -> Optional[Shape]:
    what = f"link '{name}' {role}"
    rot, xyz, _ = pose(g.find("pose"), what, name)
    geometry = g.find("geometry")
    if geometry is None or len(geometry) == 0:
        return None
    s = geometry[0]
    density = g.findtext("density")
    d = numbers(density, 1, f"{what} density")[0] if density else None
    kind = s.tag
    if kind == "mesh":
        uri = (s.findtext("uri") or "").strip()
        if not uri:
            raise MassPropError(f"{what}: <mesh> has no <uri>")
        scale = numbers(s.findtext("scale"), 3, f"{what} mesh scale", 1.0)
        sx, sy, sz = scale
        return Shape(
            "mesh", role, rot, xyz, mesh=resolve(uri, base, packages), scale=(sx, sy, sz), density=d
        )
    if kind == "box":
        return Shape(
            "box", role, rot, xyz, numbers(s.findtext("size"), 3, f"{what} box size"), density=d
        )
    if kind in ("cylinder", "capsule"):
        r = _value(s, "radius", f"{what} {kind} radius", None)
        h = _value(s, "length", f"{what} {kind} length", None)
        return Shape(kind, role, rot, xyz, (r, h), density=d)
    if kind == "sphere":
        return Shape(
            "sphere",
            role,
            rot,
            xyz,
            (_value(s, "radius", f"{what} sphere radius", None),),
            density=d,
        )
    if kind == "ellipsoid":
        return Shape(
            "ellipsoid",
            role,
            rot,
            xyz,
            numbers(s.findtext("radii"), 3, f"{what} ellipsoid radii"),
            density=d,
        )
    if kind in ("plane", "heightmap", "empty"):
        return None
    raise MassPropError(f"{what}: <{kind}> geometry is not read")
