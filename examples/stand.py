"""Make a shape stand: bend Spot (Keenan Crane's cow, data/meshes/spot.obj) smoothly until
its centre of mass sits over the middle of its feet, with the exact gradients of
massprop.

Spot stands along +y (the file's up axis). The deformation is smooth and has four
parameters θ: the shape is sheared sideways and lengthways in proportion to the height
above the feet, linearly and quadratically: ``x += θ₀ u + θ₁ (u² − u/2)``,
``z += θ₂ u + θ₃ (u² − u/2)``, ``u`` the height above the feet over the full height.
The objective is the squared horizontal distance from the centre of mass to the centre
of the feet's bounding box. Its gradient is ``∂L/∂θ = Σ_k ∂L/∂v_k · ∂v_k/∂θ`` with
``∂L/∂v`` from one call to :func:`massprop.vjp` (``d_center_of_mass = 2 (c − target)``,
horizontal only). Gradient descent with a backtracking line search; the objective is
printed as it falls.

Run: ``python examples/stand.py`` (after ``make build``).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import massprop

HERE = Path(__file__).resolve().parent


def main() -> int:
    mesh = massprop.load(HERE.parent / "data" / "meshes" / "spot.obj")
    v0, faces = mesh.vertices, mesh.faces
    up, across = 1, [0, 2]
    # the feet: the lowest 3 % of the height; stand over the middle of their box
    h = v0[:, up] - v0[:, up].min()
    feet = v0[h <= 0.03 * np.ptp(v0[:, up])][:, across]
    target = 0.5 * (feet.min(axis=0) + feet.max(axis=0))
    u = h / h.max()  # the height from 0 at the feet to 1 at the top
    basis = np.stack([u, u * u - u / 2])  # (2, n): the deformation's profiles, nearly orthogonal

    def shape(theta: np.ndarray) -> np.ndarray:
        v = v0.copy()
        v[:, across[0]] += theta[:2] @ basis
        v[:, across[1]] += theta[2:] @ basis
        return v

    def loss_and_gradient(theta: np.ndarray) -> tuple[float, np.ndarray]:
        v = shape(theta)
        c = np.asarray(massprop.mass_properties((v, faces)).center_of_mass)
        off = np.zeros(3)
        off[across] = c[across] - target
        dv = massprop.vjp((v, faces), d_center_of_mass=2 * off)
        grad = np.concatenate([basis @ dv[:, across[0]], basis @ dv[:, across[1]]])
        return float(off @ off), grad

    theta = np.zeros(4)
    loss, grad = loss_and_gradient(theta)
    print(f"start: centre of mass {np.sqrt(loss):.6f} from the middle of the feet")
    step = 1.0
    for it in range(1, 41):
        while True:
            trial = theta - step * grad
            new, new_grad = loss_and_gradient(trial)
            if new < loss - 1e-4 * step * (grad @ grad):
                break
            step /= 2
            if step < 1e-12:
                print("the line search stalled")
                return 1
        theta, loss, grad = trial, new, new_grad
        step *= 2
        shown = np.array2string(theta, precision=5)
        print(f"step {it:2d}: distance {np.sqrt(loss):.3e}   θ = {shown}")
        if np.sqrt(loss) < 1e-9:
            break
    final = massprop.mass_properties((shape(theta), faces))
    c = np.asarray(final.center_of_mass)
    print(
        f"done: centre of mass (x, z) = {np.array2string(c[across], precision=6)}, "
        f"the feet's middle {np.array2string(target, precision=6)}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
