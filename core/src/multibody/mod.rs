//! Rigid multibody trees: the body/joint model, Featherstone's articulated-body algorithm for
//! forward dynamics, recursive Newton–Euler joint loads, sensors, energy and momentum.
//!
//! A [`Model`] (immutable: the tree and its parameters) and a [`Data`] (preallocated scratch) go
//! into every function, as `forward_dynamics(&model, &mut data, q, v, tau)`. Bodies are numbered
//! parent before child (`parent(i) < i`, checked by [`ModelBuilder::add_body`]), so each pass is a
//! plain loop over the bodies. The stages are named by what they depend on:
//! kinematics (q) → velocities (v) → forces (τ, f_ext, passive joint forces) → accelerations.
//!
//! Notation (Featherstone, *Rigid Body Dynamics Algorithms*, 2008; all per body i in body-i
//! coordinates unless noted):
//!
//! | name | meaning | unit |
//! |---|---|---|
//! | `q`, `v` | generalized positions and velocities (layout: [`JointType`]) | rad, m, quaternion; rad/s, m/s |
//! | `qdd` | q̈ = dv/dt | rad/s², m/s² |
//! | `tau` | actuator generalized forces; `tau_passive` spring + preload + damper + stops | N·m, N |
//! | `x_up[i]` | Plücker transform parent(i) → i: X_J(q_i) · X_T (the joint placement) | –, m |
//! | `x_world[i]` | world → i | –, m |
//! | `s` | motion subspace S_i: [axis; 0] revolute, [0; axis] prismatic, 1₆ free | – |
//! | `v[i]` | spatial velocity [ω; v_O] = x_up v_parent + S q̇ | rad/s, m/s |
//! | `c[i]` | velocity-product acceleration v_i ×m (S q̇) | rad/s², m/s² |
//! | `a[i]` | spatial acceleration with the base moving at −g (gravity as a fictitious base acceleration) | rad/s², m/s² |
//! | `ia[i]` | articulated-body inertia I^A | kg·m², kg·m, kg |
//! | `pa[i]` | articulated bias force p^A = v ×* I v − f_ext + children's terms | N·m, N |
//! | `u_vec[i]`, `d_inv[i]`, `u[i]` | U = I^A s, 1/D with D = sᵀ U, u = τ − sᵀ p^A | kg·m², 1/(kg·m²), N·m |
//! | `f_ext[i]` | external wrench about the body origin | N·m, N |
//! | `f[i]` | joint reaction (parent on child), from [`joint_reactions`] | N·m, N |
//!
//! A joint pivot D (or a Cholesky pivot of a free joint) at or below [`SINGULAR_PIVOT`] relative to
//! the trace of the matching block of I^A is reported as [`DynamicsError::Singular`] naming the body.

mod config;
mod data;
mod dynamics;
mod energy;
mod model;
mod rnea;
mod system;

pub use self::data::Data;
pub use self::dynamics::{
    DynamicsError, SINGULAR_PIVOT, forward_dynamics, forward_dynamics_at_held_configuration,
    forward_dynamics_from_kinematics, forward_dynamics_local, forward_kinematics,
    kinematics_at_held_configuration, passive_forces,
};
pub use self::energy::{center_of_mass, kinetic_energy, potential_energy, total_momentum};
pub use self::model::{
    BodyId, BodySpec, JointParams, JointType, Model, ModelBuilder, ModelError, WORLD,
};
pub use self::rnea::{inverse_dynamics, joint_reactions, mass_matrix};
pub use self::system::MultibodySystem;

#[cfg(test)]
mod tests;
