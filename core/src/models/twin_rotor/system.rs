//! The [`TwinRotor`] as an integrable [`System`]: x = [αv, αh, α̇v, α̇h, ω_m, ω_t, PID states].
//! The equations are in the module documentation.

use super::identified::{self, IdentifiedCoefficients};
use super::params::{Form, Loop, RotorMotor, TwinRotorParams};
use crate::control::{Pid, PidState};
use crate::integrate::{System, SystemError};
use crate::scenario::{Scenario, ScenarioError};

/// Index of αv (pitch) in the state.
pub const PITCH: usize = 0;
/// Index of αh (yaw).
pub const YAW: usize = 1;
/// Index of α̇v.
pub const PITCH_RATE: usize = 2;
/// Index of α̇h.
pub const YAW_RATE: usize = 3;
/// Index of the main rotor speed ω_m.
pub const MAIN_SPEED: usize = 4;
/// Index of the tail rotor speed ω_t.
pub const TAIL_SPEED: usize = 5;
/// Number of plant states (the PID states follow).
pub const PLANT_LEN: usize = 6;

/// Mass and inertia coefficients of the beam assembly (paper 002 eqs. 9; Feedback manual).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeamCoefficients {
    /// A = (m_t/2 + m_tr + m_ts) l_t: first mass moment of the tail side, kg·m.
    pub a: f64,
    /// B = (m_m/2 + m_mr + m_ms) l_m: first mass moment of the main side, kg·m.
    pub b: f64,
    /// C = m_b l_b/2 + m_cb l_cb: first mass moment of the counterweight, kg·m.
    pub c: f64,
    /// D = m_b l_b²/3 + m_cb l_cb²: counterweight inertia about the beam's normal, kg·m².
    pub d: f64,
    /// E = (m_m/3 + m_mr + m_ms) l_m² + (m_t/3 + m_tr + m_ts) l_t²: beam inertia about its normal, kg·m².
    pub e: f64,
    /// F = m_ms r_ms² + m_ts r_ts²/2: shields, kg·m².
    pub f: f64,
    /// J_v: inertia about the pitch axis, kg·m².
    pub jv: f64,
}

impl BeamCoefficients {
    /// The coefficients of a parameter set.
    pub fn of(p: &TwinRotorParams) -> Self {
        let b = &p.beam;
        let (lm, lt, lb, lcb) = (
            b.main_arm,
            b.tail_arm,
            b.counterweight_rod,
            b.counterweight_arm,
        );
        let jv = b.main_motor_mass * lm * lm
            + b.main_beam_mass * lm * lm / 3.0
            + b.counterweight_mass * lcb * lcb
            + b.counterweight_rod_mass * lb * lb / 3.0
            + b.tail_motor_mass * lt * lt
            + b.tail_beam_mass * lt * lt / 3.0
            + b.main_shield_mass * (b.main_shield_radius.powi(2) / 2.0 + lm * lm)
            + b.tail_shield_mass * (b.tail_shield_radius.powi(2) + lt * lt);
        BeamCoefficients {
            a: (b.tail_beam_mass / 2.0 + b.tail_motor_mass + b.tail_shield_mass) * lt,
            b: (b.main_beam_mass / 2.0 + b.main_motor_mass + b.main_shield_mass) * lm,
            c: b.counterweight_rod_mass * lb / 2.0 + b.counterweight_mass * lcb,
            d: b.counterweight_rod_mass * lb * lb / 3.0 + b.counterweight_mass * lcb * lcb,
            e: (b.main_beam_mass / 3.0 + b.main_motor_mass + b.main_shield_mass) * lm * lm
                + (b.tail_beam_mass / 3.0 + b.tail_motor_mass + b.tail_shield_mass) * lt * lt,
            f: b.main_shield_mass * b.main_shield_radius.powi(2)
                + b.tail_shield_mass * b.tail_shield_radius.powi(2) / 2.0,
            jv,
        }
    }

    /// J_h(αv) = D sin²αv + E cos²αv + F, the inertia about the vertical, kg·m².
    pub fn jh(&self, pitch: f64) -> f64 {
        let (s, c) = crate::trig::sin_cos(pitch);
        self.d * s * s + self.e * c * c + self.f
    }

    /// The rest angle with the motors off, atan((A − B)/C), rad.
    pub fn rest_pitch(&self) -> f64 {
        ((self.a - self.b) / self.c).atan()
    }

    /// Gravity moment about the pitch axis g[(A − B) cos αv − C sin αv], N·m.
    pub fn gravity_moment(&self, g: f64, pitch: f64) -> f64 {
        let (s, c) = crate::trig::sin_cos(pitch);
        g * ((self.a - self.b) * c - self.c * s)
    }
}

/// Signed quadratic law k± ω|ω|: k_forward ω² for ω ≥ 0, −k_reverse ω² for ω < 0.
pub fn signed_square(forward: f64, reverse: f64, w: f64) -> f64 {
    if w >= 0.0 {
        forward * w * w
    } else {
        -reverse * w * w
    }
}

/// Forces and torques at one state, for the channels.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    /// Main and tail motor voltages after the limit, V.
    pub voltage: [f64; 2],
    /// Main and tail thrust, N.
    pub thrust: [f64; 2],
    /// Main and tail motor torque on the rotors (the beam feels the reaction), N·m.
    pub motor_torque: [f64; 2],
    /// Pitch and yaw set-points, rad.
    pub reference: [f64; 2],
}

/// A closed PID loop: its gains and output limit, and where its two states (integral, filter)
/// sit in the state vector.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ClosedLoop {
    pub(crate) pid: Pid,
    pub(crate) states: usize,
}

impl ClosedLoop {
    fn state(&self, x: &[f64]) -> PidState {
        PidState::from_slice(&x[self.states..self.states + PidState::LEN])
    }
}

/// The twin-rotor MIMO system of a scenario.
#[derive(Clone, Debug)]
pub struct TwinRotor {
    pub(crate) p: TwinRotorParams,
    pub(crate) k: BeamCoefficients,
    /// The identified form's coefficients, when the scenario uses that form.
    pub(crate) identified: Option<IdentifiedCoefficients>,
    pub(crate) g: f64,
    /// Manual voltages (main, tail), V: the feed-forward of the loops; changed live by inputs.
    pub(crate) inputs: [f64; 2],
    /// The pitch loop (αv → main voltage), if closed.
    pub(crate) pitch_loop: Option<ClosedLoop>,
    /// The yaw loop (αh → tail voltage), if closed.
    pub(crate) yaw_loop: Option<ClosedLoop>,
    pub(crate) n: usize,
}

impl TwinRotor {
    /// Builds the TRMS of scenario `s` (which must have a `[twin_rotor]` section).
    pub fn new(s: &Scenario) -> Result<Self, ScenarioError> {
        s.validate()?;
        let p = s
            .twin_rotor()
            .ok_or_else(|| ScenarioError::Inconsistent {
                key: s.kind().section().into(),
                value: s.name.clone(),
                reason: "the scenario does not build the twin-rotor system".into(),
            })?
            .clone();
        let limit = p.control.voltage_limit;
        let mut n = PLANT_LEN;
        // A closed loop takes the next two states.
        let mut close = |l: &Loop| {
            l.enabled.then(|| {
                n += PidState::LEN;
                ClosedLoop {
                    pid: Pid {
                        kp: l.kp,
                        ki: l.ki,
                        kd: l.kd,
                        tau_d: l.tau_d,
                        limit,
                    },
                    states: n - PidState::LEN,
                }
            })
        };
        let pitch_loop = close(&p.control.pitch);
        let yaw_loop = close(&p.control.yaw);
        Ok(TwinRotor {
            k: BeamCoefficients::of(&p),
            identified: (p.form == Form::Identified).then(|| IdentifiedCoefficients::of(&p)),
            inputs: [p.control.main_voltage, p.control.tail_voltage],
            g: s.run.gravity,
            p,
            pitch_loop,
            yaw_loop,
            n,
        })
    }

    /// The parameters it was built from.
    pub fn params(&self) -> &TwinRotorParams {
        &self.p
    }

    /// The beam's mass and inertia coefficients.
    pub fn coefficients(&self) -> &BeamCoefficients {
        &self.k
    }

    /// The state at t = 0 (the PID filters start at the initial error, so no derivative kick).
    pub fn initial_state(&self) -> Vec<f64> {
        let i = &self.p.initial;
        let mut x = vec![0.0; self.n];
        x[..PLANT_LEN].copy_from_slice(&[
            i.pitch,
            i.yaw,
            i.pitch_rate,
            i.yaw_rate,
            i.main_speed,
            i.tail_speed,
        ]);
        if let Some(cl) = self.pitch_loop {
            x[cl.states + 1] = self.p.control.pitch.reference(0.0) - i.pitch;
        }
        if let Some(cl) = self.yaw_loop {
            x[cl.states + 1] = self.p.control.yaw.reference(0.0) - i.yaw;
        }
        x
    }

    /// The manual (feed-forward) voltages, main and tail, V.
    pub fn voltages(&self) -> [f64; 2] {
        self.inputs
    }

    /// Motor voltages (main, tail) at (t, x), V: the manual voltage plus the loop's output on
    /// the error r(t) − α, limited to ±`voltage_limit`.
    pub fn motor_voltages(&self, t: f64, x: &[f64]) -> [f64; 2] {
        let c = &self.p.control;
        let lim = c.voltage_limit;
        let output = |cl: Option<ClosedLoop>, lp: &Loop, angle: f64| {
            cl.map_or(0.0, |cl| {
                cl.pid.output(lp.reference(t) - angle, &cl.state(x))
            })
        };
        let main = (self.inputs[0] + output(self.pitch_loop, &c.pitch, x[PITCH])).clamp(-lim, lim);
        // Decoupling feeds the main rotor's speed forward, in volts of the main motor: its
        // drag torque (the yaw disturbance) follows the speed, not the voltage.
        let tail_ff = self.inputs[1] + c.decoupling * x[MAIN_SPEED] / self.p.main.speed_per_volt;
        let tail = (tail_ff + output(self.yaw_loop, &c.yaw, x[YAW])).clamp(-lim, lim);
        [main, tail]
    }

    /// Stop torque past [lower, upper] for angle a and rate w, N·m.
    fn stop(&self, a: f64, w: f64, lower: f64, upper: f64) -> f64 {
        let l = &self.p.limits;
        if a > upper {
            -l.stop_stiffness * (a - upper) - l.stop_damping * w.max(0.0)
        } else if a < lower {
            l.stop_stiffness * (lower - a) - l.stop_damping * w.min(0.0)
        } else {
            0.0
        }
    }

    /// ω̇ of a rotor at speed w and voltage u, rad/s².
    fn speed_rate(m: &RotorMotor, u: f64, w: f64) -> f64 {
        (m.speed_per_volt * u - w) / m.time_constant
    }

    /// ẋ and the loads at (t, x).
    pub(crate) fn evaluate(&self, t: f64, x: &[f64], dx: &mut [f64]) -> Loads {
        let p = &self.p;
        let k = &self.k;
        let (av, ah, wv, wh, wm, wt) = (
            x[PITCH],
            x[YAW],
            x[PITCH_RATE],
            x[YAW_RATE],
            x[MAIN_SPEED],
            x[TAIL_SPEED],
        );
        let u = self.motor_voltages(t, x);
        let (s, c) = crate::trig::sin_cos(av);
        let (main, tail) = (&p.main, &p.tail);
        let wm_dot = Self::speed_rate(main, u[0], wm);
        let wt_dot = Self::speed_rate(tail, u[1], wt);
        let thrust_m = signed_square(main.thrust_forward, main.thrust_reverse, wm);
        let thrust_t = signed_square(tail.thrust_forward, tail.thrust_reverse, wt);
        let drag_m = signed_square(main.drag_forward, main.drag_reverse, wm);
        let drag_t = signed_square(tail.drag_forward, tail.drag_reverse, wt);
        let (jm, jt) = (main.spin_inertia, tail.spin_inertia);
        // Absolute spin angular momentum of the main rotor about the beam normal.
        let lm = jm * (wm + wh * c);
        let lim = &p.limits;
        let stop_v = self.stop(av, wv, lim.pitch_lower, lim.pitch_upper);
        let stop_h = self.stop(ah, wh, -lim.yaw_limit, lim.yaw_limit);
        if let Some(ik) = &self.identified {
            let r = identified::rates(p, ik, self.g, (av, ah, wv, wh, wm, wt), u, [stop_v, stop_h]);
            dx[..PLANT_LEN].copy_from_slice(&[
                wv,
                wh,
                r.pitch_acc,
                r.yaw_acc,
                r.main_acc,
                r.tail_acc,
            ]);
            self.loop_rates(t, x, dx);
            let ctl = &p.control;
            return Loads {
                voltage: u,
                thrust: r.thrust,
                motor_torque: r.motor_torque,
                reference: [ctl.pitch.reference(t), ctl.yaw.reference(t)],
            };
        }

        // Pitch: (J_v + J_t) α̈v = g[(A−B)cos αv − C sin αv] + l_m F_m − k_v α̇v − J_t ω̇_t − Q_t
        //        + ½(D − E) sin 2αv α̇h² − L_m α̇h sin αv + stop.
        let pitch_moment = k.gravity_moment(self.g, av) + p.beam.main_arm * thrust_m
            - p.beam.pitch_friction * wv
            - jt * wt_dot
            - drag_t
            + 0.5 * (k.d - k.e) * (2.0 * av).sin() * wh * wh
            - lm * wh * s
            + stop_v;
        let av_dd = pitch_moment / (k.jv + jt);

        // Yaw: (J_h + J_m cos²αv) α̈h = −J̇_h α̇h − cos αv [J_m(ω̇_m − α̇h α̇v sin αv) + Q_m]
        //        + L_m α̇v sin αv + l_t F_t cos αv − k_h α̇h − k_cable αh + stop.
        let jh = k.jh(av);
        let jh_dot = (k.d - k.e) * (2.0 * av).sin() * wv;
        let yaw_moment = -jh_dot * wh - c * (jm * (wm_dot - wh * wv * s) + drag_m)
            + lm * wv * s
            + p.beam.tail_arm * thrust_t * c
            - p.beam.yaw_friction * wh
            - p.beam.yaw_cable * ah
            + stop_h;
        let ah_dd = yaw_moment / (jh + jm * c * c);

        dx[PITCH] = wv;
        dx[YAW] = wh;
        dx[PITCH_RATE] = av_dd;
        dx[YAW_RATE] = ah_dd;
        dx[MAIN_SPEED] = wm_dot;
        dx[TAIL_SPEED] = wt_dot;
        self.loop_rates(t, x, dx);
        let ctl = &p.control;
        Loads {
            voltage: u,
            thrust: [thrust_m, thrust_t],
            motor_torque: [
                jm * (wm_dot + ah_dd * c - wh * wv * s) + drag_m,
                jt * (wt_dot + av_dd) + drag_t,
            ],
            reference: [ctl.pitch.reference(t), ctl.yaw.reference(t)],
        }
    }

    /// The closed loops' state rates (integral and filter) at (t, x), into `dx`.
    fn loop_rates(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let ctl = &self.p.control;
        for (cl, lp, angle) in [
            (self.pitch_loop, &ctl.pitch, x[PITCH]),
            (self.yaw_loop, &ctl.yaw, x[YAW]),
        ] {
            if let Some(cl) = cl {
                let (e, st, j) = (lp.reference(t) - angle, cl.state(x), cl.states);
                let pid = &cl.pid;
                pid.state_rates(
                    e,
                    pid.filtered_rate(e, &st),
                    &st,
                    &mut dx[j..j + PidState::LEN],
                );
                if pid.ki == 0.0 {
                    // No integral action: keep the integral inert (no drift, no neutral pole).
                    dx[j] = 0.0;
                }
            }
        }
    }

    /// Vertical angular momentum S_h = J_h α̇h + J_m (ω_m + α̇h cos αv) cos αv, N·m·s: conserved
    /// when no yaw moment acts from outside (tail thrust, rotor drag, friction, cable, stops).
    pub fn yaw_momentum(&self, x: &[f64]) -> f64 {
        let c = x[PITCH].cos();
        if let Some(ik) = &self.identified {
            // The identified form's S_h = J_h α̇h + k_m ω_m cos αv.
            return ik.jh(x[PITCH]) * x[YAW_RATE] + self.p.identified.reaction * x[MAIN_SPEED] * c;
        }
        self.k.jh(x[PITCH]) * x[YAW_RATE]
            + self.p.main.spin_inertia * (x[MAIN_SPEED] + x[YAW_RATE] * c) * c
    }
}

impl System for TwinRotor {
    fn state_len(&self) -> usize {
        self.n
    }

    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        self.evaluate(t, x, dxdt);
        Ok(())
    }

    fn state_name(&self, i: usize) -> String {
        const NAMES: [&str; PLANT_LEN] = [
            "pitch",
            "yaw",
            "pitch_rate",
            "yaw_rate",
            "main_speed",
            "tail_speed",
        ];
        if i < PLANT_LEN {
            return NAMES[i].into();
        }
        for (name, cl) in [("pitch", self.pitch_loop), ("yaw", self.yaw_loop)] {
            match cl.map(|cl| i.checked_sub(cl.states)) {
                Some(Some(0)) => return format!("{name}_pid_integral"),
                Some(Some(1)) => return format!("{name}_pid_filter"),
                _ => {}
            }
        }
        format!("x{i}")
    }
}
