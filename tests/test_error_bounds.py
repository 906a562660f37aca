"""Certified error bounds against exact arithmetic: rationals for the volume, centre and
tensor (tests/oracle.py), mpmath at 50 digits for the exact tensor's eigenproblem.

The bound must hold on every case (hypothesis searches thin, far-away, nearly
degenerate, scaled and mass-given bodies for a violation) and be useful: within 100× of
the actual error on typical meshes."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import numpy as np
import pytest
from conftest import MESHES, box, bracket, hollow, lumpy, rotation, tetrahedron
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from oracle import exact_mass_properties_fast as exact_mass_properties

import massprop

mpmath.mp.dps = 50
UNIT = {None: Fraction(1), "mm": Fraction(1, 1000), "in": Fraction(254, 10000)}


def exact(v, f, unit=None, density=1.0, mass=None):
    """The exact results in the result's units: volume, mass, centre, tensor."""
    e = exact_mass_properties(v, f)
    s = UNIT[unit]
    volume = e["volume"] * s**3
    rho = Fraction(mass) / volume if mass is not None else Fraction(density)
    return {
        "volume": volume,
        "mass": rho * volume,
        "center": [c * s for c in e["center"]],
        "inertia": [[x * rho * s**5 for x in row] for row in e["inertia"]],
    }


def actual_errors(p, want) -> dict[str, np.ndarray]:
    """|returned − exact| of each result; the principal moments and axes against the
    exact tensor's eigenpairs (mpmath), the axes as angles up to sign."""

    def off(x, y):
        return abs(float(Fraction(float(x)) - y))

    tensor = mpmath.matrix(
        [[mpmath.mpf(x.numerator) / x.denominator for x in r] for r in want["inertia"]]
    )
    lam, vec = mpmath.eigsy(tensor)
    order = sorted(range(3), key=lambda k: lam[k])
    angles = []
    for col, k in enumerate(order):
        q = [mpmath.mpf(float(p.principal_axes[i, col])) for i in range(3)]
        e = [vec[i, k] for i in range(3)]
        dot = abs(sum(a * b for a, b in zip(q, e, strict=True)))
        cross = mpmath.sqrt(
            (q[1] * e[2] - q[2] * e[1]) ** 2
            + (q[2] * e[0] - q[0] * e[2]) ** 2
            + (q[0] * e[1] - q[1] * e[0]) ** 2
        )
        angles.append(float(mpmath.atan2(cross, dot)))
    return {
        "volume": np.array(off(p.volume, want["volume"])),
        "mass": np.array(off(p.mass, want["mass"])),
        "center_of_mass": np.array([off(p.center_of_mass[k], want["center"][k]) for k in range(3)]),
        "inertia": np.array(
            [[off(p.inertia[i, j], want["inertia"][i][j]) for j in range(3)] for i in range(3)]
        ),
        "principal_moments": np.array(
            [
                abs(float(mpmath.mpf(float(p.principal_moments[c])) - lam[k]))
                for c, k in enumerate(order)
            ]
        ),
        "principal_axes": np.array(angles),
    }


def bounds_of(p) -> dict[str, np.ndarray]:
    b = p.error_bounds
    return {k: np.asarray(getattr(b, k)) for k in KEYS}


KEYS = ["volume", "mass", "center_of_mass", "inertia", "principal_moments", "principal_axes"]


def placed(v, seed: int, far: float):
    size = 0.5 * float(np.linalg.norm(v.max(0) - v.min(0)))
    return v @ rotation(seed).T + far * size * np.array([0.6, -0.48, 0.64])


def sliver(height: float):
    """A tetrahedron whose apex is ``height`` above its base: nearly degenerate."""
    v, f = tetrahedron()
    v = v.copy()
    v[3] = [0.3, 0.3, height]
    return v, f


BODIES = {
    "lumpy": lambda: lumpy(8, 1),
    "box": lambda: box((1.0, 0.75, 0.5), (0.3, -0.2, 0.1)),
    "bracket": lambda: bracket(0.3),
    "thin bracket": lambda: bracket(0.05),
    "hollow": lambda: hollow(*lumpy(6, 2), 0.02),
    "sliver": lambda: sliver(1e-6),
}


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    body=st.sampled_from(sorted(BODIES)),
    seed=st.integers(0, 50),
    far=st.sampled_from([0.0, 0.37, 1e3, 1e6, 1e8]),
    unit=st.sampled_from([None, "mm", "in"]),
    mass=st.sampled_from([None, 2.5]),
    density=st.sampled_from([1.0, 7850.0, 0.1]),
)
def test_the_bound_holds(body, seed, far, unit, mass, density):
    v, f = BODIES[body]()
    v = placed(v, seed, far)
    # a mass sets the density: the two are not given together
    given = {"mass": mass} if mass is not None else {"density": density}
    p = massprop.mass_properties((v, f), unit=unit, **given, error_bounds=True)
    got = actual_errors(p, exact(v, f, unit, density, mass))
    bound = bounds_of(p)
    for k in KEYS:
        assert np.all(got[k] <= bound[k]), (k, got[k], bound[k])


def test_repeated_moments_have_no_axis_bound():
    v, f = box((1.0, 1.0, 0.5))
    p = massprop.mass_properties((v, f), error_bounds=True)
    axes = p.error_bounds.principal_axes
    assert np.isinf(axes[0]) and np.isinf(axes[1]) and np.isfinite(axes[2])


TYPICAL = [
    ("cow", None),
    ("rocker-arm", None),
    ("lumpy", lambda: lumpy(10, 3)),
    ("bracket", lambda: bracket(0.3)),
]


@pytest.mark.parametrize("name,make", TYPICAL, ids=[t[0] for t in TYPICAL])
def test_the_bound_is_within_100x_of_the_actual_error(name, make):
    """Over placements (origin, 10³ and 10⁸ sizes away, rotated), the largest bound of
    each result is within 100× of the largest actual error."""
    if make is None:
        m = massprop.load(MESHES / f"{name}.obj")
        v0, f = np.asarray(m.vertices), np.asarray(m.faces)
    else:
        v0, f = make()
    worst = {k: 0.0 for k in KEYS}
    widest = {k: 0.0 for k in KEYS}
    for seed, far in [(1, 0.0), (2, 1e3), (3, 1e8)]:
        v = placed(v0, seed, far)
        p = massprop.mass_properties((v, f), error_bounds=True)
        got = actual_errors(p, exact(v, f))
        bound = bounds_of(p)
        for k in KEYS:
            assert np.all(got[k] <= bound[k]), (k, got[k], bound[k])
            worst[k] = max(worst[k], float(got[k].max()))
            widest[k] = max(widest[k], float(bound[k].max()))
    for k in KEYS:
        assert widest[k] <= 100 * worst[k], (k, widest[k], worst[k])


def test_a_planted_error_is_covered_and_measured():
    """The bound follows the returned numbers: props moved by a known amount by a change
    of density through the unit-less path must not keep the old bound."""
    v, f = lumpy(8, 4)
    p = massprop.mass_properties((v, f), error_bounds=True)
    assert p.error_bounds is not None
    assert p.with_density(2.0).error_bounds is None
    assert massprop.mass_properties((v, f)).error_bounds is None
    shell = massprop.mass_properties((v, f), mode="shell", thickness=0.01, error_bounds=True)
    assert shell.error_bounds is None


@pytest.mark.parametrize("inside_out", [False, True])
def test_a_thin_body_asking_for_bounds_has_the_bits_of_one_that_does_not(inside_out):
    # a thin body's moments come from the double-double pass; asking for the bounds
    # makes that pass once and shares it, which must not change a bit (inside out: the
    # turned-over surface's reference, through the prepared path)
    v, f = bracket(thickness=0.05)
    v = v + [1e4, -3e3, 7.0]
    if inside_out:
        f = f[:, ::-1].copy()
    c = (v.min(0) + v.max(0)) / 2  # the kernel's local origin: the bounding box's centre
    d = np.einsum("ij,ij->i", v[f[:, 0]] - c, np.cross(v[f[:, 1]] - c, v[f[:, 2]] - c))
    assert np.abs(d).sum() > 8 * abs(d.sum())  # past the thin-part threshold
    plain = massprop.mass_properties((v, f), density=2700.0)
    bounded = massprop.mass_properties((v, f), density=2700.0, error_bounds=True)
    assert bounded.error_bounds is not None and plain.error_bounds is None
    assert plain.volume > 0 and bool(plain.warnings) == inside_out == bool(bounded.warnings)
    pairs = [(plain, bounded)]
    if not inside_out:  # and unchecked, the caller vouching for the surface
        pairs.append(
            (
                massprop.mass_properties((v, f), density=2700.0, check=False),
                massprop.mass_properties((v, f), density=2700.0, check=False, error_bounds=True),
            )
        )
    for p, q in pairs:
        a, b = p.to_dict(), q.to_dict()
        for key in ("volume", "mass", "center_of_mass", "inertia", "principal_moments"):
            assert a[key] == b[key], key
