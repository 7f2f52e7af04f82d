// What the browser checks share: serving www/ on 127.0.0.1, launching Debian's Chromium with
// software rendering (no browser download, no GPU), the console record, and the app's status.
import { chromium } from "playwright-core";
import http from "node:http";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
export const root = path.resolve(here, "../../www");

export const BASE_FLAGS = [
  "--headless=new", "--no-sandbox", "--disable-background-networking", "--disable-component-update",
  "--disable-sync", "--no-first-run", "--disable-quic", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
];
export const READY_TIMEOUT_MS = 90_000;

const MIME = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".wasm": "application/wasm", ".png": "image/png", ".svg": "image/svg+xml" };

/** Serves www/ on a free port of 127.0.0.1; resolves to the server. */
export function serve() {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, "http://127.0.0.1");
    let file = path.normalize(path.join(root, decodeURIComponent(url.pathname)));
    if (!file.startsWith(root)) { res.writeHead(403).end(); return; }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, "index.html");
    fs.readFile(file, (err, data) => {
      if (err) { res.writeHead(404).end("not found"); return; }
      res.writeHead(200, { "Content-Type": MIME[path.extname(file)] || "application/octet-stream", "Cache-Control": "no-store" });
      res.end(data);
    });
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(server)));
}

/** A fresh Chromium profile with `flags` and a window of `size` CSS pixels (1280×800). */
export async function launch(flags, size = { width: 1280, height: 800 }) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "rotorlab-chromium-"));
  const context = await chromium.launchPersistentContext(dir, {
    executablePath: "/usr/bin/chromium",
    args: [...flags, `--window-size=${size.width},${size.height}`],
    ignoreDefaultArgs: ["--headless"],
    viewport: size,
  });
  return { context, dir };
}

/** Collects the page's console and page errors into an array of lines. */
export function recordConsole(page) {
  const log = [];
  page.on("console", (m) => log.push(`[console.${m.type()}] ${m.text()}`));
  page.on("pageerror", (e) => log.push(`[pageerror] ${e.message}`));
  return log;
}
export const isError = (line) => line.startsWith("[pageerror]") || line.startsWith("[console.error]");

/** Waits until the app reports ready and has drawn a few frames (or a page error). */
export async function waitReady(page) {
  const t0 = Date.now();
  while (Date.now() - t0 < READY_TIMEOUT_MS) {
    const s = await page.evaluate(() => {
      if (window.rotorlabPageError) return { pageError: window.rotorlabPageError };
      if (!window.rotorlab) return null;
      const st = window.rotorlab.status();
      return st.ready && st.frames > 3 ? { ...st, at: performance.now() } : null;
    });
    if (s) return s;
    await page.waitForTimeout(50);
  }
  throw new Error("the app did not report ready within " + READY_TIMEOUT_MS / 1000 + " s");
}

export const status = (page) => page.evaluate(() => window.rotorlab.status());

/** The screen rectangle [x, y, w, h] of the widget the app names `name` in its status. */
export function widgetRect(st, name) {
  const w = (st.widgets || []).find(([n]) => n === name);
  return w ? w[1] : null;
}

/** Presses the "Start the run" button of a lesson that waits at t = 0 (lessons open paused);
 * resolves to the status before the click. Throws if the run was not waiting. */
export async function startRun(page) {
  const st = await status(page);
  const r = widgetRect(st, "start");
  if (!st.waiting_to_start || !r) throw new Error(`the run does not wait for its start (t = ${st.sim_time}, paused ${st.paused})`);
  await page.mouse.click(r[0] + r[2] / 2, r[1] + r[3] / 2);
  const t0 = Date.now();
  while (Date.now() - t0 < 20_000) {
    if (!(await status(page)).paused) return st;
    await page.waitForTimeout(50);
  }
  throw new Error("the run did not start on its Start button");
}
export function median(xs) { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; }

/** Least-squares slope of ys against xs. */
export function slope(xs, ys) {
  const n = xs.length;
  const mx = xs.reduce((a, b) => a + b, 0) / n, my = ys.reduce((a, b) => a + b, 0) / n;
  let sxy = 0, sxx = 0;
  for (let i = 0; i < n; i++) { sxy += (xs[i] - mx) * (ys[i] - my); sxx += (xs[i] - mx) ** 2; }
  return sxx > 0 ? sxy / sxx : 0;
}
