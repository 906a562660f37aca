"""Mass properties inside PyTorch programs: :func:`mass_properties` is a
``torch.autograd.Function`` of the vertex coordinates whose forward pass is massprop's
exact kernel and whose backward pass is :func:`massprop.vjp` (one pass over the faces),
both on the host. float64 only. The optional extra ``massprop[torch]`` brings PyTorch.

>>> import torch
>>> from massprop.torch import mass_properties
>>> # v = torch.tensor(vertices, dtype=torch.float64, requires_grad=True)
>>> # volume, mass, com, inertia = mass_properties(v, faces)
>>> # com[0].backward(); v.grad                  # (n, 3), exact
"""

from __future__ import annotations

from typing import Any, Union

import numpy as np

from . import _core
from ._gradients import vjp
from ._props import mass_properties as _mass_properties
from ._units import density_value

try:
    import torch
    from torch.autograd.function import once_differentiable
except ImportError as err:  # pragma: no cover - the extra is not installed
    raise ImportError("massprop.torch needs PyTorch: pip install 'massprop[torch]'") from err

__all__ = ["mass_properties"]


class _MassProperties(torch.autograd.Function):
    """volume, mass, centre of mass, inertia of the solid; see :func:`mass_properties`."""

    @staticmethod
    def forward(ctx: Any, vertices: Any, faces: np.ndarray, density: float) -> Any:
        v = vertices.detach().cpu().numpy()
        p = _mass_properties((v, faces), density=density, check=False)
        ctx.save_for_backward(vertices)
        ctx.faces, ctx.density = faces, density

        def out(x: Any) -> Any:
            return torch.as_tensor(np.array(x, dtype=np.float64), device=vertices.device)

        return out(p.volume), out(p.mass), out(p.center_of_mass), out(p.inertia)

    @staticmethod
    @once_differentiable
    def backward(ctx: Any, dv: Any, dm: Any, dc: Any, di: Any) -> Any:
        (vertices,) = ctx.saved_tensors

        def host(g: Any, shape: tuple[int, ...]) -> np.ndarray:
            # an output the loss does not use has no gradient
            return np.zeros(shape) if g is None else g.detach().cpu().numpy()

        g = vjp(
            (vertices.detach().cpu().numpy(), ctx.faces),
            density=ctx.density,
            d_volume=float(host(dv, ())),
            d_mass=float(host(dm, ())),
            d_center_of_mass=host(dc, (3,)),
            d_inertia=host(di, (3, 3)),
        )
        return torch.tensor(np.asarray(g), device=vertices.device), None, None


def mass_properties(vertices: Any, faces: Any, density: Union[float, str] = 1.0) -> Any:
    """``(volume, mass, center_of_mass (3,), inertia (3, 3))`` of the solid the
    triangles bound, as float64 tensors differentiable with respect to ``vertices``
    ((n, 3) float64 tensor).

    ``faces`` ((m, 3) int, array or tensor) and ``density`` (``M/L³`` or a material) are
    constants. The inertia is about the centre of mass, products as tensor entries
    (``Ixy = −∫ x y dm``). The triangles are taken as given (no check, no repair), as
    :func:`massprop.gradients` takes them. Works on any device; the work runs on the
    host.
    """
    if not isinstance(vertices, torch.Tensor) or vertices.dtype != torch.float64:
        got = vertices.dtype if isinstance(vertices, torch.Tensor) else type(vertices).__name__
        raise _core.MassPropError(
            f"massprop.torch takes the vertices as a float64 tensor (got {got}): "
            "torch.as_tensor(v, dtype=torch.float64)"
        )
    if isinstance(faces, torch.Tensor):
        faces = faces.detach().cpu().numpy()
    f = np.ascontiguousarray(np.asarray(faces, dtype=np.int64))
    return _MassProperties.apply(vertices, f, density_value(density))
