//! The models, behind one boundary.
//!
//! - [`model`]: the [`Linearizable`] and [`Model`] traits and the factory [`AnyModel`];
//! - [`simulation`]: the one [`Simulation`] (integrator, clock, history-free stepping) for every model;
//! - [`dofs`]: what a degree of freedom is (label, typed role, blade hinge), for the studies;
//! - [`golden`]: the short runs of every preset that hold native and wasm to the same numbers;
//! - [`helicopter`]: the articulated multibody helicopter of paper 000, built from a scenario;
//! - [`twin_rotor`]: the twin-rotor MIMO system (Feedback 33-220) of paper 002;
//! - [`quadrotor`]: the multirotor (4, 6 or 8 rotors) of paper 002, its controllers and missions.

pub mod dofs;
pub mod golden;
pub mod helicopter;
pub mod model;
pub mod quadrotor;
pub mod simulation;
pub mod twin_rotor;

pub use dofs::{BladeDof, DofInfo, DofRole, MbcDof, MbcKind};
pub use model::{AnyModel, Capabilities, Linearizable, Model, Setpoint};
pub use simulation::Simulation;
