"""Inertials for robot and simulation descriptions: URDF, SDFormat and MJCF.

All three are SI (m, kg, kg·m²) and store the inertia tensor about the centre of mass,
in the axes of an inertial frame placed at the centre of mass, with the products of
inertia as tensor entries: ``ixy = −∫ x y dm`` (see ``docs/conventions.md`` for each
format's reference). The link (body) frame is the mesh frame.

Numbers are written with Python's ``repr`` (the shortest string that reads back as the
same float), never to a fixed number of places.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Optional, Union

import numpy as np

from . import _core
from ._core import MassPropError, MassProperties
from ._units import metres_per_input_unit


def quoteattr(value: str) -> str:
    """``xml.sax.saxutils.quoteattr``, imported on first use: that module pulls in
    ``urllib.request``, about 20 ms of the CLI's start-up."""
    from xml.sax.saxutils import quoteattr as quote

    return quote(value)


FORMATS = ("urdf", "sdf", "mjcf")

#: three numbers: a sequence or a (3,) array
Vector = Union[Sequence[float], np.ndarray]
FRAMES = ("mesh", "principal")


def _n(x: float) -> str:
    """A float as the shortest text that reads back exactly (no '-0')."""
    x = float(x)
    return repr(0.0 if x == 0 else x)


def _join(xs) -> str:  # type: ignore[no-untyped-def]
    return " ".join(_n(x) for x in xs)


def rpy_from_matrix(r: np.ndarray) -> tuple[float, float, float]:
    """URDF/SDF roll, pitch, yaw (fixed axes x, y, z: ``R = Rz(yaw) Ry(pitch) Rx(roll)``)
    of a rotation matrix (the core's, so the WebAssembly page writes the same digits)."""
    return _core.rpy_from_matrix(np.asarray(r, dtype=float).tolist())


def quat_from_matrix(r: np.ndarray) -> tuple[float, float, float, float]:
    """The unit quaternion (w, x, y, z), w ≥ 0, of a rotation matrix (MuJoCo's order)."""
    return _core.quat_from_matrix(np.asarray(r, dtype=float).tolist())


def require_valid(p: MassProperties) -> None:
    """Refuses a tensor simulators reject, saying why and what to do."""
    if p.positive_definite and p.triangle_inequality:
        return
    broken = (
        "is not positive definite" if not p.positive_definite else "breaks the triangle inequality"
    )
    raise MassPropError(
        f"refusing to write an inertia that {broken} (principal moments "
        f"{', '.join(_n(x) for x in p.principal_moments)}): simulators reject it. It "
        "usually comes from an open, self-intersecting or inside-out mesh; check the mesh "
        "(massprop check), close its holes (--close-holes) or use --hull"
    )


def _frame(p: MassProperties, frame: str) -> tuple[np.ndarray, tuple[float, float, float]]:
    """The inertia tensor to write and the inertial frame's rpy."""
    if frame not in FRAMES:
        raise MassPropError(f"frame must be 'mesh' or 'principal', got {frame!r}")
    if frame == "mesh":
        return p.inertia, (0.0, 0.0, 0.0)
    return np.diag(p.principal_moments), rpy_from_matrix(p.principal_axes)


def _unit_note(p: MassProperties) -> str:
    if p.unit is None:
        return (
            "<!-- massprop: no length unit was given, so the mesh units are taken as metres "
            "and the density as kg/m^3; pass --unit (unit=) if they are not -->\n"
        )
    return ""


def _parts_note(p: MassProperties) -> str:
    """An XML comment listing an assembly's parts (one link, one inertial for them all)."""
    rows = p._parts
    if not rows:
        return ""
    lines = [f"massprop: one inertial for {len(rows)} parts (SI when a unit was given):"]
    for name, faces, _, _, _, material, q, error, _ in rows:
        what = f"{name} ({faces} faces" + (f", {material})" if material else ")")
        if q is None:
            lines.append(f"  {what}: not integrated: {error}")
        else:
            com = " ".join(f"{x:.9g}" for x in q.center_of_mass)
            lines.append(
                f"  {what}: density {q.density:.9g}, mass {q.mass:.9g}, centre of mass {com}"
            )
    # "--" may not appear inside an XML comment
    body = "\n".join(line.replace("--", "- -") for line in lines)
    return f"<!-- {body} -->\n"


def _notes(p: MassProperties) -> str:
    return _unit_note(p) + _parts_note(p)


def urdf_element(mass: float, com: Vector, i: np.ndarray, rpy: Vector, indent: str = "") -> str:
    """The URDF ``<inertial>`` element of these numbers: ``i`` the tensor in the axes
    ``rpy`` turns the link frame to, about the centre of mass ``com``."""
    return (
        f"{indent}<inertial>\n"
        f'{indent}  <origin xyz="{_join(com)}" rpy="{_join(rpy)}"/>\n'
        f'{indent}  <mass value="{_n(mass)}"/>\n'
        f'{indent}  <inertia ixx="{_n(i[0, 0])}" ixy="{_n(i[0, 1])}" ixz="{_n(i[0, 2])}" '
        f'iyy="{_n(i[1, 1])}" iyz="{_n(i[1, 2])}" izz="{_n(i[2, 2])}"/>\n'
        f"{indent}</inertial>"
    )


def sdf_element(mass: float, com: Vector, i: np.ndarray, rpy: Vector, indent: str = "") -> str:
    """The SDFormat ``<inertial>`` element of these numbers (as :func:`urdf_element`)."""
    rows = [
        ("ixx", i[0, 0]),
        ("ixy", i[0, 1]),
        ("ixz", i[0, 2]),
        ("iyy", i[1, 1]),
        ("iyz", i[1, 2]),
        ("izz", i[2, 2]),
    ]
    body = "\n".join(f"{indent}    <{k}>{_n(v)}</{k}>" for k, v in rows)
    return (
        f"{indent}<inertial>\n"
        f"{indent}  <pose>{_join(com)} {_join(rpy)}</pose>\n"
        f"{indent}  <mass>{_n(mass)}</mass>\n"
        f"{indent}  <inertia>\n{body}\n{indent}  </inertia>\n"
        f"{indent}</inertial>"
    )


def mjcf_element(mass: float, com: Vector, i: np.ndarray, indent: str = "") -> str:
    """The MJCF ``<inertial>`` element with ``fullinertia="ixx iyy izz ixy ixz iyz"`` (the
    tensor in the body axes)."""
    full = _join([i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2]])
    return f'{indent}<inertial pos="{_join(com)}" mass="{_n(mass)}" fullinertia="{full}"/>'


def urdf_inertial(p: MassProperties, frame: str = "mesh", indent: str = "") -> str:
    """The URDF ``<inertial>`` element (http://wiki.ros.org/urdf/XML/link)."""
    require_valid(p)
    i, rpy = _frame(p, frame)
    return urdf_element(p.mass, p.center_of_mass, i, rpy, indent)


def sdf_inertial(p: MassProperties, frame: str = "mesh", indent: str = "") -> str:
    """The SDFormat ``<inertial>`` element (http://sdformat.org/spec?elem=link)."""
    require_valid(p)
    i, rpy = _frame(p, frame)
    return sdf_element(p.mass, p.center_of_mass, i, rpy, indent)


def mjcf_inertial(p: MassProperties, principal: bool = False, indent: str = "") -> str:
    """The MJCF ``<inertial>`` element (https://mujoco.readthedocs.io, XML reference,
    body/inertial): ``fullinertia="ixx iyy izz ixy ixz iyz"``, or with ``principal`` the
    principal frame's ``quat`` (w x y z) and ``diaginertia``."""
    require_valid(p)
    if principal:
        q = quat_from_matrix(p.principal_axes)
        return (
            f'{indent}<inertial pos="{_join(p.center_of_mass)}" quat="{_join(q)}" '
            f'mass="{_n(p.mass)}" diaginertia="{_join(p.principal_moments)}"/>'
        )
    return mjcf_element(p.mass, p.center_of_mass, p.inertia, indent)


def _collision_primitive(p: MassProperties, shape: str):  # type: ignore[no-untyped-def]
    from ._primitives import equivalent_box, equivalent_ellipsoid

    if shape == "box":
        return equivalent_box(p, match="mass")
    return equivalent_ellipsoid(p, match="mass")


def _box_collision(p: MassProperties) -> tuple[str, str, str]:
    """The equivalent box (same mass and principal moments) as URDF/SDF text: its
    centre, its rpy and its size."""
    b = _collision_primitive(p, "box")
    return _join(b.center), _join(rpy_from_matrix(b.rotation)), _join(b.size)


def _scale(p: MassProperties) -> str:
    s = metres_per_input_unit(p)
    return _join([s, s, s])


def urdf_document(
    p: MassProperties,
    mesh_file: str,
    link: str = "part",
    frame: str = "mesh",
    collision: str = "mesh",
) -> str:
    """A robot with one link using the mesh as visual and collision geometry (or the
    equivalent box as the cheap collision shape, with the same inertia)."""
    if collision not in ("mesh", "box"):
        raise MassPropError(f"URDF collision must be 'mesh' or 'box', got {collision!r}")
    mesh = f'<mesh filename={quoteattr(mesh_file)} scale="{_scale(p)}"/>'
    if collision == "mesh":
        coll = f"      <geometry>\n        {mesh}\n      </geometry>"
    else:
        xyz, rpy, size = _box_collision(p)
        coll = (
            f'      <origin xyz="{xyz}" rpy="{rpy}"/>\n'
            f'      <geometry>\n        <box size="{size}"/>\n      </geometry>'
        )
    return (
        '<?xml version="1.0"?>\n' + _notes(p) + f"<robot name={quoteattr(link)}>\n"
        f"  <link name={quoteattr(link)}>\n"
        f"{urdf_inertial(p, frame, '    ')}\n"
        f"    <visual>\n      <geometry>\n        {mesh}\n      </geometry>\n    </visual>\n"
        f"    <collision>\n{coll}\n    </collision>\n"
        "  </link>\n</robot>\n"
    )


def sdf_document(
    p: MassProperties,
    mesh_file: str,
    link: str = "part",
    frame: str = "mesh",
    collision: str = "mesh",
    keep_path: bool = False,
) -> str:
    """An SDFormat 1.9 model with one link using the mesh as visual and collision
    geometry (or the equivalent box, with the same inertia, for collision)."""
    if collision not in ("mesh", "box"):
        raise MassPropError(f"SDF collision must be 'mesh' or 'box', got {collision!r}")
    # a path relative to the SDF file is kept as it is; others become absolute file URIs
    keep = keep_path or "://" in mesh_file
    uri = mesh_file if keep else "file://" + os.path.abspath(mesh_file)
    mesh = f"<mesh><uri>{uri}</uri><scale>{_scale(p)}</scale></mesh>"
    if collision == "mesh":
        coll = f"        <geometry>{mesh}</geometry>"
    else:
        xyz, rpy, size = _box_collision(p)
        coll = (
            f"        <pose>{xyz} {rpy}</pose>\n"
            f"        <geometry><box><size>{size}</size></box></geometry>"
        )
    return (
        '<?xml version="1.0"?>\n' + _notes(p) + '<sdf version="1.9">\n'
        f"  <model name={quoteattr(link)}>\n"
        f"    <link name={quoteattr(link)}>\n"
        f"{sdf_inertial(p, frame, '      ')}\n"
        f'      <visual name="visual">\n        <geometry>{mesh}</geometry>\n      </visual>\n'
        f'      <collision name="collision">\n{coll}\n      </collision>\n'
        "    </link>\n  </model>\n</sdf>\n"
    )


def mjcf_document(
    p: MassProperties,
    mesh_file: str,
    body: str = "part",
    principal: bool = False,
    collision: str = "mesh",
    keep_path: bool = False,
) -> str:
    """A MuJoCo model with the mesh as an asset and one free body carrying the inertial,
    a visual mesh geom, and a collision geom: the mesh, or the equivalent box or ellipsoid
    (same mass and principal moments)."""
    if collision not in ("mesh", "box", "ellipsoid"):
        raise MassPropError(
            f"MJCF collision must be 'mesh', 'box' or 'ellipsoid', got {collision!r}"
        )
    # MuJoCo resolves a relative path from the model file's folder
    path = mesh_file if keep_path else os.path.abspath(mesh_file)
    if collision == "mesh":
        coll = f'      <geom name="collision" type="mesh" mesh={quoteattr(body)} group="3"/>'
    else:
        fit = _collision_primitive(p, collision)
        half = fit.size / 2 if collision == "box" else fit.semi_axes
        coll = (
            f'      <geom name="collision" type="{collision}" size="{_join(half)}" '
            f'pos="{_join(fit.center)}" quat="{_join(quat_from_matrix(fit.rotation))}" group="3"/>'
        )
    return (
        _notes(p) + f"<mujoco model={quoteattr(body)}>\n"
        f"  <asset>\n    <mesh name={quoteattr(body)} file={quoteattr(path)} "
        f'scale="{_scale(p)}"/>\n  </asset>\n'
        "  <worldbody>\n"
        f"    <body name={quoteattr(body)}>\n"
        "      <freejoint/>\n"
        f"{mjcf_inertial(p, principal, '      ')}\n"
        f'      <geom name="visual" type="mesh" mesh={quoteattr(body)} contype="0" '
        'conaffinity="0" group="1"/>\n'
        f"{coll}\n"
        "    </body>\n  </worldbody>\n</mujoco>\n"
    )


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
    """The inertial element, or with ``full`` the whole one-link file, in ``fmt``;
    ``keep_path``: ``mesh_file`` is written as given (a path relative to the output
    file), else SDF and MJCF get an absolute one."""
    if fmt not in FORMATS:
        raise MassPropError(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")
    if not full:
        if fmt == "urdf":
            return _notes(p) + urdf_inertial(p, frame) + "\n"
        if fmt == "sdf":
            return _notes(p) + sdf_inertial(p, frame) + "\n"
        return _notes(p) + mjcf_inertial(p, frame == "principal") + "\n"
    if mesh_file is None:
        raise MassPropError("a full file needs the mesh's file name")
    if fmt == "urdf":
        return urdf_document(p, mesh_file, link, frame, collision)
    if fmt == "sdf":
        return sdf_document(p, mesh_file, link, frame, collision, keep_path)
    return mjcf_document(p, mesh_file, link, frame == "principal", collision, keep_path)


#: The mesh formats each simulator's loader reads (URDF as ROS, Gazebo, PyBullet and
#: Drake read it, SDF as Gazebo, MJCF as MuJoCo).
SIMULATOR_MESHES = {
    "urdf": (".stl", ".obj", ".dae"),
    "sdf": (".stl", ".obj", ".dae"),
    "mjcf": (".stl", ".obj", ".msh"),
}
