// The page's worker: the core runs here, so a 2 M-triangle file never freezes the page.
// web/build.mjs prepends errors.mjs, api.mjs and robot.mjs (their import and export
// lines removed) and loads the result from a Blob URL, which works from file://.
//
// Messages in:  {type: "init", wasm}          the module's bytes
//               {type: "run", id, name, bytes, options, shape}
// Messages out: {type: "ready", catalogue}
//               {type: "stage", id, text}     what is being done now
//               {type: "result", id, ...}     the numbers, the check, the snippets
//               {type: "mesh", id, ...}       the display mesh and its overlays
"use strict";

/* global bind, toUrdf, toSdf, toMjcf, MassPropError */

const DISPLAY_TRIANGLES = 200000;
// the report's colours (python/massprop/_picture.py)
const AXIS_COLORS = [[0.55, 0.0, 0.8], [0.0, 0.6, 0.0], [0.0, 0.3, 1.0]];
const BOUNDARY_COLOR = [1.0, 0.55, 0.0];
const PRIMITIVE_COLOR = [0.2, 0.2, 0.2];
const ARROW_RADII = 1.5;

let compiled = null, api = null;

self.onmessage = async (event) => {
  const m = event.data;
  if (m.type === "init") {
    compiled = await WebAssembly.compile(m.wasm);
    api = bind(new WebAssembly.Instance(compiled, {}).exports);
    self.postMessage({ type: "ready", catalogue: api.catalogue() });
  } else if (m.type === "run") {
    run(m);
  }
};

/** A trap (out of memory, or a bug) may leave the instance's memory half-written: the
 * next file gets a fresh instance. massprop's own errors are answers, not traps. */
function renew(error) {
  // a worker may instantiate a module of any size synchronously
  if (!(error instanceof MassPropError)) api = bind(new WebAssembly.Instance(compiled, {}).exports);
}

function stage(id, text) {
  self.postMessage({ type: "stage", id, text });
}

function run({ id, name, bytes, options, shape }) {
  const data = new Uint8Array(bytes);
  stage(id, "reading the mesh, checking its surface and integrating");
  const t0 = performance.now();
  let out = null, error = null, report = null, parts = null;
  try {
    out = api.analyse(data, { name, ...options }, options.mode === "shell" ? "mass" : "density");
    report = out.properties.check;
    parts = out.properties.parts ?? null;
  } catch (e) {
    error = { name: e.name, message: e instanceof MassPropError ? e.message : `${name}: ${e.message}` };
    parts = e.parts ?? null;
    report = e.report ?? null;
    renew(e);
  }
  const computeMs = performance.now() - t0;
  if (error && error.name === "MeshError" && !report) {
    // refused after a repair: the check of the surface as given
    try {
      report = api.check(data, { name, weldTolerance: options.weldTolerance });
    } catch (e) {
      report = null;
    }
  }
  const snippets = out ? robotSnippets(out.properties) : null;
  self.postMessage({ type: "result", id, out, error, report, parts, snippets, computeMs });
  if (error && error.name !== "MeshError") return;
  stage(id, "preparing the 3D view");
  let mesh;
  try {
    mesh = api.displayMesh(data, { name });
  } catch (e) {
    return;
  }
  const lines = [];
  if (report && !report.closed && mesh.indices.length <= 3 * 2000000) {
    lines.push({ color: BOUNDARY_COLOR, points: boundaryPoints(mesh.positions, mesh.indices) });
  }
  const props = out ? out.properties : null;
  const com = props ? props.center_of_mass.map((x) => x * meshLengths(props)) : null;
  if (out) lines.push(...overlays(out, shape, com));
  const faces = mesh.indices.length / 3;
  const shown = simplify(mesh.positions, mesh.indices, DISPLAY_TRIANGLES);
  self.postMessage(
    { type: "mesh", id, positions: shown.positions, indices: shown.indices, faces, simplified: shown.simplified, lines, com },
    [shown.positions.buffer, shown.indices.buffer],
  );
}

function robotSnippets(p) {
  const one = (write) => {
    try {
      return write(p);
    } catch (e) {
      return `(not written: ${e.message})`;
    }
  };
  return { urdf: one(toUrdf), sdf: one(toSdf), mjcf: one(toMjcf) };
}

/** Mesh units per result length (results with a unit are in metres). */
function meshLengths(p) {
  return p.metres_per_input_unit ? 1 / p.metres_per_input_unit : 1;
}

/** The axes' arrows from the centre of mass `c` and the equivalent primitive, mesh
 * coordinates. */
function overlays(out, shape, c) {
  const p = out.properties;
  const k = meshLengths(p);
  const lines = p.principal_axes.map((axis, i) => ({
    color: AXIS_COLORS[i],
    points: [...c, ...axis.map((a, j) => c[j] + k * ARROW_RADII * p.radii_of_gyration[i] * a)],
  }));
  const fit = out[shape];
  if (fit && !fit.error) lines.push({ color: PRIMITIVE_COLOR, points: primitivePoints(fit, k) });
  return lines;
}

/** The box's twelve edges or the ellipsoid's three principal ellipses, as segments. */
function primitivePoints(fit, k) {
  const at = (local) => [0, 1, 2].map((j) => k * (fit.center[j] + local.reduce((s, x, i) => s + x * fit.rotation[i][j], 0)));
  const pts = [];
  if (fit.shape === "box") {
    const corner = (n) => [0, 1, 2].map((i) => ((n >> (2 - i)) & 1 ? 0.5 : -0.5) * fit.size[i]);
    for (let a = 0; a < 8; a++) {
      for (let b = a + 1; b < 8; b++) {
        const x = a ^ b;
        if ((x & (x - 1)) === 0) pts.push(...at(corner(a)), ...at(corner(b)));
      }
    }
    return pts;
  }
  const s = fit.semi_axes;
  for (const [i, j] of [[0, 1], [1, 2], [2, 0]]) {
    let prev = null;
    for (let n = 0; n <= 96; n++) {
      const t = (2 * Math.PI * n) / 96;
      const local = [0, 0, 0];
      local[i] = s[i] * Math.cos(t);
      local[j] = s[j] * Math.sin(t);
      const q = at(local);
      if (prev) pts.push(...prev, ...q);
      prev = q;
    }
  }
  return pts;
}

/** The edges used by one face only, found on positions (so an unwelded STL's edges
 * meet), as segments. */
function boundaryPoints(P, I) {
  const ids = new Map();
  const id = (v) => {
    const key = `${P[3 * v]},${P[3 * v + 1]},${P[3 * v + 2]}`;
    let n = ids.get(key);
    if (n === undefined) ids.set(key, (n = ids.size));
    return [n, v];
  };
  const welded = Array.from(I, id);
  const count = new Map();
  const size = I.length;
  for (let t = 0; t < size; t += 3) {
    for (let e = 0; e < 3; e++) {
      const a = welded[t + e], b = welded[t + ((e + 1) % 3)];
      const key = a[0] < b[0] ? a[0] * size + b[0] : b[0] * size + a[0];
      const seen = count.get(key);
      count.set(key, seen ? [seen[0] + 1, a[1], b[1]] : [1, a[1], b[1]]);
    }
  }
  const pts = [];
  for (const [n, a, b] of count.values()) {
    if (n === 1) pts.push(P[3 * a], P[3 * a + 1], P[3 * a + 2], P[3 * b], P[3 * b + 1], P[3 * b + 2]);
  }
  return pts;
}

/** The mesh, or a vertex-clustered simplification with about `limit` faces (as the
 * report's display_mesh). */
function simplify(P, I, limit) {
  if (I.length / 3 <= limit) return { positions: P, indices: I, simplified: false };
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < P.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], P[i + k]);
      hi[k] = Math.max(hi[k], P[i + k]);
    }
  }
  let cells = Math.floor(Math.sqrt(limit / 2)) + 1;
  for (let attempt = 0; ; attempt++) {
    const cellOf = new Map();
    const sums = [];
    const vid = new Uint32Array(P.length / 3);
    for (let v = 0; v < vid.length; v++) {
      let key = 0;
      for (let k = 0; k < 3; k++) {
        const q = Math.floor(((P[3 * v + k] - lo[k]) / Math.max(hi[k] - lo[k], 1e-300)) * cells);
        key = key * (cells + 1) + q;
      }
      let c = cellOf.get(key);
      if (c === undefined) {
        c = cellOf.size;
        cellOf.set(key, c);
        sums.push(0, 0, 0, 0);
      }
      vid[v] = c;
      sums[4 * c] += P[3 * v];
      sums[4 * c + 1] += P[3 * v + 1];
      sums[4 * c + 2] += P[3 * v + 2];
      sums[4 * c + 3] += 1;
    }
    const kept = [];
    for (let t = 0; t < I.length; t += 3) {
      const a = vid[I[t]], b = vid[I[t + 1]], c = vid[I[t + 2]];
      if (a !== b && b !== c && a !== c) kept.push(a, b, c);
    }
    if (kept.length / 3 <= limit || attempt === 7) {
      const positions = new Float32Array(3 * cellOf.size);
      for (let c = 0; c < cellOf.size; c++) {
        for (let k = 0; k < 3; k++) positions[3 * c + k] = sums[4 * c + k] / sums[4 * c + 3];
      }
      return { positions, indices: Uint32Array.from(kept), simplified: true };
    }
    cells = Math.floor(cells * 0.8);
  }
}
