"""USD stages (``.usd``, ``.usda``, ``.usdc``, ``.usdz``) through ``pxr`` (the optional
``usd`` extra: ``pip install massprop[usd]``, which brings ``usd-core``).

A link is a prim with ``UsdPhysics.RigidBodyAPI``; its authored inertial is its
``UsdPhysics.MassAPI``: ``physics:mass``, ``physics:centerOfMass`` (in the body's local
frame), ``physics:diagonalInertia`` and ``physics:principalAxes`` (the rotation of the
frame the diagonal is in), in the stage's units (``metersPerUnit``,
``kilogramsPerUnit``). A mass that is not authored (or 0) means "computed by the
simulator from the colliders". Its geometry is every ``Mesh``, ``Cube``, ``Sphere``,
``Cylinder`` and ``Capsule`` under it (not under another rigid body), a collider when it
has ``UsdPhysics.CollisionAPI`` (with its own ``physics:density``), else visual, placed
by its transform relative to the body. Writing sets the MassAPI attributes and saves the
stage (USD files are re-serialised by ``pxr``: unlike the XML formats, the other bytes of
the file are not kept as they were, only its content)."""

from __future__ import annotations

import math
import os
from typing import Any, Optional

import numpy as np

from .._core import MassPropError
from .model import Authored, Link, Model, Shape, quat_matrix
from .rigid import Rigid

EXTENSIONS = (".usd", ".usda", ".usdc", ".usdz")


class _Pxr:
    """The pxr modules used here."""

    def __init__(self) -> None:
        from pxr import Gf, Usd, UsdGeom, UsdPhysics

        self.Gf, self.Usd, self.UsdGeom, self.UsdPhysics = Gf, Usd, UsdGeom, UsdPhysics


def _pxr() -> _Pxr:
    try:
        return _Pxr()
    except ImportError:
        raise MassPropError(
            "reading USD needs the 'usd' extra: pip install 'massprop[usd]' (usd-core)"
        ) from None


def read(path: str) -> Model:
    """The model of a USD stage."""
    pxr = _pxr()
    Usd, UsdGeom, UsdPhysics = pxr.Usd, pxr.UsdGeom, pxr.UsdPhysics
    if not os.path.exists(path):
        raise MassPropError(f"{path}: no such file")
    try:
        stage = Usd.Stage.Open(path)
    except Exception as err:  # pxr raises its own Tf errors
        raise MassPropError(
            f"{path}: not a USD stage: {str(err).strip().splitlines()[0]}"
        ) from None
    if stage is None:
        raise MassPropError(f"{path}: not a USD stage")
    metres = UsdGeom.GetStageMetersPerUnit(stage)
    kilograms = UsdPhysics.GetStageKilogramsPerUnit(stage)
    bodies = [p for p in stage.Traverse() if p.HasAPI(UsdPhysics.RigidBodyAPI)]
    links = []
    for body in bodies:
        link = Link(str(body.GetPath()), str(body.GetPath()), None)
        try:
            link.authored = _authored(body, metres, kilograms)
        except MassPropError as err:
            link.unread.append(f"its mass properties: {err}")
        link.from_geoms = link.authored is None
        for shape, note in _shapes(body, metres, UsdGeom, UsdPhysics, Usd):
            if shape is not None:
                link.shapes.append(shape)
            if note:
                link.unread.append(note)
        links.append(link)
    return Model(path, "usd", "", None, links, stage=stage)


def _authored(body: Any, metres: float, kilograms: float) -> Optional[Authored]:
    from pxr import UsdPhysics

    if not body.HasAPI(UsdPhysics.MassAPI):
        return None
    api = UsdPhysics.MassAPI(body)
    mass = api.GetMassAttr().Get() if api.GetMassAttr().HasAuthoredValue() else None
    if mass is None or mass == 0:
        return None
    mass = float(mass) * kilograms
    com_attr, diag_attr, axes_attr = (
        api.GetCenterOfMassAttr(),
        api.GetDiagonalInertiaAttr(),
        api.GetPrincipalAxesAttr(),
    )
    com = (
        np.array(com_attr.Get(), dtype=float) * metres
        if com_attr.HasAuthoredValue()
        else np.zeros(3)
    )
    if not diag_attr.HasAuthoredValue():
        raise MassPropError(
            f"{body.GetPath()}: physics:mass is authored but physics:diagonalInertia is not (the simulator computes it from the colliders, scaled to the mass)"
        )
    diag = np.array(diag_attr.Get(), dtype=float) * kilograms * metres * metres
    rot = np.eye(3)
    if axes_attr.HasAuthoredValue():
        q = axes_attr.Get()
        rot = quat_matrix(q.GetReal(), *q.GetImaginary())
    written = np.diag(diag)
    rotated = not np.allclose(rot, np.eye(3), rtol=0, atol=0)
    six = tuple(float(x) for x in diag)
    path = str(body.GetPath())
    return Authored.of(mass, com, written, six, "usd", rot, rotated, path, "the USD MassAPI")


def _under(body: Any, UsdPhysics: Any) -> list[Any]:
    """The prims under ``body`` that are not inside another rigid body."""
    out = []
    stack = list(body.GetChildren())
    while stack:
        p = stack.pop()
        if p.HasAPI(UsdPhysics.RigidBodyAPI):
            continue
        out.append(p)
        stack.extend(p.GetChildren())
    return out


def _shapes(
    body: Any, metres: float, UsdGeom: Any, UsdPhysics: Any, Usd: Any
) -> list[tuple[Optional[Shape], str]]:
    t = Usd.TimeCode.Default()
    cache = UsdGeom.XformCache(t)
    to_body = np.array(cache.GetLocalToWorldTransform(body), dtype=float)
    inverse = np.linalg.inv(to_body)
    out: list[tuple[Optional[Shape], str]] = []
    for prim in _under(body, UsdPhysics):
        if not prim.IsA(UsdGeom.Gprim):
            continue
        # Gf matrices act on row vectors: p_world = [p 1] · M
        m = np.array(cache.GetLocalToWorldTransform(prim), dtype=float) @ inverse
        linear, shift = m[:3, :3].T, m[3, :3] * metres
        role = "collision" if prim.HasAPI(UsdPhysics.CollisionAPI) else "visual"
        density = None
        if prim.HasAPI(UsdPhysics.MassAPI):
            d = UsdPhysics.MassAPI(prim).GetDensityAttr()
            if d.HasAuthoredValue() and d.Get() > 0:
                density = (
                    float(d.Get())
                    / metres**3
                    * UsdPhysics.GetStageKilogramsPerUnit(prim.GetStage())
                )
        try:
            out.append((_shape(prim, linear, shift, metres, role, density, UsdGeom, t), ""))
        except MassPropError as err:
            out.append((None, f"{role} {prim.GetPath()}: {err}"))
    return out


def _polar(linear: np.ndarray, what: str) -> tuple[np.ndarray, np.ndarray]:
    """``linear = R · diag(s)`` with ``R`` a rotation (a mirror folded into ``s``)."""
    scale = np.linalg.norm(linear, axis=0)
    if np.any(scale == 0):
        raise MassPropError(f"{what}: its transform has a zero scale")
    r = linear / scale
    if not np.allclose(r.T @ r, np.eye(3), atol=1e-9):
        raise MassPropError(
            f"{what}: its transform shears it (only rotations and scales along its own axes are read)"
        )
    if np.linalg.det(r) < 0:
        r[:, 0], scale[0] = -r[:, 0], -scale[0]
    return r, scale


def _shape(
    prim: Any,
    linear: np.ndarray,
    shift: np.ndarray,
    metres: float,
    role: str,
    density: Optional[float],
    UsdGeom: Any,
    t: Any,
) -> Optional[Shape]:
    what = str(prim.GetPath())
    if prim.IsA(UsdGeom.Mesh):
        mesh = UsdGeom.Mesh(prim)
        points = np.array(mesh.GetPointsAttr().Get(t), dtype=float)
        counts = np.array(mesh.GetFaceVertexCountsAttr().Get(t), dtype=np.int64)
        indices = np.array(mesh.GetFaceVertexIndicesAttr().Get(t), dtype=np.int64)
        if points.size == 0 or counts.size == 0:
            return None
        if counts.sum() != indices.size or indices.min() < 0 or indices.max() >= len(points):
            raise MassPropError(
                f"{what}: faceVertexCounts and faceVertexIndices disagree with the {len(points)} points"
            )
        tris: list[tuple[int, int, int]] = []
        start = 0
        for n in counts:
            f = indices[start : start + n]
            tris.extend((f[0], f[k], f[k + 1]) for k in range(1, n - 1))
            start += n
        faces = np.array(tris, dtype=np.uint32).reshape(-1, 3)
        if mesh.GetOrientationAttr().Get() == UsdGeom.Tokens.leftHanded:
            faces = faces[:, ::-1]
        v = points @ linear.T * metres + shift
        if np.linalg.det(linear) < 0:
            faces = faces[:, ::-1]
        return Shape(
            "mesh", role, np.eye(3), np.zeros(3), mesh=what, arrays=(v, faces), density=density
        )
    r, s = _polar(linear, what)
    s = np.abs(s) * metres
    if prim.IsA(UsdGeom.Cube):
        size = float(UsdGeom.Cube(prim).GetSizeAttr().Get(t))
        return Shape(
            "box", role, r, shift, (size * s[0], size * s[1], size * s[2]), density=density
        )
    if prim.IsA(UsdGeom.Sphere):
        radius = float(UsdGeom.Sphere(prim).GetRadiusAttr().Get(t))
        if np.allclose(s, s[0], rtol=1e-12):
            return Shape("sphere", role, r, shift, (radius * s[0],), density=density)
        return Shape("ellipsoid", role, r, shift, tuple(radius * s), density=density)
    for kind, cls in (("cylinder", UsdGeom.Cylinder), ("capsule", UsdGeom.Capsule)):
        if prim.IsA(cls):
            g = cls(prim)
            radius, height = float(g.GetRadiusAttr().Get(t)), float(g.GetHeightAttr().Get(t))
            axis = "XYZ".index(str(g.GetAxisAttr().Get(t)))
            across = [s[k] for k in range(3) if k != axis]
            if not math.isclose(across[0], across[1], rel_tol=1e-12):
                raise MassPropError(f"{what}: a {kind} scaled unevenly across its axis is not read")
            # our cylinder runs along z: turn z onto the prim's axis
            onto = np.eye(3)[:, [(axis + 1) % 3, (axis + 2) % 3, axis]]
            return Shape(
                kind, role, r @ onto, shift, (radius * across[0], height * s[axis]), density=density
            )
    return None


class UsdEditor:
    """Collects the inertials to set on a stage's bodies (the XML editor's interface)."""

    def __init__(self, model: Model) -> None:
        self.model = model
        self.computed: dict[str, Rigid] = {}

    def replace(self, link: Link, r: Rigid) -> None:
        self.computed[link.name] = r

    def minimal(self, link: Link, written: np.ndarray) -> None:
        a = link.authored
        if a is None:
            raise MassPropError(f"{link.name} has no MassAPI to change")
        rot = a.rotation
        self.computed[link.name] = Rigid(a.rigid.mass, a.rigid.com, rot @ written @ rot.T)

    def save(self, out: Optional[str]) -> None:
        if out is None:
            raise MassPropError("a USD stage is written to a file: give one (--fix OUT, -o OUT)")
        write(self.model, self.computed, out)


def write(model: Model, computed: dict[str, Rigid], out: str) -> None:
    """Sets each named body's MassAPI to its computed inertial (principal moments and
    axes, in the stage's units) and saves the stage as ``out``."""
    pxr = _pxr()
    Gf, UsdGeom, UsdPhysics = pxr.Gf, pxr.UsdGeom, pxr.UsdPhysics
    from .._export.robot import quat_from_matrix

    stage = model.stage
    metres = UsdGeom.GetStageMetersPerUnit(stage)
    kilograms = UsdPhysics.GetStageKilogramsPerUnit(stage)
    for name, r in computed.items():
        prim = stage.GetPrimAtPath(name)
        api = UsdPhysics.MassAPI.Apply(prim)
        lam, axes = r.principal()
        w, x, y, z = quat_from_matrix(axes)
        api.CreateMassAttr().Set(float(r.mass / kilograms))
        api.CreateCenterOfMassAttr().Set(Gf.Vec3f(*(float(c / metres) for c in r.com)))
        api.CreateDiagonalInertiaAttr().Set(
            Gf.Vec3f(*(float(v / (kilograms * metres * metres)) for v in lam))
        )
        api.CreatePrincipalAxesAttr().Set(Gf.Quatf(w, x, y, z))
    try:
        if os.path.abspath(out) == os.path.abspath(model.path):
            stage.GetRootLayer().Save()
        elif not stage.GetRootLayer().Export(out):
            raise MassPropError(f"{out}: cannot write it")
    except Exception as err:
        if isinstance(err, MassPropError):
            raise
        raise MassPropError(f"{out}: cannot write it: {str(err).strip().splitlines()[0]}") from None
