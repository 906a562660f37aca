"""What PyBullet loads for a URDF link (``getDynamicsInfo`` after ``loadURDF``), modelled
from Bullet's sources (bullet3 at pybullet 3.2.7's build: ``UrdfParser.cpp``,
``BulletUrdfImporter.cpp`` ``getMassAndInertia``/``convertURDFToCollisionShape``,
``URDF2Bullet.cpp``, ``btCompoundShape``, ``btPolyhedralConvexShape``,
``btConvexHullComputer``) and checked against the installed PyBullet.

- The mass is the file's (no ``<inertial>``: 1, and 0 for a link named ``world``).
- With ``URDF_USE_INERTIA_FROM_FILE`` the tensor is the file's, in the inertial frame;
  one whose principal moments break the triangle inequality (or are negative) becomes 0.
- Without it (the default) the collision shapes decide: one shape exactly at the
  inertial frame gives its own inertia (a sphere or a box exactly; a capsule the box
  around it; a cylinder, a convex hull of 64 points, and a mesh, the hull of its
  vertices, the box of their bounds grown by three collision margins of 1 mm); any other
  case the solid box of the union of the shapes' bounds in the inertial frame, grown by
  one margin. Mesh vertices are float32; an STL's hull vertices are snapped to Bullet's
  hull-computer grid (a 1/10216 of the extent per axis) first. (Some STL meshes keep
  their points unsnapped in PyBullet, for a reason not found: on public robots, 34 of
  3011 links differ by up to 3e-4 of the tensor.)
- ``<contact><inertia_scaling value>`` scales the tensor.
COLLADA and other mesh formats are not modelled (said as not known)."""

from __future__ import annotations

import os
from typing import Optional

import numpy as np

from .._core import MassPropError
from .model import Link, Shape
from .rigid import Rigid

#: gUrdfDefaultCollisionMargin (m)
MARGIN = 0.001
#: btConvexHullComputer's grid: the extent over this many steps per axis
GRID = 10216.0
#: Bullet's 1/12 as the float it writes for hulls and capsules
TWELFTH = 0.08333333


def loaded(link: Link, from_file: bool) -> tuple[Optional[Rigid], str]:
    """PyBullet's inertial of ``link`` in the link frame (None with why when not known);
    ``from_file``: loaded with ``URDF_USE_INERTIA_FROM_FILE``."""
    a = link.authored
    if a is None:
        mass = 0.0 if link.name == "world" else 1.0
        rot, com = np.eye(3), np.zeros(3)
        file_tensor = np.eye(3) * mass
        why = "no <inertial>: " + (
            "mass 0 (world)" if mass == 0 else "mass 1, inertia diag(1, 1, 1)"
        )
    else:
        mass, rot, com, file_tensor = a.rigid.mass, a.rotation, a.rigid.com, a.written
        why = "its <inertial>"
    if from_file:
        d, axes = _diagonalised(file_tensor)
        x, y, z = d
        if x < 0 or y < 0 or z < 0 or x > y + z or y > x + z or z > x + y:
            tensor = np.zeros((3, 3))
            why += ": a bad tensor, set to zero"
        else:
            tensor = axes @ np.diag(d) @ axes.T
    elif mass == 0:
        tensor = np.zeros((3, 3))
    elif link.unread:
        return None, "not known: " + "; ".join(link.unread)
    else:
        try:
            tensor = np.diag(_from_shapes(link, rot, com, mass))
        except MassPropError as err:
            return None, f"not known: {err}"
        why += ", the tensor from the collision shapes' bounds"
    k = _scaling(link)
    if mass and k != 1.0:
        tensor = tensor * k
        why += f", scaled by inertia_scaling {k:g}"
    return Rigid(mass, np.asarray(com, dtype=float), rot @ tensor @ rot.T, None, "PyBullet"), why


def _diagonalised(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The diagonal and axes Bullet keeps of a tensor (``btMatrix3x3::diagonalize``:
    Jacobi rotations until the largest off-diagonal entry is below 1e-6 of the trace of
    magnitudes, then one more; 30 at most); a diagonal tensor is kept as it is."""
    m = np.array(t, dtype=float)
    axes = np.eye(3)
    if not (m[0, 1] or m[0, 2] or m[1, 2]):
        return np.diag(m).copy(), axes
    eps = float(np.finfo(np.float64).eps)
    step = 30
    while step > 0:
        p, q, r = 0, 1, 2
        largest = abs(m[0, 1])
        if abs(m[0, 2]) > largest:
            q, r, largest = 2, 1, abs(m[0, 2])
        if abs(m[1, 2]) > largest:
            p, q, r, largest = 1, 2, 0, abs(m[1, 2])
        limit = 1e-6 * (abs(m[0, 0]) + abs(m[1, 1]) + abs(m[2, 2]))
        if largest <= limit:
            if largest <= eps * limit:
                break
            step = 1
        mpq = m[p, q]
        theta = (m[q, q] - m[p, p]) / (2 * mpq)
        theta2 = theta * theta
        if theta2 * theta2 < 10 / eps:
            k = (
                1 / (theta + np.sqrt(1 + theta2))
                if theta >= 0
                else 1 / (theta - np.sqrt(1 + theta2))
            )
            cos = 1 / np.sqrt(1 + k * k)
        else:
            k = 1 / (theta * (2 + 0.5 / theta2))
            cos = 1 - 0.5 * k * k
        sin = cos * k
        m[p, q] = m[q, p] = 0.0
        m[p, p] -= k * mpq
        m[q, q] += k * mpq
        mrp, mrq = m[r, p], m[r, q]
        m[r, p] = m[p, r] = cos * mrp - sin * mrq
        m[r, q] = m[q, r] = cos * mrq + sin * mrp
        cp, cq = axes[:, p].copy(), axes[:, q].copy()
        axes[:, p] = cos * cp - sin * cq
        axes[:, q] = cos * cq + sin * cp
        step -= 1
    return np.diag(m).copy(), axes


def _scaling(link: Link) -> float:
    e = link.element
    s = e.find("contact/inertia_scaling") if e is not None and hasattr(e, "find") else None
    try:
        return float(s.get("value")) if s is not None and s.get("value") is not None else 1.0
    except ValueError:
        return 1.0


def _from_shapes(link: Link, rot: np.ndarray, com: np.ndarray, mass: float) -> np.ndarray:
    """The diagonal Bullet gives ``mass`` from the link's collision shapes, in the
    inertial frame (rotation ``rot``, origin ``com`` in the link frame)."""
    children = []
    for s in link.shapes:
        if s.role != "collision":
            continue
        r = rot.T @ s.rotation
        t = rot.T @ (s.translation - com)
        children.append((r, t, _Bounds.of(s)))
    if len(children) == 1:
        r, t, b = children[0]
        if np.array_equal(r, np.eye(3)) and not np.any(t):
            return b.inertia(mass)
    if children:
        lows, highs = zip(*(b.placed(r, t) for r, t, b in children), strict=True)
        half = (np.max(highs, axis=0) - np.min(lows, axis=0)) / 2
    else:
        half = np.zeros(3)
    return _box(2 * (half + MARGIN), mass / 12.0)


def _box(sides: np.ndarray, k: float) -> np.ndarray:
    """``k`` (mass over 12) times the box's sums of squared sides."""
    x, y, z = (float(s) ** 2 for s in sides)
    return np.array([k * (y + z), k * (x + z), k * (x + y)])


class _Bounds:
    """A Bullet collision shape as its bounds and its own inertia."""

    def __init__(self, kind: str, half: np.ndarray, centre: Optional[np.ndarray] = None) -> None:
        self.kind, self.half = kind, half
        self.centre = np.zeros(3) if centre is None else centre

    @classmethod
    def of(cls, s: Shape) -> _Bounds:
        if s.kind == "box":
            return cls("box", np.asarray(s.size, dtype=float) / 2)
        if s.kind == "sphere":
            return cls("sphere", np.full(3, float(s.size[0])))
        if s.kind == "capsule":
            r, length = s.size
            return cls("capsule", np.array([r, r, r + length / 2]))
        if s.kind == "cylinder":
            return cls._hull(_cylinder_points(*s.size), snapped=False)
        if s.kind == "mesh":
            return cls._mesh(s)
        raise MassPropError(f"a <{s.kind}> collision is not modelled for PyBullet")

    @classmethod
    def _mesh(cls, s: Shape) -> _Bounds:
        from .._mesh import load

        path = s.mesh or ""
        ext = os.path.splitext(path)[1].lower()
        if ext not in (".stl", ".obj"):
            raise MassPropError(
                f"{os.path.basename(path)}: PyBullet's reading of {ext} meshes is not modelled"
            )
        try:
            mesh = load(path)
        except (MassPropError, OSError) as err:
            raise MassPropError(f"{os.path.basename(path)}: {err}") from None
        # the vertices the faces use, as float32, then scaled
        used = mesh.vertices[np.unique(mesh.faces)]
        points = used.astype(np.float32).astype(np.float64) * np.asarray(s.scale, dtype=float)
        if ext == ".stl":
            # the hull computer snaps the points to its grid (a few meshes keep their
            # points as they are: a detail not modelled, up to 3e-4 of the tensor)
            return cls._hull(_snapped(points), snapped=True)
        # an OBJ is a compound of hulls: their bounds are the points' grown by two margins
        low, high = points.min(axis=0) - 2 * MARGIN, points.max(axis=0) + 2 * MARGIN
        return cls("compound", (high - low) / 2, (high + low) / 2)

    @classmethod
    def _hull(cls, points: np.ndarray, snapped: bool) -> _Bounds:
        del snapped  # the points are as Bullet keeps them already
        low, high = points.min(axis=0) - MARGIN, points.max(axis=0) + MARGIN
        return cls("hull", (high - low) / 2, (high + low) / 2)

    def placed(self, r: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The bounds in the inertial frame when the shape is at (r, t) in it (a
        sphere's are its centre ± its radius, however turned)."""
        grow = MARGIN if self.kind in ("hull", "compound") else 0.0
        centre = r @ self.centre + t
        extent = self.half if self.kind == "sphere" else np.abs(r) @ (self.half + grow)
        return centre - extent, centre + extent

    def inertia(self, mass: float) -> np.ndarray:
        """The shape's own calculateLocalInertia."""
        if self.kind == "sphere":
            return np.full(3, 0.4 * mass * self.half[0] ** 2)
        if self.kind == "box":
            return _box(2 * self.half, mass / 12.0)
        if self.kind == "capsule":
            return _box(2 * self.half, mass * TWELFTH)
        if self.kind == "hull":
            return _box(2 * (self.half + 2 * MARGIN), mass * TWELFTH)
        return _box(2 * (self.half + MARGIN), mass / 12.0)


def _cylinder_points(radius: float, length: float) -> np.ndarray:
    """The 64 points of Bullet's convex-hull cylinder (32 around, at ±length/2)."""
    i = np.arange(32, dtype=np.float32)
    angle = 2 * np.pi * (i / np.float32(32)).astype(np.float64)
    ring = np.stack([radius * np.sin(angle), radius * np.cos(angle)], axis=1)
    top = np.column_stack([ring, np.full(32, length / 2)])
    bottom = np.column_stack([ring, np.full(32, -length / 2)])
    return np.vstack([top, bottom])


def _snapped(points: np.ndarray) -> np.ndarray:
    """The points as btConvexHullComputer returns them: on a grid of the extent over
    GRID per axis around the bounds' centre (truncated towards it), the grid's sign set
    by the axes' order of extent."""
    low, high = points.min(axis=0), points.max(axis=0)
    size = high - low
    big, small = _max_axis(size), _min_axis(size)
    if small == big:
        small = (big + 1) % 3
    mid = 3 - big - small
    step = size / GRID
    if (mid + 1) % 3 != big:
        step = -step
    inverse = np.divide(1.0, step, out=np.zeros(3), where=step != 0)
    centre = (low + high) * 0.5
    out: np.ndarray = np.trunc((points - centre) * inverse) * step + centre
    return out


def _max_axis(v: np.ndarray) -> int:
    if v[0] < v[1]:
        return 2 if v[1] < v[2] else 1
    return 2 if v[0] < v[2] else 0


def _min_axis(v: np.ndarray) -> int:
    if v[0] < v[1]:
        return 0 if v[0] < v[2] else 2
    return 1 if v[1] < v[2] else 2
