"""The shared real meshes: closed ones give stable answers, open ones are refused."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import CLOSED, MESHES, OPEN, rotation

import massprop


@pytest.mark.parametrize("name", CLOSED)
def test_closed_meshes_are_ok_and_placement_independent(name):
    mesh = massprop.load(MESHES / f"{name}.obj")
    report = massprop.check(mesh)
    assert report.ok and report.watertight and report.components == 1
    p = massprop.mass_properties(mesh)
    assert p.volume > 0 and p.positive_definite and p.triangle_inequality
    R = rotation(len(name))
    size = float(np.linalg.norm(mesh.vertices.max(0) - mesh.vertices.min(0)))
    t = 1e6 * size * np.array([0.3, -0.5, 0.8])
    q = massprop.mass_properties((mesh.vertices @ R.T + t, mesh.faces))
    # moving the float vertices rounds them at ~1e-16 of 1e6 sizes: 1e-10 relative
    assert q.volume == pytest.approx(p.volume, rel=1e-8)
    np.testing.assert_allclose(q.inertia, R @ p.inertia @ R.T, atol=1e-8 * p.principal_moments[2])
    np.testing.assert_allclose(
        q.center_of_mass, R @ p.center_of_mass + t, rtol=1e-15, atol=1e-7 * size
    )


def test_spot_is_closed_once_seams_are_welded():
    # this spot.obj shares its positions across the texture seams already; split it along
    # a seam of our own (the second half of the faces gets its own copies of every
    # position) and the check must weld it back into the same closed surface
    mesh = massprop.load(MESHES / "spot.obj")
    whole = massprop.check(mesh)
    assert whole.ok and whole.welded_vertices == whole.vertices
    v, f = mesh.vertices, mesh.faces.astype(np.int64)
    half = len(f) // 2
    split = (np.vstack([v, v]), np.vstack([f[:half], f[half:] + len(v)]))
    r = massprop.check(split)
    assert r.vertices == 2 * len(v) and r.welded_vertices == len(v)
    assert r.ok and r.boundary_edges == 0 and r.components == 1
    assert massprop.mass_properties(split).volume == pytest.approx(
        massprop.mass_properties(mesh).volume, rel=1e-15
    )


@pytest.mark.parametrize("name", OPEN)
def test_open_meshes_are_refused(name):
    mesh = massprop.load(MESHES / f"{name}.obj")
    r = massprop.check(mesh)
    assert not r.ok and r.boundary_edges > 0
    with pytest.raises(massprop.MeshError, match=f"{r.boundary_edges} boundary edges"):
        massprop.mass_properties(mesh)
