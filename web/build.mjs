// Builds dist/index.html: one file with everything inlined (the viewer shared with
// `massprop report`, the page, the worker and the WebAssembly module as base64), so it
// works from file:// and from any static host, with no network.
//
//   node build.mjs            (make web runs it after building dist/massprop.wasm)
import { readFileSync, writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import path from "node:path";

const here = path.dirname(fileURLToPath(import.meta.url));
const read = (p) => readFileSync(path.join(here, p), "utf8");

/** An ES module's text as a classic script's: its import lines dropped and `export`
 * taken off its declarations (the modules are concatenated in dependency order). */
export function classic(source) {
  return source
    .split("\n")
    .filter((line) => !/^import\s/.test(line) && !/^export\s*\{.*\}\s*from\s/.test(line))
    .map((line) => line.replace(/^export\s+(?=(async\s+)?(function|class|const|let)\b)/, ""))
    .join("\n");
}

const worker = [
  classic(read("src/errors.mjs")),
  classic(read("src/api.mjs")),
  read("src/worker.js"),
].join("\n");
const wasm = readFileSync(path.join(here, "dist", "massprop.wasm")).toString("base64");
// "</script" may not appear inside an inline script
const inline = (js) => `<script>\n${js.replace(/<\/script/gi, "<\\/script")}\n</script>`;
const scripts = [
  inline(read("../python/massprop/_pictures/viewer.js")),
  inline(`"use strict";\nconst WORKER_SOURCE = ${JSON.stringify(worker)};\nconst WASM_BASE64 = "${wasm}";`),
  inline(read("src/page.js")),
].join("\n");
const html = read("index.html").replace("<!-- massprop:scripts -->", () => scripts);
writeFileSync(path.join(here, "dist", "index.html"), html);
console.log(`web/dist/index.html: ${(html.length / 1e6).toFixed(1)} MB`);
