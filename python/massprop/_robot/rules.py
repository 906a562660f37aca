"""What each simulator does with an authored inertial: ``accept`` it as written,
``alter`` it (replace, clamp or compute another) or ``reject`` the model. The rules,
with their sources, are in ``docs/robots.md``; the tests check each against the
simulators installed (MuJoCo, Drake, PyBullet)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from .model import Link

#: MuJoCo's mjMINVAL: the least mass and principal moment of a moving body
MJ_MINVAL = 1e-15
#: Drake's RotationalInertia::CouldBePhysicallyValid precision (16 ε)
DRAKE_PRECISION = 16 * 2.220446049250313e-16
#: gz-math MassMatrix3's default tolerance (in units of ε)
GZ_TOLERANCE = 10

SIMULATORS = ("mujoco", "drake", "bullet", "physx", "gazebo")


@dataclass
class Verdict:
    """``action`` is ``accept``, ``alter`` or ``reject``; ``why`` says what it does."""

    action: str
    why: str


@dataclass
class Options:
    """The model's own settings that change a simulator's rules (MJCF ``<compiler>``)."""

    balanceinertia: bool = False
    boundmass: float = 0.0
    boundinertia: float = 0.0
    #: bodies without joints fused into their parents (MuJoCo's default for a URDF)
    fusestatic: bool = True


def moments(inertia: np.ndarray) -> np.ndarray:
    """Principal moments, ascending."""
    return np.linalg.eigvalsh((inertia + inertia.T) / 2)


def triangle_gap(lam: np.ndarray) -> float:
    """``λ1 + λ2 − λ3`` of ascending moments: negative when the inequality fails."""
    return float(lam[0] + lam[1] - lam[2])


def physically_valid(mass: float, inertia: np.ndarray) -> tuple[bool, str]:
    """Positive mass, positive principal moments, the triangle inequality (Drake's
    tolerance); the reason when not."""
    if not (math.isfinite(mass) and np.all(np.isfinite(inertia))):
        return False, "a number is not finite"
    if mass <= 0:
        return False, f"mass {mass:.6g} is not positive"
    if not np.allclose(
        inertia, inertia.T, rtol=0, atol=1e-12 * max(1e-300, float(np.abs(inertia).max()))
    ):
        return False, "the tensor is not symmetric"
    lam = moments(inertia)
    eps = _drake_epsilon(lam)
    if lam[0] <= 0 and not lam[0] >= -eps:
        return False, f"principal moment {lam[0]:.6g} is negative"
    if lam[0] <= 0:
        return False, f"principal moment {lam[0]:.6g} is not positive"
    if triangle_gap(lam) < -eps:
        return False, (
            f"principal moments {lam[0]:.6g} + {lam[1]:.6g} < {lam[2]:.6g}: the triangle "
            "inequality fails (no mass distribution has them)"
        )
    return True, ""


def _drake_epsilon(lam: np.ndarray) -> float:
    return DRAKE_PRECISION * max(1.0, 2 * float(np.abs(lam).max()))


def verdicts(link: Link, kind: str, options: Optional[Options] = None) -> dict[str, Verdict]:
    """Each simulator's verdict on ``link``'s authored inertial, the model being of
    ``kind`` (``urdf``, ``sdf`` or ``mjcf``)."""
    o = options or Options()
    a = link.authored
    if a is None:
        return _missing(link, kind)
    m, inertia = a.rigid.mass, a.rigid.inertia
    if not (math.isfinite(m) and np.all(np.isfinite(inertia))):
        bad = Verdict("reject", "a number is not finite")
        return {s: bad for s in SIMULATORS}
    lam = moments(inertia)
    return {
        "mujoco": _mujoco(link, m, lam, o),
        "drake": _drake(m, lam),
        "bullet": _bullet(link, m, lam),
        "physx": _physx(m, lam),
        "gazebo": _urdf_massless(link) if kind == "urdf" and m <= 0 else _gazebo(m, lam),
    }


def _missing(link: Link, kind: str) -> dict[str, Verdict]:
    if kind == "usd" and link.from_geoms:
        # UsdPhysics: a mass that is not authored is computed from the colliders
        usd = Verdict(
            "accept",
            "no physics:mass: computed from the colliders and their densities (UsdPhysics)",
        )
        return {s: usd for s in SIMULATORS}
    if kind == "sdf" and link.from_geoms:
        auto = Verdict(
            "alter",
            '<inertial auto="true">: only libsdformat 14+ (Gazebo Harmonic) computes it from the collisions',
        )
        gz = Verdict(
            "accept", '<inertial auto="true">: computed from the collisions and their densities'
        )
        return {"mujoco": auto, "drake": auto, "bullet": auto, "physx": auto, "gazebo": gz}
    if kind == "mjcf" and link.from_geoms:
        mj = Verdict("accept", "no <inertial>: MuJoCo computes it from the body's geoms")
    elif kind == "mjcf":
        mj = Verdict(
            "reject" if link.moving else "accept", 'no <inertial> and inertiafromgeom="false"'
        )
    elif any(s.role == "collision" for s in link.shapes):
        mj = Verdict(
            "alter", "no <inertial>: MuJoCo computes it from the collision geoms (density 1000)"
        )
    elif link.moving:
        mj = Verdict(
            "reject",
            "no <inertial> and no collision geometry (MuJoCo discards a URDF's visuals): mass 0, and mass and inertia of moving bodies must be larger than mjMINVAL",
        )
    else:
        mj = Verdict("accept", "no <inertial>: a fixed massless frame, fused into its parent")
    zero = "no <inertial>: mass 0 and no inertia, the format's default"
    return {
        "mujoco": mj,
        "drake": Verdict(
            "alter" if link.moving else "accept",
            zero
            + (": a moving massless body makes the mass matrix singular" if link.moving else ""),
        ),
        "bullet": Verdict("alter", "no <inertial>: PyBullet uses mass 1 and inertia diag(1, 1, 1)"),
        "physx": Verdict(
            "alter",
            "no inertial: PhysX computes mass and inertia from the colliders (density 1000)",
        ),
        "gazebo": _urdf_massless(link)
        if kind == "urdf"
        else Verdict(
            "alter",
            "no <inertial>: SDFormat's default, mass 1 and inertia diag(1, 1, 1)"
            if kind == "sdf"
            else "no <inertial>: a conversion to SDFormat drops or merges the link",
        ),
    }


def _mujoco(link: Link, m: float, lam: np.ndarray, o: Options) -> Verdict:
    if link.moving and (m < MJ_MINVAL or lam[0] < MJ_MINVAL):
        if lam[0] < 0:
            return Verdict(
                "reject", f"inertia must have positive eigenvalues (smallest {lam[0]:.6g})"
            )
        if o.boundmass > 0 and o.boundinertia > 0:
            return Verdict(
                "alter", f"boundmass {o.boundmass:g} / boundinertia {o.boundinertia:g} raise them"
            )
        return Verdict(
            "reject",
            f"mass and inertia of moving bodies must be larger than mjMINVAL = {MJ_MINVAL:g}",
        )
    if lam[0] < 0:
        return Verdict("reject", f"inertia must have positive eigenvalues (smallest {lam[0]:.6g})")
    if triangle_gap(lam) < 0:
        if o.balanceinertia:
            return Verdict(
                "alter", f"balanceinertia sets all three moments to their mean, {lam.mean():.6g}"
            )
        return Verdict(
            "reject",
            f"inertia must satisfy A + B >= C ({lam[0]:.6g} + {lam[1]:.6g} < {lam[2]:.6g}); use 'balanceinertia' to fix (it would set all three to {lam.mean():.6g})",
        )
    if link.moving and (m < o.boundmass or lam[0] < o.boundinertia):
        return Verdict("alter", "boundmass / boundinertia raise the mass or the smallest moment")
    return Verdict("accept", "")


def _drake(m: float, lam: np.ndarray) -> Verdict:
    eps = _drake_epsilon(lam)
    if m < 0 or (m == 0 and float(np.abs(lam).max()) > 0):
        return Verdict(
            "alter",
            f"mass {m:.6g}: re-expressing the inertia needs mass > 0; the parser warns and replaces it",
        )
    if lam[0] < -eps:
        return Verdict(
            "alter",
            f"principal moment {lam[0]:.6g} is negative: CouldBePhysicallyValid() fails, the parser warns and replaces the inertia",
        )
    if triangle_gap(lam) < -eps:
        return Verdict(
            "alter",
            "the principal moments fail the triangle inequality: CouldBePhysicallyValid() fails, the parser warns and replaces the inertia",
        )
    return Verdict("accept", "")


def _bullet(link: Link, m: float, lam: np.ndarray) -> Verdict:
    # PyBullet with URDF_USE_INERTIA_FROM_FILE (without it, the collision shapes' AABB
    # gives the tensor whatever the file says)
    if m <= 0 and link.moving:
        return Verdict("alter", "mass 0: Bullet makes the link static")
    if lam[0] < 0 or triangle_gap(lam) < 0:
        return Verdict("alter", "bad inertia tensor properties: Bullet sets the inertia to zero")
    return Verdict("accept", "")


def _physx(m: float, lam: np.ndarray) -> Verdict:
    if m < 0 or lam[0] < 0:
        return Verdict(
            "reject", "PxRigidBody::setMass / setMassSpaceInertiaTensor refuse negative values"
        )
    if m == 0 or lam[0] == 0:
        return Verdict("alter", "PhysX reads a zero mass or moment as infinite")
    return Verdict(
        "accept",
        ""
        if triangle_gap(lam) >= 0
        else "accepted, though the triangle inequality fails (PhysX does not check it)",
    )


def _urdf_massless(link: Link) -> Verdict:
    """Gazebo loads a URDF through sdformat's URDF→SDF conversion (``parser_urdf.cc``,
    ``CreateSDF``): a link without an inertial or with mass ≤ 0 is merged into its
    parent when its fixed joint is reduced (a frame: accepted), kept when it is the
    ``world`` link; otherwise it is "not modeled in sdf", with the joints and links below
    it."""
    if link.name == "world" or link.parent == "lumped":
        why = (
            "the world link"
            if link.name == "world"
            else "massless on a fixed joint: merged into its parent (fixed-joint reduction)"
        )
        return Verdict("accept", why)
    if link.merged_mass:
        return Verdict(
            "alter", "massless, it takes the mass of the links merged into it by fixed joints"
        )
    where = "the root link" if link.parent == "root" else "on a joint that is not reduced"
    return Verdict(
        "alter",
        f"massless ({where}): the URDF→SDF conversion leaves it and everything below it out ('urdf2sdf: link[{link.name}] is not modeled in sdf')",
    )


def _gazebo(m: float, lam: np.ndarray) -> Verdict:
    eps = GZ_TOLERANCE * 2.220446049250313e-16 * max(1.0, 2 * float(np.abs(lam).max()))
    if m <= 0:
        return Verdict(
            "reject", f'mass {m:.6g}: gz::math::MassMatrix3::IsValid() fails ("invalid inertia")'
        )
    if lam[0] < -eps or triangle_gap(lam) < -eps:
        return Verdict(
            "reject", "gz::math::MassMatrix3::IsValid() fails: the link has invalid inertia"
        )
    return Verdict("accept", "")
