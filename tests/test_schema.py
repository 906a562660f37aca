"""The request schema is the core's, once (``massprop::record::request``): the Python
stub, the JavaScript types, the API, the command line and the batch runs all follow it,
and each rule between two keys is refused the same way by each front end."""

from __future__ import annotations

import ast
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import massprop
from massprop import _core

ROOT = Path(__file__).resolve().parents[1]
KEYS = _core.request_keys()
HAMMER = ROOT / "data" / "assemblies" / "hammer.ply"


def stub_request() -> dict[str, str]:
    """The fields of ``_core.pyi``'s ``_Request`` with their annotations."""
    tree = ast.parse((ROOT / "python" / "massprop" / "_core.pyi").read_text())
    cls = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "_Request")
    return {
        n.target.id: ast.unparse(n.annotation)
        for n in cls.body
        if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)
    }


def test_the_python_stub_states_every_key_with_the_cores_type():
    want = {k["python"]: f"{k['python_type']} | None" for k in KEYS if k["python"]}
    assert stub_request() == want
    # and in the core's order, so a reader finds them as the core lists them
    assert list(stub_request()) == [k["python"] for k in KEYS if k["python"]]


def test_every_entry_point_takes_the_stubs_request():
    tree = ast.parse((ROOT / "python" / "massprop" / "_core.pyi").read_text())
    funcs = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    for name in ("compute", "compute_file", "parts", "validate_request"):
        kwarg = funcs[name].args.kwarg
        assert kwarg is not None and ast.unparse(kwarg.annotation) == "Unpack[_Request]", name


def test_the_javascript_types_state_every_key_with_the_cores_type():
    text = (ROOT / "web" / "massprop.d.mts").read_text()
    body = re.search(r"export interface Request \{(.*?)\n\}", text, re.S)
    assert body is not None
    fields = dict(re.findall(r"^\s+(\w+)\?: (.+);$", body.group(1), re.M))
    want = {k["javascript"]: k["javascript_type"] for k in KEYS if k["javascript"]}
    assert fields == want


def test_the_request_keys_are_spelled_per_language():
    for k in KEYS:
        if k["python"]:
            assert re.fullmatch(r"[a-z]+(_[a-z]+)*", k["python"]), k
        if k["javascript"]:
            assert re.fullmatch(r"[a-z]+([A-Z][a-z]+)*", k["javascript"]), k
        assert k["doc"], k


CUBE = (
    np.array([[x, y, z] for x in (0.0, 1.0) for y in (0.0, 1.0) for z in (0.0, 1.0)]),
    np.array(
        [
            [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
            [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3],
        ]
    ),
)  # fmt: skip


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (
            {"mass": 2.0, "density": "steel"},
            "mass sets the density: give mass or density, not both",
        ),
        ({"mass": 2.0, "density": 7.0}, "give mass or density, not both"),
        ({"mass": 2.0, "parts": True}, "mass sets one body's mass; it cannot go with parts"),
        ({"default": 2.0}, "default is the density of the parts a density per part does not name"),
        ({"weld_tolerance": "x"}, 'weld_tolerance must be a number, got "x"'),
        ({"unit": "furlong"}, "furlong"),
    ],
)
def test_a_rule_is_the_cores_in_the_api(options, message):
    with pytest.raises(massprop.MassPropError, match=re.escape(message)):
        massprop.mass_properties(CUBE, **options)


def test_a_mass_with_a_density_gives_the_mass_alone():
    # the same body as the mass alone gives: the rule refuses only the ambiguity
    p = massprop.mass_properties(CUBE, mass=2.0)
    assert p.mass == 2.0 and p.density == 2.0


def test_a_mass_for_the_whole_is_refused_part_by_part():
    mesh = massprop.load(HAMMER)
    with pytest.raises(massprop.MassPropError, match="cannot go with parts"):
        massprop.mass_properties_per_part(mesh, mass=2.0)


def test_an_unknown_keyword_is_a_type_error():
    with pytest.raises(TypeError, match="unexpected keyword argument 'colour'"):
        _core.compute(*CUBE, colour="red")


def test_numpy_numbers_are_numbers():
    p = massprop.mass_properties(CUBE, density=np.float32(2.0), weld_tolerance=np.float64(0))
    assert p.mass == 2.0
    m = massprop.moments(CUBE, np.int64(2))
    assert m[(0, 0, 0)] == 1.0


def cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "massprop", *args], capture_output=True, text=True, check=False
    )


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (
            ["--mass", "2", "--density", "steel"],
            "--mass sets the density: give --mass or --density, not both",
        ),
        (
            ["--mass", "2", "--per-part"],
            "--mass sets one body's mass; it cannot go with --per-part",
        ),
        (["--mass", "2", "--density", "head=steel"], "give a mass per part (--mass NAME=KG)"),
        (["--density", "unobtainium"], "unobtainium"),
        (["--unit", "furlong"], "furlong"),
    ],
)
def test_a_rule_is_the_cores_on_the_command_line_with_the_flags_names(flags, message):
    r = cli("props", str(HAMMER), *flags)
    assert r.returncode == 2, r
    assert message in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert r.stdout == ""


def test_the_command_line_request_reaches_the_core_whole():
    # --per-part travels in the request (the core lists the parts), densities by name too
    r = cli(
        "props", str(HAMMER), "--unit", "mm", "--density", "#a0a0a0=steel", "--density", "1000",
        "--format", "json",
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    densities = {p["name"]: p["density"] for p in doc["parts"]}
    # the named part has its material, the others the default (--density without a name)
    steel = _core.material_density("steel")
    assert densities == {"#a0a0a0": steel, "#c81e0a": 1000.0, "#141414": 1000.0}


def test_a_parts_record_is_the_same_from_the_whole_and_on_its_own():
    # one definition of a part's record (massprop::record::result::part)
    mesh = massprop.load(HAMMER)
    whole = massprop.mass_properties(mesh, unit="mm", density={"#a0a0a0": "steel"}, default=1000.0)
    listed = whole.to_dict()["parts"]
    assert [p.to_dict() for p in whole.parts] == listed
    alone = massprop.mass_properties_per_part(mesh, unit="mm", density="steel")
    assert [list(p.to_dict())[-6:] for p in alone] == [
        ["name", "faces", "closed", "bounds", "material", "overlaps"]
    ] * len(alone)


def test_the_javascript_types_state_every_field_of_a_check():
    # the record is the core's; the types say every field of it
    text = (ROOT / "web" / "massprop.d.mts").read_text()
    body = re.search(r"export interface CheckReport \{(.*?)\n\}", text, re.S)
    assert body is not None
    fields = re.findall(r"^\s+(\w+)\??: ", body.group(1), re.M)
    assert sorted(fields) == sorted(massprop.check(CUBE).to_dict())
