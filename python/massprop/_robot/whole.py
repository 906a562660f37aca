"""The whole robot: total mass and centre of mass in the root frame at the zero
configuration (every joint at 0), and each link's share of the mass, for each column
of the report (authored, computed, and what a simulator loads)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from .model import Link
from .rigid import Rigid


@dataclass
class Total:
    """One column summed: ``mass`` (kg) of the links counted, ``com`` (m, root frame;
    None when a counted link cannot be placed), ``shares`` of the mass per link, and
    the links ``left_out`` with why."""

    column: str
    mass: float
    com: Optional[np.ndarray]
    counted: int
    shares: dict[str, float] = field(default_factory=dict)
    left_out: dict[str, str] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {
            "mass": self.mass,
            "center_of_mass": None if self.com is None else [float(x) for x in self.com],
            "links_counted": self.counted,
            "shares": self.shares,
            "left_out": self.left_out,
        }


def total(column: str, links: list[Link], inertials: list[tuple[Optional[Rigid], str]]) -> Total:
    """The sum of ``inertials`` (one per link, None with why it is left out)."""
    mass, moment, counted = 0.0, np.zeros(3), 0
    placed = True
    left_out: dict[str, str] = {}
    masses: dict[str, float] = {}
    for link, (r, why) in zip(links, inertials, strict=True):
        if r is None:
            left_out[link.name] = why
            continue
        counted += 1
        masses[link.name] = r.mass
        mass += r.mass
        if link.pose is None:
            placed = False
            continue
        rot, pos = link.pose
        moment += r.mass * (rot @ r.com + pos)
    com = moment / mass if placed and mass > 0 else None
    shares = {k: (m / mass if mass > 0 else 0.0) for k, m in masses.items()}
    return Total(column, mass, com, counted, shares, left_out)
