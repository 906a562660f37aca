"""Precision against an exact rational oracle built independently (Dirichlet integrals)."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from conftest import MESHES, box, bracket, hollow, lumpy, rotation, tetrahedron
from oracle import exact_mass_properties, exact_moments

import massprop


def _rel(got: float, want: Fraction, scale: float) -> float:
    return abs(float(Fraction(got) - want)) / scale


def _tensor_error(got, want) -> float:
    """Frobenius error relative to the exact tensor's norm, differences taken exactly."""
    num = sum(float(Fraction(got[i, j]) - want[i][j]) ** 2 for i in range(3) for j in range(3))
    den = sum(float(want[i][j]) ** 2 for i in range(3) for j in range(3))
    return (num / den) ** 0.5


@pytest.mark.parametrize("far", [0.0, 1e3, 1e6, 1e8])
@pytest.mark.parametrize("seed", [1, 2])
def test_lumpy_body_anywhere(far, seed):
    v, f = lumpy(10, seed)
    size = 0.5 * np.linalg.norm(v.max(0) - v.min(0))
    v = v @ rotation(seed).T + far * size * np.array([0.6, -0.48, 0.64])
    p = massprop.mass_properties((v, f))
    e = exact_mass_properties(v, f)
    assert _rel(p.volume, e["volume"], p.volume) <= 1e-15
    scale = max(size, float(np.linalg.norm(p.center_of_mass)))
    for k in range(3):
        assert _rel(p.center_of_mass[k], e["center"][k], scale) <= 1e-15
    assert _tensor_error(p.inertia, e["inertia"]) <= 1e-15


@pytest.mark.parametrize("order", [3, 6])
def test_any_order_about_origin_and_centroid(order):
    v, f = box((1.0, 0.75, 0.5), (0.3, -0.2, 0.1))
    v = v @ rotation(5).T + np.array([10.0, 20.0, -5.0])
    exact = exact_moments(v, f, order)
    got = massprop.moments((v, f), order)
    assert set(got) == set(exact)
    L = 0.5 * float(np.linalg.norm(v.max(0) - v.min(0))) + float(np.abs(v).max())
    for e, x in got.items():
        n = sum(e)
        assert abs(float(Fraction(x) - exact[e])) <= 1e-14 * 0.375 * L**n, e
    # central moments: shift the exact ones to the exact centroid
    c = [
        exact[(1, 0, 0)] / exact[(0, 0, 0)],
        exact[(0, 1, 0)] / exact[(0, 0, 0)],
        exact[(0, 0, 1)] / exact[(0, 0, 0)],
    ]
    v0 = v - np.array([float(x) for x in c])
    exact_c = exact_moments(v0, f, order)  # about the float-rounded centroid: close enough
    central = massprop.moments((v, f), order, about="centroid")
    lc = 0.5 * float(np.linalg.norm(v.max(0) - v.min(0)))
    for e, x in central.items():
        assert abs(x - float(exact_c[e])) <= 1e-12 * 0.375 * lc ** sum(e), e


def test_tetrahedron_dirichlet():
    m = massprop.moments(tetrahedron(), 8)
    from math import factorial

    for (p, q, r), x in m.items():
        want = factorial(p) * factorial(q) * factorial(r) / factorial(p + q + r + 3)
        assert x == pytest.approx(want, rel=1e-15, abs=0)


def test_real_closed_mesh_matches_exact():
    mesh = massprop.load(MESHES / "cow.obj")
    p = massprop.mass_properties(mesh)
    e = exact_mass_properties(mesh.vertices, mesh.faces)
    assert _rel(p.volume, e["volume"], p.volume) <= 1e-15
    assert _tensor_error(p.inertia, e["inertia"]) <= 1e-15


_PATH_SCRIPT = """
import sys, numpy as np, massprop
sys.path.insert(0, {tests!r})
from conftest import lumpy, rotation
v, f = lumpy(40, 3)
v = v @ rotation(3).T + 1e6 * np.array([0.6, -0.48, 0.64])
p = massprop.mass_properties((v, f))
m = massprop.moments((v, f), 3, check=False)
print(massprop.simd_path())
values = [p.volume, p.area, *p.center_of_mass, *p.inertia.ravel(), *p.central_third]
print(repr([float(x) for x in values]))
print(repr(sorted((k, float(x)) for k, x in m.items())))
"""


def test_every_kernel_path_gives_the_same_bits_and_the_exact_answer():
    """The kernel is compiled for baseline x86-64, AVX2+FMA and AVX-512 and chosen at
    run time; MASSPROP_ISA forces a path. Each supported path must print the same
    numbers, and those must match the exact oracle."""
    import ast
    import os
    import subprocess
    import sys
    from pathlib import Path

    script = _PATH_SCRIPT.format(tests=str(Path(__file__).parent))
    outputs = {}
    for isa in ("portable", "avx2", "avx512"):
        env = dict(os.environ, MASSPROP_ISA=isa)
        r = subprocess.run(
            [sys.executable, "-c", script], env=env, capture_output=True, text=True, check=True
        )
        path, *numbers = r.stdout.splitlines()
        outputs[path] = numbers  # an unsupported path falls back to the preferred one
    assert "portable" in outputs
    first = next(iter(outputs.values()))
    for path, numbers in outputs.items():
        assert numbers == first, path
    v, f = lumpy(40, 3)
    v = v @ rotation(3).T + 1e6 * np.array([0.6, -0.48, 0.64])
    e = exact_mass_properties(v, f)
    volume = ast.literal_eval(first[0])[0]
    assert _rel(volume, e["volume"], volume) <= 1e-15


THIN = {
    # sheet metal: Σ|det| over the faces is 40× (0.3) and 200× (0.05) the volume
    "bracket 0.3": lambda: bracket(0.3),
    "bracket 0.05": lambda: bracket(0.05),
    # the thin shell of a solid: 2 % walls
    "hollow": lambda: hollow(*lumpy(8, 3), 0.02),
}


def _thin(name: str, far: float, seed: int):
    v, f = THIN[name]()
    size = 0.5 * np.linalg.norm(v.max(0) - v.min(0))
    w = v @ rotation(seed).T + far * size * np.array([0.6, -0.48, 0.64])
    return w, f, size


@pytest.mark.parametrize("far", [0.0, 1e3, 1e8])
@pytest.mark.parametrize("name", sorted(THIN))
def test_thin_parts_keep_the_volume_promise(name, far):
    """Thin walls: each face's determinant is many times the volume, so half an ulp of
    each (a rounded determinant, a rounded shift, a plain block sum) would add up past
    1e-15; the volume keeps each determinant's low part and sums about an exact origin."""
    for seed in (1, 2, 3):
        w, f, _ = _thin(name, far, seed)
        p = massprop.mass_properties((w, f))
        e = exact_mass_properties(w, f)
        assert _rel(p.volume, e["volume"], float(e["volume"])) <= 1e-15


@pytest.mark.parametrize("far", [0.0, 1e3, 1e8])
@pytest.mark.parametrize("name", sorted(THIN))
def test_thin_parts_centre_and_inertia(name, far):
    """The plain-double terms of the first and second moments would lose as many digits
    as the determinants cancel: a body whose Σ|det| is far above its volume has them
    integrated again in double-double."""
    for seed in (1, 2, 3):
        w, f, size = _thin(name, far, seed)
        p = massprop.mass_properties((w, f))
        e = exact_mass_properties(w, f)
        scale = max(size, float(np.linalg.norm(p.center_of_mass)))
        for k in range(3):
            assert _rel(p.center_of_mass[k], e["center"][k], scale) <= 1e-15
        assert _tensor_error(p.inertia, e["inertia"]) <= 1e-15
