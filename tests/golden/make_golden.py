"""Writes golden.json: exact values for the bundled closed meshes, from the tests' exact
rational oracle (tests/oracle.py, independent of the library's construction).

Run from the repository root: ``python tests/golden/make_golden.py``. Every value is the
double nearest the exact rational integral over the float vertices as read from the OBJ
file (per unit density, mesh units), so a correct implementation differs from it only by
its own rounding.
"""

from __future__ import annotations

import datetime
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from oracle import exact_mass_properties, exact_moments  # noqa: E402

import massprop  # noqa: E402

MESHES = HERE.parent.parent / "data" / "meshes"
CLOSED = ["cow", "fandisk", "homer", "rocker-arm", "cheburashka", "spot"]
MOMENTS = {"spot": 4}


def main() -> None:
    out: dict = {
        "produced_by": "tests/golden/make_golden.py with tests/oracle.py: exact rational "
        "Dirichlet integrals over the float vertices of each file, each value the double "
        "nearest the exact rational; per unit density, mesh units, inertia about the "
        "centre of mass with off-diagonal entries -integral(x y dV)",
        "date": datetime.date.today().isoformat(),
        "meshes": {},
    }
    for name in CLOSED:
        mesh = massprop.load(MESHES / f"{name}.obj")
        e = exact_mass_properties(mesh.vertices, mesh.faces)
        entry = {
            "file": f"data/meshes/{name}.obj",
            "faces": int(len(mesh.faces)),
            "volume": float(e["volume"]),
            "center_of_mass": [float(c) for c in e["center"]],
            "inertia": [[float(x) for x in row] for row in e["inertia"]],
        }
        if name in MOMENTS:
            n = MOMENTS[name]
            m = exact_moments(mesh.vertices, mesh.faces, n)
            entry["moments_order"] = n
            entry["moments_about_origin"] = [[*k, float(v)] for k, v in m.items()]
        out["meshes"][name] = entry
        print(name, entry["volume"], file=sys.stderr)
    (HERE / "golden.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
