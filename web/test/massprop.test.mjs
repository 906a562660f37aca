// The WebAssembly core against the Python package: for every mesh in data/meshes the
// same numbers, bit for bit (both print doubles to round-trip exactly), the same
// refusals, and broken bytes as typed errors naming the file.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import path from "node:path";

import { massProperties, check, toTable, version, MassPropError, MeshError, MeshFormatError } from "../massprop.mjs";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";

import { FIELDS, meshes, meshNames, pythonProps, pythonText, root, twoBoxesObj } from "./python.mjs";

for (const name of meshNames) {
  test(`${name}: the same bits as the Python package`, () => {
    const file = path.join(meshes, name);
    const want = pythonProps(file);
    const bytes = readFileSync(file);
    if (want.error) {
      // refused by both, as a surface that bounds no solid
      assert.throws(() => massProperties(bytes, { name }), (e) => e instanceof MeshError && e.message.startsWith(`${name}: `));
      assert.match(want.error, /massprop: error: /);
      return;
    }
    const got = massProperties(bytes, { name });
    for (const key of FIELDS) {
      // deepStrictEqual compares numbers with Object.is: every bit, -0 included
      assert.deepStrictEqual(got[key], want.ok[key], `${name}: ${key}`);
    }
    assert.deepStrictEqual(got.warnings, want.ok.warnings);
  });
}

test("a unit, a material and a given mass", () => {
  const file = path.join(meshes, "cow.obj");
  const bytes = readFileSync(file);
  const want = pythonProps(file, "--unit", "mm", "--density", "PLA").ok;
  const got = massProperties(bytes, { name: "cow.obj", unit: "mm", material: "PLA" });
  assert.equal(got.unit, "m");
  for (const key of FIELDS) assert.deepStrictEqual(got[key], want[key], key);
  const massive = massProperties(bytes, { name: "cow.obj", mass: 2.5 });
  assert.equal(massive.mass, 2.5);
});

test("broken bytes and bad options are typed errors naming the file", () => {
  assert.throws(() => massProperties(new Uint8Array([1, 2, 3]), { format: "stl" }), (e) =>
    e instanceof MeshFormatError && e instanceof MassPropError && /^mesh\.stl: .*not an STL file/.test(e.message));
  assert.throws(() => massProperties(new Uint8Array(), { name: "empty.obj" }), (e) =>
    e instanceof MeshFormatError && /^empty\.obj: .*empty/.test(e.message));
  const cow = readFileSync(path.join(meshes, "cow.obj"));
  assert.throws(() => massProperties(cow, { name: "cow.obj", density: -1 }), (e) =>
    e instanceof MassPropError && /density/.test(e.message));
  assert.throws(() => massProperties(cow, { name: "cow.obj", colour: "red" }), (e) =>
    e instanceof MassPropError && /unknown option 'colour'/.test(e.message));
  assert.throws(() => massProperties("not bytes"), MassPropError);
});

test("an open mesh is refused with its remedies, and closes with closeHoles", () => {
  const bunny = readFileSync(path.join(meshes, "stanford-bunny.obj"));
  let refusal;
  assert.throws(() => massProperties(bunny, { name: "bunny.obj" }), (e) =>
    (refusal = e) instanceof MeshError && /closeHoles: true/.test(e.message));
  // the refusal carries the check it made: the same as check()'s
  assert.deepStrictEqual(refusal.report, check(bunny, { name: "bunny.obj" }));
  const closed = massProperties(bunny, { name: "bunny.obj", closeHoles: true });
  const want = pythonProps(path.join(meshes, "stanford-bunny.obj"), "--close-holes").ok;
  for (const key of FIELDS) assert.deepStrictEqual(closed[key], want[key], key);
  const report = check(bunny, { name: "bunny.obj" });
  assert.equal(report.closed, false);
  assert.ok(report.boundary_edges > 0 && report.problems.length > 0);
});

test("the module is built with SIMD128 (whose bits the tests above compare)", () => {
  const wasm = new WebAssembly.Module(readFileSync(path.join(meshes, "..", "..", "web", "dist", "massprop.wasm")));
  const [features] = WebAssembly.Module.customSections(wasm, "target_features");
  assert.ok(features, "the module lists its target features");
  // entries are "+", a length byte and the name
  assert.match(Buffer.from(features).toString("latin1"), /\+\x07simd128/);
});

test("per part: each part's numbers as the Python package's, also when the whole has none", () => {
  const dir = mkdtempSync(path.join(tmpdir(), "massprop-parts-"));
  try {
    for (const open of [false, true]) {
      const file = path.join(dir, open ? "open.obj" : "closed.obj");
      writeFileSync(file, twoBoxesObj(open));
      const want = pythonProps(file, "--per-part", "--unit", "mm", "--density", "steel");
      const bytes = readFileSync(file);
      const options = { name: "parts.obj", perPart: true, unit: "mm", material: "steel" };
      let parts;
      if (open) {
        assert.ok(want.error);
        assert.throws(() => massProperties(bytes, options), (e) => (parts = e.parts) && e instanceof MeshError);
      } else {
        const got = massProperties(bytes, options);
        for (const key of FIELDS) assert.deepStrictEqual(got[key], want.ok[key], key);
        parts = got.parts;
      }
      assert.equal(parts.length, 2);
      parts.forEach((part, i) => {
        const w = want.ok.parts[i];
        for (const key of ["name", "faces", "closed", "material", "bounds", "error"]) {
          assert.deepStrictEqual(part[key], w[key], `${open} ${i} ${key}`);
        }
        if (!w.error) for (const key of FIELDS) assert.deepStrictEqual(part[key], w[key], `${open} ${i} ${key}`);
      });
      // the first box: 2 × 1 × 1 mm of steel, 7850 kg/m³
      assert.ok(Math.abs(parts[0].mass - 2e-9 * 7850) <= 1e-15 * parts[0].mass);
      assert.equal(Boolean(parts[1].error), open);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test("the answer is the Python package's record, key for key and bit for bit", () => {
  // one definition of the result (crates/massprop/src/record/result.rs): every key the
  // JavaScript answer has, the command line's JSON has with the same value, and the
  // only keys it has besides are its own (the file, the mesh's check, the units its
  // text used)
  for (const name of ["cow.obj", "spot.obj", "rocker-arm.obj"]) {
    const file = path.join(meshes, name);
    const want = pythonProps(file, "--unit", "mm", "--density", "PLA", "--digits").ok;
    const got = massProperties(readFileSync(file), {
      name, unit: "mm", material: "PLA", errorBounds: true, inputSensitivity: true,
    });
    const { check, ...record } = got;
    assert.ok(check.ok, name);
    for (const [key, value] of Object.entries(record)) assert.deepStrictEqual(value, want[key], `${name}: ${key}`);
    const extra = Object.keys(want).filter((k) => !(k in record)).sort();
    assert.deepStrictEqual(extra, ["file", "mesh", "report_units"], name);
    // the units the command line's text used are those the package's table uses
    const table = toTable(got);
    assert.deepStrictEqual(want.report_units, { length: table.length, mass: table.mass }, name);
  }
});

test("the table a person reads is the command line's, line for line", () => {
  // the bundled hammer (millimetres, a material per colour) in the default report units
  // and in others: the core's table, in the command line's text and TSV and here
  const file = path.join(root, "data", "assemblies", "hammer.ply");
  const density = { "#a0a0a0": "steel", "#c81e0a": "oak", "#141414": "rubber" };
  const flags = ["--unit", "mm", ...Object.entries(density).flatMap(([k, v]) => ["--density", `${k}=${v}`])];
  const p = massProperties(readFileSync(file), { name: "hammer.ply", unit: "mm", density });
  for (const units of [null, "in,lb", "m,kg"]) {
    const more = units ? ["--report-units", units] : [];
    const text = pythonText(file, ...flags, ...more);
    const table = toTable(p, { reportUnits: units, ascii: true });
    assert.equal(table.text + "\n", text.text.split("\n").slice(1).join("\n"), String(units));
    assert.equal(toTable(p, { reportUnits: units }).tsv, text.tsv, String(units));
  }
  assert.match(toTable(p).text, /mass {17}32\.7 +g\n/);
  assert.throws(() => toTable(p, { reportUnits: "mm,furlong" }), /'furlong' is not one of them/);
});

test("densities per part and a default, as the Python package's", () => {
  const file = path.join(meshes, "..", "assemblies", "hammer.ply");
  const want = pythonProps(file, "--unit", "mm", "--density", "#a0a0a0=steel", "--density", "1000").ok;
  const got = massProperties(readFileSync(file), {
    name: "hammer.ply", unit: "mm", density: { "#a0a0a0": "steel" }, default: 1000, perPart: true,
  });
  assert.equal(got.mass, want.mass);
  assert.deepStrictEqual(got.parts.map((p) => [p.name, p.density]), want.parts.map((p) => [p.name, p.density]));
  // the rules between options are the core's, spelled as JavaScript spells them
  assert.throws(() => massProperties(readFileSync(file), { name: "hammer.ply", mass: 2, perPart: true }),
    /mass sets one body's mass; it cannot go with perPart \(give a mass per part: mass: \{part: value\}\)/);
  assert.throws(() => massProperties(readFileSync(file), { name: "hammer.ply", mass: 2, density: 3 }),
    /mass sets the density: give mass or density, not both/);
});

test("the package's version is the core's, Cargo.toml's one", () => {
  const cargo = readFileSync(path.join(root, "Cargo.toml"), "utf8");
  const [, want] = cargo.match(/^\[workspace\.package\]\nversion = "([^"]+)"/m);
  assert.equal(version, want);
});
