//! The benchmark workloads, shared by the native binary (`src/bin/native.rs`) and the wasm
//! module (`bench.js` under Node). Each export runs one workload once and returns a checksum,
//! so the caller owns the timing loop (`std::time::Instant` natively, `performance.now()` in
//! Node) and both builds can be checked to compute the same numbers.
//!
//! Workloads, all on the `seed-spinup` preset (paper 000 §5.3.1), parsed once per process
//! (TOML parsing is in no timing):
//! - `spinup_steps(n)`: a fresh simulation, n fixed steps of its RK4 at dt = 1 ms.
//! - `linearize_once()`: the full helicopter linearized (A, B, C, D by central differences) at
//!   its initial state with Ω set to 44.4 rad/s, then the eigen-decomposition of A.
//! - `eigen_once()`: the eigen-decomposition of that A alone (a diagnostic split).
//! - `locus(points)`: a root locus over Ω = 10 … 44.4 rad/s in the rotating frame (scenario
//!   rebuilt, linearized, decomposed, labeled and branch-tracked per point).
//! - `locus_full(points)`: the same locus of the fully articulated variant (flap, lag and
//!   feather hinges on every main blade, the tail rotor on: 58 states), the locus
//!   target.
//! - `StreamBench::columns(n)`: n streaming spectrogram column updates, each 10 samples pushed
//!   into a 1024-sample Hann `StreamingSpectrogram` at hop 10.

use rotorlab::analysis::{
    Frame, LinearModel, OMEGA_KEY, OperatingPoint, Spacing, SweepSpec, eigen_decomposition,
    linearize_scenario, scenario_locus,
};
use rotorlab::models::helicopter::Simulation;
use rotorlab::scenario::Scenario;
use rotorlab::signal::{StftConfig, StreamingSpectrogram, Window};
use std::sync::OnceLock;
use wasm_bindgen::prelude::*;

/// Sample rate of the streaming signal, Hz.
const FS: f64 = 1000.0;
/// Length of the synthetic run-up signal, samples (44.4 s at 1 kHz).
const SAMPLES: usize = 44_400;
/// Window length of the streaming STFT, samples.
const WINDOW: usize = 1024;
/// Hop of the streaming STFT, samples: one column per 10 samples pushed.
const HOP: usize = 10;

/// The parsed seed-spinup preset, shared by all calls (parsing is not part of any workload).
fn seed() -> Result<&'static Scenario, String> {
    static SEED: OnceLock<Result<Scenario, String>> = OnceLock::new();
    SEED.get_or_init(|| {
        Scenario::preset("seed-spinup").map_err(|e| format!("seed-spinup preset: {e}"))
    })
    .as_ref()
    .map_err(Clone::clone)
}

/// The seed-spinup preset with the rotor speed setpoint at 44.4 rad/s (the end of the
/// spin-up), parsed once.
fn seed_at_full_speed() -> Result<&'static Scenario, String> {
    static SEED_FULL: OnceLock<Result<Scenario, String>> = OnceLock::new();
    SEED_FULL
        .get_or_init(|| {
            let mut s = seed()?.clone();
            s.set(OMEGA_KEY, "44.4")
                .map_err(|e| format!("{OMEGA_KEY}: {e}"))?;
            Ok(s)
        })
        .as_ref()
        .map_err(Clone::clone)
}

/// The linear model of the full seed-spinup helicopter at Ω = 44.4 rad/s, computed once (the
/// input of the eigen-decomposition-only workload).
fn seed_linear_model() -> Result<&'static LinearModel, String> {
    static MODEL: OnceLock<Result<LinearModel, String>> = OnceLock::new();
    MODEL
        .get_or_init(|| {
            linearize_scenario(seed_at_full_speed()?, OperatingPoint::Initial)
                .map_err(|e| format!("{e}"))
        })
        .as_ref()
        .map_err(Clone::clone)
}

/// Number of fixed steps of the full seed-spinup run (duration / dt, 44 400 at 44.4 s and 1 ms).
pub fn spinup_full_steps_native() -> Result<usize, String> {
    let s = seed()?;
    Ok((s.run.duration / s.run.dt).round() as usize)
}

/// Runs a fresh seed-spinup simulation (built from the parsed preset, included in the time)
/// for `n` steps; returns the final rotor speed, rad/s.
pub fn spinup_steps_native(n: usize) -> Result<f64, String> {
    let mut sim = Simulation::new(seed()?).map_err(|e| format!("simulation: {e}"))?;
    for _ in 0..n {
        sim.step().map_err(|e| format!("step: {e}"))?;
    }
    Ok(sim.rotor_speed())
}

/// Linearizes the full seed-spinup helicopter at Ω = 44.4 rad/s (model built from the parsed
/// scenario, A, B, C, D by central differences) and decomposes A (eigenvalues and
/// eigenvectors); returns the sum of the eigenvalues' real parts plus the number of states
/// (a checksum).
pub fn linearize_once_native() -> Result<f64, String> {
    let lm = linearize_scenario(seed_at_full_speed()?, OperatingPoint::Initial)
        .map_err(|e| format!("{e}"))?;
    let eig = eigen_decomposition(&lm.a).map_err(|e| format!("{e}"))?;
    Ok(eig.values.iter().map(|l| l.re).sum::<f64>() + lm.n_states() as f64)
}

/// The eigen-decomposition alone (eigenvalues and eigenvectors) of the seed-spinup A at
/// Ω = 44.4 rad/s; the same checksum as [`linearize_once_native`].
pub fn eigen_once_native() -> Result<f64, String> {
    let lm = seed_linear_model()?;
    let eig = eigen_decomposition(&lm.a).map_err(|e| format!("{e}"))?;
    Ok(eig.values.iter().map(|l| l.re).sum::<f64>() + lm.n_states() as f64)
}

/// The fully articulated variant of the preset at full speed (the core's `analysis` bench's
/// 58-state model: pitch-link stiffness 1e5 N·m/rad, lag damper 2000 N·m·s/rad), parsed once.
fn seed_full_articulated() -> Result<&'static Scenario, String> {
    static FULL: OnceLock<Result<Scenario, String>> = OnceLock::new();
    FULL.get_or_init(|| {
        let mut s = seed_at_full_speed()?.clone();
        for (k, v) in [
            ("rotor.flap.mode", "free"),
            ("rotor.lag.mode", "free"),
            ("rotor.feather.mode", "free"),
            ("rotor.feather.stiffness", "1e5"),
            ("rotor.lag.damping", "2000"),
            ("tail_rotor.enabled", "true"),
        ] {
            s.set(k, v).map_err(|e| format!("{k}: {e}"))?;
        }
        Ok(s)
    })
    .as_ref()
    .map_err(Clone::clone)
}

/// A root locus of `points` values of Ω from 10 to 44.4 rad/s (rotating frame, initial
/// state), on one thread; returns the sum over all points of the eigenvalues' real parts (a
/// checksum).
pub fn locus_native(points: usize) -> Result<f64, String> {
    locus_of(seed_at_full_speed()?, points)
}

/// [`locus_native`] of the fully articulated 58-state variant.
pub fn locus_full_native(points: usize) -> Result<f64, String> {
    locus_of(seed_full_articulated()?, points)
}

/// The root locus of `scenario` over `points` values of Ω on one thread; a checksum.
fn locus_of(scenario: &Scenario, points: usize) -> Result<f64, String> {
    let spec = SweepSpec {
        param: OMEGA_KEY.into(),
        from: 10.0,
        to: 44.4,
        steps: points,
        spacing: Spacing::Linear,
    };
    let mut sweep = scenario_locus(
        scenario,
        spec,
        OperatingPoint::Initial,
        Frame::Rotating,
    )
    .map_err(|e| format!("{e}"))?;
    // One thread natively too, so that the ratio compares the code and not the core count
    // (wasm has no threads).
    sweep.finish_on(1).map_err(|e| format!("{e}"))?;
    let pts = sweep.into_points();
    Ok(pts.iter().flat_map(|p| p.modes.iter()).map(|m| m.re).sum())
}

/// 1/rev + 4/rev + 10.5/rev of a rotor spun up at 1 rad/s², plus seeded uniform noise (the
/// signal of the core's `signal` benchmark).
fn run_up_signal() -> Vec<f64> {
    let mut state: u64 = 0x5eed;
    (0..SAMPLES)
        .map(|i| {
            let t = i as f64 / FS;
            let theta = 0.5 * t * t;
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let noise = (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0;
            0.8 * theta.cos()
                + 0.3 * (4.0 * theta).cos()
                + 0.1 * (10.5 * theta).cos()
                + 0.05 * noise
        })
        .collect()
}

/// A streaming spectrogram (Hann, 1024 samples, hop 10, 512 columns kept) primed with its first
/// full window, and the signal it is fed from.
#[wasm_bindgen]
pub struct StreamBench {
    stream: StreamingSpectrogram,
    signal: Vec<f64>,
    pos: usize,
}

impl StreamBench {
    /// Builds and primes the stream (the first 1024 samples pushed).
    pub fn new_native() -> Result<StreamBench, String> {
        let config = StftConfig::new(Window::Hann, WINDOW, FS).with_hop(HOP);
        let mut stream =
            StreamingSpectrogram::new(config, 512, 0.0).map_err(|e| format!("stream: {e}"))?;
        let signal = run_up_signal();
        stream
            .push(&signal[..WINDOW])
            .map_err(|e| format!("push: {e}"))?;
        Ok(StreamBench {
            stream,
            signal,
            pos: WINDOW,
        })
    }

    /// Pushes 10 samples `n` times (n column updates, wrapping around the signal); returns the
    /// number of columns completed.
    pub fn columns_native(&mut self, n: usize) -> Result<f64, String> {
        let mut done = 0;
        for _ in 0..n {
            if self.pos + HOP > self.signal.len() {
                self.pos = WINDOW;
            }
            done += self
                .stream
                .push(&self.signal[self.pos..self.pos + HOP])
                .map_err(|e| format!("push: {e}"))?;
            self.pos += HOP;
        }
        Ok(done as f64)
    }
}

#[wasm_bindgen]
impl StreamBench {
    /// Builds and primes the stream (the first 1024 samples pushed).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<StreamBench, JsError> {
        StreamBench::new_native().map_err(|e| JsError::new(&e))
    }

    /// Pushes 10 samples `n` times; returns the number of columns completed.
    pub fn columns(&mut self, n: usize) -> Result<f64, JsError> {
        self.columns_native(n).map_err(|e| JsError::new(&e))
    }
}

/// Number of fixed steps of the full seed-spinup run.
#[wasm_bindgen]
pub fn spinup_full_steps() -> Result<usize, JsError> {
    spinup_full_steps_native().map_err(|e| JsError::new(&e))
}

/// Runs a fresh seed-spinup simulation for `n` steps; returns the final rotor speed, rad/s.
#[wasm_bindgen]
pub fn spinup_steps(n: usize) -> Result<f64, JsError> {
    spinup_steps_native(n).map_err(|e| JsError::new(&e))
}

/// The eigen-decomposition alone of the seed-spinup A at Ω = 44.4 rad/s; a checksum.
#[wasm_bindgen]
pub fn eigen_once() -> Result<f64, JsError> {
    eigen_once_native().map_err(|e| JsError::new(&e))
}

/// One linearization plus eigen-decomposition of the full seed-spinup helicopter; a checksum.
#[wasm_bindgen]
pub fn linearize_once() -> Result<f64, JsError> {
    linearize_once_native().map_err(|e| JsError::new(&e))
}

/// A root locus of `points` values of Ω from 10 to 44.4 rad/s; a checksum.
#[wasm_bindgen]
pub fn locus(points: usize) -> Result<f64, JsError> {
    locus_native(points).map_err(|e| JsError::new(&e))
}

/// The same root locus of the fully articulated 58-state variant; a checksum.
#[wasm_bindgen]
pub fn locus_full(points: usize) -> Result<f64, JsError> {
    locus_full_native(points).map_err(|e| JsError::new(&e))
}
