"""Input sensitivity: how far each result moves when the coordinates move by the
precision the file stored them with; the storage each reader reports; ``--digits``."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from conftest import MESHES, lumpy, rotation, write_binary_stl

import massprop

DELTA = 1e-7


@pytest.fixture(scope="module")
def body():
    v, f = lumpy(8, 5)
    return v @ rotation(4).T + np.array([3.0, -1.0, 2.0]), f


def moved(v, f, direction):
    p = massprop.mass_properties((v + DELTA * direction, f), check=False)
    return p.volume, p.center_of_mass, p.inertia


def test_the_worst_perturbation_moves_each_result_by_its_sensitivity(body):
    """Each coordinate moved by ±δ with the sign of its derivative moves the result by
    Σ|∂r/∂x| δ (the forward kernel measures the move; second order is δ/L ≈ 1e-7); random
    signs move it less."""
    v, f = body
    p = massprop.mass_properties((v, f), input_sensitivity=DELTA)
    s = p.input_sensitivity
    assert s.storage is None and s.coordinate == DELTA
    g = massprop.gradients((v, f))
    base = (p.volume, p.center_of_mass, p.inertia)
    worst_volume = moved(v, f, np.sign(g.volume))[0] - base[0]
    assert worst_volume == pytest.approx(s.volume, rel=1e-4)
    for k in range(3):
        c = moved(v, f, np.sign(g.center_of_mass[k]))[1][k] - base[1][k]
        assert c == pytest.approx(s.center_of_mass[k], rel=1e-4)
    for i, j in [(0, 0), (1, 2), (2, 2)]:
        t = moved(v, f, np.sign(g.inertia[i, j]))[2][i, j] - base[2][i, j]
        assert t == pytest.approx(s.inertia[i, j], rel=1e-4)
    rng = np.random.default_rng(3)
    for _ in range(5):
        vol, com, inertia = moved(v, f, rng.choice([-1.0, 1.0], size=v.shape))
        assert abs(vol - base[0]) <= s.volume
        assert np.all(np.abs(com - base[1]) <= s.center_of_mass)
        assert np.all(np.abs(inertia - base[2]) <= s.inertia)
    # a principal moment moves no more than the tensor does (Weyl)
    assert np.all(s.principal_moments <= np.sqrt((s.inertia**2).sum()) * (1 + 1e-12))


def test_units_density_and_a_given_mass(body):
    v, f = body
    mesh_units = massprop.mass_properties((v, f), input_sensitivity=DELTA).input_sensitivity
    si = massprop.mass_properties(
        (v, f), unit="mm", density=7850.0, input_sensitivity=DELTA
    ).input_sensitivity
    assert si.volume == pytest.approx(mesh_units.volume * 1e-9, rel=1e-12)
    assert si.mass == pytest.approx(7850.0 * mesh_units.volume * 1e-9, rel=1e-12)
    assert si.coordinate == pytest.approx(DELTA * 1e-3, rel=1e-15)
    given = massprop.mass_properties((v, f), mass=2.0, input_sensitivity=DELTA).input_sensitivity
    assert given.mass == 0.0 and given.volume == mesh_units.volume


def test_each_reader_reports_how_it_stored_the_coordinates(tmp_path):
    v, f = lumpy(6, 1)
    write_binary_stl(tmp_path / "b.stl", v, f)
    with open(tmp_path / "fixed.obj", "w") as fh:  # %.6f, as many exporters write
        fh.writelines(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in v)
        fh.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f)
    with open(tmp_path / "g.obj", "w") as fh:  # %g: 4 significant digits
        fh.writelines(f"v {100 * x:.4g} {y:.4g} {z:.4g}\n" for x, y, z in v)
        fh.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f)
    massprop.save(massprop.Mesh(v, f), tmp_path / "m.glb")
    assert massprop.load(tmp_path / "b.stl").storage == "float32"
    assert massprop.load(tmp_path / "fixed.obj").storage == "text"
    assert massprop.load(tmp_path / "m.glb").storage == "float32"

    b = massprop.mass_properties(tmp_path / "b.stl", input_sensitivity=True).input_sensitivity
    stored = np.asarray(v, dtype=np.float32)
    assert b.storage == "float32"
    assert b.coordinate == float(np.spacing(np.abs(stored)).max()) / 2
    fixed = massprop.mass_properties(tmp_path / "fixed.obj", input_sensitivity=True)
    assert fixed.input_sensitivity.coordinate == pytest.approx(5e-7, rel=1e-12)
    # %g: the largest coordinates (x ≈ 100) are known to 0.05, not to the 1e-6 of the
    # small ones
    g = massprop.mass_properties(tmp_path / "g.obj", input_sensitivity=True).input_sensitivity
    assert g.coordinate == pytest.approx(0.05, rel=1e-12)
    # a loaded mesh keeps its storage
    mesh = massprop.load(tmp_path / "b.stl")
    assert (
        massprop.mass_properties(mesh, input_sensitivity=True).input_sensitivity.volume == b.volume
    )


def test_precision_must_be_known_or_given(body):
    v, f = body
    with pytest.raises(massprop.MassPropError, match="known only for a mesh read from a file"):
        massprop.mass_properties((v, f), input_sensitivity=True)
    p = massprop.mass_properties((v, f), input_sensitivity="float32")
    assert p.input_sensitivity.storage == "float32"
    for bad in (-1e-6, float("nan"), "float16"):
        with pytest.raises(massprop.MassPropError):
            massprop.mass_properties((v, f), input_sensitivity=bad)
    assert massprop.mass_properties((v, f)).input_sensitivity is None


def test_a_repaired_surface_has_no_stored_precision():
    mesh = massprop.load(MESHES / "stanford-bunny.obj")
    with pytest.raises(massprop.MassPropError, match="repaired"):
        massprop.mass_properties(mesh, close_holes=True, input_sensitivity=True)


def run(*args):
    r = subprocess.run(
        [sys.executable, "-m", "massprop", *map(str, args)], capture_output=True, text=True
    )
    assert "Traceback" not in r.stderr
    return r


def test_digits_prints_what_the_file_leaves_meaningful(tmp_path):
    mesh = massprop.load(MESHES / "cow.obj")
    massprop.save(mesh, tmp_path / "cow.stl")
    r = run("props", tmp_path / "cow.stl", "--digits")
    assert r.returncode == 0, r.stderr
    assert "coordinates stored as float32" in r.stdout
    assert "the file's own precision, not the arithmetic, limits" in r.stdout
    p = massprop.mass_properties(tmp_path / "cow.stl", input_sensitivity=True)
    volume = next(line for line in r.stdout.splitlines() if line.strip().startswith("volume"))
    printed = volume.split()[1]
    # the last digit printed is the first the input precision can change
    last = 10.0 ** (len(printed.split(".")[1]) * -1)
    assert last <= p.input_sensitivity.volume < 10 * last
    assert abs(float(printed) - p.volume) <= last / 2
    d = json.loads(run("props", tmp_path / "cow.stl", "--digits", "--format", "json").stdout)
    assert d["coordinate_storage"] == "float32"
    assert d["volume_input_sensitivity"] == p.input_sensitivity.volume
    assert d["volume_error_bound"] > 0
    # without --digits: the bounds, not the sensitivity
    plain = json.loads(run("props", tmp_path / "cow.stl", "--format", "json").stdout)
    assert "volume_error_bound" in plain and "volume_input_sensitivity" not in plain
    # a repaired surface is printed in full, with no sensitivity, and no error
    r = run("props", MESHES / "stanford-bunny.obj", "--close-holes", "--digits")
    assert r.returncode == 0 and "input precision" not in r.stdout
