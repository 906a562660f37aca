"""The examples shipped inside the package (``massprop examples``, ``massprop.example``),
which the README's quickstart runs on, and the one version every front end reports."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import tomllib
from conftest import ROOT

import massprop

# each shipped example is a copy of a file the tests already hold, byte for byte
SOURCES = {
    "rocker-arm.obj": "data/meshes/rocker-arm.obj",
    "suzanne.obj": "data/meshes/suzanne.obj",
    "hammer.ply": "data/assemblies/hammer.ply",
    "urdf_tutorial/urdf/07-physics.urdf": "data/robots/urdf_tutorial/urdf/07-physics.urdf",
    "urdf_tutorial/meshes/l_finger.dae": "data/robots/urdf_tutorial/meshes/l_finger.dae",
    "urdf_tutorial/meshes/l_finger_tip.dae": "data/robots/urdf_tutorial/meshes/l_finger_tip.dae",
    "urdf_tutorial/package.xml": "data/robots/urdf_tutorial/package.xml",
}


def cli(*args, cwd=None):
    r = subprocess.run(
        [sys.executable, "-m", "massprop", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
    )
    assert "Traceback" not in r.stderr
    return r


def test_the_examples_command_copies_every_file_and_refuses_to_overwrite(tmp_path):
    r = cli("examples", tmp_path / "ex")
    assert r.returncode == 0, r.stderr
    written = sorted(
        Path(line).relative_to(tmp_path / "ex").as_posix() for line in r.stdout.split()
    )
    assert written == sorted([*SOURCES, "EXAMPLES.md"])
    for name, source in SOURCES.items():
        assert (tmp_path / "ex" / name).read_bytes() == (ROOT / source).read_bytes(), name
    (tmp_path / "ex" / "hammer.ply").write_bytes(b"mine")
    again = cli("examples", tmp_path / "ex")
    assert again.returncode == 1 and again.stdout == ""
    assert again.stderr.startswith(f"massprop: error: {tmp_path / 'ex'}: already holds EXAMPLES.md")
    assert (tmp_path / "ex" / "hammer.ply").read_bytes() == b"mine"  # nothing overwritten


def test_the_default_folder_is_massprop_examples_and_a_readme_there_is_no_obstacle(tmp_path):
    assert cli("examples", cwd=tmp_path).returncode == 0
    assert (tmp_path / "massprop-examples" / "rocker-arm.obj").is_file()
    # a project folder has a README of its own: the examples' note has another name
    (tmp_path / "here").mkdir()
    (tmp_path / "here" / "README.md").write_text("mine")
    assert cli("examples", ".", cwd=tmp_path / "here").returncode == 0
    assert (tmp_path / "here" / "README.md").read_text() == "mine"


def test_an_example_by_name_is_the_shipped_file():
    # the hammer's three boxes, in mm: 40 × 10 × 10 + 5 × 5 × 40 + 5 × 5 × 20 = 5500 mm³
    p = massprop.mass_properties(massprop.example("hammer.ply"), unit="mm")
    assert p.volume == pytest.approx(5500e-9, rel=1e-14)
    with pytest.raises(FileNotFoundError, match=r"'part\.stl' is not an example .*hammer\.ply"):
        massprop.example("part.stl")


def test_every_function_taking_a_mesh_takes_its_path():
    path = massprop.example("rocker-arm.obj")
    mesh = massprop.load(path)
    assert massprop.moments(str(path), 3, about="centroid") == massprop.moments(
        mesh, 3, about="centroid"
    )
    assert massprop.check(path).ok and not massprop.check(massprop.example("suzanne.obj")).ok


def version() -> str:
    cargo = tomllib.loads((ROOT / "Cargo.toml").read_text(encoding="utf-8"))
    return str(cargo["workspace"]["package"]["version"])


def test_one_version_everywhere():
    v = version()
    assert massprop.__version__ == v
    assert cli("--version").stdout.strip() == f"massprop {v}"
    # the other manifests take it from Cargo.toml (the npm one when it is packed)
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert "version" not in project and project["dynamic"] == ["version"]
    assert "version" not in json.loads((ROOT / "web" / "package.json").read_text())
    for crate in ("massprop", "massprop-py", "massprop-wasm"):
        manifest = (ROOT / "crates" / crate / "Cargo.toml").read_text(encoding="utf-8")
        assert re.search(r"^version\.workspace = true$", manifest, re.M), crate


def test_the_changelog_has_an_entry_for_the_version():
    headings = re.findall(r"^## (\S+)", (ROOT / "CHANGELOG.md").read_text(encoding="utf-8"), re.M)
    assert headings[0] == version()
