"""massprop: exact mass properties and 3D moments of any order of solids given as
triangle meshes.

>>> import massprop
>>> props = massprop.mass_properties(massprop.load("part.stl"), density=7850.0)  # doctest: +SKIP

Conventions are in ``docs/conventions.md``: ``I = ∫ (|r|² E − r rᵀ) dm`` about the centre
of mass in the mesh axes (``Ixy = −∫ x y dm``), principal moments ascending, principal
axes the columns of a proper rotation.
"""

from ._batch import batch
from ._core import MassPropError, MeshError, MeshFormatError, Part, __version__, simd_path
from ._mesh import Mesh, convex_hull, load
from ._parts import PartProperties, mass_properties_per_part, split_parts
from ._picture import Picture
from ._primitives import (
    EquivalentBox,
    EquivalentEllipsoid,
    equivalent_box,
    equivalent_ellipsoid,
)
from ._props import CheckReport, MassProperties, check, mass_properties, moments, view
from ._results import read_results, write_batch
from ._units import MATERIALS
from .formats import save

__all__ = [
    "CheckReport",
    "EquivalentBox",
    "EquivalentEllipsoid",
    "MATERIALS",
    "MassPropError",
    "MassProperties",
    "Mesh",
    "Part",
    "PartProperties",
    "Picture",
    "MeshError",
    "MeshFormatError",
    "__version__",
    "batch",
    "check",
    "convex_hull",
    "equivalent_box",
    "equivalent_ellipsoid",
    "load",
    "mass_properties",
    "mass_properties_per_part",
    "moments",
    "read_results",
    "save",
    "simd_path",
    "split_parts",
    "view",
    "write_batch",
]
