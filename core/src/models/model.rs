//! The model boundary: what the rest of RotorLab (the simulation, the studies, the CLI and the
//! page) needs from a model, as the [`Linearizable`] and [`Model`] traits, and the factory
//! [`AnyModel`] that builds the model a scenario names.
//!
//! Adding a model: a folder `models/NAME/` with its parameter section (schema, parameter table,
//! validation), its [`System`], and these two traits; one variant in
//! [`crate::scenario::ModelParams`] and here in [`AnyModel`]. The compiler lists every `match`
//! that must learn the new variant.

use super::dofs::DofInfo;
use super::helicopter::Helicopter;
use super::quadrotor::Quadrotor;
use super::twin_rotor::TwinRotor;
use crate::integrate::{System, SystemError};
use crate::scenario::{ModelKind, ModelParams, Scenario, ScenarioError};

/// A [`System`] with inputs and outputs, so it can be linearized in control notation.
///
/// Every method has a default: no inputs, no outputs, one DOF per tangent component.
pub trait Linearizable: System {
    /// Number of inputs m.
    fn input_len(&self) -> usize {
        0
    }
    /// Current input values (length m), e.g. actuator torques N·m, pitch angles rad.
    fn inputs(&self, _u: &mut [f64]) {}
    /// Sets the input values (length m); they act on every following `derivative` call.
    fn set_inputs(&mut self, _u: &[f64]) -> Result<(), SystemError> {
        Ok(())
    }
    /// Name of input i, with its unit.
    fn input_name(&self, i: usize) -> String {
        format!("u{i}")
    }
    /// Number of outputs p.
    fn output_len(&self) -> usize {
        0
    }
    /// Output (sensor) values at (t, x), length p.
    fn outputs(&mut self, _t: f64, _x: &[f64], _y: &mut [f64]) -> Result<(), SystemError> {
        Ok(())
    }
    /// Name of output i, with its unit.
    fn output_name(&self, i: usize) -> String {
        format!("y{i}")
    }
    /// Typical magnitude of tangent component j at x, scaling its difference step. Default:
    /// |x_j| when the tangent space is the state space, else 1.
    fn tangent_scale(&self, x: &[f64], j: usize) -> f64 {
        if self.tangent_len() == self.state_len() {
            x[j].abs()
        } else {
            1.0
        }
    }
    /// The model's degrees of freedom, for mode labels. Default: every tangent component is
    /// its own first-order DOF named by `tangent_name`, with unit inertia.
    fn dofs(&self) -> Vec<DofInfo> {
        (0..self.tangent_len())
            .map(|j| DofInfo::plain(self.tangent_name(j), j, None, 1.0))
            .collect()
    }
    /// Rotor speed Ω of rotor `rotor` at state x, rad/s (None when the model has no such rotor).
    fn rotor_speed(&self, _x: &[f64], _rotor: usize) -> Option<f64> {
        None
    }
    /// Azimuth ψ of blade 0 of rotor `rotor` at state x, rad (None when not modeled).
    fn rotor_azimuth(&self, _x: &[f64], _rotor: usize) -> Option<f64> {
        None
    }
}

/// What a model can do, for the studies and the front ends to decide what to offer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Capabilities {
    /// The scenario key of a rotor speed that the speed studies (Campbell/fan, stability over
    /// speed, Floquet) sweep, if the model has a rotor with blades.
    pub rotor_speed_key: Option<&'static str>,
    /// Blades of the main rotor (0: no bladed rotor; multi-blade coordinates need 3 or more).
    pub blade_count: usize,
    /// Whether the equations are periodic in time at a constant rotor speed (Floquet applies).
    pub periodic: bool,
    /// Whether the model has set-points that a step response can follow.
    pub setpoints: bool,
}

impl Capabilities {
    /// A model with set-points and no bladed rotor (the twin-rotor system, the multirotor): no
    /// speed studies, no Floquet, step responses.
    pub const CONTROL_RIG: Capabilities = Capabilities {
        rotor_speed_key: None,
        blade_count: 0,
        periodic: false,
        setpoints: true,
    };
}

/// A set-point the model follows (a closed loop), for step responses: the channel that
/// responds and the channel of its reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Setpoint {
    /// Name, e.g. `pitch`.
    pub name: &'static str,
    /// Channel of the response.
    pub channel: &'static str,
    /// Channel of the reference.
    pub reference: &'static str,
    /// Whether the loop is closed in this scenario.
    pub closed: bool,
    /// Whether the scenario steps this set-point (a nonzero step).
    pub steps: bool,
    /// The keys that make it step, for messages, e.g. `control.pitch.step (rad) and
    /// control.pitch.step_time (s)`.
    pub step_keys: &'static str,
    /// The override that closes the loop, for messages, e.g. `control.pitch.enabled=true`.
    pub close_with: &'static str,
}

/// A model as the simulation, the studies and the front ends see it.
pub trait Model: Linearizable {
    /// Which model family it is.
    fn kind(&self) -> ModelKind;
    /// The state at t = 0.
    fn initial_state(&self) -> Vec<f64>;
    /// Channel (sensor) names, in [`Model::sample`] order.
    fn channel_names(&self) -> &[String];
    /// Channel units.
    fn channel_units(&self) -> &[&'static str];
    /// Every channel at (t, x) into `out` (one per channel).
    fn sample(&mut self, t: f64, x: &[f64], out: &mut [f64]) -> Result<(), SystemError>;
    /// As [`Model::sample`], and dx/dt at (t, x) into `dxdt` when the sample evaluates the
    /// model anyway (the next RK4 step then starts from it, see
    /// [`crate::integrate::Rk4::step_with_first_stage`]); returns whether it wrote `dxdt`.
    /// Default: the sample alone.
    fn sample_with_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
        _dxdt: &mut [f64],
    ) -> Result<bool, SystemError> {
        self.sample(t, x, out)?;
        Ok(false)
    }
    /// What the model can do.
    fn capabilities(&self) -> Capabilities;
    /// Speed of the main rotor at x, rad/s (for display).
    fn main_rotor_speed(&self, x: &[f64]) -> f64;
    /// Tangent components an equilibrium search holds at their initial value, their rate
    /// equations dropped: angles that keep turning at a relative equilibrium (a hub azimuth, a
    /// free yaw) and inert states.
    fn equilibrium_frozen(&self) -> Vec<usize>;
    /// The set-points the model has (empty when none).
    fn setpoints(&self) -> Vec<Setpoint> {
        Vec::new()
    }
    /// Sets live parameter `key` (one of [`ModelKind::live_keys`], validated there) to `value`
    /// while running, without a rebuild; a model without live keys refuses every key.
    fn set_live(&mut self, key: &str, value: f64) -> Result<(), ScenarioError> {
        Err(ScenarioError::Inconsistent {
            key: key.into(),
            value: value.to_string(),
            reason: format!("the {} has no live parameters", self.kind().title()),
        })
    }
}

/// The model a scenario builds: one variant per model family.
#[derive(Clone, Debug)]
pub enum AnyModel {
    /// The articulated helicopter.
    Helicopter(Box<Helicopter>),
    /// The twin-rotor MIMO system.
    TwinRotor(Box<TwinRotor>),
    /// The multirotor.
    Quadrotor(Box<Quadrotor>),
}

macro_rules! each {
    ($self:expr, $m:ident => $e:expr) => {
        match $self {
            AnyModel::Helicopter($m) => $e,
            AnyModel::TwinRotor($m) => $e,
            AnyModel::Quadrotor($m) => $e,
        }
    };
}

impl AnyModel {
    /// Validates scenario `s` and builds its model.
    pub fn new(s: &Scenario) -> Result<Self, ScenarioError> {
        Ok(match &s.model {
            ModelParams::Helicopter(_) => AnyModel::Helicopter(Box::new(Helicopter::new(s)?)),
            ModelParams::TwinRotor(_) => AnyModel::TwinRotor(Box::new(TwinRotor::new(s)?)),
            ModelParams::Quadrotor(_) => AnyModel::Quadrotor(Box::new(Quadrotor::new(s)?)),
        })
    }

    /// The helicopter, when it is one.
    pub fn helicopter(&self) -> Option<&Helicopter> {
        match self {
            AnyModel::Helicopter(h) => Some(h),
            _ => None,
        }
    }

    /// The helicopter, mutably.
    pub fn helicopter_mut(&mut self) -> Option<&mut Helicopter> {
        match self {
            AnyModel::Helicopter(h) => Some(h),
            _ => None,
        }
    }

    /// The twin-rotor system, when it is one.
    pub fn twin_rotor(&self) -> Option<&TwinRotor> {
        match self {
            AnyModel::TwinRotor(t) => Some(t),
            _ => None,
        }
    }

    /// The multirotor, when it is one.
    pub fn quadrotor(&self) -> Option<&Quadrotor> {
        match self {
            AnyModel::Quadrotor(q) => Some(q),
            _ => None,
        }
    }

    /// The multirotor, mutably.
    pub fn quadrotor_mut(&mut self) -> Option<&mut Quadrotor> {
        match self {
            AnyModel::Quadrotor(q) => Some(q),
            _ => None,
        }
    }

    /// The twin-rotor system, mutably.
    pub fn twin_rotor_mut(&mut self) -> Option<&mut TwinRotor> {
        match self {
            AnyModel::TwinRotor(t) => Some(t),
            _ => None,
        }
    }
}

impl System for AnyModel {
    fn state_len(&self) -> usize {
        each!(self, m => System::state_len(&**m))
    }
    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        each!(self, m => System::derivative(&mut **m, t, x, dxdt))
    }
    fn admissible(&mut self, x: &[f64]) -> Result<(), SystemError> {
        each!(self, m => System::admissible(&mut **m, x))
    }
    fn project(&self, x: &mut [f64]) {
        each!(self, m => System::project(&**m, x))
    }
    fn tangent_len(&self) -> usize {
        each!(self, m => System::tangent_len(&**m))
    }
    fn retract(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        each!(self, m => System::retract(&**m, x, dx, out))
    }
    fn local_difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        each!(self, m => System::local_difference(&**m, x0, x1, out))
    }
    fn tangent_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), SystemError> {
        each!(self, m => System::tangent_derivative(&mut **m, t, x, out))
    }
    fn tangent_derivative_reusing(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), SystemError> {
        each!(self, m => System::tangent_derivative_reusing(&mut **m, t, x, out))
    }
    fn state_name(&self, i: usize) -> String {
        each!(self, m => System::state_name(&**m, i))
    }
    fn tangent_name(&self, i: usize) -> String {
        each!(self, m => System::tangent_name(&**m, i))
    }
}

impl Linearizable for AnyModel {
    fn input_len(&self) -> usize {
        each!(self, m => Linearizable::input_len(&**m))
    }
    fn inputs(&self, u: &mut [f64]) {
        each!(self, m => Linearizable::inputs(&**m, u))
    }
    fn set_inputs(&mut self, u: &[f64]) -> Result<(), SystemError> {
        each!(self, m => Linearizable::set_inputs(&mut **m, u))
    }
    fn input_name(&self, i: usize) -> String {
        each!(self, m => Linearizable::input_name(&**m, i))
    }
    fn output_len(&self) -> usize {
        each!(self, m => Linearizable::output_len(&**m))
    }
    fn outputs(&mut self, t: f64, x: &[f64], y: &mut [f64]) -> Result<(), SystemError> {
        each!(self, m => Linearizable::outputs(&mut **m, t, x, y))
    }
    fn output_name(&self, i: usize) -> String {
        each!(self, m => Linearizable::output_name(&**m, i))
    }
    fn tangent_scale(&self, x: &[f64], j: usize) -> f64 {
        each!(self, m => Linearizable::tangent_scale(&**m, x, j))
    }
    fn dofs(&self) -> Vec<DofInfo> {
        each!(self, m => Linearizable::dofs(&**m))
    }
    fn rotor_speed(&self, x: &[f64], rotor: usize) -> Option<f64> {
        each!(self, m => Linearizable::rotor_speed(&**m, x, rotor))
    }
    fn rotor_azimuth(&self, x: &[f64], rotor: usize) -> Option<f64> {
        each!(self, m => Linearizable::rotor_azimuth(&**m, x, rotor))
    }
}

impl Model for AnyModel {
    fn kind(&self) -> ModelKind {
        each!(self, m => Model::kind(&**m))
    }
    fn initial_state(&self) -> Vec<f64> {
        each!(self, m => Model::initial_state(&**m))
    }
    fn channel_names(&self) -> &[String] {
        each!(self, m => Model::channel_names(&**m))
    }
    fn channel_units(&self) -> &[&'static str] {
        each!(self, m => Model::channel_units(&**m))
    }
    fn sample(&mut self, t: f64, x: &[f64], out: &mut [f64]) -> Result<(), SystemError> {
        each!(self, m => Model::sample(&mut **m, t, x, out))
    }
    fn sample_with_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
        dxdt: &mut [f64],
    ) -> Result<bool, SystemError> {
        each!(self, m => Model::sample_with_derivative(&mut **m, t, x, out, dxdt))
    }
    fn capabilities(&self) -> Capabilities {
        each!(self, m => Model::capabilities(&**m))
    }
    fn main_rotor_speed(&self, x: &[f64]) -> f64 {
        each!(self, m => Model::main_rotor_speed(&**m, x))
    }
    fn equilibrium_frozen(&self) -> Vec<usize> {
        each!(self, m => Model::equilibrium_frozen(&**m))
    }
    fn setpoints(&self) -> Vec<Setpoint> {
        each!(self, m => Model::setpoints(&**m))
    }
    fn set_live(&mut self, key: &str, value: f64) -> Result<(), ScenarioError> {
        each!(self, m => Model::set_live(&mut **m, key, value))
    }
}
