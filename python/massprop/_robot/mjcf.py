"""MJCF, MuJoCo's XML (https://mujoco.readthedocs.io/en/stable/XMLreference.html):
``<body>``s with ``<inertial pos quat|euler|axisangle|xyaxes|zaxis mass
diaginertia|fullinertia>`` (``fullinertia`` is ``ixx iyy izz ixy ixz iyz``) and
``<geom>``s (``sphere``, ``capsule``, ``ellipsoid``, ``cylinder``, ``box`` with half
sizes, ``mesh``; ``fromto``; ``density``, default 1000, or ``mass``). Read as MuJoCo
reads it: ``<compiler angle eulerseq meshdir assetdir inertiafromgeom>``, ``<default>``
classes (nested, ``class`` and ``childclass``), ``<asset><mesh file scale inertia>``.
A body without ``<inertial>`` gets its inertial from its geoms (unless
``inertiafromgeom="false"``), visual ones included: MuJoCo counts every geom whose
density or mass is not zero. A geom with ``contype`` and ``conaffinity`` both 0 is a
visual geom; the others are collision geoms."""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Optional

import numpy as np

from .._core import MassPropError
from .model import (
    Authored,
    Link,
    Model,
    Shape,
    axis_angle_matrix,
    euler_matrix,
    numbers,
    quat_matrix,
    tensor,
)


@dataclass
class Compiler:
    """``<compiler>``'s settings that change what the numbers mean."""

    degrees: bool = True
    eulerseq: str = "xyz"
    meshdir: str = ""
    inertiafromgeom: str = "auto"


def read(path: str, text: str, root: ET.Element, packages: dict[str, str]) -> Model:
    """The model of an MJCF document already parsed."""
    del packages  # MJCF names its files by path
    base = os.path.dirname(os.path.abspath(path))
    for inc in root.iter("include"):
        # the included file's bodies would have no place in this file's text to fix
        raise MassPropError(
            f'<include file="{inc.get("file", "")}"> is not followed: run massprop doctor on the included file'
        )
    comp = _compiler(root, base)
    defaults = _defaults(root)
    meshes = _meshes(root, comp, defaults)
    links: list[Link] = []
    world = root.find("worldbody")
    if world is None:
        raise MassPropError("the MJCF has no <worldbody>")
    reader = _Reader(comp, defaults, meshes, links)
    for body in world.findall("body"):
        reader.body(body, "main")
    return Model(path, "mjcf", text, root, links)


def _compiler(root: ET.Element, base: str) -> Compiler:
    c = Compiler()
    for e in root.iter("compiler"):
        if e.get("angle"):
            c.degrees = e.get("angle") != "radian"
        c.eulerseq = e.get("eulerseq", c.eulerseq)
        folder = e.get("meshdir") or e.get("assetdir")
        if folder is not None:
            c.meshdir = folder
        c.inertiafromgeom = e.get("inertiafromgeom", c.inertiafromgeom)
    c.meshdir = os.path.join(base, c.meshdir)
    return c


def _defaults(root: ET.Element) -> dict[str, dict[str, dict[str, str]]]:
    """Class → element kind → attributes, each class's inherited from its parents'."""
    out: dict[str, dict[str, dict[str, str]]] = {"main": {}}

    def walk(e: ET.Element, inherited: dict[str, dict[str, str]]) -> None:
        name = e.get("class", "main")
        own = {k: dict(v) for k, v in inherited.items()}
        for child in e:
            if child.tag != "default":
                own.setdefault(child.tag, {}).update(child.attrib)
        out[name] = own
        for child in e.findall("default"):
            walk(child, own)

    for top in root.findall("default"):
        walk(top, {})
    return out


def _attrs(
    e: ET.Element, kind: str, cls: str, defaults: dict[str, dict[str, dict[str, str]]]
) -> dict[str, str]:
    chosen = e.get("class", cls)
    if chosen not in defaults:
        raise MassPropError(f"<{kind}> uses class '{chosen}', which no <default> defines")
    merged = dict(defaults[chosen].get(kind, {}))
    merged.update(e.attrib)
    return merged


def _meshes(
    root: ET.Element, comp: Compiler, defaults: dict[str, dict[str, dict[str, str]]]
) -> dict[str, dict[str, str]]:
    out = {}
    for asset in root.findall("asset"):
        for m in asset.findall("mesh"):
            a = _attrs(m, "mesh", "main", defaults)
            file = a.get("file")
            if not file:
                continue  # a mesh given by vertices in the XML: not read
            name = a.get("name") or os.path.splitext(os.path.basename(file))[0]
            a["path"] = os.path.join(comp.meshdir, file)
            out[name] = a
    return out


class _Reader:
    def __init__(
        self,
        comp: Compiler,
        defaults: dict[str, dict[str, dict[str, str]]],
        meshes: dict[str, dict[str, str]],
        links: list[Link],
    ) -> None:
        self.comp, self.defaults, self.meshes, self.links = comp, defaults, meshes, links
        self.count = 0

    def orientation(self, a: dict[str, str], what: str) -> tuple[np.ndarray, bool]:
        """The rotation an element's quat / axisangle / euler / xyaxes / zaxis gives."""
        try:
            r, rotated = self._orientation(a, what)
        except (ValueError, ZeroDivisionError) as err:
            raise MassPropError(f"{what}: {err}") from None
        if not np.all(np.isfinite(r)):
            raise MassPropError(f"{what}: its orientation has a zero vector")
        return r, rotated

    def _orientation(self, a: dict[str, str], what: str) -> tuple[np.ndarray, bool]:
        k = 1.0 if not self.comp.degrees else math.pi / 180
        if "quat" in a:
            q = numbers(a["quat"], 4, f"{what} quat")
            r = quat_matrix(*q)
            return r, q[1:] != (0.0, 0.0, 0.0)
        if "axisangle" in a:
            x, y, z, ang = numbers(a["axisangle"], 4, f"{what} axisangle")
            return axis_angle_matrix(np.array([x, y, z]), ang * k), ang != 0
        if "euler" in a:
            e = numbers(a["euler"], 3, f"{what} euler")
            return euler_matrix((e[0] * k, e[1] * k, e[2] * k), self.comp.eulerseq), any(e)
        if "xyaxes" in a:
            v = np.array(numbers(a["xyaxes"], 6, f"{what} xyaxes"))
            x = v[:3] / np.linalg.norm(v[:3])
            y = v[3:] - float(v[3:] @ x) * x
            y = y / np.linalg.norm(y)
            return np.column_stack([x, y, np.cross(x, y)]), True
        if "zaxis" in a:
            raw = np.array(numbers(a["zaxis"], 3, f"{what} zaxis"))
            z = raw / np.linalg.norm(raw)
            axis = np.cross([0.0, 0.0, 1.0], z)
            s, c = float(np.linalg.norm(axis)), float(z[2])
            if s < 1e-15:
                return (np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])), c < 0
            return axis_angle_matrix(axis, math.atan2(s, c)), True
        return np.eye(3), False

    def body(self, e: ET.Element, cls: str) -> None:
        self.count += 1
        name = e.get("name") or f"body {self.count}"
        cls = e.get("childclass", cls)
        link = Link(name, e, None)
        link.moving = e.find("joint") is not None or e.find("freejoint") is not None
        inertial = e.find("inertial")
        if self.comp.inertiafromgeom == "true":
            # MuJoCo ignores every <inertial> and weighs the geoms
            link.from_geoms = True
            if inertial is not None:
                link.notes.append(
                    '<compiler inertiafromgeom="true">: MuJoCo ignores this <inertial> and weighs the geoms'
                )
        elif inertial is not None:
            link.authored = self.inertial(inertial, name)
        elif self.comp.inertiafromgeom != "false":
            link.from_geoms = True
        for g in e.findall("geom"):
            try:
                shape = self.geom(g, cls, name)
            except MassPropError as err:
                link.notes.append(f"geom '{g.get('name', '?')}' left out: {err}")
                continue
            if shape is not None:
                link.shapes.append(shape)
        self.links.append(link)
        for child in e.findall("body"):
            self.body(child, cls)

    def inertial(self, e: ET.Element, name: str) -> Authored:
        what = f"body '{name}' inertial"
        com = np.array(numbers(e.get("pos"), 3, f"{what} pos"))
        rot, rotated = self.orientation(dict(e.attrib), what)
        mass = numbers(e.get("mass"), 1, f"{what} mass")[0]
        if e.get("fullinertia") is not None:
            six = numbers(e.get("fullinertia"), 6, f"{what} fullinertia")
            xx, yy, zz, xy, xz, yz = six
            written, layout = tensor(xx, xy, xz, yy, yz, zz), "mjcf-full"
        else:
            six = numbers(e.get("diaginertia"), 3, f"{what} diaginertia")
            written, layout = np.diag(six).astype(float), "mjcf-diag"
        return Authored.of(mass, com, written, six, layout, rot, rotated, e, "the MJCF")

    def geom(self, g: ET.Element, cls: str, body: str) -> Optional[Shape]:
        a = _attrs(g, "geom", cls, self.defaults)
        kind = a.get("type", "sphere")
        what = f"body '{body}' geom '{a.get('name', '?')}'"
        visual = a.get("contype", "1") == "0" and a.get("conaffinity", "1") == "0"
        role = "visual" if visual else "collision"
        density = numbers(a.get("density"), 1, f"{what} density", 1000.0)[0]
        mass = numbers(a["mass"], 1, f"{what} mass")[0] if "mass" in a else None
        if kind in ("plane", "hfield", "sdf"):
            return None
        rot, _ = self.orientation(a, what)
        pos = np.array(numbers(a.get("pos"), 3, f"{what} pos", 0.0))
        size = a.get("size", "")
        sizes = numbers(size, len(size.split()), f"{what} size") if size.strip() else ()
        if "fromto" in a and kind in ("capsule", "cylinder", "box", "ellipsoid"):
            ends = np.array(numbers(a["fromto"], 6, f"{what} fromto"))
            p0, p1 = ends[:3], ends[3:]
            pos = (p0 + p1) / 2
            axis = p1 - p0
            half = float(np.linalg.norm(axis)) / 2
            rot = _z_to(axis) if half > 0 else np.eye(3)
            if kind in ("capsule", "cylinder"):
                sizes = (sizes[0], half)
            else:
                sizes = (sizes[0], sizes[1] if len(sizes) > 1 else sizes[0], half)
        shape = Shape(kind, role, rot, pos, density=density, mass=mass)
        try:
            if kind == "sphere":
                shape.size = (sizes[0],)
            elif kind in ("capsule", "cylinder"):
                shape.size = (sizes[0], 2 * sizes[1])
            elif kind == "box":
                shape.size = (2 * sizes[0], 2 * sizes[1], 2 * sizes[2])
            elif kind == "ellipsoid":
                shape.size = (sizes[0], sizes[1], sizes[2])
            elif kind == "mesh":
                m = self.meshes.get(a.get("mesh", ""))
                if m is None:
                    raise MassPropError(f"{what}: mesh '{a.get('mesh', '')}' is not in <asset>")
                shape.mesh = m["path"]
                shape.scale = numbers(m.get("scale"), 3, f"mesh '{a.get('mesh')}' scale", 1.0)  # type: ignore[assignment]
                shape.inertia = m.get("inertia", "legacy")
            else:
                raise MassPropError(f"{what}: geom type '{kind}' is not read")
        except IndexError:
            raise MassPropError(f"{what}: size '{size}' has too few numbers for a {kind}") from None
        return shape


def _z_to(axis: np.ndarray) -> np.ndarray:
    """A rotation taking +z to ``axis`` (MuJoCo's frame of a ``fromto`` geom)."""
    z = axis / np.linalg.norm(axis)
    cross = np.cross([0.0, 0.0, 1.0], z)
    s, c = float(np.linalg.norm(cross)), float(z[2])
    if s < 1e-15:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    return axis_angle_matrix(cross, math.atan2(s, c))
