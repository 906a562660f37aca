"""The doctor's verdicts against the installed simulators: what MuJoCo, PyBullet and
Drake do with each kind of inertial, and the MJCF reader against MuJoCo's own compiler."""

from __future__ import annotations

import mujoco
import numpy as np
import pybullet
import pytest
from doctoring import OMX, doctor, drake_warnings, links, one_link_urdf

pytestmark = pytest.mark.integration


# --- simulators' verdicts against the simulators ---------------------------------------


CASES = {
    "valid": (1.0, (1, 0, 0, 1, 0, 2)),
    "valid full": (1.0, (2, 0.5, 0, 3, 0, 4)),
    "triangle": (1.0, (1, 0, 0, 1, 0, 2.1)),
    "triangle by 1e-12": (1.0, (1, 0, 0, 1, 0, 2 + 1e-12)),
    "negative": (1.0, (1, 0, 0, 1, 0, -1)),
    "not positive definite": (1.0, (1, 2, 0, 1, 0, 1)),
    "massless": (0.0, (0, 0, 0, 0, 0, 0)),
    "missing": None,
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_verdicts_are_what_the_simulators_do(capsys, tmp_path, case):
    spec = CASES[case]
    urdf = one_link_urdf(
        tmp_path / "one.urdf", *(spec or (1.0, (1,) * 6)), inertial=spec is not None
    )
    rep, _, _ = doctor(capsys, urdf)
    ours = links(rep)["l"]["simulators"]
    # MuJoCo compiles the URDF or refuses it
    try:
        m = mujoco.MjModel.from_xml_path(str(urdf))
        b = m.body("l")
        got = "accept"
        if spec is None:
            got = "alter"
        else:
            lam = np.linalg.eigvalsh(
                np.array(
                    [
                        [spec[1][0], spec[1][1], spec[1][2]],
                        [spec[1][1], spec[1][3], spec[1][4]],
                        [spec[1][2], spec[1][4], spec[1][5]],
                    ]
                )
            )
            if not np.allclose(np.sort(b.inertia), lam, rtol=1e-9) or b.mass[0] != spec[0]:
                got = "alter"
    except ValueError:
        got = "reject"
    assert ours["mujoco"] == got, case
    # PyBullet with URDF_USE_INERTIA_FROM_FILE keeps the file's numbers or replaces them
    client = pybullet.connect(pybullet.DIRECT)
    try:
        body = pybullet.loadURDF(
            str(urdf), flags=pybullet.URDF_USE_INERTIA_FROM_FILE, physicsClientId=client
        )
        info = pybullet.getDynamicsInfo(body, 0, physicsClientId=client)
    finally:
        pybullet.disconnect(client)
    if spec is None:
        kept = False
    else:
        lam = np.linalg.eigvalsh(
            np.array(
                [
                    [spec[1][0], spec[1][1], spec[1][2]],
                    [spec[1][1], spec[1][3], spec[1][4]],
                    [spec[1][2], spec[1][4], spec[1][5]],
                ]
            )
        )
        kept = info[0] == spec[0] and np.allclose(np.sort(info[2]), lam, rtol=1e-9) and spec[0] > 0
    assert ours["bullet"] == ("accept" if kept else "alter"), (case, info)
    # Drake warns (and replaces the inertia) for what it cannot take
    drake_parser = pytest.importorskip("pydrake.multibody.parsing")
    from pydrake.multibody.plant import MultibodyPlant

    plant = MultibodyPlant(0.0)
    with drake_warnings() as records:
        drake_parser.Parser(plant).AddModels(str(urdf))
    warned = any("inertia" in r.lower() or "mass" in r.lower() for r in records)
    if spec is not None:
        assert ours["drake"] == ("alter" if warned else "accept"), (case, records)


# --- the MJCF reader against MuJoCo's own compiler ---------------------------------------

MJCF_GEOMS = """<mujoco>
  <compiler angle="degree" eulerseq="zyx" meshdir="{meshdir}"/>
  <asset><mesh name="arm" file="link2.stl" scale="0.001 0.0012 0.001" inertia="exact"/></asset>
  <default>
    <geom density="2700"/>
    <default class="heavy"><geom density="7850"/>
      <default class="heavier"><geom type="box" size="0.01 0.02 0.03"/></default>
    </default>
  </default>
  <worldbody>
    <body name="prims" pos="0.1 0 0" euler="10 20 30">
      <freejoint/>
      <geom type="box" size="0.02 0.03 0.04" pos="0.01 0.02 0.03" euler="15 -25 40"/>
      <geom type="sphere" size="0.015" pos="-0.03 0 0"/>
      <geom type="capsule" fromto="0 0 0 0.05 0.04 0.03" size="0.01"/>
      <geom type="cylinder" size="0.012 0.02" pos="0 -0.04 0" axisangle="1 1 0 35"/>
      <geom type="ellipsoid" size="0.01 0.02 0.015" pos="0 0 0.05" xyaxes="0 1 0 -1 0 1"/>
      <geom class="heavier" pos="0.03 0.03 -0.02" zaxis="1 2 3"/>
      <geom type="capsule" size="0.008 0.03" quat="0.9 0.1 0.3 -0.2" mass="0.05"/>
    </body>
    <body name="classes" childclass="heavy">
      <joint type="hinge"/>
      <geom type="cylinder" fromto="0 0 0 0 0.1 0" size="0.01"/>
      <geom class="heavier"/>
      <geom type="mesh" mesh="arm" pos="0.02 0 0" euler="0 90 0"/>
    </body>
  </worldbody>
</mujoco>"""


def test_the_mjcf_reader_weighs_geoms_as_mujoco_does(tmp_path):
    """Bodies without <inertial>: MuJoCo computes them from their geoms; massprop's
    reading of the same MJCF (orientations, fromto, classes, densities, mesh scale) must
    give the same mass, centre of mass and tensor. (The mesh asks for MuJoCo's exact
    inertia: its default, "legacy", adds |volume| of pyramids from a centre and so
    overcounts this non-convex link 2.8 times.)"""
    from massprop._robot.compute import Geometry
    from massprop._robot.doctor import read_model

    xml = tmp_path / "geoms.xml"
    xml.write_text(MJCF_GEOMS.format(meshdir=OMX / "assets"))
    m = mujoco.MjModel.from_xml_path(str(xml))
    model = read_model(str(xml))
    geometry = Geometry()
    for link in model.links:
        ours = geometry.link(link, everything=True)
        b = m.body(link.name)
        # MuJoCo keeps mesh vertices in float32: 1e-7 where a mesh weighs, else doubles
        meshed = any(s.kind == "mesh" for s in link.shapes)
        assert ours.mass == pytest.approx(b.mass[0], rel=1e-7 if meshed else 1e-12), link.name
        np.testing.assert_allclose(ours.com, b.ipos, rtol=0, atol=1e-9 if meshed else 1e-14)
        w, x, y, z = b.iquat
        r = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
            ]
        )
        theirs = r @ np.diag(b.inertia) @ r.T
        tol = 1e-6 if meshed else 1e-9
        np.testing.assert_allclose(ours.inertia, theirs, rtol=0, atol=tol * np.abs(theirs).max())
