"""Mass properties, surface checks and moments: thin typed objects over the core.

Conventions (see ``docs/conventions.md``): lengths in the mesh unit ``L``, density in
``M/L³``, mass in ``M``, inertia in ``M·L²``. The inertia tensor is
``I = ∫ (|r|² E − r rᵀ) dm`` with ``r`` from the centre of mass, in the mesh axes, so
``Ixx = ∫(y² + z²) dm`` and ``Ixy = −∫ x y dm``.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Optional, Union

import numpy as np

from . import _core
from ._core import MassPropError
from ._mesh import FloatArray, MeshLike, as_arrays


@dataclass(frozen=True)
class CheckReport:
    """What :func:`check` found about a surface. Vertices at exactly equal positions are
    welded first; edge examples are pairs of input vertex indices."""

    vertices: int
    faces: int
    welded_vertices: int
    watertight: bool
    consistently_oriented: bool
    outward: bool
    manifold: bool
    boundary_edges: int
    nonmanifold_edges: int
    nonmanifold_vertices: int
    inconsistent_edges: int
    degenerate_faces: int
    components: int
    unreferenced_vertices: int
    signed_volume: float
    ok: bool
    problems: list[str] = field(default_factory=list)
    boundary_edge_examples: list[tuple[int, int]] = field(default_factory=list)
    nonmanifold_edge_examples: list[tuple[int, int]] = field(default_factory=list)
    inconsistent_edge_examples: list[tuple[int, int]] = field(default_factory=list)
    degenerate_face_examples: list[int] = field(default_factory=list)

    @classmethod
    def _from_core(cls, d: dict[str, Any]) -> CheckReport:
        return cls(**d)

    def to_dict(self) -> dict[str, Any]:
        """Every field, JSON-ready."""
        d = dict(self.__dict__)
        for k in (
            "boundary_edge_examples",
            "nonmanifold_edge_examples",
            "inconsistent_edge_examples",
        ):
            d[k] = [list(e) for e in d[k]]
        return d


def check(mesh: MeshLike) -> CheckReport:
    """Checks that a mesh is the closed, consistently oriented, outward surface of a solid.

    ``ok`` is true when the solid's mass properties are well defined as given: watertight
    (every edge has two faces), consistently oriented, no edge shared by three faces, and
    a positive signed volume. Non-manifold vertices and zero-area faces are reported but
    do not affect the integrals.
    """
    v, f = as_arrays(mesh)
    return CheckReport._from_core(_core.check(v, f))


@dataclass(frozen=True)
class MassProperties:
    """Mass properties of a homogeneous solid.

    Attributes
    ----------
    volume : float
        ``L³``.
    area : float
        Surface area, ``L²``.
    mass : float
        ``M`` = density × volume.
    density : float
        ``M/L³``.
    center_of_mass : (3,) float
        Mesh frame, ``L``.
    inertia : (3, 3) float
        About the centre of mass, mesh axes, ``M·L²``; ``I[0, 1] = −∫ x y dm``.
    principal_moments : (3,) float
        Eigenvalues of ``inertia``, ascending.
    principal_axes : (3, 3) float
        Columns are the principal axes: a proper rotation ``R`` (det +1) with
        ``inertia = R @ diag(principal_moments) @ R.T``. Each axis is signed so the third
        central moment along it is positive (fallbacks in ``sign_rule``).
    radii_of_gyration : (3,) float
        ``sqrt(principal_moments / mass)``, ``L``.
    warnings : list of str
        What was assumed or repaired (an inside-out mesh turned outward...).
    repeated : (bool, bool)
        ``λ0 ≈ λ1`` and ``λ1 ≈ λ2`` (relative 1e-10): such axes are any orthonormal basis
        of the eigenspace.
    positive_definite, triangle_inequality : bool
        The physical validity checks simulators apply.
    check : CheckReport or None
        The surface check the computation ran (None with ``check=False``).
    """

    volume: float
    area: float
    mass: float
    density: float
    center_of_mass: FloatArray
    inertia: FloatArray
    principal_moments: FloatArray
    principal_axes: FloatArray
    warnings: list[str]
    repeated: tuple[bool, bool]
    sign_rule: tuple[str, str, str]
    positive_definite: bool
    triangle_inequality: bool
    check: Optional[CheckReport] = None

    @property
    def radii_of_gyration(self) -> FloatArray:
        """(3,) float: ``sqrt(λ_k / mass)`` about the principal axes, ``L``."""
        return np.sqrt(np.maximum(self.principal_moments, 0.0) / self.mass)

    def inertia_at(self, point: Sequence[float]) -> FloatArray:
        """(3, 3) float: the inertia tensor about ``point`` (mesh frame, ``L``), mesh
        axes, by the parallel-axis theorem ``I_P = I_c + m (|d|² E − d dᵀ)``, ``d = c − P``."""
        p = np.asarray(point, dtype=np.float64).reshape(-1)
        return _core.inertia_wrt_point(self.inertia, self.mass, list(self.center_of_mass), p)

    def with_density(self, density: float) -> MassProperties:
        """The same solid with another density (``M/L³``)."""
        if not (np.isfinite(density) and density > 0):
            raise MassPropError(f"density must be positive and finite, got {density}")
        f = density / self.density
        return MassProperties(
            volume=self.volume,
            area=self.area,
            mass=density * self.volume,
            density=density,
            center_of_mass=self.center_of_mass,
            inertia=self.inertia * f,
            principal_moments=self.principal_moments * f,
            principal_axes=self.principal_axes,
            warnings=self.warnings,
            repeated=self.repeated,
            sign_rule=self.sign_rule,
            positive_definite=self.positive_definite,
            triangle_inequality=self.triangle_inequality,
            check=self.check,
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict; ``principal_axes`` is the list of the three axes (columns)."""
        d: dict[str, Any] = {
            "volume": self.volume,
            "area": self.area,
            "mass": self.mass,
            "density": self.density,
            "center_of_mass": self.center_of_mass.tolist(),
            "inertia": self.inertia.tolist(),
            "principal_moments": self.principal_moments.tolist(),
            "principal_axes": self.principal_axes.T.tolist(),
            "radii_of_gyration": self.radii_of_gyration.tolist(),
            "repeated_moments": list(self.repeated),
            "sign_rule": list(self.sign_rule),
            "positive_definite": self.positive_definite,
            "triangle_inequality": self.triangle_inequality,
            "warnings": list(self.warnings),
            "conventions": CONVENTIONS,
        }
        if self.check is not None:
            d["mesh"] = {
                "vertices": self.check.vertices,
                "faces": self.check.faces,
                "check": self.check.to_dict(),
            }
        return d

    def to_json(self, **kwargs: Any) -> str:
        """``json.dumps(self.to_dict())``; floats are written to round-trip exactly."""
        return json.dumps(self.to_dict(), **kwargs)


CONVENTIONS = {
    "units": "lengths in mesh units L, density M/L^3, mass M, inertia M*L^2",
    "inertia": "I = integral of (|r|^2 E - r r^T) dm about the centre of mass, mesh axes; "
    "off-diagonal entries are -integral(x y dm)",
    "principal": "moments ascending; axes are the columns of a rotation R, det +1, "
    "I = R diag(moments) R^T",
}


def mass_properties(
    mesh: MeshLike,
    *,
    density: float = 1.0,
    mass: Optional[float] = None,
    check: bool = True,
) -> MassProperties:
    """Mass properties of the homogeneous solid bounded by a closed triangle mesh.

    Parameters
    ----------
    mesh : Mesh, (vertices, faces) pair, or object with ``.vertices`` and ``.faces``
        ``vertices`` (n, 3) float in the length unit ``L``, ``faces`` (m, 3) int,
        wound counter-clockwise seen from outside.
    density : float, default 1.0
        ``M/L³``. Ignored when ``mass`` is given.
    mass : float, optional
        Sets the mass (``M``); the density becomes ``mass / volume``.
    check : bool, default True
        Check the surface first (a mesh entirely inside out is then turned outward with a
        warning; an open or inconsistently wound mesh is refused). ``False`` integrates
        as given: the caller vouches that the mesh is closed and outward.

    Raises
    ------
    MeshError
        For bad arrays, or a surface that does not bound a solid (the message gives the
        counts of boundary, non-manifold and inconsistent edges).
    MassPropError
        For a density or mass that is not positive and finite.
    """
    v, f = as_arrays(mesh)
    if mass is not None:
        if not (np.isfinite(mass) and mass > 0):
            raise MassPropError(f"mass must be positive and finite, got {mass}")
    elif not (np.isfinite(density) and density > 0):
        raise MassPropError(f"density must be positive and finite, got {density}")
    d, report = _core.mass_properties(v, f, 1.0 if mass is not None else float(density), check)
    props = MassProperties(
        volume=d["volume"],
        area=d["area"],
        mass=d["mass"],
        density=d["density"],
        center_of_mass=d["center_of_mass"],
        inertia=d["inertia"],
        principal_moments=d["principal_moments"],
        principal_axes=d["principal_axes"],
        warnings=d["warnings"],
        repeated=tuple(d["repeated"]),
        sign_rule=tuple(d["sign_rule"]),
        positive_definite=d["positive_definite"],
        triangle_inequality=d["triangle_inequality"],
        check=CheckReport._from_core(report) if report is not None else None,
    )
    return props.with_density(mass / props.volume) if mass is not None else props


def moments(
    mesh: MeshLike,
    order: int,
    *,
    about: Union[str, Sequence[float]] = "origin",
    check: bool = True,
) -> dict[tuple[int, int, int], float]:
    """The volume moments ``m_pqr = ∫ x^p y^q z^r dV`` for every ``p + q + r ≤ order``.

    Parameters
    ----------
    mesh : Mesh or mesh-like
        The closed, outward surface of a solid.
    order : int
        Highest total degree, 0 to 40.
    about : "origin", "centroid" or (3,) float
        The point the moments are taken about: ``∫ (x − P)^α dV``. ``"centroid"`` gives
        the central moments.
    check : bool, default True
        Check the surface as :func:`mass_properties` does: an open or inconsistently wound
        mesh raises :class:`MeshError`; an inside-out one is turned outward with a
        :class:`UserWarning`.

    Returns
    -------
    dict mapping (p, q, r) to float, in ``L^(3+p+q+r)``, graded order.
    """
    result, notes = moments_with_warnings(mesh, order, about=about, check=check)
    for note in notes:
        warnings.warn(note, stacklevel=2)
    return result


def moments_with_warnings(
    mesh: MeshLike,
    order: int,
    *,
    about: Union[str, Sequence[float]] = "origin",
    check: bool = True,
) -> tuple[dict[tuple[int, int, int], float], list[str]]:
    """As :func:`moments`, returning the warnings as strings instead of issuing them."""
    if not isinstance(order, (int, np.integer)) or isinstance(order, bool) or order < 0:
        raise MassPropError(f"order must be a non-negative integer, got {order!r}")
    v, f = as_arrays(mesh)
    point: Union[str, list[float]]
    point = about if isinstance(about, str) else [float(x) for x in np.asarray(about).reshape(-1)]
    exps, vals, _, notes = _core.moments(v, f, int(order), point, False, check)
    values = {(int(p), int(q), int(r)): float(x) for (p, q, r), x in zip(exps, vals)}
    return values, list(notes)
