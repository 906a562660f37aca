"""The core's keywords for a request given as :func:`massprop.mass_properties`' options:
one translation, used by the API, the command line and the batch workers (which import
nothing heavier than the core)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Optional, Union

from ._core import MassPropError

Density = Union[float, str]


def request_of(
    mesh: Any,
    *,
    density: Union[Density, Mapping[str, Density]] = 1.0,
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
    **core: Any,
) -> dict[str, Any]:
    """The core's keywords for :func:`mass_properties`' options on ``mesh`` (None: a
    request checked before any mesh is read); ``core`` keywords (``order``...) pass
    through."""
    return {
        **core,
        "unit": None if unit is None else str(unit),
        "declared_unit": getattr(mesh, "unit", None),
        "declared_storage": getattr(mesh, "storage", None),
        **body_request(mesh, density, mass, default, parts),
        "mode": str(mode),
        "thickness": thickness,
        "areal_density": areal_density,
        "check": check,
        "error_bounds": bool(error_bounds),
        "input_sensitivity": input_sensitivity,
        "close_holes": close_holes,
        "hull": hull,
        "weld_tolerance": float(weld_tolerance),
    }


def body_request(
    mesh: Any,
    density: Union[Density, Mapping[str, Density]] = 1.0,
    mass: Union[None, float, Mapping[str, float]] = None,
    default: Optional[Density] = None,
    parts: bool = False,
) -> dict[str, Any]:
    """The core's keywords for a density (one, or one per part) and a mass (the
    whole's, or per part), with the mesh's named parts."""
    req: dict[str, Any] = {"parts": list(getattr(mesh, "parts", None) or [])}
    if isinstance(density, Mapping):
        req["part_density"] = {str(k): v for k, v in density.items()}
        req["density"] = 1.0 if default is None else default
        req["part_default"] = default is not None
    else:
        if default is not None:
            raise MassPropError(
                "default= is the density of the parts a density mapping does not name; "
                "it goes with density={part: value, ...}"
            )
        req["density"] = density
        req["part_default"] = True
    if isinstance(mass, Mapping):
        req["part_mass"] = {str(k): float(v) for k, v in mass.items()}
    else:
        req["mass"] = mass
    req["list_parts"] = bool(parts)
    return req
