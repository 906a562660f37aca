// The page (dist/index.html, opened from file://) driven in headless Chromium: every data
// mesh gives the Python package's numbers bit for bit (through the JSON the page shows
// and downloads), a refusal shows its error and its remedies, a broken file its
// message, nothing is requested from any network, and a 2 M-triangle binary STL
// completes without freezing the page. It also takes the README's screenshot
// (dist/screenshot.png).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { createServer } from "node:http";
import { tmpdir } from "node:os";
import path from "node:path";

import { executable, openPage, drop as dropOn, pageUrl, web } from "./chromium.mjs";
import { FIELDS, meshes, meshNames, pythonProps, pythonText, twoBoxesObj } from "./python.mjs";
import { torusStl } from "./torus.mjs";

// `make test` sets MASSPROP_REQUIRE_ALL=1: there a missing Chromium fails the tests
// (in before) instead of skipping them; a run by hand may skip
const requireAll = process.env.MASSPROP_REQUIRE_ALL === "1";
const skip = executable || requireAll ? false : "no Chromium (make test installs Debian's chromium)";

let browser, tab, scratch;
const requests = [];
const violations = [];

before(async () => {
  if (skip) return;
  if (!executable) {
    throw new Error("no Chromium at /usr/bin/chromium or /usr/bin/chromium-browser: the page tests need it " +
      "(MASSPROP_REQUIRE_ALL=1 runs every test; tools/ensure-chromium.sh installs Debian's chromium)");
  }
  ({ browser, tab } = await openPage(requests));
  tab.on("pageerror", (e) => violations.push(`page error: ${e.message}`));
  scratch = mkdtempSync(path.join(tmpdir(), "massprop-page-"));
});

after(async () => {
  if (browser) await browser.close();
  if (scratch) rmSync(scratch, { recursive: true, force: true });
});

const drop = (file, timeout) => dropOn(tab, file, timeout);

test("every data mesh: the page's numbers are the Python package's, bit for bit", { skip }, async () => {
  for (const name of meshNames) {
    const file = path.join(meshes, name);
    const want = pythonProps(file);
    const got = await drop(file);
    if (want.error) {
      assert.equal(got.state, "error", name);
      assert.ok(got.error.startsWith(`${name}: `), got.error);
      continue;
    }
    assert.equal(got.state, "done", `${name}: ${got.error}`);
    assert.ok(got.ink > 1000, `${name}: the 3D view is drawn`);
    const p = JSON.parse(got.json);
    assert.equal(p.file, name);
    for (const key of FIELDS) assert.deepStrictEqual(p[key], want.ok[key], `${name}: ${key}`);
  }
});

test("a refused mesh shows why and offers its remedies, which work", { skip }, async () => {
  const got = await drop(path.join(meshes, "stanford-bunny.obj"));
  assert.equal(got.state, "error");
  assert.match(got.error, /^stanford-bunny\.obj: .*closeHoles: true/s);
  assert.ok(got.remedies.includes("Close the holes"), got.remedies.join());
  const problems = await tab.textContent("#problems");
  assert.match(problems, /boundary edge|hole/);
  await tab.evaluate(() => { document.body.dataset.state = "waiting"; });
  await tab.click("#remedies button:has-text(\"Close the holes\")");
  await tab.waitForFunction(() => document.body.dataset.state === "done", null, { timeout: 60000 });
  const p = JSON.parse(await tab.textContent("#json"));
  const want = pythonProps(path.join(meshes, "stanford-bunny.obj"), "--close-holes").ok;
  for (const key of FIELDS) assert.deepStrictEqual(p[key], want[key], key);
  await tab.uncheck("#close-holes");
});

test("a file dropped on the page: a tetrahedron's closed forms", { skip }, async () => {
  // the unit corner tetrahedron as ASCII STL: volume 1/6, centroid (1/4, 1/4, 1/4),
  // central Ixx = 2/60 − 1/6 · 2/16 = 1/80, Ixy = −(1/120 − 1/6 · 1/16) = +1/480
  const v = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
  const stl = ["solid tet", ...faces.flatMap((f) => [
    "facet normal 0 0 0", "outer loop", ...f.map((i) => `vertex ${v[i].join(" ")}`), "endloop", "endfacet",
  ]), "endsolid tet"].join("\n");
  await tab.evaluate(() => { document.body.dataset.state = "waiting"; });
  const transfer = await tab.evaluateHandle((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], "tet.stl"));
    return dt;
  }, stl);
  await tab.dispatchEvent("#drop", "drop", { dataTransfer: transfer });
  await tab.waitForFunction(() => ["done", "error"].includes(document.body.dataset.state));
  const p = JSON.parse(await tab.textContent("#json"));
  assert.equal(p.file, "tet.stl");
  const close = (a, b) => Math.abs(a - b) <= 1e-15;
  assert.ok(close(p.volume, 1 / 6), String(p.volume));
  assert.ok(p.center_of_mass.every((c) => close(c, 0.25)), String(p.center_of_mass));
  assert.ok(close(p.inertia[0][0], 1 / 80) && close(p.inertia[0][1], 1 / 480), String(p.inertia[0]));
});

test("per part: each part's own numbers, also when the whole is refused", { skip }, async () => {
  const file = path.join(scratch, "two-boxes.obj");
  writeFileSync(file, twoBoxesObj(true));
  await tab.check("#per-part");
  const got = await drop(file);
  assert.equal(got.state, "error");
  assert.match(got.error, /^two-boxes\.obj: the mesh is not the closed surface/);
  // the core's table of the parts alone: a heading, a row of figures, a refusal
  const rows = await tab.$$eval("#parts tr", (trs) => trs.map((r) => [...r.cells].map((c) => c.textContent)));
  const want = pythonProps(file, "--per-part").ok.parts;
  assert.match(rows[0][0], /^2 part\(s\): density \(M\/L³\), volume \(L³\), mass \(M\), centre of mass \(L\):$/);
  assert.equal(rows[1][0], "'first' (12 faces)");
  // density, volume, mass, centre of mass: the Python package's, to the digits shown
  const figures = rows[1].slice(1, 7).map(Number);
  assert.equal(figures.length, 6, rows[1].join());
  const expected = [want[0].density, want[0].volume, want[0].mass, ...want[0].center_of_mass];
  figures.forEach((x, i) => assert.ok(Math.abs(x - expected[i]) <= 5e-6 * Math.max(1, Math.abs(expected[i])), rows[1].join()));
  assert.deepStrictEqual(rows[2], [`'second' (${want[1].faces} faces)`, `not integrated: ${want[1].error}`]);
  await tab.uncheck("#per-part");
});

test("a broken file shows its error, naming it", { skip }, async () => {
  const file = path.join(scratch, "broken.stl");
  writeFileSync(file, "solid broken\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0\n");
  const got = await drop(file);
  assert.equal(got.state, "error");
  assert.match(got.error, /^broken\.stl: /);
  assert.equal(await tab.isHidden("#results"), true);
});

test("the page shows its version, the core's", { skip }, async () => {
  const cargo = readFileSync(path.join(web, "..", "Cargo.toml"), "utf8");
  const [, want] = cargo.match(/^\[workspace\.package\]\nversion = "([^"]+)"/m);
  assert.equal(await tab.textContent("#version"), want);
});

test("a unit and a material: the figures in mm and g, SI in the JSON, snippets, the screenshot", { skip }, async () => {
  await tab.selectOption("#unit", "mm");
  await tab.selectOption("#material", "pla");
  const file = path.join(meshes, "spot.obj");
  const got = await drop(file);
  assert.equal(got.state, "done");
  const want = pythonProps(file, "--unit", "mm", "--density", "PLA").ok;
  const p = JSON.parse(got.json);
  for (const key of FIELDS) assert.deepStrictEqual(p[key], want[key], key);
  // a millimetre part reads in millimetres and grams: the core's table, as the command
  // line prints it (the JSON above stays SI)
  assert.match(await tab.textContent("#numbers"), /g·mm²/);
  const shown = await tab.$$eval("#numbers tr", (rows) => rows.map((r) => [...r.cells].map((c) => c.textContent)));
  const volume = shown.find((r) => r[0] === "volume");
  assert.equal(volume[2], "mm³");
  // six significant digits of the same numbers
  assert.ok(Math.abs(Number(volume[1]) * 1e-9 / p.volume - 1) < 5e-6, volume[1]);
  const mass = shown.find((r) => r[0] === "mass");
  assert.equal(mass[2], "g");
  assert.ok(Math.abs(Number(mass[1]) * 1e-3 / p.mass - 1) < 5e-6, mass[1]);
  const heading = shown.findIndex((r) => r[0].startsWith("inertia about the centre of mass"));
  assert.match(shown[heading][0], /g·mm²/);
  const inertia = shown.slice(heading + 1, heading + 4).flatMap((r) => r.slice(1, 4).map(Number));
  const largest = Math.max(...p.inertia.flat().map(Math.abs)) * 1e9;
  assert.ok(inertia.every((x, i) => Math.abs(x - p.inertia[Math.floor(i / 3)][i % 3] * 1e9) <= 5e-6 * largest), inertia.join());
  // the text is the command line's, figure for figure
  const cli = pythonText(file, "--unit", "mm", "--density", "PLA");
  assert.equal(await tab.textContent("#tsv"), cli.tsv);
  assert.match(await tab.textContent("#urdf"), /<inertial>[\s\S]*<mass value="[0-9.e-]+"\/>/);
  assert.match(await tab.textContent("#mjcf"), /fullinertia=/);
  // the screenshot of docs/browser.md: the bundled hammer, a millimetre part, in PLA: its
  // 5500 mm³ weigh 5500 × 0.00124 = 6.82 g
  const hammer = await drop(path.join(web, "..", "data", "assemblies", "hammer.ply"));
  assert.equal(hammer.state, "done");
  const rows = await tab.$$eval("#numbers tr", (trs) => trs.map((r) => [...r.cells].map((c) => c.textContent)));
  assert.deepStrictEqual(rows.find((r) => r[0] === "volume"), ["volume", "5500", "mm³"]);
  assert.deepStrictEqual(rows.find((r) => r[0] === "mass"), ["mass", "6.82", "g"]);
  await tab.screenshot({ path: path.join(web, "dist", "screenshot.png") });
});

test("a 2 M-triangle binary STL completes and the page stays responsive", { skip, timeout: 600000 }, async () => {
  const file = path.join(scratch, "torus-2m.stl");
  writeFileSync(file, torusStl(1000, 1000));
  const want = pythonProps(file);
  // the main thread's longest pause while the worker computes
  await tab.evaluate(() => {
    window.longestPause = 0;
    let last = performance.now();
    window.ticker = setInterval(() => {
      const now = performance.now();
      window.longestPause = Math.max(window.longestPause, now - last);
      last = now;
    }, 20);
  });
  await tab.selectOption("#unit", "");
  await tab.selectOption("#material", "");
  const got = await drop(file, 300000);
  const pause = await tab.evaluate(() => { clearInterval(window.ticker); return window.longestPause; });
  assert.equal(got.state, "done", got.error ?? "");
  const p = JSON.parse(got.json);
  for (const key of FIELDS) assert.deepStrictEqual(p[key], want.ok[key], key);
  assert.match(await tab.textContent("#view-note"), /2000000 faces, simplified for display/);
  // the file is read and copied to the worker on the main thread; the work is not
  assert.ok(pause < 1500, `the page paused ${pause.toFixed(0)} ms`);
  console.log(`2 M triangles: ${got.computeMs.toFixed(0)} ms in the page's worker; longest pause ${pause.toFixed(0)} ms`);
});

test("the page asked no network for anything", { skip }, async () => {
  const foreign = requests.filter((u) => !/^(file|blob|data):/.test(u));
  assert.deepStrictEqual(foreign, []);
  assert.ok(requests.some((u) => u.startsWith("file:")));
  assert.deepStrictEqual(await tab.evaluate(() => window.cspViolations), []);
  assert.deepStrictEqual(violations, []);
  // and the page's policy forbids any connection, should code try one
  const tried = await tab.evaluate(() => fetch("http://127.0.0.1:9/").then(() => "fetched", () => "refused"));
  assert.equal(tried, "refused");
  assert.deepStrictEqual(await tab.evaluate(() => window.cspViolations), ["http://127.0.0.1:9/"]);
});

test("served by a static host, the page works the same and asks only its host", { skip }, async () => {
  const html = readFileSync(new URL(pageUrl));
  const server = createServer((req, res) => {
    res.writeHead(200, { "content-type": "text/html; charset=utf-8" }).end(html);
  });
  await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
  const origin = `http://127.0.0.1:${server.address().port}`;
  const context = await browser.newContext();
  const asked = [];
  context.on("request", (r) => asked.push(r.url()));
  try {
    const served = await context.newPage();
    await served.goto(`${origin}/index.html`);
    await served.waitForFunction(() => document.body.dataset.state === "idle", null, { timeout: 30000 });
    const file = path.join(meshes, "fandisk.obj");
    const got = await dropOn(served, file);
    assert.equal(got.state, "done", got.error ?? "");
    const want = pythonProps(file).ok;
    const p = JSON.parse(got.json);
    for (const key of FIELDS) assert.deepStrictEqual(p[key], want[key], key);
    assert.deepStrictEqual(asked.filter((u) => !u.startsWith(`${origin}/`) && !u.startsWith("blob:")), []);
  } finally {
    await context.close();
    server.close();
  }
});
