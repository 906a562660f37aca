// What the tests compare with: the Python package (in the repository's .venv, or
// $MASSPROP_PYTHON) and the data meshes.
import { execFileSync } from "node:child_process";
import { readdirSync } from "node:fs";
import { fileURLToPath } from "node:url";
import path from "node:path";

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
export const meshes = path.join(root, "data", "meshes");
export const python = process.env.MASSPROP_PYTHON ?? path.join(root, ".venv", "bin", "python");

/** The data meshes' file names, sorted. */
export const meshNames = readdirSync(meshes).filter((n) => n.endsWith(".obj")).sort();

/** The fields compared bit for bit. */
export const FIELDS = [
  "volume", "area", "mass", "density", "center_of_mass", "inertia",
  "principal_moments", "principal_axes", "radii_of_gyration",
];

/** `massprop props FILE --format json` of the Python package, or its error line. */
export function pythonProps(file, ...flags) {
  try {
    const out = execFileSync(python, ["-m", "massprop", "props", file, "--format", "json", ...flags], {
      encoding: "utf8",
      stdio: ["ignore", "pipe", "pipe"],
      maxBuffer: 1 << 26,
    });
    return { ok: JSON.parse(out) };
  } catch (e) {
    // a refusal may still print what it could compute (the parts, with --per-part)
    return { error: String(e.stderr), ...(e.stdout ? { ok: JSON.parse(e.stdout) } : {}) };
  }
}

/** `massprop props FILE` of the Python package as TSV and as (ASCII) text: the core's
 * table of it. */
export function pythonText(file, ...flags) {
  const run = (format) => execFileSync(python, ["-m", "massprop", "props", file, "--format", format, ...flags], {
    encoding: "utf8",
    stdio: ["ignore", "pipe", "pipe"],
  });
  return { tsv: run("tsv"), text: run("text") };
}

const BOX_FACES = [[1, 3, 2], [1, 4, 3], [5, 6, 7], [5, 7, 8], [1, 2, 6], [1, 6, 5], [4, 8, 7], [4, 7, 3], [1, 5, 8], [1, 8, 4], [2, 3, 7], [2, 7, 6]];

/** An OBJ of two boxes as two objects, "first" (2 × 1 × 1 at the origin) and "second"
 * (1 × 1 × 3 at x = 5), outward; `open`: the second lacks a face. */
export function twoBoxesObj(open = false) {
  const lines = [];
  const box = (name, [x, y, z], [a, b, c], base, faces) => {
    lines.push(`o ${name}`);
    for (const [i, j, k] of [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]) {
      lines.push(`v ${x + i * a} ${y + j * b} ${z + k * c}`);
    }
    for (const f of faces) lines.push(`f ${f.map((i) => i + base).join(" ")}`);
  };
  box("first", [0, 0, 0], [2, 1, 1], 0, BOX_FACES);
  box("second", [5, 0, 0], [1, 1, 3], 8, open ? BOX_FACES.slice(0, 11) : BOX_FACES);
  return lines.join("\n") + "\n";
}
