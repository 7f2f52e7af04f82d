//! The open lesson and its scenario: the preset it started from, the student's changes
//! (dotted keys with values, which also go into the link), and the running simulation.
//! Every change is validated by the core before it is applied; a refused change leaves the
//! scenario and the run as they were and says why.

use crate::lesson::Lesson;
use crate::runner::SimRunner;
use rotorlab::scenario::Scenario;

/// The lesson, its scenario and its run.
pub struct Session {
    /// The open lesson.
    pub lesson: Lesson,
    /// The preset the scenario started from.
    pub preset: String,
    base: Scenario,
    scenario: Scenario,
    overrides: Vec<(String, String)>,
    revision: u64,
    /// Bumped on every change but one of the main rotor's speed set-point: the sweeps over rotor
    /// speed (fan diagram, stability) set it at each of their points themselves, so a new set
    /// speed leaves their results as they are.
    speed_sweep_revision: u64,
    runner: Result<SimRunner, String>,
}

/// The main rotor's speed set-point: what a sweep over rotor speed sets at each point.
const SPEED_SET_KEY: &str = "rotor.speed.omega_set";

impl Session {
    /// Opens `lesson` on `preset` with the given changes. Changes that are refused are
    /// reported (one sentence each) and left out.
    pub fn open(
        lesson: Lesson,
        preset: &str,
        overrides: &[(String, String)],
    ) -> (Self, Vec<String>) {
        let mut problems = Vec::new();
        let base = match Scenario::preset(preset) {
            Ok(mut s) => {
                if preset == lesson.preset() {
                    for (k, v) in lesson.settings() {
                        if let Err(e) = s.set(k, v) {
                            problems.push(format!("Lesson setting {k} = {v} refused: {e}"));
                        }
                    }
                }
                s
            }
            Err(e) => {
                problems.push(format!("Preset \"{preset}\" could not be read: {e}"));
                Scenario::preset(lesson.preset()).unwrap_or_else(|_| {
                    Scenario::preset("seed-spinup").expect("the built-in seed-spinup preset parses")
                })
            }
        };
        let mut session = Self {
            lesson,
            preset: base.name.clone(),
            runner: SimRunner::new(&base),
            scenario: base.clone(),
            base,
            overrides: Vec::new(),
            revision: 0,
            speed_sweep_revision: 0,
        };
        for (k, v) in overrides {
            if let Err(e) = session.set(k, v) {
                problems.push(format!(
                    "Ignoring {} = {} from the link: {e}",
                    rotorlab::scenario::clip_to(k, crate::url_state::SHOWN_CHARS),
                    rotorlab::scenario::clip_to(v, crate::url_state::SHOWN_CHARS)
                ));
            }
        }
        session.start_spectrogram();
        (session, problems)
    }

    fn start_spectrogram(&mut self) {
        let channel = self.lesson.spectrogram_channel();
        if let Ok(r) = self.runner.as_mut()
            && r.set_spectrogram_channel(channel).is_err()
        {
            let _ = r.set_spectrogram_channel("acc_cg_y");
        }
    }

    /// Sets scenario key `key` to `value` (TOML text). Validated first; on error nothing changes.
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        let mut next = self.scenario.clone();
        next.set(key, value).map_err(|e| e.to_string())?;
        next.validate().map_err(|e| e.to_string())?;
        match self.runner.as_mut() {
            Ok(r) => {
                r.rebuild(&next)?;
            }
            Err(_) => {
                self.runner = SimRunner::new(&next);
                self.start_spectrogram();
            }
        }
        self.scenario = next;
        self.overrides.retain(|(k, _)| k != key);
        let same_as_preset = match (self.base.get(key), self.scenario.get(key)) {
            (Ok(a), Ok(b)) => a == b,
            _ => false,
        };
        if !same_as_preset {
            self.overrides.push((key.to_owned(), value.to_owned()));
        }
        self.revision += 1;
        if key != SPEED_SET_KEY {
            self.speed_sweep_revision += 1;
        }
        Ok(())
    }

    /// Back to the preset's parameters and t = 0.
    pub fn reset_to_preset(&mut self) {
        self.scenario = self.base.clone();
        self.overrides.clear();
        self.runner = SimRunner::new(&self.scenario);
        self.start_spectrogram();
        self.revision += 1;
        self.speed_sweep_revision += 1;
    }

    /// The current scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The student's changes, in the order made.
    pub fn overrides(&self) -> &[(String, String)] {
        &self.overrides
    }

    /// Bumped on every change of the scenario (analyses restart when it changes).
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// As [`Session::revision`], except that a new main-rotor speed set-point does not bump it
    /// (the revision the sweeps over rotor speed restart on).
    pub fn speed_sweep_revision(&self) -> u64 {
        self.speed_sweep_revision
    }

    /// The run, or why the scenario could not be built.
    pub fn runner(&self) -> Result<&SimRunner, &str> {
        self.runner.as_ref().map_err(String::as_str)
    }

    /// The run, mutably.
    pub fn runner_mut(&mut self) -> Option<&mut SimRunner> {
        self.runner.as_mut().ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A new set speed bumps the revision (the run and the locus follow it) but not the one the
    /// sweeps over rotor speed restart on (they set the speed at each point themselves); any
    /// other change bumps both.
    #[test]
    fn a_new_set_speed_keeps_the_speed_sweeps() {
        let lesson = Lesson::from_id("ground-resonance").expect("lesson");
        let (mut s, problems) = Session::open(lesson, lesson.preset(), &[]);
        assert!(problems.is_empty(), "{problems:?}");
        let (r0, w0) = (s.revision(), s.speed_sweep_revision());
        s.set(SPEED_SET_KEY, "25").expect("in range");
        assert_eq!((s.revision(), s.speed_sweep_revision()), (r0 + 1, w0));
        s.set("rotor.lag.damping", "800").expect("in range");
        assert_eq!((s.revision(), s.speed_sweep_revision()), (r0 + 2, w0 + 1));
        s.reset_to_preset();
        assert_eq!(s.speed_sweep_revision(), w0 + 2);
    }
}
