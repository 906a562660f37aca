"""The result classes: :class:`MassProperties`, the core's result with its exporters as
methods, and :class:`PartProperties`, one part of an assembly. The core makes every
result as a :class:`MassProperties` of this module (it is registered below).

Conventions (see ``docs/conventions.md``): lengths in the mesh unit ``L``, density in
``M/L³``, mass in ``M``, inertia in ``M·L²``. The inertia tensor is
``I = ∫ (|r|² E − r rᵀ) dm`` with ``r`` from the centre of mass, in the mesh axes, so
``Ixx = ∫(y² + z²) dm`` and ``Ixy = −∫ x y dm``.
"""

from __future__ import annotations

import copy
import json
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Optional, Union

from . import _core
from ._core import MassPropError

# the exporters and the pictures are imported where they are used: a command that only
# prints numbers (``massprop props FILE``) never loads numpy
if TYPE_CHECKING:
    from ._pictures.picture import Picture

__all__ = ["MassProperties", "PartProperties"]


class MassProperties(_core.MassProperties):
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
    error_bounds : ErrorBounds or None
        With ``error_bounds=True``, certified bounds on ``|returned − exact|`` for the
        vertices given, in the same units: ``volume`` and ``mass`` (float),
        ``center_of_mass`` (3,), ``inertia`` (3, 3), ``principal_moments`` (3,) and
        ``principal_axes`` (3,), an angle in radians per axis, ``inf`` for a repeated
        moment (``docs/error-bounds.md``). None otherwise, for a shell, for an
        assembly of several densities, and after ``with_density``/``with_mass``.
    input_sensitivity : InputSensitivity or None
        With ``input_sensitivity=...``, how far each result can move when the
        coordinates are uncertain by the precision they were stored with (same units;
        ``coordinate`` is the largest coordinate uncertainty). None otherwise.
    parts : list of PartProperties
        An assembly's parts, each integrated on its own with its own density (empty
        unless densities per part or ``parts=True`` were given).

    Methods ``inertia_at``, ``with_density``, ``with_mass``, ``units``, ``to_dict`` and
    ``+`` (the body made of both, by the parallel-axis theorem) run in the core; the
    exporters below are the functions of their own modules, given this result.
    """

    __slots__ = ()

    @property
    def parts(self) -> list[PartProperties]:
        """An assembly's parts, each on its own (see :class:`PartProperties`)."""
        return [PartProperties._of_row(r) for r in self._parts]

    def to_text(
        self,
        report_units: Union[None, str, Sequence[str]] = None,
        *,
        digits: bool = False,
        ascii: bool = False,
    ) -> str:
        """The figures as a person reads them, as ``massprop props`` prints them.

        Parameters
        ----------
        report_units : str or (str, str), optional
            A length unit (m, cm, mm, um, in, ft) and a mass unit (kg, g, lb):
            ``"mm,g"`` or ``("in", "lb")``; either may be left out. By default, lengths
            in the mesh's unit and grams below 1 kg, else kilograms (only for a result
            with a unit; without one the figures are in mesh units).
        digits : bool
            Each figure to the decimal place of its uncertainty (compute with
            ``error_bounds=True`` and ``input_sensitivity=True``); else 6 significant
            digits. ``to_dict`` has every digit, in SI.
        ascii : bool
            ``mm^3`` and ``g*mm^2`` instead of ``mm³`` and ``g·mm²``.
        """
        return str(self._table(report_units, digits, ascii)["text"])

    def to_tsv(
        self, report_units: Union[None, str, Sequence[str]] = None, *, digits: bool = False
    ) -> str:
        """The same table as tab-separated values (label, figures, unit), the figures
        as numbers a spreadsheet reads, in the report units (see :meth:`to_text`)."""
        return str(self._table(report_units, digits, False)["tsv"])

    def _table(
        self, report_units: Union[None, str, Sequence[str]], digits: bool, ascii: bool
    ) -> dict[str, Any]:
        units = report_units_text(report_units)
        return _core.readable(self, report_units=units, digits=digits, unicode=not ascii)

    def to_json(self, **kwargs: Any) -> str:
        """``json.dumps(self.to_dict())``; floats are written to round-trip exactly."""
        return json.dumps(self.to_dict(), **kwargs)

    def plot(
        self,
        mesh: Any,
        *,
        out: Optional[Union[str, os.PathLike[str]]] = None,
        shape: str = "ellipsoid",
        size: tuple[int, int] = (900, 700),
        views: str = "iso",
        title: Optional[str] = None,
    ) -> Picture:
        """A picture of ``mesh`` with these properties (as :func:`massprop.view` draws
        it): returns a :class:`massprop.Picture`; ``out=`` also saves it as PNG."""
        from ._pictures.picture import draw

        return draw(mesh, self, None, out=out, shape=shape, size=size, views=views, title=title)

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
        from ._export.robot import document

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
        from ._export.robot import document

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
        from ._export.robot import document

        frame = "principal" if principal else "mesh"
        return document(
            self, "mjcf", mesh_file, link=body, frame=frame, collision=collision, full=full
        )


def report_units_text(units: Union[None, str, Sequence[str]]) -> Optional[str]:
    """Report units as the core reads them: ``"mm,g"`` from ``"mm,g"`` or ``("mm", "g")``."""
    if units is None or isinstance(units, str):
        return units
    return ",".join(units)


# every result the core makes from now on is a MassProperties of this module
_core._register_result_class(MassProperties)


@dataclass(frozen=True)
class PartProperties:
    """One part of an assembly (a file part, or a solid body of the mesh), checked and
    integrated on its own with its own density.

    Attributes
    ----------
    name : str
        The part's name in the file (OBJ object/group/material, PLY colour ``#rrggbb``,
        glTF node, 3MF object, STL solid), or ``body k``.
    faces : int
        Its faces.
    properties : MassProperties or None
        Its properties in the result's units, None when it has none (see ``error``).
    error : str or None
        Why it has none (open, say).
    closed : bool
        Its surface on its own is a closed cycle.
    material : str or None
        The material its density came from, when it was named.
    bounds : ((3,) float, (3,) float) or None
        Lowest and highest corner of its bounding box, mesh frame, result units.
    overlaps : tuple of int
        The other parts whose volumes overlap this one's (the shared volume counts
        twice), by their index in the same list: the full list the one overlap warning
        summarises.
    """

    name: str
    faces: int
    properties: Optional[MassProperties]
    error: Optional[str] = None
    closed: bool = False
    material: Optional[str] = None
    bounds: Optional[tuple[tuple[float, ...], tuple[float, ...]]] = None
    overlaps: tuple[int, ...] = ()
    #: the core's record of the part (``massprop::record::result::part``)
    _record: Optional[dict[str, Any]] = field(default=None, repr=False, compare=False)

    @classmethod
    def _of_row(cls, row: Any) -> PartProperties:
        name, faces, closed, lo, hi, material, props, error, overlaps, record = row
        bounds = (tuple(lo), tuple(hi))
        return cls(name, faces, props, error, closed, material, bounds, tuple(overlaps), record)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict: the part's own properties (or ``error``), then its name,
        faces, closed, bounds, material and overlaps: the core's record of the part, the
        same as the whole's ``to_dict()["parts"]`` lists."""
        if self._record is None:
            raise MassPropError("this PartProperties was not made by massprop: it has no record")
        return copy.deepcopy(self._record)
