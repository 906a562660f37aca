"""The API façade: the functions that check a mesh, compute its mass properties and
moments, and draw it (the result classes are ``_result``'s). Each function is one call
into the core (``_core.compute`` or ``_core.check``), which validates the request and the
mesh once, checks the surface once and returns typed values.

Conventions (see ``docs/conventions.md``): lengths in the mesh unit ``L``, density in
``M/L³``, mass in ``M``, inertia in ``M·L²``. The inertia tensor is
``I = ∫ (|r|² E − r rᵀ) dm`` with ``r`` from the centre of mass, in the mesh axes, so
``Ixx = ∫(y² + z²) dm`` and ``Ixy = −∫ x y dm``.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any, Optional, Union, cast

from . import _core
from ._core import CheckReport, MeshError
from ._request import Density, request_of
from ._result import MassProperties

# numpy, the arrays and the pictures are imported where they are used: a command that
# only prints numbers (``massprop props FILE``) never loads them
if TYPE_CHECKING:
    from ._mesh import MeshLike
    from ._pictures.picture import Picture

__all__ = ["check", "mass_properties", "moments", "moments_with_warnings", "view"]


def check(mesh: MeshLike, *, weld_tolerance: float = 0.0) -> CheckReport:
    """Checks that a mesh (a Mesh, mesh-like arrays or a file's path) is the closed,
    outward surface of a solid.

    ``ok`` is true when the solid's mass properties are well defined as given: the
    surface is ``closed`` (a closed cycle: every edge is run as often in one direction as
    in the other, so parts may touch along edges shared by four faces) and its signed
    volume is positive. ``unbalanced_edges`` counts the edges that break the cycle
    (holes, fins, faces wound against their neighbours). Non-manifold edges and
    vertices, and zero-area faces, are reported but do not affect the integrals.
    """
    from ._mesh import as_arrays

    v, f = as_arrays(mesh)
    return _core.check(v, f, float(weld_tolerance))


def mass_properties(
    mesh: MeshLike,
    *,
    density: Union[None, Density, Mapping[str, Density]] = None,
    mass: Union[None, float, Mapping[str, float]] = None,
    default: Optional[Density] = None,
    parts: bool = False,
    unit: Optional[str] = None,
    mode: str = "solid",
    thickness: Optional[float] = None,
    areal_density: Optional[float] = None,
    close_holes: bool = False,
    hull: bool = False,
    weld_tolerance: float = 0.0,
    check: bool = True,
    error_bounds: bool = False,
    input_sensitivity: Union[bool, float, str] = False,
) -> MassProperties:
    """Mass properties of the homogeneous solid bounded by a triangle mesh, or of its
    surface as a thin shell.

    Parameters
    ----------
    mesh : Mesh, (vertices, faces) pair, object with ``.vertices`` and ``.faces``, or path
        ``vertices`` (n, 3) float, ``faces`` (m, 3) int, wound counter-clockwise seen
        from outside. A path (``str`` or ``os.PathLike``) is read by the core with its
        parts and declared unit, as :func:`massprop.load` reads it (``"-"``: standard
        input), without making arrays.
    density : float, str, or dict of str to float or str, optional
        ``M/L³`` (1 when neither it nor ``mass`` is given): a number, or a material name
        (``"steel"``, ``"aluminium"``, ``"PLA"``... see ``massprop.MATERIALS``, kg/m³,
        which needs a unit). Not with a mass for the whole body, which sets the density
        (give one or the other). A dict gives each part its own
        (``{"#a0a0a0": "steel", "grip": 1100}``): the parts are the file's
        (``mesh.parts``), else the solid bodies of the mesh (``"body 0"``,
        ``"body 1"``...); every name must be a part's.
    mass : float or dict of str to float, optional
        Sets the mass (``M``); the density becomes ``mass / volume``. A dict gives the
        known masses of some parts (their densities follow).
    default : float or str, optional
        With a density dict, the density of the parts it does not name (without it,
        every part must be named).
    parts : bool
        Also integrate each part on its own (``props.parts``), when they share one
        density (not with a mass for the whole body: give a mass per part). Parts
        touching along faces or edges are fine; parts whose volumes overlap are warned
        about by name.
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
    error_bounds : bool, default False
        Also certify the results of a solid: ``props.error_bounds`` (an
        :class:`ErrorBounds`) bounds ``|returned − exact|`` for the vertices given, for
        the volume, mass, centre of mass, inertia, principal moments and axes
        (``docs/error-bounds.md``). It costs one more pass over the faces in
        double-double. Not for shells or assemblies of several densities (None there).
    input_sensitivity : bool, float or {"float32", "float64", "text"}, default False
        Also measure how far each result can move when every coordinate is uncertain by
        the precision it was stored with: ``props.input_sensitivity`` (an
        :class:`InputSensitivity`), first order from the exact derivatives. ``True``
        takes the file's storage (a binary STL or glTF stores float32, a text format the
        digits it printed; known for a path or a :func:`load` ed mesh); a storage name
        applies that one; a number is one uncertainty for every coordinate (``L``).

    Raises
    ------
    MeshError
        For bad arrays, or a surface that does not bound a solid: the message gives the
        counts of boundary, non-manifold and inconsistent edges and the options;
        ``.report`` is the :class:`CheckReport` and ``.remedies`` the options by name
        (``"close_holes"``, ``"shell"``, ``"hull"``, ``"per_part"``).
    MassPropError
        For a bad density, mass, unit, mode or thickness (checked by the core, once,
        before the mesh is read).
    """
    path = os.fspath(mesh) if isinstance(mesh, (str, os.PathLike)) else None
    from ._step import is_step

    if path is not None and (path == "-" or is_step(path)):
        from ._mesh import load

        # standard input, as load reads it; a STEP file, as read_step does
        mesh, path = load(path), None
    request = request_of(
        None if path is not None else mesh,
        density=density,
        mass=mass,
        default=default,
        parts=parts,
        unit=unit,
        mode=mode,
        thickness=thickness,
        areal_density=areal_density,
        close_holes=close_holes,
        hull=hull,
        weld_tolerance=weld_tolerance,
        check=check,
        error_bounds=error_bounds,
        input_sensitivity=input_sensitivity,
    )
    if path is not None:
        # read by the core, its parts and unit with it: no array is made
        props, _, _, _ = _core.compute_file(path, **request)
        return cast(MassProperties, props)
    from ._mesh import as_arrays

    v, f = as_arrays(mesh)
    props, _, _, _ = _core.compute(v, f, **request)
    return cast(MassProperties, props)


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
    mesh : Mesh, mesh-like or path
        The closed, outward surface of a solid (a file's path is read by :func:`load`).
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
    import numpy as np

    from ._mesh import as_arrays

    v, f = as_arrays(mesh)
    point = about if isinstance(about, str) else [float(x) for x in np.asarray(about).reshape(-1)]
    _, m, _, notes = _core.compute(
        v,
        f,
        check=check,
        close_holes=close_holes,
        hull=hull,
        weld_tolerance=weld_tolerance,
        properties=False,
        order=order,
        about=point,
    )
    return cast(_core.Moments, m).to_dict(), list(notes)


def view(
    mesh: MeshLike,
    props: Optional[_core.MassProperties] = None,
    *,
    out: Optional[Union[str, os.PathLike[str]]] = None,
    shape: str = "ellipsoid",
    size: tuple[int, int] = (900, 700),
    views: str = "iso",
    title: Optional[str] = None,
    **options: Any,
) -> Picture:
    """A picture of the mesh and its mass properties.

    Parameters
    ----------
    mesh : Mesh or mesh-like
    props : MassProperties, optional
        Computed with ``options`` (as :func:`mass_properties`) when not given. A mesh
        that is not a closed solid is still drawn, with its holes, and without overlays.
    shape : {"ellipsoid", "box", "none"}
        The equivalent primitive drawn as a wireframe.
    size : (width, height)
        Pixels.
    views : {"iso", "three"}
        One isometric view, or the isometric view and the three principal-plane
        projections (looking along each principal axis) in a 2 × 2 grid.
    out : path, optional
        Also save as PNG.
    """
    from ._pictures.picture import draw

    failure = None
    if props is None:
        try:
            props = mass_properties(mesh, **options)
        except MeshError as err:
            failure = str(err)
    return draw(mesh, props, failure, out=out, shape=shape, size=size, views=views, title=title)
