"""The cuboid and the ellipsoid with the same principal moments as a body (seed, part D)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from . import _core
from ._core import MassPropError, MassProperties
from ._mesh import FloatArray, Mesh

_SEGMENTS = 96


@dataclass(frozen=True)
class _Primitive:
    shape: str
    match: str
    center: FloatArray
    rotation: FloatArray
    mass: float
    inertia: FloatArray
    mesh: Mesh

    def _common(self) -> dict[str, Any]:
        return {
            "shape": self.shape,
            "match": self.match,
            "center": self.center.tolist(),
            # the list of the three axes, as `principal_axes` in the properties' dict
            "rotation": self.rotation.T.tolist(),
            "mass": self.mass,
            "inertia": self.inertia.tolist(),
            "conventions": {
                "rotation": "the primitive's three axes, one list each (the columns of its "
                "rotation matrix R, det +1), in the order of the dimensions; the same "
                "layout as principal_axes",
                "inertia": "about the primitive's centre, mesh axes; off-diagonal entries "
                "are -integral(x y dm)",
            },
        }


@dataclass(frozen=True)
class EquivalentBox(_Primitive):
    """A box centred at the centre of mass, aligned with the principal axes.

    Attributes
    ----------
    center : (3,) float
        Mesh frame, ``L``.
    rotation : (3, 3) float
        Columns are the box's axes (the body's principal axes); det +1.
    size : (3,) float
        Full edge lengths, ``size[i]`` along ``rotation[:, i]``, descending.
    mass : float
        The box's mass (the body's for ``match="mass"``, density × size product for
        ``match="density"``).
    inertia : (3, 3) float
        The box's inertia about its centre, mesh axes.
    mesh : Mesh
        The box as a closed mesh, placed and oriented.
    """

    size: Any = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {**self._common(), "size": self.size.tolist()}


@dataclass(frozen=True)
class EquivalentEllipsoid(_Primitive):
    """An ellipsoid centred at the centre of mass, aligned with the principal axes;
    ``semi_axes[i]`` lies along ``rotation[:, i]`` (descending). Other attributes as
    :class:`EquivalentBox`; ``mesh`` is finely tessellated."""

    semi_axes: Any = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {**self._common(), "semi_axes": self.semi_axes.tolist()}


def _fit(props: MassProperties, shape: str, match: str) -> dict[str, Any]:
    """The core's fit, as the keyword arguments common to both primitive classes plus
    ``dims``."""
    if not isinstance(props, MassProperties):
        raise MassPropError(f"expected MassProperties, got {type(props).__name__}")
    fit = _core.equivalent_primitive(props, shape, match, _SEGMENTS)
    return {
        "shape": shape,
        "match": match,
        "center": fit.center,
        "rotation": fit.rotation,
        "mass": fit.mass,
        "inertia": fit.inertia,
        "mesh": Mesh._of_core(*fit.mesh),
        "dims": fit.dims,
    }


def equivalent_box(props: MassProperties, *, match: str = "density") -> EquivalentBox:
    """The box with the same principal moments as the body.

    ``match="density"`` (the seed's): same density, the box's mass is its own volume times
    the density. ``match="mass"``: same mass (what physics engines use). A flat body has
    zero thickness with ``"mass"`` and no answer with ``"density"`` (MassPropError).
    """
    fit = _fit(props, "box", match)
    return EquivalentBox(size=fit.pop("dims"), **fit)


def equivalent_ellipsoid(props: MassProperties, *, match: str = "density") -> EquivalentEllipsoid:
    """The ellipsoid with the same principal moments as the body (semi-axes); ``match``
    as for :func:`equivalent_box`."""
    fit = _fit(props, "ellipsoid", match)
    return EquivalentEllipsoid(semi_axes=fit.pop("dims"), **fit)
