"""Every body the simulator creates is read, and nothing not read is called "ok": MJCF
``<include>``, ``<frame>``, ``<replicate>``, ``<attach>`` and inline meshes read as MuJoCo
reads them (the body names and the compiled inertials compared with the installed
MuJoCo), what cannot be read named with exit 3, the MuJoCo "as loaded" column and the
whole robot equal to what MuJoCo compiles, open meshes "unchecked" with what makes them
checkable, and massless fixed frames judged as each simulator does."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import mujoco
import numpy as np
import pytest

from massprop.cli import main

pytestmark = pytest.mark.integration

ROBOTS = Path(__file__).resolve().parent.parent / "data" / "robots"
OMX = ROBOTS / "open_manipulator_x"

MAIN = """<mujoco model="t">
  <compiler angle="degree" boundmass="0.001" balanceinertia="true"/>
  <include file="parts/arm.xml"/>
  <asset>
    <mesh name="tet" vertex="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1" face="0 2 1  0 1 3  0 3 2  1 2 3"/>
    <mesh name="cloud" vertex="0 0 0  .2 0 0  0 .2 0  0 0 .2  .2 .2 .2  .05 .05 .05" scale="1 2 1"/>
    <model name="hand" file="hand.xml"/>
  </asset>
  <worldbody>
    <frame pos="1 0 0" euler="0 0 90">
      <body name="a" pos="0 1 0">
        <joint type="hinge"/>
        <geom type="box" size=".1 .2 .3"/>
        <frame pos="0 0 .5" euler="30 0 0">
          <geom type="capsule" size=".05 .2"/>
          <geom type="mesh" mesh="tet" density="2000"/>
        </frame>
      </body>
    </frame>
    <replicate count="12" offset="0.3 0 0" euler="0 0 10" sep="-">
      <body name="r" pos="0 0 1">
        <freejoint/>
        <geom type="sphere" size=".05" density="500"/>
        <replicate count="2" offset="0 0 .1">
          <geom type="mesh" mesh="cloud"/>
        </replicate>
      </body>
    </replicate>
    <body name="b" pos="0 0 2">
      <joint type="slide"/>
      <inertial pos="0 0 0.1" mass="2" fullinertia="1 1 3 0 0 0"/>
      <attach model="hand" body="palm" prefix="h_"/>
    </body>
  </worldbody>
</mujoco>
"""
ARM = """<mujoco><worldbody>
  <body name="inc" pos="0 0 3"><joint/><geom type="cylinder" size=".1 .2"/></body>
</worldbody></mujoco>
"""
HAND = """<mujoco model="hand"><compiler angle="radian"/><worldbody>
  <body name="palm" pos="0 .1 0" euler="0 0 1.5707963">
    <joint/><geom type="ellipsoid" size=".1 .05 .02"/>
    <body name="finger" pos=".1 0 0">
      <joint/><geom type="cylinder" fromto="0 0 0 .1 0 0" size=".01"/>
    </body>
  </body>
</worldbody></mujoco>
"""


def doctor(capsys, *args):
    code = main(["doctor", *map(str, args), "--format", "json"])
    out = capsys.readouterr()
    return json.loads(out.out), code, out.err


@pytest.fixture()
def scene(tmp_path):
    (tmp_path / "parts").mkdir()
    (tmp_path / "parts" / "arm.xml").write_text(ARM)
    (tmp_path / "hand.xml").write_text(HAND)
    path = tmp_path / "main.xml"
    path.write_text(MAIN)
    return path


def compiled(path):
    """MuJoCo's bodies (world excluded): name → (mass, ipos, sorted principal moments)."""
    m = mujoco.MjModel.from_xml_path(str(path))
    return m, {
        m.body(i).name: (float(m.body_mass[i]), m.body_ipos[i].copy(), np.sort(m.body_inertia[i]))
        for i in range(1, m.nbody)
    }


def test_every_body_mujoco_creates_is_read_with_what_mujoco_loads(capsys, scene):
    m, bodies = compiled(scene)
    rep, code, err = doctor(capsys, scene)
    reported = {r["link"]: r for r in rep["links"]}
    # 1 framed body, 12 replicas named r-00 ... r-11, a body and the attached hand, the
    # included body: the names MuJoCo gives them
    assert set(reported) == set(bodies)
    assert {f"r-{i:02d}" for i in range(12)} <= set(reported)
    assert {"h_palm", "h_finger", "inc"} <= set(reported)
    for name, (mass, ipos, lam) in bodies.items():
        got = reported[name]["as_loaded"]["mujoco"]["inertial"]
        assert got is not None, name
        # float32 mesh storage in MuJoCo: 1e-6 where a mesh is in the body
        tol = 1e-6 if name.startswith(("a", "r-")) else 1e-12
        assert got["mass"] == pytest.approx(mass, rel=tol), name
        assert np.allclose(got["center_of_mass"], ipos, rtol=tol, atol=tol * 1e-3), name
        ours = np.sort(np.linalg.eigvalsh(np.array(got["inertia"])))
        assert np.allclose(ours, lam, rtol=tol, atol=1e-15), name
    # b's fullinertia fails A + B >= C: balanceinertia sets the three to their mean
    assert np.allclose(bodies["b"][2], [5 / 3] * 3)
    assert rep["counts"]["unchecked"] == 0 and not rep["unread"], rep["unread"]


def test_the_whole_robot_is_what_mujoco_weighs(capsys, scene):
    m, _ = compiled(scene)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    rep, _, _ = doctor(capsys, scene)
    whole = rep["whole"]["mujoco as loaded"]
    assert whole["mass"] == pytest.approx(mujoco.mj_getTotalmass(m), rel=1e-9)
    # the world's subtree centre of mass at qpos0 (every joint at zero)
    assert np.allclose(whole["center_of_mass"], d.subtree_com[0], rtol=1e-7, atol=1e-9)
    assert sum(whole["shares"].values()) == pytest.approx(1.0)


def test_settotalmass_scales_every_body_as_mujoco_does(capsys, tmp_path):
    path = tmp_path / "cheetah_like.xml"
    path.write_text(
        """<mujoco><compiler settotalmass="14"/><worldbody>
        <body name="torso"><freejoint/><geom type="capsule" fromto="-.5 0 0 .5 0 0" size=".046"/>
          <body name="leg" pos=".5 0 0">
            <joint/><geom type="capsule" size=".04 .1" density="700"/>
          </body>
          <body name="head" pos="-.5 0 0"><joint/>
            <inertial pos="0 0 .1" mass="3" diaginertia=".1 .2 .25"/></body>
        </body></worldbody></mujoco>"""
    )
    m, bodies = compiled(path)
    rep, code, _ = doctor(capsys, path)
    reported = {r["link"]: r for r in rep["links"]}
    for name, (mass, _, lam) in bodies.items():
        got = reported[name]["as_loaded"]["mujoco"]["inertial"]
        assert got["mass"] == pytest.approx(mass, rel=1e-12)
        assert np.allclose(np.sort(np.linalg.eigvalsh(got["inertia"])), lam, rtol=1e-12)
    assert rep["whole"]["mujoco as loaded"]["mass"] == pytest.approx(14.0, rel=1e-12)
    # the authored inertial is checked as written (what --fix writes back), with the scale
    # said; what MuJoCo uses is its column
    head = reported["head"]
    assert head["authored"]["mass"] == 3.0
    assert any("settotalmass" in n for n in head["notes"])


def test_settotalmass_leaves_right_inertials_right(capsys, tmp_path):
    # two 0.2 m boxes of 1 kg with the right tensors, scaled by MuJoCo to 20 kg in all
    six = " ".join(["0.006666666666666667"] * 3)
    body = (
        '<body name="{}" pos="{} 0 0"><joint/><inertial pos="0 0 0" mass="1" diaginertia="{}"/>'
        '<geom type="box" size=".1 .1 .1"/></body>'
    )
    bodies_xml = body.format("a", 0, six) + body.format("b", 1, six)
    path = tmp_path / "stm.xml"
    path.write_text(
        f'<mujoco><compiler settotalmass="20"/><worldbody>{bodies_xml}</worldbody></mujoco>'
    )
    rep, code, _ = doctor(capsys, path)
    assert code == 0 and rep["counts"]["ok"] == 2, rep["links"][0]
    _, bodies = compiled(path)
    assert [r["as_loaded"]["mujoco"]["inertial"]["mass"] for r in rep["links"]] == [
        pytest.approx(bodies["a"][0]),
        pytest.approx(bodies["b"][0]),
    ]
    out = tmp_path / "fixed.xml"
    assert main(["doctor", str(path), "--fix", str(out)]) == 0
    assert 'mass="1"' in out.read_text()  # nothing to fix: the masses stay as written


def test_a_moving_body_weighed_from_nothing_is_refused_as_mujoco_refuses_it(capsys, tmp_path):
    path = tmp_path / "zero.xml"
    path.write_text(
        '<mujoco><worldbody><body name="v"><joint/><geom size=".1" density="0"/></body>'
        "</worldbody></mujoco>"
    )
    with pytest.raises(ValueError, match="mjMINVAL"):
        mujoco.MjModel.from_xml_path(str(path))
    rep, code, _ = doctor(capsys, path)
    assert code == 1 and rep["links"][0]["simulators"]["mujoco"] == "reject"
    assert rep["links"][0]["status"] == "invalid"


def test_numbers_out_of_float_range_are_not_known_not_a_crash(capsys, tmp_path):
    path = tmp_path / "big.xml"
    path.write_text(
        '<mujoco><worldbody><body name="e"><joint/>'
        '<geom type="ellipsoid" size="1e200 1e200 1e200"/></body></worldbody></mujoco>'
    )
    code = main(["doctor", str(path)])
    out = capsys.readouterr()
    assert code in (1, 3) and "Traceback" not in out.err
    main(["doctor", str(path), "--format", "json"])

    def refuse(constant):
        raise AssertionError(f"{constant} is not JSON")

    rep = json.loads(capsys.readouterr().out, parse_constant=refuse)
    assert rep["links"][0]["as_loaded"]["mujoco"]["inertial"] is None


def test_legacy_mesh_inertia_is_what_mujoco_loads(capsys, tmp_path):
    # the OpenMANIPULATOR-X's meshes use MuJoCo's default "legacy" inertia; link2.stl is
    # not convex, so legacy is not the exact solid: the column still equals MuJoCo's
    shutil.copytree(OMX, tmp_path / "omx")
    xml = tmp_path / "omx" / "open_manipulator_x.xml"
    text = xml.read_text()
    # every body weighed from its geoms, as MuJoCo does without <inertial>
    import re

    xml.write_text(re.sub(r"<inertial[^>]*/>", "", text))
    _, bodies = compiled(xml)
    rep, _, _ = doctor(capsys, xml)
    reported = {r["link"]: r for r in rep["links"]}
    for name, (mass, ipos, lam) in bodies.items():
        got = reported[name]["as_loaded"]["mujoco"]["inertial"]
        assert got["mass"] == pytest.approx(mass, rel=1e-6), name
        assert np.allclose(got["center_of_mass"], ipos, rtol=1e-5, atol=1e-8), name
        assert np.allclose(np.sort(np.linalg.eigvalsh(got["inertia"])), lam, rtol=1e-5), name


@pytest.mark.parametrize(
    "body, what",
    [
        (
            '<composite type="particle" count="3 3 1" spacing=".1"><geom size=".01"/></composite>',
            "<composite>",
        ),
        ('<body name="s"><joint/><geom type="mesh" mesh="bag"/></body>', "built-in"),
    ],
)
def test_what_is_not_read_is_named_and_exits_3(capsys, tmp_path, body, what):
    path = tmp_path / "m.xml"
    path.write_text(
        f"""<mujoco><asset><mesh name="bag" builtin="sphere" params="3"/></asset><worldbody>
        <body name="ok"><joint/><geom type="box" size=".1 .1 .1"/></body>{body}
        </worldbody></mujoco>"""
    )
    rep, code, _ = doctor(capsys, path)
    assert code == 3
    said = json.dumps(rep["unread"]) + json.dumps([r["unchecked"] for r in rep["links"]])
    assert what in said
    text_code = main(["doctor", str(path)])
    out = capsys.readouterr().out
    assert text_code == 3 and "all 2 links are valid" not in out


def test_an_empty_model_is_not_all_valid(capsys, tmp_path):
    path = tmp_path / "empty.urdf"
    path.write_text('<robot name="r"/>')
    rep, code, _ = doctor(capsys, path)
    assert code == 3 and rep["unread"] == ["the URDF has no links: nothing was checked"]


def box_faces():
    v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float) * 0.1
    f = [
        [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
        [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3],
    ]  # fmt: skip
    return v, np.array(f)


def write_stl(path, v, f):
    """Binary STL (what MuJoCo reads): float32 vertices, zero normals."""
    import struct

    with open(path, "wb") as fh:
        fh.write(b"massprop test".ljust(80, b" ") + struct.pack("<I", len(f)))
        for t in f:
            corners = [float(c) for i in t for c in v[i]]
            fh.write(struct.pack("<12fH", 0.0, 0.0, 0.0, *corners, 0))


def one_mesh_urdf(tmp_path, mesh):
    path = tmp_path / "r.urdf"
    path.write_text(
        f"""<robot name="r"><link name="base"/>
        <link name="l"><inertial><mass value="2.7"/>
          <inertia ixx="0.0045" ixy="0" ixz="0" iyy="0.0045" iyz="0" izz="0.0045"/></inertial>
          <collision><geometry><mesh filename="{mesh}"/></geometry></collision></link>
        <joint name="j" type="revolute"><parent link="base"/><child link="l"/>
          <axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>"""
    )
    return path


@pytest.mark.parametrize(
    "break_it, remedy",
    [
        ("hole", "--close-holes"),
        ("seam", "--weld-tolerance 1e-6"),
    ],
)
def test_an_open_mesh_is_unchecked_with_what_makes_it_checkable(capsys, tmp_path, break_it, remedy):
    v, f = box_faces()
    if break_it == "hole":
        f = f[1:]  # one triangle missing
    else:
        # the faces of the top side use copies of its vertices moved by 1e-7 m (more than
        # float32's spacing there, less than the 1 µm weld): a seam
        top = sorted({int(i) for t in f for i in t if v[i][2] > 0})
        copies = {i: len(v) + k for k, i in enumerate(top)}
        v = np.vstack([v, v[top] + 1e-7])
        f = np.array([[copies[i] for i in t] if all(v[i][2] > 0 for i in t) else t for t in f])
    write_stl(tmp_path / "m.stl", v, f)
    urdf = one_mesh_urdf(tmp_path, "m.stl")
    rep, code, _ = doctor(capsys, urdf)
    link = {r["link"]: r for r in rep["links"]}["l"]
    assert link["status"] == "unchecked" and link["consistent"] is None
    assert link["computed"] is None and "not computed" in link["unchecked"][0]
    assert len(link["checkable"]) == 1, link
    assert link["checkable"][0].startswith(f"checkable with {remedy}")
    assert code == 3
    # the remedy said does make it checked (the box's tensor is right at its mass)
    rep, code, _ = doctor(capsys, urdf, *remedy.split())
    link = {r["link"]: r for r in rep["links"]}["l"]
    assert link["consistent"] is not None and link["computed"] is not None


FRAMES = """<robot name="arm">
  <link name="base"/>
  <link name="shoulder"><inertial><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tool0"><inertial><mass value="0"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="free"/>
  <joint name="base_joint" type="fixed"><parent link="base"/><child link="shoulder"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="shoulder"/><child link="tool0"/>
    <origin xyz="0 0 0.5"/></joint>
  <joint name="spin" type="revolute"><parent link="shoulder"/><child link="free"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
</robot>"""


def test_massless_fixed_frames_are_valid_and_gazebo_merges_them(capsys, tmp_path):
    path = tmp_path / "arm.urdf"
    path.write_text(FRAMES)
    rep, _, _ = doctor(capsys, path)
    r = {x["link"]: x for x in rep["links"]}
    # tool0: mass 0 on a fixed joint: sdformat's URDF conversion merges it into its parent
    assert r["tool0"]["valid"] and r["tool0"]["simulators"]["gazebo"] == "accept"
    assert "merged into its parent" in r["tool0"]["why"]["gazebo"]
    # base: the massless root takes the mass merged into it by the fixed joint below it
    assert r["base"]["simulators"]["gazebo"] == "alter"
    assert "takes the mass" in r["base"]["why"]["gazebo"]
    # free: massless and moving: dropped by the conversion, refused by MuJoCo
    assert r["free"]["simulators"]["gazebo"] == "alter"
    assert "not modeled in sdf" in r["free"]["why"]["gazebo"]
    assert r["free"]["simulators"]["mujoco"] == "reject"
    assert r["base"]["simulators"]["mujoco"] == r["tool0"]["simulators"]["mujoco"] == "accept"
    # MuJoCo agrees: with the moving massless link the model is refused, without it (tool0
    # and base fused as static bodies) it loads
    with pytest.raises(ValueError, match="mjMINVAL"):
        mujoco.MjModel.from_xml_path(str(path))
    mujoco.MjModel.from_xml_path(str(_without_free(tmp_path)))


def _without_free(tmp_path):
    p = tmp_path / "frames_only.urdf"
    text = FRAMES.replace('<link name="free"/>', "")
    at = text.index('<joint name="spin"')
    p.write_text(text[:at] + "</robot>")
    return p


def test_minimal_fix_of_a_zero_tensor_writes_the_geometry_not_a_subnormal(capsys, tmp_path):
    v, f = box_faces()
    write_stl(tmp_path / "m.stl", v, f)
    urdf = one_mesh_urdf(tmp_path, "m.stl")
    text = urdf.read_text()
    for k in ("ixx", "iyy", "izz"):
        text = text.replace(f'{k}="0.0045"', f'{k}="0"')
    urdf.write_text(text)
    fixed = tmp_path / "fixed.urdf"
    code = main(["doctor", str(urdf), "--fix", str(fixed), "--minimal"])
    err = capsys.readouterr().err
    assert code == 1 and "no nearest valid tensor" in err
    text = fixed.read_text()
    assert "e-309" not in text and "e-30" not in text
    # a 0.1 m cube of 2.7 kg: I = m a² / 6 about its centre
    m = mujoco.MjModel.from_xml_path(str(fixed))
    assert np.allclose(m.body("l").inertia, 2.7 * 0.01 / 6, rtol=1e-9)


def test_fix_leaves_the_bodies_of_included_files_and_says_so(capsys, scene, tmp_path):
    arm = scene.parent / "parts" / "arm.xml"
    bad = '<joint/><inertial pos="0 0 0" mass="-1" diaginertia="1 1 1"/>'
    arm.write_text(ARM.replace("<joint/>", bad))
    out = tmp_path / "fixed.xml"
    code = main(["doctor", str(scene), "--fix", str(out)])
    err = capsys.readouterr().err
    assert code == 1
    assert f"link 'inc': left as it is: it is written in {arm}" in err
    assert "still makes mujoco refuse the model" in err


def test_a_body_mujoco_weighs_by_its_visual_geoms_alone_is_examined(capsys, tmp_path):
    path = tmp_path / "v.xml"
    path.write_text(
        """<mujoco><worldbody><body name="b"><joint/>
        <geom type="box" size=".1 .1 .1" mass="0"/>
        <geom type="sphere" size=".3" contype="0" conaffinity="0"/>
        </body></worldbody></mujoco>"""
    )
    m, bodies = compiled(path)
    rep, code, _ = doctor(capsys, path)
    b = rep["links"][0]
    assert b["status"] == "inconsistent" and code == 1
    assert [c["cause"] for c in b["causes"]] == ["visual_counted"]
    # the mass said is MuJoCo's: the visual sphere at 1000 kg/m³
    assert bodies["b"][0] == pytest.approx(1000 * 4 / 3 * np.pi * 0.3**3, rel=1e-12)
    assert f"{bodies['b'][0]:.6g} kg" in b["causes"][0]["evidence"]


def test_an_sdf_with_gz_elements_is_read_and_fixed_in_place(capsys, tmp_path):
    path = tmp_path / "m.sdf"
    text = """<?xml version="1.0"?>
<sdf version="1.9"><model name="m">
  <link name="l"><inertial><mass>-1</mass></inertial>
    <collision name="c"><geometry><box><size>0.1 0.2 0.3</size></box></geometry></collision>
    <gz:annotation>kept</gz:annotation></link>
  <plugin filename="x" name="y"><gz:param gz:kind="a">1</gz:param></plugin>
</model></sdf>
"""
    path.write_text(text)
    fixed = tmp_path / "fixed.sdf"
    rep, code, _ = doctor(capsys, path, "--density", "1000", "--fix", fixed)
    assert code == 1 and rep["links"][0]["status"] == "invalid"
    out = fixed.read_text()
    # the gz: elements kept byte for byte, no declaration added, the inertial replaced
    assert "<gz:annotation>kept</gz:annotation>" in out and "xmlns:gz" not in out
    import re

    assert float(re.search(r"<mass>([^<]*)</mass>", out).group(1)) == pytest.approx(6.0)


def test_a_model_written_elsewhere_still_finds_its_files(tmp_path, capsys):
    shutil.copytree(OMX, tmp_path / "omx")
    elsewhere = tmp_path / "out" / "deeper"
    elsewhere.mkdir(parents=True)
    # MJCF with <compiler meshdir="assets/">: filled into another folder, it loads there
    out = elsewhere / "filled.xml"
    src = tmp_path / "omx" / "open_manipulator_x.xml"
    assert main(["fill", str(src), "--mass-from-model", "-o", str(out)]) == 0
    m = mujoco.MjModel.from_xml_path(str(out))
    assert m.nbody == mujoco.MjModel.from_xml_path(str(src)).nbody
    # an MJCF naming no folder: an assetdir is added
    bare = tmp_path / "omx" / "bare.xml"
    bare.write_text(
        src.read_text().replace('meshdir="assets/"', "").replace('file="', 'file="assets/')
    )
    mujoco.MjModel.from_xml_path(str(bare))
    out = elsewhere / "bare_fixed.xml"
    assert main(["fill", str(bare), "--mass-from-model", "-o", str(out)]) == 0
    mujoco.MjModel.from_xml_path(str(out))
    # URDF: a relative mesh filename is rewritten; the fixed model is examined there
    v, f = box_faces()
    write_stl(tmp_path / "m.stl", v, f)
    urdf = one_mesh_urdf(tmp_path, "m.stl")
    out = elsewhere / "r.urdf"
    assert main(["fill", str(urdf), "--density", "1000", "-o", str(out)]) == 0
    capsys.readouterr()
    assert 'filename="../../m.stl"' in out.read_text()
    rep, code, _ = doctor(capsys, out, "--density", "1000")
    assert code == 0, rep


def loads_everywhere(path):
    """The model loads in MuJoCo, PyBullet (URDF) and Drake, none of which alters an
    inertia (PyBullet's "Bad inertia tensor", Drake's warnings)."""
    import logging

    import pybullet
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import MultibodyPlant

    if str(path).endswith(".urdf"):
        # the simulators resolve package:// and read mesh formats each its own way: the
        # inertials are what is loaded here, so the meshes become small boxes
        import re

        text = re.sub(r"<mesh [^>]*/>", '<box size="0.01 0.01 0.01"/>', Path(path).read_text())
        path = Path(path).with_name("meshes_as_boxes.urdf")
        path.write_text(text)
    mujoco.MjModel.from_xml_path(str(path))
    if str(path).endswith(".urdf"):
        client = pybullet.connect(pybullet.DIRECT)
        try:
            pybullet.loadURDF(
                str(path), flags=pybullet.URDF_USE_INERTIA_FROM_FILE, physicsClientId=client
            )
        finally:
            pybullet.disconnect(client)
    records = []

    class Catch(logging.Handler):
        def emit(self, record):
            records.append(record.getMessage())

    if str(path).endswith(".xml"):
        # Drake's MJCF parser reads only .obj meshes: the inertials are what it loads here
        import re

        text = re.sub(r"<geom [^>]*mesh=[^>]*/>|<mesh [^>]*/>", "", Path(path).read_text())
        path = Path(path).with_name("without_meshes.xml")
        path.write_text(text)
    handler = Catch()
    logging.getLogger("drake").addHandler(handler)
    try:
        plant = MultibodyPlant(0.0)
        Parser(plant).AddModels(str(path))
        plant.Finalize()
    finally:
        logging.getLogger("drake").removeHandler(handler)
    assert not [r for r in records if "inertia" in r.lower() or "mass" in r.lower()], records


def test_fix_writes_a_model_every_simulator_loads_even_without_geometry(capsys, tmp_path):
    # a link whose mesh is missing and whose tensor breaks the triangle inequality, and a
    # link with a mesh and a negative moment: both fixed, the file loads everywhere
    v, f = box_faces()
    write_stl(tmp_path / "m.stl", v, f)
    path = tmp_path / "r.urdf"
    path.write_text(
        """<robot name="r"><link name="base"/>
        <link name="gone"><inertial><mass value="1"/>
          <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5"/></inertial>
          <collision><geometry><mesh filename="missing.stl"/></geometry></collision></link>
        <link name="boxed"><inertial><mass value="2.7"/>
          <inertia ixx="-0.0045" ixy="0" ixz="0" iyy="0.0045" iyz="0" izz="0.0045"/></inertial>
          <collision><geometry><mesh filename="m.stl"/></geometry></collision></link>
        <joint name="a" type="revolute"><parent link="base"/><child link="gone"/>
          <axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
        <joint name="b" type="revolute"><parent link="gone"/><child link="boxed"/>
          <axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
        </robot>"""
    )
    with pytest.raises(ValueError):
        mujoco.MjModel.from_xml_path(str(path))
    fixed = tmp_path / "fixed.urdf"
    code = main(["doctor", str(path), "--fix", str(fixed)])
    err = capsys.readouterr().err
    assert code == 1 and "link 'gone': not computed" in err and "nearest valid" in err
    assert "still makes" not in err
    loads_everywhere(fixed)


def test_every_vendored_model_fixed_loads_everywhere(capsys, tmp_path):
    r2d2 = ROBOTS / "urdf_tutorial"
    shutil.copytree(r2d2, tmp_path / "urdf_tutorial")
    shutil.copytree(OMX, tmp_path / "omx")
    models = [
        (
            tmp_path / "urdf_tutorial" / "urdf" / "07-physics.urdf",
            ["--package-path", f"urdf_tutorial={tmp_path / 'urdf_tutorial'}"],
        ),
        (tmp_path / "omx" / "open_manipulator_x.xml", []),
    ]
    for path, flags in models:
        fixed = path.with_name("fixed" + path.suffix)
        main(["doctor", str(path), *flags, "--fix", str(fixed)])
        err = capsys.readouterr().err
        assert "still makes" not in err, err
        loads_everywhere(fixed)


def random_urdf(rng, folder, n, bad_tensors=True):
    """A URDF of two links with random primitives and meshes at random places, with or
    without an inertial (full tensors, rotated frames; ``bad_tensors``: some that break
    the triangle inequality)."""
    v, f = box_faces()
    write_stl(folder / "box.stl", v * rng.uniform(0.5, 2, 3), f)
    with open(folder / "box.obj", "w") as fh:
        for p in (v * rng.uniform(0.5, 2, 3)).tolist():
            fh.write(f"v {p[0]!r} {p[1]!r} {p[2]!r}\n")
        for t in f:
            fh.write(f"f {t[0] + 1} {t[1] + 1} {t[2] + 1}\n")

    def origin():
        xyz = " ".join(repr(float(x)) for x in rng.uniform(-0.2, 0.2, 3))
        rpy = " ".join(
            repr(float(x)) for x in (rng.uniform(-3, 3, 3) if rng.random() < 0.6 else [0, 0, 0])
        )
        return f'<origin xyz="{xyz}" rpy="{rpy}"/>'

    def geometry():
        k = rng.integers(6)
        x = rng.uniform(0.02, 0.3, 3).tolist()
        return [
            f'<box size="{x[0]!r} {x[1]!r} {x[2]!r}"/>',
            f'<sphere radius="{x[0]!r}"/>',
            f'<cylinder radius="{x[0]!r}" length="{x[1]!r}"/>',
            f'<capsule radius="{x[0]!r}" length="{x[1]!r}"/>',
            f'<mesh filename="box.stl" scale="{x[0] * 5!r} {x[1] * 5!r} {x[2] * 5!r}"/>',
            '<mesh filename="box.obj"/>',
        ][k]

    links = []
    for i in range(2):
        inertial = ""
        if rng.random() < 0.85:
            a = rng.normal(size=(3, 3))
            t = a @ a.T * 0.01 + np.eye(3) * 0.001
            if not bad_tensors:
                # a box's moments about random axes: always physically valid
                sides = rng.uniform(0.05, 0.5, 3) ** 2
                q, _ = np.linalg.qr(a)
                t = (
                    q
                    @ np.diag([sides[1] + sides[2], sides[0] + sides[2], sides[0] + sides[1]])
                    @ q.T
                )
            elif rng.random() < 0.2:
                t = np.diag([0.01, 0.01, 0.05])  # breaks the triangle inequality
            six = dict(
                zip(
                    ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"),
                    (t[0, 0], t[0, 1], t[0, 2], t[1, 1], t[1, 2], t[2, 2]),
                    strict=True,
                )
            )
            values = " ".join(f'{k}="{float(v)!r}"' for k, v in six.items())
            mass = float(rng.uniform(0.1, 5))
            at = origin() if rng.random() < 0.7 else ""
            inertial = f'<inertial>{at}<mass value="{mass!r}"/><inertia {values}/></inertial>'
        shapes = ""
        for _ in range(rng.integers(0, 4)):
            at = origin() if rng.random() < 0.7 else ""
            shapes += f"<collision>{at}<geometry>{geometry()}</geometry></collision>"
        links.append(f'<link name="l{i}">{inertial}{shapes}</link>')
    joint = (
        '<joint name="j" type="revolute"><parent link="l0"/><child link="l1"/>'
        '<origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
    )
    path = folder / f"random{n}.urdf"
    path.write_text(f'<robot name="r">{"".join(links)}{joint}</robot>')
    return path


def test_what_pybullet_loads_is_what_the_doctor_says(capsys, tmp_path):
    import pybullet

    rng = np.random.default_rng(7)
    compared = 0
    for n in range(40):
        path = random_urdf(rng, tmp_path, n)
        rep, _, _ = doctor(capsys, path)
        reported = {r["link"]: r["as_loaded"] for r in rep["links"]}
        for flag, key in (
            (0, "pybullet"),
            (pybullet.URDF_USE_INERTIA_FROM_FILE, "pybullet_inertia_from_file"),
        ):
            client = pybullet.connect(pybullet.DIRECT)
            try:
                body = pybullet.loadURDF(str(path), flags=flag, physicsClientId=client)
                infos = [pybullet.getDynamicsInfo(body, i, physicsClientId=client) for i in (-1, 0)]
            finally:
                pybullet.disconnect(client)
            for name, info in zip(("l0", "l1"), infos, strict=True):
                ours = reported[name][key]["inertial"]
                r = np.array(pybullet.getMatrixFromQuaternion(info[4])).reshape(3, 3)
                tensor = r @ np.diag(info[2]) @ r.T
                assert ours["mass"] == pytest.approx(info[0], rel=1e-12), (path, name, key)
                assert np.allclose(ours["center_of_mass"], info[3], rtol=0, atol=1e-12)
                scale = max(np.abs(tensor).max(), 1e-300)
                assert np.allclose(ours["inertia"], tensor, rtol=0, atol=1e-12 * scale), (
                    path.read_text(),
                    name,
                    key,
                    ours["inertia"],
                    tensor,
                )
                compared += 1
    assert compared == 160


def test_what_mujoco_loads_of_a_urdf_is_what_the_doctor_says(capsys, tmp_path):
    # MuJoCo's URDF import: inertials as written, links without one weighed from their
    # collision geoms, links on fixed joints fused into their parents
    rng = np.random.default_rng(11)
    compared = 0
    for n in range(30):
        path = random_urdf(rng, tmp_path, n, bad_tensors=False)
        if n % 3 == 0:
            # a third with a fixed joint: l1 fused into l0
            path.write_text(path.read_text().replace('type="revolute"', 'type="fixed"'))
        try:
            m = mujoco.MjModel.from_xml_path(str(path))
        except ValueError:
            continue  # MuJoCo refuses it (a bad tensor): the verdicts' business
        rep, _, _ = doctor(capsys, path)
        rows = {r["link"]: r["as_loaded"]["mujoco"] for r in rep["links"]}
        bodies = {m.body(i).name: i for i in range(1, m.nbody)}
        for name, row in rows.items():
            if row["inertial"] is None:
                assert name not in bodies, (name, row["from"])  # fused, as said
                continue
            i = bodies[name]
            got = row["inertial"]
            assert got["mass"] == pytest.approx(m.body_mass[i], rel=1e-6), (path.read_text(), name)
            assert np.allclose(got["center_of_mass"], m.body_ipos[i], rtol=1e-6, atol=1e-9)
            lam = np.sort(np.linalg.eigvalsh(np.array(got["inertia"])))
            assert np.allclose(lam, np.sort(m.body_inertia[i]), rtol=1e-5, atol=1e-12), (
                name,
                lam,
                m.body_inertia[i],
            )
            compared += 1
    assert compared >= 15


def test_a_float32_seam_of_one_step_is_welded_with_a_note(capsys, tmp_path):
    # the top face's copies of its vertices are one float32 step from the others: in a
    # binary STL two roundings of one vertex; welded at that step, it is the closed box
    v, f = box_faces()
    v = v + 10.0  # far from the origin, where a float32 step is about 1e-6 m
    top = sorted({int(i) for t in f for i in t if v[i][2] > 10.05})
    copies = {i: len(v) + k for k, i in enumerate(top)}
    moved = np.nextafter(v[top].astype(np.float32), np.float32(20)).astype(np.float64)
    v = np.vstack([v, moved])
    f = np.array([[copies[i] for i in t] if all(v[i][2] > 10.05 for i in t) else t for t in f])
    write_stl(tmp_path / "m.stl", v, f)
    urdf = one_mesh_urdf(tmp_path, "m.stl")
    link = {r["link"]: r for r in doctor(capsys, urdf)[0]["links"]}["l"]
    assert link["computed"] is not None and link["status"] != "unchecked", link
    assert any("float32" in n and "one vertex" in n for n in link["notes"]), link["notes"]
    # a real hole is not welded away
    write_stl(tmp_path / "m.stl", v, f[1:])
    link = {r["link"]: r for r in doctor(capsys, urdf)[0]["links"]}["l"]
    assert link["status"] == "unchecked"


def test_a_model_whose_compiler_is_in_an_included_file_is_relocated(capsys, tmp_path):
    # scene.xml includes parts/robot.xml, which holds <compiler meshdir="assets"> (MuJoCo
    # takes it relative to the main file's folder) and a body with a mesh
    (tmp_path / "assets").mkdir()
    (tmp_path / "parts").mkdir()
    v, f = box_faces()
    write_stl(tmp_path / "assets" / "cube.stl", v, f)
    (tmp_path / "parts" / "robot.xml").write_text(
        '<mujoco><compiler meshdir="assets"/><asset><mesh file="cube.stl"/></asset>'
        '<worldbody><body name="b"><joint/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>'
        '<geom type="mesh" mesh="cube"/></body></worldbody></mujoco>'
    )
    scene = tmp_path / "scene.xml"
    scene.write_text('<mujoco><include file="parts/robot.xml"/></mujoco>')
    mujoco.MjModel.from_xml_path(str(scene))  # as published, it loads
    out = tmp_path / "out" / "scene.xml"
    out.parent.mkdir()
    main(["doctor", str(scene), "--fix", str(out)])
    capsys.readouterr()
    m = mujoco.MjModel.from_xml_path(str(out))  # finds the include and the mesh
    assert m.nbody == 2


def test_a_body_that_attaches_itself_is_copied_once(capsys, tmp_path):
    path = tmp_path / "self.xml"
    path.write_text(
        '<mujoco><worldbody><body name="x"><joint/><geom size=".1"/>'
        '<attach body="x" prefix="p"/></body></worldbody></mujoco>'
    )
    _, bodies = compiled(path)
    rep, code, _ = doctor(capsys, path)
    assert {r["link"] for r in rep["links"]} == set(bodies) == {"x", "px"}


def test_an_attached_body_keeps_the_class_its_own_model_gives_it(capsys, tmp_path):
    (tmp_path / "child.xml").write_text(
        '<mujoco model="c"><default><default class="heavy"><geom density="5000"/></default>'
        '</default><worldbody><body name="k" childclass="heavy"><body name="in"><joint/>'
        '<geom size=".1"/></body></body></worldbody></mujoco>'
    )
    path = tmp_path / "main.xml"
    path.write_text(
        '<mujoco><asset><model name="c" file="child.xml"/></asset><worldbody>'
        '<body name="b"><joint/><geom size=".1"/><attach model="c" body="in" prefix="c-"/></body>'
        "</worldbody></mujoco>"
    )
    _, bodies = compiled(path)
    rep, _, _ = doctor(capsys, path)
    got = {r["link"]: r["as_loaded"]["mujoco"]["inertial"]["mass"] for r in rep["links"]}
    assert got["c-in"] == pytest.approx(bodies["c-in"][0], rel=1e-12)


@pytest.mark.parametrize(
    "replicate, said",
    [
        ('<replicate count="1000000" offset="1 0 0">', "more than the doctor reads"),
        (
            '<replicate count="400" offset="1 0 0"><replicate count="400" offset="0 1 0">',
            "160000 copies",
        ),
        ('<replicate count="1.5" offset="1 0 0">', "not a whole number"),
    ],
)
def test_replicates_that_mujoco_or_memory_refuse_are_refused_at_once(
    capsys, tmp_path, replicate, said
):
    close = "</replicate>" * replicate.count("<replicate")
    path = tmp_path / "r.xml"
    path.write_text(
        f'<mujoco><worldbody>{replicate}<body name="b"><joint/><geom size=".1"/></body>{close}'
        "</worldbody></mujoco>"
    )
    assert main(["doctor", str(path)]) == 1
    assert said in capsys.readouterr().err


def test_two_links_of_one_name_are_refused_as_mujoco_refuses_them(capsys, tmp_path):
    path = tmp_path / "dup.xml"
    path.write_text(
        '<mujoco><worldbody><body name="a"><joint/><geom size=".1"/></body>'
        '<body name="a"><joint/><geom size=".1"/></body></worldbody></mujoco>'
    )
    with pytest.raises(ValueError, match="repeated name"):
        mujoco.MjModel.from_xml_path(str(path))
    assert main(["doctor", str(path)]) == 1
    assert "two links are named 'a'" in capsys.readouterr().err


def test_an_include_beside_the_including_file_is_found_as_mujoco_finds_it(capsys, tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "a.xml").write_text('<mujoco><include file="b.xml"/></mujoco>')
    (tmp_path / "sub" / "b.xml").write_text(
        '<mujoco><worldbody><body name="n"><joint/><geom size=".1"/></body></worldbody></mujoco>'
    )
    path = tmp_path / "main.xml"
    path.write_text('<mujoco><include file="sub/a.xml"/></mujoco>')
    _, bodies = compiled(path)
    rep, code, _ = doctor(capsys, path)
    assert code == 0 and {r["link"] for r in rep["links"]} == set(bodies) == {"n"}


def test_a_zero_tensor_with_a_mass_too_small_is_left_with_a_note(capsys, tmp_path):
    path = tmp_path / "sub.xml"
    path.write_text(
        '<mujoco><worldbody><body name="s"><joint/><inertial pos="0 0 0" mass="1e-310" '
        'diaginertia="0 0 0"/><geom type="box" size=".1 .1 .1"/></body></worldbody></mujoco>'
    )
    out = tmp_path / "out.xml"
    assert main(["doctor", str(path), "--fix", str(out), "--minimal"]) == 1
    err = capsys.readouterr().err
    # no tensor of 1e-310 × the box's (a subnormal around 6.7e-313) is written
    assert "below what simulators take" in err and "e-313" not in out.read_text()


@pytest.mark.parametrize(
    "geom",
    [
        'type="capsule" fromto="0 0 0 0 0 0" size=".1"',
        'class="nope" size=".1"',
        'type="box" size=".1"',
        'size=".1" quat="0 0 0 0"',
        'size=""',
        'size="-1"',
        'type="fluid" size=".1"',
    ],
)
def test_a_geom_mujoco_refuses_makes_the_link_invalid(capsys, tmp_path, geom):
    path = tmp_path / "g.xml"
    path.write_text(
        f'<mujoco><worldbody><body name="b"><joint/><geom {geom}/></body></worldbody></mujoco>'
    )
    with pytest.raises(ValueError):
        mujoco.MjModel.from_xml_path(str(path))
    rep, code, _ = doctor(capsys, path)
    link = rep["links"][0]
    assert code == 1 and link["status"] == "invalid" and link["simulators"]["mujoco"] == "reject"
    assert "refuses the model" in link["why"]["mujoco"]
