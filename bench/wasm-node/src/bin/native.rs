//! Native timings of the benchmark workloads (the same functions the wasm module exports).
//! Usage: `native [REPS]` (default 11). Each workload is warmed up (called until 0.3 s and at
//! least 2 calls have passed), then timed REPS times; a repetition is `batch` calls and its
//! time is divided by the units of work done
//! (calls, or columns for the streaming workload). Prints one line per workload:
//! `name<TAB>median_ms<TAB>min_ms<TAB>max_ms<TAB>reps<TAB>checksum`, the format `bench.js`
//! prints too, so `run.sh` can join the two.

use rotorlab_wasm_bench::{
    StreamBench, eigen_once_native, linearize_once_native, locus_full_native, locus_native,
    spinup_full_steps_native, spinup_steps_native,
};
use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

/// Streaming column updates per timed repetition.
const STREAM_BATCH: usize = 4000;
/// Linearizations (or eigen-decompositions) per timed repetition.
const LINEARIZE_BATCH: usize = 50;
/// Root-locus points.
const LOCUS_POINTS: usize = 200;
/// Minimum warm-up time per workload, s.
const WARMUP_S: f64 = 0.3;

/// Warms `f` up, then times `reps` repetitions of `batch` calls; prints the median, min and
/// max time (ms) per unit of work (a call does `units` units) and the last checksum.
fn time(
    name: &str,
    reps: usize,
    batch: usize,
    units: usize,
    mut f: impl FnMut() -> Result<f64, String>,
) -> Result<(), String> {
    let warm = Instant::now();
    let mut calls = 0;
    let mut checksum = 0.0;
    while calls < 2 || warm.elapsed().as_secs_f64() < WARMUP_S {
        checksum = black_box(f()?);
        calls += 1;
    }
    let mut ms = Vec::with_capacity(reps);
    for _ in 0..reps {
        let start = Instant::now();
        for _ in 0..batch {
            checksum = black_box(f()?);
        }
        ms.push(start.elapsed().as_secs_f64() * 1e3 / (batch * units) as f64);
    }
    ms.sort_by(f64::total_cmp);
    println!(
        "{name}\t{:.6}\t{:.6}\t{:.6}\t{reps}\t{checksum:.12e}",
        ms[ms.len() / 2],
        ms[0],
        ms[ms.len() - 1]
    );
    Ok(())
}

fn run(reps: usize) -> Result<(), String> {
    let steps = spinup_full_steps_native()?;
    time("spinup_44.4s_rk4", reps, 1, 1, || {
        spinup_steps_native(steps)
    })?;
    time(
        "linearize+eigen",
        reps,
        LINEARIZE_BATCH,
        1,
        linearize_once_native,
    )?;
    time("eigen_only", reps, LINEARIZE_BATCH, 1, eigen_once_native)?;
    time("locus_200", reps, 1, 1, || locus_native(LOCUS_POINTS))?;
    time("locus_200_58_states", reps, 1, 1, || {
        locus_full_native(LOCUS_POINTS)
    })?;
    let mut stream = StreamBench::new_native()?;
    // One call pushes STREAM_BATCH × 10 samples; the time is per column.
    time("stream_column", reps, 1, STREAM_BATCH, || {
        stream.columns_native(STREAM_BATCH)
    })?;
    Ok(())
}

fn main() -> ExitCode {
    let reps = match std::env::args().nth(1).map(|a| a.parse::<usize>()) {
        None => 11,
        Some(Ok(r)) if r >= 1 => r,
        Some(_) => {
            eprintln!("native: REPS must be an integer >= 1");
            return ExitCode::FAILURE;
        }
    };
    match run(reps) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("native: {e}");
            ExitCode::FAILURE
        }
    }
}
