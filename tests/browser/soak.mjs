// The page under load and bad input (a long check, not part of the test command; the README names
// it). Needs the release web build in www/ (`scripts/build_web.sh release`). Two parts:
//   1. Bad links: each fragment of BAD_LINKS (NaN, negative and huge values, unknown keys, garbage,
//      a 100 kB fragment, an absurd blade number) must open a running page that shows a readable
//      message (no page error, no console error, no 300-digit number, simulated time advancing).
//   2. Soak: the spin-up lesson at top speed for SOAK_MINUTES (default 10) in headless Chromium
//      (SwiftShader WebGL2): samples every 20 s of the wasm memory, the JS heap, the frame rate,
//      the app's CPU per frame and the real-time factor; fails on any console error, a stopped
//      run, memory that keeps growing (wasm memory grown after the first quarter, or a JS heap
//      slope above 1 MB/min) or a frame time that grows (last quarter's median CPU per frame above
//      1.5× the second quarter's). Prints the figures.
import { BASE_FLAGS, serve, launch, recordConsole, isError, waitReady, status, median, slope, startRun } from "./harness.mjs";

const MINUTES = Number(process.env.SOAK_MINUTES || 10);
const SAMPLE_S = 20;

const BAD_LINKS = [
  "lesson=spinup&rotor.blade.mass=NaN",
  "lesson=spinup&rotor.blade.mass=-31",
  "lesson=spinup&rotor.speed.omega_set=1e300",
  "lesson=spinup&fuselage.mass=1e400",
  "lesson=spinup&no.such.key=3",
  "lesson=spinup&rotor.blades.1000000000.mass=31",
  "lesson=nope&preset=nope&speed=-1&omega=abc",
  "%%%&&==&=&lesson&%zz",
  "lesson=spinup&rotor.blade.mass=" + "9".repeat(100_000),
  "lesson=ground-resonance&rotor.lag.damping=-1e300&stand.stiffness_x=inf",
];

let failures = 0;
function check(cond, what, context = "") {
  if (cond) console.log(`  ok   ${what}`);
  else { failures++; console.log(`  FAIL ${what}${context ? "\n" + context : ""}`); }
}

async function badLinks(context, base) {
  console.log("\n# bad links");
  let refused = 0;
  for (const fragment of BAD_LINKS) {
    const page = await context.newPage();
    const log = recordConsole(page);
    const shown = fragment.length > 80 ? `${fragment.slice(0, 60)}… (${fragment.length} characters)` : fragment;
    try {
      await page.goto(`${base}/#${fragment}`, { waitUntil: "load" });
      const st = await waitReady(page);
      await startRun(page);
      await page.waitForTimeout(1500);
      const later = await status(page);
      const message = later.last_error || st.last_error || "";
      if (message) refused++;
      check(!st.pageError && message.length > 0 && message.length < 400 && !/\d{30}/.test(message),
        `${shown}: a readable message ("${message.slice(0, 160)}")`);
      check(later.frames > st.frames && later.sim_time > st.sim_time && !later.paused,
        `${shown}: the page keeps running (t ${st.sim_time.toFixed(2)} → ${later.sim_time.toFixed(2)} s)`);
      check(!log.some(isError), `${shown}: no console errors`, log.join("\n"));
    } catch (err) {
      check(false, `${shown}: ${err.message}`, log.join("\n"));
    } finally {
      await page.close();
    }
  }
  return { tried: BAD_LINKS.length, refused };
}

async function soak(context, base) {
  console.log(`\n# soak: spin-up at top speed for ${MINUTES} min`);
  const page = await context.newPage();
  const log = recordConsole(page);
  await page.goto(`${base}/#lesson=spinup&speed=max&run.duration=90000`, { waitUntil: "load" });
  const first = await waitReady(page);
  check(!first.pageError, "the page starts", first.pageError || "");
  await startRun(page);
  const rows = [];
  const t0 = Date.now();
  while ((Date.now() - t0) / 60_000 < MINUTES) {
    const cpu = [];
    for (let i = 0; i < 10; i++) { cpu.push((await status(page)).frame_cpu_ms); await page.waitForTimeout(100); }
    const st = await status(page);
    const mem = await page.evaluate(() => ({ wasm: window.rotorlab.memoryBytes(), heap: performance.memory ? performance.memory.usedJSHeapSize : 0 }));
    rows.push({ min: (Date.now() - t0) / 60_000, frames: st.frames, sim: st.sim_time, cpu: median(cpu), rtf: st.real_time_factor, stopped: st.paused || !!st.last_error, error: st.last_error, ...mem });
    const r = rows[rows.length - 1];
    console.log(`  ${r.min.toFixed(1)} min: t = ${r.sim.toFixed(0)} s, ${(r.wasm / 2 ** 20).toFixed(1)} MiB wasm, ${(r.heap / 2 ** 20).toFixed(1)} MiB JS heap, ${r.cpu.toFixed(1)} ms CPU per frame, ${r.rtf.toFixed(1)}× real time`);
    if (r.stopped) break;
    await page.waitForTimeout(SAMPLE_S * 1000);
  }
  const q = Math.max(1, Math.floor(rows.length / 4));
  const mins = rows.map((r) => r.min);
  const heapSlope = slope(mins, rows.map((r) => r.heap / 2 ** 20));
  const wasmAfterWarmup = rows[rows.length - 1].wasm - rows[Math.min(q, rows.length - 1)].wasm;
  // A soak too short for quarters (SOAK_MINUTES under a minute) compares all its samples.
  const early = rows.slice(q, 2 * q), late = rows.slice(-q);
  const cpuEarly = median((early.length ? early : rows).map((r) => r.cpu));
  const cpuLate = median((late.length ? late : rows).map((r) => r.cpu));
  const wall = (Date.now() - t0) / 1000;
  const fps = (rows[rows.length - 1].frames - rows[0].frames) / (60 * (rows[rows.length - 1].min - rows[0].min) || 1);
  const last = rows[rows.length - 1];
  check(!last.stopped, `still running after ${(wall / 60).toFixed(1)} min (simulated ${last.sim.toFixed(0)} s)`, last.error || "");
  check(wasmAfterWarmup === 0, `wasm memory flat after the first quarter (grew by ${wasmAfterWarmup} bytes)`);
  check(heapSlope < 1, `JS heap slope ${heapSlope.toFixed(3)} MiB/min`);
  check(cpuLate <= 1.5 * cpuEarly, `CPU per frame ${cpuEarly.toFixed(2)} ms (second quarter) → ${cpuLate.toFixed(2)} ms (last quarter)`);
  check(!log.some(isError), "no console errors", log.join("\n"));
  await page.close();
  return {
    "soak minutes": +(wall / 60).toFixed(1),
    "simulated seconds": +last.sim.toFixed(0),
    "wasm memory (MiB), start / end": `${(rows[0].wasm / 2 ** 20).toFixed(1)} / ${(last.wasm / 2 ** 20).toFixed(1)}`,
    "wasm memory growth after the first quarter (bytes)": wasmAfterWarmup,
    "JS heap slope (MiB/min)": +heapSlope.toFixed(3),
    "CPU per frame, second / last quarter (ms)": `${cpuEarly.toFixed(2)} / ${cpuLate.toFixed(2)}`,
    "frames per second (SwiftShader)": +fps.toFixed(1),
    "real-time factor at the end": +last.rtf.toFixed(1),
  };
}

const server = await serve();
const base = `http://127.0.0.1:${server.address().port}`;
const { context } = await launch([...BASE_FLAGS, "--enable-precise-memory-info"]);
const figures = {};
try {
  Object.assign(figures, { "bad links": await badLinks(context, base) });
  Object.assign(figures, await soak(context, base));
} catch (err) {
  check(false, err.message);
} finally {
  await context.close();
  server.close();
}
console.log("\nfigures:", JSON.stringify(figures, null, 2));
console.log(failures === 0 ? "\nsoak: all checks passed" : `\nsoak: ${failures} check(s) FAILED`);
process.exit(failures === 0 ? 0 : 1);
