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

import numpy as _np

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


def exact_mass_properties_fast(vertices: Any, faces: Any) -> dict[str, Any]:
    """:func:`exact_mass_properties` by :func:`exact_low_order` (Python integers, several
    times faster on meshes of thousands of faces)."""
    v, c, inertia = exact_low_order(vertices, faces)
    return {"volume": v, "center": c, "inertia": inertia}


def exact_low_order(v: Any, f: Any) -> tuple[Fraction, list[Fraction], list[list[Fraction]]]:
    """Exact volume, centre and central inertia per unit density, in Python integers:
    every float is m·2^e, so scaling by one power of two makes all coordinates integers."""
    ratios = [float(x).as_integer_ratio() for x in v.reshape(-1)]
    den = max(d for _, d in ratios)
    ints = _np.array([n * (den // d) for n, d in ratios], dtype=object).reshape(-1, 3)
    d0, d1, d2 = 0, [0, 0, 0], [[0] * 3 for _ in range(3)]
    for t in f:
        a, b, c = ints[t[0]], ints[t[1]], ints[t[2]]
        det = (
            a[0] * (b[1] * c[2] - b[2] * c[1])
            - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0])
        )
        s = [a[k] + b[k] + c[k] for k in range(3)]
        d0 += det
        for p in range(3):
            d1[p] += det * s[p]
            for q in range(3):
                d2[p][q] += det * (s[p] * s[q] + a[p] * a[q] + b[p] * b[q] + c[p] * c[q])
    m0 = Fraction(d0, 6 * den**3)
    m1 = [Fraction(x, 24 * den**4) for x in d1]
    m2 = [[Fraction(x, 120 * den**5) for x in row] for row in d2]
    c = [x / m0 for x in m1]
    mu = [[m2[p][q] - m1[p] * m1[q] / m0 for q in range(3)] for p in range(3)]
    tr = mu[0][0] + mu[1][1] + mu[2][2]
    inertia = [[tr - mu[i][i] if i == j else -mu[i][j] for j in range(3)] for i in range(3)]
    return m0, c, inertia
