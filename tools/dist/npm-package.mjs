// Packs the JavaScript package: copies the files web/package.json lists into a staging
// folder, writes their package.json with the core's version (the one number of
// Cargo.toml, read from the built WebAssembly, so it cannot differ from what the module
// reports as `version`) and without the development-only keys, and runs `npm pack` there.
//
//   node tools/dist/npm-package.mjs DIST      (make dist; needs `make web` first)
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import path from "node:path";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
const web = path.join(root, "web");
const dist = path.resolve(process.argv[2] ?? path.join(root, "dist"));
// staged under target/ (a build output), packed into DIST
const stage = path.join(root, "target", "npm", "massprop");

const manifest = JSON.parse(readFileSync(path.join(web, "package.json"), "utf8"));
const { version } = await import(path.join(web, "massprop.mjs"));
// the licences are the repository's, one copy of each
const from = { "LICENSE-MIT": root, "LICENSE-APACHE": root };

rmSync(stage, { recursive: true, force: true });
for (const file of manifest.files) {
  const source = path.join(from[file] ?? web, file);
  mkdirSync(path.dirname(path.join(stage, file)), { recursive: true });
  cpSync(source, path.join(stage, file));
}
const { scripts, devDependencies, ...published } = manifest;
writeFileSync(
  path.join(stage, "package.json"),
  JSON.stringify({ name: published.name, version, ...published }, null, 2) + "\n",
);
const packed = execFileSync("npm", ["pack", "--pack-destination", dist, "--loglevel=error"], {
  cwd: stage,
  encoding: "utf8",
}).trim();
console.log(path.join(dist, packed));
