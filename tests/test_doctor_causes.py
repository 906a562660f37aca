"""Causes that discriminate: each forward model is tested on a fault planted in a link
whose right inertial is known in closed form, and a cause is named only when its
evidence separates it from the alternatives (a unit factor in the lengths is not named
when the centre of mass is at the origin, where every factor fits; geometry that is not
the body is told apart from a mass in grams; a primitive of the wrong size and a tensor
of rank one are named as such)."""

from __future__ import annotations

import json

import pytest

from massprop.cli import main

pytestmark = pytest.mark.integration


def urdf(tmp_path, mass, six, collision, visual="", com=(0.0, 0.0, 0.0)):
    values = " ".join(
        f'{k}="{v!r}"' for k, v in zip(("ixx", "ixy", "ixz", "iyy", "iyz", "izz"), six, strict=True)
    )
    path = tmp_path / "r.urdf"
    vis = f"<visual><geometry>{visual}</geometry></visual>" if visual else ""
    path.write_text(
        '<robot name="r"><link name="base"/><joint name="j" type="revolute">'
        '<parent link="base"/><child link="l"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        f'<link name="l"><inertial><origin xyz="{com[0]} {com[1]} {com[2]}"/>'
        f'<mass value="{mass!r}"/><inertia {values}/></inertial>'
        f"<collision><geometry>{collision}</geometry></collision>{vis}</link></robot>"
    )
    return path


def link(capsys, path, *flags):
    main(["doctor", str(path), "--format", "json", *flags])
    rep = json.loads(capsys.readouterr().out)
    return {r["link"]: r for r in rep["links"]}["l"]


def box(m, a, b, c):
    """A solid box's (ixx, ixy, ixz, iyy, iyz, izz) about its centre."""
    return (
        m * (b * b + c * c) / 12,
        0.0,
        0.0,
        m * (a * a + c * c) / 12,
        0.0,
        m * (a * a + b * b) / 12,
    )


def cylinder(m, r, h):
    """A solid cylinder's along z."""
    side = m * (3 * r * r + h * h) / 12
    return (side, 0.0, 0.0, side, 0.0, m * r * r / 2)


BOX = '<box size="0.1 0.2 0.3"/>'
BOX_MASS = 1000 * 0.1 * 0.2 * 0.3


def test_a_unit_factor_at_the_origin_names_no_length_factor(capsys, tmp_path):
    # the box centred on the link origin: its centre of mass is (0, 0, 0), as authored;
    # mass and tensor written in grams and g·m² (×1000)
    path = urdf(tmp_path, BOX_MASS * 1e3, tuple(1e3 * x for x in box(BOX_MASS, 0.1, 0.2, 0.3)), BOX)
    r = link(capsys, path, "--density", "1000")
    found = {c["cause"]: c["evidence"] for c in r["causes"]}
    assert "unit_factor" in found, r["causes"]
    evidence = found["unit_factor"]
    assert "mass ×1e+3" in evidence and "centre of mass ×1e" not in evidence


def test_a_length_factor_is_named_when_the_centre_of_mass_decides(capsys, tmp_path):
    # the box 0.2 m off the origin; everything authored in millimetres and g·mm²... here
    # the lengths only: centre of mass ×1000 and tensor ×1e6 (kg·mm²)
    six = tuple(1e6 * x for x in box(BOX_MASS, 0.1, 0.2, 0.3))
    path = urdf(tmp_path, BOX_MASS, six, BOX, com=(200.0, 0.0, 0.0))
    off = '<collision><origin xyz="0.2 0 0"/><geometry>'
    path.write_text(path.read_text().replace("<collision><geometry>", off))
    r = link(capsys, path, "--density", "1000")
    evidence = {c["cause"]: c["evidence"] for c in r["causes"]}["unit_factor"]
    assert "centre of mass ×1e+3" in evidence and "200 where 0.2 is expected" in evidence


def test_contact_spheres_on_a_heavy_body_are_not_a_mass_in_grams(capsys, tmp_path):
    # a 3.8 kg pelvis (its tensor a 0.3 × 0.2 × 0.2 m box's) collides through one 1 cm
    # sphere: the density it implies is 9e5 kg/m³; a mass in grams would keep the
    # tensor's shape, this tensor is of a body 20 times larger than the sphere
    path = urdf(tmp_path, 3.8, box(3.8, 0.3, 0.2, 0.2), '<sphere radius="0.01"/>')
    r = link(capsys, path)
    causes = [c["cause"] for c in r["causes"]]
    assert causes[0] == "geometry_not_body" and "unit_factor" not in causes, r["causes"]


def test_the_visual_geometry_says_what_the_body_is(capsys, tmp_path):
    # the same pelvis with its visual box: the mass over the visual volume is 316 kg/m³
    # (a plausible, hollow part) where the collision sphere gives 9e5
    path = urdf(
        tmp_path,
        3.8,
        box(3.8, 0.25, 0.2, 0.2),
        '<sphere radius="0.01"/>',
        visual='<box size="0.3 0.2 0.2"/>',
    )
    r = link(capsys, path)
    evidence = {c["cause"]: c["evidence"] for c in r["causes"]}
    assert "geometry_not_body" in evidence and "--from visual" in evidence["geometry_not_body"]
    assert "unit_factor" not in evidence


def test_a_primitive_of_the_wrong_size_is_named(capsys, tmp_path):
    # a UR-style wrist: the link is a cylinder of radius 0.045 m and length 0.12 m, the
    # authored tensor a cylinder's of radius 0.6 m (a decimal slip for 0.06) at its mass
    m = 1.219
    path = urdf(tmp_path, m, cylinder(m, 0.6, 0.12), '<cylinder radius="0.045" length="0.12"/>')
    r = link(capsys, path)
    evidence = {c["cause"]: c["evidence"] for c in r["causes"]}
    assert list(evidence) == ["primitive_fit"], r["causes"]
    assert "radius 0.6 m and length 0.12 m" in evidence["primitive_fit"]


def test_all_equal_entries_are_a_placeholder_not_a_unit_factor(capsys, tmp_path):
    path = urdf(tmp_path, BOX_MASS, (1e-6,) * 6, BOX)
    r = link(capsys, path)
    assert [c["cause"] for c in r["causes"]] == ["placeholder"], r["causes"]
    assert "rank one" in r["causes"][0]["evidence"]


def test_every_cause_is_documented_once():
    # the causes the doctor names (one definition, in cause.py) are each in the table of
    # docs/robots.md, and the table names no other
    import re
    from pathlib import Path

    from massprop._robot.cause import CAUSES

    doc = (Path(__file__).resolve().parent.parent / "docs" / "robots.md").read_text()
    table = doc[doc.index("## Causes") : doc.index("## Simulators' rules")]
    named = re.findall(r"^\| `([a-z_]+)` \|", table, re.M)
    assert sorted(named) == sorted(CAUSES)
