"""STEP files through OpenCASCADE (the ``step`` extra): the files are written here by
OpenCASCADE itself from analytic solids, so every figure has a closed form; three real
exports (tests/data/step, with their licences) check names, instances, units and the
exporting systems' validation properties."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("OCP")

import massprop  # noqa: E402
from massprop._step.compare import mesh_against_brep, validation  # noqa: E402
from massprop._step.model import read_step  # noqa: E402

pytestmark = pytest.mark.integration
DATA = os.path.join(os.path.dirname(__file__), "data", "step")


def write_step(path, parts, *, material=None, props=False):
    """A STEP file of ``parts``: (name, shape, colour or None, [placements]) each; a
    part placed twice is one product instanced twice. ``material``: (name, g/mm³) for
    the first part; ``props``: write the validation properties."""
    from OCP.gp import gp_Trsf, gp_Vec
    from OCP.Quantity import Quantity_Color, Quantity_TOC_RGB
    from OCP.STEPCAFControl import STEPCAFControl_Writer
    from OCP.STEPControl import STEPControl_AsIs
    from OCP.TCollection import TCollection_ExtendedString, TCollection_HAsciiString
    from OCP.TDataStd import TDataStd_Name
    from OCP.TDocStd import TDocStd_Document
    from OCP.TopLoc import TopLoc_Location
    from OCP.XCAFDoc import XCAFDoc_ColorType, XCAFDoc_DocumentTool

    doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
    tool = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    colors = XCAFDoc_DocumentTool.ColorTool_s(doc.Main())
    top = tool.NewShape()
    TDataStd_Name.Set_s(top, TCollection_ExtendedString("assembly"))
    for k, (name, shape, color, placements) in enumerate(parts):
        label = tool.AddShape(shape, False)
        if name:
            TDataStd_Name.Set_s(label, TCollection_ExtendedString(name))
        if color:
            colors.SetColor(
                label, Quantity_Color(*color, Quantity_TOC_RGB), XCAFDoc_ColorType.XCAFDoc_ColorGen
            )
        if material and k == 0:
            mats = XCAFDoc_DocumentTool.MaterialTool_s(doc.Main())
            m = mats.AddMaterial(
                TCollection_HAsciiString(material[0]),
                TCollection_HAsciiString(""),
                material[1],
                TCollection_HAsciiString("density measure"),
                TCollection_HAsciiString("POSITIVE_RATIO_MEASURE"),
            )
            mats.SetMaterial(label, m)
        if props:
            from OCP.BRepGProp import BRepGProp
            from OCP.GProp import GProp_GProps
            from OCP.XCAFDoc import XCAFDoc_Area, XCAFDoc_Centroid, XCAFDoc_Volume

            g, a = GProp_GProps(), GProp_GProps()
            BRepGProp.VolumeProperties_s(shape, g)
            BRepGProp.SurfaceProperties_s(shape, a)
            XCAFDoc_Volume.Set_s(label, g.Mass())
            XCAFDoc_Area.Set_s(label, a.Mass())
            XCAFDoc_Centroid.Set_s(label, g.CentreOfMass())
        for at in placements:
            t = gp_Trsf()
            t.SetTranslation(gp_Vec(*at))
            tool.AddComponent(top, label, TopLoc_Location(t))
    tool.UpdateAssemblies()
    w = STEPCAFControl_Writer()
    w.SetNameMode(True)
    w.SetColorMode(True)
    w.SetMaterialMode(True)
    w.SetPropsMode(props)
    from massprop._step.occt import quiet

    with quiet():
        assert w.Transfer(doc, STEPControl_AsIs)
        w.Write(str(path))
    return str(path)


def sphere(r):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeSphere

    return BRepPrimAPI_MakeSphere(r).Shape()


def cylinder(r, h):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder

    return BRepPrimAPI_MakeCylinder(r, h).Shape()


def cone(r, h):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCone

    return BRepPrimAPI_MakeCone(r, 0.0, h).Shape()


def torus(R, r):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeTorus

    return BRepPrimAPI_MakeTorus(R, r).Shape()


def box_with_hole(a, b, c, r):
    """An a × b × c box from the origin with a through hole of radius r along z at its
    centre."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    box = BRepPrimAPI_MakeBox(a, b, c).Shape()
    hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(a / 2, b / 2, -1), gp_Dir(0, 0, 1)), r, c + 2)
    return BRepAlgoAPI_Cut(box, hole.Shape()).Shape()


# closed forms per unit density, lengths in mm: volume, Izz about the centre of mass
PI = math.pi
SOLIDS = {
    "sphere": (lambda: sphere(10.0), 4 / 3 * PI * 1e3, 2 / 5 * (4 / 3 * PI * 1e3) * 100),
    "cylinder": (lambda: cylinder(5.0, 20.0), PI * 25 * 20, 0.5 * (PI * 25 * 20) * 25),
    "cone": (lambda: cone(6.0, 9.0), PI * 36 * 9 / 3, 0.3 * (PI * 36 * 3) * 36),
    "torus": (
        lambda: torus(20.0, 5.0),
        2 * PI**2 * 20 * 25,
        (2 * PI**2 * 20 * 25) * (20**2 + 3 / 4 * 25),
    ),
    "box with a hole": (
        lambda: box_with_hole(40.0, 30.0, 10.0, 5.0),
        40 * 30 * 10 - PI * 25 * 10,
        40 * 30 * 10 * (40**2 + 30**2) / 12 - (PI * 25 * 10) * 25 / 2,
    ),
}


@pytest.mark.parametrize("name", list(SOLIDS))
def test_the_brep_result_of_record_is_the_closed_form(tmp_path, name):
    make, volume, izz = SOLIDS[name]
    path = write_step(tmp_path / "solid.step", [(name, make(), None, [(0.0, 0.0, 0.0)])])
    p = massprop.mass_properties(path)  # mm, so SI: m³ and kg·m² at 1 kg/m³
    assert p.unit == "m"
    assert p.volume == pytest.approx(volume * 1e-9, rel=1e-9)
    assert p.inertia[2, 2] == pytest.approx(izz * 1e-15, rel=1e-9)
    mesh = massprop.mass_properties(read_step(path, source="mesh"))
    # the tessellation is short of the solid: its error is the mesh's, and it is shown
    assert abs(mesh.volume - p.volume) > 1e-7 * p.volume


def test_the_mesh_difference_shrinks_with_the_deflection_as_the_chord_error_does(tmp_path):
    # a sphere's inscribed facets miss it by about the deflection: the volume's relative
    # error falls in proportion to it (halving δ halves it, within the mesher's steps)
    path = write_step(tmp_path / "ball.step", [("ball", sphere(10.0), None, [(0, 0, 0)])])
    errors = []
    for d in (4e-3, 1e-3, 2.5e-4):
        m = read_step(path, deflection=d, angular_deflection=1.0)
        errors.append(mesh_against_brep(m)[0].volume)
    assert errors[0] > errors[1] > errors[2] > 0
    for a, b in zip(errors, errors[1:], strict=False):
        assert 2.0 < a / b < 8.0, errors  # 4× smaller deflection: 4× (± the mesher's steps)


def test_an_assembly_names_its_parts_and_composes_instances(tmp_path):
    parts = [
        ("base", box_with_hole(40.0, 30.0, 10.0, 5.0), (1, 0, 0), [(0, 0, 0)]),
        ("pin", cylinder(2.0, 15.0), (0, 0, 1), [(5, 5, 10), (35, 25, 10)]),
        (None, sphere(3.0), (0, 1, 0), [(20, 15, 30)]),
    ]
    path = write_step(tmp_path / "asm.step", parts)
    model = read_step(path)
    assert [s.name for s in model.solids] == ["base", "pin", "pin (2)", "#00ff00"]
    # each instance is a part of its own name: 'pin (2)' takes the default
    p = massprop.mass_properties(path, density={"pin": 7850.0}, default=1000.0)
    v_base = 40 * 30 * 10 - PI * 25 * 10
    v_pin, v_ball = PI * 4 * 15, 4 / 3 * PI * 27
    masses = [1000 * v_base, 7850 * v_pin, 1000 * v_pin, 1000 * v_ball]
    centres = [(20, 15, 5), (5, 5, 17.5), (35, 25, 17.5), (20, 15, 30)]
    m = sum(masses) * 1e-9
    c = sum(mi * np.array(ci) for mi, ci in zip(masses, centres, strict=True)) / sum(masses)
    assert p.mass == pytest.approx(m, rel=1e-9)
    assert np.allclose(p.center_of_mass, c * 1e-3, rtol=1e-9, atol=1e-15)


def test_a_material_density_in_the_file_is_used_and_overridden_by_name(tmp_path):
    # 7.85e-3 g/mm³ is steel's 7850 kg/m³
    path = write_step(
        tmp_path / "steel.step",
        [("shaft", cylinder(5.0, 20.0), None, [(0, 0, 0)])],
        material=("steel", 7.85e-3),
    )
    model = read_step(path)
    assert model.solids[0].material == "steel"
    assert model.solids[0].density == pytest.approx(7850.0, rel=1e-12)
    v = PI * 25 * 20 * 1e-9
    assert massprop.mass_properties(path).mass == pytest.approx(7850 * v, rel=1e-9)
    assert massprop.mass_properties(path, density={"shaft": 2700.0}).mass == pytest.approx(
        2700 * v, rel=1e-9
    )
    assert massprop.mass_properties(path, mass=1.5).mass == pytest.approx(1.5, rel=1e-12)


def test_validation_properties_agree_and_a_tampered_file_fails_check(tmp_path):
    path = write_step(
        tmp_path / "v.step",
        [("block", box_with_hole(40, 30, 10, 5), None, [(0, 0, 0)])],
        props=True,
    )
    rows = validation(read_step(path))
    assert len(rows) == 1 and rows[0]["ok"]
    good = subprocess.run(
        [sys.executable, "-m", "massprop", "check", path], capture_output=True, text=True
    )
    assert good.returncode == 0, good.stdout + good.stderr
    text = open(path, encoding="latin-1").read()
    v = 40 * 30 * 10 - PI * 25 * 10
    # the written volume, whatever digits the writer chose, becomes 1 % more
    import re

    m = re.search(r"VOLUME_MEASURE\(\s*([0-9.E+-]+)\s*\)", text)
    assert m and float(m.group(1)) == pytest.approx(v, rel=1e-6)
    bad = tmp_path / "tampered.step"
    bad.write_text(text.replace(m.group(0), f"VOLUME_MEASURE({v * 1.01:.6E})"), encoding="latin-1")
    out = subprocess.run(
        [sys.executable, "-m", "massprop", "check", str(bad)], capture_output=True, text=True
    )
    assert out.returncode == 1
    assert "validation properties disagree" in out.stdout and "volume" in out.stdout, out.stdout


def test_real_exports_read_with_their_names_units_and_validation_properties():
    asm = read_step(os.path.join(DATA, "cax-if-dm1-pe-214.step"))  # Pro/ENGINEER, inches
    assert asm.file_unit == "in"
    names = [s.name for s in asm.solids]
    assert names[:3] == ["L-BRACKET", "BOLT", "NUT"] and "BOLT (3)" in names
    rows = validation(asm)
    assert len(rows) == 7 and all(r["ok"] for r in rows)
    # the exporting system's own volumes, to its 13 digits, against OpenCASCADE's
    assert max(r["difference"]["volume"] for r in rows) < 1e-12
    cube = read_step(os.path.join(DATA, "red-cube-blue-cylinder.step"))  # metres
    assert cube.file_unit == "m"
    red = next(s for s in cube.solids if s.name == "red_cube")
    assert red.brep.volume == pytest.approx(1000.0, rel=1e-12)  # a 1 cm cube, in mm³
    part = read_step(os.path.join(DATA, "solidworks-base-interface.step"))  # SolidWorks
    assert [s.name for s in part.solids] == ["base_interface_AP214"]
    d = mesh_against_brep(part)[0]
    assert 0 < d.volume < 1e-2  # the tessellation at 1e-3 of its size


def test_the_command_line_says_where_each_figure_comes_from(tmp_path):
    path = write_step(tmp_path / "c.step", [("can", cylinder(5.0, 20.0), None, [(0, 0, 0)])])
    run = [sys.executable, "-m", "massprop", "props", path]
    out = subprocess.run(run, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "the figures are the B-rep's (--from brep)" in out.stdout
    assert "mesh against the B-rep" in out.stdout
    assert "give --density" in out.stdout  # no material in the file
    mesh = subprocess.run(
        [*run, "--from", "mesh", "--format", "json"], capture_output=True, text=True
    )
    brep = subprocess.run([*run, "--format", "json"], capture_output=True, text=True)
    vm, vb = json.loads(mesh.stdout)["volume"], json.loads(brep.stdout)["volume"]
    assert vb == pytest.approx(PI * 25 * 20 * 1e-9, rel=1e-9)
    assert vm < vb  # the inscribed tessellation
    assert out.stdout.count("\n") > 5 and "Transfer" not in out.stdout + out.stderr


def test_bad_step_input_gets_one_line_and_no_traceback(tmp_path):
    (tmp_path / "empty.step").write_bytes(b"")
    (tmp_path / "junk.step").write_text("ISO-10303-21;\nHEADER;\nnonsense\n")
    open_shell = tmp_path / "sheet.step"
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.gp import gp_Pln

    write_step(
        open_shell,
        [("sheet", BRepBuilderAPI_MakeFace(gp_Pln(), 0, 1, 0, 1).Shape(), None, [(0, 0, 0)])],
    )
    for name, says in (
        ("empty.step", "empty"),
        ("junk.step", "cannot read it as STEP"),
        ("sheet.step", ""),
    ):
        out = subprocess.run(
            [sys.executable, "-m", "massprop", "props", str(tmp_path / name)],
            capture_output=True,
            text=True,
        )
        assert out.returncode == 1, (name, out.stdout)
        assert "Traceback" not in out.stderr and out.stderr.startswith("massprop: error: "), (
            out.stderr
        )
        assert says in out.stderr
        assert out.stdout == ""


def test_without_the_extra_the_message_names_it(tmp_path, monkeypatch):
    import builtins

    from massprop._step import occt

    real = builtins.__import__

    def no_ocp(name, *a, **k):
        if name.startswith("OCP"):
            raise ImportError("no OCP")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", no_ocp)
    with pytest.raises(massprop.MeshFormatError, match=r"massprop\[step\]"):
        occt.require("part.step")
