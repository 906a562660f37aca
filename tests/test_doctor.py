"""``massprop doctor`` and ``massprop fill`` on real robot descriptions (vendored in
``data/robots``, sources and licences in its README): the verdicts match what the
installed simulators do, a model filled by massprop gets a clean bill, every fault the
tests plant is found with its cause, and the fixed files load in MuJoCo and PyBullet
with the computed numbers."""

from __future__ import annotations

import contextlib
import json
import logging
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pybullet
import pytest

from massprop._robot.causes import CAUSES
from massprop.cli import main

pytestmark = pytest.mark.integration

ROBOTS = Path(__file__).resolve().parent.parent / "data" / "robots"
R2D2 = ROBOTS / "urdf_tutorial"
OMX = ROBOTS / "open_manipulator_x"
SDF = ROBOTS / "sdformat"


def doctor(capsys, *args):
    """The doctor's JSON report and exit code, run in-process."""
    code = main(["doctor", *map(str, args), "--format", "json"])
    out = capsys.readouterr()
    return json.loads(out.out), code, out.err


def links(report):
    return {r["link"]: r for r in report["links"]}


def flagged(report):
    return {r["link"] for r in report["links"] if not (r["valid"] and r["consistent"])}


def causes(report, name):
    found = {c["cause"] for c in links(report)[name]["causes"]}
    assert found <= set(CAUSES), found  # only the documented IDs
    return found


@pytest.fixture()
def r2d2(tmp_path):
    """urdf_tutorial's 07-physics.urdf with its meshes, its inertials filled by massprop
    (aluminium): the model every URDF fault is planted in."""
    shutil.copytree(R2D2, tmp_path / "urdf_tutorial")
    urdf = tmp_path / "urdf_tutorial" / "urdf" / "07-physics.urdf"
    filled = tmp_path / "filled.urdf"
    pk = f"urdf_tutorial={tmp_path / 'urdf_tutorial'}"
    assert (
        main(
            ["fill", str(urdf), "--package-path", pk, "--material", "aluminium", "-o", str(filled)]
        )
        == 0
    )
    return filled, pk


@pytest.fixture()
def omx(tmp_path):
    """ROBOTIS OpenMANIPULATOR-X (MJCF, MuJoCo Menagerie layout) filled by massprop."""
    shutil.copytree(OMX, tmp_path / "omx")
    xml = tmp_path / "omx" / "open_manipulator_x.xml"
    filled = tmp_path / "omx" / "filled.xml"
    assert main(["fill", str(xml), "--mass-from-model", "-o", str(filled)]) == 0
    return filled


def edit(path: Path, link: str, change, tag="link") -> Path:
    """A copy of the model with ``change(element)`` applied to one link's element."""
    tree = ET.parse(path)
    target = next(e for e in tree.getroot().iter(tag) if e.get("name") == link)
    change(target)
    out = path.with_name(f"planted-{link}-{path.name}")
    tree.write(out)
    return out


def urdf_six(e):
    i = e.find("inertial/inertia")
    return i, [float(i.get(k)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")]


def set_six(i, six):
    for k, v in zip(("ixx", "ixy", "ixz", "iyy", "iyz", "izz"), six):
        i.set(k, repr(float(v)))


def scaled(mass=1.0, tensor=1.0):
    """A plant: the link's mass and inertia multiplied by these factors."""

    def change(e):
        m = e.find("inertial/mass")
        m.set("value", repr(float(m.get("value")) * mass))
        i, six = urdf_six(e)
        set_six(i, [x * tensor for x in six])

    return change


def rewritten(order, signs=(1, 1, 1, 1, 1, 1)):
    """A plant: the six numbers (ixx ixy ixz iyy iyz izz) rewritten as
    ``signs[k] * six[order[k]]``."""

    def change(e):
        i, six = urdf_six(e)
        set_six(i, [s * six[k] for k, s in zip(order, signs)])

    return change


# --- the real models as they are -------------------------------------------------------


def test_real_models_as_shipped(capsys, tmp_path):
    """What the doctor finds in the vendored models, each finding checked by hand: the
    tutorial's placeholders, the two placeholder fingers of the OpenMANIPULATOR-X (its
    other inertials come from CAD and agree with the meshes), the sdformat test models."""
    rep, code, _ = doctor(
        capsys, R2D2 / "urdf" / "07-physics.urdf", "--package-path", f"urdf_tutorial={R2D2}"
    )
    assert code == 1
    # every link of the tutorial has mass M and inertia = identity: placeholders
    assert all("placeholder" in causes(rep, n) for n in links(rep)), [
        links(rep)[n]["causes"] for n in links(rep)
    ]
    # the finger is a Collada mesh: read, and computed
    assert "l_finger.dae" in links(rep)["left_gripper"]["computed"]["source"]

    rep, code, _ = doctor(capsys, OMX / "open_manipulator_x.xml")
    assert code == 1
    assert flagged(rep) == {"gripper_left", "gripper_right"}
    assert causes(rep, "gripper_left") == {"placeholder"}
    # link1 has no <inertial>: MuJoCo weighs it from its geoms, whose visual ones have density 0
    assert links(rep)["link1"]["simulators"]["mujoco"] == "accept"

    rep, code, _ = doctor(capsys, SDF / "inertial_stats.sdf")
    # unit cubes of 6 kg: their inertia really is the identity (no placeholder alarm)
    assert code == 0 and not flagged(rep)
    rep, code, _ = doctor(capsys, SDF / "inertial_stats_auto.sdf")
    assert code == 0 and links(rep)["link_1"]["simulators"]["gazebo"] == "accept"
    rep, code, _ = doctor(capsys, SDF / "inertial_invalid.sdf")
    assert code == 1 and links(rep)["link"]["valid"] is False
    assert links(rep)["link"]["simulators"]["gazebo"] == "reject"


def test_models_filled_by_massprop_get_a_clean_bill(capsys, r2d2, omx, tmp_path):
    filled, pk = r2d2
    for args in (
        (filled, "--package-path", pk),
        (filled, "--package-path", pk, "--material", "aluminium"),
        (omx,),
    ):
        rep, code, _ = doctor(capsys, *args)
        assert code == 0, [
            (r["link"], r["causes"], r["notes"])
            for r in rep["links"]
            if r["causes"] or not r["valid"]
        ]
        assert all(r["valid"] and r["consistent"] and not r["causes"] for r in rep["links"])
    # the SDF filled from its collisions, its density 6 kept
    sdf = tmp_path / "stats.sdf"
    assert (
        main(["fill", str(SDF / "inertial_stats_auto.sdf"), "--density", "6", "-o", str(sdf)]) == 0
    )
    root = ET.parse(sdf).getroot()
    assert float(root.find(".//link/inertial/mass").text) == 6.0
    assert float(root.find(".//link/inertial/inertia/ixx").text) == pytest.approx(1.0, rel=1e-15)


# --- every cause, planted ----------------------------------------------------------------


def plant_urdf(capsys, r2d2, link, change, *extra):
    filled, pk = r2d2
    path = edit(filled, link, change)
    rep, code, _ = doctor(capsys, path, "--package-path", pk, *extra)
    assert code == 1
    return rep


def test_unit_factor_mass_in_grams_inertia_in_g_mm2(capsys, r2d2):
    rep = plant_urdf(capsys, r2d2, "left_gripper", scaled(mass=1e3, tensor=1e9))
    assert flagged(rep) == {"left_gripper"}
    ev = " ".join(c["evidence"] for c in links(rep)["left_gripper"]["causes"])
    # the density the mass implies, and the tensor a million times the computed one for
    # that mass (g·mm² = 1e-9 kg·m², over a mass a thousand times too large)
    assert (
        "unit_factor" in causes(rep, "left_gripper")
        and "2.7e+06 kg/m³" in ev
        and "inertia ×1e+6" in ev
    )


def test_layout_swap_mjcf_order_in_urdf_slots(capsys, r2d2):
    # ixx iyy izz ixy ixz iyz in the slots of ixx ixy ixz iyy iyz izz
    rep = plant_urdf(capsys, r2d2, "left_gripper", rewritten((0, 3, 5, 1, 2, 4)))
    assert "left_gripper" in flagged(rep) and "layout_swap" in causes(rep, "left_gripper")


def test_layout_swap_row_major_read_as_the_upper_triangle(capsys, r2d2):
    # the matrix row by row, its first six entries: xx xy xz yx yy yz
    rep = plant_urdf(capsys, r2d2, "left_tip", rewritten((0, 1, 2, 1, 3, 4)))
    assert "left_tip" in flagged(rep) and "layout_swap" in causes(rep, "left_tip")
    assert "row by row" in " ".join(c["evidence"] for c in links(rep)["left_tip"]["causes"])


def test_unit_factor_lengths_in_millimetres(capsys, r2d2):
    def millimetres(e):
        o = e.find("inertial/origin")
        o.set("xyz", " ".join(repr(float(x) * 1e3) for x in o.get("xyz").split()))
        i, six = urdf_six(e)
        set_six(i, [x * 1e6 for x in six])

    rep = plant_urdf(capsys, r2d2, "left_tip", millimetres)
    assert flagged(rep) == {"left_tip"} and "unit_factor" in causes(rep, "left_tip")
    ev = " ".join(c["evidence"] for c in links(rep)["left_tip"]["causes"])
    assert "centre of mass ×1e+3" in ev and "inertia ×1e+6" in ev


def test_product_sign_flipped(capsys, r2d2):
    # the tip's products of inertia are a third of its largest moment
    flip = rewritten(range(6), (1, -1, -1, 1, -1, 1))
    rep = plant_urdf(capsys, r2d2, "left_tip", flip)
    assert "left_tip" in flagged(rep) and "product_sign" in causes(rep, "left_tip")


def test_rpy_given_but_the_tensor_left_in_link_axes(capsys, r2d2):
    def rotate(e):
        e.find("inertial/origin").set("rpy", "0.4 -0.3 0.7")

    rep = plant_urdf(capsys, r2d2, "left_tip", rotate)
    assert "left_tip" in flagged(rep) and "rpy" in causes(rep, "left_tip")


def test_tensor_about_the_link_origin(capsys, r2d2):
    def shift(e):
        m = float(e.find("inertial/mass").get("value"))
        c = np.array([float(x) for x in e.find("inertial/origin").get("xyz").split()])
        i, (xx, xy, xz, yy, yz, zz) = urdf_six(e)
        t = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]) + m * (
            c @ c * np.eye(3) - np.outer(c, c)
        )
        set_six(i, [t[0, 0], t[0, 1], t[0, 2], t[1, 1], t[1, 2], t[2, 2]])

    rep = plant_urdf(capsys, r2d2, "left_tip", shift)
    assert "left_tip" in flagged(rep) and "about_origin" in causes(rep, "left_tip")


def test_principal_moments_in_the_wrong_axis_order(capsys, r2d2):
    # the diagonal (xx, yy, zz) written as (yy, zz, xx)
    rep = plant_urdf(capsys, r2d2, "right_base", rewritten((3, 1, 2, 5, 4, 0)))
    assert flagged(rep) == {"right_base"} and "axis_order" in causes(rep, "right_base")


def test_mirrored_twins_that_disagree(capsys, r2d2):
    heavier = scaled(mass=1.3, tensor=1.3)
    # masses from the model: each finger agrees with its own mesh, only the pair shows it
    rep = plant_urdf(capsys, r2d2, "right_gripper", heavier)
    assert flagged(rep) == {"left_gripper", "right_gripper"}
    assert causes(rep, "left_gripper") == causes(rep, "right_gripper") == {"mirror_mismatch"}
    # with the density, the heavier one disagrees with its mesh: it alone is blamed
    rep = plant_urdf(capsys, r2d2, "right_gripper", heavier, "--material", "aluminium")
    assert flagged(rep) == {"right_gripper"}
    assert {"density", "mirror_mismatch"} <= causes(rep, "right_gripper")


def test_missing_inertial(capsys, r2d2):
    rep = plant_urdf(capsys, r2d2, "box", lambda e: e.remove(e.find("inertial")))
    assert flagged(rep) == {"box"} and causes(rep, "box") == {"missing"}
    assert links(rep)["box"]["authored"] is None
    assert links(rep)["box"]["simulators"]["bullet"] == "alter"


def test_placeholder(capsys, r2d2):
    def place(e):
        e.find("inertial/mass").set("value", "1")
        set_six(e.find("inertial/inertia"), [1e-3, 0, 0, 1e-3, 0, 1e-3])

    rep = plant_urdf(capsys, r2d2, "gripper_pole", place)
    assert flagged(rep) == {"gripper_pole"} and causes(rep, "gripper_pole") == {"placeholder"}


def test_visual_geometry_counted_as_mass(capsys, r2d2, tmp_path):
    """base_link's collision cylinder is made thinner than its visual one; its inertial
    is then that of both cylinders together (closed forms, written here)."""
    filled, pk = r2d2
    r_c, r_v, h, rho = 0.1, 0.2, 0.6, 2700.0

    def both(e):
        e.find("collision/geometry/cylinder").set("radius", repr(r_c))
        mass, side, axial = 0.0, 0.0, 0.0
        for r in (r_c, r_v):
            m = rho * np.pi * r * r * h
            mass, side, axial = mass + m, side + m * (3 * r * r + h * h) / 12, axial + m * r * r / 2
        e.find("inertial/mass").set("value", repr(mass))
        set_six(e.find("inertial/inertia"), [side, 0, 0, side, 0, axial])

    path = edit(filled, "base_link", both)
    rep, code, _ = doctor(capsys, path, "--package-path", pk)
    assert code == 1 and flagged(rep) == {"base_link"}
    assert "visual_counted" in causes(rep, "base_link")


def test_density_of_another_material(capsys, r2d2):
    k = 7850.0 / 2700.0  # steel's density over aluminium's
    rep = plant_urdf(capsys, r2d2, "head", scaled(mass=k, tensor=k), "--material", "aluminium")
    assert flagged(rep) == {"head"} and causes(rep, "head") == {"density"}
    assert "steel" in links(rep)["head"]["causes"][0]["evidence"]


def test_mjcf_fullinertia_in_urdf_order_and_visual_geoms_weighed(capsys, omx):
    def urdf_order(e):
        xx, yy, zz, xy, xz, yz = (float(x) for x in e.find("inertial").get("fullinertia").split())
        e.find("inertial").set("fullinertia", " ".join(repr(v) for v in (xx, xy, xz, yy, yz, zz)))

    path = edit(omx, "link3", urdf_order, tag="body")
    rep, code, _ = doctor(capsys, path)
    assert code == 1 and flagged(rep) == {"link3"} and "layout_swap" in causes(rep, "link3")

    # link1 of the model as shipped (no <inertial>: MuJoCo weighs its geoms) with its
    # visual geom weighed by MuJoCo's default density instead of the model's 0
    def weigh_visual(e):
        for g in e.findall("geom"):
            if g.get("class") == "visual":
                g.set("density", "1000")

    path = edit(omx.with_name("open_manipulator_x.xml"), "link1", weigh_visual, tag="body")
    rep, code, _ = doctor(capsys, path)
    assert code == 1 and causes(rep, "link1") == {"visual_counted"}


# --- simulators' verdicts against the simulators ---------------------------------------


def one_link_urdf(path, mass, six, inertial=True):
    """A URDF with one moving link ``l`` (a revolute joint to the base)."""
    values = " ".join(
        f'{k}="{v!r}"' for k, v in zip(("ixx", "ixy", "ixz", "iyy", "iyz", "izz"), six)
    )
    ine = f'<inertial><mass value="{mass!r}"/><inertia {values}/></inertial>' if inertial else ""
    path.write_text(
        '<robot name="r"><link name="base"/><joint name="j" type="revolute">'
        '<parent link="base"/><child link="l"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        f'<link name="l">{ine}<collision><geometry><box size="0.1 0.2 0.3"/></geometry>'
        "</collision></link></robot>"
    )
    return path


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


@contextlib.contextmanager
def drake_warnings():
    """The messages Drake logs meanwhile."""
    records: list[str] = []

    class Keep(logging.Handler):
        def emit(self, record):
            records.append(record.getMessage())

    handler = Keep()
    logging.getLogger("drake").addHandler(handler)
    try:
        yield records
    finally:
        logging.getLogger("drake").removeHandler(handler)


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


# --- the command line ---------------------------------------------------------------------


def test_bad_input_and_usage(tmp_path):
    def run(*args):
        r = subprocess.run(
            [sys.executable, "-m", "massprop", *map(str, args)], capture_output=True, text=True
        )
        assert "Traceback" not in r.stderr, r.stderr
        return r

    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot><link name='x'>")
    r = run("doctor", bad)
    assert r.returncode == 1 and "not valid XML" in r.stderr and str(bad) in r.stderr
    other = tmp_path / "x.xml"
    other.write_text("<scene/>")
    r = run("doctor", other)
    assert (
        r.returncode == 1
        and "not a URDF (<robot>), SDFormat (<sdf>) or MJCF (<mujoco>)" in r.stderr
    )
    # alone in a folder, the URDF's package cannot be found: said, and the links not computed
    alone = tmp_path / "07-physics.urdf"
    shutil.copy(R2D2 / "urdf" / "07-physics.urdf", alone)
    r = run("doctor", alone)
    assert r.returncode == 1 and "--package-path urdf_tutorial=DIR" in r.stdout
    assert run("doctor", bad, "--minimal").returncode == 2
    assert run("doctor", bad, "--format", "yaml").returncode == 2
    assert run("doctor", bad, "--package-path", "nonsense").returncode == 2
    assert run("doctor", tmp_path / "none.urdf").returncode == 1


def test_sdf_includes_are_refused_with_what_to_do(tmp_path, capsys):
    # (MJCF includes are followed: tests/test_doctor_bodies.py)
    sdf = tmp_path / "world.sdf"
    sdf.write_text(
        "<sdf version='1.9'><world name='w'><include><uri>model://arm</uri></include></world></sdf>"
    )
    assert main(["doctor", str(sdf)]) == 1
    err = capsys.readouterr().err
    assert "model://arm" in err and "run massprop doctor on the included" in err and str(sdf) in err


def test_json_has_the_documented_keys(capsys):
    rep, _, _ = doctor(capsys, SDF / "inertial_stats.sdf")
    assert set(rep) >= {"model", "links"}
    r = rep["links"][0]
    assert set(r) >= {"link", "authored", "computed", "valid", "consistent", "causes", "simulators"}
    assert set(r["simulators"]) == {"mujoco", "drake", "bullet", "physx", "gazebo"}
    assert set(r["simulators"].values()) <= {"accept", "reject", "alter"}
    assert set(r["authored"]) >= {"mass", "center_of_mass", "inertia"}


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


# --- USD ------------------------------------------------------------------------------


def usd_robot(path, *, arm_factor=1.0):
    """A stage in centimetres: a cube body with a right MassAPI, an arm (OMX's link2 mesh
    as a UsdGeom.Mesh) whose MassAPI is ``arm_factor`` times right, a wheel (a cylinder
    along x) with no MassAPI (the simulator computes it)."""
    pytest.importorskip("pxr")
    from pxr import Gf, Usd, UsdGeom, UsdPhysics

    import massprop

    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageMetersPerUnit(stage, 0.01)
    UsdGeom.Xform.Define(stage, "/robot")

    def body(name, at):
        x = UsdGeom.Xform.Define(stage, f"/robot/{name}")
        x.AddTranslateOp().Set(Gf.Vec3d(*at))
        UsdPhysics.RigidBodyAPI.Apply(x.GetPrim())
        return x

    def mass_api(prim, mass, com, diag):
        api = UsdPhysics.MassAPI.Apply(prim)
        api.CreateMassAttr(mass)
        api.CreateCenterOfMassAttr(Gf.Vec3f(*com))
        api.CreateDiagonalInertiaAttr(Gf.Vec3f(*diag))
        api.CreatePrincipalAxesAttr(Gf.Quatf(1, 0, 0, 0))

    base = body("base", (0, 0, 0))
    cube = UsdGeom.Cube.Define(stage, "/robot/base/box")
    cube.CreateSizeAttr(20.0)  # 20 cm
    cube.AddTranslateOp().Set(Gf.Vec3d(0, 0, 5))
    UsdPhysics.CollisionAPI.Apply(cube.GetPrim())
    # 0.2 m cube of water: 8 kg, I = 8 (0.04 + 0.04) / 12 kg·m² = 533.33 kg·cm²
    mass_api(base.GetPrim(), 8.0, (0, 0, 5), (8 * 800 / 12,) * 3)

    arm = body("arm", (30, 0, 0))
    mesh = massprop.load(OMX / "assets" / "link2.stl")
    g = UsdGeom.Mesh.Define(stage, "/robot/arm/shell")
    g.CreatePointsAttr([Gf.Vec3f(*(p * 0.1)) for p in mesh.vertices])  # mm → cm
    g.CreateFaceVertexCountsAttr([3] * len(mesh.faces))
    g.CreateFaceVertexIndicesAttr([int(i) for i in mesh.faces.ravel()])
    UsdPhysics.CollisionAPI.Apply(g.GetPrim())
    right = massprop.mass_properties(mesh, unit="mm", density=1000)
    lam, axes = right.principal_moments, right.principal_axes
    api = UsdPhysics.MassAPI.Apply(arm.GetPrim())
    api.CreateMassAttr(right.mass)
    api.CreateCenterOfMassAttr(Gf.Vec3f(*(c * 100 for c in right.center_of_mass)))
    api.CreateDiagonalInertiaAttr(Gf.Vec3f(*(v * 1e4 * arm_factor for v in lam)))
    from massprop._sim import quat_from_matrix

    w, x, y, z = quat_from_matrix(np.asarray(axes).T)
    api.CreatePrincipalAxesAttr(Gf.Quatf(w, x, y, z))

    wheel = body("wheel", (0, 30, 0))
    c = UsdGeom.Cylinder.Define(stage, "/robot/wheel/tyre")
    c.CreateRadiusAttr(5.0)
    c.CreateHeightAttr(4.0)
    c.CreateAxisAttr("X")
    UsdPhysics.CollisionAPI.Apply(c.GetPrim())
    del wheel
    stage.GetRootLayer().Save()
    return path, right


def test_usd_stages_are_doctored_fixed_and_filled(capsys, tmp_path):
    pytest.importorskip("pxr")
    from pxr import Usd, UsdPhysics

    path, right = usd_robot(tmp_path / "robot.usda")
    rep, code, _ = doctor(capsys, path)
    assert code == 0, rep
    assert links(rep)["/robot/wheel"]["authored"] is None
    base = links(rep)["/robot/base"]
    assert base["computed"]["mass"] == pytest.approx(8.0, rel=1e-12)
    np.testing.assert_allclose(base["computed"]["center_of_mass"], [0, 0, 0.05], atol=1e-15)
    # MassAPI holds float32: the authored numbers agree to 1e-7
    assert base["authored"]["inertia"][0][0] == pytest.approx(8 * 0.08 / 12, rel=1e-6)

    bad, _ = usd_robot(tmp_path / "bad.usda", arm_factor=1e6)
    rep, code, _ = doctor(capsys, bad)
    assert code == 1 and flagged(rep) == {"/robot/arm"}
    assert "unit_factor" in causes(rep, "/robot/arm")
    fixed = tmp_path / "fixed.usda"
    assert main(["doctor", str(bad), "--fix", str(fixed)]) == 1
    capsys.readouterr()
    rep, code, _ = doctor(capsys, fixed)
    assert code == 0
    # read back with pxr: the arm's MassAPI is the computed inertial, in centimetres
    stage = Usd.Stage.Open(str(fixed))
    api = UsdPhysics.MassAPI(stage.GetPrimAtPath("/robot/arm"))
    assert api.GetMassAttr().Get() == pytest.approx(right.mass, rel=1e-6)
    np.testing.assert_allclose(
        sorted(api.GetDiagonalInertiaAttr().Get()),
        np.asarray(right.principal_moments) * 1e4,
        rtol=1e-6,
    )

    # fill: every body gets a MassAPI, the wheel's from its cylinder along x
    filled = tmp_path / "filled.usdc"
    assert main(["fill", str(path), "-o", str(filled)]) == 0
    capsys.readouterr()
    stage = Usd.Stage.Open(str(filled))
    api = UsdPhysics.MassAPI(stage.GetPrimAtPath("/robot/wheel"))
    m = 1000 * np.pi * 0.05**2 * 0.04
    assert api.GetMassAttr().Get() == pytest.approx(m, rel=1e-6)
    q = api.GetPrincipalAxesAttr().Get()
    from massprop._robot.model import quat_matrix

    r = quat_matrix(q.GetReal(), *q.GetImaginary())
    tensor = r @ np.diag(api.GetDiagonalInertiaAttr().Get()) @ r.T / 1e4
    axial, side = m * 0.05**2 / 2, m * (3 * 0.05**2 + 0.04**2) / 12
    np.testing.assert_allclose(tensor, np.diag([axial, side, side]), rtol=0, atol=1e-6 * side)
    # without the extra, the message says what to install
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys; sys.modules['pxr'] = None; from massprop.cli import main; "
            "sys.exit(main(['doctor', sys.argv[1]]))",
            str(path),
        ],
        capture_output=True,
        text=True,
    )
    assert (
        r.returncode == 1
        and "pip install 'massprop[usd]'" in r.stderr
        and "Traceback" not in r.stderr
    )


# --- hostile model files ------------------------------------------------------------------

MODELS = [
    (R2D2 / "urdf" / "07-physics.urdf", ["--package-path", f"urdf_tutorial={R2D2}"]),
    (OMX / "open_manipulator_x.xml", []),
    (SDF / "inertial_stats_auto.sdf", []),
]


@pytest.mark.parametrize("which", range(len(MODELS)))
def test_mutated_models_never_crash(tmp_path, capsys, which):
    """Numbers, names and tags mangled at random: the doctor reports or refuses (exit 0,
    1 or 3, a message naming the file), never raises."""
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    source, flags = MODELS[which]
    text = source.read_text()
    folder = tmp_path / "m"
    shutil.copytree(source.parent, folder, dirs_exist_ok=True)
    target = folder / source.name
    junk = st.sampled_from(["nan", "-1", "1e999", "", "x", "0", "<", '"', "1 2", "-0", "1e-320"])

    # the values, where the numbers are: attribute values and element texts
    values = [m.span(1) for m in re.finditer(r'="([^"]*)"', text)]
    values += [m.span(1) for m in re.finditer(r">([^<]+)<", text)]

    @settings(
        max_examples=int(os.environ.get("DOCTOR_CASES", "60")),
        deadline=None,
        suppress_health_check=list(HealthCheck),
    )
    @given(
        edits=st.lists(
            st.tuples(st.integers(0, len(text) - 1), st.integers(0, 12), junk), max_size=3
        ),
        swaps=st.lists(st.tuples(st.integers(0, len(values) - 1), junk), min_size=1, max_size=4),
    )
    def run(edits, swaps):
        spans = {(values[k][0], values[k][1], new) for k, new in swaps}
        spans |= {(at, at + cut, new) for at, cut, new in edits}
        t = text
        for a, b, new in sorted(spans, reverse=True):
            t = t[:a] + new + t[b:]
        target.write_text(t)
        for extra in ([], ["--fix", str(tmp_path / "out.xml")]):
            code = main(["doctor", str(target), *flags, *extra])
            err = capsys.readouterr().err
            assert code in (0, 1, 3), err
            for line in err.splitlines():
                assert line.startswith("massprop: "), line

    run()


def test_from_visual_and_the_other_geometry_note(capsys, r2d2):
    """base_link's collision cylinder made thinner than its visual one: computed from
    the visual geometry its inertial is right; computed from the collision geometry it
    still is consistent (it matches the visual geometry), with a note saying so."""
    filled, pk = r2d2
    path = edit(
        filled, "base_link", lambda e: e.find("collision/geometry/cylinder").set("radius", "0.1")
    )
    rep, code, _ = doctor(capsys, path, "--package-path", pk, "--from", "visual")
    assert (
        code == 0 and links(rep)["base_link"]["computed"]["source"] == "visual geometry: cylinder"
    )
    rep, code, _ = doctor(capsys, path, "--package-path", pk)
    base = links(rep)["base_link"]
    assert code == 0 and base["computed"]["source"] == "collision geometry: cylinder"
    assert any("matches the link's visual geometry" in n for n in base["notes"]), base["notes"]


def test_a_size_that_underflows_is_not_computed_rather_than_a_crash(tmp_path, capsys):
    # found by the fuzzing above: a cylinder of length 1e-320 has a mass at the density
    # that is subnormal, and scaling it to the authored mass gave inf and NaN inertias
    # (numpy's eigensolver then raised)
    source, flags = MODELS[0]
    folder = tmp_path / "m"
    shutil.copytree(source.parent, folder, dirs_exist_ok=True)
    text = source.read_text()
    at = text.index('<cylinder length="0.1" radius="0.035"/>\n      </geometry>\n    </collision>')
    target = folder / source.name
    target.write_text(text[:at] + text[at:].replace('length="0.1"', 'length="1e-320"', 1))
    code = main(["doctor", str(target), *flags, "--format", "json"])
    captured = capsys.readouterr()
    assert code == 1, captured.err
    links = json.loads(captured.out)["links"]
    (bad,) = [r for r in links if any("too small to scale" in n for n in r["unchecked"])]
    # not computed: the comparison with the geometry is unchecked, and what is found
    # without the geometry (the tutorial's 1 × identity tensor) still stands
    assert bad["computed"] is None
    assert [c["cause"] for c in bad["causes"]] == ["placeholder"]
    assert bad["consistent"] is False and bad["status"] == "inconsistent"
