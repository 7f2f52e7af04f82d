// Wasm timings of the benchmark workloads under Node, timed with performance.now(); the same
// protocol as src/bin/native.rs. Usage: node bench.js [REPS] (default 11), after
// `wasm-pack build --release --target nodejs --no-pack --no-typescript` has written pkg/.
// Each workload is warmed up (called until 0.3 s and at least 2 calls have passed, so V8 has
// tiered the hot functions up from Liftoff to TurboFan), then timed REPS times; a repetition is
// `batch` calls and its time is divided by the units of work done. Prints the same lines as
// the native binary: name<TAB>median_ms<TAB>min_ms<TAB>max_ms<TAB>reps<TAB>checksum.
'use strict';
const path = require('node:path');
const { performance } = require('node:perf_hooks');
// PKG selects the wasm-pack output folder (default ./pkg), e.g. a wasm-opt'ed copy.
const w = require(path.resolve(__dirname, process.env.PKG || 'pkg', 'rotorlab_wasm_bench.js'));

const STREAM_BATCH = 4000; // streaming column updates per call (as native.rs)
const LINEARIZE_BATCH = 50; // linearizations per timed repetition (as native.rs)
const LOCUS_POINTS = 200;
const WARMUP_MS = 300;

const reps = process.argv[2] === undefined ? 11 : Number(process.argv[2]);
if (!Number.isInteger(reps) || reps < 1) {
  console.error('bench.js: REPS must be an integer >= 1');
  process.exit(1);
}

const fmt = (x) => x.toFixed(6);

function report(name, ms, n, checksum) {
  ms.sort((a, b) => a - b);
  console.log([name, fmt(ms[Math.floor(ms.length / 2)]), fmt(ms[0]), fmt(ms[ms.length - 1]),
    n, checksum].join('\t'));
}

function time(name, batch, units, f) {
  const warm = performance.now();
  let calls = 0;
  let checksum = 0;
  while (calls < 2 || performance.now() - warm < WARMUP_MS) {
    checksum = f();
    calls++;
  }
  const ms = [];
  for (let i = 0; i < reps; i++) {
    const t0 = performance.now();
    for (let j = 0; j < batch; j++) checksum = f();
    ms.push((performance.now() - t0) / (batch * units));
  }
  report(name, ms, reps, checksum.toExponential(12));
}

const steps = w.spinup_full_steps();
time('spinup_44.4s_rk4', 1, 1, () => w.spinup_steps(steps));
time('linearize+eigen', LINEARIZE_BATCH, 1, () => w.linearize_once());
time('eigen_only', LINEARIZE_BATCH, 1, () => w.eigen_once());
time('locus_200', 1, 1, () => w.locus(LOCUS_POINTS));
time('locus_200_58_states', 1, 1, () => w.locus_full(LOCUS_POINTS));
const stream = new w.StreamBench();
time('stream_column', 1, STREAM_BATCH, () => stream.columns(STREAM_BATCH));
// One column per call, each call timed alone: the JS↔wasm call overhead included, and the
// spread (max) shows the occasional GC or timer hiccup. 2000 calls.
{
  for (let i = 0; i < 1000; i++) stream.columns(1);
  const ms = [];
  for (let i = 0; i < 2000; i++) {
    const t0 = performance.now();
    stream.columns(1);
    ms.push(performance.now() - t0);
  }
  report('stream_column_single_call', ms, ms.length, '1');
}
