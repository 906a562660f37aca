"""An MJCF document as MuJoCo assembles it before reading it: ``<include>`` files put in
place of their element (relative to the main file's folder; each file at most once), the
``<compiler>`` settings that change what the numbers mean, the ``<default>`` classes and
the ``<asset>`` meshes. Every element keeps its identity, so the writer can still find the
main file's own elements in its text; an included element knows the file it came from."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Optional

import numpy as np

from .._core import MassPropError
from .model import numbers
from .xmlfile import read_xml

Defaults = dict[str, dict[str, dict[str, str]]]


@dataclass
class Compiler:
    """``<compiler>``'s settings that change what the numbers mean."""

    degrees: bool = True
    eulerseq: str = "xyz"
    meshdir: str = ""
    #: the mesh and texture folders as the compilers write them, in order (relative to
    #: the model's folder, or absolute): what a copy written elsewhere must name
    folders: tuple[str, str] = ("", "")
    inertiafromgeom: str = "auto"
    #: geoms whose group is outside it weigh nothing
    inertiagrouprange: tuple[int, int] = (0, 5)
    #: every body scaled so that the masses sum to it (kg); 0: not set
    settotalmass: float = 0.0
    balanceinertia: bool = False
    boundmass: float = 0.0
    boundinertia: float = 0.0


class Document:
    """``path``'s MJCF, its includes followed."""

    def __init__(self, path: str, root: ET.Element) -> None:
        if root.tag != "mujoco":
            raise MassPropError(f"{path}: the root element is <{root.tag}>, not <mujoco>")
        self.path, self.root = path, root
        self.base = os.path.dirname(os.path.abspath(path))
        #: id(element) → the included file it was written in
        self.origin: dict[int, str] = {}
        self._included: dict[int, list[ET.Element]] = {}
        # the parsed roots are kept so that the ids of their elements stay theirs
        self._roots: list[ET.Element] = []
        self._seen: set[str] = set()
        self._parents: Optional[dict[int, ET.Element]] = None
        self.compiler = self._compiler()
        self.defaults = self._defaults()
        self.meshes = self._meshes()

    @classmethod
    def open(cls, path: str) -> Document:
        """The MJCF file at ``path`` (an ``<attach>``'s model asset)."""
        return cls(path, read_xml(path, path)[1])

    def children(self, e: ET.Element) -> Iterator[ET.Element]:
        """``e``'s child elements, each ``<include>`` replaced by the included ones."""
        for c in e:
            if c.tag == "include":
                yield from self._include(c)
            else:
                yield c

    def find_all(self, e: ET.Element, tag: str) -> Iterator[ET.Element]:
        """``e``'s children named ``tag``, includes followed."""
        return (c for c in self.children(e) if c.tag == tag)

    def iter(self, e: ET.Element, tag: str) -> Iterator[ET.Element]:
        """Every descendant of ``e`` named ``tag``, in document order, includes followed."""
        for c in self.children(e):
            if c.tag == tag:
                yield c
            yield from self.iter(c, tag)

    def inherited_class(self, e: ET.Element) -> str:
        """The class ``e``'s enclosing bodies, frames and replicates give it (their
        nearest ``childclass``), as when it is read in place: "main" when none."""
        if self._parents is None:
            self._parents = {}
            self._index(self.root)
        cur = self._parents.get(id(e))
        while cur is not None:
            if cur.get("childclass"):
                return cur.get("childclass", "main")
            cur = self._parents.get(id(cur))
        return "main"

    def _index(self, e: ET.Element) -> None:
        assert self._parents is not None
        for c in self.children(e):
            self._parents[id(c)] = e
            self._index(c)

    def file_of(self, e: ET.Element) -> Optional[str]:
        """The included file ``e`` was written in; None: the document's own file."""
        return self.origin.get(id(e))

    def _include(self, inc: ET.Element) -> Iterator[ET.Element]:
        key = id(inc)
        if key not in self._included:
            self._included[key] = self._read_include(inc)
        for c in self._included[key]:
            if c.tag == "include":
                yield from self._include(c)
            else:
                yield c

    def _read_include(self, inc: ET.Element) -> list[ET.Element]:
        file = inc.get("file")
        if not file:
            raise MassPropError("an <include> has no file")
        path = os.path.normpath(os.path.join(self.base, file))
        including = self.origin.get(id(inc))
        if not os.path.exists(path) and including is not None:
            # MuJoCo looks beside the including file too
            beside = os.path.normpath(os.path.join(os.path.dirname(including), file))
            if os.path.exists(beside):
                path = beside
        if path in self._seen:
            raise MassPropError(
                f'<include file="{file}">: the file is included twice (MuJoCo includes a file at most once)'
            )
        self._seen.add(path)
        root = read_xml(path, f'<include file="{file}">')[1]
        self._roots.append(root)
        for el in root.iter():
            self.origin[id(el)] = path
        return list(root)

    def _compiler(self) -> Compiler:
        c = Compiler()
        for e in self.iter(self.root, "compiler"):
            if e.get("angle"):
                c.degrees = e.get("angle") != "radian"
            c.eulerseq = e.get("eulerseq", c.eulerseq)
            if len(c.eulerseq) != 3 or not set(c.eulerseq) <= set("xyzXYZ"):
                raise MassPropError(
                    f"<compiler eulerseq={c.eulerseq!r}>: expected three of x, y, z "
                    "(lower case rotating with the frame, upper case fixed), as MuJoCo does"
                )
            folder = e.get("meshdir") or e.get("assetdir")
            if folder is not None:
                c.meshdir = folder
            mesh, texture = c.folders
            if "assetdir" in e.attrib:
                mesh = texture = e.get("assetdir", "")
            c.folders = (e.get("meshdir", mesh), e.get("texturedir", texture))
            c.inertiafromgeom = e.get("inertiafromgeom", c.inertiafromgeom)
            if e.get("inertiagrouprange"):
                lo, hi = numbers(e.get("inertiagrouprange"), 2, "<compiler inertiagrouprange>")
                c.inertiagrouprange = (int(lo), int(hi))
            c.settotalmass = _number(e, "settotalmass", c.settotalmass)
            c.boundmass = _number(e, "boundmass", c.boundmass)
            c.boundinertia = _number(e, "boundinertia", c.boundinertia)
            if e.get("balanceinertia"):
                c.balanceinertia = e.get("balanceinertia") == "true"
        c.meshdir = os.path.join(self.base, c.meshdir)
        return c

    def _defaults(self) -> Defaults:
        """Class → element kind → attributes, each class's inherited from its parents'."""
        out: Defaults = {"main": {}}

        def walk(e: ET.Element, inherited: dict[str, dict[str, str]]) -> None:
            name = e.get("class", "main")
            own = {k: dict(v) for k, v in inherited.items()}
            kids = list(self.children(e))
            for child in kids:
                if child.tag != "default":
                    own.setdefault(child.tag, {}).update(child.attrib)
            out[name] = own
            for child in kids:
                if child.tag == "default":
                    walk(child, own)

        for top in self.find_all(self.root, "default"):
            walk(top, {})
        return out

    def attrs(self, e: ET.Element, kind: str, cls: str) -> dict[str, str]:
        """``e``'s attributes over its class's defaults for ``kind``."""
        chosen = e.get("class", cls)
        if chosen not in self.defaults:
            raise MassPropError(f"<{kind}> uses class '{chosen}', which no <default> defines")
        merged = dict(self.defaults[chosen].get(kind, {}))
        merged.update(e.attrib)
        return merged

    def _meshes(self) -> dict[str, Mesh]:
        out: dict[str, Mesh] = {}
        for asset in self.find_all(self.root, "asset"):
            for m in self.find_all(asset, "mesh"):
                mesh = self._mesh(self.attrs(m, "mesh", "main"))
                out[mesh.name] = mesh
        return out

    def _mesh(self, a: dict[str, str]) -> Mesh:
        file = a.get("file")
        name = a.get("name") or (os.path.splitext(os.path.basename(file))[0] if file else "")
        what = f"mesh '{name}'"
        scale = numbers(a.get("scale"), 3, f"{what} scale", 1.0)
        mesh = Mesh(name, a.get("inertia", "legacy"), (scale[0], scale[1], scale[2]))
        if file:
            mesh.path = os.path.join(self.compiler.meshdir, file)
        elif a.get("vertex"):
            try:
                mesh.arrays = _inline(a, what)
            except MassPropError as err:
                mesh.unread = str(err)
        elif a.get("builtin"):
            mesh.unread = f'{what} is MuJoCo\'s built-in "{a["builtin"]}" mesh, which massprop does not generate'
        else:
            mesh.unread = f"{what} has neither file nor vertex (a plugin's mesh?)"
        return mesh


@dataclass
class Mesh:
    """A ``<mesh>`` asset: a file, or vertices (and faces) written in the XML."""

    name: str
    inertia: str
    scale: tuple[float, float, float]
    path: Optional[str] = None
    #: vertices (n, 3) and faces (m, 3) written in the XML; faces empty: MuJoCo takes
    #: the convex hull of the vertices
    arrays: Optional[tuple[np.ndarray, np.ndarray]] = None
    #: why it cannot be read (a built-in mesh)
    unread: Optional[str] = None


def _inline(a: dict[str, str], what: str) -> tuple[np.ndarray, np.ndarray]:
    """The vertices and faces of a mesh written in the XML (``vertex``, ``face``)."""
    v = a["vertex"].split()
    f = a.get("face", "").split()
    try:
        vertices = np.array([float(x) for x in v]).reshape(-1, 3)
        faces = np.array([int(x) for x in f], dtype=np.int64).reshape(-1, 3)
    except ValueError:
        raise MassPropError(
            f"{what}: vertex needs 3 numbers per vertex and face 3 indices per face"
        ) from None
    if not np.all(np.isfinite(vertices)):
        raise MassPropError(f"{what}: a vertex is not finite")
    if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
        raise MassPropError(
            f"{what}: a face index is out of range (it has {len(vertices)} vertices)"
        )
    if not faces.size:
        return _hull(vertices, what)
    return vertices, faces


def _hull(vertices: np.ndarray, what: str) -> tuple[np.ndarray, np.ndarray]:
    """A mesh without faces is the convex hull of its vertices (MuJoCo's rule)."""
    from .. import _core

    n = len(vertices)
    if n < 4:
        raise MassPropError(f"{what}: {n} vertices and no faces: no solid")
    # the hull is of the vertices some face uses: a strip of faces uses every one
    k = np.arange(n, dtype=np.uint32)
    strip = np.stack([k, (k + 1) % n, (k + 2) % n], axis=1)
    try:
        v, f = _core.convex_hull(vertices, strip)
    except _core.MassPropError as err:
        raise MassPropError(f"{what}: the convex hull of its vertices: {err}") from None
    return np.asarray(v), np.asarray(f, dtype=np.int64)


def _number(e: ET.Element, key: str, default: float) -> float:
    return numbers(e.get(key), 1, f"<compiler {key}>", default)[0]
