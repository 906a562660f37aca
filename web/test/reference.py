"""What the Python package writes for each file named on the command line, as JSON on
stdout, for the JavaScript tests to compare with: robot snippets (both frames, and full
one-link files with the mesh path kept), the equivalent box and ellipsoid (both
matches) and the moments of order 3 about the centroid and a point. A refused mesh
gets its error message instead."""

import json
import sys

import massprop
from massprop._export import robot as _sim

out = {}
for path in sys.argv[1:]:
    name = path.rsplit("/", 1)[-1]
    mesh = massprop.load(path)
    try:
        p = massprop.mass_properties(mesh, unit="mm", density="PLA")
    except massprop.MassPropError as err:
        out[name] = {"error": str(err)}
        continue
    doc = {
        "urdf": p.to_urdf(),
        "urdf_principal": p.to_urdf(frame="principal"),
        "sdf": p.to_sdf(),
        "sdf_principal": p.to_sdf(frame="principal"),
        "mjcf": p.to_mjcf(),
        "mjcf_principal": p.to_mjcf(principal=True),
        "urdf_full": _sim.document(p, "urdf", name, full=True, keep_path=True),
        "sdf_full": _sim.document(p, "sdf", name, full=True, keep_path=True),
        "mjcf_full": _sim.document(p, "mjcf", name, full=True, keep_path=True),
        "moments": [
            [a, b, c, v] for (a, b, c), v in massprop.moments(mesh, 3, about="centroid").items()
        ],
        "moments_point": [
            [a, b, c, v]
            for (a, b, c), v in massprop.moments(mesh, 2, about=(1.0, -2.0, 0.5)).items()
        ],
    }
    for match in ("density", "mass"):
        for shape, fit in (
            ("box", massprop.equivalent_box),
            ("ellipsoid", massprop.equivalent_ellipsoid),
        ):
            try:
                d = fit(p, match=match).to_dict()
                d.pop("conventions")
                doc[f"{shape}_{match}"] = d
            except massprop.MassPropError as err:
                doc[f"{shape}_{match}"] = {"error": str(err)}
    out[name] = doc
json.dump(out, sys.stdout)
