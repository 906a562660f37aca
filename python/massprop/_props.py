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
from dataclasses import dataclass, field, replace
from typing import Any, Optional, Union

import numpy as np

from . import _core
from ._core import MassPropError
from ._mesh import FloatArray, MeshLike, as_arrays
from ._units import resolve_density, resolve_unit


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


def check(mesh: MeshLike, *, weld_tolerance: float = 0.0) -> CheckReport:
    """Checks that a mesh is the closed, consistently oriented, outward surface of a solid.

    ``ok`` is true when the solid's mass properties are well defined as given: watertight
    (every edge has two faces), consistently oriented, no edge shared by three faces, and
    a positive signed volume. Non-manifold vertices and zero-area faces are reported but
    do not affect the integrals.
    """
    v, f = as_arrays(mesh)
    return CheckReport._from_core(_core.check(v, f, float(weld_tolerance)))


@dataclass(frozen=True)
class MassProperties:
    """Mass properties of a homogeneous solid, or of a thin shell (mass on the surface).

    Units: with a declared length unit (``unit=``, or one the file declares) every figure
    is SI: ``L`` = m, ``M`` = kg, density kg/m³ (kg/m² for a shell), inertia kg·m².
    Without one, ``L`` is the mesh unit and ``M`` the mass unit of the density.

    Attributes
    ----------
    volume : float or None
        ``L³``. For a shell, area × thickness (None when no thickness was given).
    area : float
        Surface area, ``L²``.
    mass : float
        ``M`` = density × volume (areal density × area for a shell).
    density : float
        ``M/L³`` (``M/L²`` for a shell).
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
        What was assumed or repaired (an inside-out mesh turned outward, holes closed...).
    repeated : (bool, bool)
        ``λ0 ≈ λ1`` and ``λ1 ≈ λ2`` (relative 1e-10): such axes are any orthonormal basis
        of the eigenspace.
    positive_definite, triangle_inequality : bool
        The physical validity checks simulators apply.
    mode : {"solid", "shell"}
        Where the mass is: in the volume, or on the surface.
    unit : str or None
        ``"m"`` when the results are SI, None for mesh units.
    input_unit : str or None
        The mesh's declared unit, and ``unit_source`` where it came from ("argument" or
        "file").
    thickness : float or None
        The shell thickness, ``L``.
    hull : bool
        These are the properties of the convex hull of the vertices.
    repairs : dict
        Counts of what was repaired: ``holes_closed``, ``faces_added``, ``area_added``
        (``L²``), ``faces_reoriented``, ``components_flipped``, ``hull``.
    central_third : (10,) float
        Central third moments per unit density (xxx, xxy, xxz, xyy, xyz, xzz, yyy, yyz,
        yzz, zzz), ``L⁶`` (``L⁵`` for a shell).
    check : CheckReport or None
        The surface check the computation ran (None with ``check=False``).
    """

    volume: Optional[float]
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
    mode: str = "solid"
    unit: Optional[str] = None
    input_unit: Optional[str] = None
    unit_source: Optional[str] = None
    thickness: Optional[float] = None
    hull: bool = False
    repairs: dict[str, Any] = field(default_factory=dict)
    central_third: FloatArray = field(default_factory=lambda: np.zeros(10))
    check: Optional[CheckReport] = None

    @classmethod
    def _from_core(cls, d: dict[str, Any], **extra: Any) -> MassProperties:
        shell = d["region"] == "shell"
        thickness = extra.get("thickness")
        volume = (
            (d["area"] * thickness if thickness is not None else None) if shell else d["volume"]
        )
        return cls(
            volume=volume,
            area=d["area"],
            mass=d["mass"],
            density=d["density"],
            center_of_mass=d["center_of_mass"],
            inertia=d["inertia"],
            principal_moments=d["principal_moments"],
            principal_axes=d["principal_axes"],
            warnings=list(d["warnings"]),
            repeated=tuple(d["repeated"]),
            sign_rule=tuple(d["sign_rule"]),
            positive_definite=d["positive_definite"],
            triangle_inequality=d["triangle_inequality"],
            mode="shell" if shell else "solid",
            hull=d["repairs"]["hull"] is not None,
            repairs=dict(d["repairs"]),
            central_third=d["central_third"],
            **extra,
        )

    def _core_dict(self) -> dict[str, Any]:
        return {
            "region": "shell" if self.mode == "shell" else "solid",
            "volume": 0.0 if self.mode == "shell" else self.volume,
            "area": self.area,
            "density": self.density,
            "center_of_mass": self.center_of_mass.tolist(),
            "inertia": self.inertia.tolist(),
            "central_third": self.central_third.tolist(),
            "warnings": list(self.warnings),
            "repairs": dict(self.repairs),
        }

    def _carry(self) -> dict[str, Any]:
        return {
            "unit": self.unit,
            "input_unit": self.input_unit,
            "unit_source": self.unit_source,
            "thickness": self.thickness,
            "check": self.check,
        }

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
        """The same body with another density (``M/L³``, ``M/L²`` for a shell)."""
        d = _core.rescaled(self._core_dict(), 1.0, float(density))
        return MassProperties._from_core(d, **self._carry())

    def with_mass(self, mass: float) -> MassProperties:
        """The same body with the given mass (``M``); the density follows."""
        if not (np.isfinite(mass) and mass > 0):
            raise MassPropError(f"mass must be positive and finite, got {mass}")
        measure = self.area if self.mode == "shell" else float(self.volume or 0.0)
        return self.with_density(mass / measure)

    def __add__(self, other: MassProperties) -> MassProperties:
        """The body made of both (disjoint, same frame): masses, first moments and
        inertias added about the common centre of mass (parallel-axis theorem)."""
        if not isinstance(other, MassProperties):
            return NotImplemented
        if self.unit != other.unit:
            raise MassPropError(
                f"cannot add properties in different units ({self.unit or 'mesh units'} and "
                f"{other.unit or 'mesh units'})"
            )
        d = _core.combine([self._core_dict(), other._core_dict()])
        both = MassProperties._from_core(
            d, unit=self.unit, input_unit=self.input_unit, unit_source=self.unit_source
        )
        if self.mode == "shell" and self.volume is not None and other.volume is not None:
            both = replace(both, volume=self.volume + other.volume)
        return both

    def units(self) -> dict[str, str]:
        """The unit of every figure, as the reports print them."""
        shell = self.mode == "shell"
        if self.unit is not None:
            return {
                "length": "m",
                "area": "m^2",
                "volume": "m^3",
                "mass": "kg",
                "density": "kg/m^2" if shell else "kg/m^3",
                "inertia": "kg*m^2",
            }
        return {
            "length": "L (mesh unit)",
            "area": "L^2",
            "volume": "L^3",
            "mass": "M (density unit x L^2)" if shell else "M (density unit x L^3)",
            "density": "M/L^2" if shell else "M/L^3",
            "inertia": "M*L^2",
        }

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict; ``principal_axes`` is the list of the three axes (columns)."""
        d: dict[str, Any] = {
            "mode": self.mode,
            "hull": self.hull,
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
            "repairs": dict(self.repairs),
            "units": self.units(),
            "input_unit": self.input_unit,
            "unit_source": self.unit_source,
            "conventions": CONVENTIONS,
        }
        if self.thickness is not None:
            d["thickness"] = self.thickness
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

    def plot(self, mesh: Any, **kwargs: Any) -> Any:
        """A picture of ``mesh`` with these properties (see :func:`massprop.view`):
        returns a :class:`massprop.Picture`; ``out=`` also saves it as PNG."""
        from ._picture import view

        return view(mesh, self, **kwargs)

    def to_urdf(
        self,
        *,
        frame: str = "mesh",
        full: bool = False,
        mesh_file: Optional[str] = None,
        link: str = "part",
        collision: str = "mesh",
    ) -> str:
        """The URDF ``<inertial>`` of the link whose frame is the mesh frame: ``origin``
        at the centre of mass, ``ixy = −∫ x y dm`` (the tensor entry). ``frame="principal"``
        puts the principal rotation in ``rpy`` and the diagonal in ``inertia``. With
        ``full``, a robot with one link using ``mesh_file`` as visual and collision
        geometry (``collision="box"``: the equivalent box, same inertia). SI: give the
        mesh's unit when computing. Raises MassPropError for a tensor simulators reject."""
        from ._sim import document

        return document(
            self, "urdf", mesh_file, link=link, frame=frame, collision=collision, full=full
        )

    def to_sdf(
        self,
        *,
        frame: str = "mesh",
        full: bool = False,
        mesh_file: Optional[str] = None,
        link: str = "part",
        collision: str = "mesh",
    ) -> str:
        """The SDFormat ``<inertial>`` (``pose`` and the six entries, as :meth:`to_urdf`);
        with ``full``, an SDF 1.9 model with one link."""
        from ._sim import document

        return document(
            self, "sdf", mesh_file, link=link, frame=frame, collision=collision, full=full
        )

    def to_mjcf(
        self,
        *,
        principal: bool = False,
        full: bool = False,
        mesh_file: Optional[str] = None,
        body: str = "part",
        collision: str = "mesh",
    ) -> str:
        """The MJCF ``<inertial pos mass fullinertia="ixx iyy izz ixy ixz iyz">``, or with
        ``principal`` the ``quat`` (w x y z) and ``diaginertia`` form. With ``full``, a
        MuJoCo model with the mesh asset and one free body (``collision`` "mesh", "box" or
        "ellipsoid": the equivalent primitive, same mass and principal moments)."""
        from ._sim import document

        frame = "principal" if principal else "mesh"
        return document(
            self, "mjcf", mesh_file, link=body, frame=frame, collision=collision, full=full
        )


CONVENTIONS = {
    "units": "see 'units': SI when a length unit is declared, else mesh units",
    "inertia": "I = integral of (|r|^2 E - r r^T) dm about the centre of mass, mesh axes; "
    "off-diagonal entries are -integral(x y dm)",
    "principal": "moments ascending; axes are the columns of a rotation R, det +1, "
    "I = R diag(moments) R^T",
}

MODES = ("solid", "shell")


def mass_properties(
    mesh: MeshLike,
    *,
    density: Union[float, str] = 1.0,
    mass: Optional[float] = None,
    unit: Optional[str] = None,
    mode: str = "solid",
    thickness: Optional[float] = None,
    areal_density: Optional[float] = None,
    close_holes: bool = False,
    hull: bool = False,
    weld_tolerance: float = 0.0,
    check: bool = True,
) -> MassProperties:
    """Mass properties of the homogeneous solid bounded by a triangle mesh, or of its
    surface as a thin shell.

    Parameters
    ----------
    mesh : Mesh, (vertices, faces) pair, or object with ``.vertices`` and ``.faces``
        ``vertices`` (n, 3) float, ``faces`` (m, 3) int, wound counter-clockwise seen
        from outside.
    density : float or str, default 1.0
        ``M/L³``: a number, or a material name (``"steel"``, ``"aluminium"``, ``"PLA"``...
        see ``massprop.MATERIALS``, kg/m³, which needs a unit). Ignored when ``mass`` is
        given.
    mass : float, optional
        Sets the mass (``M``); the density becomes ``mass / volume``.
    unit : {"m", "cm", "mm", "um", "in", "ft"}, optional
        The mesh's length unit. With a unit (given, or declared by a glTF or 3MF file)
        results are SI (m, kg, kg·m²) and ``density`` is kg/m³.
    mode : {"solid", "shell"}
        ``"shell"`` puts the mass on the surface (thin-walled parts, sheet metal, open
        meshes): give ``thickness`` (``L``; areal density = density × thickness) or
        ``areal_density`` (``M/L²``) or ``mass``.
    close_holes : bool
        Close each hole by a fan of triangles around its centroid before integrating
        (the report says how many and how much area).
    hull : bool
        Use the convex hull of the vertices instead of the mesh.
    weld_tolerance : float
        Vertices closer than this (``L``) count as one for the topology checks; the
        integrated geometry is never moved.
    check : bool, default True
        Check the surface first (re-orienting an inside-out or inconsistently wound
        closed mesh with a warning, refusing an open one). ``False`` integrates as given.

    Raises
    ------
    MeshError
        For bad arrays, or a surface that does not bound a solid (the message gives the
        counts of boundary, non-manifold and inconsistent edges, and the options).
    MassPropError
        For a bad density, mass, unit, mode or thickness.
    """
    v, f = as_arrays(mesh)
    if mode not in MODES:
        raise MassPropError(f"mode must be 'solid' or 'shell', got {mode!r}")
    u = resolve_unit(unit, getattr(mesh, "unit", None))
    s = u.metres if u is not None else 1.0
    rho = resolve_density(density, u)
    if mass is not None and not (np.isfinite(mass) and mass > 0):
        raise MassPropError(f"mass must be positive and finite, got {mass}")
    shell = mode == "shell"
    thick = None
    if shell:
        if thickness is not None:
            if not (np.isfinite(thickness) and thickness > 0):
                raise MassPropError(f"thickness must be positive and finite, got {thickness}")
            thick = float(thickness) * s
            final = rho * thick
        elif areal_density is not None:
            final = resolve_density(float(areal_density), u)
        elif mass is None:
            raise MassPropError(
                "shell mode needs thickness= (with density) or areal_density= or mass="
            )
        else:
            final = 1.0
    else:
        if thickness is not None or areal_density is not None:
            raise MassPropError("thickness and areal_density apply to mode='shell' only")
        final = rho
    d, report = _core.mass_properties(
        v, f, 1.0, check, close_holes, hull, float(weld_tolerance), shell
    )
    d = _core.rescaled(d, s, final)
    props = MassProperties._from_core(
        d,
        unit="m" if u is not None else None,
        input_unit=u.symbol if u is not None else None,
        unit_source=u.source if u is not None else None,
        thickness=thick,
        check=CheckReport._from_core(report) if report is not None else None,
    )
    return props.with_mass(mass) if mass is not None else props


def moments(
    mesh: MeshLike,
    order: int,
    *,
    about: Union[str, Sequence[float]] = "origin",
    check: bool = True,
    close_holes: bool = False,
    hull: bool = False,
    weld_tolerance: float = 0.0,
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
        Check the surface as :func:`mass_properties` does: an open mesh raises
        :class:`MeshError`; an inside-out or inconsistently wound one is re-oriented with
        a :class:`UserWarning`.
    close_holes, hull, weld_tolerance
        The policies of :func:`mass_properties`.

    Returns
    -------
    dict mapping (p, q, r) to float, in ``L^(3+p+q+r)``, graded order.
    """
    result, notes = moments_with_warnings(
        mesh,
        order,
        about=about,
        check=check,
        close_holes=close_holes,
        hull=hull,
        weld_tolerance=weld_tolerance,
    )
    for note in notes:
        warnings.warn(note, stacklevel=2)
    return result


def moments_with_warnings(
    mesh: MeshLike,
    order: int,
    *,
    about: Union[str, Sequence[float]] = "origin",
    check: bool = True,
    close_holes: bool = False,
    hull: bool = False,
    weld_tolerance: float = 0.0,
) -> tuple[dict[tuple[int, int, int], float], list[str]]:
    """As :func:`moments`, returning the warnings as strings instead of issuing them."""
    if not isinstance(order, (int, np.integer)) or isinstance(order, bool) or order < 0:
        raise MassPropError(f"order must be a non-negative integer, got {order!r}")
    v, f = as_arrays(mesh)
    point: Union[str, list[float]]
    point = about if isinstance(about, str) else [float(x) for x in np.asarray(about).reshape(-1)]
    exps, vals, _, notes = _core.moments(
        v, f, int(order), point, False, check, close_holes, hull, float(weld_tolerance)
    )
    values = {(int(p), int(q), int(r)): float(x) for (p, q, r), x in zip(exps, vals)}
    return values, list(notes)
