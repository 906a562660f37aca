"""The seam's promises, measured: one call into the core per user call, the mesh
validated once, and no import circle among the package's modules."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest
from conftest import MESHES, box

import massprop
from massprop import _core
from massprop.cli import main

PACKAGE = Path(massprop.__file__).resolve().parent


def counted(work):
    """(crossings, validations) that ``work()`` makes."""
    c0, v0 = _core._counters()
    work()
    c1, v1 = _core._counters()
    return c1 - c0, v1 - v0


@pytest.fixture(scope="module")
def part():
    mesh = massprop.load(MESHES / "fandisk.obj")
    return mesh, massprop.mass_properties(mesh, unit="mm", mass=2.0)


def test_loading_is_one_crossing_and_no_second_validation():
    assert counted(lambda: massprop.load(MESHES / "fandisk.obj")) == (1, 0)
    # a path: read and computed in the core, one crossing, validated once
    path = MESHES / "fandisk.obj"
    assert counted(lambda: massprop.mass_properties(path, unit="mm")) == (1, 1)


def test_each_user_call_is_one_crossing_and_one_validation(part):
    mesh, p = part
    assert counted(lambda: massprop.mass_properties(mesh, unit="mm", mass=2.0)) == (1, 1)
    assert counted(lambda: massprop.mass_properties(mesh, mode="shell", thickness=1.0)) == (1, 1)
    assert counted(lambda: massprop.check(mesh)) == (1, 1)
    assert counted(lambda: massprop.moments(mesh, 4, about="centroid")) == (1, 1)
    assert counted(lambda: massprop.mass_properties(mesh, close_holes=True, hull=True)) == (1, 1)


def test_results_derive_in_one_crossing_without_the_mesh(part):
    _, p = part
    assert counted(lambda: p.with_density(3.0)) == (1, 0)
    assert counted(lambda: p.with_mass(1.0)) == (1, 0)
    assert counted(lambda: p + p) == (1, 0)
    assert counted(lambda: p.inertia_at([0.0, 0.0, 0.0])) == (1, 0)
    assert counted(lambda: massprop.equivalent_box(p, match="mass")) == (1, 0)
    # reading a result's attributes is not a call into the core
    assert counted(lambda: (p.inertia, p.mass, p.principal_axes, p.check, p.to_dict())) == (0, 0)


def test_a_refusal_is_one_crossing_and_carries_its_report():
    v, f = box()
    c0, _ = _core._counters()
    with pytest.raises(massprop.MeshError) as err:
        massprop.mass_properties((v, f[1:]))
    assert _core._counters()[0] - c0 == 1
    assert err.value.report.boundary_edges == 3 and not err.value.report.ok
    assert err.value.remedies == ["close_holes", "shell", "hull"]
    assert "close_holes / --close-holes" in str(err.value)
    with pytest.raises(massprop.MassPropError) as bad:
        massprop.mass_properties((v, f), density=-1.0)
    assert not isinstance(bad.value, massprop.MeshError)


def test_the_command_line_checks_flags_once_then_reads_and_computes_once_per_file(capsys):
    path = str(MESHES / "fandisk.obj")
    args = ["props", path, path, "--unit", "mm", "--mass", "2", "--format", "json"]
    # the flags once, then each file read and computed in one crossing (no arrays)
    assert counted(lambda: main(args)) == (1 + 2, 2)
    capsys.readouterr()


def _imports(path: Path, module: str) -> set[str]:
    """The package modules ``module`` imports at run time (``TYPE_CHECKING`` blocks
    excluded), wherever in the file the import statement is."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    skip: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skip.update(id(n) for n in ast.walk(node))
    is_package = path.name == "__init__.py"
    here = module.split(".") if is_package else module.split(".")[:-1]
    out: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.ImportFrom) and node.level > 0:
            base = here[: len(here) - node.level + 1]
            target = ".".join(base + ([node.module] if node.module else []))
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                out.add(sub if _module_path(sub) is not None else target)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.startswith("massprop"))
    return {m for m in out if _module_path(m) is not None and m != module}


def _module_path(module: str) -> Path | None:
    rel = Path(*module.split(".")[1:])
    # the compiled core is known by its stub
    candidates = (PACKAGE / rel / "__init__.py", (PACKAGE / rel).with_suffix(".py"))
    for p in (*candidates, (PACKAGE / rel).with_suffix(".pyi")):
        if p.is_file():
            return p
    return None


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """A cycle of the directed graph, as the path that closes it, or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        stack.append(m)
        for n in sorted(graph.get(m, ())):
            if state.get(n) == 1:
                return stack[stack.index(n) :] + [n]
            if n not in state and (found := visit(n)):
                return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state and (found := visit(m)):
            return found
    return None


def _graph() -> dict[str, set[str]]:
    modules = {}
    for p in PACKAGE.rglob("*.py"):
        rel = p.relative_to(PACKAGE).with_suffix("")
        parts = [x for x in rel.parts if x != "__init__"]
        modules[".".join(["massprop", *parts])] = p
    return {m: _imports(p, m) for m, p in modules.items()}


def test_no_import_circles_in_the_package():
    # the finder must find a circle where there is one, or the check below cannot fail
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b", "c"}, "b": {"c"}, "c": set()}) is None
    graph = _graph()
    # the scan sees the imports that matter, lazy ones included
    assert graph["massprop._result"] >= {
        "massprop._export.robot",
        "massprop._pictures.picture",
        "massprop._core",
    }
    assert "massprop._pictures.report" in graph["massprop.cli.picture"]
    cycle = find_cycle(graph)
    assert cycle is None, "import circle: " + " -> ".join(cycle or [])


def test_the_stated_rules_of_the_layout_hold():
    graph = _graph()
    # ARCHITECTURE.md: the exporters take any result and never import the result class
    # or the API (the result class imports them, for its to_urdf and plot methods)
    exporters = [m for m in graph if m.startswith(("massprop._export", "massprop._pictures"))]
    assert {"massprop._export.robot", "massprop._export.mesh", "massprop._pictures.render"} <= set(
        exporters
    )
    for exporter in exporters:
        if exporter == "massprop._pictures.report":
            continue  # the report computes what it shows: it is a front end, as cli/ is
        assert not {"massprop._props", "massprop._result"} & graph[exporter], exporter
    # inner modules import each other, never the package's façade
    for module, imports in graph.items():
        assert "massprop" not in imports, f"{module} imports the façade"
    # the robot tooling and the batch runner stand beside the API, not under it
    for module, imports in graph.items():
        if module.startswith("massprop._robot"):
            assert not {"massprop._batch", "massprop._batch.records"} & imports, module


def test_batch_columns_are_read_from_the_result_records(part):
    # the record is a published schema, listed once in the core (record::flat) and read
    # from the result's records by their keys: a renamed field of a result would leave
    # its column empty, so every column of a full result is filled here, with the value
    # of the attribute it names
    mesh, _ = part
    # as the batch computes it: with the error bounds, whose columns are checked too
    p = massprop.mass_properties(mesh, unit="mm", mass=2.0, error_bounds=True)
    m = massprop._core.compute(mesh.vertices, mesh.faces, properties=False, order=2)[1]
    record = massprop._core.batch_fields(p, p.check, m)
    names = [name for name, _ in massprop._batch.columns(2)]
    assert list(record) == [n for n in names if n in record]
    # the runner's own columns; "parts" is filled for assemblies only
    assert set(names) - set(record) == {"file", "size", "mtime", "error", "parts"}
    empty = [name for name, value in record.items() if value is None]
    assert empty == [], empty
    for name in ("watertight", "boundary_edges", "components", "unbalanced_edges"):
        assert record[name] == getattr(p.check, name)
    assert record["check_ok"] is True and record["status"] == "ok"
    assert [record[f"com_{a}"] for a in "xyz"] == list(p.center_of_mass)
    assert record["iyz"] == p.inertia[1, 2] and record["izz"] == p.inertia[2, 2]
    assert [record[f"axis_3_{a}"] for a in "xyz"] == list(p.principal_axes[:, 2])
    assert record["radius_2"] == p.radii_of_gyration[1]
    assert record["ixy_error_bound"] == p.error_bounds.inertia[0, 1]
    assert record["axis_1_error_bound"] == p.error_bounds.principal_axes[0]
    assert record["m_2_0_0"] == m.to_dict()[(2, 0, 0)]
    types = dict(massprop._batch.columns(2))
    kinds = {"float": float, "int": int, "bool": bool, "str": str, "list": list}
    for name, value in record.items():
        assert isinstance(value, kinds[types[name]]), (name, value)


def test_printing_the_numbers_of_a_file_imports_no_numpy():
    # `massprop props FILE` reads and computes in the core and prints plain numbers:
    # starting it costs no numpy import (measured by `make bench`)
    import subprocess
    import sys

    path = str(MESHES / "rocker-arm.obj")
    code = (
        "import sys\n"
        "from massprop.cli import main\n"
        f"for fmt in ('text', 'json'):\n"
        f"    assert main(['props', {path!r}, '--format', fmt]) == 0\n"
        "assert 'numpy' not in sys.modules, 'numpy was imported'\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert '"center_of_mass"' in r.stdout and "principal moments" in r.stdout


def test_every_public_name_resolves_and_is_listed():
    # the package imports its names on first use, from the one list in __init__.pyi:
    # every name there resolves, and `__all__` and the lazy table are that list
    import subprocess
    import sys

    code = (
        "import massprop\n"
        "missing = [n for n in massprop.__all__ if getattr(massprop, n, None) is None]\n"
        "assert not missing, missing\n"
        "assert set(massprop._WHERE) == set(massprop.__all__)\n"
        "assert {'Mesh', 'mass_properties', 'MassPropError', 'batch'} <= set(massprop.__all__)\n"
        "assert set(massprop.__all__) <= set(dir(massprop))\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


PLATFORM_MATH = re.compile(
    r"\.(sin|cos|tan|asin|acos|atan|atan2|sin_cos|exp|exp2|ln|log10|log2|powf|hypot|cbrt)\("
)


def platform_math_calls(source: str) -> list[str]:
    """The lines of Rust code (tests and comments left out) that call the platform's
    transcendental functions."""
    code = source.split("#[cfg(test)]", 1)[0]
    return [
        line.strip()
        for line in code.splitlines()
        if not line.lstrip().startswith("//") and PLATFORM_MATH.search(line)
    ]


def test_the_core_takes_its_transcendental_functions_from_libm():
    # glibc's and a browser's atan2 and pow differ in the last bit: the Python package
    # and the WebAssembly page give the same bits only if both use the libm crate's
    core = Path(__file__).resolve().parents[1] / "crates" / "massprop" / "src"
    found = {
        str(p.relative_to(core)): calls
        for p in sorted(core.rglob("*.rs"))
        if (calls := platform_math_calls(p.read_text(encoding="utf-8")))
    }
    assert found == {}
    assert platform_math_calls("let a = y.atan2(x);\n#[cfg(test)]\nlet b = t.sin();") == [
        "let a = y.atan2(x);"
    ]
