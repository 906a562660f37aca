"""``massprop doctor`` and ``massprop fill`` on real robot descriptions (vendored in
``data/robots``, sources and licences in its README): a model filled by massprop gets a
clean bill, and every fault the tests plant is found with its cause."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from doctoring import (
    OMX,
    R2D2,
    SDF,
    causes,
    doctor,
    edit,
    flagged,
    links,
    rewritten,
    scaled,
    set_six,
    urdf_six,
)

from massprop.cli import main

pytestmark = pytest.mark.integration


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
