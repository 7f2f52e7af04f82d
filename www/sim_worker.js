// The page's live simulation, beside the drawing: this worker loads the same wasm as the page
// and runs its WorkerStepper (web/src/remote.rs). The page sends commands (JSON text: start,
// continue, reset, grant steps, rewind to the state shown on a pause, inputs); the worker takes
// the granted steps in slices of a few milliseconds, yielding between slices so that new
// commands are heard, and posts back each slice's batch with its float arrays transferred. An
// error or a panic is posted as {error} and ends the worker's part; the page shows it. Code
// that does not load is posted as {unavailable}: the page then steps its runs itself.
import init, { WorkerStepper, worker_panic_message } from "./pkg/rotorlab_web.js";

const SLICE_MS = 8;
const inbox = [];
let stepper = null;
let failed = false;
let scheduled = false;

// A zero-delay yield (setTimeout would be clamped to 4 ms after a few nested calls).
const tick = new MessageChannel();
tick.port1.onmessage = () => {
  scheduled = false;
  run();
};

function schedule() {
  if (!scheduled && stepper && !failed) {
    scheduled = true;
    tick.port2.postMessage(0);
  }
}

function fail(err) {
  failed = true;
  const panic = worker_panic_message();
  const detail = panic || String(err && err.message ? err.message : err);
  postMessage({ error: `The simulation stopped with an internal error: ${detail}` });
}

function run() {
  try {
    while (inbox.length > 0) stepper.command(inbox.shift());
    const batch = stepper.run(SLICE_MS);
    if (batch) postMessage(batch, [batch.rows.buffer, batch.tips.buffer, batch.state.buffer]);
    if (stepper.busy()) schedule();
  } catch (err) {
    fail(err);
  }
}

onmessage = (event) => {
  if (failed) return;
  inbox.push(event.data);
  schedule();
};

init().then(
  () => {
    stepper = new WorkerStepper();
    schedule();
  },
  (err) => {
    failed = true;
    postMessage({ unavailable: `its worker's code did not load (${err})` });
  },
);
