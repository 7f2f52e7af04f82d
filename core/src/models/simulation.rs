//! [`Simulation`]: the model of a scenario, its state, the clock and the integrator. One
//! simulation serves every model (through [`AnyModel`]).

use super::helicopter::{BodyPose, Helicopter};
use super::model::{AnyModel, Model};
use super::quadrotor::Quadrotor;
use super::twin_rotor::TwinRotor;
use crate::integrate::{DormandPrince, IntegrationError, Rk4, System, SystemError};
use crate::scenario::{IntegratorKind, Scenario, ScenarioError};

/// A timeline entry ready to apply: its start, ramp, target and the value it starts from.
#[derive(Clone, Debug)]
struct Scheduled {
    key: String,
    at: f64,
    ramp: f64,
    from: f64,
    to: f64,
}

impl Scheduled {
    /// The entry's value at time `t` (None before it starts).
    fn value(&self, t: f64) -> Option<f64> {
        if t < self.at {
            None
        } else if self.ramp > 0.0 && t < self.at + self.ramp {
            Some(self.from + (self.to - self.from) * (t - self.at) / self.ramp)
        } else {
            Some(self.to)
        }
    }
}

#[derive(Clone, Debug)]
enum Integrator {
    Rk4(Rk4),
    Dopri(Box<DormandPrince>),
}

/// A running scenario: [`Simulation::step`] advances one `run.dt`.
#[derive(Clone, Debug)]
pub struct Simulation {
    model: AnyModel,
    x: Vec<f64>,
    x0: Vec<f64>,
    steps: u64,
    dt: f64,
    integrator: Integrator,
    poses: Vec<BodyPose>,
    backup: Vec<f64>,
    timeline: Vec<Scheduled>,
    /// Each timeline key with its value in the scenario, restored on reset.
    initial_live: Vec<(String, f64)>,
    /// dx/dt at the current (t, x), as the last output sample evaluated it: the next RK4 step's
    /// first stage (valid at step count `first_stage_at`; any change of state, model or inputs
    /// forgets it).
    first_stage: Vec<f64>,
    first_stage_at: Option<u64>,
    /// Steps that started from a sample's evaluation.
    reused_first_stages: u64,
}

impl Simulation {
    /// Validates and builds scenario `s` at its initial state, t = 0.
    pub fn new(s: &Scenario) -> Result<Self, ScenarioError> {
        let model = AnyModel::new(s)?;
        let x0 = model.initial_state();
        let n = model.state_len();
        let integrator = match s.run.integrator {
            IntegratorKind::Rk4 => Integrator::Rk4(Rk4::new(n)),
            IntegratorKind::Dopri5 => {
                let mut d = DormandPrince::new(n, s.run.rtol, s.run.atol);
                d.h_max = s.run.dt;
                Integrator::Dopri(Box::new(d))
            }
        };
        let mut initial_live: Vec<(String, f64)> = Vec::new();
        let mut timeline = Vec::with_capacity(s.run.timeline.len());
        for e in &s.run.timeline {
            let from = match initial_live.iter().position(|(k, _)| *k == e.key) {
                Some(_) => timeline
                    .iter()
                    .rev()
                    .find(|p: &&Scheduled| p.key == e.key)
                    .map_or(0.0, |p| p.to),
                None => {
                    let v = s.get(&e.key)?;
                    initial_live.push((e.key.clone(), v));
                    v
                }
            };
            timeline.push(Scheduled {
                key: e.key.clone(),
                at: e.at,
                ramp: e.ramp,
                from,
                to: e.to,
            });
        }
        Ok(Simulation {
            model,
            x: x0.clone(),
            backup: x0.clone(),
            x0,
            steps: 0,
            dt: s.run.dt,
            integrator,
            poses: Vec::new(),
            timeline,
            initial_live,
            first_stage: vec![0.0; n],
            first_stage_at: None,
            reused_first_stages: 0,
        })
    }

    /// Applies every timeline entry that has started by time `t`, in order (a later entry of a
    /// key overrides an earlier one).
    fn apply_timeline(&mut self, t: f64) -> Result<(), IntegrationError> {
        for e in &self.timeline {
            if let Some(v) = e.value(t) {
                self.model
                    .set_live(&e.key, v)
                    .map_err(|err| IntegrationError::System {
                        time: t,
                        message: err.to_string(),
                    })?;
            }
        }
        Ok(())
    }

    /// Advances one step `run.dt` (RK4) or integrates adaptively over it (Dormand–Prince).
    /// On error the state and the time stay at the last good step.
    pub fn step(&mut self) -> Result<(), IntegrationError> {
        let t = self.time();
        if !self.timeline.is_empty() {
            self.apply_timeline(t)?;
        }
        let first_stage = self.first_stage_at.take() == Some(self.steps);
        match &mut self.integrator {
            // A sample of this very state evaluated f(t, x) already (and no timeline entry
            // changed an input since): the step starts from it, bit for bit the same.
            Integrator::Rk4(rk) if first_stage && self.timeline.is_empty() => {
                rk.step_with_first_stage(
                    &mut self.model,
                    t,
                    &mut self.x,
                    self.dt,
                    &self.first_stage,
                )?;
                self.reused_first_stages += 1;
            }
            Integrator::Rk4(rk) => rk.step(&mut self.model, t, &mut self.x, self.dt)?,
            Integrator::Dopri(dp) => {
                // The adaptive run may fail part-way: restore the state of the last whole step.
                self.backup.copy_from_slice(&self.x);
                if let Err(e) = dp.integrate(&mut self.model, t, &mut self.x, t + self.dt) {
                    self.x.copy_from_slice(&self.backup);
                    return Err(e);
                }
            }
        }
        self.steps += 1;
        if !self.timeline.is_empty() {
            // The inputs of the state reached: a sample at this time shows the timeline's values
            // here (the ones the next step holds), not the last step's, as a copy of the run set
            // to this state has them. The values were accepted at construction: a failure would
            // recur, and be reported, at the next step.
            let _ = self.apply_timeline(self.time());
        }
        Ok(())
    }

    /// How many steps started from the model evaluation of an output sample of the same state
    /// instead of evaluating it again (see [`Simulation::try_sample`]).
    pub fn reused_first_stages(&self) -> u64 {
        self.reused_first_stages
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// Whether the integrator takes fixed steps of [`Simulation::dt`] (RK4), so that a step too
    /// large for the stiffest mode can blow the run up (`analysis::step_size_cause` says so).
    pub fn is_fixed_step(&self) -> bool {
        matches!(self.integrator, Integrator::Rk4(_))
    }

    /// The step (or output interval), s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The state x = [q; v; controller states].
    pub fn state(&self) -> &[f64] {
        &self.x
    }

    /// Replaces the state (same length as [`Simulation::state`]) and sets the time to `t` (rounded
    /// to a whole number of steps). The live parameters of the timeline take their values at `t`
    /// (an entry that starts after `t` is undone), as a run that reached `t` has them.
    pub fn set_state(&mut self, t: f64, x: &[f64]) -> Result<(), ScenarioError> {
        if x.len() != self.x.len() || !(t.is_finite() && t >= 0.0) {
            return Err(ScenarioError::Inconsistent {
                key: "state".into(),
                value: format!("{} values at t = {t}", x.len()),
                reason: format!(
                    "the state has {} entries and t must be finite and ≥ 0",
                    self.x.len()
                ),
            });
        }
        self.x.copy_from_slice(x);
        self.steps = (t / self.dt).round() as u64;
        self.first_stage_at = None;
        for (key, v) in &self.initial_live {
            // The keys were accepted at construction: setting them back cannot fail.
            let _ = self.model.set_live(key, *v);
        }
        // The entries' values were accepted at construction too; a failure would recur, and be
        // reported, at the next step, which applies the timeline again.
        let _ = self.apply_timeline(self.time());
        Ok(())
    }

    /// Channel names (see each model's module documentation).
    pub fn channel_names(&self) -> &[String] {
        self.model.channel_names()
    }

    /// Channel units.
    pub fn channel_units(&self) -> &[&'static str] {
        self.model.channel_units()
    }

    /// Current values of every channel into `out` (one per channel). A state the integrator
    /// accepted can always be evaluated; should the articulated inertia be exactly singular
    /// there, `out` is filled with NaN (use [`Simulation::try_sample`] to get the error).
    pub fn sample(&mut self, out: &mut [f64]) {
        if self.try_sample(out).is_err() {
            out.iter_mut().for_each(|v| *v = f64::NAN);
        }
    }

    /// As [`Simulation::sample`], returning the error of a state that cannot be evaluated.
    pub fn try_sample(&mut self, out: &mut [f64]) -> Result<(), SystemError> {
        let t = self.time();
        self.first_stage_at = None;
        if self
            .model
            .sample_with_derivative(t, &self.x, out, &mut self.first_stage)?
        {
            self.first_stage_at = Some(self.steps);
        }
        Ok(())
    }

    /// World poses and visual sizes of the helicopter's bodies, for rendering (empty for
    /// another model: its scene reads its own geometry).
    pub fn body_poses(&mut self) -> &[BodyPose] {
        match &mut self.model {
            AnyModel::Helicopter(h) => h.body_poses(&self.x, &mut self.poses),
            _ => self.poses.clear(),
        }
        &self.poses
    }

    /// Main rotor speed, rad/s.
    pub fn rotor_speed(&self) -> f64 {
        self.model.main_rotor_speed(&self.x)
    }

    /// The model.
    pub fn model(&self) -> &AnyModel {
        &self.model
    }

    /// The model, mutably (e.g. to set inputs).
    pub fn model_mut(&mut self) -> &mut AnyModel {
        self.first_stage_at = None;
        &mut self.model
    }

    /// The helicopter, when the scenario builds one.
    pub fn helicopter(&self) -> Option<&Helicopter> {
        self.model.helicopter()
    }

    /// The helicopter, mutably.
    pub fn helicopter_mut(&mut self) -> Option<&mut Helicopter> {
        self.first_stage_at = None;
        self.model.helicopter_mut()
    }

    /// The twin-rotor system, when the scenario builds one.
    pub fn twin_rotor(&self) -> Option<&TwinRotor> {
        self.model.twin_rotor()
    }

    /// The twin-rotor system, mutably.
    pub fn twin_rotor_mut(&mut self) -> Option<&mut TwinRotor> {
        self.first_stage_at = None;
        self.model.twin_rotor_mut()
    }

    /// The multirotor, when the scenario builds one.
    pub fn quadrotor(&self) -> Option<&Quadrotor> {
        self.model.quadrotor()
    }

    /// The multirotor, mutably.
    pub fn quadrotor_mut(&mut self) -> Option<&mut Quadrotor> {
        self.first_stage_at = None;
        self.model.quadrotor_mut()
    }

    /// Back to the initial state at t = 0 (inputs are kept).
    pub fn reset(&mut self) {
        self.x.copy_from_slice(&self.x0);
        self.steps = 0;
        self.first_stage_at = None;
        for (key, v) in &self.initial_live {
            // The keys were accepted at construction: setting them back cannot fail.
            let _ = self.model.set_live(key, *v);
        }
    }
}
