"""Length units and named materials.

A declared length unit makes every result SI: lengths in m, mass in kg, inertia in
kg·m², density in kg/m³ (kg/m² for a shell). Without one, results are in mesh units.
The material table gives nominal room-temperature densities in kg/m³; real alloys and
print settings vary by a few per cent, so pass a number when it matters.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Union

from . import _core
from ._core import MassPropError

#: Nominal densities, kg/m³ (see ``docs/conventions.md`` for the table and sources).
MATERIALS: dict[str, float] = {
    "steel": 7850.0,
    "stainless-steel": 8000.0,
    "cast-iron": 7200.0,
    "aluminium": 2700.0,
    "aluminum": 2700.0,
    "titanium": 4430.0,
    "copper": 8960.0,
    "brass": 8500.0,
    "bronze": 8800.0,
    "lead": 11340.0,
    "gold": 19300.0,
    "pla": 1240.0,
    "abs": 1040.0,
    "petg": 1270.0,
    "nylon": 1140.0,
    "polycarbonate": 1200.0,
    "resin": 1180.0,
    "tpu": 1210.0,
    "water": 1000.0,
    "ice": 917.0,
    "oak": 750.0,
    "pine": 500.0,
    "concrete": 2400.0,
    "glass": 2500.0,
    "cfrp": 1600.0,
}


@dataclass(frozen=True)
class Unit:
    """A length unit: its symbol, its size in metres, and where it came from."""

    symbol: str
    metres: float
    source: str  # "argument" or "file"


def resolve_unit(unit: Optional[str], declared: Optional[str]) -> Optional[Unit]:
    """The unit given by the caller, else the one the file declares, else None."""
    if unit is not None:
        symbol, metres = _core.unit(str(unit))
        return Unit(symbol, metres, "argument")
    if declared is not None:
        symbol, metres = _core.unit(declared)
        return Unit(symbol, metres, "file")
    return None


def material_density(name: str) -> float:
    """The density of a named material, kg/m³ (case, spaces and underscores ignored)."""
    key = name.strip().lower().replace(" ", "-").replace("_", "-")
    try:
        return MATERIALS[key]
    except KeyError:
        known = ", ".join(sorted(MATERIALS))
        raise MassPropError(
            f"unknown material '{name}' (known: {known}); or give a density number"
        ) from None


def resolve_density(density: Union[float, str], unit: Optional[Unit]) -> float:
    """A positive density: a number as given, or a material's kg/m³ (which needs a unit,
    since a density per mesh unit³ would silently be off by the unit's cube)."""
    if isinstance(density, str):
        try:
            value = float(density)
        except ValueError:
            rho = material_density(density)
            if unit is None:
                raise MassPropError(
                    f"the density of '{density}' is {rho:g} kg/m^3: say what unit the mesh "
                    f"is in (unit='mm' / --unit mm) so it can be applied"
                ) from None
            return rho
        density = value
    x = float(density)
    if not (x == x and 0.0 < x < float("inf")):
        raise MassPropError(f"density must be positive and finite, got {density}")
    return x
