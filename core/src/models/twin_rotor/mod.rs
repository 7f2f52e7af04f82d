//! The twin-rotor MIMO system (TRMS) of paper 002 §2: the Feedback 33-220 laboratory rig.
//!
//! A beam on a two-axis pivot: pitch αv about a horizontal axis (positive: main rotor up) and yaw
//! αh about the vertical (positive: counterclockwise seen from above). The main rotor at
//! distance l_m on one end blows along the beam's normal and lifts it; the tail rotor at l_t on
//! the other end blows along the pitch axis and turns it. A counterweight hangs under the pivot
//! on its rod. Each rotor sits on a DC motor.
//!
//! # Equations (derived in `docs/model.md` §TRMS by Lagrange's method)
//! Kinetic energy, with the rotors' spin (ω_m about the beam normal, ω_t about the pitch axis,
//! both relative to the beam) and their spin inertias J_m, J_t:
//! T = ½ J_v α̇v² + ½ J_h(αv) α̇h² + ½ J_m (ω_m + α̇h cos αv)² + ½ J_t (ω_t + α̇v)², with
//! J_h = D sin²αv + E cos²αv + F. The generalized forces are gravity
//! g[(A − B) cos αv − C sin αv], the thrusts l_m F_m (pitch) and l_t F_t cos αv (yaw), the rotor
//! drag torques, viscous friction k_v α̇v and k_h α̇h, a cable spring k_c αh and the stops. The
//! motor torques are internal: the beam feels their reaction. This gives
//! - (J_v + J_t) α̈v = g[(A−B) cos αv − C sin αv] + l_m F_m − k_v α̇v − J_t ω̇_t − Q_t
//!   + ½ (D − E) sin 2αv α̇h² − L_m α̇h sin αv
//! - (J_h + J_m cos²αv) α̈h = −J̇_h α̇h − cos αv [J_m (ω̇_m − α̇h α̇v sin αv) + Q_m]
//!   + L_m α̇v sin αv + l_t F_t cos αv − k_h α̇h − k_c αh
//!
//! with L_m = J_m (ω_m + α̇h cos αv). Paper 002 writes the pitch equation's centrifugal term as
//! −½ Ω_h² (A + B + C) sin 2αv, which is not dimensionally an inertia (A, B, C are kg·m); the
//! Lagrangian gives ½ (D − E) sin 2αv α̇h² (the UPV script's H = A l_t + B l_m + … is the same
//! E − D up to its rod terms).
//! - Motors (paper 002 eq. 28, as a speed response): T ω̇ = k_ω u − ω.
//! - Thrust and drag torque, quadratic and different in each direction: F = k_f± ω|ω|,
//!   Q = k_q± ω|ω|.
//! - Stops at αv ∈ [pitch_lower, pitch_upper], |αh| ≤ yaw_limit: −k_s (α − α_limit) − c_s α̇ past
//!   a limit (the damping only while moving further in).
//!
//! # Control
//! Per axis an optional PID ([`crate::control::Pid`], derivative filter, conditional-integration
//! anti-windup) on the error r(t) − α, added to the manual voltage; the sum is limited to
//! ±`voltage_limit`. Cross-decoupling adds `decoupling` × ω_m / k_ω,m (the main rotor's speed in
//! volts of its motor) to the tail voltage.
//!
//! # State, inputs, channels
//! x = [αv, αh, α̇v, α̇h, ω_m, ω_t, then (integral, filter) of each closed loop, pitch first].
//! Inputs: `main_voltage`, `tail_voltage` (V, the manual / feed-forward voltages). Channels:
//! `time` (s), `pitch`, `yaw` (rad), `pitch_rate`, `yaw_rate`, `main_speed`, `tail_speed` (rad/s),
//! `main_voltage`, `tail_voltage` (V, after the loops and the limit), `main_thrust`,
//! `tail_thrust` (N), `main_motor_torque`, `tail_motor_torque` (N·m), `pitch_ref`, `yaw_ref`
//! (rad), `yaw_momentum` (N·m·s, the vertical angular momentum S_h).

mod identified;
mod params;
mod system;

pub use identified::{IdentifiedCoefficients, IdentifiedRates};
pub use params::{
    Beam, Control, Form, Identified, Initial, Limits, Loop, PARAMS, RotorMotor, TwinRotorParams,
};
pub use system::{
    BeamCoefficients, Loads, MAIN_SPEED, PITCH, PITCH_RATE, PLANT_LEN, TAIL_SPEED, TwinRotor, YAW,
    YAW_RATE, signed_square,
};

use crate::integrate::SystemError;
use crate::models::{Capabilities, DofInfo, DofRole, Linearizable, Model, Setpoint};
use crate::scenario::ModelKind;
use std::sync::OnceLock;

/// Channel names and units, in [`Model::sample`] order.
const CHANNELS: [(&str, &str); 16] = [
    ("time", "s"),
    ("pitch", "rad"),
    ("yaw", "rad"),
    ("pitch_rate", "rad/s"),
    ("yaw_rate", "rad/s"),
    ("main_speed", "rad/s"),
    ("tail_speed", "rad/s"),
    ("main_voltage", "V"),
    ("tail_voltage", "V"),
    ("main_thrust", "N"),
    ("tail_thrust", "N"),
    ("main_motor_torque", "N·m"),
    ("tail_motor_torque", "N·m"),
    ("pitch_ref", "rad"),
    ("yaw_ref", "rad"),
    ("yaw_momentum", "N·m·s"),
];

fn channel_names() -> &'static [String] {
    static NAMES: OnceLock<Vec<String>> = OnceLock::new();
    NAMES.get_or_init(|| CHANNELS.iter().map(|(n, _)| n.to_string()).collect())
}

fn channel_units() -> &'static [&'static str] {
    static UNITS: OnceLock<Vec<&'static str>> = OnceLock::new();
    UNITS.get_or_init(|| CHANNELS.iter().map(|(_, u)| *u).collect())
}

/// The identified form's units: its rotor speeds are in the identification's unit u.
fn identified_channel_units() -> &'static [&'static str] {
    static UNITS: OnceLock<Vec<&'static str>> = OnceLock::new();
    UNITS.get_or_init(|| {
        CHANNELS
            .iter()
            .map(|(n, u)| if n.ends_with("_speed") { "u" } else { *u })
            .collect()
    })
}

const INPUTS: [&str; 2] = ["main_voltage", "tail_voltage"];

/// Label weight of a rotor speed per unit spin inertia (see [`Linearizable::dofs`]).
const SPEED_LABEL_WEIGHT: f64 = 1e-2;
/// Label weight of a controller state, in the beam's kg·m².
const CONTROLLER_LABEL_WEIGHT: f64 = 1e-4;

impl Linearizable for TwinRotor {
    fn input_len(&self) -> usize {
        2
    }
    fn inputs(&self, u: &mut [f64]) {
        u.copy_from_slice(&self.voltages());
    }
    fn set_inputs(&mut self, u: &[f64]) -> Result<(), SystemError> {
        // Linearization perturbs the inputs slightly past the limit too: no range check here.
        self.inputs = [u[0], u[1]];
        Ok(())
    }
    fn input_name(&self, i: usize) -> String {
        format!("{} (V)", INPUTS[i])
    }
    fn output_len(&self) -> usize {
        CHANNELS.len()
    }
    fn outputs(&mut self, t: f64, x: &[f64], y: &mut [f64]) -> Result<(), SystemError> {
        Model::sample(self, t, x, y)
    }
    fn output_name(&self, i: usize) -> String {
        format!("{} ({})", CHANNELS[i].0, Model::channel_units(self)[i])
    }
    fn tangent_scale(&self, x: &[f64], j: usize) -> f64 {
        x[j].abs()
    }
    fn dofs(&self) -> Vec<DofInfo> {
        let k = self.coefficients();
        let x0 = self.initial_state();
        let c = x0[PITCH].cos();
        let mut out = vec![
            DofInfo::plain(
                "beam pitch".to_string(),
                PITCH,
                Some(PITCH_RATE),
                k.jv + self.params().tail.spin_inertia,
            ),
            DofInfo::plain(
                "beam yaw".to_string(),
                YAW,
                Some(YAW_RATE),
                k.jh(x0[PITCH]) + self.params().main.spin_inertia * c * c,
            ),
            // Label weights: a mode is named after the beam motion it shows. The rotor speeds
            // (hundreds of rad/s per radian of beam motion) and the controller states are
            // weighted low, so they name a mode only when the beam hardly moves in it.
            DofInfo::plain(
                "main rotor speed".to_string(),
                MAIN_SPEED,
                None,
                SPEED_LABEL_WEIGHT * self.params().main.spin_inertia,
            )
            .with_role(DofRole::Drive),
            DofInfo::plain(
                "tail rotor speed".to_string(),
                TAIL_SPEED,
                None,
                SPEED_LABEL_WEIGHT * self.params().tail.spin_inertia,
            )
            .with_role(DofRole::Drive),
        ];
        for (name, cl) in [("pitch", self.pitch_loop), ("yaw", self.yaw_loop)] {
            if let Some(j) = cl.map(|cl| cl.states) {
                out.push(
                    DofInfo::plain(
                        format!("{name} PID integral"),
                        j,
                        None,
                        CONTROLLER_LABEL_WEIGHT,
                    )
                    .with_role(DofRole::Controller),
                );
                out.push(
                    DofInfo::plain(
                        format!("{name} PID filter"),
                        j + 1,
                        None,
                        CONTROLLER_LABEL_WEIGHT,
                    )
                    .with_role(DofRole::Controller),
                );
            }
        }
        out
    }
}

impl Model for TwinRotor {
    fn kind(&self) -> ModelKind {
        ModelKind::TwinRotor
    }
    fn initial_state(&self) -> Vec<f64> {
        TwinRotor::initial_state(self)
    }
    fn channel_names(&self) -> &[String] {
        channel_names()
    }
    fn channel_units(&self) -> &[&'static str] {
        if self.identified.is_some() {
            identified_channel_units()
        } else {
            channel_units()
        }
    }
    fn sample(&mut self, t: f64, x: &[f64], out: &mut [f64]) -> Result<(), SystemError> {
        let mut dx = [0.0; PLANT_LEN + 4];
        let loads = self.evaluate(t, x, &mut dx[..self.n]);
        let values = [
            t,
            x[PITCH],
            x[YAW],
            x[PITCH_RATE],
            x[YAW_RATE],
            x[MAIN_SPEED],
            x[TAIL_SPEED],
            loads.voltage[0],
            loads.voltage[1],
            loads.thrust[0],
            loads.thrust[1],
            loads.motor_torque[0],
            loads.motor_torque[1],
            loads.reference[0],
            loads.reference[1],
            self.yaw_momentum(x),
        ];
        out.copy_from_slice(&values);
        Ok(())
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities::CONTROL_RIG
    }
    fn main_rotor_speed(&self, x: &[f64]) -> f64 {
        x[MAIN_SPEED]
    }
    fn setpoints(&self) -> Vec<Setpoint> {
        vec![
            Setpoint {
                name: "pitch",
                channel: "pitch",
                reference: "pitch_ref",
                closed: self.pitch_loop.is_some(),
                steps: self.params().control.pitch.step != 0.0,
                step_keys: "control.pitch.step (rad) and control.pitch.step_time (s)",
                close_with: "control.pitch.enabled=true",
            },
            Setpoint {
                name: "yaw",
                channel: "yaw",
                reference: "yaw_ref",
                closed: self.yaw_loop.is_some(),
                steps: self.params().control.yaw.step != 0.0,
                step_keys: "control.yaw.step (rad) and control.yaw.step_time (s)",
                close_with: "control.yaw.enabled=true",
            },
        ]
    }
    fn equilibrium_frozen(&self) -> Vec<usize> {
        let mut frozen = Vec::new();
        // Without a yaw loop or cable spring every yaw angle is an equilibrium: hold it (the
        // beam may then turn at a steady rate, a relative equilibrium).
        if self.yaw_loop.is_none() && self.params().beam.yaw_cable == 0.0 {
            frozen.push(YAW);
        }
        // The integral of a loop without integral action is inert.
        for cl in [self.pitch_loop, self.yaw_loop].into_iter().flatten() {
            if cl.pid.ki == 0.0 {
                frozen.push(cl.states);
            }
        }
        frozen
    }
}

#[cfg(test)]
mod tests;
