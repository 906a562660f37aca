"""URDF (http://wiki.ros.org/urdf/XML/link): ``<link>``s with ``<inertial>`` (``origin
xyz rpy`` of the inertial frame, ``mass value``, ``inertia ixx ixy ixz iyy iyz izz`` in
that frame's axes, products as tensor entries) and ``<collision>`` / ``<visual>``
geometry (``box size``, ``cylinder radius length``, ``sphere radius``, ``capsule``,
``mesh filename scale``), each placed by its ``origin``. A link is moving when a
non-fixed joint has it as child."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from typing import Optional

import numpy as np

from .._core import MassPropError
from .model import Authored, Link, Model, Shape, numbers, rpy_matrix, tensor
from .paths import resolve


def read(path: str, text: str, root: ET.Element, packages: dict[str, str]) -> Model:
    """The model of a URDF document already parsed."""
    base = os.path.dirname(os.path.abspath(path))
    moving = set()
    parents: dict[str, str] = {}
    reduced_children: dict[str, list[str]] = {}
    parent_of: dict[str, str] = {}
    joint_of: dict[str, str] = {}
    kept = _preserved_joints(root)
    for j in root.findall("joint"):
        child = j.find("child")
        if child is None:
            continue
        if j.get("type") != "fixed":
            moving.add(child.get("link"))
        reduced = j.get("type") == "fixed" and j.get("name") not in kept
        parents[child.get("link", "")] = "lumped" if reduced else "joint"
        parent = j.find("parent")
        if parent is not None:
            parent_of[child.get("link", "")] = parent.get("link", "")
        joint_of[child.get("link", "")] = j.get("type", "")
        if reduced:
            parent = j.find("parent")
            if parent is not None:
                reduced_children.setdefault(parent.get("link", ""), []).append(
                    child.get("link", "")
                )
    links = []
    for e in root.findall("link"):
        name = e.get("name", "?")
        link = Link(name, e, _inertial(e, name))
        link.moving = name in moving
        link.parent = parents.get(name, "root")
        link.parent_link = parent_of.get(name)
        link.joint_type = joint_of.get(name)
        for role in ("collision", "visual"):
            for g in e.findall(role):
                try:
                    shape = _shape(g, role, name, base, packages)
                except MassPropError as err:
                    link.unread.append(f"{role} geometry: {err}")
                    continue
                if shape is not None:
                    link.shapes.append(shape)
        links.append(link)
    _merged_mass(links, reduced_children)
    _place(links, root)
    return Model(path, "urdf", text, root, links, packages)


def _place(links: list[Link], root: ET.Element) -> None:
    """Each link's pose in its root link's frame at the zero configuration: the joint
    origins composed from the root; a joint's origin that cannot be read leaves its
    subtree unplaced."""
    by_name = {link.name: link for link in links}
    below: dict[str, list[tuple[str, ET.Element]]] = {}
    children = set()
    for j in root.findall("joint"):
        p, c = j.find("parent"), j.find("child")
        if p is not None and c is not None:
            below.setdefault(p.get("link", ""), []).append((c.get("link", ""), j))
            children.add(c.get("link", ""))
    todo = [(link.name, np.eye(3), np.zeros(3)) for link in links if link.name not in children]
    while todo:
        name, rot, pos = todo.pop()
        link = by_name.get(name)
        if link is None or link.pose is not None:
            continue  # a joint to a link that is not there, or a cycle
        link.pose = (rot, pos)
        for child, j in below.get(name, []):
            try:
                r, t, _ = origin(j.find("origin"), f"joint '{j.get('name', '?')}'")
            except MassPropError:
                continue
            todo.append((child, rot @ r, rot @ t + pos))


def _merged_mass(links: list[Link], reduced: dict[str, list[str]]) -> None:
    """Marks each link that links with mass are merged into by reduced fixed joints."""
    by_name = {link.name: link for link in links}

    def gains(name: str, seen: set[str]) -> bool:
        if name in seen:
            return False  # a cycle: the URDF is broken, the conversion refuses it
        seen.add(name)
        for c in reduced.get(name, []):
            child = by_name.get(c)
            if child is None:
                continue
            a = child.authored
            if (a is not None and a.rigid.mass > 0) or gains(c, seen):
                return True
        return False

    for link in links:
        link.merged_mass = gains(link.name, set())


def _preserved_joints(root: ET.Element) -> set[str]:
    """Fixed joints the URDF→SDF conversion keeps (``<gazebo reference="J">`` with
    ``<preserveFixedJoint>`` or ``<disableFixedJointLumping>`` true)."""
    out = set()
    for g in root.findall("gazebo"):
        for tag in ("preserveFixedJoint", "disableFixedJointLumping"):
            if (g.findtext(tag) or "").strip() in ("true", "1") and g.get("reference"):
                out.add(g.get("reference", ""))
    return out


def origin(e: Optional[ET.Element], what: str) -> tuple[np.ndarray, np.ndarray, bool]:
    """An ``<origin xyz rpy>``: rotation, translation, and whether it rotates."""
    if e is None:
        return np.eye(3), np.zeros(3), False
    xyz = numbers(e.get("xyz"), 3, f"{what} origin xyz", 0.0)
    rpy = numbers(e.get("rpy"), 3, f"{what} origin rpy", 0.0)
    return rpy_matrix(*rpy), np.array(xyz), any(a != 0 for a in rpy)


def _inertial(link: ET.Element, name: str) -> Optional[Authored]:
    e = link.find("inertial")
    if e is None:
        return None
    what = f"link '{name}' inertial"
    rot, com, rotated = origin(e.find("origin"), what)
    m = e.find("mass")
    mass = numbers(m.get("value") if m is not None else None, 1, f"{what} mass", 0.0)[0]
    i = e.find("inertia")
    keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
    six = tuple(
        numbers(i.get(k) if i is not None else None, 1, f"{what} {k}", 0.0)[0] for k in keys
    )
    written = tensor(*six)
    return Authored.of(mass, com, written, six, "urdf", rot, rotated, e, "the URDF")


def _shape(
    g: ET.Element, role: str, name: str, base: str, packages: dict[str, str]
) -> Optional[Shape]:
    what = f"link '{name}' {role}"
    rot, xyz, _ = origin(g.find("origin"), what)
    geometry = g.find("geometry")
    if geometry is None or len(geometry) == 0:
        return None
    s = geometry[0]
    kind = s.tag
    if kind == "mesh":
        uri = s.get("filename")
        if not uri:
            raise MassPropError(f"{what}: <mesh> has no filename")
        sc = s.get("scale")
        scale = (
            numbers(sc, 3, f"{what} mesh scale")
            if sc and len(sc.split()) == 3
            else (numbers(sc, 1, f"{what} mesh scale", 1.0) * 3)
        )
        return Shape("mesh", role, rot, xyz, mesh=resolve(uri, base, packages), scale=scale)  # type: ignore[arg-type]
    if kind == "box":
        return Shape("box", role, rot, xyz, numbers(s.get("size"), 3, f"{what} box size"))
    if kind in ("cylinder", "capsule"):
        r = numbers(s.get("radius"), 1, f"{what} {kind} radius")[0]
        h = numbers(s.get("length"), 1, f"{what} {kind} length")[0]
        return Shape(kind, role, rot, xyz, (r, h))
    if kind == "sphere":
        return Shape("sphere", role, rot, xyz, numbers(s.get("radius"), 1, f"{what} sphere radius"))
    raise MassPropError(f"{what}: <{kind}> geometry is not read")
