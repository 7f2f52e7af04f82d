//! The articulated multibody helicopter, built from a [`Scenario`](crate::scenario::Scenario).
//!
//! # The tree
//! World → fuselage (free 6-DOF; fixed as on a whirl tower; free on landing-gear springs; or, on
//! the ground-resonance stand, two carriages on prismatic x and y joints) → main hub (revolute
//! about the shaft, fuselage +z at `rotor.hub_height`) → per blade k (azimuth ψ_k = 2πk/N):
//! flap hinge at radius e (axis −y of the blade-azimuth frame, β > 0 up) → lag hinge
//! `lag_offset` further out (axis −z, ζ > 0 back) → feather hinge (axis +x along the span,
//! θ > 0 nose up) → rigid blade. A locked hinge is no joint at all: its rotation at the initial
//! angle (flap0, lag0, pitch) is folded into the placement of the next joint, so "lag off"
//! removes the DOF (and its cost) and keeps the geometry. Hinge links are massless; the blade's
//! mass, CG (`cg_radius` from the feather hinge along the span) and principal inertia about the
//! CG (i_feather, i_flap, i_lag along the blade axes) sit on the last free hinge's body. The tail
//! rotor hangs on the fuselage at (x, y, z) with its shaft along fuselage +y: hub → flap → feather.
//!
//! # Notation
//! | symbol | meaning | unit |
//! |---|---|---|
//! | Ω, Ω_ref | hub rate relative to its support, its reference | rad/s |
//! | Q | drive torque, applied between support and hub (the fuselage feels −Q) | N·m |
//! | β, ζ, θ | flap, lag, feather angles | rad |
//! | e | flap-hinge offset | m |
//! | m, S, I | blade mass, first and second mass moments about a hinge | kg, kg·m, kg·m² |
//! | K | hinge spring | N·m/rad |
//! | k_θ, δ3 | pitch-link stiffness, pitch-flap coupling angle | N·m/rad, rad |
//!
//! # Equations
//! The multibody equations M(q) v̇ + h(q, v) = τ + τ_passive + Jᵀ f_ext are solved by the
//! articulated-body algorithm of [`crate::multibody`]. On top of it:
//! - **Rotor speed** (paper 000 §3.3): Ω_ref(t) = min(Ω0 + α t, Ωset) (`speed.mode = "ramp"`)
//!   or Ωset (`"constant"`, hub starting at Ωset); Q = k_p e + k_i ∫e dt + k_d ė, e = Ω_ref − Ω,
//!   ė from a first-order filter (τ_d), |Q| ≤ `torque_limit` with conditional integration. The
//!   tail rotor's PID tracks Ω_tail,ref = gearing × Ω (the measured main rotor speed).
//! - **Pitch links**: V = ½ k_θ (θ − θ_c)², θ_c = θ0 + u_coll − tan δ3 · β, so the feather
//!   coordinate gets −k_θ (θ − θ_c) and, with δ3, the flap coordinate −k_θ tan δ3 (θ − θ_c).
//! - **Fuselage holds** (paper 000 §4, free and gear mounts): per enabled axis
//!   F = k_p e + k_i ∫e − k_d ẋ with e = target − x, on world x, y, z (force at the CG) and on the
//!   Z-Y-X Euler angles roll φ, pitch θ, yaw ψ (torque about the Euler axis: body x for roll,
//!   the yawed y for pitch, world z for yaw; exact for one axis at a time, small-angle otherwise).
//!   Landing gear adds −k x − c ẋ per axis the same way.
//! - **Stand** (mount `stand`): outer carriage on the axis of the larger effective mass, of mass
//!   m_big − m_small; inner carriage of mass m_small − m_hub; so the non-rotating mass along x is
//!   `stand.mass_x` and along y `stand.mass_y`, hub included, blades adding through the dynamics.
//!   Springs and dampers act in the prismatic joints.
//!
//! For a blade on a hub turning at constant Ω (fixed hub, no gravity), linearizing gives
//! flap ν_β² = 1 + e S/I + K_β/(I Ω²) and lag ν_ζ² = e S/I + K_ζ/(I Ω²) per rev, S and I about the
//! hinge (tested in `tests`).
//!
//! # Assumptions
//! Rigid blades; no aerodynamics (so no rotor thrust and no tail-rotor anti-torque: hold the yaw
//! or the fuselage counter-rotates); massless hinge links; locked hinges rigid; Euler-angle
//! holds and gear springs are small-angle laws.
//!
//! # Singularities
//! At spin-up from rest with a small hinge offset the centrifugal lag stiffness e S Ω² is almost
//! zero, so the drive torque must be carried by the lag damper, spring or stops; without them
//! the blades swing back toward 90°, where the feather axis lies on the flap axis and the mass
//! matrix is singular. A blade with free flap, lag and feather hinges whose |ζ| reaches
//! [`LAG_GUARD`] (85°) stops the step with a message naming the blade and the lag joint; a
//! singular articulated inertia (any cause) stops it naming the body. Any free flap or lag hinge
//! whose angle reaches [`HINGE_GUARD`] (±90°) stops the step too, with a message that names
//! the blade and says why in words (a lag motion that grew without bound on a moving hub is
//! ground resonance): past it the run has no physical meaning. The integrators then keep the
//! last good state.
//!
//! # Channels
//! | channel | unit | meaning |
//! |---|---|---|
//! | `time` | s | simulated time |
//! | `omega`, `omega_ref` | rad/s | main rotor speed and its reference |
//! | `azimuth` | rad | main hub angle in [0, 2π) (blade 1 at ψ = azimuth) |
//! | `torque` | N·m | main drive torque Q (PID + input) |
//! | `tail_omega`, `tail_omega_ref`, `tail_torque` | rad/s, rad/s, N·m | tail rotor (when built) |
//! | `bladeN_flap`, `bladeN_lag`, `bladeN_feather` | rad | main blade N (from 1) hinge angles (locked: the fixed angle) |
//! | `bladeN_flap_rate`, `…_lag_rate`, `…_feather_rate` | rad/s | their rates (locked: 0) |
//! | `tail_bladeN_flap`, `…_feather` (+ `_rate`) | rad, rad/s | tail blades |
//! | `fus_x`, `fus_y`, `fus_z` | m | fuselage CG (stand: inner carriage) position, world |
//! | `fus_roll`, `fus_pitch`, `fus_yaw` | rad | Z-Y-X Euler angles |
//! | `fus_vx`, `fus_vy`, `fus_vz` | m/s | CG velocity, world axes |
//! | `fus_p`, `fus_q`, `fus_r` | rad/s | body angular rates, fuselage axes |
//! | `acc_cg_x/y/z` | m/s² | accelerometer at the CG: specific force a − g, fuselage axes |
//! | `acc_pt_x/y/z` | m/s² | accelerometer at `fuselage.sensor_x/y/z`, fuselage axes |
//! | `hub_fx/fy/fz`, `hub_mx/my/mz` | N, N·m | load the main rotor applies to the fuselage at the hub center, fuselage axes |
//!
//! # Inputs (for linearization)
//! `main_torque` (N·m, added to Q), `main_collective` (rad, added to θ0), the tail pair when
//! built, `force_x/y/z` (N, world axes, at the fuselage CG or on the stand carriage).

mod aero;
mod build;
mod channels;
mod labels;
mod linear;
pub mod param_table;
pub mod params;
mod system;
mod validate;

pub use crate::models::simulation::Simulation;
pub use labels::{
    BodyKind, BodyPose, ControllerLabel, DofLabel, JointLabel, RotorKind, TangentLabel,
};
pub use linear::{blade_count, hub_azimuth_tangent, tangent_names};
pub use system::{HINGE_GUARD, HINGE_GUARD_GUESS, Helicopter, LAG_GUARD, LIVE_KEYS};

#[cfg(test)]
mod aero_tests;
#[cfg(test)]
mod tests;
