// The page's worker: the core runs here, so a 2 M-triangle file never freezes the page.
// web/build.mjs prepends errors.mjs and api.mjs (their import and export
// lines removed) and loads the result from a Blob URL, which works from file://.
//
// Messages in:  {type: "init", wasm}          the module's bytes
//               {type: "run", id, name, bytes, options, shape, reportUnits}
// Messages out: {type: "ready", catalogue}
//               {type: "stage", id, text}     what is being done now
//               {type: "result", id, ...}     the numbers, the check, the snippets
//               {type: "mesh", id, ...}       the display mesh and its overlays
"use strict";

/* global bind, MassPropError */

const DISPLAY_TRIANGLES = 200000;

// the overlays' colours are the core's (its catalogue)
let compiled = null, api = null, colors = null;

self.onmessage = async (event) => {
  const m = event.data;
  if (m.type === "init") {
    compiled = await WebAssembly.compile(m.wasm);
    api = bind(new WebAssembly.Instance(compiled, {}).exports);
    const catalogue = api.catalogue();
    colors = catalogue.colors;
    self.postMessage({ type: "ready", catalogue });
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

function run({ id, name, bytes, options, shape, reportUnits }) {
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
  // the figures as the command line prints them: the core's table, in report units
  const table = out ? readable(out.properties, reportUnits) : null;
  const partsTable = !out && parts ? readable({ parts }, reportUnits) : null;
  self.postMessage({ type: "result", id, out, error, report, parts, snippets, table, partsTable, computeMs });
  if (error && error.name !== "MeshError") return;
  stage(id, "preparing the 3D view");
  let mesh;
  try {
    // the simplification and the boundary are the core's, as the report's
    const boundary = Boolean(report && !report.closed);
    mesh = api.displayMesh(data, { name, limit: DISPLAY_TRIANGLES, boundary });
  } catch (e) {
    return;
  }
  const lines = [];
  if (mesh.boundary.length) lines.push({ color: colors.boundary, points: mesh.boundary });
  let com = null;
  if (out) {
    const props = out.properties;
    const drawn = api.overlays(props, shape, props.mode === "shell" ? "mass" : "density");
    for (const line of drawn.lines) lines.push({ color: line.color, points: line.points });
    com = drawn.center;
  }
  self.postMessage(
    { type: "mesh", id, positions: mesh.positions, indices: mesh.indices, faces: mesh.faces, simplified: mesh.simplified, lines, com },
    [mesh.positions.buffer, mesh.indices.buffer],
  );
}

/** The core's table of a result (or of parts alone), or why there is none. */
function readable(p, reportUnits) {
  try {
    return api.toTable(p, { reportUnits });
  } catch (e) {
    return { error: e.message };
  }
}

function robotSnippets(p) {
  const one = (write) => {
    try {
      return write(p);
    } catch (e) {
      return `(not written: ${e.message})`;
    }
  };
  return { urdf: one(api.toUrdf), sdf: one(api.toSdf), mjcf: one(api.toMjcf) };
}
