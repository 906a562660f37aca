"""massprop: exact mass properties and 3D moments of any order of solids given as
triangle meshes.

>>> import massprop
>>> props = massprop.mass_properties(massprop.load("part.stl"), density=7850.0)  # doctest: +SKIP

Conventions are in ``docs/conventions.md``: ``I = ∫ (|r|² E − r rᵀ) dm`` about the centre
of mass in the mesh axes (``Ixy = −∫ x y dm``), principal moments ascending, principal
axes the columns of a proper rotation.
"""

from typing import TYPE_CHECKING, Any

from ._core import MassPropError, MeshError, MeshFormatError, Part, __version__, simd_path

# Each name is imported from its module when first used (PEP 562), so that a command
# that only prints numbers starts without numpy (``python -X importtime -m massprop``).
_WHERE = {
    "batch": "_batch",
    "Mesh": "_mesh",
    "convex_hull": "_mesh",
    "load": "_mesh",
    "PartProperties": "_parts",
    "mass_properties_per_part": "_parts",
    "split_parts": "_parts",
    "Gradients": "_gradients",
    "gradients": "_gradients",
    "Motions": "_gradients",
    "moment_gradients": "_gradients",
    "vjp": "_gradients",
    "Picture": "_picture",
    "EquivalentBox": "_primitives",
    "EquivalentEllipsoid": "_primitives",
    "equivalent_box": "_primitives",
    "equivalent_ellipsoid": "_primitives",
    "CheckReport": "_props",
    "ErrorBounds": "_props",
    "InputSensitivity": "_props",
    "MassProperties": "_props",
    "check": "_props",
    "mass_properties": "_props",
    "moments": "_props",
    "view": "_props",
    "read_results": "_results",
    "write_batch": "_results",
    "MATERIALS": "_units",
    "save": "formats",
}

if TYPE_CHECKING:
    from ._batch import batch
    from ._gradients import Gradients, Motions, gradients, moment_gradients, vjp
    from ._mesh import Mesh, convex_hull, load
    from ._parts import PartProperties, mass_properties_per_part, split_parts
    from ._picture import Picture
    from ._primitives import (
        EquivalentBox,
        EquivalentEllipsoid,
        equivalent_box,
        equivalent_ellipsoid,
    )
    from ._props import (
        CheckReport,
        ErrorBounds,
        InputSensitivity,
        MassProperties,
        check,
        mass_properties,
        moments,
        view,
    )
    from ._results import read_results, write_batch
    from ._units import MATERIALS
    from .formats import save


def __getattr__(name: str) -> Any:
    import importlib
    import importlib.util

    where = _WHERE.get(name)
    if where is not None:
        value = getattr(importlib.import_module(f".{where}", __name__), name)
    elif importlib.util.find_spec(f"{__name__}.{name}") is not None:
        value = importlib.import_module(f".{name}", __name__)  # a submodule, as before
    else:
        raise AttributeError(f"module 'massprop' has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


__all__ = [
    "CheckReport",
    "EquivalentBox",
    "EquivalentEllipsoid",
    "ErrorBounds",
    "Gradients",
    "InputSensitivity",
    "MATERIALS",
    "MassPropError",
    "MassProperties",
    "Mesh",
    "Motions",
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
    "gradients",
    "load",
    "mass_properties",
    "mass_properties_per_part",
    "moment_gradients",
    "moments",
    "read_results",
    "save",
    "simd_path",
    "split_parts",
    "view",
    "vjp",
    "write_batch",
]
