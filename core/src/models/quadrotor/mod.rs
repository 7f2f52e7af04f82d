//! The multirotor of paper 002 §3: a rigid airframe with 4, 6 or 8 rotors, its flight
//! controller and waypoint missions.
//!
//! # Frames and conventions
//! World: x, y horizontal, z up; gravity −g ẑ. Body: x forward (the nose), y left, z up, origin
//! at the centre of mass. Attitude: the unit quaternion body → world; the channels give Z-Y-X
//! Euler angles (yaw ψ about z, then pitch θ about y, then roll φ about x), so positive pitch
//! is nose down and positive roll is right side down. Rotor k sits at azimuth
//! `first_azimuth + 2π(k−1)/n` on a circle of radius `frame.arm`; rotor 1 turns clockwise seen
//! from above when `first_clockwise`, and neighbours turn opposite ways (spin s = +1:
//! counterclockwise).
//!
//! # Equations
//! The airframe is one body on the multibody engine's free joint, so Newton–Euler with
//! m v̇ = F and J ω̇ + ω × J ω = τ in body axes. The loads, in body axes:
//! - rotor k: thrust F_k = k_η ω_k² − k_z ω_k v_z along +z at its hub (v_z the hub's axial air
//!   velocity: induced inflow); rotor drag −k_d ω_k v⊥ at the hub, against the hub's in-plane
//!   air velocity (edgewise flight and wind); the motor's reaction
//!   −s_k k_m ω_k² about z. Rotor spin inertia is left out (no gyroscopic or spin-up torque);
//! - body drag −diag(K1, K2, K3) v_air and rate damping −diag(K4, K5, K6) ω (paper 002's
//!   K's, linear), with v_air = v − w(t) the velocity relative to the wind;
//! - the ground z = 0 under each foot (below each hub by `frame.leg`): a spring–damper
//!   N = max(0, −k z − c ż), which never pulls, and friction −μ N v_t / √(|v_t|² + ε²), a Coulomb
//!   law regularized below ε = 1 cm/s;
//! - the wind w(t): steady, a 1-cosine gust and Dryden-type turbulence ([`turbulence`]: three
//!   Gauss–Markov states driven by seeded noise);
//! - motors: ω̇_k = (ω_cmd,k − ω_k)/τ_m, with ω_cmd held to [ω_min, ω_max].
//!
//! Hover: every rotor at ω_h = √(m g / (n k_η)); the yaw torques cancel since half the rotors
//! turn each way.
//!
//! # Control
//! The mixer B maps the rotor speeds squared to [T, τx, τy, τz] (column k:
//! [k_η, k_η y_k, −k_η x_k, −s_k k_m]); the controllers ask for T and τ and the inverse (the
//! pseudo-inverse for 6 and 8 rotors) gives ω_cmd.
//! - `cascaded`: position → velocity (P, limited to `max_speed`, `max_climb`) → acceleration
//!   (PI, the integral limited) → thrust vector m(a + g ẑ) (tilt limited to `max_tilt`) →
//!   attitude R_d with the set heading → body rates ω_ref = −K e_R, e_R = ½ vee(R_dᵀR − RᵀR_d)
//!   (Lee et al. 2010), limited → angular acceleration (PI) → τ = J α + ω × J ω.
//! - `linearized` (paper 002): T = m (g + k_p e_z + k_d ė_z)/(cos φ cos θ), so that the
//!   altitude obeys z̈ + k_d ż + k_p z = k_p z_ref exactly with ideal motors; horizontal PD giving
//!   pitch and roll set-points θ_r = a_x'/g, φ_r = −a_y'/g (in heading axes); attitude PD
//!   τ = J (k_p (η_r − η) − k_d ω).
//! - `manual`: thrust (a fraction of the weight), roll and pitch set-points and a yaw-rate
//!   set-point from the sticks, through the cascade's attitude and rate loops.
//!
//! A mission ([`mission`]) moves the reference along the waypoints.
//!
//! # State, inputs, channels
//! x = [position (3, world), quaternion (4), body rates p, q, r, body velocity u, v, w, rotor
//! speeds (n), then the velocity integrals (3, cascade), the rate integrals (3, cascade and
//! manual), the mission's guide point (1) and the turbulence velocities (3, world axes)]. The tangent space replaces the quaternion by a
//! rotation vector (3) and the position by its body-axes increment. Inputs: the target
//! x, y, z (m) and heading (rad) in the position modes; throttle, roll, pitch and yaw-rate sticks
//! in manual flight. Channels: see [`channels`].

pub mod mission;
mod params;
mod system;
pub mod turbulence;

pub use params::{
    Cascade, Control, ControlMode, Drag, Frame, Ground, Initial, Linearized, MAX_WAYPOINTS, Manual,
    Mission, PARAMS, Point, QuadrotorParams, ROTOR_COUNTS, Rotors, Wind,
};
pub use system::{
    ATTITUDE, BODY_RATES, BODY_VELOCITY, Loads, MOTORS, POSITION, Quadrotor, RotorGeometry, mixer,
    rotor_geometry, wrap,
};

use crate::integrate::SystemError;
use crate::models::{Capabilities, DofInfo, DofRole, Linearizable, Model, Setpoint};
use crate::scenario::ModelKind;

/// The fixed channels (names and units), before the rotor speeds `rotor_K_speed` (rad/s).
const CHANNELS: [(&str, &str); 25] = [
    ("time", "s"),
    ("x", "m"),
    ("y", "m"),
    ("z", "m"),
    ("vx", "m/s"),
    ("vy", "m/s"),
    ("vz", "m/s"),
    ("roll", "rad"),
    ("pitch", "rad"),
    ("yaw", "rad"),
    ("roll_rate", "rad/s"),
    ("pitch_rate", "rad/s"),
    ("yaw_rate", "rad/s"),
    ("thrust", "N"),
    ("x_ref", "m"),
    ("y_ref", "m"),
    ("z_ref", "m"),
    ("yaw_ref", "rad"),
    ("tracking_error", "m"),
    ("mission_progress", "m"),
    ("next_waypoint", "–"),
    ("wind_x", "m/s"),
    ("wind_y", "m/s"),
    ("wind_z", "m/s"),
    ("ground_force", "N"),
];

/// Channel names and units for a frame of `rotors` rotors: [`CHANNELS`], then the rotor speeds.
pub(crate) fn channels(rotors: usize) -> (Vec<String>, Vec<&'static str>) {
    let mut names: Vec<String> = CHANNELS.iter().map(|(n, _)| n.to_string()).collect();
    let mut units: Vec<&'static str> = CHANNELS.iter().map(|(_, u)| *u).collect();
    for k in 1..=rotors {
        names.push(format!("rotor_{k}_speed"));
        units.push("rad/s");
    }
    (names, units)
}

/// Label weight of a rotor speed, per kg·m² of the airframe's roll inertia.
const SPEED_LABEL_WEIGHT: f64 = 1e-8;
/// Label weight of a controller state, per kg·m² of the airframe's roll inertia.
const CONTROLLER_LABEL_WEIGHT: f64 = 1e-3;

impl Linearizable for Quadrotor {
    fn input_len(&self) -> usize {
        4
    }
    fn inputs(&self, u: &mut [f64]) {
        u.copy_from_slice(&self.live_inputs());
    }
    fn set_inputs(&mut self, u: &[f64]) -> Result<(), SystemError> {
        self.set_live_inputs([u[0], u[1], u[2], u[3]]);
        Ok(())
    }
    fn input_name(&self, i: usize) -> String {
        self.input_names()[i].to_string()
    }
    fn output_len(&self) -> usize {
        self.channels.0.len()
    }
    fn outputs(&mut self, t: f64, x: &[f64], y: &mut [f64]) -> Result<(), SystemError> {
        Model::sample(self, t, x, y)
    }
    fn output_name(&self, i: usize) -> String {
        format!("{} ({})", self.channels.0[i], self.channels.1[i])
    }
    fn tangent_scale(&self, _x: &[f64], j: usize) -> f64 {
        let motors = MOTORS - 1..MOTORS - 1 + self.rotors().len();
        if motors.contains(&j) {
            self.hover_speed().max(1.0)
        } else {
            1.0
        }
    }
    fn dofs(&self) -> Vec<DofInfo> {
        let f = &self.params().frame;
        let mut out = vec![
            DofInfo::plain("roll", 0, Some(6), f.inertia_xx),
            DofInfo::plain("pitch", 1, Some(7), f.inertia_yy),
            DofInfo::plain("yaw", 2, Some(8), f.inertia_zz),
            DofInfo::plain("x position", 3, Some(9), f.mass * f.arm * f.arm),
            DofInfo::plain("y position", 4, Some(10), f.mass * f.arm * f.arm),
            DofInfo::plain("height", 5, Some(11), f.mass * f.arm * f.arm),
        ];
        for k in 0..self.rotors().len() {
            out.push(
                DofInfo::plain(
                    format!("rotor {} speed", k + 1),
                    MOTORS - 1 + k,
                    None,
                    SPEED_LABEL_WEIGHT * f.inertia_xx,
                )
                .with_role(DofRole::Drive),
            );
        }
        for i in MOTORS + self.rotors().len()..self.layout.n {
            out.push(
                DofInfo::plain(
                    self.state_name_for_label(i),
                    i - 1,
                    None,
                    CONTROLLER_LABEL_WEIGHT * f.inertia_xx,
                )
                .with_role(DofRole::Controller),
            );
        }
        out
    }
}

impl Quadrotor {
    fn state_name_for_label(&self, i: usize) -> String {
        crate::integrate::System::state_name(self, i).replace('_', " ")
    }
}

impl Model for Quadrotor {
    fn kind(&self) -> ModelKind {
        ModelKind::Quadrotor
    }
    fn initial_state(&self) -> Vec<f64> {
        Quadrotor::initial_state(self)
    }
    fn channel_names(&self) -> &[String] {
        &self.channels.0
    }
    fn channel_units(&self) -> &[&'static str] {
        &self.channels.1
    }
    fn sample(&mut self, t: f64, x: &[f64], out: &mut [f64]) -> Result<(), SystemError> {
        let mut dx = [0.0; system::MAX_STATE];
        let loads = self.evaluate(t, x, &mut dx[..self.layout.n], false)?;
        let r = Quadrotor::attitude(x);
        let (roll, pitch, yaw) = r.euler_angles();
        let v = Quadrotor::world_velocity(x);
        let (progress, next) = match (self.path(), self.layout.guide) {
            (Some(path), Some(j)) => (x[j], path.next_waypoint(x[j]) as f64),
            _ => (0.0, 0.0),
        };
        let fixed = [
            t,
            x[POSITION],
            x[POSITION + 1],
            x[POSITION + 2],
            v.x,
            v.y,
            v.z,
            roll,
            pitch,
            yaw,
            x[BODY_RATES],
            x[BODY_RATES + 1],
            x[BODY_RATES + 2],
            loads.thrust,
            loads.reference.x,
            loads.reference.y,
            loads.reference.z,
            loads.reference.yaw,
            loads.tracking_error,
            progress,
            next,
            loads.wind[0],
            loads.wind[1],
            loads.wind[2],
            loads.ground_force,
        ];
        out[..CHANNELS.len()].copy_from_slice(&fixed);
        let n = self.rotors().len();
        out[CHANNELS.len()..CHANNELS.len() + n].copy_from_slice(&x[MOTORS..MOTORS + n]);
        Ok(())
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities::CONTROL_RIG
    }
    fn main_rotor_speed(&self, x: &[f64]) -> f64 {
        x[MOTORS]
    }
    fn setpoints(&self) -> Vec<Setpoint> {
        let c = &self.params().control;
        let closed = c.mode != ControlMode::Manual;
        let step = c.step;
        [
            (
                "altitude",
                "z",
                "z_ref",
                step.z,
                "control.step.z (m) and control.step_time (s)",
            ),
            (
                "x",
                "x",
                "x_ref",
                step.x,
                "control.step.x (m) and control.step_time (s)",
            ),
            (
                "y",
                "y",
                "y_ref",
                step.y,
                "control.step.y (m) and control.step_time (s)",
            ),
            (
                "yaw",
                "yaw",
                "yaw_ref",
                step.yaw,
                "control.step.yaw (rad) and control.step_time (s)",
            ),
        ]
        .into_iter()
        .map(|(name, channel, reference, size, step_keys)| Setpoint {
            name,
            channel,
            reference,
            closed,
            steps: size != 0.0,
            step_keys,
            close_with: "control.mode=cascaded",
        })
        .collect()
    }
    fn equilibrium_frozen(&self) -> Vec<usize> {
        let mut frozen = Vec::new();
        if self.params().control.mode == ControlMode::Manual {
            // Sticks hold attitude and yaw rate only: every position and heading is an
            // equilibrium.
            frozen.extend([2, 3, 4, 5]);
        }
        if let Some(j) = self.layout.guide {
            frozen.push(j - 1);
        }
        // Turbulence is driven by noise: there is no equilibrium of it to find.
        if let Some(k) = self.layout.turbulence {
            frozen.extend([k - 1, k, k + 1]);
        }
        let c = &self.params().control.cascade;
        if let Some(k) = self.layout.velocity_integral {
            for (a, ki) in [c.velocity_ki, c.velocity_ki, c.climb_ki]
                .into_iter()
                .enumerate()
            {
                if ki == 0.0 {
                    frozen.push(k + a - 1);
                }
            }
        }
        if let Some(k) = self.layout.rate_integral {
            for (a, ki) in [c.rate_ki, c.rate_ki, c.yaw_rate_ki]
                .into_iter()
                .enumerate()
            {
                if ki == 0.0 {
                    frozen.push(k + a - 1);
                }
            }
        }
        frozen
    }
}

#[cfg(test)]
mod tests;
