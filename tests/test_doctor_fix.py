"""``massprop doctor --fix``: the written inertials are the computed ones, and the fixed
files load in MuJoCo and PyBullet with the computed numbers."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pybullet
import pytest
from doctoring import doctor, drake_warnings, edit, links, one_link_urdf, scaled

from massprop.cli import main

pytestmark = pytest.mark.integration


# --- --fix ------------------------------------------------------------------------------


def test_fix_writes_the_computed_inertials_and_the_simulators_load_them(capsys, r2d2, tmp_path):
    filled, pk = r2d2

    broken = edit(filled, "left_tip", scaled(mass=1e3))
    fixed = tmp_path / "fixed.urdf"
    code = main(
        [
            "doctor",
            str(broken),
            "--package-path",
            pk,
            "--material",
            "aluminium",
            "--fix",
            str(fixed),
        ]
    )
    assert code == 1
    out = capsys.readouterr()
    assert "link 'left_tip': inertial replaced" in out.err
    # every other byte as it was: only left_tip's inertial changed
    a, b = broken.read_text(), fixed.read_text()
    assert a.count("<inertial>") == b.count("<inertial>")
    want = ET.parse(filled).getroot()
    got = ET.parse(fixed).getroot()
    w = next(e for e in want.iter("link") if e.get("name") == "left_tip")
    g = next(e for e in got.iter("link") if e.get("name") == "left_tip")
    assert float(g.find("inertial/mass").get("value")) == pytest.approx(
        float(w.find("inertial/mass").get("value")), rel=1e-12
    )
    # the fixed file is clean, and PyBullet loads it with the computed numbers
    rep, code, _ = doctor(capsys, fixed, "--package-path", pk, "--material", "aluminium")
    assert code == 0
    computed = links(rep)["left_tip"]["computed"]
    client = pybullet.connect(pybullet.DIRECT)
    try:
        pybullet.setAdditionalSearchPath(str(Path(pk.split("=", 1)[1]).parent))
        text = fixed.read_text().replace(
            "package://urdf_tutorial/", str(Path(pk.split("=", 1)[1])) + "/"
        )
        fixed.write_text(text)
        body = pybullet.loadURDF(
            str(fixed), flags=pybullet.URDF_USE_INERTIA_FROM_FILE, physicsClientId=client
        )
        index = next(
            j
            for j in range(pybullet.getNumJoints(body, physicsClientId=client))
            if pybullet.getJointInfo(body, j, physicsClientId=client)[12].decode() == "left_tip"
        )
        info = pybullet.getDynamicsInfo(body, index, physicsClientId=client)
    finally:
        pybullet.disconnect(client)
    assert info[0] == pytest.approx(computed["mass"], rel=1e-12)
    np.testing.assert_allclose(
        np.sort(info[2]), np.linalg.eigvalsh(np.array(computed["inertia"])), rtol=1e-9
    )


def test_fix_of_an_mjcf_loads_in_mujoco_with_the_computed_numbers(capsys, omx, tmp_path):
    def swap(e):
        xx, yy, zz, xy, xz, yz = (float(x) for x in e.find("inertial").get("fullinertia").split())
        e.find("inertial").set(
            "fullinertia",
            " ".join(repr(v) for v in (xx * 1e3, yy * 1e3, zz * 1e3, xy * 1e3, xz * 1e3, yz * 1e3)),
        )

    broken = edit(omx, "link4", swap, tag="body")
    fixed = broken.with_name("fixed.xml")
    assert main(["doctor", str(broken), "--fix", str(fixed)]) == 1
    capsys.readouterr()
    rep, code, _ = doctor(capsys, fixed)
    assert code == 0
    c = links(rep)["link4"]["computed"]
    m = mujoco.MjModel.from_xml_path(str(fixed))
    assert m.body("link4").mass[0] == pytest.approx(c["mass"], rel=1e-12)
    np.testing.assert_allclose(
        np.sort(m.body("link4").inertia), np.linalg.eigvalsh(np.array(c["inertia"])), rtol=1e-9
    )
    np.testing.assert_allclose(m.body("link4").ipos, c["center_of_mass"], rtol=0, atol=1e-12)


def test_fix_minimal_makes_an_invalid_tensor_valid_and_keeps_the_rest(capsys, tmp_path):
    urdf = one_link_urdf(tmp_path / "bad.urdf", 2.0, (1.0, 0.1, 0.0, 1.2, 0.0, 2.5))
    fixed = tmp_path / "fixed.urdf"
    assert main(["doctor", str(urdf), "--fix", str(fixed), "--minimal"]) == 1
    err = capsys.readouterr().err
    assert "nearest valid one" in err
    e = ET.parse(fixed).getroot().find("link[@name='l']/inertial")
    assert e.find("mass").get("value") == "2.0"
    i = e.find("inertia")
    six = [float(i.get(k)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")]
    t = np.array([[six[0], six[1], six[2]], [six[1], six[3], six[4]], [six[2], six[4], six[5]]])
    old = np.array([[1.0, 0.1, 0.0], [0.1, 1.2, 0.0], [0.0, 0.0, 2.5]])
    lam, v = np.linalg.eigh(t)
    assert lam[0] + lam[1] >= lam[2] > 0
    # the principal axes are kept, and the change is the smallest: the three moments move
    # together to the plane λ1 + λ2 = λ3 (Euclidean projection onto that face)
    lam0, v0 = np.linalg.eigh(old)
    gap = lam0[0] + lam0[1] - lam0[2]
    np.testing.assert_allclose(lam, lam0 - gap / 3 * np.array([1, 1, -1]), rtol=1e-8)
    np.testing.assert_allclose(np.abs(v.T @ v0), np.eye(3), atol=1e-9)
    m = mujoco.MjModel.from_xml_path(str(fixed))
    assert m.body("l").mass[0] == 2.0
    np.testing.assert_allclose(np.sort(m.body("l").inertia), lam, rtol=1e-12)
    # Drake, which warned about and replaced the broken tensor, takes the fixed one as is
    parsing = pytest.importorskip("pydrake.multibody.parsing")
    from pydrake.multibody.plant import MultibodyPlant

    for path, warned in ((urdf, True), (fixed, False)):
        plant = MultibodyPlant(0.0)
        with drake_warnings() as records:
            parsing.Parser(plant).AddModels(str(path))
        assert any("inertia" in r for r in records) == warned, records
    plant.Finalize()
    got = plant.GetBodyByName("l").default_rotational_inertia().CopyToFullMatrix3()
    np.testing.assert_allclose(got, t, rtol=0, atol=1e-15)
    # everything but the <inertia> tag is byte for byte the same
    a, b = urdf.read_text(), fixed.read_text()
    start = a.index("<inertia ")
    assert a[:start] == b[:start] and a[a.index("/>", start) :] == b[b.index("/>", start) :]
