"""What a robot-description reader gives: the model's links, each with its authored
inertial (as written and as a simulator reads it) and its geometry, placed in the link
frame. Every length is in metres, every angle in radians, every rotation a matrix whose
columns are the rotated frame's axes in the link frame."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from .rigid import Rigid

#: the kinds of geometry a link may have
SHAPES = ("mesh", "box", "cylinder", "sphere", "capsule", "ellipsoid")


@dataclass
class Authored:
    """An inertial as the model gives it.

    ``rigid`` is what the simulator takes: mass (kg), centre of mass (m, link frame) and
    the tensor about it in the link axes, the inertial frame's rotation applied.
    ``written`` is the tensor as the file writes it, in the inertial frame's axes;
    ``numbers`` the six numbers in the file's order, ``layout`` that order's name
    (``urdf``/``sdf``: ixx ixy ixz iyy iyz izz; ``mjcf-full``: ixx iyy izz ixy ixz iyz;
    ``mjcf-diag``: the three principal moments) and ``rotation`` the inertial frame's
    axes in the link frame."""

    rigid: Rigid
    written: np.ndarray
    numbers: tuple[float, ...]
    layout: str
    rotation: np.ndarray
    #: the file gave the inertial frame a rotation (URDF/SDF rpy, MJCF quat/euler...)
    rotated: bool
    element: Any = None

    @classmethod
    def of(
        cls,
        mass: float,
        com: np.ndarray,
        written: np.ndarray,
        numbers: tuple[float, ...],
        layout: str,
        rotation: np.ndarray,
        rotated: bool,
        element: Any,
        source: str,
    ) -> Authored:
        """The inertial a file writes, with what a simulator takes from it: the tensor
        turned from the inertial frame into the link axes (``R W Rᵀ``)."""
        rigid = Rigid(mass, com, rotation @ written @ rotation.T, None, source)
        return cls(rigid, written, numbers, layout, rotation, rotated, element)


@dataclass
class Shape:
    """A piece of a link's geometry: ``kind`` in :data:`SHAPES`, its sizes (m: ``size``
    full edges of a box, ``radius``, ``length`` along z, ``radii``), or its mesh file and
    per-axis ``scale``; placed by ``rotation`` and ``translation`` in the link frame."""

    kind: str
    role: str  # "collision" or "visual"
    rotation: np.ndarray
    translation: np.ndarray
    size: tuple[float, ...] = ()
    mesh: Optional[str] = None
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    #: the model's own density for it (kg/m³: SDF <density>, MJCF density)
    density: Optional[float] = None
    #: the model's own mass for it (MJCF geom mass)
    mass: Optional[float] = None
    #: MJCF mesh inertia: "exact", "convex", "legacy" or "shell"
    inertia: str = "exact"
    #: a mesh given in the model itself (USD): vertices (n, 3) in metres, faces (m, 3)
    arrays: Optional[tuple[np.ndarray, np.ndarray]] = None


@dataclass
class Link:
    """A link (MJCF: a body). ``moving``: it has a joint (a simulator needs its mass)."""

    name: str
    #: its element (XML formats) or prim path (USD)
    element: Any
    authored: Optional[Authored]
    shapes: list[Shape] = field(default_factory=list)
    moving: bool = True
    #: what the reader noticed (an unusable shape, an inertial computed by the simulator)
    notes: list[str] = field(default_factory=list)
    #: MJCF: MuJoCo computes this body's inertial from its geoms (no <inertial>)
    from_geoms: bool = False
    #: pieces of its geometry that could not be read, each with why: while one remains,
    #: what is computed is not the link's whole geometry, so the link is "unchecked"
    unread: list[str] = field(default_factory=list)
    #: what in it makes the simulator refuse the model (MJCF: a geom MuJoCo's compiler
    #: refuses), each with why
    refused: list[str] = field(default_factory=list)
    #: the link frame in the model's root frame at the zero configuration (rotation,
    #: translation in m); None when the reader cannot place it
    pose: Optional[tuple[np.ndarray, np.ndarray]] = None
    #: URDF: how the link hangs from its parent: "root" (no parent joint), "lumped" (a
    #: fixed joint the URDF→SDF conversion reduces, merging the link into its parent) or
    #: "joint" (any other); None for the other formats
    parent: Optional[str] = None
    #: the link it hangs from (URDF: its parent joint's parent; MJCF: the enclosing
    #: body); None for a root or when the reader does not know
    parent_link: Optional[str] = None
    #: URDF: the type of the joint it is the child of (None for a root)
    joint_type: Optional[str] = None
    #: URDF: links with mass merged into it by reduced fixed joints (the conversion then
    #: gives a massless link their mass)
    merged_mass: bool = False
    #: the file its inertial is written in, when not the model's own (an MJCF <include>
    #: or <attach>): --fix edits only the model's own text
    file: Optional[str] = None


@dataclass
class Model:
    """A parsed model: ``kind`` is ``urdf``, ``sdf``, ``mjcf`` or ``usd``."""

    path: str
    kind: str
    text: str
    #: the XML root (USD: None, the stage is in ``stage``)
    root: Any
    links: list[Link]
    #: where mesh files are (``package://NAME`` → folder)
    packages: dict[str, str] = field(default_factory=dict)
    #: the opened USD stage
    stage: Any = None
    #: what the simulator creates that the reader did not read (a body, a plugin), each
    #: with why: while one remains the model is not fully checked
    unread: list[str] = field(default_factory=list)
    #: MJCF: the <compiler> settings (:class:`.mjcf_doc.Compiler`)
    compiler: Any = None
    #: MJCF <compiler settotalmass>: MuJoCo scales every body to this total (kg); None
    #: when not set
    total_mass: Optional[float] = None


#: a placement: rotation (columns: the placed frame's axes), translation (m)
Pose = tuple[np.ndarray, np.ndarray]
IDENTITY: Pose = (np.eye(3), np.zeros(3))


def compose(a: Pose, b: Pose) -> Pose:
    """``b`` placed in ``a``: the pose of a frame given in ``a``'s frame."""
    return a[0] @ b[0], a[0] @ b[1] + a[1]


def relative(base: Pose, other: Pose) -> Pose:
    """``other``'s pose in ``base``'s frame, both given in one frame."""
    return base[0].T @ other[0], base[0].T @ (other[1] - base[1])


def rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    """``Rz(y) Ry(p) Rx(r)``: URDF and SDFormat's fixed-axis roll, pitch, yaw."""
    out: np.ndarray = _rz(y) @ _ry(p) @ _rx(r)
    return out


def quat_matrix(w: float, x: float, y: float, z: float) -> np.ndarray:
    """The rotation of a quaternion (w, x, y, z), normalised first (as MuJoCo does)."""
    n = math.sqrt(w * w + x * x + y * y + z * z)
    if n == 0:
        raise ValueError("a zero quaternion")
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def axis_angle_matrix(axis: np.ndarray, angle: float) -> np.ndarray:
    """The rotation by ``angle`` (rad) about ``axis`` (any length but zero)."""
    a = np.asarray(axis, dtype=float)
    n = float(np.linalg.norm(a))
    if n == 0:
        raise ValueError("a zero rotation axis")
    x, y, z = a / n
    c, s = math.cos(angle), math.sin(angle)
    t = 1 - c
    return np.array(
        [
            [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
        ]
    )


def euler_matrix(angles: tuple[float, float, float], seq: str) -> np.ndarray:
    """MuJoCo's ``euler`` with ``<compiler eulerseq>``: lower-case axes rotate with the
    frame (intrinsic, multiplied on the right), upper-case stay fixed (on the left)."""
    out = np.eye(3)
    for a, axis in zip(angles, seq, strict=True):
        r = {"x": _rx, "y": _ry, "z": _rz}[axis.lower()](a)
        out = out @ r if axis.islower() else r @ out
    return out


def _rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def numbers(
    text: Optional[str], n: int, what: str, default: Optional[float] = None
) -> tuple[float, ...]:
    """``n`` finite numbers from an attribute or element text (``default`` when absent)."""
    from .._core import MassPropError

    if text is None or text.strip() == "":
        if default is None:
            raise MassPropError(f"{what} is missing")
        return (default,) * n
    try:
        values = tuple(float(x) for x in text.split())
    except ValueError:
        raise MassPropError(f"{what} '{text.strip()}' is not {n} numbers") from None
    if len(values) != n or not all(math.isfinite(v) for v in values):
        raise MassPropError(f"{what} '{text.strip()}' is not {n} finite numbers")
    return values


def tensor(ixx: float, ixy: float, ixz: float, iyy: float, iyz: float, izz: float) -> np.ndarray:
    """The symmetric tensor of its six entries."""
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]], dtype=float)
