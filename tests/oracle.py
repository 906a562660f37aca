"""An exact oracle in rational arithmetic, independent of the library's construction.

Each outward triangle (a, b, c) and the origin span a tetrahedron x = M u, M = [a b c],
u in the standard simplex. So ∫ x^α dV = det M · Σ_γ coeff_γ((M u)^α) · γ! / (|γ| + 3)!
(the Dirichlet integral), with the polynomial (M u)^α expanded exactly in Fractions.
Every float is a dyadic rational, so this is the exact value for the float vertices.
"""

from __future__ import annotations

from fractions import Fraction
from math import factorial
from typing import Any

Poly = dict[tuple[int, int, int], Fraction]


def _mul(p: Poly, q: Poly) -> Poly:
    out: Poly = {}
    for ka, va in p.items():
        for kb, vb in q.items():
            k = (ka[0] + kb[0], ka[1] + kb[1], ka[2] + kb[2])
            out[k] = out.get(k, Fraction(0)) + va * vb
    return out


def _simplex(g: tuple[int, int, int]) -> Fraction:
    return Fraction(factorial(g[0]) * factorial(g[1]) * factorial(g[2]), factorial(sum(g) + 3))


def exact_moments(vertices: Any, faces: Any, order: int) -> dict[tuple[int, int, int], Fraction]:
    """∫ x^p y^q z^r dV about the origin for all p + q + r ≤ order, exactly."""
    exps = [
        (p, q, n - p - q)
        for n in range(order + 1)
        for p in range(n, -1, -1)
        for q in range(n - p, -1, -1)
    ]
    total = {e: Fraction(0) for e in exps}
    pts = [[Fraction(float(c)) for c in v] for v in vertices]
    for tri in faces:
        a, b, c = (pts[int(i)] for i in tri)
        det = (
            a[0] * (b[1] * c[2] - b[2] * c[1])
            - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0])
        )
        if det == 0:
            continue
        # coordinate k as a linear polynomial in u = (u1, u2, u3)
        lin = [{(1, 0, 0): a[k], (0, 1, 0): b[k], (0, 0, 1): c[k]} for k in range(3)]
        powers = [[{(0, 0, 0): Fraction(1)}] for _ in range(3)]
        for k in range(3):
            for _ in range(order):
                powers[k].append(_mul(powers[k][-1], lin[k]))
        for e in exps:
            poly = _mul(_mul(powers[0][e[0]], powers[1][e[1]]), powers[2][e[2]])
            total[e] += det * sum(v * _simplex(g) for g, v in poly.items())
    return total


def exact_mass_properties(vertices: Any, faces: Any) -> dict[str, Any]:
    """Exact volume, centre and central inertia (per unit density) as Fractions."""
    m = exact_moments(vertices, faces, 2)
    v = m[(0, 0, 0)]
    c = [m[(1, 0, 0)] / v, m[(0, 1, 0)] / v, m[(0, 0, 1)] / v]

    def mu(i: int, j: int) -> Fraction:
        e = [0, 0, 0]
        e[i] += 1
        e[j] += 1
        return m[tuple(e)] - v * c[i] * c[j]  # type: ignore[index]

    second = [[mu(i, j) for j in range(3)] for i in range(3)]
    tr = second[0][0] + second[1][1] + second[2][2]
    inertia = [
        [(tr - second[i][i]) if i == j else -second[i][j] for j in range(3)] for i in range(3)
    ]
    return {"volume": v, "center": c, "inertia": inertia}
