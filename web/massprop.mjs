// massprop in JavaScript: the Rust core compiled to WebAssembly (dist/massprop.wasm,
// built by `make web`), behind a plain C ABI this loader drives. No network, no glue
// code: the module is read from beside this file (Node) or fetched from it (browsers).
//
//   import { massProperties } from "massprop";
//   const p = massProperties(bytes, { format: "stl", unit: "mm", material: "PLA" });
//   p.mass, p.center_of_mass, p.inertia   // kg, m, kg·m²
//
// Results have the keys and the bits of the Python package's `to_dict()`. Conventions:
// docs/conventions.md (inertia about the centre of mass, Ixy = −∫ x y dm).

/** The base class of every massprop error. */
export class MassPropError extends Error {
  constructor(message) {
    super(message);
    this.name = "MassPropError";
  }
}

/** A mesh that does not bound a solid, or whose arrays are wrong. */
export class MeshError extends MassPropError {
  constructor(message) {
    super(message);
    this.name = "MeshError";
  }
}

/** A file that cannot be parsed. */
export class MeshFormatError extends MassPropError {
  constructor(message) {
    super(message);
    this.name = "MeshFormatError";
  }
}

const KINDS = { MassPropError, MeshError, MeshFormatError };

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

const core = await instantiate();
const encoder = new TextEncoder();
const decoder = new TextDecoder();

/** Copies `bytes` into the module's memory: [pointer, length]. */
function put(bytes) {
  const ptr = core.massprop_alloc(bytes.length);
  new Uint8Array(core.memory.buffer, ptr, bytes.length).set(bytes);
  return [ptr, bytes.length];
}

/** Calls entry point `fn` with a file's name and bytes and the options. */
function call(fn, name, data, options) {
  const args = [encoder.encode(name), toBytes(data), encoder.encode(JSON.stringify(options))].map(put);
  try {
    const len = core[fn](...args.flat());
    const out = new Uint8Array(core.memory.buffer, core.massprop_result_ptr(), len);
    const answer = JSON.parse(decoder.decode(out));
    if (answer.error) {
      // every message names the file, as the command line's do (a reader's already does)
      const { kind, message } = answer.error;
      const named = message.startsWith(`${name}: `) ? message : `${name}: ${message}`;
      throw new KINDS[kind](named);
    }
    return answer.ok;
  } finally {
    for (const [ptr, len] of args) core.massprop_free(ptr, len);
  }
}

function toBytes(data) {
  if (data instanceof Uint8Array) return data;
  if (data instanceof ArrayBuffer) return new Uint8Array(data);
  if (ArrayBuffer.isView(data)) return new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  throw new MassPropError("the mesh must be given as bytes (Uint8Array or ArrayBuffer)");
}

/** The core's options of the JavaScript ones, and the file name the format is told by. */
function split(options = {}) {
  const { format, name, ...rest } = options;
  const fileName = name ?? (format ? `mesh.${String(format).replace(/^\./, "")}` : "mesh");
  return [fileName, rest];
}

/**
 * Mass properties of the solid (or shell) a mesh file's bytes describe.
 * @param {Uint8Array|ArrayBuffer} bytes the file
 * @param {object} [options] format or name, unit, density or material, mass, mode,
 *   thickness, arealDensity, closeHoles, hull, check, weldTolerance, errorBounds
 */
export function massProperties(bytes, options) {
  const [name, rest] = split(options);
  const out = call("massprop_mass_properties", name, bytes, rest);
  return { ...out.properties, check: out.check, warnings: out.warnings };
}

/**
 * The surface check of a mesh file's bytes: closed, consistently oriented, outward,
 * manifold, and the problems found as sentences.
 */
export function check(bytes, options) {
  const [name, rest] = split(options);
  const weldTolerance = rest.weldTolerance;
  return call("massprop_check", name, bytes, weldTolerance === undefined ? {} : { weldTolerance });
}
