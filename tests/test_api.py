"""The Python API: values, conventions, inputs and errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import box, lumpy, rotation, tetrahedron
from hypothesis import given, settings
from hypothesis import strategies as st

import massprop


def test_box_values_and_conventions():
    v, f = box((2.0, 4.0, 6.0), (1.0, 2.0, 3.0))
    p = massprop.mass_properties(massprop.Mesh(v, f), density=7.0)
    assert p.volume == 48.0 and p.mass == 336.0 and p.density == 7.0
    assert p.area == 88.0
    np.testing.assert_allclose(p.center_of_mass, [1, 2, 3], rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.diag(p.inertia), 28 * np.array([52, 40, 20]), rtol=1e-14)
    np.testing.assert_allclose(p.principal_moments, 28 * np.array([20, 40, 52]), rtol=1e-14)
    R = p.principal_axes
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(R @ np.diag(p.principal_moments) @ R.T, p.inertia, atol=1e-12)
    np.testing.assert_allclose(p.radii_of_gyration, np.sqrt(p.principal_moments / 336.0))
    # the longest side (z) has the least inertia: first principal axis is ±z
    assert abs(R[2, 0]) == pytest.approx(1.0)


def test_products_of_inertia_carry_the_minus_sign():
    # a tetrahedron leaning into +x+y: ∫ x y dm about the centroid is negative (−1/480
    # per unit density), so Ixy = −∫xy dm = +1/480
    p = massprop.mass_properties(tetrahedron())
    assert p.inertia[0, 1] == pytest.approx(1 / 480, rel=1e-14)
    assert p.repeated == (True, False)


def test_mass_sets_density_and_inertia_at_point():
    v, f = box((1.0, 2.0, 3.0))
    p = massprop.mass_properties((v, f), mass=12.0)
    assert p.mass == pytest.approx(12.0) and p.density == pytest.approx(2.0)
    at = p.inertia_at([1.0, 0.0, 0.0])
    expected = p.inertia + 12.0 * (np.eye(3) * 1.0 - np.outer([-1, 0, 0], [-1, 0, 0]))
    np.testing.assert_allclose(at, expected, rtol=1e-14)


def test_accepts_trimesh_like_objects_and_dtypes():
    v, f = lumpy(8)

    class Like:
        vertices = v
        faces = f

    ref = massprop.mass_properties((v, f))
    for faces in (f.astype(np.uint32), f.astype(np.int32), f.astype(np.uint64), f.astype(float)):
        assert massprop.mass_properties((v, faces)).volume == ref.volume
    assert massprop.mass_properties(Like()).volume == ref.volume
    assert massprop.mass_properties((v.astype(np.float32), f)).volume == pytest.approx(
        ref.volume, rel=1e-6
    )
    # float64 vertices and uint32 / int32 / int64 / uint64 faces are read in place
    for faces in (f.astype(np.int64), f.astype(np.uint32), f.astype(np.int32), f.astype(np.uint64)):
        mesh = massprop.Mesh(v, faces)
        assert np.shares_memory(mesh.vertices, v) and np.shares_memory(mesh.faces, faces)
    # other dtypes are converted, not aliased
    assert not np.shares_memory(massprop.Mesh(v.astype(np.float32), f).vertices, v)


def test_inside_out_is_flipped_with_a_warning():
    v, f = box((1.0, 2.0, 3.0))
    p = massprop.mass_properties((v, f[:, ::-1]))
    assert p.volume == 6.0
    assert any("inside out" in w for w in p.warnings)
    assert not massprop.check((v, f[:, ::-1])).outward


@pytest.mark.parametrize(
    ("make", "exc", "text"),
    [
        (lambda v, f: (v, f[2:]), massprop.MeshError, "boundary edges"),
        (
            lambda v, f: (
                np.vstack([v, [[0.5, 0.5, 3.0]]]),
                np.vstack([f, [[0, 1, 8]]]),
            ),
            massprop.MeshError,
            "1 with an odd number of faces (a fin, or a hole where parts meet)",
        ),
        (lambda v, f: (v, f + 8), massprop.MeshError, "refers to vertex"),
        (lambda v, f: (np.where(v == v.max(), np.nan, v), f), massprop.MeshError, "non-finite"),
        (lambda v, f: (v[:, :2], f), massprop.MeshError, "shape (n, 3)"),
        (lambda v, f: (v, f[:0]), massprop.MeshError, "no faces"),
        (
            lambda v, f: (v[:3], np.array([[0, 1, 2], [0, 2, 1]])),
            massprop.MeshError,
            "at least 4 vertices",
        ),
    ],
)
def test_bad_meshes_raise_clear_errors(make, exc, text):
    v, f = box()
    with pytest.raises(exc, match=text.replace("(", r"\(").replace(")", r"\)")):
        massprop.mass_properties(make(v, f))


def test_error_hierarchy_and_arguments():
    assert issubclass(massprop.MeshError, massprop.MassPropError)
    assert issubclass(massprop.MeshFormatError, massprop.MassPropError)
    assert issubclass(massprop.MassPropError, ValueError)
    with pytest.raises(massprop.MassPropError, match="density"):
        massprop.mass_properties(box(), density=-1.0)
    with pytest.raises(massprop.MassPropError, match="order"):
        massprop.moments(box(), -1)
    with pytest.raises(massprop.MassPropError, match="about"):
        massprop.moments(box(), 2, about="middle")
    with pytest.raises(FileNotFoundError):
        massprop.load("/nonexistent/part.stl")


def test_moments_about_points_agree():
    v, f = lumpy(8, 3)
    p = massprop.mass_properties((v, f))
    origin = massprop.moments((v, f), 2)
    central = massprop.moments((v, f), 2, about="centroid")
    at = massprop.moments((v, f), 2, about=p.center_of_mass)
    assert origin[(0, 0, 0)] == pytest.approx(p.volume, rel=1e-15)
    assert origin[(1, 0, 0)] / origin[(0, 0, 0)] == pytest.approx(p.center_of_mass[0], rel=1e-14)
    for k in central:
        assert central[k] == pytest.approx(at[k], rel=1e-12, abs=1e-14)
    assert abs(central[(1, 0, 0)]) < 1e-15
    assert p.inertia[0, 0] == pytest.approx(central[(0, 2, 0)] + central[(0, 0, 2)], rel=1e-14)


def test_to_dict_and_json_round_trip():
    p = massprop.mass_properties(lumpy(6))
    d = json.loads(p.to_json())
    for key in (
        "volume",
        "area",
        "mass",
        "density",
        "center_of_mass",
        "inertia",
        "principal_moments",
        "principal_axes",
        "radii_of_gyration",
        "warnings",
        "mesh",
    ):
        assert key in d
    assert d["volume"] == p.volume  # repr floats round-trip exactly
    np.testing.assert_array_equal(np.array(d["principal_axes"]).T, p.principal_axes)
    assert d["mesh"]["faces"] == len(lumpy(6)[1]) and d["mesh"]["check"]["ok"]


def test_equivalent_primitives():
    v, f = box((3.0, 2.0, 1.0), (1.0, 1.0, 1.0))
    p = massprop.mass_properties((v, f), density=2.0)
    b = massprop.equivalent_box(p)
    np.testing.assert_allclose(b.size, [3, 2, 1], rtol=1e-12)
    assert b.mass == pytest.approx(12.0)
    np.testing.assert_allclose(b.inertia, p.inertia, atol=1e-12)
    np.testing.assert_allclose(b.center, p.center_of_mass)
    q = massprop.mass_properties(lumpy(10, 4), density=3.0)
    for fit in (massprop.equivalent_box, massprop.equivalent_ellipsoid):
        for match in ("density", "mass"):
            e = fit(q, match=match)
            np.testing.assert_allclose(e.inertia, q.inertia, atol=1e-12 * q.principal_moments[2])
            if match == "mass":
                assert e.mass == q.mass
            r = massprop.mass_properties(e.mesh, mass=e.mass)
            np.testing.assert_allclose(r.center_of_mass, q.center_of_mass, atol=1e-9)
    e = massprop.equivalent_ellipsoid(q, match="mass")
    assert np.all(np.diff(e.semi_axes) <= 0)
    with pytest.raises(massprop.MassPropError, match="match"):
        massprop.equivalent_box(q, match="volume")


@settings(max_examples=40, deadline=None)
@given(
    sides=st.tuples(*[st.floats(0.1, 10.0)] * 3),
    offset=st.tuples(*[st.floats(-1e4, 1e4)] * 3),
    seed=st.integers(0, 2**31),
    density=st.floats(0.01, 1e4),
)
def test_box_properties_anywhere(sides, offset, seed, density):
    v, f = box(sides)
    R = rotation(seed)
    p0 = massprop.mass_properties((v, f), density=density)
    p = massprop.mass_properties((v @ R.T + np.array(offset), f), density=density)
    a, b, c = sides
    assert p.volume == pytest.approx(a * b * c, rel=1e-9)
    want = sorted(
        density * a * b * c / 12 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
    )
    np.testing.assert_allclose(p.principal_moments, want, rtol=1e-8)
    np.testing.assert_allclose(p.inertia, R @ p0.inertia @ R.T, atol=1e-8 * want[2])
    assert p.positive_definite and p.triangle_inequality


def test_moments_check_the_surface_like_mass_properties():
    v, f = box((1.0, 2.0, 3.0))
    with pytest.raises(massprop.MeshError, match="boundary edges"):
        massprop.moments((v, f[1:]), 2)
    with pytest.warns(UserWarning, match="inside out"):
        m = massprop.moments((v, f[:, ::-1]), 2)
    assert m[(0, 0, 0)] == 6.0
    # unchecked: the signed integral of the surface as given
    assert massprop.moments((v, f[:, ::-1]), 0, check=False)[(0, 0, 0)] == -6.0


def test_results_compare_hash_and_sum_as_values():
    v, f = box()
    p, q = massprop.mass_properties((v, f)), massprop.mass_properties((v, f))
    assert p == q and hash(p) == hash(q) and len({p, q}) == 1
    assert p != massprop.mass_properties((v, f), density=2.0)
    moved = massprop.mass_properties((v + [3.0, 0.0, 0.0], f))
    total = sum([p, moved])
    assert total == p + moved and total.mass == 2.0
    assert total.center_of_mass[0] == pytest.approx(1.5, abs=1e-15)
    with pytest.raises(ValueError, match="read-only"):
        p.inertia[0, 0] = 1.0


def test_errors_cross_a_process_pool_with_their_report():
    import pickle

    v, f = box()
    with pytest.raises(massprop.MeshError) as err:
        massprop.mass_properties((v, f[2:]))
    back = pickle.loads(pickle.dumps(err.value))
    assert type(back) is massprop.MeshError and str(back) == str(err.value)
    assert back.report == err.value.report and back.report.boundary_edges == 4
    assert back.remedies == err.value.remedies
    e = pickle.loads(pickle.dumps(massprop.MeshFormatError("part.stl: truncated")))
    assert isinstance(e, massprop.MassPropError) and str(e) == "part.stl: truncated"
    assert type(e).__module__ == "massprop._core"
