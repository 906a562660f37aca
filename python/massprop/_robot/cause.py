"""The vocabulary of the doctor's causes: a :class:`Cause` with its evidence, an
inertial as a file writes it (:class:`Written`), how far two inertials are from each
other over the tolerances, and the numbers as the evidence writes them. The causes
themselves are found by ``causes`` (the mistakes modelled forward) and ``signs`` (what
the authored numbers show on their own)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .model import Authored
from .rigid import Rigid

#: how far an authored inertial may be from the computed one and still agree with it
#: (mass and tensor relative; COM relative to the body's radius of gyration): meshes
#: simplified for collision and CAD's own tessellation differ by a few per cent
TOLERANCE = {"mass": 0.1, "com": 0.25, "inertia": 0.25}
#: a mistake explains the difference when its prediction is within this share of the
#: tolerances and three times closer than the computed inertial
MATCH = 0.5

CAUSES = (
    "unit_factor",
    "layout_swap",
    "product_sign",
    "rpy",
    "about_origin",
    "axis_order",
    "mirror_mismatch",
    "missing",
    "placeholder",
    "visual_counted",
    "density",
    "geometry_not_body",
    "primitive_fit",
)


@dataclass
class Cause:
    """``cause`` is one of :data:`CAUSES` (for ``--against``, of its own table);
    ``evidence`` the numbers that show it."""

    cause: str
    evidence: str

    def to_dict(self) -> dict[str, str]:
        return {"cause": self.cause, "evidence": self.evidence}


@dataclass
class Written:
    """An inertial as a file writes it: mass, COM, and the tensor in the axes of the
    authored inertial frame."""

    mass: float
    com: np.ndarray
    tensor: np.ndarray


def gyration_radius(r: Rigid) -> float:
    """The body's radius of gyration (m): the length COM errors are measured against."""
    return math.sqrt(max(float(np.trace(r.inertia)), 0.0) / (2 * r.mass)) if r.mass > 0 else 1.0


def distance(a: Written, b: Written, length: float, with_mass: bool) -> float:
    """How far ``a`` is from ``b``, each part over its tolerance (≤ 1: they agree)."""
    parts = [
        float(np.linalg.norm(a.com - b.com)) / max(length, 1e-300) / TOLERANCE["com"],
        float(np.linalg.norm(a.tensor - b.tensor))
        / max(float(np.linalg.norm(b.tensor)), 1e-300)
        / TOLERANCE["inertia"],
    ]
    if with_mass:
        parts.append(abs(a.mass - b.mass) / max(b.mass, 1e-300) / TOLERANCE["mass"])
    return max(parts)


def written_of(a: Authored) -> Written:
    return Written(a.rigid.mass, a.rigid.com, a.written)


def expected(a: Authored, c: Rigid) -> Written:
    """The computed inertial as the file should write it (in its inertial frame)."""
    r = a.rotation
    return Written(c.mass, c.com, r.T @ c.inertia @ r)


def vector(v: np.ndarray) -> str:
    """Three numbers as the reports write them: ``(a, b, c)``, 6 significant digits."""
    return "(" + ", ".join(f"{x:.6g}" for x in v) + ")"


def compared(got: float, want: float) -> str:
    """``got`` against ``want``, as the evidence says it."""
    return f"{got:.6g} where {want:.6g} is expected"
