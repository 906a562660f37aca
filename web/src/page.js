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
      $("report-length").add(new Option(symbol, symbol));
    }
    for (const [name, density] of catalogue.materials) {
      $("material").add(new Option(`${name} (${density} kg/m³)`, name));
    }
    $("file").accept = catalogue.extensions.map((e) => `.${e}`).join(",");
    $("formats").textContent = catalogue.extensions.join(", ");
    $("version").textContent = catalogue.version;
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
    showParts(m.partsTable);
    if (m.error) {
      showError(m.error.message);
      showRemedies(m.error.message);
      if (m.error.name !== "MeshError") setState("error");
      return;
    }
    const p = m.out.properties;
    const result = { file: state.file.name, ...p, equivalent_box: m.out.box, equivalent_ellipsoid: m.out.ellipsoid };
    showNumbers(m.table);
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
  const reportUnits = [$("report-length").value, $("report-mass").value].filter(Boolean).join(",") || null;
  worker.postMessage({ type: "run", id: state.run, name: state.file.name, bytes: copy, options: options(), shape: $("shape").value, reportUnits }, [copy]);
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

/** The core's table of the result: the figures the command line prints, in the same
 * units, with its notes and warnings. */
function showNumbers(table) {
  if (table.error) {
    $("numbers").replaceChildren(Object.assign(document.createElement("p"), { className: "bad", textContent: table.error }));
    $("tsv").textContent = "";
  } else {
    // the core escapes every text it writes into this HTML
    $("numbers").innerHTML = table.html;
    $("tsv").textContent = table.tsv;
  }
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

/** Each part's own numbers (or why it has none) when the whole has none: the core's
 * table of the parts; the whole's table lists its parts itself. */
function showParts(table) {
  $("parts-section").hidden = !table;
  if (!table) return;
  if (table.error) {
    $("parts").replaceChildren(Object.assign(document.createElement("p"), { className: "bad", textContent: table.error }));
  } else {
    $("parts").innerHTML = table.html;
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
for (const id of ["unit", "material", "density", "mode", "thickness", "close-holes", "hull", "per-part", "shape", "report-length", "report-mass"]) {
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
