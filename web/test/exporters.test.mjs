// The rest of the JavaScript API against the Python package, for every data mesh:
// robot snippets byte for byte, the equivalent primitives and the moments bit for bit.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import path from "node:path";

import {
  massProperties, moments, equivalentBox, equivalentEllipsoid, toUrdf, toSdf, toMjcf, MassPropError,
} from "../massprop.mjs";
import { meshes, meshNames as names, python } from "./python.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const reference = JSON.parse(
  execFileSync(python, [path.join(here, "reference.py"), ...names.map((n) => path.join(meshes, n))], {
    encoding: "utf8",
    maxBuffer: 1 << 28,
  }),
);

for (const name of names) {
  test(`${name}: snippets, primitives and moments as the Python package's`, () => {
    const want = reference[name];
    const bytes = readFileSync(path.join(meshes, name));
    const options = { name, unit: "mm", material: "PLA" };
    if (want.error) {
      assert.throws(() => moments(bytes, 3, "centroid", { name }), MassPropError);
      return;
    }
    const p = massProperties(bytes, options);
    assert.equal(toUrdf(p), want.urdf);
    assert.equal(toUrdf(p, { frame: "principal" }), want.urdf_principal);
    assert.equal(toSdf(p), want.sdf);
    assert.equal(toSdf(p, { frame: "principal" }), want.sdf_principal);
    assert.equal(toMjcf(p), want.mjcf);
    assert.equal(toMjcf(p, { principal: true }), want.mjcf_principal);
    assert.equal(toUrdf(p, { full: true, meshFile: name }), want.urdf_full);
    assert.equal(toSdf(p, { full: true, meshFile: name }), want.sdf_full);
    assert.equal(toMjcf(p, { full: true, meshFile: name }), want.mjcf_full);
    for (const match of ["density", "mass"]) {
      for (const [shape, fit] of [["box", equivalentBox], ["ellipsoid", equivalentEllipsoid]]) {
        const expected = want[`${shape}_${match}`];
        if (expected.error) {
          assert.throws(() => fit(bytes, { ...options, match }), MassPropError);
        } else {
          assert.deepStrictEqual(fit(bytes, { ...options, match }), expected, `${shape} ${match}`);
        }
      }
    }
    const m = moments(bytes, 3, "centroid", { name });
    assert.deepStrictEqual(m.moments, want.moments);
    assert.equal(m.order, 3);
    assert.deepStrictEqual(moments(bytes, 2, [1, -2, 0.5], { name }).moments, want.moments_point);
  });
}

test("bad orders, points, matches and invalid tensors are refused with reasons", () => {
  const cow = readFileSync(path.join(meshes, "cow.obj"));
  assert.throws(() => moments(cow, -1, "origin", { name: "cow.obj" }), /order must be a non-negative integer/);
  assert.throws(() => moments(cow, 41, "origin", { name: "cow.obj" }), /order/);
  assert.throws(() => moments(cow, 2, "middle", { name: "cow.obj" }), /about must be 'origin', 'centroid' or three numbers/);
  assert.throws(() => equivalentBox(cow, { name: "cow.obj", match: "volume" }), /must be 'density' or 'mass'/);
  const p = massProperties(cow, { name: "cow.obj" });
  assert.throws(() => toUrdf({ ...p, positive_definite: false }), /refusing to write an inertia that is not positive definite/);
  assert.throws(() => toSdf(p, { frame: "world" }), /frame must be 'mesh' or 'principal'/);
  assert.throws(() => toMjcf(p, { full: true }), /needs the mesh's file name/);
  const shell = massProperties(cow, { name: "cow.obj", mode: "shell", arealDensity: 1 });
  assert.throws(() => equivalentBox(cow, { name: "cow.obj", mode: "shell", arealDensity: 1 }), /per unit area/);
  assert.equal(equivalentBox(cow, { name: "cow.obj", mode: "shell", arealDensity: 1, match: "mass" }).mass, shell.mass);
});
