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
from typing import Any, Optional, Union

import numpy as np

from ._core import MassPropError, MeshError
from ._mesh import Mesh
from ._picture import ARROW_RADII, AXIS_COLORS, BOUNDARY_COLOR, _primitive_segments
from ._props import MassProperties, check, mass_properties, view
from ._render import boundary_edges

DISPLAY_TRIANGLES = 200_000


def display_mesh(
    v: np.ndarray, f: np.ndarray, limit: int = DISPLAY_TRIANGLES
) -> tuple[np.ndarray, np.ndarray]:
    """The mesh, or a vertex-clustered simplification with about ``limit`` faces."""
    if len(f) <= limit:
        used, inv = np.unique(f.reshape(-1), return_inverse=True)
        return v[used], inv.reshape(-1, 3)
    lo, hi = v.min(axis=0), v.max(axis=0)
    cells = int(np.sqrt(limit / 2)) + 1
    for _ in range(8):
        q = np.floor((v - lo) / np.maximum(hi - lo, 1e-300) * cells).astype(np.int64)
        key = (q[:, 0] * (cells + 1) + q[:, 1]) * (cells + 1) + q[:, 2]
        uk, cid = np.unique(key, return_inverse=True)
        g = cid[f]
        keep = (g[:, 0] != g[:, 1]) & (g[:, 1] != g[:, 2]) & (g[:, 0] != g[:, 2])
        g = np.unique(g[keep], axis=0)
        if len(g) <= limit:
            break
        cells = int(cells * 0.8)
    centers = np.zeros((len(uk), 3))
    np.add.at(centers, cid, v)
    centers /= np.bincount(cid, minlength=len(uk))[:, None]
    return centers, g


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
    c = p.center_of_mass
    for k in range(3):
        tip = c + ARROW_RADII * p.radii_of_gyration[k] * p.principal_axes[:, k]
        out.append({"color": list(AXIS_COLORS[k]), "points": [*c.tolist(), *tip.tolist()]})
    if shape != "none":
        try:
            pts = []
            for s in _primitive_segments(p, shape):
                for a, b in zip(s[:-1], s[1:]):
                    pts += [*a.tolist(), *b.tolist()]
            out.append({"color": [0.2, 0.2, 0.2], "points": pts})
        except MassPropError:
            pass
    return out


def _rows(p: MassProperties) -> str:
    u = p.units()

    def vec(x: Any) -> str:
        return " ".join(f"{float(t):.9g}" for t in x)

    rows = [
        ("body", f"{p.mode}{' (convex hull)' if p.hull else ''}", ""),
        ("volume", "—" if p.volume is None else f"{p.volume:.12g}", u["volume"]),
        ("surface area", f"{p.area:.12g}", u["area"]),
        ("mean density" if p.parts else "density", f"{p.density:.12g}", u["density"]),
        ("mass", f"{p.mass:.12g}", u["mass"]),
        ("centre of mass", vec(p.center_of_mass), u["length"]),
        (
            "inertia (about the centre of mass, mesh axes; off-diagonal = −∫xy dm)",
            "<br>".join(vec(r) for r in p.inertia),
            u["inertia"],
        ),
        ("principal moments (ascending)", vec(p.principal_moments), u["inertia"]),
        ("principal axes (one per row)", "<br>".join(vec(a) for a in p.principal_axes.T), ""),
        ("radii of gyration", vec(p.radii_of_gyration), u["length"]),
    ]
    return "\n".join(
        f"<tr><th>{html.escape(a)}</th><td class='num' id='v-{i}'>{b}</td><td>{html.escape(c)}</td></tr>"
        for i, (a, b, c) in enumerate(rows)
    )


def _parts_table(p: MassProperties) -> str:
    """An assembly's parts: name, material, density, volume, mass, centre of mass."""
    if not p.parts:
        return ""
    u = p.units()
    head = (
        "<h2>Parts</h2><table><tr><th>part</th><th>faces</th><th>material</th>"
        f"<th>density ({u['density']})</th><th>volume ({u['volume']})</th>"
        f"<th>mass ({u['mass']})</th><th>centre of mass ({u['length']})</th></tr>"
    )
    rows = []
    for part in p.parts:
        q = part.properties
        name = f"<td>{html.escape(part.name)}</td><td class='num'>{part.faces}</td>"
        name += f"<td>{html.escape(part.material or '')}</td>"
        if q is None:
            rows.append(
                f"<tr>{name}<td colspan='4' class='bad'>{html.escape(part.error or '')}</td></tr>"
            )
            continue
        vol = "—" if q.volume is None else f"{q.volume:.9g}"
        com = " ".join(f"{x:.9g}" for x in q.center_of_mass)
        rows.append(
            f"<tr>{name}<td class='num'>{q.density:.9g}</td><td class='num'>{vol}</td>"
            f"<td class='num'>{q.mass:.9g}</td><td class='num'>{com}</td></tr>"
        )
    return head + "".join(rows) + "</table>"


def report_html(mesh: Mesh, *, name: str = "mesh", shape: str = "ellipsoid", **options: Any) -> str:
    """The report as one HTML string."""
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
    dv, df = display_mesh(v, f)
    data = {
        "positions": _b64(dv, "<f4"),
        "indices": _b64(df, "<u4"),
        "lines": _segments(p, v, f, shape),
        "com": p.center_of_mass.tolist() if p is not None else None,
        "simplified": len(df) < len(f),
    }
    problems = "".join(f"<li>{html.escape(x)}</li>" for x in report.problems) or "<li>none</li>"
    flags = ", ".join(
        f"{k}={getattr(report, k)}"
        for k in ("closed", "watertight", "consistently_oriented", "outward", "manifold")
    )
    if p is not None:
        table = f"<table>{_rows(p)}</table>{_parts_table(p)}"
        warnings = "".join(f"<li>{html.escape(w)}</li>" for w in p.warnings) or "<li>none</li>"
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
        warnings, snippets = "<li>none</li>", ""
    title = html.escape(os.path.basename(name))
    note = " (simplified for display)" if data["simplified"] else ""
    return _TEMPLATE.format(
        title=title,
        table=table,
        warnings=warnings,
        problems=problems,
        flags=html.escape(flags),
        counts=f"{report.vertices} vertices, {report.faces} faces, {report.components} component(s)",
        png=png,
        snippets=snippets,
        note=note,
        data=json.dumps(data),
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
text-align: left; vertical-align: top; }} td.num {{ font-family: monospace; }}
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
<h2>Warnings</h2><ul>{warnings}</ul>
<h2>Surface check</h2><p>{flags}</p><ul>{problems}</ul>
<h2>Snippets</h2>{snippets}
<script id="mesh-data" type="application/json">{data}</script>
<script>{script}</script>
</body></html>
"""

_SCRIPT = r"""
"use strict";
function copySnippet(id, button) {
  const text = document.getElementById(id).textContent;
  const done = () => { button.textContent = "copied"; };
  if (navigator.clipboard && window.isSecureContext) {
    navigator.clipboard.writeText(text).then(done, () => fallbackCopy(id, done));
  } else { fallbackCopy(id, done); }
}
function fallbackCopy(id, done) {
  const r = document.createRange(); r.selectNodeContents(document.getElementById(id));
  const s = window.getSelection(); s.removeAllRanges(); s.addRange(r);
  try { document.execCommand("copy"); done(); } catch (e) { /* selected for manual copy */ }
}
function decode(b64, Type) {
  const bin = atob(b64); const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}
const data = JSON.parse(document.getElementById("mesh-data").textContent);
const P = decode(data.positions, Float32Array), I = decode(data.indices, Uint32Array);
const nv = P.length / 3;
let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
for (let i = 0; i < nv; i++) for (let k = 0; k < 3; k++) {
  lo[k] = Math.min(lo[k], P[3 * i + k]); hi[k] = Math.max(hi[k], P[3 * i + k]); }
const center = [0, 1, 2].map(k => (lo[k] + hi[k]) / 2);
const radius = Math.max(1e-300, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2);
const N = new Float32Array(P.length);
for (let t = 0; t < I.length; t += 3) {
  const a = 3 * I[t], b = 3 * I[t + 1], c = 3 * I[t + 2];
  const u = [P[b] - P[a], P[b + 1] - P[a + 1], P[b + 2] - P[a + 2]];
  const w = [P[c] - P[a], P[c + 1] - P[a + 1], P[c + 2] - P[a + 2]];
  const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
  for (const v of [a, b, c]) for (let k = 0; k < 3; k++) N[v + k] += n[k];
}
let yaw = 0.8, pitch = 0.6, zoom = 1.0;
function rotation() {
  const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
  // rows: screen right, up, towards the viewer (z up in the mesh)
  return [[-sy, cy, 0], [-sp * cy, -sp * sy, cp], [cp * cy, cp * sy, sp]];
}
let canvas = document.getElementById("view3d");
let gl = canvas.getContext("webgl", { antialias: true, preserveDrawingBuffer: true });
if (gl && !gl.getExtension("OES_element_index_uint")) {
  // a context without 32-bit indices: draw on a fresh canvas with the 2D painter
  const fresh = canvas.cloneNode(); canvas.replaceWith(fresh); canvas = fresh; gl = null;
}
const draw = gl ? webglView(gl) : canvasView(canvas.getContext("2d"));
function project(R, p) {
  const q = [0, 1, 2].map(k => p[k] - center[k]);
  const s = zoom * 0.9 * Math.min(canvas.width, canvas.height) / 2 / radius;
  return [canvas.width / 2 + s * (R[0][0] * q[0] + R[0][1] * q[1] + R[0][2] * q[2]),
          canvas.height / 2 - s * (R[1][0] * q[0] + R[1][1] * q[1] + R[1][2] * q[2]),
          R[2][0] * q[0] + R[2][1] * q[1] + R[2][2] * q[2]];
}
function canvasView(ctx) {
  const step = Math.max(1, Math.floor(I.length / 3 / 60000));
  return function () {
    const R = rotation(); ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, canvas.width, canvas.height);
    const Q = new Float64Array(P.length);
    for (let i = 0; i < nv; i++) { const q = project(R, [P[3 * i], P[3 * i + 1], P[3 * i + 2]]);
      Q[3 * i] = q[0]; Q[3 * i + 1] = q[1]; Q[3 * i + 2] = q[2]; }
    const faces = [];
    for (let t = 0; t < I.length; t += 3 * step) faces.push(t);
    const depth = t => Q[3 * I[t] + 2] + Q[3 * I[t + 1] + 2] + Q[3 * I[t + 2] + 2];
    faces.sort((a, b) => depth(a) - depth(b));
    for (const t of faces) {
      const a = 3 * I[t], b = 3 * I[t + 1], c = 3 * I[t + 2];
      const n = [N[a] + N[b] + N[c], N[a + 1] + N[b + 1] + N[c + 1], N[a + 2] + N[b + 2] + N[c + 2]];
      const len = Math.hypot(n[0], n[1], n[2]) || 1;
      const l = 0.3 + 0.7 * Math.abs((R[2][0] * n[0] + R[2][1] * n[1] + R[2][2] * n[2]) / len);
      ctx.fillStyle = `rgb(${Math.round(158 * l)},${Math.round(178 * l)},${Math.round(204 * l)})`;
      ctx.beginPath(); ctx.moveTo(Q[a], Q[a + 1]); ctx.lineTo(Q[b], Q[b + 1]); ctx.lineTo(Q[c], Q[c + 1]);
      ctx.closePath(); ctx.fill();
    }
    overlays2d(ctx, R);
  };
}
function overlays2d(ctx, R) {
  for (const line of data.lines) {
    const c = line.color.map(x => Math.round(255 * x));
    ctx.strokeStyle = `rgb(${c[0]},${c[1]},${c[2]})`; ctx.lineWidth = 2; ctx.beginPath();
    for (let i = 0; i + 5 < line.points.length; i += 6) {
      const a = project(R, line.points.slice(i, i + 3)), b = project(R, line.points.slice(i + 3, i + 6));
      ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
    }
    ctx.stroke();
  }
  if (data.com) { const c = project(R, data.com); ctx.fillStyle = "red"; ctx.beginPath();
    ctx.arc(c[0], c[1], 5, 0, 2 * Math.PI); ctx.fill(); }
}
function webglView(gl) {
  const vs = `attribute vec3 p; attribute vec3 n; uniform mat3 R; uniform vec3 c; uniform float s;
    uniform vec2 aspect; varying float l; void main() { vec3 q = R * (p - c);
    gl_Position = vec4(s * q.x * aspect.x, s * q.y * aspect.y, -q.z / 3.0 * s, 1.0);
    l = 0.3 + 0.7 * abs(normalize(R * n).z); }`;
  const fs = `precision mediump float; varying float l; void main() {
    gl_FragColor = vec4(vec3(0.62, 0.70, 0.80) * l, 1.0); }`;
  const prog = program(gl, vs, fs);
  const buf = (target, arr) => { const b = gl.createBuffer(); gl.bindBuffer(target, b);
    gl.bufferData(target, arr, gl.STATIC_DRAW); return b; };
  const pb = buf(gl.ARRAY_BUFFER, P), nb = buf(gl.ARRAY_BUFFER, N), ib = buf(gl.ELEMENT_ARRAY_BUFFER, I);
  return function () {
    const R = rotation();
    gl.viewport(0, 0, canvas.width, canvas.height); gl.clearColor(1, 1, 1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT); gl.enable(gl.DEPTH_TEST);
    gl.useProgram(prog);
    const Rm = [R[0][0], R[1][0], R[2][0], R[0][1], R[1][1], R[2][1], R[0][2], R[1][2], R[2][2]];
    gl.uniformMatrix3fv(gl.getUniformLocation(prog, "R"), false, Rm);
    gl.uniform3fv(gl.getUniformLocation(prog, "c"), center);
    gl.uniform1f(gl.getUniformLocation(prog, "s"), zoom * 0.9 / radius);
    const m = Math.min(canvas.width, canvas.height);
    gl.uniform2f(gl.getUniformLocation(prog, "aspect"), m / canvas.width, m / canvas.height);
    for (const [name, b] of [["p", pb], ["n", nb]]) { const loc = gl.getAttribLocation(prog, name);
      gl.bindBuffer(gl.ARRAY_BUFFER, b); gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0); }
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
    gl.drawElements(gl.TRIANGLES, I.length, gl.UNSIGNED_INT, 0);
    overlayCanvas(R);
  };
}
let over = null;
function overlayCanvas(R) {
  if (!over) { over = document.createElement("canvas"); over.width = canvas.width;
    over.height = canvas.height; over.style.position = "absolute"; over.style.pointerEvents = "none";
    // transparent, and its border as wide as the view's, so the mesh shows through
    over.style.background = "transparent"; over.style.border = "1px solid transparent";
    canvas.parentNode.style.position = "relative"; canvas.parentNode.insertBefore(over, canvas);
    over.style.left = canvas.offsetLeft + "px"; over.style.top = canvas.offsetTop + "px"; }
  const ctx = over.getContext("2d"); ctx.clearRect(0, 0, over.width, over.height); overlays2d(ctx, R);
}
function program(gl, vsrc, fsrc) {
  const sh = (type, src) => { const s = gl.createShader(type); gl.shaderSource(s, src);
    gl.compileShader(s); return s; };
  const p = gl.createProgram(); gl.attachShader(p, sh(gl.VERTEX_SHADER, vsrc));
  gl.attachShader(p, sh(gl.FRAGMENT_SHADER, fsrc)); gl.linkProgram(p); return p;
}
let dragging = null;
canvas.addEventListener("mousedown", e => { dragging = [e.clientX, e.clientY]; });
window.addEventListener("mouseup", () => { dragging = null; });
window.addEventListener("mousemove", e => { if (!dragging) return;
  yaw -= (e.clientX - dragging[0]) * 0.01; pitch += (e.clientY - dragging[1]) * 0.01;
  pitch = Math.max(-1.55, Math.min(1.55, pitch)); dragging = [e.clientX, e.clientY];
  requestAnimationFrame(draw); });
canvas.addEventListener("wheel", e => { e.preventDefault(); zoom *= Math.exp(-e.deltaY * 0.001);
  requestAnimationFrame(draw); }, { passive: false });
draw();
// how much of the 3D view is drawn (for headless checks): pixels that are not white
function ink() {
  let px;
  if (gl) {
    px = new Uint8Array(canvas.width * canvas.height * 4);
    gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
  } else {
    px = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
  }
  let n = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i] < 250 || px[i + 1] < 250 || px[i + 2] < 250) n++;
  return n;
}
document.body.dataset.renderer = gl ? "webgl" : "canvas";
document.body.dataset.ink = String(ink());
"""
