// The interactive 3D view of a mesh with its overlays (centre of mass, principal axes,
// boundary edges, the equivalent primitive), shared by `massprop report` (inlined into
// the HTML file) and the browser page (web/): WebGL when the browser has it, a Canvas 2D
// painter otherwise. Drag to rotate, wheel to zoom.
//
// massView(canvas, data) draws into `canvas` and returns { renderer, ink, canvas }:
//   data.positions : Float32Array (3n,)   vertex coordinates, mesh frame
//   data.indices   : Uint32Array (3m,)    triangle corners
//   data.lines     : [{color: [r, g, b] in 0..1, points: flat xyz pairs}]
//   data.com       : [x, y, z] or null    centre of mass, drawn as a red dot
// `ink()` counts the pixels that are not white (for headless checks). The canvas may be
// replaced (a WebGL context without 32-bit indices falls back to a fresh 2D canvas):
// use the returned one.
//
// copySnippet(id, button) copies the text of element `id` (a <pre>) for a copy button:
// the clipboard API where the page may use it, a selection and execCommand otherwise
// (a file:// page is not a secure context).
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
function massView(canvas, data) {
  const P = data.positions, I = data.indices;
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
  draw();
  return { renderer: gl ? "webgl" : "canvas", ink, canvas };
}
