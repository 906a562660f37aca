"""The command line, through subprocess: exit codes, stderr, JSON."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import MESHES, box, write_ascii_stl, write_binary_stl, write_obj


def run(*args, check_code=None):
    r = subprocess.run(
        [sys.executable, "-m", "massprop", *map(str, args)], capture_output=True, text=True
    )
    if check_code is not None:
        assert r.returncode == check_code, (r.stdout, r.stderr)
    assert "Traceback" not in r.stderr
    return r


def test_props_json_keys_and_values(cube_stl):
    r = run("props", cube_stl, "--density", "2", "--format", "json", check_code=0)
    d = json.loads(r.stdout)
    assert d["file"] == str(cube_stl)
    assert d["volume"] == 24.0 and d["mass"] == 48.0
    for key in (
        "area",
        "density",
        "center_of_mass",
        "inertia",
        "principal_moments",
        "principal_axes",
        "radii_of_gyration",
        "warnings",
        "mesh",
    ):
        assert key in d
    assert d["mesh"]["vertices"] == 8 and d["mesh"]["faces"] == 12
    np.testing.assert_allclose(d["center_of_mass"], [1.0, 1.5, 2.0])
    assert len(d["principal_axes"]) == 3 and len(d["principal_axes"][0]) == 3


def test_props_text_states_units(cube_stl):
    out = run("props", cube_stl, check_code=0).stdout
    # not a terminal: ASCII units; one figure a row, the points aligned
    assert "  volume             24  L^3\n" in out and "  surface area       52  L^2\n" in out
    assert "M*L^2" in out and "-integral of xy dm" in out and out.isascii()


def test_several_files_give_an_array_and_a_bad_one_costs_one_line(tmp_path, cube_stl):
    bad = tmp_path / "bad.stl"
    bad.write_bytes(cube_stl.read_bytes()[:-10])
    r = run("props", cube_stl, bad, cube_stl, "--format", "json", check_code=1)
    docs = json.loads(r.stdout)
    assert len(docs) == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1
    assert lines[0].startswith(f"massprop: error: {bad}: truncated binary STL")


def test_missing_file_and_usage_errors(tmp_path):
    r = run("props", tmp_path / "nope.stl", check_code=1)
    assert r.stderr.strip() == f"massprop: error: {tmp_path / 'nope.stl'}: no such file"
    r = run("props", check_code=2)
    assert "usage" in r.stderr
    assert run("props", "x.stl", "--density", "-3", check_code=2).stderr
    assert run("frobnicate", check_code=2).stderr
    assert run("props", "a.stl", "--density", "1", "--mass", "2", check_code=2).stderr


def test_open_mesh_is_refused_with_counts(tmp_path):
    v, f = box()
    p = tmp_path / "open.obj"
    write_obj(p, v, f[2:])
    r = run("props", p, check_code=1)
    assert "4 boundary edges" in r.stderr and r.stderr.startswith(f"massprop: error: {p}: ")
    assert len(r.stderr.strip().splitlines()) == 1
    r = run("moments", p, "--order", "2", check_code=1)
    assert "4 boundary edges" in r.stderr and not r.stdout


def test_moments_json(tmp_path):
    v, f = box((2.0, 2.0, 2.0))
    p = tmp_path / "cube.stl"
    write_ascii_stl(p, v, f)
    d = json.loads(
        run(
            "moments", p, "--order", "4", "--about", "centroid", "--format", "json", check_code=0
        ).stdout
    )
    assert d["order"] == 4 and d["about"] == "centroid"
    m = {(a, b, c): x for a, b, c, x in d["moments"]}
    assert len(m) == 35
    assert m[(0, 0, 0)] == 8.0
    assert m[(2, 0, 0)] == pytest.approx(8 / 3, rel=1e-15)
    assert m[(4, 0, 0)] == pytest.approx(8 / 5, rel=1e-15)
    assert run("moments", p, "--order", "x", check_code=2).stderr


def test_fit_writes_the_primitive(tmp_path, cube_stl):
    out = tmp_path / "fit.obj"
    d = json.loads(
        run(
            "fit",
            cube_stl,
            "--shape",
            "box",
            "--match",
            "mass",
            "--format",
            "json",
            "-o",
            out,
            check_code=0,
        ).stdout
    )
    assert d["shape"] == "box" and d["match"] == "mass"
    np.testing.assert_allclose(d["size"], [4, 3, 2], rtol=1e-12)
    back = json.loads(
        run("props", out, "--mass", d["mass"], "--format", "json", check_code=0).stdout
    )
    np.testing.assert_allclose(
        back["principal_moments"],
        json.loads(run("props", cube_stl, "--format", "json").stdout)["principal_moments"],
        rtol=1e-12,
    )
    e = json.loads(
        run(
            "fit",
            cube_stl,
            "--shape",
            "ellipsoid",
            "--format",
            "json",
            "-o",
            tmp_path / "e.stl",
            check_code=0,
        ).stdout
    )
    assert "semi_axes" in e and e["match"] == "density"
    assert (tmp_path / "e.stl").stat().st_size > 84


def test_check_exit_codes(tmp_path, cube_stl):
    assert run("check", cube_stl, check_code=0).stdout.startswith(f"{cube_stl}: ok")
    r = run("check", MESHES / "teapot.obj", cube_stl, "--format", "json", check_code=1)
    docs = json.loads(r.stdout)
    assert [d["ok"] for d in docs] == [False, True]
    assert docs[0]["boundary_edges"] > 0


def test_console_script_and_formats_agree(tmp_path):
    v, f = box((1.0, 2.0, 3.0), (0.5, 0.25, 0.125))
    paths = [tmp_path / "a.stl", tmp_path / "b.stl", tmp_path / "c.obj"]
    write_binary_stl(paths[0], v, f, header=b"solid pretending to be ascii")
    write_ascii_stl(paths[1], v, f)
    write_obj(paths[2], v, f)
    exe = [str(p) for p in paths]
    # the installed console script, which must sit beside the interpreter and work
    script = Path(sys.executable).with_name("massprop")
    assert script.is_file(), f"no console script at {script}"
    r = subprocess.run(
        [str(script), "props", *exe, "--format", "json"], capture_output=True, text=True
    )
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr
    assert json.loads(r.stdout) == json.loads(run("props", *exe, "--format", "json").stdout)
    docs = json.loads(r.stdout)
    assert (
        len({json.dumps({k: d[k] for k in ("volume", "inertia", "center_of_mass")}) for d in docs})
        == 1
    )


def test_units_and_materials_on_the_command_line(cube_stl):
    r = run(
        "props", cube_stl, "--unit", "mm", "--density", "steel", "--format", "json", check_code=0
    )
    d = json.loads(r.stdout)
    assert d["units"] == {
        "length": "m",
        "area": "m^2",
        "volume": "m^3",
        "mass": "kg",
        "density": "kg/m^3",
        "inertia": "kg*m^2",
    }
    assert d["input_unit"] == "mm" and d["unit_source"] == "argument"
    assert d["mass"] == pytest.approx(24e-9 * 7850, rel=1e-14)
    text = run("props", cube_stl, "--unit", "mm", "--density", "steel", check_code=0).stdout
    # a part in millimetres reads in millimetres and grams (24 mm³ of steel: 0.1884 g)
    assert "mesh unit mm (given), shown in mm and g" in text
    assert "  mass                0.1884   g\n" in text and "g*mm^2" in text
    bad = run("props", cube_stl, "--density", "unobtainium", check_code=2)
    assert "unknown material 'unobtainium'" in bad.stderr
    bad = run("props", cube_stl, "--density", "steel", check_code=1)
    assert "--unit mm" in bad.stderr and bad.stderr.startswith("massprop: error: ")
    assert run("props", cube_stl, "--unit", "furlong", check_code=2).stderr


def test_open_mesh_policies_on_the_command_line():
    bunny = MESHES / "stanford-bunny.obj"
    r = run("props", bunny, check_code=1)
    assert "223 boundary edges" in r.stderr and "--close-holes" in r.stderr
    d = json.loads(run("props", bunny, "--close-holes", "--format", "json", check_code=0).stdout)
    assert d["repairs"]["holes_closed"] == 5 and d["repairs"]["faces_added"] == 223
    assert any("holes were closed" in w for w in d["warnings"])
    d = json.loads(
        run(
            "props",
            bunny,
            "--mode",
            "shell",
            "--thickness",
            "0.002",
            "--density",
            "1000",
            "--format",
            "json",
            check_code=0,
        ).stdout
    )
    assert d["mode"] == "shell" and d["thickness"] == 0.002
    assert d["mass"] == pytest.approx(d["area"] * 0.002 * 1000, rel=1e-14)
    d = json.loads(run("props", bunny, "--hull", "--format", "json", check_code=0).stdout)
    assert d["hull"] and any("convex hull" in w for w in d["warnings"])
    assert run("props", bunny, "--weld-tolerance", "-1", check_code=2).stderr


def test_per_part_lists_parts_and_the_whole(tmp_path):
    from writers import write_obj_parts

    a, fa = box()
    b, fb = box(size=(2, 2, 2), center=(5, 0, 0))
    path = tmp_path / "parts.obj"
    write_obj_parts(path, np.vstack([a, b]), [("left", fa), ("right", fb + 8)])
    d = json.loads(run("props", path, "--per-part", "--format", "json", check_code=0).stdout)
    assert [(p["name"], p["volume"]) for p in d["parts"]] == [("left", 1.0), ("right", 8.0)]
    assert d["volume"] == 9.0
    text = run("props", path, "--per-part", check_code=0).stdout
    assert "2 part(s): density (M/L^3), volume (L^3), mass (M), centre of mass (L):" in text
    rows = {
        line.split(")")[0].strip(): line.split(")")[1].split()
        for line in text.splitlines()
        if line.startswith("  '")
    }
    # density, volume, mass, centre of mass: the JSON's, to the digits printed
    for part in d["parts"]:
        figures = [float(x) for x in rows[f"'{part['name']}' (12 faces"]]
        want = [part["density"], part["volume"], part["mass"], *part["center_of_mass"]]
        np.testing.assert_allclose(figures, want, atol=5e-6)
    # one open part: listed with its error, the others still computed, exit 1
    write_obj_parts(path, np.vstack([a, b]), [("left", fa[2:]), ("right", fb + 8)])
    r = run("props", path, "--per-part", check_code=1)
    assert "  'left' (10 faces)    not integrated: the mesh is not the closed" in r.stdout
    assert len(r.stderr.splitlines()) == 1  # the whole's refusal, once
    right = next(line for line in r.stdout.splitlines() if line.startswith("  'right'"))
    assert [float(x) for x in right.split(")")[1].split()][:3] == [1.0, 8.0, 8.0]
    # a closed box whose two parts are open halves: the whole is integrated, the parts
    # are not, and exit 1 comes with its one line on stderr
    write_obj_parts(path, a, [("half a", fa[:6]), ("half b", fa[6:])])
    r = run("props", path, "--per-part", check_code=1)
    assert ["volume", "1", "L^3"] in [line.split() for line in r.stdout.splitlines()]
    (line,) = r.stderr.splitlines()
    assert line.startswith(f"massprop: error: {path}: 2 of 2 parts have no properties (part ")


def test_check_and_moments_take_the_policies(tmp_path):
    bunny = MESHES / "stanford-bunny.obj"
    r = run("moments", bunny, "--order", "1", "--close-holes", "--format", "json", check_code=0)
    d = json.loads(r.stdout)
    assert d["moments"][0][3] > 0 and d["warnings"]
    run("check", bunny, "--weld-tolerance", "1e-9", check_code=1)


def test_fit_and_props_write_axes_in_one_layout(tmp_path):
    from conftest import rotation

    v, f = box(size=(3, 2, 1))
    r = rotation(3)
    path = tmp_path / "turned.obj"
    write_obj(path, v @ r.T, f)
    props = json.loads(run("props", path, "--format", "json", check_code=0).stdout)
    fit = json.loads(run("fit", path, "--shape", "box", "--format", "json", check_code=0).stdout)
    # both are lists of axes: the box's i-th axis (sizes descending) is the body's i-th
    # principal axis (moments ascending: the smallest about the longest edge), up to sign
    axes, box_axes = np.array(props["principal_axes"]), np.array(fit["rotation"])
    np.testing.assert_allclose(np.abs(box_axes @ axes.T).diagonal(), 1.0, atol=1e-12)
    # a longest edge of 3 lies along the box's first axis: the body's x axis turned
    np.testing.assert_allclose(np.abs(box_axes[0] @ r[:, 0]), 1.0, atol=1e-12)
    assert "same layout as principal_axes" in fit["conventions"]["rotation"]


def test_standard_input_zips_and_unknown_files_get_clear_messages(tmp_path):
    cow = (MESHES / "cow.obj").read_bytes()
    r = subprocess.run(
        [sys.executable, "-m", "massprop", "props", "-", "--format", "json"],
        input=cow,
        capture_output=True,
    )
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["file"] == "-"
    import zipfile

    with zipfile.ZipFile(tmp_path / "notes.zip", "w") as z:
        z.writestr("notes.txt", "not a model")
    r = run("props", tmp_path / "notes.zip", check_code=1)
    assert "read as 3MF, the zip-based mesh format, since the file is a zip package" in r.stderr
    (tmp_path / "noise").write_bytes(bytes(range(256)) * 3)
    r = run("props", tmp_path / "noise", check_code=1)
    assert "the file has no extension, and its content is not recognisable" in r.stderr


def test_no_traceback_for_empty_files_odd_names_or_missing_output_folders(tmp_path):
    import struct

    empty = tmp_path / "empty.stl"
    empty.write_bytes(b"x" * 80 + struct.pack("<I", 0))
    for cmd in (
        ["view", empty, "-o", tmp_path / "e.png"],
        ["report", empty, "-o", tmp_path / "e.html"],
    ):
        r = run(*cmd, check_code=1)
        assert "0 triangles: there is no surface" in r.stderr
    # a file name that is not UTF-8 (valid on Linux) is read and printed back as it is
    odd = os.fsencode(tmp_path) + b"/c\xffw.obj"
    with open(odd, "wb") as fh:
        fh.write((MESHES / "cow.obj").read_bytes())
    r = subprocess.run(
        [sys.executable.encode(), b"-m", b"massprop", b"props", odd], capture_output=True
    )
    assert r.returncode == 0 and b"Traceback" not in r.stderr, r.stderr
    assert r.stdout.startswith(odd)
    # an output folder that does not exist is blamed, not the input
    cow = MESHES / "cow.obj"
    for cmd in (
        ["view", cow, "-o", tmp_path / "no" / "x.png"],
        ["report", cow, "-o", tmp_path / "no" / "x.html"],
        ["fit", cow, "--shape", "box", "-o", tmp_path / "no" / "x.stl"],
    ):
        r = run(*cmd, check_code=1)
        assert f"{tmp_path / 'no'}" in r.stderr and "its folder does not exist" in r.stderr
        assert "cow.obj" not in r.stderr, r.stderr
