"""Assemblies end to end: a three-part hammer (steel head, aluminium shaft, rubber grip
sharing the shaft's bottom face) written in every format with its part names or colours,
read back, given a density per part, against the closed form of three boxes."""

from __future__ import annotations

import json
import struct
import subprocess
import sys

import numpy as np
import pytest
from conftest import CLOSED, MESHES, OPEN, box
from writers import write_3mf, write_ascii_stl_solids, write_gltf, write_obj_parts

import massprop

# (name, size mm, centre mm, material, kg/m^3)
HAMMER = [
    ("head", (40.0, 10.0, 10.0), (0.0, 0.0, 45.0), "steel", 7850.0),
    ("shaft", (5.0, 5.0, 40.0), (0.0, 0.0, 20.0), "aluminium", 2700.0),
    ("grip", (5.0, 5.0, 20.0), (0.0, 0.0, -10.0), "rubber", 1100.0),
]
COLOURS = {"head": (160, 160, 160), "shaft": (200, 30, 10), "grip": (20, 20, 20)}


def hexcode(rgb) -> str:
    return "#" + "".join(f"{c:02x}" for c in rgb)


HEX = {n: hexcode(c) for n, c in COLOURS.items()}


def pieces():
    return [(name, *box(size, centre)) for name, size, centre, _, _ in HAMMER]


def closed_form(unit_m: float = 1e-3):
    """Mass, centre of mass and inertia of the three boxes, SI."""
    masses, centres, own = [], [], []
    for _, size, centre, _, rho in HAMMER:
        a, b, c = (s * unit_m for s in size)
        m = rho * a * b * c
        masses.append(m)
        centres.append(np.array(centre) * unit_m)
        own.append(m / 12 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b]))
    total = sum(masses)
    com = sum(m * c for m, c in zip(masses, centres, strict=True)) / total
    inertia = np.zeros((3, 3))
    for m, c, i in zip(masses, centres, own, strict=True):
        d = c - com
        inertia += i + m * (d @ d * np.eye(3) - np.outer(d, d))
    return total, com, inertia


def joined():
    vs, fs, base = [], [], 0
    for _, v, f in pieces():
        vs.append(v)
        fs.append(f + base)
        base += len(v)
    return np.vstack(vs), fs


def write_solidworks_ply(path):
    """Binary PLY as SolidWorks writes it: CRLF header, float xyz, int indices, and an
    RGBA colour per face marking the body."""
    v, fs = joined()
    faces = [(t, COLOURS[name]) for (name, _, _), f in zip(pieces(), fs, strict=True) for t in f]
    header = (
        "ply\r\nformat binary_little_endian 1.0\r\ncomment SOLIDWORKS generated\r\n"
        f"element vertex {len(v)}\r\nproperty float x\r\nproperty float y\r\n"
        f"property float z\r\nelement face {len(faces)}\r\n"
        "property list uchar int vertex_indices\r\nproperty uchar red\r\n"
        "property uchar green\r\nproperty uchar blue\r\nproperty uchar alpha\r\nend_header\r\n"
    )
    with open(path, "wb") as fh:
        fh.write(header.encode())
        fh.write(np.asarray(v, "<f4").tobytes())
        for t, (r, g, b) in faces:
            fh.write(struct.pack("<B3i4B", 3, *map(int, t), r, g, b, 255))


def write_coloured_stl(path):
    """Binary STL with VisCAM/SolidView 15-bit facet colours (bit 15 set)."""
    out = [b"binary stl with facet colours".ljust(80, b" ")]
    tris = [(v[t], COLOURS[name]) for name, v, f in pieces() for t in f]
    out.append(struct.pack("<I", len(tris)))
    for p, (r, g, b) in tris:
        attr = 0x8000 | (r >> 3) << 10 | (g >> 3) << 5 | (b >> 3)
        out.append(struct.pack("<12fH", 0, 0, 0, *p.reshape(-1), attr))
    with open(path, "wb") as fh:
        fh.write(b"".join(out))


def write_hammer(fmt, tmp_path):
    """The hammer as `fmt`; returns the path and the name of each HAMMER part in it."""
    names = {n: n for n, *_ in HAMMER}
    if fmt == "obj":
        v, fs = joined()
        path = tmp_path / "hammer.obj"
        write_obj_parts(path, v, [(n, f) for (n, _, _), f in zip(pieces(), fs, strict=True)])
    elif fmt == "ascii-stl":
        path = tmp_path / "hammer.stl"
        write_ascii_stl_solids(path, pieces())
    elif fmt == "binary-stl":
        path = tmp_path / "hammer.stl"
        write_coloured_stl(path)
        # 5 bits per channel, read back to 8 as (c5 * 255 + 15) // 31
        names = {n: hexcode(((c >> 3) * 255 + 15) // 31 for c in COLOURS[n]) for n in names}
    elif fmt == "ply":
        path = tmp_path / "hammer.ply"
        write_solidworks_ply(path)
        names = HEX
    elif fmt == "gltf":
        path = tmp_path / "hammer.gltf"
        v, f = box()
        nodes = [
            {"mesh": 0, "name": n, "translation": list(c), "scale": list(s)}
            for n, s, c, _, _ in HAMMER
        ]
        write_gltf(path, v, f, nodes=nodes, embed=True)
    elif fmt == "3mf":
        path = tmp_path / "hammer.3mf"
        objects = [(k + 1, n, v, f) for k, (n, v, f) in enumerate(pieces())]
        write_3mf(path, objects, [(k + 1, None) for k in range(3)])
    return path, names


FORMATS = ["obj", "ascii-stl", "binary-stl", "ply", "gltf", "3mf"]


@pytest.mark.parametrize("fmt", FORMATS)
def test_every_format_gives_its_parts_their_densities(fmt, tmp_path):
    path, names = write_hammer(fmt, tmp_path)
    mesh = massprop.load(path)
    assert [p.name for p in mesh.parts] == [names[n] for n, *_ in HAMMER]
    density = {names[n]: material for n, _, _, material, _ in HAMMER}
    p = massprop.mass_properties(mesh, unit="mm", density=density)
    mass, com, inertia = closed_form()
    assert p.mass == pytest.approx(mass, rel=1e-6 if fmt in ("ply", "binary-stl") else 1e-14)
    np.testing.assert_allclose(p.center_of_mass, com, rtol=0, atol=1e-9)
    np.testing.assert_allclose(p.inertia, inertia, rtol=1e-6, atol=1e-15)
    assert [q.material for q in p.parts] == [m for *_, m, _ in HAMMER]
    assert any("parts touch along" in w for w in p.warnings), p.warnings
    by_name = {q.name: q.properties for q in p.parts}
    for n, size, _, _, rho in HAMMER:
        q = by_name[names[n]]
        assert q.density == rho
        assert q.volume == pytest.approx(np.prod(size) * 1e-9, rel=1e-6)


def test_the_api_refuses_wrong_names_and_lists_the_parts(tmp_path):
    path, _ = write_hammer("obj", tmp_path)
    mesh = massprop.load(path)
    with pytest.raises(
        massprop.MassPropError, match="no part is named 'hed'; the parts are 'head'"
    ):
        massprop.mass_properties(mesh, unit="mm", density={"hed": "steel"})
    with pytest.raises(massprop.MassPropError, match="no density for parts 'shaft', 'grip'"):
        massprop.mass_properties(mesh, unit="mm", density={"head": "steel"})
    p = massprop.mass_properties(mesh, unit="mm", density={"head": "steel"}, default="pla")
    assert p.parts[2].properties.density == 1240.0
    # a known mass for one part: its density follows
    p = massprop.mass_properties(mesh, unit="mm", density="steel", mass={"grip": 0.001})
    assert p.parts[2].properties.mass == pytest.approx(0.001, rel=1e-15)
    assert p.parts[2].properties.density == pytest.approx(0.001 / 5e-7, rel=1e-12)
    # one density for all: the same as the mesh integrated as one
    whole = massprop.mass_properties(mesh, unit="mm", density="steel")
    listed = massprop.mass_properties(mesh, unit="mm", density="steel", parts=True)
    assert listed.mass == whole.mass and len(listed.parts) == 3 and not whole.parts
    d = listed.to_dict()
    assert [q["name"] for q in d["parts"]] == ["head", "shaft", "grip"]
    assert d["parts"][0]["closed"] is True and "mass" in d["parts"][0]


def test_overlapping_parts_are_named_in_the_warning(tmp_path):
    a, fa = box((2, 2, 2), (0, 0, 0))
    b, fb = box((2, 2, 2), (1, 1, 1))
    mesh = massprop.Mesh(
        np.vstack([a, b]),
        np.vstack([fa, fb + 8]),
        parts=[massprop.Part("left", 0, 12), massprop.Part("right", 12, 24)],
    )
    p = massprop.mass_properties(mesh, density={"left": 1.0, "right": 2.0})
    assert p.mass == 8.0 + 16.0
    assert any("part 'left' and part 'right' overlap" in w for w in p.warnings), p.warnings


def test_every_closed_cycle_among_the_real_meshes_gets_an_answer():
    for name in CLOSED + OPEN:
        mesh = massprop.load(MESHES / f"{name}.obj")
        report = massprop.check(mesh)
        if report.closed:
            p = massprop.mass_properties(mesh)
            assert p.volume > 0, name
        else:
            assert report.unbalanced_edges > 0, name
            with pytest.raises(massprop.MeshError) as err:
                massprop.mass_properties(mesh)
            assert "boundary edges" in str(err.value) or "unbalanced" in str(err.value)
    assert all(massprop.check(massprop.load(MESHES / f"{n}.obj")).closed for n in CLOSED)


def run(*args, code=None):
    r = subprocess.run(
        [sys.executable, "-m", "massprop", *map(str, args)], capture_output=True, text=True
    )
    if code is not None:
        assert r.returncode == code, (r.stdout, r.stderr)
    assert "Traceback" not in r.stderr
    return r


def test_parts_then_props_with_densities_on_the_command_line(tmp_path):
    path, _ = write_hammer("ply", tmp_path)
    r = run("parts", path, "--unit", "mm", code=0)
    assert HEX["head"] in r.stdout and "yes" in r.stdout
    listed = json.loads(run("parts", path, "--unit", "mm", "--format", "json", code=0).stdout)
    assert [p["name"] for p in listed["parts"]] == list(HEX.values())
    flags = [f"--density={HEX[n]}={m}" for n, _, _, m, _ in HAMMER]
    r = run("props", path, "--unit", "mm", *flags, "--format", "json", code=0)
    d = json.loads(r.stdout)
    mass, com, _ = closed_form()
    assert d["mass"] == pytest.approx(mass, rel=1e-6)
    assert [p["material"] for p in d["parts"]] == ["steel", "aluminium", "rubber"]
    text = run("props", path, "--unit", "mm", *flags, code=0).stdout
    assert "mean density" in text and f"  '{HEX['grip']}' (12 faces, rubber)  " in text
    # a typo names the parts; --mass KG with densities per part is a usage error
    r = run("props", path, "--unit", "mm", "--density", "#a0a0a1=steel", code=1)
    assert "no part is named '#a0a0a1'" in r.stderr and HEX["head"] in r.stderr
    r = run("props", path, "--density", f"{HEX['head']}=steel", "--mass", "2", code=2)
    assert "--mass NAME=KG" in r.stderr


def test_density_files_in_toml_and_json(tmp_path):
    path, _ = write_hammer("obj", tmp_path)
    toml = tmp_path / "parts.toml"
    toml.write_text('default = "aluminium"\n[density]\nhead = "steel"\n[mass]\ngrip = 0.5e-3\n')
    js = tmp_path / "parts.json"
    js.write_text(json.dumps({"default": 2700, "density": {"head": 7850}, "mass": {"grip": 5e-4}}))
    want = 7850 * 4e-6 + 2700 * 1e-6 + 5e-4
    for f in ([toml] if sys.version_info >= (3, 11) else []) + [js]:
        r = run("props", path, "--unit", "mm", "--density-file", f, "--format", "json", code=0)
        assert json.loads(r.stdout)["mass"] == pytest.approx(want, rel=1e-14)
    # the command line wins over the file
    r = run(
        "props",
        path,
        "--unit",
        "mm",
        "--density-file",
        js,
        "--density",
        "head=1000",
        "--format",
        "json",
        code=0,
    )
    want = 1000 * 4e-6 + 2700 * 1e-6 + 5e-4
    assert json.loads(r.stdout)["mass"] == pytest.approx(want, rel=1e-14)
    bad = tmp_path / "bad.json"
    bad.write_text('{"densities": {}}')
    r = run("props", path, "--density-file", bad, code=2)
    assert "bad.json" in r.stderr and "'density' table" in r.stderr


def test_batch_records_carry_the_parts(tmp_path):
    path, _ = write_hammer("obj", tmp_path)
    out = tmp_path / "r.jsonl"
    run(
        "batch",
        path,
        "--out",
        out,
        "--unit",
        "mm",
        "--density",
        "head=steel",
        "--density",
        "shaft=aluminium",
        "--density",
        "grip=rubber",
        "--no-progress",
        code=0,
    )
    rec = json.loads(out.read_text().splitlines()[0])
    parts = json.loads(rec["parts"])
    assert [p["name"] for p in parts] == ["head", "shaft", "grip"]
    assert rec["mass"] == pytest.approx(closed_form()[0], rel=1e-14)


def test_robot_outputs_and_the_report_list_the_parts(tmp_path):
    path, _ = write_hammer("obj", tmp_path)
    flags = [f"--density={n}={m}" for n, _, _, m, _ in HAMMER]
    mass, com, inertia = closed_form()
    for fmt in ("urdf", "sdf", "mjcf"):
        out = run("props", path, "--unit", "mm", *flags, "--format", fmt, code=0).stdout
        assert "one inertial for 3 parts" in out and "grip (12 faces, rubber)" in out
    import xml.dom.minidom

    full = run("props", path, "--unit", "mm", *flags, "--format", "urdf", "--full", code=0)
    doc = xml.dom.minidom.parseString(full.stdout)
    m = doc.getElementsByTagName("mass")[0].getAttribute("value")
    assert float(m) == pytest.approx(mass, rel=1e-14)
    html_path = tmp_path / "r.html"
    run("report", path, "-o", html_path, "--unit", "mm", *flags, code=0)
    text = html_path.read_text()
    assert "3 part(s): density (g/mm³)" in text and "rubber" in text and "mean density" in text


def test_the_bundled_hammer_is_the_one_its_writer_makes(tmp_path):
    bundled = MESHES.parent / "assemblies" / "hammer.ply"
    write_solidworks_ply(tmp_path / "h.ply")
    assert bundled.read_bytes() == (tmp_path / "h.ply").read_bytes()
    mesh = massprop.load(bundled)
    density = {HEX[n]: m for n, _, _, m, _ in HAMMER}
    p = massprop.mass_properties(mesh, unit="mm", density=density)
    mass, com, inertia = closed_form()
    assert p.mass == pytest.approx(mass, rel=1e-15)
    np.testing.assert_allclose(p.inertia, inertia, rtol=1e-14)
