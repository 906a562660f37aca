"""Certified error bounds beside the actual error, and what asking for them costs.

Run: ``python bench/error_bounds.py``. For a few meshes at several placements (rotated,
moved ``far`` sizes from the origin) prints a Markdown table: the largest bound and the
largest actual error (against exact arithmetic: Python integers for the volume, centre
and tensor, mpmath at 50 digits for the principal moments) of the volume, centre of mass,
inertia and principal moments; then the time of ``mass_properties`` with and without
``error_bounds=True``.
"""

from __future__ import annotations

import sys
from fractions import Fraction
from pathlib import Path

import mpmath
import numpy as np

import massprop

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
sys.path.insert(0, str(ROOT / "tests"))
from compare import median_time  # noqa: E402
from conftest import bracket, rotation  # noqa: E402
from oracle import exact_low_order  # noqa: E402

mpmath.mp.dps = 50


def actual(p, v, f) -> dict[str, float]:
    m0, c, inertia = exact_low_order(v, f)

    def off(x: float, y: Fraction) -> float:
        return abs(float(Fraction(float(x)) - y))

    tensor = mpmath.matrix([[mpmath.mpf(x.numerator) / x.denominator for x in r] for r in inertia])
    lam = sorted(mpmath.eigsy(tensor)[0])
    return {
        "volume": off(p.volume, m0),
        "center_of_mass": max(off(p.center_of_mass[k], c[k]) for k in range(3)),
        "inertia": max(off(p.inertia[i, j], inertia[i][j]) for i in range(3) for j in range(3)),
        "principal_moments": max(
            float(abs(mpmath.mpf(float(p.principal_moments[k])) - lam[k])) for k in range(3)
        ),
    }


def meshes():
    for name in ("rocker-arm", "cow"):
        m = massprop.load(ROOT / "data" / "meshes" / f"{name}.obj")
        yield f"{name}.obj", np.asarray(m.vertices), np.asarray(m.faces)
    v, f = bracket(0.3)
    yield "bracket 0.3 mm (sheet metal)", v, f


def main() -> int:
    keys = ["volume", "center_of_mass", "inertia", "principal_moments"]
    print("| mesh | faces | offset | " + " | ".join(f"{k}: bound / actual" for k in keys) + " |")
    print("| --- | ---: | ---: | " + " | ".join("---:" for _ in keys) + " |")
    cost = []
    for name, v0, f in meshes():
        size = 0.5 * float(np.linalg.norm(v0.max(0) - v0.min(0)))
        for seed, far in [(1, 0.0), (2, 1e3), (3, 1e8)]:
            v = v0 @ rotation(seed).T + far * size * np.array([0.6, -0.48, 0.64])
            p = massprop.mass_properties((v, f), error_bounds=True)
            b = p.error_bounds
            got = actual(p, v, f)
            bound = {
                "volume": b.volume,
                "center_of_mass": float(b.center_of_mass.max()),
                "inertia": float(b.inertia.max()),
                "principal_moments": float(b.principal_moments.max()),
            }
            cells = [f"{bound[k]:.1e} / {got[k]:.1e}" for k in keys]
            print(f"| {name} | {len(f)} | {far:.0e} L | " + " | ".join(cells) + " |")
        mesh = (v0, f)
        plain = median_time(lambda mesh=mesh: massprop.mass_properties(mesh))
        bounded = median_time(lambda mesh=mesh: massprop.mass_properties(mesh, error_bounds=True))
        cost.append((name, len(f), plain, bounded))
    print()
    print("| mesh | faces | mass_properties | with error_bounds=True | ratio |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for name, n, plain, bounded in cost:
        print(
            f"| {name} | {n} | {plain * 1e3:.2f} ms | {bounded * 1e3:.2f} ms "
            f"| {bounded / plain:.1f}× |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
