// The page against the native package on a 2 M-triangle binary STL (100 MB): the time
// from the file's bytes to the mass properties (parse, check, integrate), in the page's
// Web Worker (headless Chromium), in Node with the same module (with and without
// SIMD128), and in the Python package from the same bytes (all threads, and one).
//
//   node bench/browser.mjs        (make bench runs it, after make web)
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { cpus, tmpdir } from "node:os";
import path from "node:path";

import { bind } from "../web/src/api.mjs";
import { drop, executable, openPage, web } from "../web/test/chromium.mjs";
import { python, root } from "../web/test/python.mjs";
import { torusStl } from "../web/test/torus.mjs";

const RUNS = Number(process.env.BROWSER_RUNS ?? 5);
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const scratch = mkdtempSync(path.join(tmpdir(), "massprop-bench-"));
const file = path.join(scratch, "torus-2m.stl");
const bytes = torusStl(1000, 1000);
writeFileSync(file, bytes);

function nodeTimes(wasm) {
  const api = bind(new WebAssembly.Instance(new WebAssembly.Module(readFileSync(wasm)), {}).exports);
  const times = [];
  for (let i = 0; i < RUNS; i++) {
    const t = performance.now();
    api.massProperties(bytes, { name: "torus-2m.stl" });
    times.push(performance.now() - t);
  }
  return median(times);
}

function nativeTimes(threads) {
  const script = `
import statistics, sys, time, massprop
from massprop._mesh import parse
data = open(sys.argv[1], "rb").read()
ts = []
for _ in range(${RUNS}):
    t = time.perf_counter()
    massprop.mass_properties(parse("torus-2m.stl", data))
    ts.append(1e3 * (time.perf_counter() - t))
print(statistics.median(ts))`;
  const env = { ...process.env, ...(threads ? { RAYON_NUM_THREADS: String(threads) } : {}) };
  return Number(execFileSync(python, ["-c", script, file], { encoding: "utf8", env }));
}

async function pageTimes() {
  if (!executable) return null;
  const { browser, tab } = await openPage();
  try {
    const times = [];
    for (let i = 0; i < RUNS; i++) {
      // the same file again: the page runs again (a changed control would do the same)
      const got = i === 0 ? await drop(tab, file, 300000) : await tab.evaluate(async () => {
        document.body.dataset.state = "waiting";
        start();
        while (!["done", "error"].includes(document.body.dataset.state)) await new Promise((r) => setTimeout(r, 20));
        return { state: document.body.dataset.state, computeMs: Number(document.body.dataset.computeMs) };
      });
      if (got.state !== "done") throw new Error(`the page failed: ${got.error}`);
      times.push(got.computeMs);
    }
    return median(times);
  } finally {
    await browser.close();
  }
}

const scalar = path.join(root, "target", "wasm-scalar", "wasm32-unknown-unknown", "release", "massprop_wasm.wasm");
execFileSync("cargo", ["build", "-q", "--release", "-p", "massprop-wasm", "--target", "wasm32-unknown-unknown", "--target-dir", path.join(root, "target", "wasm-scalar")], {
  cwd: root,
  stdio: "inherit",
  env: { ...process.env, RUSTFLAGS: "-C target-feature=-simd128" },
});

const native = nativeTimes(null);
const native1 = nativeTimes(1);
const simd = nodeTimes(path.join(web, "dist", "massprop.wasm"));
const plain = nodeTimes(scalar);
const page = await pageTimes();
rmSync(scratch, { recursive: true, force: true });

const cpu = cpus()[0]?.model ?? "unknown CPU";
console.log(`\n2 M-triangle binary STL (torus, ${(bytes.length / 1e6).toFixed(0)} MB), bytes in memory to mass properties`);
console.log(`(parse, check, integrate), median of ${RUNS}; ${cpus().length} cores, ${cpu}\n`);
const row = (what, ms) => console.log(`  ${what.padEnd(52)} ${ms === null ? "   (no Chromium)" : `${ms.toFixed(0).padStart(6)} ms  ${(ms / native).toFixed(2)}x`}`);
row(`native, Python package (${cpus().length} threads)`, native);
row("native, Python package (1 thread)", native1);
row("page: Chromium Web Worker, WASM SIMD128 (1 thread)", page);
row("Node, the same WASM SIMD128", simd);
row("Node, WASM without SIMD128", plain);
if (page !== null) console.log(`\n  the page is ${(page / native).toFixed(2)}x the native time (target: within 3x)`);
