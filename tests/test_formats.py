"""Every format, written by the tests' own writers: the same solid gives the same
numbers to the last digit, transforms and parts are applied, broken files are explained."""

from __future__ import annotations

import re
import subprocess
import sys

import numpy as np
import pytest
from conftest import MESHES, box, lumpy, rotation, write_binary_stl, write_obj
from writers import (
    write_3mf,
    write_ascii_stl_solids,
    write_glb,
    write_gltf,
    write_obj_parts,
    write_off,
    write_ply,
)

import massprop


def f32_exact(v):
    """Coordinates representable in float32, so STL and glTF hold the same solid."""
    return np.asarray(v, dtype=np.float32).astype(np.float64)


def write_all(tmp_path, v, f) -> dict[str, object]:
    paths = {
        "stl": tmp_path / "m.stl",
        "obj": tmp_path / "m.obj",
        "ply-ascii": tmp_path / "a.ply",
        "ply-le": tmp_path / "le.ply",
        "ply-be": tmp_path / "be.ply",
        "off": tmp_path / "m.off",
        "gltf": tmp_path / "m.gltf",
        "gltf-embedded": tmp_path / "e.gltf",
        "glb": tmp_path / "m.glb",
        "3mf": tmp_path / "m.3mf",
    }
    write_binary_stl(paths["stl"], v, f)
    write_obj(paths["obj"], v, f)
    write_ply(paths["ply-ascii"], v, f, "ascii")
    write_ply(paths["ply-le"], v, f, "binary_little_endian")
    write_ply(paths["ply-be"], v, f, "binary_big_endian")
    write_off(paths["off"], v, f)
    write_gltf(paths["gltf"], v, f)
    write_gltf(paths["gltf-embedded"], v, f, embed=True)
    write_glb(paths["glb"], v, f)
    write_3mf(paths["3mf"], [(1, "part", v, f)], [(1, None)], unit="meter")
    return paths


def same(p: massprop.MassProperties, q: massprop.MassProperties) -> None:
    assert p.volume == q.volume
    assert np.array_equal(p.inertia, q.inertia)
    assert np.array_equal(p.center_of_mass, q.center_of_mass)


def test_every_format_gives_the_same_numbers(tmp_path):
    v, f = lumpy(10)
    v = f32_exact(v * 3.0 + 5.0)
    ref = massprop.mass_properties((v, f))
    for name, path in write_all(tmp_path, v, f).items():
        mesh = massprop.load(path)
        same(massprop.mass_properties(mesh), ref)
        assert len(mesh.faces) == len(f), name


@pytest.mark.parametrize("model", ["cow", "fandisk", "rocker-arm"])
def test_shared_models_through_every_format(tmp_path, model):
    orig = massprop.load(MESHES / f"{model}.obj")
    v, f = f32_exact(orig.vertices), orig.faces
    ref = massprop.mass_properties((v, f))
    for path in write_all(tmp_path, v, f).values():
        same(massprop.mass_properties(massprop.load(path)), ref)


def test_the_content_decides_when_the_extension_lies(tmp_path):
    v, f = box()
    ply = tmp_path / "really-a-ply.stl"
    write_ply(ply, v, f, "binary_little_endian")
    obj = tmp_path / "really-an-obj.ply"
    write_obj(obj, v, f)
    for path in (ply, obj):
        assert massprop.mass_properties(massprop.load(path)).volume == 1.0


def test_obj_objects_and_stl_solids_are_parts(tmp_path):
    a, fa = box(center=(0, 0, 0))
    b, fb = box(size=(2, 2, 2), center=(5, 0, 0))
    v = np.vstack([a, b])
    path = tmp_path / "two.obj"
    write_obj_parts(path, v, [("left", fa), ("right", fb + len(a))])
    mesh = massprop.load(path)
    assert [(p.name, p.start, p.end) for p in mesh.parts] == [("left", 0, 12), ("right", 12, 24)]
    parts = massprop.mass_properties_per_part(mesh)
    assert [(p.name, p.properties.volume) for p in parts] == [("left", 1.0), ("right", 8.0)]
    whole = massprop.mass_properties(mesh)
    total = parts[0].properties + parts[1].properties
    assert total.volume == whole.volume
    np.testing.assert_allclose(total.inertia, whole.inertia, rtol=1e-14, atol=1e-14)
    stl = tmp_path / "two.stl"
    write_ascii_stl_solids(stl, [("left", a, fa), ("right", b, fb)])
    assert [p.name for p in massprop.load(stl).parts] == ["left", "right"]


def test_gltf_node_transforms_are_composed(tmp_path):
    v, f = lumpy(8)
    v = f32_exact(v)
    # parent: translation and a rotation about z by 90°; child: uniform scale 2
    s = np.sqrt(0.5)
    nodes = [
        {
            "name": "parent",
            "translation": [10.0, -2.0, 0.5],
            "rotation": [0, 0, s, s],
            "children": [1],
        },
        {"name": "child", "mesh": 0, "scale": [2.0, 2.0, 2.0], "_child": True},
    ]
    path = tmp_path / "t.glb"
    write_glb(path, v, f, nodes)
    mesh = massprop.load(path)
    assert mesh.unit == "m" and [p.name for p in mesh.parts] == ["child"]
    R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    expect = massprop.mass_properties((2.0 * v @ R.T + [10.0, -2.0, 0.5], f))
    got = massprop.mass_properties(mesh)
    assert got.volume == pytest.approx(expect.volume, rel=1e-14)
    np.testing.assert_allclose(got.center_of_mass, expect.center_of_mass, rtol=1e-14)
    np.testing.assert_allclose(got.inertia, expect.inertia, atol=1e-13 * expect.inertia.max())
    assert got.unit == "m" and got.unit_source == "file"


def test_a_mirroring_transform_keeps_faces_outward(tmp_path):
    v, f = box((1, 2, 3))
    path = tmp_path / "mirror.gltf"
    write_gltf(path, v, f, [{"mesh": 0, "scale": [-1.0, 1.0, 1.0]}])
    p = massprop.mass_properties(massprop.load(path))
    assert p.volume == 6.0 and not p.warnings


def test_3mf_components_items_and_unit(tmp_path):
    v, f = box((10, 20, 30), (5, 10, 15))  # mm
    move = [1, 0, 0, 0, 1, 0, 0, 0, 1, 100.0, 0, 0]
    path = tmp_path / "assembly.3mf"
    write_3mf(
        path,
        [(1, "brick", v, f), (2, "pair", [(1, None), (1, move)])],
        [(2, [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 50.0])],
    )
    mesh = massprop.load(path)
    assert mesh.unit == "mm" and mesh.parts[0].name == "pair"
    p = massprop.mass_properties(mesh, density="aluminium")
    assert p.unit == "m" and p.input_unit == "mm"
    assert p.volume == pytest.approx(2 * 6e-6, rel=1e-14)
    assert p.mass == pytest.approx(2 * 6e-6 * 2700, rel=1e-14)
    np.testing.assert_allclose(p.center_of_mass, [0.055, 0.010, 0.065], rtol=1e-14)


@pytest.mark.parametrize(
    ("name", "content", "message"),
    [
        (
            "bad.ply",
            b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nelement face 0\n"
            b"property list uchar int vertex_indices\nend_header\n",
            "lacks scalar x, y and z",
        ),
        ("bad.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n", "the file ends after 2 of the 3 vertices"),
        ("bad.glb", b"glTF\x02\x00\x00\x00\xff\x00\x00\x00", "header announces 255 bytes"),
        ("bad.3mf", b"PK\x03\x04 not really a zip", "not a 3MF (zip) package"),
        ("bad.obj", b"v 0 0 0\nf 1 2 3\n", "vertex index 3 is past the end"),
    ],
)
def test_broken_files_name_the_file_and_the_problem(tmp_path, name, content, message):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(massprop.MeshFormatError, match=re.escape(message)) as err:
        massprop.load(path)
    assert str(path) in str(err.value)
    run = subprocess.run(
        [sys.executable, "-m", "massprop", "props", str(path)], capture_output=True, text=True
    )
    assert run.returncode == 1 and "Traceback" not in run.stderr
    assert run.stderr.startswith(f"massprop: error: {path}: ")


def test_save_writes_every_format_that_reads_back(tmp_path):
    v, f = box((1, 2, 3), (0.5, 1.0, 1.5))
    R = rotation(4)
    mesh = massprop.Mesh(f32_exact(v @ R.T), f)
    ref = massprop.mass_properties(mesh)
    for ext in ("stl", "obj", "ply", "off", "glb", "3mf"):
        path = tmp_path / f"out.{ext}"
        massprop.save(mesh, path)
        same(massprop.mass_properties(massprop.load(path)), ref)
