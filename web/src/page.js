// The page: a file in, the numbers, the check, the 3D view and the snippets out. The
// core runs in a worker (src/worker.js); nothing leaves the machine. web/build.mjs
// inlines this file after viewer.js (massView, copySnippet) and the constants
// WORKER_SOURCE and WASM_BASE64.
"use strict";

/* global massView, copySnippet, WORKER_SOURCE, WASM_BASE64 */

const $ = (id) => document.getElementById(id);
const state = { file: null, bytes: null, run: 0, started: 0 };

const worker = new Worker(URL.createObjectURL(new Blob([WORKER_SOURCE], { type: "text/javascript" })));
worker.onmessage = (event) => handlers[event.data.type](event.data);
worker.onerror = (event) => showError(`the worker failed: ${event.message}`);
{
  const bin = atob(WASM_BASE64);
  const wasm = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) wasm[i] = bin.charCodeAt(i);
  worker.postMessage({ type: "init", wasm: wasm.buffer }, [wasm.buffer]);
}

const handlers = {
  ready({ catalogue }) {
    for (const [symbol, metres] of catalogue.units) {
      $("unit").add(new Option(`${symbol} (${metres} m)`, symbol));
    }
    for (const [name, density] of catalogue.materials) {
      $("material").add(new Option(`${name} (${density} kg/m³)`, name));
    }
    $("file").accept = catalogue.extensions.map((e) => `.${e}`).join(",");
    $("formats").textContent = catalogue.extensions.join(", ");
    setState("idle");
  },
  stage({ id, text }) {
    if (id === state.run) $("stage").textContent = `${text}…`;
  },
  result(m) {
    if (m.id !== state.run) return;
    const total = performance.now() - state.started;
    document.body.dataset.computeMs = String(m.computeMs);
    $("timing").textContent = `computed in ${m.computeMs.toFixed(1)} ms in this browser (${total.toFixed(0)} ms with the transfer)`;
    showReport(m.report);
    showParts(m.parts);
    if (m.error) {
      showError(m.error.message);
      showRemedies(m.error.message);
      if (m.error.name !== "MeshError") setState("error");
      return;
    }
    const p = m.out.properties;
    const result = { file: state.file.name, ...p, equivalent_box: m.out.box, equivalent_ellipsoid: m.out.ellipsoid };
    showNumbers(p);
    for (const k of ["urdf", "sdf", "mjcf"]) $(k).textContent = m.snippets[k];
    $("json").textContent = JSON.stringify(result, null, 1);
    $("results").hidden = false;
    $("snippets").hidden = false;
  },
  mesh(m) {
    if (m.id !== state.run) return;
    const holder = $("view-holder");
    holder.replaceChildren();
    const canvas = document.createElement("canvas");
    canvas.id = "view3d";
    canvas.width = 520;
    canvas.height = 520;
    holder.append(canvas);
    const view = massView(canvas, m);
    $("view-note").textContent = m.simplified ? `${m.faces} faces, simplified for display` : `${m.faces} faces`;
    $("view-section").hidden = false;
    document.body.dataset.renderer = view.renderer;
    document.body.dataset.ink = String(view.ink());
    setState($("error").hidden ? "done" : "error");
  },
};

function setState(s) {
  document.body.dataset.state = s;
  $("progress").hidden = s !== "working";
  if (s !== "working") $("stage").textContent = "";
}

function options() {
  const o = { closeHoles: $("close-holes").checked, hull: $("hull").checked, mode: $("mode").value };
  if ($("per-part").checked) o.perPart = true;
  if ($("unit").value) o.unit = $("unit").value;
  if ($("material").value === "custom") {
    o.density = Number($("density").value);
  } else if ($("material").value) {
    o.material = $("material").value;
  }
  if (o.mode === "shell") o.thickness = Number($("thickness").value);
  return o;
}

function start() {
  if (!state.bytes) return;
  state.run += 1;
  state.started = performance.now();
  for (const id of ["error", "remedies", "results", "snippets", "view-section", "parts-section"]) $(id).hidden = true;
  setState("working");
  const copy = state.bytes.slice(0);
  worker.postMessage({ type: "run", id: state.run, name: state.file.name, bytes: copy, options: options(), shape: $("shape").value }, [copy]);
}

async function open(file) {
  // what is still running for the previous file is stale from now on
  state.run += 1;
  state.bytes = null;
  setState("working");
  $("stage").textContent = "reading the file…";
  state.file = file;
  state.bytes = await file.arrayBuffer();
  $("file-name").textContent = `${file.name} (${file.size} bytes)`;
  start();
}

function cell(tr, text, cls) {
  const td = tr.insertCell();
  td.textContent = text;
  if (cls) td.className = cls;
}

/** Ten significant digits, trailing zeros of the mantissa dropped (the JSON below has
 * every digit). */
function fmt(x) {
  if (x === null || x === undefined) return "—";
  const [mantissa, exponent] = Number(x).toPrecision(10).split("e");
  const short = mantissa.includes(".") ? mantissa.replace(/\.?0+$/, "") : mantissa;
  return exponent === undefined ? short : `${short}e${exponent}`;
}

function showNumbers(p) {
  const u = p.units;
  const rows = [
    ["volume", p.volume, u.volume],
    ["surface area", p.area, u.area],
    ["mass", p.mass, u.mass],
    ["density", p.density, u.density],
    ["centre of mass", p.center_of_mass, u.length],
    ["inertia tensor (about the centre of mass)", p.inertia, u.inertia],
    ["principal moments", p.principal_moments, u.inertia],
    ["principal axes (rows)", p.principal_axes, ""],
    ["radii of gyration", p.radii_of_gyration, u.length],
  ];
  const table = $("numbers");
  table.replaceChildren();
  for (const [label, value, unit] of rows) {
    const tr = table.insertRow();
    cell(tr, label);
    const text = Array.isArray(value)
      ? value.map((r) => (Array.isArray(r) ? r.map(fmt).join("  ") : fmt(r))).join(Array.isArray(value[0]) ? "\n" : "  ")
      : fmt(value);
    cell(tr, text, "num");
    cell(tr, unit);
  }
  const warnings = p.warnings.length ? p.warnings : [];
  $("warnings").replaceChildren(...warnings.map((w) => Object.assign(document.createElement("li"), { textContent: w })));
  $("warnings-section").hidden = !warnings.length;
}

function showReport(r) {
  $("check-section").hidden = !r;
  if (!r) return;
  const flags = ["closed", "watertight", "consistently_oriented", "outward", "manifold"];
  $("flags").textContent = `${r.vertices} vertices, ${r.faces} faces, ${r.components} component(s); ` +
    flags.map((k) => `${k.replace("_", " ")}: ${r[k] ? "yes" : "no"}`).join(", ");
  const problems = r.problems.length ? r.problems : ["none"];
  $("problems").replaceChildren(...problems.map((t) => Object.assign(document.createElement("li"), { textContent: t })));
}

/** Each part's own numbers (or why it has none), when asked per part. */
function showParts(parts) {
  $("parts-section").hidden = !parts;
  if (!parts) return;
  const table = $("parts");
  table.replaceChildren();
  const head = table.insertRow();
  for (const h of ["part", "faces", "closed", "volume", "mass", "centre of mass"]) {
    head.append(Object.assign(document.createElement("th"), { textContent: h }));
  }
  for (const part of parts) {
    const tr = table.insertRow();
    cell(tr, part.name + (part.material ? ` (${part.material})` : ""));
    cell(tr, String(part.faces), "num");
    cell(tr, part.closed ? "yes" : "no");
    if (part.error) {
      const td = tr.insertCell();
      td.colSpan = 3;
      td.className = "bad";
      td.textContent = part.error;
    } else {
      cell(tr, fmt(part.volume), "num");
      cell(tr, fmt(part.mass), "num");
      cell(tr, part.center_of_mass.map(fmt).join("  "), "num");
    }
  }
}

function showError(message) {
  $("error").textContent = message;
  $("error").hidden = false;
}

/** Buttons for the remedies the refusal names, each setting its control and running
 * again. */
function showRemedies(message) {
  const list = $("remedies");
  list.replaceChildren();
  const offers = [
    ["closeHoles: true", "Close the holes", () => ($("close-holes").checked = true)],
    ["mode: 'shell'", "Weigh it as a shell", () => ($("mode").value = "shell")],
    ["hull: true", "Use the convex hull", () => ($("hull").checked = true)],
    ["unit: 'mm'", "Declare the unit (millimetres)", () => ($("unit").value = "mm")],
    ["perPart: true", "Weigh each part on its own", () => ($("per-part").checked = true)],
  ];
  for (const [spelled, label, set] of offers) {
    if (!message.includes(spelled)) continue;
    const b = document.createElement("button");
    b.textContent = label;
    b.onclick = () => { set(); start(); };
    list.append(b);
  }
  list.hidden = !list.children.length;
}

$("file").addEventListener("change", (e) => e.target.files[0] && open(e.target.files[0]));
const drop = $("drop");
drop.addEventListener("dragover", (e) => { e.preventDefault(); drop.classList.add("over"); });
drop.addEventListener("dragleave", () => drop.classList.remove("over"));
drop.addEventListener("drop", (e) => {
  e.preventDefault();
  drop.classList.remove("over");
  if (e.dataTransfer.files[0]) open(e.dataTransfer.files[0]);
});
for (const id of ["unit", "material", "density", "mode", "thickness", "close-holes", "hull", "per-part", "shape"]) {
  $(id).addEventListener("change", () => {
    $("density").hidden = $("material").value !== "custom";
    $("thickness-label").hidden = $("mode").value !== "shell";
    start();
  });
}
$("download").addEventListener("click", () => {
  const blob = new Blob([$("json").textContent], { type: "application/json" });
  const a = Object.assign(document.createElement("a"), {
    href: URL.createObjectURL(blob),
    download: `${state.file.name.replace(/\.[^.]*$/, "")}.massprop.json`,
  });
  a.click();
  URL.revokeObjectURL(a.href);
});
for (const b of document.querySelectorAll("button[data-copy]")) {
  b.addEventListener("click", () => copySnippet(b.dataset.copy, b));
}
