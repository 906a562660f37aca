"""Inertials for robot and simulation descriptions: URDF, SDFormat and MJCF.

The core writes them (``massprop::record::robot``), so the Python package, its command
line and the JavaScript page write the same bytes. All three are SI (m, kg, kg·m²) and
store the inertia tensor about the centre of mass, in the axes of an inertial frame
placed at the centre of mass, with the products of inertia as tensor entries:
``ixy = −∫ x y dm`` (see ``docs/conventions.md`` for each format's reference). The link
(body) frame is the mesh frame. Numbers are the shortest text that reads back as the
same float (Python's ``repr``), never a fixed number of places.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Optional, Union

import numpy as np

from .. import _core
from .._core import MassPropError, MassProperties

FORMATS = ("urdf", "sdf", "mjcf")

#: three numbers: a sequence or a (3,) array
Vector = Union[Sequence[float], np.ndarray]

#: The mesh formats each simulator's loader reads (URDF as ROS, Gazebo, PyBullet and
#: Drake read it, SDF as Gazebo, MJCF as MuJoCo).
SIMULATOR_MESHES = dict(_core.simulator_meshes())


def exact_number(x: float) -> str:
    """A float as the shortest text that reads back exactly (no '-0'), as the robot
    files write their numbers."""
    return _core.format_exact(float(x))


def exact_numbers(xs: Vector) -> str:
    """Numbers as a robot file's attribute lists them: exact, separated by spaces."""
    return " ".join(exact_number(x) for x in xs)


def rpy_from_matrix(r: np.ndarray) -> tuple[float, float, float]:
    """URDF/SDF roll, pitch, yaw (fixed axes x, y, z: ``R = Rz(yaw) Ry(pitch) Rx(roll)``)
    of a rotation matrix (the core's, so the WebAssembly page writes the same digits)."""
    return _core.rpy_from_matrix(np.asarray(r, dtype=float).tolist())


def quat_from_matrix(r: np.ndarray) -> tuple[float, float, float, float]:
    """The unit quaternion (w, x, y, z), w ≥ 0, of a rotation matrix (MuJoCo's order)."""
    return _core.quat_from_matrix(np.asarray(r, dtype=float).tolist())


def _element(fmt: str, mass: float, com: Vector, i: np.ndarray, rpy: Vector, indent: str) -> str:
    tensor = np.asarray(i, dtype=float).tolist()
    return _core.inertial_element(
        fmt, float(mass), list(map(float, com)), tensor, list(rpy), indent
    )


def urdf_element(mass: float, com: Vector, i: np.ndarray, rpy: Vector, indent: str = "") -> str:
    """The URDF ``<inertial>`` element of these numbers: ``i`` the tensor in the axes
    ``rpy`` turns the link frame to, about the centre of mass ``com``."""
    return _element("urdf", mass, com, i, rpy, indent)


def sdf_element(mass: float, com: Vector, i: np.ndarray, rpy: Vector, indent: str = "") -> str:
    """The SDFormat ``<inertial>`` element of these numbers (as :func:`urdf_element`)."""
    return _element("sdf", mass, com, i, rpy, indent)


def mjcf_element(mass: float, com: Vector, i: np.ndarray, indent: str = "") -> str:
    """The MJCF ``<inertial>`` element with ``fullinertia="ixx iyy izz ixy ixz iyz"`` (the
    tensor in the body axes)."""
    return _element("mjcf", mass, com, i, (0.0, 0.0, 0.0), indent)


def document(
    p: MassProperties,
    fmt: str,
    mesh_file: Optional[str],
    *,
    link: str = "part",
    frame: str = "mesh",
    collision: str = "mesh",
    full: bool = False,
    keep_path: bool = False,
) -> str:
    """The inertial element, or with ``full`` the whole one-link file, in ``fmt``
    (refusing a tensor simulators reject, with why and what to do); ``keep_path``:
    ``mesh_file`` is written as given (a path relative to the output file), else SDF
    gets an absolute file URI and MJCF an absolute path (URDF keeps it as given)."""
    if fmt not in FORMATS:
        raise MassPropError(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")
    written = mesh_file
    if full and mesh_file and not keep_path and fmt != "urdf" and "://" not in mesh_file:
        # SDF resolves a URI, MuJoCo a path from the model file's folder
        absolute = os.path.abspath(mesh_file)
        written = "file://" + absolute if fmt == "sdf" else absolute
    return _core.robot_document(
        p, fmt, frame=frame, full=full, collision=collision, name=link, mesh_file=written
    )
