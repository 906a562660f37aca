"""An inertial as plain numbers, and the closed forms of the primitive solids.

A :class:`Rigid` is the mass (kg), the centre of mass (m, in the link frame) and the
inertia tensor about the centre of mass in the link axes (kg·m², products as tensor
entries: ``Ixy = −∫ x y dm``), with the volume (m³) it was computed from when known.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np
import numpy.typing as npt

#: a float64 array: a point (3,) or a tensor (3, 3)
Floats = npt.NDArray[np.float64]


@dataclass
class Rigid:
    """mass : float (kg); com : (3,) float (m, link frame); inertia : (3, 3) float
    (kg·m², about the COM, link axes); volume : float or None (m³)."""

    mass: float
    com: Floats
    inertia: Floats
    volume: Optional[float] = None
    #: what the numbers were computed from (for the report)
    source: str = ""
    notes: list[str] = field(default_factory=list)

    def __add__(self, other: Rigid) -> Rigid:
        """The two bodies as one (the parallel-axis theorem about the joint COM)."""
        m = self.mass + other.mass
        if m == 0:
            return Rigid(0.0, np.zeros(3), np.zeros((3, 3)), _add(self.volume, other.volume))
        c = (self.mass * self.com + other.mass * other.com) / m
        inertia = self.about(c) + other.about(c)
        return Rigid(m, c, inertia, _add(self.volume, other.volume), _join(self, other))

    def about(self, point: npt.ArrayLike) -> Floats:
        """The inertia tensor about ``point`` (link axes)."""
        d = np.asarray(point, dtype=np.float64) - self.com
        return self.inertia + self.mass * (float(d @ d) * np.eye(3) - np.outer(d, d))

    def moved(self, rotation: np.ndarray, translation: np.ndarray) -> Rigid:
        """The body placed by ``p ↦ R p + t``."""
        r = np.asarray(rotation, dtype=float)
        return Rigid(
            self.mass,
            r @ self.com + np.asarray(translation, dtype=float),
            r @ self.inertia @ r.T,
            self.volume,
            self.source,
            list(self.notes),
        )

    def with_mass(self, mass: float) -> Rigid:
        """The same shape with another mass (density scaled)."""
        k = mass / self.mass if self.mass else 0.0
        return Rigid(mass, self.com, self.inertia * k, self.volume, self.source, list(self.notes))

    def principal(self) -> tuple[np.ndarray, np.ndarray]:
        """Principal moments (ascending) and axes (columns, right-handed)."""
        w, v = np.linalg.eigh((self.inertia + self.inertia.T) / 2)
        if np.linalg.det(v) < 0:
            v[:, 2] = -v[:, 2]
        return w, v

    def to_dict(self) -> dict[str, object]:
        return {
            "mass": self.mass,
            "center_of_mass": [float(x) for x in self.com],
            "inertia": [[float(x) for x in row] for row in self.inertia],
            "volume": self.volume,
            "source": self.source,
        }


def _add(a: Optional[float], b: Optional[float]) -> Optional[float]:
    return None if a is None or b is None else a + b


def _join(a: Rigid, b: Rigid) -> str:
    return a.source if a.source == b.source or not b.source else f"{a.source}; {b.source}"


def _solid(mass: float, diagonal: tuple[float, float, float], volume: float, what: str) -> Rigid:
    return Rigid(mass, np.zeros(3), np.diag(diagonal).astype(float), volume, what)


def box(size: tuple[float, float, float], density: float) -> Rigid:
    """A box of full edge lengths ``size`` (m), centred, edges along the axes."""
    x, y, z = size
    v = x * y * z
    m = density * v
    return _solid(
        m, (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12), v, "box"
    )


def cylinder(radius: float, length: float, density: float) -> Rigid:
    """A cylinder along z, centred."""
    v = math.pi * radius * radius * length
    m = density * v
    side = m * (3 * radius * radius + length * length) / 12
    return _solid(m, (side, side, m * radius * radius / 2), v, "cylinder")


def sphere(radius: float, density: float) -> Rigid:
    """A ball, centred."""
    v = 4 / 3 * math.pi * radius**3
    m = density * v
    i = 0.4 * m * radius * radius
    return _solid(m, (i, i, i), v, "sphere")


def ellipsoid(radii: tuple[float, float, float], density: float) -> Rigid:
    """A solid ellipsoid of semi-axes ``radii`` along x, y, z, centred."""
    a, b, c = radii
    v = 4 / 3 * math.pi * a * b * c
    m = density * v
    return _solid(
        m,
        (m * (b * b + c * c) / 5, m * (a * a + c * c) / 5, m * (a * a + b * b) / 5),
        v,
        "ellipsoid",
    )


def capsule(radius: float, length: float, density: float) -> Rigid:
    """A cylinder of ``length`` along z capped by two half balls, centred."""
    r, h = radius, length
    vc = math.pi * r * r * h
    vs = 4 / 3 * math.pi * r**3
    mc, ms = density * vc, density * vs
    # each half ball's COM is 3r/8 from its flat face, which is h/2 from the centre
    side = mc * (3 * r * r + h * h) / 12 + ms * (2 * r * r / 5 + h * h / 4 + 3 * h * r / 8)
    axial = mc * r * r / 2 + ms * 2 * r * r / 5
    return _solid(mc + ms, (side, side, axial), vc + vs, "capsule")
