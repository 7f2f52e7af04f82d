// Boots the RotorLab wasm app on the canvas and keeps the page honest about its state:
// a loading indicator while the wasm downloads, and a readable message (never a dead canvas)
// when the browser has no WebGPU or WebGL2, when loading fails (with a retry), or when the app
// panics. `window.rotorlab` exposes the app's status for the browser tests. The live simulation
// steps in a Web Worker (sim_worker.js) beside the drawing; `?worker=0` in the address, or a
// browser without module workers, keeps it in the page's frame loop.
import init, { WebHandle } from "./pkg/rotorlab_web.js";

const canvas = document.getElementById("rotorlab_canvas");
const loading = document.getElementById("loading");
const loadingText = document.getElementById("loading_text");

function showMessage(title, detail, code, retry) {
  loading.classList.add("hidden");
  document.getElementById("message_title").textContent = title;
  document.getElementById("message_detail").textContent = detail;
  const pre = document.getElementById("message_code");
  pre.textContent = code || "";
  pre.classList.toggle("hidden", !code);
  const button = document.getElementById("message_retry");
  button.classList.toggle("hidden", !retry);
  button.onclick = () => window.location.reload();
  document.getElementById("message").classList.remove("hidden");
  window.rotorlabPageError = title;
}

function browserHasGraphics() {
  if (navigator.gpu) return true;
  try {
    return !!document.createElement("canvas").getContext("webgl2");
  } catch (_) {
    return false;
  }
}

// The simulation's worker, or null where it cannot be had (the app then steps in the frame).
function simulationWorker() {
  if (new URLSearchParams(window.location.search).get("worker") === "0") return null;
  try {
    return new Worker(new URL("./sim_worker.js", import.meta.url), { type: "module" });
  } catch (err) {
    console.warn("RotorLab steps its simulation in the page: no worker could be started:", err);
    return null;
  }
}

async function boot() {
  if (!browserHasGraphics()) {
    showMessage(
      "This browser cannot draw RotorLab",
      "RotorLab needs WebGPU or WebGL2, and this browser offers neither. Try a current Chrome, Edge, Firefox or Safari, or turn on hardware acceleration.",
      "", false);
    return;
  }
  let wasm;
  try {
    wasm = await init();
  } catch (err) {
    showMessage(
      "RotorLab could not be downloaded",
      "The simulator's code did not load. Check your connection and try again.",
      String(err), true);
    return;
  }
  loadingText.textContent = "Starting the simulator…";
  const handle = new WebHandle();
  window.rotorlab = {
    status: () => JSON.parse(handle.status()),
    hasPanicked: () => handle.has_panicked(),
    panicMessage: () => handle.panic_message(),
    // The wasm linear memory, bytes (it only grows: flat means no leak), for the soak check.
    memoryBytes: () => wasm.memory.buffer.byteLength,
    // Every preset's golden run as this wasm build computes it, against the native table.
    goldenReport: (table) => JSON.parse(handle.golden_report(table)),
  };
  const watch = setInterval(() => {
    if (handle.has_panicked()) {
      clearInterval(watch);
      showMessage(
        "RotorLab stopped with an internal error",
        "Something went wrong inside the simulator. Reload the page to start again; the link keeps your settings.",
        handle.panic_message() || "", true);
      return;
    }
    if (window.rotorlab.status().ready) loading.classList.add("hidden");
  }, 200);
  try {
    await handle.start(canvas, simulationWorker());
  } catch (err) {
    clearInterval(watch);
    showMessage(
      "RotorLab could not start its 3D view",
      "No WebGPU or WebGL2 device could be created in this browser.",
      String(err && err.message ? err.message : err), false);
  }
}

// The deployable site (scripts/build_site.sh) marks its page data-offline="yes" and ships a
// service worker that keeps its files for offline use; the development build (www/) has none.
function registerOffline() {
  if (document.documentElement.dataset.offline !== "yes" || !("serviceWorker" in navigator)) return;
  navigator.serviceWorker.register("./sw.js").catch((err) => {
    // Not fatal: the page works online without it (e.g. a file:// or http://LAN address).
    console.warn("RotorLab works online only here: the offline copy could not be set up:", err);
  });
}

registerOffline();
boot();
