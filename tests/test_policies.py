"""The policies for real, imperfect meshes, each against an independent derivation."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import MESHES, box, lumpy, rotation
from oracle import exact_mass_properties_fast

import massprop


def boundary_loops(f: np.ndarray) -> list[list[int]]:
    """Boundary loops traced from scratch: directed edges whose reverse is absent."""
    directed = {(int(a), int(b)) for t in f for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}
    nxt: dict[int, list[int]] = {}
    for a, b in directed:
        if (b, a) not in directed:
            nxt.setdefault(a, []).append(b)
    loops = []
    for start in sorted(nxt):
        while nxt[start]:
            loop, at = [start], nxt[start].pop()
            while at != start:
                loop.append(at)
                at = nxt[at].pop()
            loops.append(loop)
    return loops


def closed_copy(v: np.ndarray, f: np.ndarray, how: str) -> tuple[np.ndarray, np.ndarray]:
    """Each hole filled by a fan around the mean of its vertices ("centroid") or from its
    first vertex ("vertex"), wound against the edges the mesh runs."""
    v, faces = v.copy(), [f]
    for loop in boundary_loops(f):
        ring = np.array(loop)
        if how == "centroid":
            c = len(v)
            v = np.vstack([v, v[ring[0]] + (v[ring] - v[ring[0]]).mean(axis=0)])
            faces.append(
                np.array([[b, a, c] for a, b in zip(ring, np.roll(ring, -1), strict=True)])
            )
        else:
            faces.append(
                np.array([[ring[0], ring[k + 1], ring[k]] for k in range(1, len(ring) - 1)])
            )
    return v, np.vstack(faces)


def welded(mesh: massprop.Mesh) -> tuple[np.ndarray, np.ndarray]:
    v, inverse = np.unique(mesh.vertices, axis=0, return_inverse=True)
    return v, inverse.reshape(-1)[mesh.faces]


@pytest.mark.parametrize("name", ["stanford-bunny", "teapot"])
def test_closing_holes_matches_an_independent_closing_and_ignores_the_origin(name):
    mesh = massprop.load(MESHES / f"{name}.obj")
    with pytest.raises(massprop.MeshError, match="--close-holes"):
        massprop.mass_properties(mesh)
    p = massprop.mass_properties(mesh, close_holes=True)
    v, f = welded(mesh)
    ours = massprop.mass_properties(closed_copy(v, f, "centroid"))
    assert p.volume == pytest.approx(ours.volume, rel=1e-13)
    np.testing.assert_allclose(p.inertia, ours.inertia, atol=1e-12 * p.principal_moments[2])
    assert p.repairs["holes_closed"] == len(boundary_loops(f))
    assert any("closed with" in w for w in p.warnings)
    # stable: another closing of the same holes changes the result only a little
    other = massprop.mass_properties(closed_copy(v, f, "vertex"))
    assert other.volume == pytest.approx(p.volume, rel=0.02)
    # and the answer does not depend on where the part is
    size = float(np.ptp(mesh.vertices, axis=0).max())
    R = rotation(5)
    t = 1e5 * size * np.array([0.6, -0.2, 0.9])
    q = massprop.mass_properties((mesh.vertices @ R.T + t, mesh.faces), close_holes=True)
    assert q.volume == pytest.approx(p.volume, rel=1e-9)
    np.testing.assert_allclose(q.inertia, R @ p.inertia @ R.T, atol=1e-8 * p.principal_moments[2])
    np.testing.assert_allclose(q.center_of_mass - t, R @ p.center_of_mass, atol=1e-9 * size)


def test_scrambled_winding_is_reoriented_to_the_same_numbers():
    mesh = massprop.load(MESHES / "cow.obj")
    f = mesh.faces.copy()
    flip = np.random.default_rng(1).random(len(f)) < 0.3
    f[flip] = f[flip][:, ::-1]
    p = massprop.mass_properties((mesh.vertices, f))
    ref = massprop.mass_properties(mesh)
    # a reversed face (c, b, a) is re-wound to (c, a, b): the same triangle, its corners
    # rotated, so the sums agree to rounding
    assert p.volume == pytest.approx(ref.volume, rel=1e-14)
    np.testing.assert_allclose(p.inertia, ref.inertia, atol=1e-14 * ref.principal_moments[2])
    assert p.repairs["faces_reoriented"] == int(flip.sum())
    assert any("re-oriented outward" in w for w in p.warnings)


def test_a_hollow_body_stays_hollow_even_with_its_cavity_scrambled():
    vo, fo = lumpy(16)
    vi, fi = 0.5 * vo, fo[:, ::-1]  # the cavity, wound inward
    v = np.vstack([vo, vi])
    hollow = (v, np.vstack([fo, fi + len(vo)]))
    outer = massprop.mass_properties((vo, fo))
    inner = massprop.mass_properties((vi, fo))
    p = massprop.mass_properties(hollow)
    assert p.volume == pytest.approx(outer.volume - inner.volume, rel=1e-14)
    # and independently: the exact rational integrals over the same float vertices
    exact = exact_mass_properties_fast(*hollow)
    assert p.volume == pytest.approx(float(exact["volume"]), rel=1e-15)
    want = np.array([[float(x) for x in row] for row in exact["inertia"]])
    assert np.abs(p.inertia - want).max() <= 1e-14 * np.abs(want).max()
    assert not p.warnings
    scrambled = fi.copy()
    scrambled[::3] = scrambled[::3, ::-1]
    q = massprop.mass_properties((v, np.vstack([fo, scrambled + len(vo)])))
    assert q.volume == pytest.approx(p.volume, rel=1e-14)
    np.testing.assert_allclose(q.inertia, p.inertia, rtol=1e-13)
    assert any("as a cavity" in w for w in q.warnings)
    # the hollow body is one solid body when split into parts
    parts = massprop.split_parts(massprop.Mesh(*hollow))
    assert [name for name, _ in parts] == ["body 0"]


def test_components_become_bodies_that_add_up():
    a, fa = lumpy(10)
    b, fb = box((1, 2, 3), (6, 0, 0))
    mesh = massprop.Mesh(np.vstack([a, b]), np.vstack([fa, fb + len(a)]))
    parts = massprop.mass_properties_per_part(mesh, density=3.0)
    assert [p.name for p in parts] == ["body 0", "body 1"]
    total = parts[0].properties + parts[1].properties
    whole = massprop.mass_properties(mesh, density=3.0)
    assert total.mass == pytest.approx(whole.mass, rel=1e-15)
    np.testing.assert_allclose(total.center_of_mass, whole.center_of_mass, rtol=1e-14)
    np.testing.assert_allclose(total.inertia, whole.inertia, atol=1e-14 * whole.inertia.max())
    np.testing.assert_allclose(
        np.abs(np.sum(total.principal_axes * whole.principal_axes, axis=0)), 1.0, atol=1e-12
    )


def test_a_cube_shell_in_si_units():
    # 100 mm cube of 2 mm steel sheet: I = 5/18 m a², m = 6 a² t ρ
    v, f = box((100, 100, 100))
    p = massprop.mass_properties((v, f), mode="shell", thickness=2.0, unit="mm", density="steel")
    a, t, rho = 0.1, 0.002, 7850.0
    assert p.mode == "shell" and p.unit == "m"
    assert p.mass == pytest.approx(6 * a * a * t * rho, rel=1e-14)
    assert p.volume == pytest.approx(6 * a * a * t, rel=1e-14)
    np.testing.assert_allclose(np.diag(p.inertia), 5 / 18 * p.mass * a * a, rtol=1e-14)
    q = massprop.mass_properties((v, f), mode="shell", areal_density=t * rho, unit="mm")
    assert q.mass == pytest.approx(p.mass, rel=1e-14) and q.volume is None
    # an open box is fine as a shell
    r = massprop.mass_properties((v, f[2:]), mode="shell", thickness=2.0, unit="mm", density=7850)
    assert r.mass == pytest.approx(5 * a * a * t * rho, rel=1e-14)
    with pytest.raises(massprop.MassPropError, match="match='mass'"):
        massprop.equivalent_box(p)
    assert massprop.equivalent_box(p, match="mass").mass == pytest.approx(p.mass)


def test_the_hull_contains_every_vertex_and_is_labelled():
    mesh = massprop.load(MESHES / "beetle.obj")
    with pytest.raises(massprop.MeshError, match="non-manifold"):
        massprop.mass_properties(mesh)
    h = massprop.mass_properties(mesh, hull=True)
    assert h.hull and h.repairs["hull"] is not None
    assert any("convex hull" in w for w in h.warnings)
    hull = massprop.convex_hull(mesh)
    assert massprop.check(hull).ok
    same = massprop.mass_properties(hull)
    assert same.volume == h.volume and np.array_equal(same.inertia, h.inertia)
    # every vertex lies inside or on every hull face's plane
    tri = hull.vertices[hull.faces]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    height = np.einsum("fk,fvk->fv", n, mesh.vertices[None, :, :] - tri[:, None, 0, :])
    assert height.max() <= 1e-12 * float(np.ptp(mesh.vertices, axis=0).max())
    # a box with points inside has the box as its hull
    box_v, box_f = box((2, 2, 2))
    hb = massprop.mass_properties((np.vstack([box_v, 0.3 * box_v]), box_f), hull=True)
    assert hb.volume == 8.0
    np.testing.assert_allclose(np.diag(hb.inertia), 8 * 8 / 12)


def test_units_and_materials():
    v, f = box((10.0, 20.0, 40.0), (5.0, 10.0, 20.0))
    mm = massprop.mass_properties((v, f), unit="mm", density="PLA")
    si = massprop.mass_properties((v * 1e-3, f), density=1240.0)
    assert mm.unit == "m" and si.unit is None
    assert mm.mass == pytest.approx(si.mass, rel=1e-14)
    np.testing.assert_allclose(mm.inertia, si.inertia, atol=1e-14 * si.inertia.max())
    np.testing.assert_allclose(mm.center_of_mass, si.center_of_mass, rtol=1e-15)
    assert mm.to_dict()["units"]["inertia"] == "kg*m^2"
    inch = massprop.mass_properties((v, f), unit="in", mass=2.0)
    assert inch.mass == pytest.approx(2.0) and inch.volume == pytest.approx(8000 * 0.0254**3)
    with pytest.raises(massprop.MassPropError, match="say what unit the mesh is in"):
        massprop.mass_properties((v, f), density="steel")
    with pytest.raises(massprop.MassPropError, match="unknown material 'unobtainium'"):
        massprop.mass_properties((v, f), density="unobtainium", unit="m")
    with pytest.raises(massprop.MassPropError, match="unknown length unit 'furlong'"):
        massprop.mass_properties((v, f), unit="furlong")
    with pytest.raises(massprop.MassPropError, match="shell mode needs"):
        massprop.mass_properties((v, f), mode="shell")
    with pytest.raises(massprop.MassPropError, match="apply to mode='shell' only"):
        massprop.mass_properties((v, f), thickness=1.0)
    with pytest.raises(massprop.MassPropError, match="different units"):
        _ = mm + si


def test_weld_tolerance_closes_a_cracked_mesh_without_moving_it():
    v, f = box((1, 1, 1))
    soup_v = v[f.reshape(-1)] + 1e-9 * np.random.default_rng(2).standard_normal((36, 3))
    soup = (soup_v, np.arange(36).reshape(12, 3))
    with pytest.raises(massprop.MeshError, match="boundary edges"):
        massprop.mass_properties(soup)
    assert massprop.check(soup, weld_tolerance=1e-6).ok
    p = massprop.mass_properties(soup, weld_tolerance=1e-6)
    raw = massprop.mass_properties(soup, check=False)
    assert p.volume == raw.volume


def test_a_cracked_cad_export_is_told_to_weld_not_to_close_holes():
    v, f = box((10.0, 10.0, 10.0))
    v = np.vstack([v, v[f[0, 0]] + 3e-12])
    f = f.copy()
    f[0, 0] = 8  # one face refers to a copy of its corner, 3e-12 away
    with pytest.raises(massprop.MeshError) as err:
        massprop.mass_properties((v, f))
    assert err.value.remedies[0] == "weld_tolerance"
    assert err.value.report.suggested_weld_tolerance == 1e-10
    assert "--weld-tolerance D" in str(err.value) and "1e-10" in str(err.value)
    p = massprop.mass_properties((v, f), weld_tolerance=1e-10)
    assert p.volume == pytest.approx(1000.0, rel=1e-12)
