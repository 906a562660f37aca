// Headless Chromium with the page loaded from file:// (Debian's chromium, driven by
// playwright-core; no browser download), for the page test and the benchmark.
import { existsSync } from "node:fs";
import { fileURLToPath, pathToFileURL } from "node:url";
import path from "node:path";

export const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
export const pageUrl = pathToFileURL(path.join(web, "dist", "index.html")).href;
export const executable = ["/usr/bin/chromium", "/usr/bin/chromium-browser"].find(existsSync);
// without the background-networking flags Chromium tries to reach Google's hosts,
// which this machine's closed network refuses
const ARGS = [
  "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
  "--disable-component-update", "--disable-sync",
];

/** A browser and a tab with the page ready (its worker has loaded the core); every URL
 * the context requests is pushed to `requests`. */
export async function openPage(requests = []) {
  const { chromium } = await import("playwright-core");
  const browser = await chromium.launch({ executablePath: executable, args: ARGS });
  const context = await browser.newContext({ viewport: { width: 1400, height: 900 } });
  context.on("request", (r) => requests.push(r.url()));
  // what the page's Content-Security-Policy blocked, from the first script on
  await context.addInitScript(() => {
    window.cspViolations = [];
    document.addEventListener("securitypolicyviolation", (e) => window.cspViolations.push(e.blockedURI));
  });
  const tab = await context.newPage();
  await tab.goto(pageUrl);
  await tab.waitForFunction(() => document.body.dataset.state === "idle", null, { timeout: 30000 });
  return { browser, tab };
}

/** Gives the page `file` and waits until it has answered (or failed). */
export async function drop(tab, file, timeout = 60000) {
  await tab.evaluate(() => { document.body.dataset.state = "waiting"; });
  await tab.setInputFiles("#file", file);
  await tab.waitForFunction(() => ["done", "error"].includes(document.body.dataset.state), null, { timeout });
  return tab.evaluate(() => ({
    state: document.body.dataset.state,
    error: document.getElementById("error").hidden ? null : document.getElementById("error").textContent,
    json: document.getElementById("json").textContent,
    remedies: [...document.querySelectorAll("#remedies button")].map((b) => b.textContent),
    ink: Number(document.body.dataset.ink ?? 0),
    computeMs: Number(document.body.dataset.computeMs),
  }));
}
