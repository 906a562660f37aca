"""STEP files: the time of the B-rep's and of the mesh's mass properties on real STEP
parts (tests/data/step), beside OpenCASCADE alone (its reader and BRepGProp, what a user
of OCP writes) and trimesh's STEP path (cascadio), in the same run; then the
convergence of the tessellation's volume to the B-rep's with the deflection, on solids
with closed forms. Run by `make bench`; prints two tables (docs/step.md shows them)."""

from __future__ import annotations

import math
import os
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests"))

from step_files import box_with_hole, sphere, torus, write_step  # noqa: E402

import massprop  # noqa: E402
from massprop._step import model as step_model  # noqa: E402
from massprop._step.compare import mesh_against_brep  # noqa: E402

REPEATS = 5


def best(fn) -> float:
    """The fastest of REPEATS runs, seconds."""
    times = []
    for _ in range(REPEATS):
        step_model._LAST.clear()  # no cached read
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def occt_alone(path: str) -> None:
    """OpenCASCADE's reader and BRepGProp over every solid, as an OCP user writes it."""
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps
    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer

    from massprop._step.occt import quiet

    r = STEPControl_Reader()
    with quiet():
        r.ReadFile(path)
        r.TransferRoots()
    it = TopExp_Explorer(r.OneShape(), TopAbs_SOLID)
    while it.More():
        p = GProp_GProps()
        BRepGProp.VolumeProperties_s(it.Current(), p, 1e-9)
        it.Next()


def trimesh_step(path: str) -> float:
    """trimesh's volume of the file (mm³; cascadio's meshes are in metres), every
    placed geometry of its scene."""
    import trimesh

    scene = trimesh.load(path)
    total = 0.0
    for node in scene.graph.nodes_geometry:
        _, name = scene.graph[node]
        total += scene.geometry[name].mass_properties.volume
    return total * 1e9


def against(t: float, reference: float) -> str:
    """A time and its ratio to OpenCASCADE alone."""
    return f"{1e3 * t:.0f} ms ({t / reference:.2f}×)"


def massprop_time(path: str, source: str, reference: float) -> str:
    """massprop's time from reading to the result, or why it refuses the file."""
    try:
        t = best(lambda: massprop.mass_properties(step_model.read_step(path, source=source)))
    except massprop.MassPropError as err:
        return f"refused ({str(err).split(': ', 1)[-1][:40]}...)"
    return against(t, reference)


def trimesh_time(path: str) -> str:
    """trimesh's time through cascadio, and how far its volume is from the B-rep's."""
    brep = sum(s.brep.volume for s in step_model.read_step(path).solids)
    off = abs(trimesh_step(path) - brep) / brep
    return f"{1e3 * best(lambda: trimesh_step(path)):.0f} ms (volume {off:.1e} off)"


def timing_table() -> list[str]:
    try:
        import cascadio  # noqa: F401

        have_trimesh = True
    except ImportError:
        have_trimesh = False
    rows = [
        "| file | solids | triangles | OCCT alone (read + BRepGProp) | massprop --from brep | "
        "massprop --from mesh | trimesh (cascadio) |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    folder = os.path.join(ROOT, "tests", "data", "step")
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".step"):
            continue
        path = os.path.join(folder, name)
        try:
            model = step_model.read_step(path)
        except massprop.MassPropError as err:
            # the sample also holds files refused on purpose (an assembly of other files)
            rows.append(f"| {name} | refused: {str(err).split(': ', 2)[-1][:70]} | | | | | |")
            continue
        t_occt = best(lambda: occt_alone(path))  # noqa: B023 - called in the iteration
        rows.append(
            f"| {name} | {len(model.solids)} | {len(model.faces)} | {1e3 * t_occt:.0f} ms | "
            f"{massprop_time(path, 'brep', t_occt)} | {massprop_time(path, 'mesh', t_occt)} | "
            f"{trimesh_time(path) if have_trimesh else 'not installed'} |"
        )
    return rows


def convergence_table(folder: str) -> list[str]:
    """The tessellation's volume against the B-rep's (and the B-rep's against the closed
    form) as the linear deflection shrinks, the angular one left loose (1 rad)."""
    pi = math.pi
    solids = {
        "sphere r 10": (sphere(10.0), 4 / 3 * pi * 1e3),
        "torus 20 × 5": (torus(20.0, 5.0), 2 * pi**2 * 20 * 25),
        "box with a hole": (box_with_hole(40.0, 30.0, 10.0, 5.0), 12000 - pi * 250),
    }
    deflections = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4)
    rows = [
        "| solid | B-rep vs closed form | "
        + " | ".join(f"mesh vs B-rep at {d:g}" for d in deflections)
        + " |",
        "| --- | ---: | " + " | ".join("---:" for _ in deflections) + " |",
    ]
    for name, (shape, exact) in solids.items():
        path = write_step(os.path.join(folder, "s.step"), [(name, shape, None, [(0, 0, 0)])])
        step_model._LAST.clear()
        brep = step_model.read_step(path).solids[0].brep.volume
        cells = []
        for d in deflections:
            step_model._LAST.clear()
            m = step_model.read_step(path, deflection=d, angular_deflection=1.0)
            cells.append(f"{mesh_against_brep(m)[0].volume:.1e} ({len(m.faces)} tri)")
        rows.append(f"| {name} | {abs(brep - exact) / exact:.1e} | " + " | ".join(cells) + " |")
    return rows


def main() -> None:
    print("STEP: time of the mass properties of real parts (best of 5, one thread)")
    print("\n".join(timing_table()))
    print()
    print("STEP: relative volume difference of the tessellation, by linear deflection")
    with tempfile.TemporaryDirectory() as folder:
        print("\n".join(convergence_table(folder)))


if __name__ == "__main__":
    main()
