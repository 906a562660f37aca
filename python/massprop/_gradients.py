"""Exact first derivatives of the mass properties with respect to the vertices.

The moments are polynomials in the vertex coordinates (a sum over faces of integrals
over the tetrahedra they span with a local origin), so their derivatives are exact:
``∂V/∂a = (b × c) / 6`` for a face ``(a, b, c)``, and the centre of mass and the inertia
about it follow by the chain rule. Units: the mesh's length ``L``, the density's mass
``M`` (SI with a mesh in metres and a density in kg/m³). Products of inertia are tensor
entries (``Ixy = −∫ x y dm``), as everywhere in massprop. The triangles are taken as
given (no check, no repair): use :func:`massprop.check` first on a mesh of unknown
quality.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Optional, Union

import numpy as np

from . import _core
from ._units import density_value

if TYPE_CHECKING:
    from ._mesh import MeshLike


@dataclass(frozen=True)
class Motions:
    """Derivatives with respect to the density and to motions of the whole mesh, at the
    mesh as it is.

    Attributes
    ----------
    density_mass : float
        ``∂m/∂ρ = V`` (``L³``).
    density_inertia : (3, 3) float
        ``∂I/∂ρ = I/ρ``; volume and centre of mass do not depend on the density.
    scale_volume : float
        ``∂V/∂s = 3V`` for the mesh scaled by ``s`` about the origin, at ``s = 1``.
    scale_center_of_mass : (3,) float
        ``∂c/∂s = c``.
    scale_inertia : (3, 3) float
        ``∂I/∂s = 5I``.
    rotation_center_of_mass : (3, 3) float
        ``[k, i] = ∂c_i/∂ω_k`` for a rotation by the rotation vector ``ω`` about the
        origin at ``ω = 0``: ``e_k × c``. A translation ``t`` moves ``c`` by ``t`` and
        changes nothing else.
    rotation_inertia : (3, 3, 3) float
        ``[k, a, b] = ∂I_ab/∂ω_k = ([e_k]× I − I [e_k]×)_ab``.
    """

    density_mass: float
    density_inertia: np.ndarray
    scale_volume: float
    scale_center_of_mass: np.ndarray
    scale_inertia: np.ndarray
    rotation_center_of_mass: np.ndarray
    rotation_inertia: np.ndarray


@dataclass(frozen=True)
class Gradients:
    """The Jacobians; entry ``[..., k, j]`` is the derivative with respect to
    coordinate ``j`` of vertex ``k``.

    Attributes
    ----------
    volume : (n, 3) float
        ``∂V/∂v`` (``L²``).
    mass : (n, 3) float
        ``∂m/∂v = ρ ∂V/∂v`` (``M/L``).
    center_of_mass : (3, n, 3) float
        ``∂c_i/∂v_kj``.
    inertia : (3, 3, n, 3) float
        ``∂I_ab/∂v_kj``, the inertia tensor about the centre of mass (``M·L``).
    principal_moments : (3, n, 3) float
        ``∂λ_i/∂v_kj`` of the principal moments (ascending): ``uᵢᵀ ∂I uᵢ`` where
        ``λ_i`` is simple, NaN where it is repeated (within 1e-9 of the largest).
    area : (n, 3) float
        ``∂A/∂v`` of the surface area (``L``): ``(b − c) × n̂ / 2`` from each face
        ``(a, b, c)`` at its corner ``a``, cyclically; 0 from a degenerate face.
    motions : Motions
        The derivatives with respect to the density, a uniform scale and a rigid motion.
    inertia_wrt_point : (3, 3, n, 3) float or None
        With ``point=``, ``∂I_P/∂v_kj`` of the inertia about that fixed point (``M·L``):
        ``∂I_c + ∂m (|d|² E − d dᵀ) + m (2 (d·∂c) E − ∂c dᵀ − d ∂cᵀ)``, ``d = c − P``.
    """

    volume: np.ndarray
    mass: np.ndarray
    center_of_mass: np.ndarray
    inertia: np.ndarray
    principal_moments: np.ndarray
    area: np.ndarray
    motions: Motions
    inertia_wrt_point: Optional[np.ndarray] = None


def gradients(
    mesh: MeshLike, *, density: Union[float, str] = 1.0, point: Optional[Any] = None
) -> Gradients:
    """The Jacobians of volume, mass, centre of mass, inertia (about the centre of mass,
    and about ``point``), principal moments and surface area with respect to every
    vertex coordinate.

    Parameters
    ----------
    mesh : Mesh or (vertices (n, 3) float, faces (m, 3) int)
    density : float or str
        ``M/L³``, or a material name (kg/m³, for a mesh in metres).
    point : (3,) float, optional
        A fixed point (``L``): also the Jacobian of the inertia about it.

    Raises
    ------
    MassPropError
        For a mesh that encloses no positive volume (open, inside out) or a bad density.
    """
    from ._mesh import as_arrays

    v, f = as_arrays(mesh)
    at = None if point is None else [float(x) for x in point]
    (vol, mass, com, inertia, principal, area), (dm, di), (sv, sc, si), (rc, ri), about = (
        _core.gradients(v, f, density_value(density), at)
    )
    motions = Motions(dm, di, sv, sc, si, rc, ri)
    return Gradients(vol, mass, com, inertia, principal, area, motions, about)


def moment_gradients(
    mesh: MeshLike, order: int, *, about: Any = (0.0, 0.0, 0.0)
) -> dict[tuple[int, int, int], np.ndarray]:
    """The Jacobian of every volume moment ``m_pqr = ∫ (x − P)^p (y − P)^q (z − P)^r
    dV``, ``p + q + r ≤ order``, about a fixed point ``P``.

    Parameters
    ----------
    mesh : Mesh or (vertices (n, 3) float, faces (m, 3) int)
        Taken as given (no check, no repair).
    order : int
        Highest total degree, 0 to 40.
    about : (3,) float
        The fixed point ``P`` (``L``), the origin by default.

    Returns
    -------
    dict of (p, q, r) to (n, 3) float
        ``[k, j]`` is ``∂m_pqr/∂v_kj`` (``L^(p+q+r+2)``), exact: per face,
        ``det · S_α · α!/(n+3)!`` differentiated as dual numbers.
    """
    from ._mesh import as_arrays

    v, f = as_arrays(mesh)
    exps, jac = _core.moment_gradients(v, f, int(order), [float(x) for x in about])
    return {e: jac[i] for i, e in enumerate(exps)}


def vjp(
    mesh: MeshLike,
    *,
    density: Union[float, str] = 1.0,
    d_volume: float = 0.0,
    d_mass: float = 0.0,
    d_center_of_mass: Optional[Any] = None,
    d_inertia: Optional[Any] = None,
) -> np.ndarray:
    """``∂loss/∂v`` (n, 3) for a loss whose gradients with respect to the outputs are
    given: ``d_volume`` (float), ``d_mass`` (float), ``d_center_of_mass`` (3,) and
    ``d_inertia`` (3, 3); one pass over the faces, the Jacobians never formed."""
    from ._mesh import as_arrays

    v, f = as_arrays(mesh)
    c = np.zeros(3) if d_center_of_mass is None else np.asarray(d_center_of_mass, dtype=float)
    i = np.zeros((3, 3)) if d_inertia is None else np.asarray(d_inertia, dtype=float)
    if c.shape != (3,) or i.shape != (3, 3):
        raise _core.MassPropError(
            "d_center_of_mass must have shape (3,) and d_inertia (3, 3), "
            f"got {c.shape} and {i.shape}"
        )
    out: np.ndarray = _core.vjp(
        v, f, density_value(density), float(d_volume), float(d_mass), c.tolist(), i.tolist()
    )
    return out
