"""Golden values: the bundled closed meshes against exact values stored in
tests/golden/golden.json (made by tests/golden/make_golden.py from the exact rational
oracle; see its ``produced_by``). A regression in any layer, reader to kernel, moves one."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import massprop

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = json.loads((ROOT / "tests" / "golden" / "golden.json").read_text())


@pytest.mark.parametrize("name", sorted(GOLDEN["meshes"]))
def test_the_command_line_prints_the_exact_values(name):
    # the path a user takes: the CLI's reader, request and JSON writer, not the API's
    g = GOLDEN["meshes"][name]
    r = subprocess.run(
        [sys.executable, "-m", "massprop", "props", str(ROOT / g["file"]), "--format", "json"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert abs(out["volume"] - g["volume"]) <= 1e-15 * g["volume"]
    want = np.array(g["inertia"])
    assert np.linalg.norm(np.array(out["inertia"]) - want) <= 1e-15 * np.linalg.norm(want)
    size = float(np.linalg.norm(np.ptp(massprop.load(ROOT / g["file"]).vertices, axis=0)))
    com = out["center_of_mass"]
    np.testing.assert_allclose(com, g["center_of_mass"], rtol=0, atol=1e-15 * size)


@pytest.mark.parametrize("name", sorted(GOLDEN["meshes"]))
def test_mass_properties_equal_the_exact_values(name):
    g = GOLDEN["meshes"][name]
    mesh = massprop.load(ROOT / g["file"])
    assert len(mesh.faces) == g["faces"]
    p = massprop.mass_properties(mesh)
    assert abs(p.volume - g["volume"]) <= 1e-15 * g["volume"]
    size = float(np.linalg.norm(mesh.vertices.max(0) - mesh.vertices.min(0)))
    np.testing.assert_allclose(p.center_of_mass, g["center_of_mass"], rtol=0, atol=1e-15 * size)
    want = np.array(g["inertia"])
    assert np.linalg.norm(p.inertia - want) <= 1e-15 * np.linalg.norm(want)
    # and the principal moments are the eigenvalues of the exact tensor
    np.testing.assert_allclose(
        p.principal_moments, np.linalg.eigvalsh(want), rtol=0, atol=1e-14 * np.abs(want).max()
    )


@pytest.mark.parametrize("name", [n for n, g in GOLDEN["meshes"].items() if "moments_order" in g])
def test_moments_equal_the_exact_values(name):
    g = GOLDEN["meshes"][name]
    m = massprop.moments(massprop.load(ROOT / g["file"]), g["moments_order"])
    want = {(p, q, r): v for p, q, r, v in g["moments_about_origin"]}
    assert list(m) == list(want)
    scale = max(abs(v) for v in want.values())
    for k, v in want.items():
        assert abs(m[k] - v) <= 1e-15 * max(abs(v), 1e-3 * scale), k
