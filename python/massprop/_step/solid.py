"""One solid two ways: OpenCASCADE's integral of its B-rep (volume, area, centroid,
central second moments, to a relative tolerance) and its tessellation (the triangles
massprop integrates exactly), both in the file's unit and frame."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

#: the relative tolerance asked of OpenCASCADE's adaptive integration (BRepGProp)
BREP_TOLERANCE = 1e-9


@dataclass
class Brep:
    """Per unit density, file unit ``L``: volume (L³), area (L²), centroid (L),
    ``second`` = ∫ r rᵀ dV about the centroid (L⁵), and OpenCASCADE's estimate of the
    volume integral's relative error."""

    volume: float
    area: float
    centroid: tuple[float, float, float]
    second: npt.NDArray[np.float64]
    error: float

    def moments(self) -> list[float]:
        """The core's ``part_moments`` numbers: volume, area, centroid, then
        Sxx, Syy, Szz, Sxy, Syz, Szx."""
        s = self.second
        return [
            self.volume,
            self.area,
            *self.centroid,
            s[0, 0],
            s[1, 1],
            s[2, 2],
            s[0, 1],
            s[1, 2],
            s[2, 0],
        ]

    def scaled(self, s: npt.NDArray[np.float64], area_ratio: float) -> Brep:
        """The solid under ``p ↦ diag(s) p`` (a robot description's mesh scale; a
        negative factor mirrors): ``V' = |det| V``, ``c' = D c``, ``S' = |det| D S D``.
        An area has no closed form under unequal factors: ``area_ratio`` is the
        tessellation's own (exact for equal factors, ``s²``)."""
        det = abs(float(np.prod(s)))
        d = np.diag(s)
        return Brep(
            det * self.volume,
            area_ratio * self.area,
            tuple(float(x) for x in s * np.asarray(self.centroid)),  # type: ignore[arg-type]
            det * d @ self.second @ d,
            self.error,
        )


def brep(shape: Any) -> Brep:
    """OpenCASCADE's mass properties of the solid at unit density.

    ``GProp_GProps.MatrixOfInertia`` is the inertia tensor about the centroid with
    products ``−∫ x y dV`` (checked against a box's closed form in the tests), so
    ``S = tr(I)/2 E − I``.
    """
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    v = GProp_GProps()
    error = BRepGProp.VolumeProperties_s(shape, v, BREP_TOLERANCE, False)
    a = GProp_GProps()
    BRepGProp.SurfaceProperties_s(shape, a, BREP_TOLERANCE)
    c = v.CentreOfMass()
    m = v.MatrixOfInertia()
    inertia = np.array([[m.Value(i, j) for j in (1, 2, 3)] for i in (1, 2, 3)])
    second = 0.5 * np.trace(inertia) * np.eye(3) - inertia
    return Brep(v.Mass(), a.Mass(), (c.X(), c.Y(), c.Z()), second, abs(error))


def size(shape: Any) -> float:
    """The diagonal of the solid's bounding box (L)."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib

    box = Bnd_Box()
    BRepBndLib.Add_s(shape, box, False)
    if box.IsVoid():
        return 0.0
    lo, hi = box.CornerMin(), box.CornerMax()
    return float(np.linalg.norm([hi.X() - lo.X(), hi.Y() - lo.Y(), hi.Z() - lo.Z()]))


def tessellate(
    shape: Any, deflection: float, angular: float
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], int]:
    """The solid's faces as triangles wound outward (a reversed face's turned), its
    vertices in the file's frame, positions shared by adjacent faces merged when equal
    to the bit; and the number of faces OpenCASCADE could not mesh.

    ``deflection`` (L) bounds the distance from a triangle to its face, ``angular``
    (rad) the angle between neighbouring triangles' normals along a curved face.
    """
    from OCP.BRep import BRep_Tool
    from OCP.BRepMesh import BRepMesh_IncrementalMesh
    from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopLoc import TopLoc_Location
    from OCP.TopoDS import TopoDS

    BRepMesh_IncrementalMesh(shape, deflection, False, angular, True)
    points: list[npt.NDArray[np.float64]] = []
    triangles: list[npt.NDArray[np.int64]] = []
    base, unmeshed = 0, 0
    it = TopExp_Explorer(shape, TopAbs_FACE)
    while it.More():
        face = TopoDS.Face(it.Current())
        it.Next()
        loc = TopLoc_Location()
        tri = BRep_Tool.Triangulation_s(face, loc)
        if tri is None or tri.NbTriangles() == 0:
            unmeshed += 1
            continue
        t = loc.Transformation()
        nodes = [tri.Node(i).Transformed(t) for i in range(1, tri.NbNodes() + 1)]
        points.append(np.array([(p.X(), p.Y(), p.Z()) for p in nodes], dtype=np.float64))
        idx = np.array(
            [tri.Triangle(i).Get() for i in range(1, tri.NbTriangles() + 1)], dtype=np.int64
        )
        if face.Orientation() == TopAbs_REVERSED:
            idx = idx[:, ::-1]
        triangles.append(idx - 1 + base)
        base += len(nodes)
    if not points:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), unmeshed
    v = np.concatenate(points)
    f = np.concatenate(triangles)
    # each face is meshed on its own: the nodes of a shared edge are repeated, equal
    v, inverse = np.unique(v, axis=0, return_inverse=True)
    return v, inverse.reshape(-1)[f], unmeshed


#: coarser tessellations tried, as (linear, angular) factors of the asked deflections,
#: when OpenCASCADE's mesher leaves cracks in a closed solid's mesh at the asked one
COARSER = ((2.0, 1.0), (5.0, 2.0), (10.0, 5.0), (30.0, 5.0))


@dataclass
class Tessellation:
    """A solid's mesh: vertices (n, 3) float and faces (m, 3) int in the file's frame;
    the faces OpenCASCADE left untriangulated; the linear deflection used (L); whether
    the mesh still has cracks (edges of one triangle) where the B-rep has none."""

    vertices: npt.NDArray[np.float64]
    faces: npt.NDArray[np.int64]
    unmeshed: int
    deflection: float
    cracked: bool


def closed_tessellation(shape: Any, deflection: float, angular: float) -> Tessellation:
    """The solid's tessellation at ``deflection`` (L) and ``angular`` (rad), or, when
    the mesher leaves cracks there, at the first coarser one of COARSER that has none
    (the mesher's edges are shared by both faces, but it does not always triangulate
    every face up to them at fine deflections); the finest, cracked, when none closes."""
    from OCP.BRepTools import BRepTools

    from .. import _core

    first: Tessellation | None = None
    for k, (lin, ang) in enumerate(((1.0, 1.0), *COARSER)):
        if k:
            BRepTools.Clean_s(shape)  # a coarser mesh is made afresh
        # coarser angles up to 0.8 rad, never finer than the one asked
        v, f, unmeshed = tessellate(shape, deflection * lin, max(angular, min(angular * ang, 0.8)))
        closed = len(f) > 0 and _core.check(v, f.astype(np.uint32)).closed
        got = Tessellation(v, f, unmeshed, deflection * lin, not closed)
        # untriangulated faces stay so when coarser: their holes are said and closed
        if closed or (unmeshed and k == 0):
            return got
        first = first or got
    assert first is not None
    return first
