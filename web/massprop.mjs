// massprop in JavaScript: the Rust core compiled to WebAssembly (dist/massprop.wasm,
// built by `make web`), behind a plain C ABI (src/api.mjs drives it). No network, no
// glue code: the module is read from beside this file (Node) or fetched from it
// (browsers).
//
//   import { massProperties, toUrdf } from "massprop";
//   const p = massProperties(bytes, { format: "stl", unit: "mm", material: "PLA" });
//   p.mass, p.center_of_mass, p.inertia   // kg, m, kg·m²
//   toUrdf(p)                             // <inertial> ... </inertial>
//
// Results have the keys and the bits of the Python package's `to_dict()`. Conventions:
// docs/conventions.md (inertia about the centre of mass, Ixy = −∫ x y dm).

import { bind } from "./src/api.mjs";

export { MassPropError, MeshError, MeshFormatError } from "./src/errors.mjs";

async function instantiate() {
  const url = new URL("./dist/massprop.wasm", import.meta.url);
  let bytes;
  if (typeof process !== "undefined" && process.versions && process.versions.node) {
    const { readFile } = await import("node:fs/promises");
    bytes = await readFile(url);
  } else {
    bytes = await (await fetch(url)).arrayBuffer();
  }
  const { instance } = await WebAssembly.instantiate(bytes, {});
  return instance.exports;
}

const api = bind(await instantiate());

/** The version of massprop this package is (its core's: the Python package and the
 * Rust crate of the same version give the same bits). */
export const version = api.catalogue().version;

/**
 * Mass properties of the solid (or shell) a mesh file's bytes describe.
 * @param {Uint8Array|ArrayBuffer} bytes the file
 * @param {object} [options] format or name, unit, density or material, mass, mode,
 *   thickness, arealDensity, closeHoles, hull, check, weldTolerance, errorBounds
 */
export const massProperties = api.massProperties;

/** The surface check of a mesh file's bytes: closed, consistently oriented, outward,
 * manifold, and the problems found as sentences. */
export const check = api.check;

/** The volume moments ∫ (x − P)^α dV for every |α| ≤ order, about "origin", "centroid"
 * or a point [x, y, z] (mesh frame, mesh units), as [[p, q, r, value], ...] in graded
 * order; units L^(3+p+q+r). */
export const moments = api.moments;

/** The box with the body's principal moments, centred at its centre of mass along its
 * principal axes; options as massProperties plus match ("density", the default, or
 * "mass"). */
export const equivalentBox = api.equivalentBox;

/** The ellipsoid with the body's principal moments (semi-axes); as equivalentBox. */
export const equivalentEllipsoid = api.equivalentEllipsoid;

/** The URDF <inertial> of a result (origin at the centre of mass; frame "principal"
 * puts the principal rotation in rpy), or with `full` and `meshFile` a robot with one
 * link; written by the core, the bytes the Python package writes. */
export const toUrdf = api.toUrdf;

/** The SDFormat <inertial>, or with `full` an SDF 1.9 model with one link. */
export const toSdf = api.toSdf;

/** The MJCF <inertial> (fullinertia, or with `principal` quat and diaginertia), or with
 * `full` a MuJoCo model with the mesh asset and one free body. */
export const toMjcf = api.toMjcf;

/** A result as a person reads it, in report units ("mm,g"; by default the mesh's unit
 * and g or kg): the core's table as text (what the command line prints), HTML and
 * tab-separated values. */
export const toTable = api.toTable;
