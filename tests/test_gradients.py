"""massprop.gradients and massprop.vjp on real meshes: each Jacobian against central
differences of massprop.mass_properties (an independent path: the compensated kernel,
not the gradient code), the vector–Jacobian product against the Jacobian contracted,
and the errors. The exact-arithmetic checks are in
crates/massprop/tests/integration/gradients.rs."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import MESHES

import massprop


@pytest.fixture(scope="module")
def cow():
    m = massprop.load(MESHES / "cow.obj")
    return massprop.Mesh(m.vertices.copy(), m.faces.copy())


def props(v, f, density):
    return massprop.mass_properties((v, f), density=density)


def test_shapes_and_central_differences(cow):
    v, f = cow.vertices, cow.faces
    n = len(v)
    g = massprop.gradients(cow, density=2.0)
    assert g.volume.shape == (n, 3) and g.mass.shape == (n, 3)
    assert g.center_of_mass.shape == (3, n, 3) and g.inertia.shape == (3, 3, n, 3)
    assert not g.volume.flags.writeable
    np.testing.assert_array_equal(g.mass, 2.0 * g.volume)
    p = props(v, f, 2.0)
    h = 1e-5 * np.ptp(v, axis=0).max()
    for k in (0, n // 3, n - 1):
        for j in range(3):
            up, down = v.copy(), v.copy()
            up[k, j] += h
            down[k, j] -= h
            a, b = props(up, f, 2.0), props(down, f, 2.0)
            dv = (a.volume - b.volume) / (2 * h)
            dc = (np.asarray(a.center_of_mass) - b.center_of_mass) / (2 * h)
            di = (np.asarray(a.inertia) - b.inertia) / (2 * h)
            scale_v = np.abs(g.volume).max()
            assert g.volume[k, j] == pytest.approx(dv, abs=1e-6 * scale_v)
            np.testing.assert_allclose(
                g.center_of_mass[:, k, j], dc, rtol=0, atol=1e-6 * np.abs(g.center_of_mass).max()
            )
            np.testing.assert_allclose(
                g.inertia[:, :, k, j], di, rtol=0, atol=1e-6 * np.abs(g.inertia).max()
            )
    # translating every vertex: the centre of mass follows, nothing else changes
    np.testing.assert_allclose(g.center_of_mass.sum(axis=1), np.eye(3), atol=1e-10)
    assert np.abs(g.volume.sum(axis=0)).max() <= 1e-12 * np.abs(g.volume).sum()
    del p


def test_vjp_is_the_jacobian_contracted(cow):
    rng = np.random.default_rng(3)
    dc, di = rng.normal(size=3), rng.normal(size=(3, 3))
    g = massprop.gradients(cow, density="aluminium")
    want = 0.7 * g.volume - 0.2 * g.mass
    want += np.einsum("i,ikj->kj", dc, g.center_of_mass) + np.einsum("ab,abkj->kj", di, g.inertia)
    got = massprop.vjp(
        cow, density="aluminium", d_volume=0.7, d_mass=-0.2, d_center_of_mass=dc, d_inertia=di
    )
    assert got.shape == want.shape
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-10 * np.abs(want).max())


def test_errors_name_the_problem(cow):
    with pytest.raises(massprop.MassPropError, match="inside-out"):
        massprop.gradients((cow.vertices, cow.faces[:, ::-1]))
    with pytest.raises(massprop.MassPropError, match="density"):
        massprop.gradients(cow, density=-1.0)
    with pytest.raises(massprop.MassPropError, match=r"shape \(3,\)"):
        massprop.vjp(cow, d_center_of_mass=[1.0, 2.0])
    with pytest.raises(massprop.MeshError):
        massprop.gradients((cow.vertices, cow.faces + len(cow.vertices)))


def rotation(k, angle):
    """The rotation by ``angle`` about axis ``k`` (Rodrigues: 1 + sin θ K + (1 − cos θ) K²)."""
    e = np.eye(3)[k]
    K = np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def test_principal_moments_and_motions_against_differences(cow):
    v, f = cow.vertices, cow.faces
    rho = 1.5
    g = massprop.gradients(cow, density=rho)
    p = props(v, f, rho)
    lam = np.asarray(p.principal_moments)
    h = 1e-5 * np.ptp(v, axis=0).max()
    for k in (1, len(v) // 2):
        for j in range(3):
            up, down = v.copy(), v.copy()
            up[k, j] += h
            down[k, j] -= h
            d = (
                np.asarray(props(up, f, rho).principal_moments)
                - props(down, f, rho).principal_moments
            ) / (2 * h)
            np.testing.assert_allclose(
                g.principal_moments[:, k, j],
                d,
                rtol=0,
                atol=1e-6 * np.abs(g.principal_moments).max(),
            )
    m = g.motions
    # density: the mass grows by V, the inertia by I/ρ
    a, b = props(v, f, rho + 1e-3), props(v, f, rho - 1e-3)
    assert m.density_mass == pytest.approx((a.mass - b.mass) / 2e-3, rel=1e-9)
    np.testing.assert_allclose(
        m.density_inertia, (np.asarray(a.inertia) - b.inertia) / 2e-3, rtol=0, atol=1e-9 * lam.max()
    )
    # a uniform scale about the origin
    e = 1e-6
    a, b = props(v * (1 + e), f, rho), props(v * (1 - e), f, rho)
    assert m.scale_volume == pytest.approx((a.volume - b.volume) / (2 * e), rel=1e-7)
    np.testing.assert_allclose(
        m.scale_center_of_mass,
        (np.asarray(a.center_of_mass) - b.center_of_mass) / (2 * e),
        rtol=1e-7,
    )
    np.testing.assert_allclose(
        m.scale_inertia,
        (np.asarray(a.inertia) - b.inertia) / (2 * e),
        rtol=0,
        atol=1e-6 * lam.max(),
    )
    # a rotation about each axis through the origin
    for k in range(3):
        a, b = props(v @ rotation(k, e).T, f, rho), props(v @ rotation(k, -e).T, f, rho)
        dc = (np.asarray(a.center_of_mass) - b.center_of_mass) / (2 * e)
        di = (np.asarray(a.inertia) - b.inertia) / (2 * e)
        np.testing.assert_allclose(
            m.rotation_center_of_mass[k], dc, rtol=0, atol=1e-7 * np.abs(p.center_of_mass).max()
        )
        np.testing.assert_allclose(m.rotation_inertia[k], di, rtol=0, atol=1e-6 * lam.max())


def test_the_stand_example_converges():
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parent.parent / "examples" / "stand.py"
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    distances = [
        float(line.split("distance ")[1].split()[0]) for line in lines if "distance" in line
    ]
    # the objective falls at every step, to within 1e-9 of the feet's middle
    assert (
        all(b < a for a, b in zip(distances, distances[1:], strict=False)) and distances[-1] < 1e-9
    )


def test_moment_jacobians_of_order_4_are_the_exact_derivatives():
    """Against exact rational arithmetic: the moments are polynomials of degree ≤ order + 1
    in each coordinate, so a seven-point central difference of the exact moments
    (tests/oracle.py, Fractions) at a power-of-two step is their exact derivative."""
    from fractions import Fraction

    from conftest import lumpy, tetrahedron
    from oracle import exact_moments

    weights = [(-3, -1), (-2, 9), (-1, -45), (1, 45), (2, -9), (3, 1)]
    for v, f in [tetrahedron(), lumpy(3, 2)]:
        v = np.asarray(v, dtype=float) + np.array([0.25, -0.5, 0.75])
        about = (0.5, 0.25, -0.125)
        jac = massprop.moment_gradients((v, f), 4, about=about)
        assert len(jac) == 35 and all(j.shape == v.shape for j in jac.values())
        h = 2.0**-10
        rng = np.random.default_rng(1)
        for vertex, k in {(int(rng.integers(len(v))), int(rng.integers(3))) for _ in range(4)}:
            total = {e: Fraction(0) for e in jac}
            for step, w in weights:
                moved = v.copy()
                moved[vertex, k] += step * h
                m = exact_moments(moved - np.array(about), f, 4)
                for e in jac:
                    total[e] += w * m[e]
            for e, j in jac.items():
                want = float(total[e] / (60 * Fraction(h)))
                assert j[vertex, k] == pytest.approx(want, rel=1e-12, abs=1e-14), (e, vertex, k)


def test_area_and_point_inertia_jacobians(cow):
    v, f = cow.vertices, cow.faces
    point = np.array([0.3, -0.1, 0.2])
    g = massprop.gradients((v, f), density=2.0, point=point)
    assert g.area.shape == v.shape and g.inertia_wrt_point.shape == (3, 3) + v.shape
    assert massprop.gradients((v, f)).inertia_wrt_point is None
    h = 1e-6
    for vertex, k in [(0, 0), (100, 2), (len(v) - 1, 1)]:
        plus, minus = v.copy(), v.copy()
        plus[vertex, k] += h
        minus[vertex, k] -= h
        p = massprop.mass_properties((plus, f), density=2.0, check=False)
        m = massprop.mass_properties((minus, f), density=2.0, check=False)
        assert g.area[vertex, k] == pytest.approx((p.area - m.area) / (2 * h), rel=1e-5, abs=1e-9)
        want = (p.inertia_at(point) - m.inertia_at(point)) / (2 * h)
        np.testing.assert_allclose(g.inertia_wrt_point[:, :, vertex, k], want, rtol=1e-5, atol=1e-7)
