//! [`SimRunner`]: the live simulation of the page. It advances the core's [`Simulation`]
//! inside the frame loop under a CPU-time budget (so the UI keeps its frame rate), or, where a
//! link to a stepping side beside the drawing is installed ([`set_link_factory`]: the page's Web
//! Worker), grants that side the steps real time asks for and takes back its batches. Either way
//! it records channel histories for the plots and feeds the live spectrogram. A blow-up stops the
//! run with the core's message and keeps the last good state on screen.

use crate::history::History;
use crate::stepper::{Batch, Command, Link, LinkError};
use rotorlab::models::Linearizable as _;
use rotorlab::models::helicopter::Simulation;
use rotorlab::scenario::Scenario;
use rotorlab::signal::{Detrend, Scaling, StftConfig, StreamingSpectrogram, Window};
use std::cell::RefCell;

/// How fast simulated time runs against real time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Speed {
    /// Simulated seconds per real second (0.1 … 10).
    Factor(f64),
    /// As many steps as the frame budget allows.
    AsFastAsPossible,
}

/// Longest real time one frame may advance the simulation by, s: simulated time keeps up with
/// real time down to 2 frames per second (software rendering draws the page at 3.5–7), while a
/// stalled or hidden tab does not leap ahead when it comes back (PhET caps dt the same way).
pub const MAX_FRAME_DT: f64 = 0.5;
/// Samples of history kept for the plots (at [`HISTORY_RATE`] this is 60 s).
const HISTORY_ROWS: usize = 12_000;
/// History sample rate, Hz.
const HISTORY_RATE: f64 = 200.0;
/// Columns the live spectrogram keeps.
const SPECTROGRAM_COLUMNS: usize = 1200;
/// Live spectrogram window length, samples at [`HISTORY_RATE`] (1.28 s: a 0.78 Hz bin). The
/// spectrogram takes the history's samples, so the channels are evaluated once per history row
/// rather than every step; its Nyquist frequency (100 Hz) is above the 60 Hz the view shows, and
/// the lessons' signals have nothing above 100 Hz within 140 dB of their peak to alias.
const SPECTROGRAM_LENGTH: usize = 256;
/// Live spectrogram hop, s of simulated time.
const SPECTROGRAM_HOP_S: f64 = 0.04;

/// The live spectrogram of one channel.
pub struct LiveSpectrogram {
    /// Index of the analysed channel.
    pub channel: usize,
    /// The streaming STFT (magnitude, Hann window).
    pub stream: StreamingSpectrogram,
    /// Bumped whenever a column is added (the view re-uploads its texture when it changes).
    pub revision: u64,
    /// Different for every stream and after every reset (the view's cached columns belong to
    /// one epoch).
    pub epoch: u64,
}

/// A fresh [`LiveSpectrogram::epoch`].
fn next_epoch() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

/// Fastest simulated time against real time a linked run is granted at
/// [`Speed::AsFastAsPossible`] (a cheap model would otherwise run to its end in a frame, and its
/// rows would flood the page).
const MAX_LINKED_FACTOR: f64 = 100.0;

thread_local! {
    /// Makes the link of each new run to the stepping side; none: runs step in the frame.
    static LINK_FACTORY: RefCell<Option<LinkFactory>> = const { RefCell::new(None) };
}

/// Makes a [`Link`] for a new run (none once the stepping side is known to be unavailable).
pub type LinkFactory = Box<dyn Fn() -> Option<Box<dyn Link>>>;

/// Installs (or with `None` removes) the factory of links for the runs created after it on this
/// thread: the page installs its worker's.
pub fn set_link_factory(factory: Option<LinkFactory>) {
    LINK_FACTORY.with(|f| *f.borrow_mut() = factory);
}

/// What the page says when `sim` stopped on `error` (with the step-size cause where the step
/// explains it), in the frame or in the worker alike.
pub(crate) fn stopped_text(sim: &Simulation, error: &str) -> String {
    let message = rotorlab::analysis::stop_message(sim, error);
    format!(
        "The simulation stopped: {message}. The state shown is the last good one; change a parameter or reset."
    )
}

/// What one call of [`SimRunner::advance`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Advance {
    /// Simulated time advanced, s.
    pub sim_seconds: f64,
    /// Steps taken.
    pub steps: u64,
    /// The CPU budget ran out before the wanted simulated time was reached.
    pub budget_limited: bool,
}

/// The running simulation of the page.
pub struct SimRunner {
    sim: Simulation,
    sample: Vec<f64>,
    history: History,
    record_stride: u64,
    steps_since_record: u64,
    spectrogram: Option<LiveSpectrogram>,
    stopped: Option<String>,
    finished: bool,
    duration: f64,
    /// Simulated time owed to real time but not yet stepped, s.
    backlog: f64,
    /// Blade 1's tip at every history row (a bladed rotor only), for the 3D view's tip path.
    tips: TipTrail,
    /// The stepping side of a linked run (then `sim` is the copy the 3D view draws, set to each
    /// batch's state, and never steps itself).
    link: Option<Box<dyn Link>>,
    /// The linked run's number: batches of an older one are dropped.
    epoch: u64,
    /// The stepping side has been told to take no more steps (the page is paused).
    held: bool,
    /// The model inputs last sent to the stepping side.
    sent_inputs: Vec<f64>,
}

/// Tip positions of the main rotor's first blade at the history rate (world, m, with the time
/// of each), the newest [`TIP_SAMPLES`]: at 200 Hz a fast rotor's revolution (7 per second) has
/// about 28 of them, so the path draws as a line rather than as scattered frames' dots.
#[derive(Default)]
struct TipTrail {
    /// (time s, position m), circular; `head` is the next slot to write.
    samples: Vec<(f64, glam::DVec3)>,
    head: usize,
}

/// Tip samples kept (1.28 s at the history rate: a revolution down to 4.9 rad/s).
const TIP_SAMPLES: usize = 256;

impl TipTrail {
    fn push(&mut self, t: f64, p: glam::DVec3) {
        if self.samples.len() < TIP_SAMPLES {
            self.samples.push((t, p));
        } else {
            self.samples[self.head] = (t, p);
        }
        self.head = (self.head + 1) % TIP_SAMPLES;
    }

    fn clear(&mut self) {
        self.samples.clear();
        self.head = 0;
    }

    /// The positions of the last `span` seconds before `now`, oldest first.
    fn since(&self, now: f64, span: f64) -> Vec<glam::DVec3> {
        let n = self.samples.len();
        let start = if n < TIP_SAMPLES { 0 } else { self.head };
        (0..n)
            .map(|k| self.samples[(start + k) % n])
            .filter(|(t, _)| *t >= now - span)
            .map(|(_, p)| p)
            .collect()
    }
}

impl SimRunner {
    /// Builds the simulation of `scenario` at t = 0 (stepped beside the drawing when a link
    /// factory is installed).
    pub fn new(scenario: &Scenario) -> Result<Self, String> {
        let link = LINK_FACTORY.with(|f| f.borrow().as_ref().and_then(|make| make()));
        Self::with_link(scenario, link)
    }

    /// Builds the simulation of `scenario` at t = 0, stepped through `link` if one is given.
    fn with_link(scenario: &Scenario, mut link: Option<Box<dyn Link>>) -> Result<Self, String> {
        let mut sim = Simulation::new(scenario).map_err(|e| e.to_string())?;
        let n = sim.channel_names().len();
        let mut sample = vec![0.0; n];
        sim.sample(&mut sample);
        let record_stride = ((1.0 / HISTORY_RATE) / sim.dt()).round().max(1.0) as u64;
        let mut history = History::new(n, HISTORY_ROWS);
        history.push(&sample);
        let epoch = next_epoch();
        if let Some(link) = link.as_mut() {
            link.send(Command::Start {
                epoch,
                scenario: scenario.to_toml(),
                record_stride,
                duration: scenario.run.duration,
            });
        }
        Ok(Self {
            sim,
            sample,
            history,
            record_stride,
            steps_since_record: 0,
            spectrogram: None,
            stopped: None,
            finished: false,
            duration: scenario.run.duration,
            backlog: 0.0,
            tips: TipTrail::default(),
            link,
            epoch,
            held: true,
            sent_inputs: Vec::new(),
        })
    }

    /// Whether the run steps beside the drawing (a linked run).
    pub fn linked(&self) -> bool {
        self.link.is_some()
    }

    /// Starts (or restarts) the live spectrogram on channel `name`.
    pub fn set_spectrogram_channel(&mut self, name: &str) -> Result<(), String> {
        let channel = self
            .channel_index(name)
            .ok_or_else(|| format!("no channel named \"{name}\""))?;
        let fs = 1.0 / (self.sim.dt() * self.record_stride as f64);
        let hop = (SPECTROGRAM_HOP_S * fs).round().max(1.0) as usize;
        // The mean of a load (a rotor's thrust, its steady hub moment) is no vibration: removed
        // from each window, it cannot set the colour scale's peak and hide the lines.
        let config = StftConfig::new(Window::Hann, SPECTROGRAM_LENGTH, fs)
            .with_hop(hop)
            .with_detrend(Detrend::Mean)
            .with_scaling(Scaling::Magnitude);
        let stream =
            StreamingSpectrogram::new(config, SPECTROGRAM_COLUMNS, self.next_record_time())
                .map_err(|e| e.to_string())?;
        self.spectrogram = Some(LiveSpectrogram {
            channel,
            stream,
            revision: 0,
            epoch: next_epoch(),
        });
        Ok(())
    }

    /// Advances by `real_dt` seconds of real time at `speed`, spending at most `budget_ms` of CPU
    /// time (measured with `clock_ms`). Does nothing once stopped or finished.
    pub fn advance(
        &mut self,
        real_dt: f64,
        speed: Speed,
        budget_ms: f64,
        clock_ms: &dyn Fn() -> f64,
    ) -> Advance {
        if self.link.is_some() {
            return self.advance_linked(real_dt, speed);
        }
        let mut report = Advance::default();
        if self.stopped.is_some() || self.finished {
            return report;
        }
        let dt = self.sim.dt();
        let wanted_steps = match speed {
            Speed::Factor(f) => self.accrue(real_dt, f),
            Speed::AsFastAsPossible => u64::MAX,
        };
        let start = clock_ms();
        while report.steps < wanted_steps {
            if !self.step_here() {
                break;
            }
            report.steps += 1;
            // Check the clock every 16 steps: reading it costs more than a step in wasm.
            if report.steps % 16 == 0 && clock_ms() - start > budget_ms {
                report.budget_limited = report.steps < wanted_steps;
                break;
            }
        }
        report.sim_seconds = report.steps as f64 * dt;
        if let Speed::Factor(_) = speed {
            self.backlog = (self.backlog - report.sim_seconds).max(0.0);
            if report.budget_limited {
                self.backlog = 0.0;
            }
        }
        report
    }

    /// Adds the frame's `real_dt` at `factor` to the simulated time owed (never more than one
    /// frame's worth: a slow frame is not made up later) and returns the whole steps it makes.
    fn accrue(&mut self, real_dt: f64, factor: f64) -> u64 {
        self.backlog += real_dt.clamp(0.0, MAX_FRAME_DT) * factor;
        self.backlog = self.backlog.min(MAX_FRAME_DT * factor.max(1.0));
        (self.backlog / self.sim.dt()).floor() as u64
    }

    /// A linked run's frame: grants the stepping side the steps real time asks for (at most
    /// half a second of real time's worth, as in the frame), and takes back what it has done.
    fn advance_linked(&mut self, real_dt: f64, speed: Speed) -> Advance {
        if self.stopped.is_some() || self.finished {
            return self.receive();
        }
        let dt = self.sim.dt();
        let factor = match speed {
            Speed::Factor(f) => f,
            Speed::AsFastAsPossible => MAX_LINKED_FACTOR,
        };
        let steps = self.accrue(real_dt, factor);
        self.backlog = (self.backlog - steps as f64 * dt).max(0.0);
        let cap = (MAX_FRAME_DT * factor.max(1.0) / dt).ceil() as u64;
        self.held = false;
        if let Some(link) = self.link.as_mut() {
            link.send(Command::Grant { steps, cap });
        }
        self.receive()
    }

    /// A frame of the paused page: a linked run's stepping side takes no more steps (a single
    /// step granted by [`step_once`](Self::step_once) still arrives).
    pub fn paused_frame(&mut self) {
        self.hold();
        self.receive();
    }

    /// Stops a linked run's stepping side where the page is: it goes back to the state shown,
    /// and the batches it sent beyond it are dropped, so a pause stops the clock at once.
    fn hold(&mut self) {
        if self.held {
            return;
        }
        if let Some(link) = self.link.as_mut() {
            self.epoch = next_epoch();
            link.send(Command::Rewind {
                epoch: self.epoch,
                time: self.sim.time(),
                state: self.sim.state().to_vec(),
                steps_since_record: self.steps_since_record,
            });
        }
        self.held = true;
    }

    /// Takes what the stepping side has sent: the rows into the history and the spectrogram,
    /// the tips into the trail, the last state into the drawn copy.
    fn receive(&mut self) -> Advance {
        let mut report = Advance::default();
        let Some(mut link) = self.link.take() else {
            return report;
        };
        let mut keep = true;
        for item in link.receive() {
            match item {
                Ok(batch) if batch.epoch == self.epoch => self.apply(batch, &mut report),
                Ok(_) => {}
                Err(LinkError::Failed(message)) => {
                    // The stepping side is gone: the run stops with its message, and a reset or a
                    // change goes on here, in the frame.
                    log::warn!("RotorLab steps its simulation in the page from now on: {message}");
                    self.stopped = Some(message);
                    self.held = true;
                    keep = false;
                    break;
                }
                Err(LinkError::Unavailable(why)) => {
                    // The run goes on here, from the last state the stepping side sent.
                    log::warn!("RotorLab steps its simulation in the page: {why}");
                    keep = false;
                    break;
                }
            }
        }
        if keep {
            self.link = Some(link);
        }
        report.sim_seconds = report.steps as f64 * self.sim.dt();
        report
    }

    fn apply(&mut self, batch: Batch, report: &mut Advance) {
        report.steps += batch.steps;
        self.steps_since_record = (self.steps_since_record + batch.steps) % self.record_stride;
        let n = self.sample.len();
        if n > 0 {
            for row in batch.rows.chunks_exact(n) {
                self.sample.copy_from_slice(row);
                self.record_sample();
            }
        }
        for tip in batch.tips.chunks_exact(4) {
            self.tips
                .push(tip[0], glam::DVec3::new(tip[1], tip[2], tip[3]));
        }
        if !batch.state.is_empty() {
            // The stepping side's state is its simulation's, of this shape: it is accepted.
            let _ = self.sim.set_state(batch.time, &batch.state);
        }
        if batch.stopped.is_some() {
            self.stopped = batch.stopped;
        }
        self.finished = batch.finished;
    }

    /// Sets the model's inputs (the manual multirotor's sticks), in the drawn copy and on the
    /// stepping side.
    pub fn set_model_inputs(&mut self, u: &[f64]) {
        // The sticks are always in range; a refusal leaves the inputs as they were.
        let _ = self.sim.model_mut().set_inputs(u);
        if self.sent_inputs != u
            && let Some(link) = self.link.as_mut()
        {
            link.send(Command::Inputs(u.to_vec()));
            self.sent_inputs = u.to_vec();
        }
    }

    /// Takes one step (in a linked run, grants one to the stepping side, which arrives with a
    /// later frame); false when the run has stopped (blow-up) or reached its duration.
    pub fn step_once(&mut self) -> bool {
        if self.stopped.is_some() || self.finished {
            return false;
        }
        if self.link.is_some() {
            self.hold();
            if let Some(link) = self.link.as_mut() {
                link.send(Command::Grant {
                    steps: 1,
                    cap: u64::MAX,
                });
            }
            return true;
        }
        self.step_here()
    }

    /// Takes one step in this thread.
    fn step_here(&mut self) -> bool {
        if self.stopped.is_some() || self.finished {
            return false;
        }
        if let Err(e) = self.sim.step() {
            self.stopped = Some(stopped_text(&self.sim, &e.to_string()));
            return false;
        }
        if self.sim.time() >= self.duration - 0.5 * self.sim.dt() {
            self.finished = true;
        }
        self.steps_since_record += 1;
        if self.steps_since_record >= self.record_stride {
            self.steps_since_record = 0;
            self.sim.sample(&mut self.sample);
            self.record_sample();
            let t = self.sim.time();
            if let Some(tip) = crate::helicopter::scene::first_blade_tip(self.sim.body_poses()) {
                self.tips.push(t, tip);
            }
        }
        true
    }

    /// Records [`Self::sample`] as the newest history row and feeds it to the live spectrogram.
    fn record_sample(&mut self) {
        self.history.push(&self.sample);
        if let Some(live) = self.spectrogram.as_mut()
            && let Ok(true) = live.stream.push_sample(self.sample[live.channel])
        {
            live.revision += 1;
        }
    }

    /// Switches to a changed scenario without losing the run: when the state has the same shape
    /// (a changed mass, spring, damper or speed), the new model continues from the current time
    /// and state with the histories kept, so a change acts live; otherwise (a changed blade
    /// count or hinge set-up) the run restarts at t = 0. Returns whether it continued.
    pub fn rebuild(&mut self, scenario: &Scenario) -> Result<bool, String> {
        let mut sim = Simulation::new(scenario).map_err(|e| e.to_string())?;
        let same_shape = sim.state().len() == self.sim.state().len()
            && sim.channel_names() == self.sim.channel_names();
        self.duration = scenario.run.duration;
        if same_shape {
            sim.set_state(self.sim.time(), self.sim.state())
                .map_err(|e| e.to_string())?;
            self.sim = sim;
            self.stopped = None;
            if let Some(link) = self.link.as_mut() {
                // From the state shown, as in the frame; batches of the old model are dropped.
                self.epoch = next_epoch();
                link.send(Command::Continue {
                    scenario: scenario.to_toml(),
                    duration: scenario.run.duration,
                    epoch: self.epoch,
                    time: self.sim.time(),
                    state: self.sim.state().to_vec(),
                    steps_since_record: self.steps_since_record,
                });
                // The stepping side's new model has the scenario's inputs: the next frame sends
                // the sticks again, before it grants a step.
                self.sent_inputs.clear();
            }
            self.finished = self.sim.time() >= self.duration - 0.5 * self.sim.dt();
            return Ok(true);
        }
        let channel = self
            .spectrogram
            .as_ref()
            .and_then(|l| self.sim.channel_names().get(l.channel).cloned());
        let link = self.link.take();
        *self = Self::with_link(scenario, link)?;
        if let Some(name) = channel {
            let _ = self.set_spectrogram_channel(&name);
        }
        Ok(false)
    }

    /// Back to t = 0 with empty histories (the spectrogram keeps its channel).
    pub fn reset(&mut self) {
        if let Some(link) = self.link.as_mut() {
            self.epoch = next_epoch();
            link.send(Command::Reset { epoch: self.epoch });
            self.held = true;
            self.sent_inputs.clear();
        }
        self.sim.reset();
        self.stopped = None;
        self.finished = false;
        self.backlog = 0.0;
        self.steps_since_record = 0;
        self.sim.sample(&mut self.sample);
        self.history.clear();
        self.history.push(&self.sample);
        self.tips.clear();
        let first = self.next_record_time();
        if let Some(live) = self.spectrogram.as_mut() {
            let _ = live.stream.reset(first);
            live.revision += 1;
            live.epoch = next_epoch();
        }
    }

    /// Simulated time of the next history row (and spectrogram sample), s.
    fn next_record_time(&self) -> f64 {
        self.sim.time() + (self.record_stride - self.steps_since_record) as f64 * self.sim.dt()
    }

    /// Blade 1's tip over the last revolution (at most the samples kept), oldest first, world m:
    /// the 3D view's tip path. Empty without a bladed rotor.
    pub fn tip_path(&self) -> Vec<glam::DVec3> {
        let omega = self.rotor_speed().abs();
        let revolution = if omega > 1e-3 {
            std::f64::consts::TAU / omega
        } else {
            f64::INFINITY
        };
        self.tips.since(self.time(), revolution)
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Length of the run, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Main rotor speed, rad/s.
    pub fn rotor_speed(&self) -> f64 {
        self.sim.rotor_speed()
    }

    /// Why the run stopped (a blow-up), if it did.
    pub fn stopped(&self) -> Option<&str> {
        self.stopped.as_deref()
    }

    /// The run reached its duration.
    pub fn finished(&self) -> bool {
        self.finished
    }

    /// Channel names.
    pub fn channel_names(&self) -> &[String] {
        self.sim.channel_names()
    }

    /// Channel units.
    pub fn channel_units(&self) -> &[&'static str] {
        self.sim.channel_units()
    }

    /// Index of channel `name`.
    pub fn channel_index(&self, name: &str) -> Option<usize> {
        self.sim.channel_names().iter().position(|n| n == name)
    }

    /// The latest recorded sample of every channel (the newest history row).
    pub fn sample(&self) -> &[f64] {
        &self.sample
    }

    /// Recorded history.
    pub fn history(&self) -> &History {
        &self.history
    }

    /// The live spectrogram, if one runs.
    pub fn spectrogram(&self) -> Option<&LiveSpectrogram> {
        self.spectrogram.as_ref()
    }

    /// The simulation.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// The simulation (for body poses).
    pub fn simulation_mut(&mut self) -> &mut Simulation {
        &mut self.sim
    }

    /// The recorded history as CSV text: a header of channel names, then one row per sample.
    pub fn history_csv(&self) -> String {
        let mut out = String::new();
        out.push_str(&self.channel_names().join(","));
        out.push('\n');
        for i in 0..self.history.len() {
            if let Some(row) = self.history.row(i) {
                let line: Vec<String> = row.iter().map(|v| format!("{v:.9e}")).collect();
                out.push_str(&line.join(","));
                out.push('\n');
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    fn runner() -> SimRunner {
        let scenario = Scenario::preset("seed-spinup").expect("preset");
        SimRunner::new(&scenario).expect("runner")
    }

    /// The tip path is the last revolution of blade 1's tip, sampled at the history rate: on the
    /// balanced rotor held at 30 rad/s, 200·2π/30 ≈ 42 samples, each at the tip's distance from
    /// the shaft and 2π/(30·200) rad of azimuth after the one before.
    #[test]
    fn the_tip_path_is_the_last_revolution_at_the_history_rate() {
        let mut s = Scenario::preset("balanced").expect("preset");
        s.set("rotor.speed.omega0", "30").unwrap();
        s.set("rotor.speed.omega_set", "30").unwrap();
        let mut r = SimRunner::new(&s).expect("runner");
        for _ in 0..2000 {
            assert!(r.step_once());
        }
        let path = r.tip_path();
        let expected = HISTORY_RATE * std::f64::consts::TAU / r.rotor_speed();
        assert!(
            (path.len() as f64 - expected).abs() <= 2.0,
            "{} samples for {expected:.1}",
            path.len()
        );
        let radius = |p: &glam::DVec3| (p.x * p.x + p.y * p.y).sqrt();
        let r0 = radius(&path[0]);
        assert!(r0 > 4.0, "the tip is {r0} m out");
        let step = r.rotor_speed() / HISTORY_RATE;
        for w in path.windows(2) {
            assert!((radius(&w[1]) - r0).abs() < 0.01 * r0);
            let turn = w[1].y.atan2(w[1].x) - w[0].y.atan2(w[0].x);
            let turn = (turn + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(
                (turn.abs() - step).abs() < 0.05 * step,
                "{turn} rad per sample"
            );
        }
        r.reset();
        assert!(r.tip_path().len() <= 1, "a reset forgets the path");
    }

    /// A runner of `scenario` linked to a stepping side in this thread that takes every granted
    /// step when the page receives.
    fn linked(scenario: &Scenario) -> SimRunner {
        set_link_factory(Some(Box::new(|| {
            Some(Box::new(crate::stepper::Loopback::new(1e9, Box::new(|| 0.0))) as Box<dyn Link>)
        })));
        let r = SimRunner::new(scenario).expect("runner");
        set_link_factory(None);
        assert!(r.linked());
        r
    }

    /// Everything the page shows of a run: time, state, every history row, the tip path, the
    /// spectrogram's columns, the newest sample, stopped and finished.
    fn assert_same_run(a: &mut SimRunner, b: &mut SimRunner, when: &str) {
        assert_eq!(a.time(), b.time(), "{when}: time");
        assert_eq!(
            a.simulation().state(),
            b.simulation().state(),
            "{when}: state"
        );
        assert_eq!(a.history().len(), b.history().len(), "{when}: rows");
        for i in 0..a.history().len() {
            assert_eq!(a.history().row(i), b.history().row(i), "{when}: row {i}");
        }
        assert_eq!(a.tip_path(), b.tip_path(), "{when}: tip path");
        assert_eq!(a.sample(), b.sample(), "{when}: sample");
        let columns = |r: &SimRunner| r.spectrogram().map(|l| l.stream.total_columns());
        assert_eq!(columns(a), columns(b), "{when}: spectrogram columns");
        assert_eq!(
            a.spectrogram()
                .and_then(|l| l.stream.latest().map(|(t, c)| (t, c.to_vec()))),
            b.spectrogram()
                .and_then(|l| l.stream.latest().map(|(t, c)| (t, c.to_vec()))),
            "{when}: newest spectrogram column"
        );
        assert_eq!(a.stopped(), b.stopped(), "{when}: stopped");
        assert_eq!(a.finished(), b.finished(), "{when}: finished");
    }

    /// A run stepped beside the drawing (commands and batches through JSON, as to the worker)
    /// records what a run stepped in the frame records, bit for bit: through frames at 1× and
    /// 2×, a reset, a live change of the same shape and one that restarts the run.
    #[test]
    fn a_linked_run_records_what_a_run_in_the_frame_records() {
        let mut s = Scenario::preset("seed-spinup").expect("preset");
        let mut here = SimRunner::new(&s).expect("runner");
        let mut there = linked(&s);
        for r in [&mut here, &mut there] {
            r.set_spectrogram_channel("acc_pt_y").expect("channel");
        }
        let frozen = || 0.0;
        let frames = |r: &mut SimRunner, n: usize, factor: f64| {
            for _ in 0..n {
                r.advance(0.0513, Speed::Factor(factor), 8.0, &frozen);
            }
        };
        frames(&mut here, 40, 1.0);
        frames(&mut there, 40, 1.0);
        assert!(here.time() > 2.0);
        assert_same_run(&mut here, &mut there, "after 40 frames");
        // A pause sends the stepping side back to the state shown (here the same one, through
        // JSON): it goes on bit for bit.
        for r in [&mut here, &mut there] {
            r.paused_frame();
            r.paused_frame();
        }
        assert_same_run(&mut here, &mut there, "paused");
        frames(&mut here, 10, 2.0);
        frames(&mut there, 10, 2.0);
        assert_same_run(&mut here, &mut there, "at 2×");
        here.reset();
        there.reset();
        assert_same_run(&mut here, &mut there, "reset");
        frames(&mut here, 12, 1.0);
        frames(&mut there, 12, 1.0);
        assert_same_run(&mut here, &mut there, "after the reset");
        s.set("rotor.speed.omega_set", "30").unwrap();
        assert!(here.rebuild(&s).unwrap() && there.rebuild(&s).unwrap());
        frames(&mut here, 12, 1.0);
        frames(&mut there, 12, 1.0);
        assert_same_run(&mut here, &mut there, "a live change");
        s.set("tail_rotor.enabled", "true").unwrap();
        assert!(!here.rebuild(&s).unwrap() && !there.rebuild(&s).unwrap());
        assert!(there.linked(), "a restarted run is linked too");
        frames(&mut here, 12, 1.0);
        frames(&mut there, 12, 1.0);
        assert_same_run(&mut here, &mut there, "a restart");
    }

    /// A linked run that blows up stops where a run in the frame stops, with the same message
    /// (a stiff flap spring at a step far too large), and keeps the last good state.
    #[test]
    fn a_linked_run_stops_as_a_run_in_the_frame_stops() {
        let mut s = Scenario::preset("balanced").expect("preset");
        s.set("rotor.flap.stiffness", "1e8").unwrap();
        s.set("run.dt", "0.1").unwrap();
        let mut here = SimRunner::new(&s).expect("runner");
        let mut there = linked(&s);
        for _ in 0..20 {
            here.advance(0.5, Speed::Factor(1.0), 8.0, &|| 0.0);
            there.advance(0.5, Speed::Factor(1.0), 8.0, &|| 0.0);
        }
        let stop = here.stopped().expect("the run blows up");
        assert!(stop.contains("too large"), "{stop}");
        assert_same_run(&mut here, &mut there, "stopped");
        let t = there.time();
        there.advance(0.5, Speed::Factor(1.0), 8.0, &|| 0.0);
        assert_eq!(there.time(), t, "a stopped run stays stopped");
    }

    /// A stepping side whose batches arrive one receive late, as the worker's do while it runs
    /// ahead of the page.
    struct Late {
        inner: crate::stepper::Loopback,
        in_flight: Vec<Result<Batch, LinkError>>,
    }

    impl Link for Late {
        fn send(&mut self, command: Command) {
            self.inner.send(command);
        }
        fn receive(&mut self) -> Box<dyn Iterator<Item = Result<Batch, LinkError>> + '_> {
            let fresh: Vec<_> = self.inner.receive().collect();
            Box::new(std::mem::replace(&mut self.in_flight, fresh).into_iter())
        }
    }

    /// A runner of `scenario` linked to a [`Late`] stepping side.
    fn late_linked(scenario: &Scenario) -> SimRunner {
        set_link_factory(Some(Box::new(|| {
            Some(Box::new(Late {
                inner: crate::stepper::Loopback::new(1e9, Box::new(|| 0.0)),
                in_flight: Vec::new(),
            }) as Box<dyn Link>)
        })));
        let r = SimRunner::new(scenario).expect("runner");
        set_link_factory(None);
        r
    }

    /// With batches still in flight, a pause stops the clock at the time shown (the late ones
    /// are dropped and the stepping side goes back to the state shown), and the run goes on
    /// from there on the trajectory of a run stepped in the frame: every row the same.
    #[test]
    fn a_pause_stops_a_linked_run_at_the_time_shown() {
        let s = Scenario::preset("seed-spinup").expect("preset");
        let mut here = SimRunner::new(&s).expect("runner");
        let mut there = late_linked(&s);
        for _ in 0..60 {
            here.advance(0.05, Speed::Factor(1.0), 8.0, &|| 0.0);
        }
        for _ in 0..10 {
            there.advance(0.05, Speed::Factor(1.0), 8.0, &|| 0.0);
        }
        let shown = there.time();
        assert!(
            (shown - 0.45).abs() < 1e-9,
            "one frame in flight: t = {shown}"
        );
        for _ in 0..5 {
            there.paused_frame();
            assert_eq!(there.time(), shown, "paused");
        }
        for _ in 0..20 {
            there.advance(0.05, Speed::Factor(1.0), 8.0, &|| 0.0);
        }
        assert!(there.time() > shown + 0.9);
        let rows = there.history().len();
        assert!(rows < here.history().len());
        for i in 0..rows {
            assert_eq!(there.history().row(i), here.history().row(i), "row {i}");
        }
    }

    /// A live change with batches in flight takes effect at the time shown, as in the frame:
    /// the late batches of the old model are dropped, and every row is the frame-stepped run's
    /// with the same change at the same time.
    #[test]
    fn a_live_change_of_a_linked_run_takes_effect_at_the_time_shown() {
        let mut s = Scenario::preset("seed-spinup").expect("preset");
        let mut there = late_linked(&s);
        let mut here = SimRunner::new(&s).expect("runner");
        let frame = |r: &mut SimRunner| {
            r.advance(0.05, Speed::Factor(1.0), 8.0, &|| 0.0);
        };
        for _ in 0..10 {
            frame(&mut there);
        }
        // One frame is in flight: the page shows 9 frames.
        for _ in 0..9 {
            frame(&mut here);
        }
        assert_eq!(there.time(), here.time());
        s.set("rotor.speed.omega_set", "30").unwrap();
        assert!(there.rebuild(&s).unwrap() && here.rebuild(&s).unwrap());
        for _ in 0..20 {
            frame(&mut there);
            frame(&mut here);
        }
        let rows = there.history().len();
        assert!(rows > 200 && rows < here.history().len());
        for i in 0..rows {
            assert_eq!(there.history().row(i), here.history().row(i), "row {i}");
        }
    }

    /// A stepping side that could not start (its code did not load).
    struct NeverStarts;

    impl Link for NeverStarts {
        fn send(&mut self, _: Command) {}
        fn receive(&mut self) -> Box<dyn Iterator<Item = Result<Batch, LinkError>> + '_> {
            Box::new(std::iter::once(Err(LinkError::Unavailable(
                "no worker here".into(),
            ))))
        }
    }

    /// When the stepping side cannot start, the run steps in the frame instead, without a stop.
    #[test]
    fn a_run_whose_stepping_side_cannot_start_steps_in_the_frame() {
        let s = Scenario::preset("seed-spinup").expect("preset");
        set_link_factory(Some(Box::new(|| {
            Some(Box::new(NeverStarts) as Box<dyn Link>)
        })));
        let mut r = SimRunner::new(&s).expect("runner");
        set_link_factory(None);
        assert!(r.linked());
        for _ in 0..20 {
            r.advance(0.05, Speed::Factor(1.0), 8.0, &|| 0.0);
        }
        assert!(!r.linked());
        assert_eq!(r.stopped(), None);
        // The first frame's grant went to the side that never started: 19 frames of 50 ms.
        assert!((r.time() - 0.95).abs() < 1e-9, "t = {}", r.time());
        assert_eq!(r.history().len(), 1 + 950 / 5);
    }

    /// Paused, a linked run takes the one step it is granted and no more; at the fastest speed
    /// it is granted at most 100× the frame's real time.
    #[test]
    fn a_linked_run_steps_once_when_paused_and_is_bounded_at_full_speed() {
        let s = Scenario::preset("seed-spinup").expect("preset");
        let mut r = linked(&s);
        let dt = r.simulation().dt();
        assert!(r.step_once());
        r.paused_frame();
        assert_eq!(r.time(), dt);
        r.paused_frame();
        assert_eq!(r.time(), dt, "paused: no more steps");
        let a = r.advance(0.02, Speed::AsFastAsPossible, 8.0, &|| 0.0);
        assert_eq!(a.steps, (0.02 * MAX_LINKED_FACTOR / dt).floor() as u64);
    }

    #[test]
    fn a_slow_frame_advances_its_real_time_up_to_the_cap() {
        let mut r = runner();
        let dt = r.simulation_mut().dt();
        let frozen = || 0.0;
        assert_eq!(dt, 1e-3);
        // A 0.2 s frame (5 fps) at 1×: 0.2 s of simulated time (half a step is left owed).
        let a = r.advance(0.2005, Speed::Factor(1.0), 8.0, &frozen);
        assert_eq!(a.steps, 200);
        assert!(!a.budget_limited);
        // A 3 s stall at 2× advances only the capped frame time, 2 × 0.5 s.
        let b = r.advance(3.0, Speed::Factor(2.0), 8.0, &frozen);
        assert_eq!(b.steps, 1000);
        assert!((r.time() - (a.sim_seconds + b.sim_seconds)).abs() < 1e-12);
    }

    #[test]
    fn the_cpu_budget_bounds_a_frame_and_drops_what_it_could_not_do() {
        let mut r = runner();
        // A clock that moves 1 ms per reading: the budget of 4 ms ends the frame early.
        let now = Cell::new(0.0);
        let clock = || {
            now.set(now.get() + 1.0);
            now.get()
        };
        let a = r.advance(MAX_FRAME_DT, Speed::Factor(10.0), 4.0, &clock);
        assert!(a.budget_limited && a.steps > 0 && a.steps < 5000, "{a:?}");
        // The shortfall is not carried into the next frame.
        let frozen = || 0.0;
        let b = r.advance(0.0105, Speed::Factor(1.0), 4.0, &frozen);
        assert_eq!(b.steps, 10);
        // As fast as possible stops at the budget too.
        let c = r.advance(0.01, Speed::AsFastAsPossible, 4.0, &clock);
        assert!(c.budget_limited && c.steps >= 16, "{c:?}");
    }

    #[test]
    fn the_live_spectrogram_takes_the_history_rate_and_dates_its_columns() {
        let mut r = runner();
        r.set_spectrogram_channel("acc_pt_y").expect("channel");
        for _ in 0..2000 {
            assert!(r.step_once());
        }
        assert!((r.time() - 2.0).abs() < 1e-9, "{}", r.time());
        let live = r.spectrogram().expect("live");
        let config = live.stream.stft().config();
        assert_eq!(config.sample_rate, HISTORY_RATE);
        // Samples at 5 ms, 10 ms, …, 2 s: 400 of them; a column each 8 once 256 are in.
        assert_eq!(live.stream.total_columns(), (400 - 256) / 8 + 1);
        // The newest column covers the last 256 samples (0.725 s … 2 s) and is dated at the peak
        // of its periodic Hann window, sample N/2 of them.
        let (t, _) = live.stream.latest().expect("a column");
        let first = 2.0 - (SPECTROGRAM_LENGTH - 1) as f64 / HISTORY_RATE;
        let peak = first + (SPECTROGRAM_LENGTH / 2) as f64 / HISTORY_RATE;
        assert!((t - peak).abs() < 1e-9, "{t} vs {peak}");
    }
}
