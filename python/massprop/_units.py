"""Length units and named materials, as the core defines them (one table, one rule).

A declared length unit makes every result SI: lengths in m, mass in kg, inertia in
kg·m², density in kg/m³ (kg/m² for a shell). Without one, results are in mesh units.
The material table gives nominal room-temperature densities in kg/m³; real alloys and
print settings vary by a few per cent, so pass a number when it matters.
"""

from __future__ import annotations

from typing import Union

from . import _core

#: Nominal densities, kg/m³ (``docs/materials.md`` has the table with sources).
MATERIALS: dict[str, float] = {name: rho for name, rho, _ in _core.materials()}

#: Where each density comes from.
MATERIAL_SOURCES: dict[str, str] = {name: src for name, _, src in _core.materials()}

#: The length units' symbols, as ``unit=`` and ``--unit`` take them.
UNITS: tuple[str, ...] = tuple(symbol for symbol, _ in _core.units())

#: Where the mass is, as ``mode=`` and ``--mode`` take it.
MODES: tuple[str, ...] = tuple(_core.modes())


def material_density(name: str) -> float:
    """The density of a named material, kg/m³ (case, spaces and underscores ignored);
    :class:`MassPropError` naming the known materials otherwise."""
    return _core.material_density(name)


def density_value(density: Union[float, str]) -> float:
    """A density given as a number or as a material's name (kg/m³), as a number."""
    return material_density(density) if isinstance(density, str) else float(density)
