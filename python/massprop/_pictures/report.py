"""``massprop report``: one self-contained HTML file (no network needed to open it) with
the numbers, the picture, an interactive 3D view (drag to rotate, wheel to zoom) of the
mesh with the same overlays, the check report, and URDF/MJCF snippets with copy buttons.

The 3D view uses WebGL when the browser has it and a Canvas 2D painter otherwise. Meshes
above :data:`DISPLAY_TRIANGLES` are simplified by vertex clustering for display only.
"""

from __future__ import annotations

import base64
import html
import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Optional, Union

import numpy as np

from .. import _core
from .._core import MassPropError, MeshError
from .._mesh import Mesh
from .._props import check, mass_properties, view
from .._result import MassProperties, report_units_text
from .picture import BOUNDARY_COLOR, center_in_mesh, primitive_match
from .render import boundary_edges

DISPLAY_TRIANGLES = 200_000

#: The 3D viewer, shared with the browser page (web/build.mjs inlines the same file).
VIEWER_JS = (Path(__file__).with_name("viewer.js")).read_text(encoding="utf-8")


def display_mesh(
    v: np.ndarray, f: np.ndarray, limit: int = DISPLAY_TRIANGLES
) -> tuple[np.ndarray, np.ndarray, bool]:
    """The mesh over the vertices it uses, or past ``limit`` faces a vertex-clustered
    simplification (the core's, so the page draws the same), and whether it was
    simplified."""
    return _core.display_mesh(np.ascontiguousarray(v, dtype=float), f, limit)


def _b64(a: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode()


def _segments(
    p: Optional[MassProperties], v: np.ndarray, f: np.ndarray, shape: str
) -> list[dict[str, Any]]:
    """Line overlays: [{"color": [r, g, b], "points": flat xyz pairs}]."""
    out = []
    edges = boundary_edges(v, f)
    if len(edges):
        out.append(
            {"color": list(BOUNDARY_COLOR), "points": v[edges.reshape(-1)].reshape(-1).tolist()}
        )
    if p is None:
        return out
    # the axes' arrows and the primitive's wireframe, as the page draws them
    for _, color, points in _core.overlays(p, shape, primitive_match(p)):
        out.append({"color": list(color), "points": points})
    return out


def _figures(p: MassProperties, report_units: Union[None, str, Sequence[str]]) -> str:
    """The core's table of ``p`` as HTML (the figures the command line prints, in the
    same units, its notes and warnings among them), with a button that copies it as
    tab-separated values."""
    table = _core.readable(p, report_units=report_units_text(report_units))
    return (
        f"<h2>Mass properties ({html.escape(table['length'])}, {html.escape(table['mass'])})"
        "</h2>"
        f"{table['html']}"
        "<div class='snip'><button onclick=\"copySnippet('tsv', this)\">copy as table</button>"
        f"<pre id='tsv' hidden>{html.escape(table['tsv'])}</pre></div>"
    )


def report_html(
    mesh: Mesh,
    *,
    name: str = "mesh",
    shape: str = "ellipsoid",
    report_units: Union[None, str, Sequence[str]] = None,
    **options: Any,
) -> str:
    """The report as one HTML string; ``report_units`` as ``MassProperties.to_text``."""
    v, f = mesh.vertices, mesh.faces.astype(np.int64)
    p: Optional[MassProperties] = None
    failure = None
    try:
        p = mass_properties(mesh, **options)
    except MeshError as err:
        failure = str(err)
    # mass_properties ran the check already; only a refused mesh needs its own
    report = p.check if p is not None and p.check is not None else check(mesh)
    pic = view(mesh, p, shape=shape, size=(900, 620), title=os.path.basename(name))
    png = base64.b64encode(pic.png()).decode()
    dv, df, simplified = display_mesh(v, f)
    data = {
        "positions": _b64(dv, "<f4"),
        "indices": _b64(df, "<u4"),
        "lines": _segments(p, v, f, shape),
        "com": center_in_mesh(p).tolist() if p is not None else None,
        "simplified": simplified,
    }
    problems = "".join(f"<li>{html.escape(x)}</li>" for x in report.problems) or "<li>none</li>"
    flags = ", ".join(
        f"{k}={getattr(report, k)}"
        for k in ("closed", "watertight", "consistently_oriented", "outward", "manifold")
    )
    if p is not None:
        table = _figures(p, report_units)
        try:
            urdf, mjcf = p.to_urdf(), p.to_mjcf()
        except MassPropError as err:
            urdf = mjcf = f"(not written: {err})"
        snippets = "".join(
            f"<h3>{label}</h3><div class='snip'><button onclick=\"copySnippet('{sid}', this)\">copy</button>"
            f"<pre id='{sid}'>{html.escape(text)}</pre></div>"
            for label, sid, text in (("URDF", "urdf", urdf), ("MJCF", "mjcf", mjcf))
        )
    else:
        table = f"<p class='bad'>No mass properties: {html.escape(failure or '')}</p>"
        snippets = ""
    title = html.escape(os.path.basename(name))
    note = " (simplified for display)" if data["simplified"] else ""
    return _TEMPLATE.format(
        title=title,
        table=table,
        problems=problems,
        flags=html.escape(flags),
        counts=f"{report.vertices} vertices, {report.faces} faces, {report.components} component(s)",
        png=png,
        snippets=snippets,
        note=note,
        data=json.dumps(data),
        viewer=VIEWER_JS,
        script=_SCRIPT,
    )


def write_report(mesh: Mesh, out: Union[str, os.PathLike[str]], **kwargs: Any) -> None:
    """Writes :func:`report_html` to ``out``."""
    with open(out, "w", encoding="utf-8") as fh:
        fh.write(report_html(mesh, **kwargs))


_TEMPLATE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>massprop: {title}</title>
<style>
body {{ font-family: system-ui, sans-serif; margin: 1.5em; color: #222; max-width: 1200px; }}
table {{ border-collapse: collapse; }} th, td {{ border-bottom: 1px solid #ddd; padding: .3em .6em;
text-align: left; vertical-align: top; }} td.num {{ font-family: monospace; text-align: right; }}
td.note {{ color: #555; }} .figures th, .figures td {{ vertical-align: baseline; }}
.bad {{ color: #b00; }} .row {{ display: flex; gap: 1.5em; flex-wrap: wrap; }}
#view3d {{ border: 1px solid #ccc; cursor: grab; background: #fff; }}
.snip {{ position: relative; }} .snip button {{ position: absolute; right: .4em; top: .4em; }}
pre {{ background: #f6f6f6; padding: .8em; overflow-x: auto; font-size: 12px; }}
</style></head><body>
<h1>{title}</h1>
<p>{counts}</p>
{table}
<div class="row">
<div><h2>Picture</h2><img alt="picture of {title}" width="900" src="data:image/png;base64,{png}"></div>
<div><h2>3D view{note}</h2><canvas id="view3d" width="560" height="560"></canvas>
<p>Drag to rotate, wheel to zoom. Red: centre of mass; purple, green, blue: principal axes 1, 2, 3;
orange: boundary edges; grey: equivalent primitive.</p></div>
</div>
<h2>Surface check</h2><p>{flags}</p><ul>{problems}</ul>
<h2>Snippets</h2>{snippets}
<script id="mesh-data" type="application/json">{data}</script>
<script>{viewer}</script>
<script>{script}</script>
</body></html>
"""

_SCRIPT = r"""
"use strict";
function decode(b64, Type) {
  const bin = atob(b64); const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}
function decodeData(d) {
  return { ...d, positions: decode(d.positions, Float32Array), indices: decode(d.indices, Uint32Array) };
}
const view = massView(document.getElementById("view3d"),
  decodeData(JSON.parse(document.getElementById("mesh-data").textContent)));
document.body.dataset.renderer = view.renderer;
document.body.dataset.ink = String(view.ink());
"""
