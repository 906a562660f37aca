// The JavaScript API over the WebAssembly core's C ABI (crates/massprop-wasm): inputs
// are copied into the module's memory, an entry point runs, and its answer (JSON, or
// bytes for the display mesh) is read back. `bind` takes the instance's exports, so the
// same code serves Node, the browser module and the page's worker.

import { KINDS, MassPropError } from "./errors.mjs";

const encoder = new TextEncoder();
const decoder = new TextDecoder();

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

/** The error an answer's `{kind, message}` stands for; every message names the file,
 * as the command line's do (a reader's already does). */
function failure(name, { kind, message }) {
  const named = message.startsWith(`${name}: `) ? message : `${name}: ${message}`;
  return new KINDS[kind](named);
}

/** The functions of the package, over a core instance's exports. */
export function bind(core) {
  /** Copies `bytes` into the module's memory: [pointer, length]. */
  function put(bytes) {
    const ptr = core.massprop_alloc(bytes.length);
    new Uint8Array(core.memory.buffer, ptr, bytes.length).set(bytes);
    return [ptr, bytes.length];
  }

  /** Runs entry point `fn` on the inputs (and the numbers `extra` after them); the
   * answer's bytes (a view into the module). */
  function raw(fn, inputs, ...extra) {
    const args = inputs.map(put);
    try {
      const len = core[fn](...args.flat(), ...extra);
      return new Uint8Array(core.memory.buffer, core.massprop_result_ptr(), len);
    } finally {
      for (const [ptr, len] of args) core.massprop_free(ptr, len);
    }
  }

  /** Calls entry point `fn` with a file's name and bytes and the options. */
  function call(fn, name, data, options) {
    const out = raw(fn, [encoder.encode(name), toBytes(data), encoder.encode(JSON.stringify(options))]);
    const answer = JSON.parse(decoder.decode(out));
    if (answer.error) {
      const error = failure(name, answer.error);
      // the check of the surface as given, when the refusal made one
      if (answer.error.report) error.report = answer.error.report;
      // perPart: the parts that have an answer of their own when the whole has none
      if (answer.parts) error.parts = answer.parts;
      throw error;
    }
    return answer.ok;
  }

  function analyse(bytes, options, primitives) {
    const [name, rest] = split(options);
    const { match, ...others } = rest;
    return call("massprop_mass_properties", name, bytes, primitives ? { ...others, primitives: match ?? primitives } : rest);
  }

  function properties(out) {
    const p = { ...out.properties, check: out.check, warnings: out.warnings };
    if (out.parts) p.parts = out.parts;
    return p;
  }

  /** Calls entry point `fn` with a result `p` (its record) and the options: what the
   * core makes of them, such as a robot description (the bytes the Python package
   * writes) or the overlays. */
  function onRecord(fn, p, options) {
    const inputs = [encoder.encode(JSON.stringify(p)), encoder.encode(JSON.stringify(options))];
    const answer = JSON.parse(decoder.decode(raw(fn, inputs)));
    if (answer.error) throw new KINDS[answer.error.kind](answer.error.message);
    return answer.ok;
  }

  const robot = (p, options) => onRecord("massprop_robot", p, options);

  function primitive(bytes, options, shape) {
    const fit = analyse(bytes, options, "density")[shape];
    if (fit.error) throw failure(split(options)[0], fit.error);
    return fit;
  }

  return {
    massProperties: (bytes, options) => properties(analyse(bytes, options, null)),
    /** Properties with the equivalent box and ellipsoid of `match`, one parse. */
    analyse: (bytes, options, match = "mass") => {
      const out = analyse(bytes, options, match);
      return { properties: properties(out), box: out.box, ellipsoid: out.ellipsoid };
    },
    check(bytes, options) {
      const [name, rest] = split(options);
      const weldTolerance = rest.weldTolerance;
      return call("massprop_check", name, bytes, weldTolerance === undefined ? {} : { weldTolerance });
    },
    moments(bytes, order, about = "origin", options) {
      const [name, rest] = split(options);
      return call("massprop_moments", name, bytes, { ...rest, order, about });
    },
    /** Units, materials and file extensions the core knows. */
    catalogue: () => JSON.parse(decoder.decode(raw("massprop_catalogue", []))).ok,
    equivalentBox: (bytes, options) => primitive(bytes, options, "box"),
    equivalentEllipsoid: (bytes, options) => primitive(bytes, options, "ellipsoid"),
    /** The URDF <inertial> (or with `full` and `meshFile` a one-link robot). */
    toUrdf: (p, { frame = "mesh", full = false, link = "part", meshFile } = {}) =>
      robot(p, { format: "urdf", frame, full, name: link, meshFile }),
    /** The SDFormat <inertial> (or with `full` and `meshFile` an SDF 1.9 model). */
    toSdf: (p, { frame = "mesh", full = false, link = "part", meshFile } = {}) =>
      robot(p, { format: "sdf", frame, full, name: link, meshFile }),
    /** The MJCF <inertial> (fullinertia, or `principal`: quat and diaginertia; or with
     * `full` and `meshFile` a MuJoCo model with one free body). */
    toMjcf: (p, { principal = false, full = false, body = "part", meshFile } = {}) =>
      robot(p, { format: "mjcf", frame: principal ? "principal" : "mesh", full, name: body, meshFile }),
    /** The mesh to draw (the core's simplification past `limit` faces, as the report
     * draws it) and, with `boundary`, its boundary edges as segments. */
    displayMesh(bytes, { limit = 200000, boundary = false, ...options } = {}) {
      const [name] = split(options);
      const out = raw("massprop_display_mesh", [encoder.encode(name), toBytes(bytes)], limit, boundary ? 1 : 0);
      if (decoder.decode(out.subarray(0, 4)) !== "MESH") throw failure(name, JSON.parse(decoder.decode(out)).error);
      const head = new DataView(out.buffer, out.byteOffset + 4, 20);
      const [nv, nf, faces, simplified, nb] = [0, 4, 8, 12, 16].map((at) => head.getUint32(at, true));
      // copied out (each to its own buffer): the module's memory may move with its next
      // allocation
      const at = [24, 24 + 12 * nv, 24 + 12 * nv + 12 * nf, 24 + 12 * nv + 12 * nf + 24 * nb];
      return {
        positions: new Float32Array(out.slice(at[0], at[1]).buffer),
        indices: new Uint32Array(out.slice(at[1], at[2]).buffer),
        boundary: new Float32Array(out.slice(at[2], at[3]).buffer),
        faces,
        simplified: simplified === 1,
      };
    },
    /** A result `p` as a person reads it, in report units (`reportUnits` "mm,g";
     * by default the mesh's unit and g or kg): the core's table, as the command line
     * prints it (`text`), as HTML rows (`html`) and as tab-separated values (`tsv`). */
    toTable: (p, { reportUnits = null, digits = false, ascii = false } = {}) =>
      onRecord("massprop_readable", p, { reportUnits, digits, ascii }),
    /** The lines over a result `p`'s mesh: the principal axes' arrows and the
     * equivalent `shape`'s wireframe, mesh coordinates. */
    overlays: (p, shape = "none", match = "density") => onRecord("massprop_overlays", p, { shape, match }),
  };
}
