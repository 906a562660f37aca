"""MJCF, MuJoCo's XML (https://mujoco.readthedocs.io/en/stable/XMLreference.html):
``<body>``s with ``<inertial pos quat|euler|axisangle|xyaxes|zaxis mass
diaginertia|fullinertia>`` (``fullinertia`` is ``ixx iyy izz ixy ixz iyz``) and
``<geom>``s (``sphere``, ``capsule``, ``ellipsoid``, ``cylinder``, ``box`` with half
sizes, ``mesh``; ``fromto``; ``density``, default 1000, or ``mass``). Read as MuJoCo
reads it: ``<include>`` files assembled first, ``<frame>``s composed into what they hold,
``<replicate>`` repeated (names suffixed as MuJoCo does), ``<attach>`` of a body of a
``<model>`` asset (or of this model) with its prefix; ``<compiler angle eulerseq meshdir
assetdir inertiafromgeom inertiagrouprange settotalmass>``, ``<default>`` classes (nested,
``class`` and ``childclass``), ``<asset><mesh file|vertex face scale inertia>``.
A body without ``<inertial>`` gets its inertial from its geoms (unless
``inertiafromgeom="false"``), visual ones included: MuJoCo counts every geom whose
density or mass is not zero and whose group is in ``inertiagrouprange``. A geom with
``contype`` and ``conaffinity`` both 0 is a visual geom; the others are collision geoms.
What MuJoCo creates and this reader does not read (``<composite>``, ``<flexcomp>``,
``type="sdf"`` geoms, built-in meshes) is named in ``Model.unread`` / ``Link.unread``."""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from typing import Optional

import numpy as np

from .._core import MassPropError
from .mjcf_doc import Document
from .model import (
    IDENTITY,
    Authored,
    Link,
    Model,
    Pose,
    Shape,
    axis_angle_matrix,
    compose,
    euler_matrix,
    numbers,
    quat_matrix,
    tensor,
)

#: the most copies replicates may make of what they hold (nested ones multiplied): a
#: model past it is refused rather than read for minutes into gigabytes
MAX_COPIES = 100_000
#: elements that make bodies MuJoCo creates and this reader does not read
UNREAD = {
    "composite": "<composite> makes bodies MuJoCo generates (a cable, a grid...)",
    "flexcomp": "<flexcomp> makes the bodies of a flexible object",
}


class NotReadError(MassPropError):
    """A geom MuJoCo takes that this reader does not read (it is not an error)."""


#: the geom types MuJoCo knows
GEOM_TYPES = ("plane", "hfield", "sphere", "capsule", "ellipsoid", "cylinder", "box", "mesh", "sdf")


def read(path: str, text: str, root: ET.Element, packages: dict[str, str]) -> Model:
    """The model of an MJCF document already parsed."""
    del packages  # MJCF names its files by path
    doc = Document(path, root)
    worlds = list(doc.find_all(root, "worldbody"))
    if not worlds:
        raise MassPropError("the MJCF has no <worldbody>")
    model = Model(path, "mjcf", text, root, [])
    c = doc.compiler
    model.total_mass = c.settotalmass if c.settotalmass > 0 else None
    model.compiler = c
    reader = _Reader(doc, model)
    for world in worlds:
        reader.contents(world, Place(None, "main", IDENTITY, IDENTITY))
    return model


@dataclass(frozen=True)
class Place:
    """Where what is being read goes: the body it belongs to (``link``; None: the world,
    whose geoms weigh nothing) and the class it takes; that body's pose in the root frame
    (``world``) and the frame it is placed by in the body (``frame``); the prefix and
    suffix its names take (an ``<attach>``'s, a ``<replicate>``'s)."""

    link: Optional[Link]
    cls: str
    world: Pose
    frame: Pose
    prefix: str = ""
    suffix: str = ""

    def within(self, pose: Pose, cls: Optional[str] = None, suffix: Optional[str] = None) -> Place:
        """A place inside this one: placed by ``pose`` in its frame, with class ``cls``
        and names suffixed by ``suffix`` (this one's when None)."""
        return replace(
            self,
            frame=compose(self.frame, pose),
            cls=cls or self.cls,
            suffix=self.suffix if suffix is None else suffix,
        )


class _Shared:
    """What the readers of one model (its own and its attached models') share."""

    def __init__(self) -> None:
        #: model asset documents, read once
        self.docs: dict[str, Document] = {}
        #: the (file, element) being attached, to cut a body that attaches itself
        self.attaching: set[tuple[str, int]] = set()
        #: the copies the replicates being read make, multiplied
        self.copies = 1


class _Reader:
    def __init__(self, doc: Document, model: Model, shared: Optional[_Shared] = None) -> None:
        self.doc, self.model, self.comp = doc, model, doc.compiler
        self.shared = shared or _Shared()
        self.count = 0
        #: the documents of <model> assets, read once
        self._assets: Optional[dict[str, str]] = None

    def contents(self, e: ET.Element, at: Place) -> None:
        """What ``e`` (a body, the world, a frame or a replicate) holds, read at ``at``:
        geoms go to its link, bodies become links."""
        for c in self.doc.children(e):
            if c.tag == "geom" and at.link is not None:
                self.geom_into(at.link, c, at.cls, at.frame)
            elif c.tag == "body":
                self.body(c, at)
            elif c.tag == "frame":
                self.contents(c, at.within(self.pose(c, "<frame>"), c.get("childclass")))
            elif c.tag == "replicate":
                self.replicate(c, at)
            elif c.tag == "attach":
                self.attach(c, at)
            elif c.tag in UNREAD:
                where = f"body '{at.link.name}'" if at.link is not None else "the world"
                self.model.unread.append(f"{where}: {UNREAD[c.tag]}; not read")

    def pose(self, e: ET.Element, what: str) -> Pose:
        a = dict(e.attrib)
        name = e.get("name")
        label = f"{what} '{name}'" if name else what
        pos = np.array(numbers(a.get("pos"), 3, f"{label} pos", 0.0))
        rot, _ = self.orientation(a, label)
        return rot, pos

    def replicate(self, e: ET.Element, at: Place) -> None:
        """``count`` copies of what ``e`` holds, the i-th moved by i offsets and turned by
        i times ``euler``, its names suffixed by ``sep`` and i padded to the digits of
        ``count`` (MuJoCo's ``xml_native_reader.cc``); an outer replicate's suffix comes
        after an inner one's."""
        value = numbers(e.get("count"), 1, "<replicate> count")[0]
        if value != int(value) or value < 0:
            raise MassPropError(f'<replicate count="{e.get("count")}">: not a whole number')
        count = int(value)
        if self.shared.copies * count > MAX_COPIES:
            raise MassPropError(
                f'<replicate count="{count}"> makes {self.shared.copies * count} copies with the replicates around it, more than the doctor reads ({MAX_COPIES})'
            )
        outer = self.shared.copies
        self.shared.copies = outer * max(count, 1)
        try:
            self._copies(e, at, count)
        finally:
            self.shared.copies = outer

    def _copies(self, e: ET.Element, at: Place, count: int) -> None:
        offset = np.array(numbers(e.get("offset"), 3, "<replicate> offset", 0.0))
        euler = numbers(e.get("euler"), 3, "<replicate> euler", 0.0)
        k = math.pi / 180 if self.comp.degrees else 1.0
        sep = e.get("sep", "")
        digits = len(str(count))
        pos = np.zeros(3)
        for i in range(count):
            angles = (i * euler[0] * k, i * euler[1] * k, i * euler[2] * k)
            rot = euler_matrix(angles, self.comp.eulerseq)
            name = sep + str(i).rjust(digits, "0")
            self.contents(
                e, at.within((rot, pos.copy()), e.get("childclass"), suffix=name + at.suffix)
            )
            pos = pos + rot @ offset

    def attach(self, e: ET.Element, at: Place) -> None:
        """A body (or the world's contents) of a ``<model>`` asset, or of this model,
        placed here with the names prefixed: read with its own file's compiler, classes
        and meshes."""
        there = replace(at, prefix=at.prefix + e.get("prefix", ""))
        asset = e.get("model")
        doc = self.doc
        if asset is not None:
            path = self.assets().get(asset)
            if path is None:
                raise MassPropError(
                    f'<attach model="{asset}">: no <model name="{asset}"> in <asset>'
                )
            if path not in self.shared.docs:
                self.shared.docs[path] = Document.open(path)
            doc = self.shared.docs[path]
        reader = self if doc is self.doc else _Reader(doc, self.model, self.shared)
        reader.count = self.count
        body, frame_name = e.get("body"), e.get("frame")
        worlds = list(doc.find_all(doc.root, "worldbody"))
        if body is None and frame_name is None:
            if asset is None:
                raise MassPropError("<attach> of this model names no body or frame")
            for w in worlds:
                reader.contents(w, replace(there, cls="main"))
        else:
            tag, wanted = ("body", body) if body is not None else ("frame", frame_name)
            found = next(
                (b for w in worlds for b in doc.iter(w, tag) if b.get("name") == wanted), None
            )
            if found is None:
                raise MassPropError(f'<attach {tag}="{wanted}">: no such {tag} in {doc.path}')
            key = (doc.path, id(found))
            if key in self.shared.attaching:
                return  # a body attaching itself: MuJoCo copies it once, without this attach
            self.shared.attaching.add(key)
            try:
                inherited = doc.inherited_class(found)
                if tag == "body":
                    reader.body(found, replace(there, cls=inherited))
                else:
                    pose = reader.pose(found, "<frame>")
                    reader.contents(found, there.within(pose, found.get("childclass", inherited)))
            finally:
                self.shared.attaching.discard(key)
        self.count = reader.count

    def assets(self) -> dict[str, str]:
        """``<model>`` asset name → its file; a model without a name is known by its
        file's ``<mujoco model>``, as MuJoCo knows it."""
        if self._assets is None:
            self._assets = {}
            for asset in self.doc.find_all(self.doc.root, "asset"):
                for m in self.doc.find_all(asset, "model"):
                    path = os.path.join(self.doc.base, m.get("file", ""))
                    name = m.get("name") or Document.open(path).root.get("model", "MuJoCo Model")
                    self._assets[name] = path
        return self._assets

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
            r = _z_to(np.array(numbers(a["zaxis"], 3, f"{what} zaxis")))
            return r, not np.array_equal(r, np.eye(3))
        return np.eye(3), False

    def body(self, e: ET.Element, at: Place) -> None:
        """A ``<body>`` read at ``at``: placed by its frame in the body it is in."""
        self.count += 1
        own = e.get("name")
        name = f"{at.prefix}{own}{at.suffix}" if own else f"body {self.count}"
        cls = e.get("childclass", at.cls)
        link = Link(name, e, None)
        link.file = self.doc.file_of(e) or (
            self.doc.path if self.doc.root is not self.model.root else None
        )
        pose = compose(at.world, compose(at.frame, self.pose(e, f"body '{name}'")))
        link.pose = pose
        kids = list(self.doc.children(e))
        link.moving = any(k.tag in ("joint", "freejoint") for k in kids)
        inertial = next((k for k in kids if k.tag == "inertial"), None)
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
        link.parent_link = at.link.name if at.link is not None else None
        self.model.links.append(link)
        self.contents(e, Place(link, cls, pose, IDENTITY, at.prefix, at.suffix))

    def geom_into(self, link: Link, g: ET.Element, cls: str, frame: Pose) -> None:
        """A geom of ``link``, placed by ``frame``; one that cannot be read is named in
        ``link.unread`` (and its weight is then not known)."""
        try:
            shape = self.geom(g, cls, link.name)
        except NotReadError as err:
            if self._weightless(g, cls):
                link.notes.append(
                    f"geom '{g.get('name', '?')}' not read (it weighs nothing): {err}"
                )
            else:
                link.unread.append(str(err))
            return
        except MassPropError as err:
            # MuJoCo's compiler refuses the model for it, whatever it weighs
            link.refused.append(str(err))
            link.unread.append(str(err))
            return
        if shape is None:
            return
        shape.rotation, shape.translation = compose(frame, (shape.rotation, shape.translation))
        link.shapes.append(shape)

    def _weightless(self, g: ET.Element, cls: str) -> bool:
        """MuJoCo gives the geom no weight: mass or density 0, or a group outside
        ``inertiagrouprange``."""
        try:
            a = self.doc.attrs(g, "geom", cls)
            group = numbers(a.get("group"), 1, "group", 0.0)[0]
            mass = numbers(a["mass"], 1, "mass")[0] if "mass" in a else None
            density = numbers(a.get("density"), 1, "density", 1000.0)[0]
        except MassPropError:
            return False
        lo, hi = self.comp.inertiagrouprange
        return mass == 0 or (mass is None and density == 0) or not lo <= group <= hi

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
        a = self.doc.attrs(g, "geom", cls)
        kind = a.get("type", "sphere")
        what = f"body '{body}' geom '{a.get('name', '?')}'"
        visual = a.get("contype", "1") == "0" and a.get("conaffinity", "1") == "0"
        role = "visual" if visual else "collision"
        density = numbers(a.get("density"), 1, f"{what} density", 1000.0)[0]
        mass = numbers(a["mass"], 1, f"{what} mass")[0] if "mass" in a else None
        group_value = numbers(a.get("group"), 1, f"{what} group", 0.0)[0]
        if group_value != int(group_value) or abs(group_value) > 2**31:
            raise MassPropError(f"{what}: group '{a.get('group')}' is not a whole number")
        group = int(group_value)
        lo, hi = self.comp.inertiagrouprange
        if kind in ("plane", "hfield") or not lo <= group <= hi:
            return None  # MuJoCo gives it no mass
        if kind not in GEOM_TYPES:
            raise MassPropError(f"{what}: geom type '{kind}' is not one MuJoCo knows")
        if kind == "sdf":
            raise NotReadError(
                f'{what}: a type="sdf" geom (a plugin\'s signed distance field) is not read'
            )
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
            if half < 1e-15:
                raise MassPropError(f"{what}: fromto points too close (MuJoCo refuses it)")
            rot = _z_to(axis)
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
                m = self.doc.meshes.get(a.get("mesh", ""))
                if m is None:
                    raise MassPropError(f"{what}: mesh '{a.get('mesh', '')}' is not in <asset>")
                if m.unread is not None:
                    raise NotReadError(f"{what}: {m.unread}")
                shape.mesh = m.path or f'<mesh name="{m.name}"> in the XML'
                shape.arrays = m.arrays
                shape.scale = m.scale
                shape.inertia = m.inertia
        except IndexError:
            raise MassPropError(f"{what}: size '{size}' has too few numbers for a {kind}") from None
        for i, x in enumerate(shape.size):
            if not x > 0:
                raise MassPropError(f"{what}: size {i} must be positive (MuJoCo refuses {x:g})")
        return shape


def _z_to(axis: np.ndarray) -> np.ndarray:
    """A rotation taking +z to ``axis`` (MuJoCo's frame of a ``fromto`` geom)."""
    z = axis / np.linalg.norm(axis)
    cross = np.cross([0.0, 0.0, 1.0], z)
    s, c = float(np.linalg.norm(cross)), float(z[2])
    if s < 1e-15:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    return axis_angle_matrix(cross, math.atan2(s, c))
