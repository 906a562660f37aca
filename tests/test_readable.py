"""The figures a person reads (the core's ``record::readable`` table): in report units,
aligned, and the same in the command line's text, its TSV, the Python API and the HTML
report. Each printed figure is converted back to SI and compared with the JSON to the
precision it was printed with."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest
from conftest import box

import massprop

HAMMER = Path(__file__).resolve().parents[1] / "data" / "assemblies" / "hammer.ply"
COLOURS = {"#a0a0a0": "steel", "#c81e0a": "oak", "#141414": "rubber"}
DENSITIES = [flag for name, m in COLOURS.items() for flag in ("--density", f"{name}={m}")]
METRES = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "in": 0.0254, "ft": 0.3048}
KILOGRAMS = {"kg": 1.0, "g": 1e-3, "lb": 0.45359237}
NUMBER = re.compile(r"^-?\d+(\.\d+)?$")


def run(*args: object) -> str:
    r = subprocess.run(
        [sys.executable, "-m", "massprop", *map(str, args)], capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr
    return r.stdout


def si(unit: str) -> float:
    """The SI value of one ``unit`` as the ASCII text writes it: ``g*mm^2``, ``g/mm^3``."""
    if "/" in unit:
        top, bottom = unit.split("/")
        return si(top) / si(bottom)
    out = 1.0
    for factor in unit.split("*"):
        name, _, power = factor.partition("^")
        out *= (METRES.get(name) or KILOGRAMS[name]) ** int(power or 1)
    return out


def rows(text: str) -> list[tuple[str, list[str], float, str]]:
    """Each row of figures of the whole (not the parts' rows, not the lines of text, which
    have a colon): its label, its figures, its power of ten, its unit."""
    out = []
    for line in text.splitlines()[1:]:
        words = line.split()
        if not words or line.lstrip().startswith("'") or ":" in line:
            continue
        first = next((i for i, w in enumerate(words) if NUMBER.match(w)), None)
        if first is None:
            continue
        last = first
        while last < len(words) and NUMBER.match(words[last]):
            last += 1
        rest = words[last:]
        scale = 1.0
        if rest and rest[0].startswith("x1e"):
            scale = 10.0 ** int(rest[0][3:])
            rest = rest[1:]
        out.append((" ".join(words[:first]), words[first:last], scale, " ".join(rest)))
    return out


def half_unit(figure: str) -> float:
    """Half a unit in the last place printed."""
    decimals = len(figure.split(".")[1]) if "." in figure else 0
    return 0.5 * 10.0**-decimals


def assert_close(figure: str, scale: float, unit: str, value: float) -> None:
    """``figure × scale`` in ``unit`` is ``value`` (SI) to half a unit in its last place."""
    shown = float(figure) * scale * si(unit)
    assert abs(shown - value) <= half_unit(figure) * scale * si(unit) * 1.000001, (
        figure,
        unit,
        value,
    )


def assert_printed(text: str, d: dict) -> int:
    """Every figure of the whole in the text is the JSON's, in the units the JSON says
    the text used, to the digits printed; returns how many were compared."""
    L, M = d["report_units"]["length"], d["report_units"]["mass"]
    table = rows(text)
    named = {label: (figs, scale, unit) for label, figs, scale, unit in table if label}
    density = "mean density" if "mean density" in named else "density"
    expected = [
        ("volume", d["volume"], f"{L}^3"),
        ("surface area", d["area"], f"{L}^2"),
        ("mass", d["mass"], M),
        (density, d["density"], f"{M}/{L}^3"),
        ("centre of mass", d["center_of_mass"], L),
        ("principal moments", d["principal_moments"], f"{M}*{L}^2"),
        ("radii of gyration", d["radii_of_gyration"], L),
    ]
    count = 0
    for label, want, unit in expected:
        figures, scale, printed = named[label]
        assert printed.split(" (")[0] == unit, (label, printed)
        for figure, value in zip(figures, np.ravel(want), strict=True):
            assert_close(figure, scale, unit, value)
            count += 1
    # the tensor's three rows (no label) follow its heading, which gives their unit
    tensor = [r for r in table if not r[0]][:3]
    heading = next(line for line in text.splitlines() if "inertia about" in line)
    assert f"{M}*{L}^2" in heading
    scale = 10.0 ** int(heading.split("x1e")[1].split()[0]) if "x1e" in heading else 1.0
    for (_, figures, _, _), want in zip(tensor, d["inertia"], strict=True):
        for figure, value in zip(figures, want, strict=True):
            assert_close(figure, scale, f"{M}*{L}^2", value)
            count += 1
    return count


def test_the_hammer_reads_in_millimetres_and_grams_figure_for_figure():
    text = run("props", HAMMER, "--unit", "mm", *DENSITIES)
    d = json.loads(run("props", HAMMER, "--unit", "mm", *DENSITIES, "--format", "json"))
    # the default report units: the mesh's millimetres, grams below a kilogram
    assert d["report_units"] == {"length": "mm", "mass": "g"}
    assert "shown in mm and g" in text and text.isascii()
    assert assert_printed(text, d) == 4 + 3 + 3 + 3 + 9
    # the parts, one aligned row each: density, volume, mass, centre of mass
    assert "3 part(s): density (g/mm^3), volume (mm^3), mass (g), centre of mass (mm):" in text
    parts = [line.split(")", 1)[1].split() for line in text.splitlines() if line.startswith("  '")]
    for figures, part in zip(parts, d["parts"], strict=True):
        want = [part["density"] / 1e6, part["volume"] * 1e9, part["mass"] * 1e3]
        want += [x * 1e3 for x in part["center_of_mass"]]
        for figure, value in zip(figures, want, strict=True):
            assert abs(float(figure) - value) <= half_unit(figure) * 1.000001, (figure, value)
    # the head is 40 × 10 × 10 mm of steel: 31.4 g, to the digits printed
    assert parts[0][:3] == ["0.00785000", "4000.00", "31.4000"]


def test_a_part_in_inches_in_its_inches_and_in_pounds(tmp_path):
    v, f = box(size=(2.0, 3.0, 4.0))
    path = tmp_path / "block.stl"
    massprop.save(massprop.Mesh(v, f), path)
    flags = ["--unit", "in", "--density", "steel"]
    d = json.loads(run("props", path, *flags, "--format", "json"))
    # 24 in³ of steel weighs 3.088 kg: kilograms, lengths in the file's inches
    assert d["report_units"] == {"length": "in", "mass": "kg"}
    assert_printed(run("props", path, *flags), d)
    text = run("props", path, *flags, "--report-units", "lb,in")
    d["report_units"] = {"length": "in", "mass": "lb"}
    assert_printed(text, d)
    # the closed forms: 24 in³; 7850 kg/m³ is 0.283599 lb/in³, so 6.80638 lb
    volume = next(r for r in rows(text) if r[0] == "volume")
    mass = next(r for r in rows(text) if r[0] == "mass")
    assert (volume[1], mass[1]) == (["24"], ["6.80638"])


def test_text_tsv_api_and_report_show_the_same_figures(tmp_path):
    flags = ["--unit", "mm", *DENSITIES, "--report-units", "mm,g"]
    text = run("props", HAMMER, *flags)
    tsv = run("props", HAMMER, *flags, "--format", "tsv")
    printed = [f for _, figs, _, _ in rows(text) for f in figs]
    cells = [c for line in tsv.splitlines() for c in line.split("\t")[1:-1]]
    # the TSV holds each figure as a number (its power of ten folded in)
    # scalars, centre, tensor, moments, axes, radii
    assert len(printed) == 4 + 3 + 9 + 3 + 9 + 3
    assert [float(c) for c in cells if c][: len(printed)] == [float(f) for f in printed]
    mesh = massprop.load(HAMMER)
    p = massprop.mass_properties(mesh, unit="mm", density=COLOURS, error_bounds=True)
    assert p.to_text(("mm", "g"), ascii=True) == text.split("\n", 1)[1].rstrip("\n")
    assert p.to_tsv("mm,g") == tsv
    unicode = p.to_text("mm,g")
    assert "g·mm²" in unicode and "mm³" in unicode and "−∫xy dm" in unicode
    out = tmp_path / "hammer.html"
    run("report", HAMMER, "-o", out, *flags)

    class Cells(HTMLParser):
        def __init__(self) -> None:
            super().__init__()
            self.numbers: list[str] = []
            self.inside = False

        def handle_starttag(self, tag, attrs):  # type: ignore[no-untyped-def]
            self.inside = tag == "td" and ("class", "num") in attrs

        def handle_data(self, data):  # type: ignore[no-untyped-def]
            if self.inside:
                self.numbers.append(data)
                self.inside = False

    cells_html = Cells()
    cells_html.feed(out.read_text(encoding="utf-8"))
    shown = []
    for line in text.splitlines()[1:]:
        if line.startswith("  '"):
            shown += line.split(")", 1)[1].split()  # a part's figures, after its label
        elif ":" not in line:  # not a heading, a note or a warning
            shown += [f for f in line.split() if NUMBER.match(f)]
    # the report's figures are the text's, in the same order, the parts' included
    assert [c.strip() for c in cells_html.numbers] == shown
    assert len(shown) == 4 + 3 + 9 + 3 + 9 + 3 + 3 * 6


def test_report_units_are_checked_once_and_need_a_unit(tmp_path, cube_stl):
    r = subprocess.run(
        [sys.executable, "-m", "massprop", "props", cube_stl, "--report-units", "mm,furlong"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2 and "'furlong' is not one of them" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    # in mesh units there is nothing to convert: said per file, the others still run
    r = subprocess.run(
        [sys.executable, "-m", "massprop", "props", cube_stl, "--report-units", "mm,g"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 1 and "need the mesh's length unit" in r.stderr, r.stderr
    with pytest.raises(massprop.MassPropError, match="two mass units"):
        massprop.mass_properties(cube_stl, unit="mm").to_text("g,kg")


def test_meaningful_digits_in_report_units_stop_where_they_stop_in_si(tmp_path):
    # --digits: each figure to the place of its uncertainty, converted with the figure,
    # so its last digit stands for the same amount in metres as in millimetres
    mesh = massprop.load(Path(__file__).resolve().parents[1] / "data" / "meshes" / "cow.obj")
    path = tmp_path / "cow.stl"
    massprop.save(mesh, path)
    p = massprop.mass_properties(
        path, unit="mm", density="PLA", error_bounds=True, input_sensitivity=True
    )
    last_place = {}
    for units in ("m,kg", "mm,kg"):
        table = rows("head\n" + p.to_text(units, digits=True, ascii=True))
        # the value of a unit in each figure's last printed place, in SI: the power of
        # ten of its decimals, its block's and its unit's
        last_place[units] = {
            label: [
                round(np.log10(scale * si(unit.split(" (")[0])))
                - (len(f.split(".")[1]) if "." in f else 0)
                for f in figures
            ]
            for label, figures, scale, unit in table
            if label in ("centre of mass", "radii of gyration", "volume", "mass")
        }
    assert len(last_place["mm,kg"]) == 4
    assert last_place["m,kg"] == last_place["mm,kg"]


def test_a_shell_and_a_refused_part_in_the_parts_rows(tmp_path):
    from writers import write_obj_parts

    a, fa = box()
    b, fb = box(size=(2, 2, 2), center=(5, 0, 0))
    path = tmp_path / "two.obj"
    write_obj_parts(path, np.vstack([a, b]), [("left", fa), ("right", fb + 8)])
    flags = ["--unit", "mm", "--mode", "shell", "--thickness", "1", "--density", "steel"]
    text = run("props", path, *flags, "--per-part")
    d = json.loads(run("props", path, *flags, "--per-part", "--format", "json"))
    # a shell's parts: an areal density, in g/mm² (7850 kg/m³ × 1 mm = 0.00785 g/mm²)
    assert "2 part(s): areal density (g/mm^2), volume (mm^3), mass (g)" in text
    left = next(line for line in text.splitlines() if line.startswith("  'left'"))
    figures = left.split(")", 1)[1].split()
    assert float(figures[0]) == pytest.approx(d["parts"][0]["density"] / 1e3, abs=5e-9)
    assert float(figures[2]) == pytest.approx(d["parts"][0]["mass"] * 1e3, rel=1e-5)
    # without a thickness a shell has no volume: not a number, said as such
    shell = ["--unit", "mm", "--mode", "shell", "--areal-density", "2", "--per-part"]
    text = run("props", path, *shell)
    left = next(line for line in text.splitlines() if line.startswith("  'left'"))
    assert left.split(")", 1)[1].split()[1] == "n/a", left
