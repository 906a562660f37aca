"""massprop.torch: the autograd Function against torch.autograd.gradcheck (central
differences in float64) and against an independent float64 implementation of the
tetrahedron formulas written in torch and differentiated by PyTorch itself."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import MESHES, lumpy

pytestmark = pytest.mark.integration

torch = pytest.importorskip("torch")

import massprop  # noqa: E402
from massprop.torch import mass_properties  # noqa: E402


@pytest.fixture(scope="module")
def spot():
    m = massprop.load(MESHES / "spot.obj")
    return np.asarray(m.vertices), np.asarray(m.faces)


def loss(outputs, w):
    v, m, c, i = outputs
    return w[0] * v + w[1] * m + torch.dot(w[2:5], c) + torch.sum(w[5:].reshape(3, 3) * i)


def reference(v, f, density):
    """The same quantities written directly in torch: autograd differentiates these."""
    f = torch.as_tensor(np.asarray(f, dtype=np.int64))
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    d = (a * torch.linalg.cross(b, c)).sum(1)
    s = a + b + c
    vol = d.sum() / 6
    m1 = (d[:, None] * s).sum(0) / 24
    q = torch.einsum("ni,nj->nij", s, s) + sum(torch.einsum("ni,nj->nij", p, p) for p in (a, b, c))
    m2 = (d[:, None, None] * q).sum(0) / 120
    com = m1 / vol
    sigma = m2 - torch.outer(m1, m1) / vol
    inertia = density * (torch.trace(sigma) * torch.eye(3, dtype=v.dtype) - sigma)
    return vol, density * vol, com, inertia


def test_values_and_gradients_match_torch_on_its_own(spot):
    v, f = spot
    w = torch.as_tensor(np.random.default_rng(1).normal(size=14))
    x = torch.tensor(v, dtype=torch.float64, requires_grad=True)
    y = torch.tensor(v, dtype=torch.float64, requires_grad=True)
    ours, theirs = mass_properties(x, f, 2.5), reference(y, f, 2.5)
    for a, b in zip(ours, theirs, strict=True):
        np.testing.assert_allclose(a.detach(), b.detach(), rtol=1e-11, atol=1e-14)
    loss(ours, w).backward()
    loss(theirs, w).backward()
    h = y.grad.numpy()
    np.testing.assert_allclose(x.grad.numpy(), h, rtol=0, atol=1e-10 * np.abs(h).max())


def test_gradcheck():
    v, f = lumpy(5, 2)
    w = torch.as_tensor(np.random.default_rng(2).normal(size=14))
    x = torch.tensor(v, dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(
        lambda t: loss(mass_properties(t, f, "aluminium"), w), (x,), eps=1e-6, atol=1e-6, rtol=1e-6
    )


def test_an_unused_output_has_no_gradient_and_faces_may_be_a_tensor(spot):
    v, f = spot
    x = torch.tensor(v, dtype=torch.float64, requires_grad=True)
    volume, _, com, _ = mass_properties(x, torch.as_tensor(f))
    (com[2] + 0.0 * volume).backward()
    want = massprop.gradients((v, f)).center_of_mass[2]
    np.testing.assert_allclose(x.grad.numpy(), want, rtol=0, atol=1e-12 * np.abs(want).max())


def test_float32_is_refused(spot):
    v, f = spot
    with pytest.raises(massprop.MassPropError, match="float64"):
        mass_properties(torch.tensor(v, dtype=torch.float32), f)
    with pytest.raises(massprop.MassPropError, match="float64"):
        mass_properties(v, f)
