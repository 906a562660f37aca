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
    return { error: String(e.stderr) };
  }
}
