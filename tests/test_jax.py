"""massprop.jax: the custom VJP against JAX's own numerical differentiation
(jax.test_util.check_grads) and against an independent float64 implementation of the
tetrahedron formulas written in jax.numpy and differentiated by JAX itself."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import MESHES

pytestmark = pytest.mark.integration

jax = pytest.importorskip("jax")
jax.config.update("jax_enable_x64", True)
import jax.numpy as jnp  # noqa: E402
from jax.test_util import check_grads  # noqa: E402

import massprop  # noqa: E402
from massprop.jax import mass_properties  # noqa: E402


@pytest.fixture(scope="module")
def spot():
    m = massprop.load(MESHES / "spot.obj")
    return np.asarray(m.vertices), np.asarray(m.faces)


def loss(outputs, w):
    v, m, c, i = outputs
    return w[0] * v + w[1] * m + jnp.dot(w[2:5], c) + jnp.sum(w[5:].reshape(3, 3) * i)


def reference(v, f, density):
    """The same quantities written directly in jax.numpy: JAX differentiates these."""
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    d = jnp.einsum("ij,ij->i", a, jnp.cross(b, c))
    s = a + b + c
    vol = d.sum() / 6
    m1 = (d[:, None] * s).sum(0) / 24
    q = jnp.einsum("ni,nj->nij", s, s) + sum(jnp.einsum("ni,nj->nij", p, p) for p in (a, b, c))
    m2 = (d[:, None, None] * q).sum(0) / 120
    com = m1 / vol
    sigma = m2 - jnp.outer(m1, m1) / vol
    inertia = density * (jnp.trace(sigma) * jnp.eye(3) - sigma)
    return vol, density * vol, com, inertia


def test_values_and_gradients_match_jax_on_its_own(spot):
    v, f = spot
    w = jnp.asarray(np.random.default_rng(1).normal(size=14))
    ours = mass_properties(v, f, 2.5)
    theirs = reference(jnp.asarray(v), f, 2.5)
    for a, b in zip(ours, theirs, strict=True):
        np.testing.assert_allclose(a, b, rtol=1e-11, atol=1e-14)
    g = jax.grad(lambda x: loss(mass_properties(x, f, 2.5), w))(jnp.asarray(v))
    h = jax.grad(lambda x: loss(reference(x, f, 2.5), w))(jnp.asarray(v))
    np.testing.assert_allclose(g, h, rtol=0, atol=1e-10 * float(jnp.abs(h).max()))


def test_check_grads(spot):
    v, f = spot
    w = jnp.asarray(np.random.default_rng(2).normal(size=14))
    check_grads(
        lambda x: loss(mass_properties(x, f, "aluminium"), w),
        (jnp.asarray(v),),
        order=1,
        modes=["rev"],
    )


def test_float32_is_refused(spot):
    v, f = spot
    jax.config.update("jax_enable_x64", False)
    try:
        with pytest.raises(massprop.MassPropError, match="float64"):
            mass_properties(v, f)
    finally:
        jax.config.update("jax_enable_x64", True)
