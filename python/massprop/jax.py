"""Mass properties inside JAX programs: :func:`mass_properties` is a
``jax.custom_vjp`` function of the vertex coordinates whose forward pass is massprop's
exact kernel and whose backward pass is :func:`massprop.vjp` (one pass over the faces),
both run on the host through ``jax.pure_callback``. float64 only: enable it with
``jax.config.update("jax_enable_x64", True)``. The optional extra ``massprop[jax]``
brings JAX.

>>> import jax, jax.numpy as jnp
>>> jax.config.update("jax_enable_x64", True)
>>> from massprop.jax import mass_properties
>>> # loss = lambda v: mass_properties(v, faces)[2][0]   # the centre of mass's x
>>> # jax.grad(loss)(vertices)                            # (n, 3), exact
"""

from __future__ import annotations

from typing import Any, Union

import numpy as np

from . import _core
from ._gradients import vjp
from ._props import mass_properties as _mass_properties
from ._units import density_value

try:
    import jax
    import jax.numpy as jnp
    from jax import ShapeDtypeStruct as _Struct
except ImportError as err:  # pragma: no cover - the extra is not installed
    raise ImportError("massprop.jax needs JAX: pip install 'massprop[jax]'") from err

__all__ = ["mass_properties"]


# JAX's ShapeDtypeStruct is not annotated
_struct: Any = _Struct


def _shapes() -> tuple[Any, Any, Any, Any]:
    f64 = jnp.float64
    return (_struct((), f64), _struct((), f64), _struct((3,), f64), _struct((3, 3), f64))


def mass_properties(vertices: Any, faces: Any, density: Union[float, str] = 1.0) -> Any:
    """``(volume, mass, center_of_mass (3,), inertia (3, 3))`` of the solid the
    triangles bound, differentiable with respect to ``vertices`` ((n, 3) float64).

    ``faces`` ((m, 3) int) and ``density`` (``M/L³`` or a material) are constants. The
    inertia is about the centre of mass, products as tensor entries
    (``Ixy = −∫ x y dm``). The triangles are taken as given (no check, no repair), as
    :func:`massprop.gradients` takes them.
    """
    if not jnp.zeros(()).dtype == jnp.float64:  # x64 off: JAX makes float32
        raise _core.MassPropError(
            'massprop.jax works in float64: call jax.config.update("jax_enable_x64", True) first'
        )
    f = np.ascontiguousarray(np.asarray(faces, dtype=np.int64))
    rho = density_value(density)

    def host_forward(v: np.ndarray) -> tuple[np.ndarray, ...]:
        p = _mass_properties((np.asarray(v, dtype=np.float64), f), density=rho, check=False)
        return (
            np.float64(p.volume),
            np.float64(p.mass),
            np.asarray(p.center_of_mass, dtype=np.float64),
            np.asarray(p.inertia, dtype=np.float64),
        )

    def host_backward(v: np.ndarray, dv: Any, dm: Any, dc: Any, di: Any) -> np.ndarray:
        return vjp(
            (np.asarray(v, dtype=np.float64), f),
            density=rho,
            d_volume=float(dv),
            d_mass=float(dm),
            d_center_of_mass=np.asarray(dc),
            d_inertia=np.asarray(di),
        )

    @jax.custom_vjp
    def properties(v: Any) -> Any:
        return jax.pure_callback(host_forward, _shapes(), v)

    def forward(v: Any) -> Any:
        return properties(v), v

    def backward(v: Any, g: Any) -> Any:
        dv, dm, dc, di = g
        out = _struct(v.shape, jnp.float64)
        return (jax.pure_callback(host_backward, out, v, dv, dm, dc, di),)

    properties.defvjp(forward, backward)
    return properties(jnp.asarray(vertices, dtype=jnp.float64))
