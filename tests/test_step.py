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

from step_files import box, box_with_hole, cone, cylinder, sphere, torus, write_step  # noqa: E402

import massprop  # noqa: E402
from massprop._step.compare import mesh_against_brep, validation  # noqa: E402
from massprop._step.model import read_step  # noqa: E402
from massprop.cli import main  # noqa: E402

pytestmark = pytest.mark.integration
DATA = os.path.join(os.path.dirname(__file__), "data", "step")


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
    ideas = read_step(os.path.join(DATA, "cax-if-dm1-id-214.step"))  # I-DEAS, inches
    # the instances' own names, distinct in the file, name the repeated bolts and nuts
    assert [s.name for s in ideas.solids] == [
        "l-bracket", "bolt_3", "bolt_4", "bolt_5", "nut_6", "nut_7", "nut_8"
    ]  # fmt: skip
    rows = validation(ideas)
    # I-DEAS integrates to about 1e-5: within the tolerance, and not to OCCT's digits
    worst = max(max(x for x in r["difference"].values() if x is not None) for r in rows)
    assert all(r["ok"] for r in rows) and 1e-7 < worst < 1e-4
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
        ("sheet.step", "boundary edges"),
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


def test_a_step_file_past_the_memory_budget_is_refused_before_it_is_read(tmp_path):
    huge = tmp_path / "huge.step"
    with open(huge, "wb") as fh:
        fh.truncate(2 << 30)  # 2 GiB, sparse: refused on its size alone
    out = subprocess.run(
        [sys.executable, "-m", "massprop", "props", str(huge)], capture_output=True, text=True
    )
    assert out.returncode == 1 and out.stdout == ""
    assert "Traceback" not in out.stderr
    assert "past the budget of 4.0 GiB" in out.stderr, out.stderr
    assert "MASSPROP_MAX_MEMORY" in out.stderr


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


def _filled_inertial(urdf, *flags):
    import xml.etree.ElementTree as ET

    out = subprocess.run(
        [sys.executable, "-m", "massprop", "fill", str(urdf), "--density", "7850", *flags],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    inertial = ET.fromstring(out.stdout).find("link[@name='l']/inertial")
    mass = float(inertial.find("mass").get("value"))
    izz = float(inertial.find("inertia").get("izz"))
    z = float(inertial.find("origin").get("xyz").split()[2])
    return mass, izz, z


def test_a_robot_link_whose_mesh_is_a_step_file_gets_the_breps_inertial(tmp_path):
    write_step(tmp_path / "shaft.step", [("shaft", cylinder(5.0, 20.0), None, [(0, 0, 0)])])
    urdf = tmp_path / "r.urdf"
    urdf.write_text(
        '<robot name="r"><link name="base"/><joint name="j" type="revolute">'
        '<parent link="base"/><child link="l"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        '<link name="l"><collision><geometry><mesh filename="shaft.step" scale="2 2 2"/>'
        "</geometry></collision></link></robot>"
    )
    # millimetres to metres, then the URDF's scale of 2: r = 10 mm, h = 40 mm
    m = 7850 * PI * 0.01**2 * 0.04
    mass, izz, z = _filled_inertial(urdf)
    assert mass == pytest.approx(m, rel=1e-9)
    assert izz == pytest.approx(0.5 * m * 0.01**2, rel=1e-9)
    assert z == pytest.approx(0.02, rel=1e-9)
    mesh_mass, _, _ = _filled_inertial(urdf, "--step-from", "mesh")
    assert 0 < m - mesh_mass < 1e-2 * m  # the inscribed tessellation, a little less


def test_props_urdf_of_a_step_file_writes_the_chosen_sources_inertial(tmp_path):
    import xml.etree.ElementTree as ET

    path = write_step(tmp_path / "c.step", [("can", cylinder(5.0, 20.0), None, [(0, 0, 0)])])
    out = subprocess.run(
        [sys.executable, "-m", "massprop", "props", path, "--format", "urdf", "--density", "1000"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    mass = float(ET.fromstring(out.stdout).find(".//mass").get("value"))
    assert mass == pytest.approx(1000 * PI * 25 * 20 * 1e-9, rel=1e-9)


def test_turned_instances_of_one_product_carry_its_moments_turned(tmp_path):
    # one 10 × 20 × 30 box, placed as is and turned 90° about z then moved
    turned = ((100.0, 0.0, 0.0), 90.0)
    path = write_step(tmp_path / "boxes.step", [("b", box(10, 20, 30), None, [(0, 0, 0), turned])])
    p = massprop.mass_properties(path, parts=True)
    first, second = (q.properties for q in p.parts)
    m = 6000 * 1e-9  # kg at 1 kg/m³
    ixx, iyy = m * (20**2 + 30**2) / 12 * 1e-6, m * (10**2 + 30**2) / 12 * 1e-6
    assert first.inertia[0, 0] == pytest.approx(ixx, rel=1e-9)
    # turned by 90° about z: the x and y moments swap; (5, 10) goes to (-10, 5) + (100, 0)
    assert second.inertia[0, 0] == pytest.approx(iyy, rel=1e-9)
    assert second.inertia[1, 1] == pytest.approx(ixx, rel=1e-9)
    assert np.allclose(second.center_of_mass, [0.090, 0.005, 0.015], rtol=0, atol=1e-12)
    # its mesh is the prototype's moved the same way
    v = read_step(path).vertices[read_step(path).faces[read_step(path).solids[1].faces]]
    assert v[..., 0].min() == pytest.approx(80.0) and v[..., 1].max() == pytest.approx(10.0)


def test_an_instance_turned_about_a_tilted_axis_has_its_moments_turned_right(tmp_path):
    # 35° about (1, 2, 3): R S Rᵀ and Rᵀ S R differ here; a box's tessellation is exact,
    # so each instance's B-rep figures must be its mesh's
    turned = ((5.0, -3.0, 8.0), 35.0, (1.0, 2.0, 3.0))
    path = write_step(tmp_path / "t.step", [("b", box(10, 20, 30), None, [(0, 0, 0), turned])])
    brep = massprop.mass_properties(read_step(path), parts=True)
    mesh = massprop.mass_properties(read_step(path, source="mesh"), parts=True)
    for b, m in zip(brep.parts, mesh.parts, strict=True):
        scale = float(np.max(np.abs(m.properties.inertia)))
        assert np.allclose(b.properties.inertia, m.properties.inertia, atol=1e-12 * scale)
        assert np.allclose(b.properties.center_of_mass, m.properties.center_of_mass, atol=1e-15)
    assert abs(mesh.parts[1].properties.inertia[0, 1]) > 1e-3 * scale  # turned: products


def test_products_of_inertia_of_the_brep_carry_massprops_sign(tmp_path):
    # a box turned 30° about z and 20° about x inside its own product: OpenCASCADE's
    # matrix of inertia has products there; a box's tessellation is exact, so the mesh
    # (Ixy = −∫ x y dm, massprop's convention) must give the same tensor to rounding
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt, gp_Trsf, gp_Vec

    t, u = gp_Trsf(), gp_Trsf()
    t.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), math.radians(30))
    u.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), math.radians(20))
    t.Multiply(u)
    t.SetTranslationPart(gp_Vec(3.0, -7.0, 11.0))
    shape = BRepBuilderAPI_Transform(box(10, 20, 30), t, True).Shape()
    path = write_step(tmp_path / "tilted.step", [("b", shape, None, [(0, 0, 0)])])
    brep = massprop.mass_properties(read_step(path))
    mesh = massprop.mass_properties(read_step(path, source="mesh"))
    scale = float(np.max(np.abs(mesh.inertia)))
    assert abs(mesh.inertia[0, 1]) > 0.1 * scale  # products there are
    assert np.allclose(brep.inertia, mesh.inertia, rtol=0, atol=1e-9 * scale)
    assert np.allclose(brep.center_of_mass, mesh.center_of_mass, rtol=0, atol=1e-12)


def test_a_solid_written_inside_out_is_turned_outward_by_the_reader(tmp_path):
    # every face of a box flipped in the file's text (ADVANCED_FACE same_sense .F.):
    # OpenCASCADE's reader orients the shell, so both sources see the box; a B-rep whose
    # volume stays negative is refused by the core (tests/integration/given.rs)
    import re

    path = write_step(tmp_path / "box.step", [("b", box(10, 20, 30), None, [(0, 0, 0)])])
    text = open(path, encoding="latin-1").read()

    def turn(m: re.Match[str]) -> str:
        return m.group(1) + (".F.)" if m.group(2) == "T" else ".T.)")

    flipped, n = re.subn(r"(ADVANCED_FACE\([^;]*?,)\.([TF])\.\)", turn, text, flags=re.S)
    assert n == 6
    inside_out = tmp_path / "inside-out.step"
    inside_out.write_text(flipped, encoding="latin-1")
    for source in ("brep", "mesh"):
        p = massprop.mass_properties(read_step(inside_out, source=source))
        assert p.volume == pytest.approx(6000e-9, rel=1e-12)


def test_a_real_exports_material_and_its_untriangulated_face(capsys):
    # Fusion 360's part of steel (7850 kg/m³ in the file), one cone face of which
    # OpenCASCADE's mesher leaves untriangulated
    path = os.path.join(DATA, "fusion-conical-surface.step")
    model = read_step(path)
    (solid,) = model.solids
    assert solid.material == "Steel" and solid.density == pytest.approx(7850.0, rel=1e-12)
    assert solid.unmeshed == 1
    p = massprop.mass_properties(path)  # the B-rep's, the mesh's hole closed
    assert p.mass == pytest.approx(7850 * solid.brep.volume * 1e-9, rel=1e-12)
    with pytest.raises(massprop.MeshError, match="boundary"):
        massprop.mass_properties(read_step(path, source="mesh"))
    assert main(["props", path]) == 0
    out = capsys.readouterr().out
    assert "density 7850 kg/m^3 from the file's material 'Steel'" in out
    assert "left 1 face(s) untriangulated" in out


def test_names_made_distinct_never_collide():
    from massprop._step.tree import Solid, _distinct

    solids = [Solid(n, "", None, None, None, "") for n in ["bolt", "bolt", "bolt (2)", "bolt"]]
    _distinct(solids)
    names = [s.name for s in solids]
    assert len(set(names)) == 4 and names[0] == "bolt" and names[2] == "bolt (2)"


def test_the_hull_of_a_step_file_is_the_meshes_and_says_so(tmp_path):
    path = write_step(tmp_path / "c.step", [("can", cylinder(5.0, 20.0), None, [(0, 0, 0)])])
    out = subprocess.run(
        [sys.executable, "-m", "massprop", "props", path, "--hull"], capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr
    assert "the figures are the mesh's (--from brep (the hull and shells are the mesh's))" in (
        out.stdout
    )
    bad = subprocess.run(
        [sys.executable, "-m", "massprop", "props", path, "--deflection", "0"],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and "not a positive number" in bad.stderr
    assert "Traceback" not in bad.stderr


def test_batch_reads_step_files_given_as_file_urls(tmp_path):
    path = write_step(tmp_path / "c.step", [("can", cylinder(5.0, 20.0), None, [(0, 0, 0)])])
    out = tmp_path / "out.jsonl"
    code = subprocess.run(
        [sys.executable, "-m", "massprop", "batch", f"file://{path}", "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert code.returncode == 0, code.stderr
    (rec,) = [json.loads(line) for line in out.read_text().splitlines()]
    assert rec["volume"] == pytest.approx(PI * 25 * 20 * 1e-9, rel=1e-9)
    assert any("are the B-rep's" in w for w in rec["warnings"])


def test_opencascades_process_wide_unit_does_not_change_the_figures(tmp_path):
    # another OCP user in the process may set xstep.cascade.unit to metres: the
    # document's own unit (millimetres) still governs
    path = write_step(tmp_path / "c.step", [("can", cylinder(5.0, 20.0), None, [(0, 0, 0)])])
    script = (
        "from OCP.Interface import Interface_Static\n"
        "Interface_Static.SetCVal_s('xstep.cascade.unit', 'M')\n"
        "import massprop, sys\n"
        "print(massprop.mass_properties(sys.argv[1]).volume)\n"
    )
    out = subprocess.run([sys.executable, "-c", script, path], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert float(out.stdout) == pytest.approx(PI * 25 * 20 * 1e-9, rel=1e-9)


def test_a_cracked_tessellation_is_made_again_coarser_until_it_closes(tmp_path, monkeypatch):
    # OpenCASCADE's mesher leaves cracks in some real parts at fine deflections (Prusa's
    # Inventor exports in the sweep of docs/step.md): here a mesh with a face taken out
    # stands for it at the two finest deflections
    from massprop._step import solid

    real = solid.tessellate
    asked = []

    def cracked_when_fine(shape, deflection, angular):
        v, f, unmeshed = real(shape, deflection, angular)
        asked.append(deflection)
        return (v, f[:-1], unmeshed) if len(asked) <= 2 else (v, f, unmeshed)

    monkeypatch.setattr(solid, "tessellate", cracked_when_fine)
    path = write_step(tmp_path / "ball.step", [("ball", sphere(10.0), None, [(0, 0, 0)])])
    model = read_step(path)
    (s,) = model.solids
    assert len(asked) == 3 and asked[2] == pytest.approx(5 * asked[0])
    assert s.deflection == pytest.approx(asked[2]) and not s.cracked
    assert massprop.check(model).ok
    from massprop._step.compare import text

    assert "tessellated at deflection 0.0005 of its size" in text(model, {})


def test_a_density_read_outside_any_solids_range_is_not_used():
    from massprop._step.model import _plausible

    assert _plausible(7.85e-3) == pytest.approx(7850.0)  # steel, g/mm³ as OCCT keeps it
    assert _plausible(1.0) is None  # an Inventor export's 1 g/cm³, read unconverted
    assert _plausible(None) is None


def test_an_assembly_whose_parts_are_in_missing_files_names_them():
    # CATIA V5's CAx-IF s1 foot: its two parts are separate files, not beside it here
    path = os.path.join(DATA, "cax-if-s1-foot-assembly.step")
    with pytest.raises(massprop.MeshFormatError) as err:
        read_step(path)
    assert "an assembly whose parts are in other files, not found beside it" in str(err.value)
    assert "FOOT_FRONT_000.stp, FOOT_BACK_000.stp" in str(err.value)
