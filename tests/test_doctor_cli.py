"""The doctor's command line: bad input and usage, the JSON keys, and hostile model
files that must never crash it."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys

import pytest
from doctoring import OMX, R2D2, SDF, doctor, edit, links

from massprop.cli import main

pytestmark = pytest.mark.integration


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
    # an Euler sequence MuJoCo would refuse: named, not a traceback
    seq = tmp_path / "seq.xml"
    seq.write_text(
        '<mujoco><compiler eulerseq="xy"/><worldbody><body euler="0 0 0">'
        '<inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/></body></worldbody></mujoco>'
    )
    r = run("doctor", seq)
    assert r.returncode == 1 and "<compiler eulerseq='xy'>: expected three of x, y, z" in r.stderr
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
