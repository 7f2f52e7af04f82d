// End-to-end test of the RotorLab web build in headless Chromium (Debian's /usr/bin/chromium,
// driven by playwright-core; no browser download). Serves www/ on 127.0.0.1, then for WebGL2 and
// for WebGPU (each with its own Chromium flag set: software rendering, no GPU needed):
//   - waits for the app to report ready, checks the back-end it reports;
//   - screenshots and checks that the 3D view holds blade pixels (not one flat colour);
//   - checks that simulated time runs, and that clicking Pause stops it;
// and once: a bad link falls back with a message; a browser without WebGPU/WebGL2, a failed wasm
// download (with a working Retry) and an app panic each show a readable message.
// Any page error or console error fails the test, with the browser console in the output.
import fs from "node:fs";
import path from "node:path";
import { spawn } from "node:child_process";
import { fileURLToPath } from "node:url";
import { PNG } from "pngjs";
import { BASE_FLAGS, serve, launch, recordConsole, isError, waitReady, status, median, startRun, widgetRect } from "./harness.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, "../../www");
const outDir = path.join(here, "out");
fs.mkdirSync(outDir, { recursive: true });

const BACKENDS = [
  { name: "webgl2", flags: BASE_FLAGS, expect: /WebGL2|GL/ },
  { name: "webgpu", flags: [...BASE_FLAGS, "--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-vulkan=swiftshader"], expect: /WebGPU/ },
];
let failures = 0;
let passes = 0;
function check(cond, what, context = "") {
  if (cond) { passes++; console.log(`  ok   ${what}`); }
  else { failures++; console.log(`  FAIL ${what}${context ? "\n" + context : ""}`); }
}

function analyseRegion(pngBuffer, [x, y, w, h]) {
  const png = PNG.sync.read(pngBuffer);
  const counts = new Map();
  let bladeLike = 0, total = 0;
  for (let j = Math.floor(y); j < Math.min(png.height, y + h); j++) {
    for (let i = Math.floor(x); i < Math.min(png.width, x + w); i++) {
      const k = (j * png.width + i) * 4;
      const [r, g, b] = [png.data[k], png.data[k + 1], png.data[k + 2]];
      total++;
      const key = (r >> 3) << 10 | (g >> 3) << 5 | (b >> 3);
      counts.set(key, (counts.get(key) || 0) + 1);
      // Saturated pixels: the blades are the only strongly coloured solids in the scene.
      const max = Math.max(r, g, b), min = Math.min(r, g, b);
      if (max > 90 && max - min > 70) bladeLike++;
    }
  }
  const dominant = Math.max(...counts.values());
  return { total, distinct: counts.size, dominantFraction: dominant / total, bladeLike };
}

const widget = widgetRect;
function percentile(xs, p) { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(p * s.length))]; }

// Clicks the widget `name`, saves the download it starts as `file` and describes the PNG.
async function savedPng(page, name, file) {
  const [download] = await Promise.all([
    page.waitForEvent("download", { timeout: 60_000 }),
    clickWidget(page, name),
  ]);
  await download.saveAs(file);
  // The app says "Saved …" in the notice banner, which moves the layout down: let it settle
  // (a few frames, however slowly they come) before the next widget is looked up.
  const saved = (await status(page)).frames;
  for (const t0 = Date.now(); (await status(page)).frames < saved + 3 && Date.now() - t0 < 10_000;) {
    await page.waitForTimeout(100);
  }
  const bytes = fs.readFileSync(file);
  const img = PNG.sync.read(bytes);
  return {
    name: download.suggestedFilename(),
    width: img.width,
    height: img.height,
    linked: bytes.includes(Buffer.from("Source\0#lesson=spinup")),
    look: analyseRegion(bytes, [0, 0, img.width, img.height]),
    // The image is the widget's rectangle [x, y, w, h] in device pixels.
    fits: ([, , w, h], dpr) => Math.abs(img.width - w * dpr) <= 2 && Math.abs(img.height - h * dpr) <= 2,
  };
}

async function testBackend(base, backend, figures) {
  console.log(`\n# ${backend.name}`);
  const { context } = await launch(backend.flags);
  const page = await context.newPage();
  const log = recordConsole(page);
  try {
    await page.goto(base + "/", { waitUntil: "load" });
    const ready = await waitReady(page);
    check(!ready.pageError, `${backend.name}: page reports no error`, ready.pageError ? `${ready.pageError}\n${log.join("\n")}` : "");
    if (ready.pageError) return;
    figures[`${backend.name} navigation→first frame (ms)`] = Math.round(ready.at);
    check(backend.expect.test(ready.backend), `${backend.name}: app reports back-end ${ready.backend}`);
    await page.waitForTimeout(1500);
    let st = await status(page);
    const view = widget(st, "view3d");
    check(!!view, `${backend.name}: 3D view rectangle is exposed`);
    const shot = await page.screenshot({ path: path.join(outDir, `${backend.name}.png`) });
    const a = analyseRegion(shot, view);
    check(a.dominantFraction < 0.98 && a.distinct > 20, `${backend.name}: 3D view is not one flat colour (dominant ${(100 * a.dominantFraction).toFixed(1)} %, ${a.distinct} colours)`);
    check(a.bladeLike > 200, `${backend.name}: 3D view holds blade pixels (${a.bladeLike} coloured pixels)`);
    check(st.waiting_to_start && st.paused && st.sim_time === 0, `${backend.name}: the lesson opens paused at t = 0 with its Start button (t = ${st.sim_time}, paused ${st.paused})`);
    await startRun(page);

    const cpu = [];
    for (let i = 0; i < 20; i++) { cpu.push((await status(page)).frame_cpu_ms); await page.waitForTimeout(50); }
    figures[`${backend.name} app CPU per frame, median (ms)`] = +median(cpu).toFixed(3);
    figures[`${backend.name} app CPU per frame, p95 (ms)`] = +percentile(cpu, 0.95).toFixed(3);
    const f0 = (await status(page)).frames; await page.waitForTimeout(2000);
    figures[`${backend.name} frames per second (SwiftShader)`] = +(((await status(page)).frames - f0) / 2).toFixed(1);

    const t1 = (await status(page)).sim_time;
    await page.waitForTimeout(1500);
    st = await status(page);
    check(st.sim_time > t1 && !st.paused, `${backend.name}: simulated time runs (${t1.toFixed(3)} → ${st.sim_time.toFixed(3)} s)`);
    const [bx, by, bw, bh] = widget(st, "play_pause");
    await page.mouse.click(bx + bw / 2, by + bh / 2);
    await page.waitForTimeout(300);
    const p1 = await status(page);
    await page.waitForTimeout(800);
    const p2 = await status(page);
    check(p1.paused && p2.paused && p2.sim_time === p1.sim_time, `${backend.name}: Pause stops simulated time (${p1.sim_time} → ${p2.sim_time} s)`);

    // "Save plot as PNG" downloads the plot area as the page shows it, with the link inside;
    // "Save view as PNG" the 3D view (blades and all) the same way.
    const dpr = await page.evaluate(() => window.devicePixelRatio);
    const plot = await savedPng(page, "save-png", path.join(outDir, `${backend.name}-plot.png`));
    const plotRect = widget(p2, "plot");
    check(plot.name === "rotorlab-spinup-spectrogram.png" && plot.fits(plotRect, dpr) && plot.linked && plot.look.distinct > 20 && plot.look.dominantFraction < 0.97,
      `${backend.name}: Save plot as PNG downloads ${plot.name} (${plot.width}×${plot.height} px for a ${plotRect[2]}×${plotRect[3]} plot, ${plot.look.distinct} colours, link inside: ${plot.linked})`);
    // The first save's notice banner moved the view: its rectangle now.
    const viewNow = widget(await status(page), "view3d");
    const shot3d = await savedPng(page, "save-view-png", path.join(outDir, `${backend.name}-view.png`));
    check(shot3d.name === "rotorlab-spinup-3d.png" && shot3d.fits(viewNow, dpr) && shot3d.linked && shot3d.look.bladeLike > 200,
      `${backend.name}: Save view as PNG downloads ${shot3d.name} (${shot3d.width}×${shot3d.height} px, ${shot3d.look.bladeLike} blade pixels)`);
    const errors = log.filter(isError);
    check(errors.length === 0, `${backend.name}: no console errors`, log.join("\n"));
  } catch (err) {
    check(false, `${backend.name}: ${err.message}`, log.join("\n"));
  } finally {
    await context.close();
  }
}

async function testPageMessages(base) {
  console.log("\n# page messages");
  const { context } = await launch(BACKENDS[0].flags);
  try {
    // A bad link: unknown preset and malformed speed fall back to the default with a message.
    let page = await context.newPage();
    let log = recordConsole(page);
    await page.goto(base + "/#preset=no-such-preset&omega=fast", { waitUntil: "load" });
    const st = await waitReady(page);
    check(!st.pageError && /no-such-preset|omega/.test(st.last_error || ""), `bad link shows a message: ${st.last_error}`, log.join("\n"));
    await page.waitForTimeout(500);
    const hash = await page.evaluate(() => decodeURIComponent(location.hash));
    check(/no-such-preset/.test(hash), `the bad link stays in the address bar until the student changes something (${hash})`);
    await page.close();

    // No WebGPU and no WebGL2.
    page = await context.newPage();
    await page.addInitScript(() => {
      Object.defineProperty(Navigator.prototype, "gpu", { get: () => undefined });
      const orig = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
        return /webgl/.test(kind) ? null : orig.call(this, kind, ...rest);
      };
    });
    await page.goto(base + "/", { waitUntil: "load" });
    await page.waitForSelector("#message:not(.hidden)", { timeout: 20_000 });
    const noGpu = await page.textContent("#message_title");
    check(/cannot draw/.test(noGpu), `no WebGPU/WebGL2 shows a message: "${noGpu}"`);
    await page.close();

    // A failed wasm download, then Retry.
    page = await context.newPage();
    log = recordConsole(page);
    await page.route("**/*.wasm", (route) => route.abort());
    await page.goto(base + "/", { waitUntil: "load" });
    await page.waitForSelector("#message:not(.hidden)", { timeout: 20_000 });
    const title = await page.textContent("#message_title");
    const retryVisible = await page.isVisible("#message_retry");
    check(/could not be downloaded/.test(title) && retryVisible, `failed download shows a message with Retry: "${title}"`);
    await page.unroute("**/*.wasm");
    await page.click("#message_retry");
    const again = await waitReady(page);
    check(!again.pageError && again.ready, "Retry loads the app");
    await page.close();

    // A panic inside the app puts its message on the page.
    page = await context.newPage();
    await page.goto(base + "/#debug_panic=1", { waitUntil: "load" });
    await page.waitForSelector("#message:not(.hidden)", { timeout: 60_000 });
    const panicTitle = await page.textContent("#message_title");
    const panicCode = await page.textContent("#message_code");
    check(/internal error/.test(panicTitle) && /debug_panic/.test(panicCode), `a panic shows its message: "${panicTitle}" / "${panicCode.slice(0, 80)}"`);
    await page.close();
  } catch (err) {
    check(false, `page messages: ${err.message}`);
  } finally {
    await context.close();
  }
}

// Opens the link `fragment` in a new page of `context`; with `start` (the default) presses the
// lesson's Start button (a lesson opens paused at t = 0). `opened` is the status before that.
async function openLesson(context, base, fragment, log, { start = true, query = "" } = {}) {
  const page = await context.newPage();
  const lines = log || [];
  page.on("console", (m) => lines.push(`[console.${m.type()}] ${m.text()}`));
  page.on("pageerror", (e) => lines.push(`[pageerror] ${e.message}`));
  await page.goto(`${base}/${query}#${fragment}`, { waitUntil: "load" });
  const opened = await waitReady(page);
  if (opened.pageError) throw new Error(`page error: ${opened.pageError}\n${lines.join("\n")}`);
  if (start) await startRun(page);
  return { page, lines, opened };
}

async function waitFor(page, what, predicate, timeoutMs = 120_000) {
  const t0 = Date.now();
  for (;;) {
    const st = await status(page);
    if (predicate(st)) return st;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}; status ${JSON.stringify({ ...st, widgets: undefined })}`);
    await page.waitForTimeout(100);
  }
}

async function clickWidget(page, name) {
  // A widget that a click just brought (a tab behind "More views…") shows from the next frame:
  // at software rendering's few frames per second, wait for it.
  let st = await status(page);
  for (const t0 = Date.now(); !widget(st, name) && Date.now() - t0 < 5000;) {
    await page.waitForTimeout(100);
    st = await status(page);
  }
  const r = widget(st, name);
  if (!r) throw new Error(`no widget ${name}`);
  await page.mouse.click(r[0] + r[2] / 2, r[1] + r[3] / 2);
  await page.waitForTimeout(150);
}

async function typeInto(page, name, text) {
  await clickWidget(page, name);
  await page.keyboard.press("Control+A");
  await page.keyboard.type(text);
  await page.keyboard.press("Enter");
  await page.waitForTimeout(300);
}

async function drawsIn(page, lesson, regionName, shotName) {
  const st = await status(page);
  const shot = await page.screenshot({ path: path.join(outDir, shotName) });
  return analyseRegion(shot, widget(st, regionName));
}

// Every lesson loads, runs, draws its 3D view and its plot; parameter changes made through the
// UI change the result; a link with state reproduces the scenario.
async function testLessons(base, figures) {
  console.log("\n# lessons (WebGL2)");
  const { context } = await launch(BACKENDS[0].flags);
  const lessons = ["spinup", "offset", "lag-cg", "modes", "ground-resonance", "trms-pid", "trms-coupling", "quad-mixing", "quad-altitude", "quad-mission", "thrust", "forward-flapping", "base-loads"];
  try {
    for (const id of lessons) {
      const { page, lines, opened } = await openLesson(context, base, `lesson=${id}`);
      try {
        const st0 = await status(page);
        check(st0.lesson === id, `${id}: lesson opens (${st0.preset}, tab ${st0.tab})`);
        check(opened.waiting_to_start && opened.sim_time === 0 && !opened.explain_shown && opened.tabs.length < 5,
          `${id}: opens paused at t = 0, the explanation hidden, its own ${opened.tabs.length} tab(s): ${opened.tabs.join(", ")}`);
        await page.waitForTimeout(3000);
        const cpu = [], fps0 = (await status(page)).frames, t0 = Date.now(), sim0 = (await status(page)).sim_time;
        for (let i = 0; i < 20; i++) { cpu.push((await status(page)).frame_cpu_ms); await page.waitForTimeout(100); }
        const st = await status(page);
        const wall = (Date.now() - t0) / 1000;
        figures[`${id}: app CPU per frame median / p95 (ms)`] = `${median(cpu).toFixed(2)} / ${percentile(cpu, 0.95).toFixed(2)}`;
        figures[`${id}: frames per second (SwiftShader)`] = +((st.frames - fps0) / wall).toFixed(1);
        figures[`${id}: real-time factor at 1x`] = +((st.sim_time - sim0) / wall).toFixed(2);
        if (id === "spinup") {
          // SwiftShader draws a few frames per second: the page says so and offers "Lighter".
          check(st.fps > 0 && st.fps < 200 && (st.fps < 15 ? st.slow_offer : st.fps > 25 ? !st.slow_offer : true), `spinup: the top bar's frame rate (${st.fps.toFixed(1)} fps) and the lighter mode's offer (${st.slow_offer})`);
          await clickWidget(page, "light");
          await page.waitForTimeout(2000);
          const l0 = await status(page), lt = Date.now();
          await page.waitForTimeout(4000);
          const l1 = await status(page);
          const lightFps = (l1.frames - l0.frames) / ((Date.now() - lt) / 1000);
          figures["spinup: frames per second, normal / lighter (SwiftShader)"] = `${((st.frames - fps0) / wall).toFixed(1)} / ${lightFps.toFixed(1)}`;
          await page.screenshot({ path: path.join(outDir, "lesson-spinup-lighter.png") });
          check(l1.light && l1.sim_time > l0.sim_time, `spinup: "Lighter" draws the lighter page and it runs (${lightFps.toFixed(1)} fps)`);
          await clickWidget(page, "light");
        }
        check(st.sim_time > sim0 && !st.last_error, `${id}: runs (t = ${st.sim_time.toFixed(2)} s)`, st.last_error || "");
        const view = await drawsIn(page, id, "view3d", `lesson-${id}.png`);
        check(view.dominantFraction < 0.98 && view.bladeLike > 200, `${id}: 3D view draws (${view.bladeLike} coloured px)`);
        const plot = await drawsIn(page, id, "plot", `lesson-${id}.png`);
        check(plot.distinct > 20 && plot.dominantFraction < 0.97, `${id}: plot draws (${plot.distinct} colours)`);
        if (id === "modes") {
          const done = await waitFor(page, "the root locus", (s) => s.locus_progress[1] > 0 && s.locus_progress[0] === s.locus_progress[1]);
          await page.waitForTimeout(500);
          const locus = await drawsIn(page, id, "plot", `lesson-modes-locus.png`);
          check(locus.bladeLike > 30, `modes: root locus of ${done.locus_progress[1]} points drawn (${locus.bladeLike} coloured px)`);
        }
        check(lines.filter(isError).length === 0, `${id}: no console errors`, lines.join("\n"));
      } finally {
        await page.close();
      }
    }

    // Twin rotor: the pitch loop follows its set-point step (0.2 rad at t = 2 s) in the page,
    // and the root locus sweeps the pitch gain.
    {
      const { page } = await openLesson(context, base, "lesson=trms-pid&speed=max");
      try {
        const st = await waitFor(page, "the pitch step", (s) => s.sim_time > 40);
        const pitch = (st.plotted.find(([n]) => n === "pitch") || [null, NaN])[1];
        check(Math.abs(pitch - 0.2) < 0.02, `trms-pid: the beam follows the 0.2 rad step (pitch ${pitch.toFixed(3)} rad at t = ${st.sim_time.toFixed(1)} s)`);
        await clickWidget(page, "tab:Root locus & modes");
        const done = await waitFor(page, "the TRMS root locus", (s) => s.locus_progress[1] > 0 && s.locus_progress[0] === s.locus_progress[1]);
        await page.waitForTimeout(500);
        const locus = await drawsIn(page, "trms-pid", "plot", "lesson-trms-pid-locus.png");
        check(locus.distinct > 20, `trms-pid: closed-loop poles against k_p drawn (${done.locus_progress[1]} points)`);
      } finally {
        await page.close();
      }
    }

    // Rotor in forward flight: "Trim now" runs in slices (the page keeps drawing frames while it
    // works), converges, and puts its collective and cyclic into the scenario.
    {
      const { page, lines } = await openLesson(context, base, "lesson=forward-flapping");
      try {
        await page.waitForTimeout(1500);
        await clickWidget(page, "trim_now");
        const started = await waitFor(page, "the trim to start", (s) => s.trim !== "", 10_000);
        const frames = [];
        const done = await waitFor(page, "the trim", (s) => { frames.push([Date.now(), s.frames]); return s.trim !== "running"; }, 180_000);
        let longest = 0;
        for (let i = 1; i < frames.length; i++) if (frames[i][1] === frames[i - 1][1]) longest = Math.max(longest, frames[i][0] - frames[i - 1][0]);
        figures["forward-flapping: trim wall time (s)"] = +((frames[frames.length - 1][0] - frames[0][0]) / 1000).toFixed(1);
        check(started.trim === "running" || started.trim === "trimmed", `forward-flapping: Trim now starts (${started.trim})`);
        check(longest < 1500, `forward-flapping: the page keeps drawing while it trims (longest gap between frames seen ${longest} ms)`);
        check(done.trim === "trimmed" && /rotor\.collective/.test(done.url_fragment) && /cyclic_s/.test(done.url_fragment), `forward-flapping: the trim converges and sets the controls (${done.trim}; ${done.url_fragment.slice(0, 160)})`, done.last_error || "");
        await page.screenshot({ path: path.join(outDir, "lesson-forward-flapping-trimmed.png") });
        check(lines.filter(isError).length === 0, "forward-flapping: no console errors while trimming", lines.join("\n"));
      } finally {
        await page.close();
      }
    }

    // Quadrotor: the feedback-linearized altitude loop follows its 1 m step (at t = 1 s) in the
    // page, and the root locus sweeps its k_p.
    {
      const { page } = await openLesson(context, base, "lesson=quad-altitude&speed=max");
      try {
        const st = await waitFor(page, "the altitude step", (s) => s.sim_time > 8);
        const z = (st.plotted.find(([n]) => n === "z") || [null, NaN])[1];
        check(Math.abs(z - 2.0) < 0.01, `quad-altitude: the quadrotor climbs to its 2 m set-point (z ${z.toFixed(3)} m at t = ${st.sim_time.toFixed(1)} s)`);
        await clickWidget(page, "tab:Root locus & modes");
        const done = await waitFor(page, "the altitude root locus", (s) => s.locus_progress[1] > 0 && s.locus_progress[0] === s.locus_progress[1]);
        await page.waitForTimeout(500);
        const locus = await drawsIn(page, "quad-altitude", "plot", "lesson-quad-altitude-locus.png");
        check(locus.distinct > 20, `quad-altitude: closed-loop poles against k_p drawn (${done.locus_progress[1]} points)`);
      } finally {
        await page.close();
      }
    }

    // Spin-up: a heavier blade, set by dragging its mass in the blade table, raises the 1/rev line.
    const oneRev = async (changeInUi) => {
      const { page } = await openLesson(context, base, "lesson=spinup&speed=max&rotor.speed.alpha=4");
      try {
        await clickWidget(page, "play_pause");
        if (changeInUi) {
          // A click on a table cell opens its text entry: type the heavier mass.
          await typeInto(page, "rotor.blades.1.mass", "41.06");
          await waitFor(page, "the heavier blade", (s) => /rotor\.blades\.1\.mass=/.test(s.url_fragment), 20_000);
          await clickWidget(page, "reset");
        }
        const before = await status(page);
        await clickWidget(page, "play_pause");
        const st = await waitFor(page, "t ≥ 6 s", (s) => s.sim_time >= 6.0);
        return { amp: st.one_per_rev, fragment: before.url_fragment, paused: before.paused };
      } finally {
        await page.close();
      }
    };
    const base1 = await oneRev(false);
    const heavy = await oneRev(true);
    check(/rotor\.blades\.1\.mass=/.test(heavy.fragment), `spinup: dragging blade 1's mass changes the scenario (${heavy.fragment})`);
    check(heavy.amp > 3 * base1.amp, `spinup: 1/rev amplitude grows with a heavier blade (${base1.amp.toExponential(3)} → ${heavy.amp.toExponential(3)} m/s²)`);

    // The spin-up lesson's stability scan (Floquet: the fuselage is free) computes every speed and
    // gives a verdict; it used to stop at its first point with a solver error and say "stable".
    {
      const { page } = await openLesson(context, base, "lesson=spinup");
      try {
        // Not one of the lesson's own tabs: "More views…" offers it.
        await clickWidget(page, "more-views");
        await clickWidget(page, "tab:Stability");
        const st = await waitFor(page, "the spin-up stability scan", (s) => s.stability_done, 300_000);
        check(st.stability_missing === 0 && /^(stable at all 37 speeds|unstable for)/.test(st.stability_verdict),
          `spinup: the stability scan computes all 37 speeds (${st.stability_missing} missing): "${st.stability_verdict}"`);
      } finally {
        await page.close();
      }
    }
    // Ground resonance: nominal dampers are stable; lag dampers off (typed in the UI) open a band,
    // and a link with that state reproduces it.
    {
      const { page } = await openLesson(context, base, "lesson=ground-resonance");
      try {
        const nominal = await waitFor(page, "the stability scan", (s) => s.stability_done);
        check(nominal.unstable_from === null && nominal.stability_verdict.startsWith("stable at all"),
          `ground-resonance: stable with the nominal dampers ("${nominal.stability_verdict}")`);
        // Hammond's dampers at a fifth: a band opens above the low speeds.
        await typeInto(page, "entry:rotor.lag.damping", "800");
        const st = await waitFor(page, "the rescan", (s) => /rotor\.lag\.damping=800/.test(s.url_fragment) && s.stability_done);
        check(st.unstable_from !== null && st.unstable_from > 4.5, `ground-resonance: lag dampers at 800 N·m·s/rad open a band Ω in [${st.unstable_from}, ${st.unstable_to}] rad/s`);
        const { page: again } = await openLesson(context, base, st.url_fragment);
        const st2 = await waitFor(again, "the scan from the link", (s) => s.stability_done);
        check(st2.unstable_from === st.unstable_from && st2.unstable_to === st.unstable_to && st2.url_fragment === st.url_fragment,
          `ground-resonance: the link reproduces the band [${st2.unstable_from}, ${st2.unstable_to}]`);
        await again.close();
      } finally {
        await page.close();
      }
    }
    // Step, paused: the simulation's worker takes the one step granted (1 ms), and no more.
    {
      const { page } = await openLesson(context, base, "lesson=spinup", undefined, { start: false });
      try {
        await page.waitForTimeout(1500);
        await clickWidget(page, "step");
        const one = await waitFor(page, "one step", (s) => s.sim_time > 0, 10_000);
        await clickWidget(page, "step");
        const two = await waitFor(page, "a second step", (s) => s.sim_time > one.sim_time, 10_000);
        await page.waitForTimeout(1500);
        const later = await status(page);
        check(one.paused && Math.abs(one.sim_time - 0.001) < 1e-9 && Math.abs(two.sim_time - 0.002) < 1e-9 && later.sim_time === two.sim_time && later.sim_worker,
          `spinup: Step advances one 1 ms step at a time in the worker, paused (t = ${one.sim_time}, ${two.sim_time}, then ${later.sim_time} s)`);
      } finally {
        await page.close();
      }
    }
    // At 10× and as fast as possible: the real-time factor the page reaches on this machine
    // (a run long enough not to finish while it is measured), in vacuum and with the rotors in air
    // (the seed helicopter with blade-element aerodynamics, and the five-blade rotor's lesson),
    // stepped in the simulation's worker; and the seed helicopter in air stepped in the frame
    // (`?worker=0`), for comparison.
    for (const [fragment, label, query] of [
      ["lesson=spinup&speed=10", "spinup: real-time factor at 10x", ""],
      ["lesson=spinup&speed=max", "spinup: real-time factor at max", ""],
      ["lesson=spinup&preset=seed-in-air&speed=max", "seed-in-air: real-time factor at max", ""],
      ["lesson=thrust&speed=max", "thrust (five-blade rotor in air): real-time factor at max", ""],
      ["lesson=spinup&preset=seed-in-air&speed=max", "seed-in-air stepped in the frame (?worker=0): real-time factor at max", "?worker=0"],
    ]) {
      const { page } = await openLesson(context, base, `${fragment}&run.duration=600`, undefined, { query });
      await page.waitForTimeout(2000);
      const a = await status(page); const t0 = Date.now();
      await page.waitForTimeout(4000);
      const b = await status(page);
      const wall = (Date.now() - t0) / 1000;
      figures[`${label} (SwiftShader frame rate)`] = +((b.sim_time - a.sim_time) / wall).toFixed(1);
      figures[`${label}: frames per second (SwiftShader)`] = +((b.frames - a.frames) / wall).toFixed(1);
      check(!b.paused && !b.last_error && b.preset === (fragment.match(/preset=([^&]+)/)?.[1] ?? b.preset),
        `${label}: still running after ${b.sim_time.toFixed(1)} s (${b.preset})`, b.last_error || "");
      check(b.sim_worker === (query === ""), `${label}: the run steps ${query ? "in the frame" : "in the simulation's worker"} (sim_worker ${b.sim_worker})`);
      await page.close();
    }
  } catch (err) {
    check(false, `lessons: ${err.message}`);
  } finally {
    await context.close();
  }
}

// A phone (390×844 CSS px): the views take the screen, a "Lesson" button in the top bar swaps in
// the lesson panel and back; the lesson runs and draws.
async function testPhone(base) {
  console.log("\n# phone (390×844, WebGL2)");
  const { context } = await launch(BASE_FLAGS, { width: 390, height: 844 });
  try {
    for (const id of ["spinup", "trms-pid", "quad-mission"]) {
      const { page, lines } = await openLesson(context, base, `lesson=${id}`);
      try {
        await page.waitForTimeout(2000);
        const st = await status(page);
        const view = widget(st, "view3d");
        check(view && view[2] <= 390 && view[2] > 300, `phone ${id}: the 3D view takes the width (${view && view[2].toFixed(0)} px)`);
        check(!widget(st, "lesson"), `phone ${id}: the lesson panel waits behind its button`);
        await clickWidget(page, "side_toggle");
        await page.waitForTimeout(500);
        const st2 = await status(page);
        check(!!widget(st2, "lesson") && !widget(st2, "view3d"), `phone ${id}: "Lesson" shows the lesson panel`);
        await page.screenshot({ path: path.join(outDir, `phone-${id}-lesson.png`) });
        await clickWidget(page, "side_toggle");
        await page.waitForTimeout(500);
        const st3 = await status(page);
        check(st3.sim_time > st.sim_time && !st3.last_error, `phone ${id}: runs (t = ${st3.sim_time.toFixed(1)} s)`);
        const drawn = await drawsIn(page, id, "view3d", `phone-${id}.png`);
        check(drawn.bladeLike > 100, `phone ${id}: 3D view draws (${drawn.bladeLike} coloured px)`);
        check(lines.filter(isError).length === 0, `phone ${id}: no console errors`, lines.join("\n"));
      } finally {
        await page.close();
      }
    }
  } catch (err) {
    check(false, `phone: ${err.message}`);
  } finally {
    await context.close();
  }
  // A small laptop (1024×600): the side panel, the 3D view and a plot of usable size, the top
  // bar within the width.
  console.log("\n# small laptop (1024×600, WebGL2)");
  const small = await launch(BASE_FLAGS, { width: 1024, height: 600 });
  try {
    const { page, lines } = await openLesson(small.context, base, "lesson=modes");
    await page.waitForTimeout(2000);
    const st = await status(page);
    const view = widget(st, "view3d"), plot = widget(st, "plot"), light = widget(st, "light"), lesson = widget(st, "lesson");
    await page.screenshot({ path: path.join(outDir, "laptop-1024x600-modes.png") });
    check(view && plot && lesson && view[2] > 500 && view[3] > 150 && plot[3] > 150 && plot[1] + 100 < 600,
      `1024×600: the lesson panel, a 3D view (${view && view.slice(2).map(Math.round).join("×")}) and a plot (${plot && plot.slice(2).map(Math.round).join("×")} px) on one screen`);
    check(!!light && light[0] + light[2] <= 1024, `1024×600: the top bar fits the width (its last control ends at ${light && Math.round(light[0] + light[2])} px)`);
    check(lines.filter(isError).length === 0, "1024×600: no console errors", lines.join("\n"));
    await page.close();
  } catch (err) {
    check(false, `small laptop: ${err.message}`);
  } finally {
    await small.context.close();
  }
}

// The page's wasm build against the golden runs the native tests hold to
// (core/tests/golden/runs.txt, see rotorlab::models::golden): every preset's channels after a
// short run, compared in the page by the same rule as natively; reports how many values are
// bit-identical.
async function testGolden(base, figures) {
  console.log("\n# golden runs (wasm against native)");
  const { context } = await launch(BACKENDS[0].flags);
  try {
    const { page } = await openLesson(context, base, "lesson=spinup");
    const table = fs.readFileSync(path.resolve(here, "../../core/tests/golden/runs.txt"), "utf8");
    const r = await page.evaluate((t) => window.rotorlab.goldenReport(t), table);
    check(!r.error && r.values > 500 && r.failures.length === 0,
      `golden: ${r.values} values of every preset's short run agree with native (${r.identical} bit-identical, largest relative difference ${(r.worst ?? 0).toExponential(1)} at ${r.worst_at || "-"})`,
      r.error || (r.failures || []).slice(0, 20).join("\n"));
    figures["golden runs: values, bit-identical, largest relative difference"] = `${r.values}, ${r.identical}, ${(r.worst ?? 0).toExponential(1)}`;
    await page.close();
  } catch (err) {
    check(false, `golden: ${err.message}`);
  } finally {
    await context.close();
  }
}

// scripts/serve.py serving `dir` (under `prefix`) on a free port.
function spawnServePy(dir, prefix = "/") {
  return spawn("python3", [path.resolve(here, "../../scripts/serve.py"), "--port", "0", "--directory", dir, "--prefix", prefix], { stdio: ["ignore", "pipe", "pipe"] });
}

// The port a spawned serve.py listens on, once it says so.
function listening(proc) {
  return new Promise((resolve, reject) => {
    let out = "";
    proc.stdout.on("data", (d) => { out += d; const m = out.match(/serving on (\d+)/); if (m) resolve(Number(m[1])); });
    proc.on("exit", (code) => reject(new Error(`serve.py exited with ${code}`)));
    setTimeout(() => reject(new Error("serve.py did not start within 10 s")), 10_000);
  });
}

// The README's server (scripts/serve.py, which scripts/serve.sh runs) sends the precompressed
// wasm that scripts/build_web.sh writes, and the page starts from it.
async function testCompressedServe(figures) {
  console.log("\n# scripts/serve.py: the precompressed wasm");
  const proc = spawnServePy(root);
  try {
    const port = await listening(proc);
    const { context } = await launch(BACKENDS[0].flags);
    try {
      const page = await context.newPage();
      let wasm = null;
      page.on("response", (r) => { if (r.url().endsWith("/rotorlab_web_bg.wasm")) wasm = r; });
      await page.goto(`http://127.0.0.1:${port}/#lesson=spinup`, { waitUntil: "load" });
      const st = await waitReady(page);
      const raw = fs.statSync(path.join(root, "pkg", "rotorlab_web_bg.wasm")).size;
      const encoding = wasm ? (wasm.headers()["content-encoding"] || "none") : "no response";
      const sent = wasm ? (await wasm.request().sizes()).responseBodySize : NaN;
      check(!st.pageError && /^(br|gzip)$/.test(encoding) && sent < raw / 2,
        `serve.py sends the wasm ${encoding}-compressed (${sent} of ${raw} bytes) and the page starts`);
      figures["wasm as scripts/serve.py sends it (bytes, encoding; raw bytes)"] = `${sent}, ${encoding}; ${raw}`;
    } finally {
      await context.close();
    }
  } catch (err) {
    check(false, `serve.py: ${err.message}`);
  } finally {
    proc.kill();
  }
}

// The deployable site (scripts/build_site.sh writes dist/) from a sub-path, as a project page
// is served: it starts, fetches only content-hashed files under that path (compressed), and,
// after the first visit, opens again with the server gone (its service worker's copy).
async function testDist(figures) {
  console.log("\n# dist/: the static site from a sub-path, then offline");
  const dist = path.resolve(here, "../../dist");
  if (!fs.existsSync(path.join(dist, "index.html"))) {
    check(false, "dist/ exists (scripts/build_site.sh writes it)");
    return;
  }
  const proc = spawnServePy(dist, "/rotorlab/");
  let alive = true;
  proc.on("exit", () => { alive = false; });
  try {
    const port = await listening(proc);
    const site = `http://127.0.0.1:${port}/rotorlab/`;
    const { context } = await launch(BACKENDS[0].flags);
    try {
      const page = await context.newPage();
      const log = recordConsole(page);
      const responses = [];
      page.on("response", (r) => responses.push(r));
      await page.goto(`${site}#lesson=spinup`, { waitUntil: "load" });
      const st = await waitReady(page);
      check(!st.pageError && st.lesson === "spinup", `dist/ from the sub-path /rotorlab/: the page starts (${st.pageError || st.lesson})`, log.join("\n"));
      const urls = responses.map((r) => r.url());
      const outside = urls.filter((u) => !u.startsWith(site) && !u.startsWith("data:"));
      const failed = responses.filter((r) => r.status() >= 400).map((r) => `${r.status()} ${r.url()}`);
      check(outside.length === 0 && failed.length === 0, `dist/: every request stays under the sub-path and succeeds (${urls.length} requests)`, [...outside, ...failed].join("\n"));
      const wasm = responses.find((r) => /\/pkg\/rotorlab_web_bg\.[0-9a-f]{12}\.wasm$/.test(r.url()));
      const hashed = ["main", "style", "rotorlab_web"].every((n) => urls.some((u) => new RegExp(`/${n}\\.[0-9a-f]{12}\\.(js|css)$`).test(u)));
      const encoding = wasm ? (wasm.headers()["content-encoding"] || "none") : "no response";
      check(!!wasm && hashed && /^(br|gzip)$/.test(encoding), `dist/: the wasm, the scripts and the styles have content-hashed names, the wasm comes ${encoding}-compressed`);
      const controlled = await page.evaluate(async () => {
        const reg = await Promise.race([navigator.serviceWorker.ready, new Promise((r) => setTimeout(() => r(null), 30_000))]);
        return !!(reg && reg.active);
      });
      check(controlled, "dist/: its service worker is active after the first visit");
      proc.kill();
      await new Promise((r) => setTimeout(r, 500));
      await context.setOffline(true);
      const t0 = Date.now();
      await page.reload({ waitUntil: "load" });
      const again = await waitReady(page);
      figures["dist/: offline reload to first frame (ms)"] = Date.now() - t0;
      check(!alive && !again.pageError && again.lesson === "spinup" && again.frames > 3,
        `dist/: with the server stopped and the browser offline, the page opens again from its offline copy (${again.pageError || again.lesson})`, log.join("\n"));
      check(log.filter(isError).length === 0, "dist/: no console errors", log.join("\n"));
    } finally {
      await context.close();
    }
  } catch (err) {
    check(false, `dist/: ${err.message}`);
  } finally {
    if (alive) proc.kill();
  }
}

const server = await serve();
const base = `http://127.0.0.1:${server.address().port}`;
const figures = {};
// BROWSER_ONLY=dist,lessons runs only those groups (while working on one; the test command runs all).
const only = process.env.BROWSER_ONLY ? process.env.BROWSER_ONLY.split(",") : null;
const want = (name) => !only || only.includes(name);
if (want("serve")) await testCompressedServe(figures);
if (want("dist")) await testDist(figures);
if (want("golden")) await testGolden(base, figures);
if (want("backends")) for (const backend of BACKENDS) await testBackend(base, backend, figures);
if (want("messages")) await testPageMessages(base);
if (want("lessons")) await testLessons(base, figures);
if (want("phone")) await testPhone(base);
server.close();
const wasm = path.join(root, "pkg", "rotorlab_web_bg.wasm");
if (fs.existsSync(wasm)) figures["wasm size (bytes)"] = fs.statSync(wasm).size;
console.log("\nfigures:", JSON.stringify(figures, null, 2));
console.log(`\nbrowser: ${passes} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
