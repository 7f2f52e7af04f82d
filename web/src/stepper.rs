//! The stepping side of a live run that runs beside the drawing (in the page, a Web Worker; see
//! `remote.rs`): it owns a [`Simulation`], takes the steps the page grants it as fast as it can,
//! and hands back batches of what the page records: a channel row and blade 1's tip at the
//! history rate, the latest state, and whether the run stopped or finished. The page's
//! [`crate::runner::SimRunner`] keeps the histories, the spectrogram and a copy of the
//! simulation for the 3D view, set to each batch's state.
//!
//! Commands and batches are plain data (serde), so the transport is a detail: `postMessage` in
//! the page, a direct call in the tests.

use rotorlab::models::Linearizable as _;
use rotorlab::models::helicopter::Simulation;
use rotorlab::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// What the page tells the stepping side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Command {
    /// A new run at t = 0.
    Start {
        /// The run's number (batches of an older one are dropped).
        epoch: u64,
        /// The scenario, as TOML.
        scenario: String,
        /// Steps per history row.
        record_stride: u64,
        /// End of the run, s.
        duration: f64,
    },
    /// The same run goes on with a changed scenario of the same state shape, from the state the
    /// page shows (the steps taken beyond it were not shown and are dropped), numbered anew.
    Continue {
        /// The changed scenario, as TOML.
        scenario: String,
        /// End of the run, s.
        duration: f64,
        /// The run's new number (batches sent before this one are dropped).
        epoch: u64,
        /// Simulated time the page shows, s.
        time: f64,
        /// State the page shows.
        state: Vec<f64>,
        /// Steps since the last history row at that state.
        steps_since_record: u64,
    },
    /// Back to t = 0 with the same model.
    Reset {
        /// The run's new number.
        epoch: u64,
    },
    /// More steps may be taken.
    Grant {
        /// Steps granted.
        steps: u64,
        /// The most steps owed at once, after this grant: a stepping side that falls behind
        /// does not leap ahead later.
        cap: u64,
    },
    /// No more steps until the next grant, and back to the state the page shows (the page
    /// paused: the steps taken beyond it were not shown and are dropped).
    Rewind {
        /// The run's new number (batches sent before this one are dropped).
        epoch: u64,
        /// Simulated time the page shows, s.
        time: f64,
        /// State the page shows.
        state: Vec<f64>,
        /// Steps since the last history row at that state.
        steps_since_record: u64,
    },
    /// The model's inputs (the manual multirotor's sticks).
    Inputs(Vec<f64>),
}

/// What the stepping side hands back.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Batch {
    /// The run it belongs to (batches of an older epoch are dropped).
    pub epoch: u64,
    /// Steps taken since the last batch.
    pub steps: u64,
    /// Channel rows at the history rate, one after the other.
    pub rows: Vec<f64>,
    /// Blade 1's tip at each row: time s and world position m (t, x, y, z), for a bladed rotor.
    pub tips: Vec<f64>,
    /// Simulated time after the last step, s.
    pub time: f64,
    /// State after the last step.
    pub state: Vec<f64>,
    /// Why the run stopped (a blow-up), if it did.
    pub stopped: Option<String>,
    /// The run reached its duration.
    pub finished: bool,
}

impl Batch {
    /// A batch of run `epoch` with nothing in it yet.
    fn empty(epoch: u64) -> Self {
        Self {
            epoch,
            ..Self::default()
        }
    }
}

/// The most history rows in one batch: a slice that reaches them ends early, so that a batch
/// stays small (about 100 KiB at 50 channels) however fast the model steps.
pub const MAX_BATCH_ROWS: usize = 256;

/// The stepping side's simulation and what it owes the page.
#[derive(Default)]
pub struct Stepper {
    sim: Option<Simulation>,
    epoch: u64,
    owed: u64,
    record_stride: u64,
    steps_since_record: u64,
    duration: f64,
    stopped: Option<String>,
    finished: bool,
    sample: Vec<f64>,
    batch: Batch,
    /// A status change (start, reset, stop) the page has not heard of yet.
    news: bool,
}

impl Stepper {
    /// Applies one command. Errors: a scenario that does not parse or build (the page built the
    /// same scenario before sending it, so this is a bug, reported in words).
    pub fn handle(&mut self, command: Command) -> Result<(), String> {
        match command {
            Command::Start {
                epoch,
                scenario,
                record_stride,
                duration,
            } => {
                let s = Scenario::from_toml(&scenario).map_err(|e| e.to_string())?;
                let sim = Simulation::new(&s).map_err(|e| e.to_string())?;
                self.sample = vec![0.0; sim.channel_names().len()];
                self.sim = Some(sim);
                self.epoch = epoch;
                self.record_stride = record_stride.max(1);
                self.duration = duration;
                self.restart();
            }
            Command::Continue {
                scenario,
                duration,
                epoch,
                time,
                state,
                steps_since_record,
            } => {
                let s = Scenario::from_toml(&scenario).map_err(|e| e.to_string())?;
                self.sim = Some(Simulation::new(&s).map_err(|e| e.to_string())?);
                self.duration = duration;
                self.go_back(epoch, time, &state, steps_since_record)?;
            }
            Command::Reset { epoch } => {
                if let Some(sim) = self.sim.as_mut() {
                    sim.reset();
                }
                self.epoch = epoch;
                self.restart();
            }
            Command::Grant { steps, cap } => {
                self.owed = self.owed.saturating_add(steps).min(cap);
            }
            Command::Rewind {
                epoch,
                time,
                state,
                steps_since_record,
            } => self.go_back(epoch, time, &state, steps_since_record)?,
            Command::Inputs(u) => {
                if let Some(sim) = self.sim.as_mut() {
                    // The sticks are always in range; a refusal leaves the inputs as they were.
                    let _ = sim.model_mut().set_inputs(&u);
                }
            }
        }
        Ok(())
    }

    /// Back to the state the page shows (`time`, `state`, `steps_since_record` since its last
    /// row), as run `epoch`: nothing owed, nothing recorded since.
    fn go_back(
        &mut self,
        epoch: u64,
        time: f64,
        state: &[f64],
        steps_since_record: u64,
    ) -> Result<(), String> {
        if let Some(sim) = self.sim.as_mut() {
            sim.set_state(time, state).map_err(|e| e.to_string())?;
            self.finished = sim.time() >= self.duration - 0.5 * sim.dt();
        }
        self.epoch = epoch;
        self.owed = 0;
        self.steps_since_record = steps_since_record;
        self.stopped = None;
        self.batch = Batch::empty(epoch);
        Ok(())
    }

    /// A fresh run of the current simulation: nothing owed, nothing recorded.
    fn restart(&mut self) {
        self.owed = 0;
        self.steps_since_record = 0;
        self.stopped = None;
        self.finished = false;
        self.batch = Batch::empty(self.epoch);
        self.news = true;
    }

    /// Whether steps are owed and can be taken.
    pub fn busy(&self) -> bool {
        self.owed > 0 && self.stopped.is_none() && !self.finished && self.sim.is_some()
    }

    /// Takes owed steps until none are owed or `budget_ms` of `clock_ms` has passed, and returns
    /// the batch of what happened, if anything did.
    pub fn run(&mut self, budget_ms: f64, clock_ms: &dyn Fn() -> f64) -> Option<Batch> {
        let start = clock_ms();
        let mut taken = 0u64;
        let full = MAX_BATCH_ROWS * self.sample.len().max(1);
        while self.busy() && self.batch.rows.len() < full {
            self.step();
            taken += 1;
            // Reading the clock costs more than a step in wasm.
            if taken.is_multiple_of(16) && clock_ms() - start > budget_ms {
                break;
            }
        }
        if self.batch.steps == 0 && !self.news {
            return None;
        }
        let sim = self.sim.as_ref()?;
        let mut batch = std::mem::replace(&mut self.batch, Batch::empty(self.epoch));
        batch.time = sim.time();
        batch.state = sim.state().to_vec();
        batch.stopped = self.stopped.clone();
        batch.finished = self.finished;
        self.news = false;
        Some(batch)
    }

    /// One owed step, recorded at the history rate.
    fn step(&mut self) {
        let Some(sim) = self.sim.as_mut() else {
            return;
        };
        self.owed -= 1;
        if let Err(e) = sim.step() {
            self.stopped = Some(crate::runner::stopped_text(sim, &e.to_string()));
            self.news = true;
            return;
        }
        self.batch.steps += 1;
        if sim.time() >= self.duration - 0.5 * sim.dt() {
            self.finished = true;
            self.news = true;
        }
        self.steps_since_record += 1;
        if self.steps_since_record >= self.record_stride {
            self.steps_since_record = 0;
            sim.sample(&mut self.sample);
            self.batch.rows.extend_from_slice(&self.sample);
            if let Some(tip) = crate::helicopter::scene::first_blade_tip(sim.body_poses()) {
                self.batch
                    .tips
                    .extend_from_slice(&[sim.time(), tip.x, tip.y, tip.z]);
            }
        }
    }
}

/// Why a stepping side sends no more batches.
#[derive(Clone, Debug, PartialEq)]
pub enum LinkError {
    /// It could not start (its code did not load): the page steps the run itself instead.
    Unavailable(String),
    /// It failed during the run (an error or a panic), in words: the run stops with it.
    Failed(String),
}

/// The page's end of a stepping side: commands out, batches (or the stepping side's failure)
/// in, never blocking.
pub trait Link {
    /// Sends one command.
    fn send(&mut self, command: Command);
    /// The batches that have arrived since the last call, oldest first, each made when it is
    /// taken (so the page holds one batch at a time, whatever a slow frame let pile up).
    fn receive(&mut self) -> Box<dyn Iterator<Item = Result<Batch, LinkError>> + '_>;
}

/// A stepping side in the same thread, run when the page receives: the tests' stand-in for the
/// worker (the same commands and batches, without the browser).
pub struct Loopback {
    stepper: Stepper,
    /// Steps at most this many ms of the clock per receive.
    budget_ms: f64,
    clock_ms: Box<dyn Fn() -> f64>,
}

impl Loopback {
    /// A loopback that steps for `budget_ms` of `clock_ms` each time the page receives.
    pub fn new(budget_ms: f64, clock_ms: Box<dyn Fn() -> f64>) -> Self {
        Self {
            stepper: Stepper::default(),
            budget_ms,
            clock_ms,
        }
    }
}

impl Link for Loopback {
    fn send(&mut self, command: Command) {
        // Through JSON, as the worker gets it.
        let json = serde_json::to_string(&command).expect("commands serialize");
        let command: Command = serde_json::from_str(&json).expect("commands parse");
        if let Err(e) = self.stepper.handle(command) {
            panic!("the loopback refused a command: {e}");
        }
    }

    fn receive(&mut self) -> Box<dyn Iterator<Item = Result<Batch, LinkError>> + '_> {
        // One slice after another until nothing more happens, each through JSON as the page
        // gets the worker's summary.
        Box::new(std::iter::from_fn(move || {
            let batch = self.stepper.run(self.budget_ms, self.clock_ms.as_ref())?;
            let json = serde_json::to_string(&batch).expect("batches serialize");
            Some(Ok(serde_json::from_str(&json).expect("batches parse")))
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// However many steps are owed, a batch holds at most [`MAX_BATCH_ROWS`] rows; the batches
    /// together hold every step and every row.
    #[test]
    fn a_batch_holds_at_most_its_rows() {
        let s = Scenario::preset("seed-spinup").expect("preset");
        let mut stepper = Stepper::default();
        stepper
            .handle(Command::Start {
                epoch: 7,
                scenario: s.to_toml(),
                record_stride: 5,
                duration: s.run.duration,
            })
            .expect("starts");
        stepper
            .handle(Command::Grant {
                steps: 10_000,
                cap: u64::MAX,
            })
            .expect("grants");
        let width = Simulation::new(&s).expect("builds").channel_names().len();
        let (mut steps, mut rows, mut batches) = (0, 0, 0);
        while let Some(b) = stepper.run(1e9, &|| 0.0) {
            assert_eq!(b.epoch, 7);
            assert!(
                b.rows.len() <= MAX_BATCH_ROWS * width,
                "{} rows",
                b.rows.len() / width
            );
            steps += b.steps;
            rows += b.rows.len() / width;
            batches += 1;
        }
        assert_eq!((steps, rows), (10_000, 2_000));
        assert!(batches >= 2_000 / MAX_BATCH_ROWS);
    }
}
