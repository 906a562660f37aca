"""URDF, SDF and MJCF inertials, checked by the simulators that read them: MuJoCo compiles
every MJCF, pybullet loads every URDF, and the numbers they hold are massprop's."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pybullet
import pytest
from conftest import MESHES, box

import massprop
from massprop._export.robot import quat_from_matrix, rpy_from_matrix
from massprop._robot.model import rpy_matrix

pytestmark = pytest.mark.integration

CLOSED = ["cow", "fandisk", "rocker-arm"]


def part(tmp_path, name, unit="cm", density="aluminium"):
    """The shared mesh saved as STL (what simulators read), and its properties."""
    mesh = massprop.load(MESHES / f"{name}.obj")
    path = tmp_path / f"{name}.stl"
    massprop.save(mesh, path)
    return path, massprop.mass_properties(massprop.load(path), unit=unit, density=density)


def quat_matrix(w, x, y, z):
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def assert_tensor(got, p, rtol=1e-9):
    np.testing.assert_allclose(got, p.inertia, rtol=0, atol=rtol * p.principal_moments[2])


@pytest.mark.parametrize("name", CLOSED)
@pytest.mark.parametrize("principal", [False, True])
@pytest.mark.parametrize("collision", ["mesh", "box", "ellipsoid"])
def test_mujoco_compiles_our_mjcf_to_our_numbers(tmp_path, name, principal, collision):
    path, p = part(tmp_path, name)
    xml = p.to_mjcf(principal=principal, full=True, mesh_file=str(path), collision=collision)
    m = mujoco.MjModel.from_xml_string(xml)
    assert m.body_mass[1] == pytest.approx(p.mass, rel=1e-12)
    np.testing.assert_allclose(m.body_ipos[1], p.center_of_mass, rtol=0, atol=1e-15)
    # MuJoCo diagonalises the tensor itself and keeps the rotation as a quaternion
    r = quat_matrix(*m.body_iquat[1])
    assert_tensor(r @ np.diag(m.body_inertia[1]) @ r.T, p)
    # the visual mesh sits where the file puts it in the body frame (MuJoCo keeps its
    # vertices in float32)
    g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "visual")
    k = m.geom_dataid[g]
    local = m.mesh_vert[m.mesh_vertadr[k] : m.mesh_vertadr[k] + m.mesh_vertnum[k]]
    placed = local @ quat_matrix(*m.geom_quat[g]).T + m.geom_pos[g]
    file_v = massprop.load(path).vertices * 0.01
    size = float(np.ptp(file_v, axis=0).max())
    np.testing.assert_allclose(placed.min(0), file_v.min(0), atol=1e-6 * size)
    np.testing.assert_allclose(placed.max(0), file_v.max(0), atol=1e-6 * size)


@pytest.mark.parametrize("name", CLOSED)
def test_mujoco_exact_mesh_inertia_agrees(tmp_path, name):
    path, p = part(tmp_path, name)
    xml = f"""<mujoco><asset><mesh name="m" file="{path}" scale="0.01 0.01 0.01"
      inertia="exact"/></asset><worldbody><body name="b"><freejoint/>
      <geom type="mesh" mesh="m" density="2700"/></body></worldbody></mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    assert m.body_mass[1] == pytest.approx(p.mass, rel=1e-9)
    np.testing.assert_allclose(m.body_ipos[1], p.center_of_mass, atol=1e-12)
    np.testing.assert_allclose(np.sort(m.body_inertia[1]), p.principal_moments, rtol=1e-9)


def bullet_inertial(urdf_path):
    client = pybullet.connect(pybullet.DIRECT)
    try:
        body = pybullet.loadURDF(
            str(urdf_path), flags=pybullet.URDF_USE_INERTIA_FROM_FILE, physicsClientId=client
        )
        info = pybullet.getDynamicsInfo(body, -1, physicsClientId=client)
    finally:
        pybullet.disconnect(client)
    mass, _, diag, pos, orn = info[:5]
    x, y, z, w = orn
    return mass, np.array(diag), np.array(pos), quat_matrix(w, x, y, z)


@pytest.mark.parametrize("name", CLOSED)
@pytest.mark.parametrize("frame", ["mesh", "principal"])
def test_pybullet_loads_our_urdf_with_our_numbers(tmp_path, name, frame):
    path, p = part(tmp_path, name)
    urdf = tmp_path / "robot.urdf"
    urdf.write_text(p.to_urdf(frame=frame, full=True, mesh_file=str(path), collision="box"))
    mass, diag, pos, r = bullet_inertial(urdf)
    assert mass == pytest.approx(p.mass, rel=1e-12)
    np.testing.assert_allclose(np.sort(diag), p.principal_moments, rtol=1e-12)
    np.testing.assert_allclose(pos, p.center_of_mass, atol=1e-15)
    # Bullet re-diagonalises a full tensor itself, with a Jacobi threshold that leaves
    # its axes good to ~1e-10
    assert_tensor(r @ np.diag(diag) @ r.T, p, rtol=1e-9)


def test_urdf_and_sdf_numbers_round_trip_and_follow_the_schema(tmp_path):
    path, p = part(tmp_path, "fandisk")
    el = ET.fromstring(p.to_urdf())
    assert el.tag == "inertial"
    assert [float(x) for x in el.find("origin").get("xyz").split()] == p.center_of_mass.tolist()
    assert float(el.find("mass").get("value")) == p.mass
    i = el.find("inertia")
    assert float(i.get("ixy")) == p.inertia[0, 1]  # the tensor entry, −∫xy dm
    assert float(i.get("iyz")) == p.inertia[1, 2]
    doc = ET.fromstring(p.to_sdf(full=True, mesh_file=str(path), frame="principal"))
    assert doc.tag == "sdf" and doc.get("version") == "1.9"
    inertial = doc.find("model/link/inertial")
    pose = [float(x) for x in inertial.find("pose").text.split()]
    assert len(pose) == 6 and pose[:3] == p.center_of_mass.tolist()
    r = rpy_matrix(*pose[3:])
    entries = {e.tag: float(e.text) for e in inertial.find("inertia")}
    assert set(entries) == {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}
    d = np.diag([entries["ixx"], entries["iyy"], entries["izz"]])
    assert_tensor(r @ d @ r.T, p, rtol=1e-12)
    assert float(inertial.find("mass").text) > 0
    assert doc.find("model/link/collision/geometry/mesh/uri").text.startswith("file://")


def test_rotation_conversions_invert_each_other():
    for seed in range(20):
        q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
        q *= np.sign(np.linalg.det(q))
        np.testing.assert_allclose(rpy_matrix(*rpy_from_matrix(q)), q, atol=1e-12)
        np.testing.assert_allclose(quat_matrix(*quat_from_matrix(q)), q, atol=1e-12)


def test_invalid_tensors_are_refused():
    # a box and, far from it, a smaller one turned inside out: integrated as given, the
    # second is negative mass, so the tensor is not positive definite
    v, f = box()
    v = np.asarray(v, dtype=float)
    f = np.asarray(f)
    far = v * 0.5 + [10.0, 0.0, 0.0]
    both = (np.vstack([v, far]), np.vstack([f, f[:, ::-1] + len(v)]))
    bad = massprop.mass_properties(both, unit="m", check=False)
    assert not (bad.positive_definite and bad.triangle_inequality)
    for write in (bad.to_urdf, bad.to_sdf, bad.to_mjcf):
        with pytest.raises(massprop.MassPropError, match="simulators reject it"):
            write()


def run(*args, code=0):
    r = subprocess.run(
        [sys.executable, "-m", "massprop", *map(str, args)], capture_output=True, text=True
    )
    assert r.returncode == code, r.stderr
    assert "Traceback" not in r.stderr
    return r


def test_cli_formats_and_the_unit_warning(tmp_path):
    path, p = part(tmp_path, "cow")
    out = run(
        "props", path, "--unit", "cm", "--density", "aluminium", "--format", "mjcf", "--principal"
    ).stdout
    el = ET.fromstring(out)
    assert float(el.get("mass")) == p.mass and el.get("diaginertia")
    r = run("props", path, "--format", "urdf")
    assert "no --unit given" in r.stderr and "taken as metres" in r.stdout
    full = run("props", path, "--unit", "mm", "--format", "urdf", "--full", "--link", "cow").stdout
    robot = ET.fromstring(full.split("\n", 1)[1])
    assert robot.find("link").get("name") == "cow"
    assert robot.find("link/visual/geometry/mesh").get("scale") == "0.001 0.001 0.001"


ROBOT = """<?xml version="1.0"?>
<!-- a test robot: everything but the inertials must survive byte for byte -->
<robot name="arm">
  <link name="base">
    <inertial>
      <mass value="99"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <collision>
      <origin xyz="0.1 -0.2 0.05" rpy="0.3 -0.2 1.1"/>
      <geometry>
        <mesh filename="package://parts/meshes/cow.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
  <joint name="j" type="fixed"><parent link="base"/><child link="tool"/></joint>
  <link name="tool">
    <visual>
      <geometry><mesh filename="meshes/fandisk.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="empty"/>
</robot>
"""


def without_inertials(text):
    import re

    return re.sub(r"\s*<inertial>.*?</inertial>", "", text, flags=re.S)


def test_urdf_fill_computes_links_and_keeps_the_rest(tmp_path):
    (tmp_path / "meshes").mkdir()
    for name in ("cow", "fandisk"):
        massprop.save(massprop.load(MESHES / f"{name}.obj"), tmp_path / "meshes" / f"{name}.stl")
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(ROBOT)
    out = tmp_path / "filled.urdf"
    r = run(
        "urdf-fill", urdf, "--material", "steel", "--package-path", f"parts={tmp_path}", "-o", out
    )
    assert "link 'empty': unchanged" in r.stderr
    assert "kg/m³ (water)" not in r.stderr  # a material was given
    # without a density, the one used is said, once
    water = tmp_path / "water.urdf"
    r = run("urdf-fill", urdf, "--package-path", f"parts={tmp_path}", "-o", water)
    (said,) = [line for line in r.stderr.splitlines() if "(water)" in line]
    assert said == (
        f"massprop: warning: {urdf}: no --density or --material: every link's geometry is "
        "taken at 1000 kg/m³ (water); give one, or --mass-from-model to keep the model's masses"
    )
    # an output folder that does not exist: the output is blamed, no traceback
    missing = tmp_path / "no" / "filled.urdf"
    bad = run(
        "urdf-fill",
        urdf,
        "--material",
        "steel",
        "--package-path",
        f"parts={tmp_path}",
        "-o",
        missing,
        code=1,
    )
    assert f"{missing}: cannot write it: its folder does not exist" in bad.stderr
    text = out.read_text()
    assert without_inertials(text) == without_inertials(ROBOT)
    root = ET.fromstring(text)
    links = {link.get("name"): link for link in root.findall("link")}
    assert links["empty"].find("inertial") is None
    # base: the cow in mm, placed by the collision origin; compare with the numbers
    # computed from the mesh moved the same way
    cow = massprop.load(tmp_path / "meshes" / "cow.stl")
    R = rpy_matrix(0.3, -0.2, 1.1)
    moved = (cow.vertices * 0.001 @ R.T + [0.1, -0.2, 0.05], cow.faces)
    ref = massprop.mass_properties(moved, density="steel", unit="m")
    el = links["base"].find("inertial")
    assert float(el.find("mass").get("value")) == pytest.approx(ref.mass, rel=1e-12)
    xyz = [float(x) for x in el.find("origin").get("xyz").split()]
    np.testing.assert_allclose(xyz, ref.center_of_mass, atol=1e-14)
    got = {k: float(v) for k, v in el.find("inertia").attrib.items()}
    assert got["ixy"] == pytest.approx(ref.inertia[0, 1], rel=1e-9)
    assert got["izz"] == pytest.approx(ref.inertia[2, 2], rel=1e-12)
    # tool: visual mesh only, in mm; round trip equals --unit mm exactly enough
    fan = run(
        "props",
        tmp_path / "meshes" / "fandisk.stl",
        "--unit",
        "mm",
        "--density",
        "steel",
        "--format",
        "json",
    ).stdout
    fan = json.loads(fan)
    tool = links["tool"].find("inertial")
    assert float(tool.find("mass").get("value")) == pytest.approx(fan["mass"], rel=1e-13)
    ti = {k: float(v) for k, v in tool.find("inertia").attrib.items()}
    assert ti["ixx"] == pytest.approx(fan["inertia"][0][0], rel=1e-12)
    # --mass-from-urdf keeps the mass the URDF gives
    kept = run("urdf-fill", urdf, "--package-path", f"parts={tmp_path}", "--mass-from-urdf").stdout
    base = ET.fromstring(kept).find("link/inertial/mass")
    assert base.get("value") == "99.0"


def test_urdf_fill_errors_are_clear(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(ROBOT)
    r = run("urdf-fill", urdf, code=1)
    assert "package 'parts'" in r.stderr and "--package-path parts=DIR" in r.stderr
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot><link name='x'>")
    assert "not valid XML" in run("urdf-fill", bad, code=1).stderr
    assert run("urdf-fill", urdf, "--package-path", "nonsense", code=2).stderr


def test_the_bare_elements_load_in_the_simulators(tmp_path):
    """The element-only output (what users paste into their own files) as well."""
    path, p = part(tmp_path, "rocker-arm")
    for principal in (False, True):
        element = p.to_mjcf(principal=principal)
        xml = (
            f"<mujoco><worldbody><body name='b'><freejoint/>{element}"
            "<geom type='sphere' size='0.01' contype='0' conaffinity='0'/>"
            "</body></worldbody></mujoco>"
        )
        m = mujoco.MjModel.from_xml_string(xml)
        assert m.body_mass[1] == pytest.approx(p.mass, rel=1e-12)
        r = quat_matrix(*m.body_iquat[1])
        assert_tensor(r @ np.diag(m.body_inertia[1]) @ r.T, p)
    for frame in ("mesh", "principal"):
        urdf = tmp_path / f"bare-{frame}.urdf"
        urdf.write_text(
            f"<robot name='r'><link name='l'>{p.to_urdf(frame=frame)}<collision><geometry>"
            "<box size='0.01 0.01 0.01'/></geometry></collision></link></robot>"
        )
        mass, diag, pos, r = bullet_inertial(urdf)
        assert mass == pytest.approx(p.mass, rel=1e-12)
        np.testing.assert_allclose(np.sort(diag), p.principal_moments, rtol=1e-12)
        assert_tensor(r @ np.diag(diag) @ r.T, p, rtol=1e-9)


def test_urdf_fill_fills_what_it_can_and_says_what_it_left(tmp_path):
    massprop.save(massprop.load(MESHES / "cow.obj"), tmp_path / "cow.stl")
    urdf = tmp_path / "partial.urdf"
    urdf.write_text(
        """<?xml version="1.0"?>
<robot name="r">
  <link name="good"><collision><geometry>
    <mesh filename="cow.stl" scale="0.001 0.001 0.001"/></geometry></collision></link>
  <link name="malformed"><collision><geometry>
    <mesh filename="package:///cow.stl"/></geometry></collision></link>
  <link name="gone"><collision><geometry>
    <mesh filename="missing.stl"/></geometry></collision></link>
  <link name="kept"><inertial><mass value="2"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>
"""
    )
    out = tmp_path / "filled.urdf"
    r = run("urdf-fill", urdf, "--material", "steel", "-o", out, code=1)
    # the missing mesh: one warning naming it once, the link left as it was
    assert "link 'gone': left as it is" in r.stderr
    assert r.stderr.count("missing.stl") == 1 and "no such file" in r.stderr
    # package:/// names no package (ROS refuses it): said as malformed, once
    assert r.stderr.count("package:///cow.stl") == 1
    assert "a malformed URI" in r.stderr and "did you mean 'package://cow.stl'" in r.stderr
    root = ET.fromstring(out.read_text())
    links = {link.get("name"): link for link in root.findall("link")}
    # a path relative to the URDF: the good link is filled
    cow = massprop.mass_properties(
        (
            massprop.load(tmp_path / "cow.stl").vertices * 0.001,
            massprop.load(tmp_path / "cow.stl").faces,
        ),
        density="steel",
        unit="m",
    )
    mass = float(links["good"].find("inertial/mass").get("value"))
    assert mass == pytest.approx(cow.mass, rel=1e-12)
    assert links["gone"].find("inertial") is None
    assert links["malformed"].find("inertial") is None
    assert links["kept"].find("inertial/mass").get("value") == "2"


def test_full_files_get_a_mesh_their_simulator_loads_beside_them(tmp_path):
    src = tmp_path / "in"
    src.mkdir()
    ply = src / "hammer.ply"
    ply.write_bytes((MESHES.parent / "assemblies" / "hammer.ply").read_bytes())
    out = tmp_path / "out"
    out.mkdir()
    model = out / "hammer.xml"
    r = run("props", ply, "--unit", "mm", "--format", "mjcf", "--full", "-o", model)
    assert "MJCF loaders do not read .ply" in r.stderr
    assert (out / "hammer.stl").is_file()
    text = model.read_text()
    assert 'file="hammer.stl"' in text  # relative to the model file
    m = mujoco.MjModel.from_xml_path(str(model))  # loads from its own folder
    assert m.body_mass[1] == pytest.approx(5500e-9 * 1.0, rel=1e-9)
    # an STL input is referenced where it is, relative to the output
    stl = out / "hammer.stl"
    urdf = tmp_path / "robot.urdf"
    run("props", stl, "--unit", "mm", "--format", "urdf", "--full", "-o", urdf)
    mesh = ET.fromstring(urdf.read_text().split("\n", 1)[1]).find(".//mesh")
    assert mesh.get("filename") == os.path.join("out", "hammer.stl")
