//! The `[twin_rotor]` scenario section: the schema of the TRMS, its parameter table (the one
//! place its keys are spelled, with unit, range, group and help) and its validation.
//!
//! The defaults are the UPV 2010 identification of the Feedback 33-220 rig (García-Nieto,
//! Reynoso-Meza et al., `LoadTRMS.m` V.092010: masses, lengths, friction, motor time constants,
//! forward thrust coefficients), with the reverse-thrust and drag-to-thrust ratios of Rotondo,
//! Nejjari & Puig (2013) and the rotor inertias of the Feedback manual; see
//! `core/presets/trms.toml` for every number and its source.

use crate::scenario::{ParamInfo, ScenarioError, check_table, inconsistent, param_info as p};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The twin-rotor MIMO system: beam, the two rotors on their DC motors, stops, initial state
/// and the two PID loops.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TwinRotorParams {
    /// Which equations: the physical (Lagrangian) form, or Rotondo et al.'s identified form.
    pub form: Form,
    /// Beam, counterweight, shields and pivot friction.
    pub beam: Beam,
    /// Main rotor (pitch, αv): thrust along the beam's normal at `beam.main_arm`.
    pub main: RotorMotor,
    /// Tail rotor (yaw, αh): thrust along the pitch axis at `beam.tail_arm`.
    pub tail: RotorMotor,
    /// The rig's stops.
    pub limits: Limits,
    /// State at t = 0.
    pub initial: Initial,
    /// Voltages, PID loops and set-points.
    pub control: Control,
    /// The coefficients of the identified form (used when `form = "identified"`).
    pub identified: Identified,
}

/// The equations a TRMS scenario uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Form {
    /// RotorLab's Lagrangian model: first-order motors, the beam's exact inertial coupling.
    #[default]
    Physical,
    /// Rotondo, Nejjari & Puig (2013)'s identified model: DC motors with quadratic drag, speeds
    /// in the identification's own units, identified gyroscopic, cable and pitch-dependent
    /// yaw torques (see [`Identified`]).
    Identified,
}

/// The identified model of Rotondo, Nejjari & Puig (2013), as published with CHRONOS-MPC
/// (`examples/TRMS/TRMS.m`). Its rotor speeds are in the identification's units (u, not
/// rad/s), and its thrust and drag laws are written in those units: f(ω) = k± ω|ω|.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Identified {
    /// k_a: motor torque constant, N·m/A.
    pub torque_constant: f64,
    /// R_a: armature resistance, Ω.
    pub resistance: f64,
    /// k_2: main motor's input gain, –.
    pub main_gain: f64,
    /// k_1: tail motor's input gain, –.
    pub tail_gain: f64,
    /// J_mr: main rotor's identified inertia, kg·m².
    pub main_inertia: f64,
    /// J_tr: tail rotor's identified inertia, kg·m².
    pub tail_inertia: f64,
    /// B_mr: main motor's viscous friction, N·m·s.
    pub main_friction: f64,
    /// B_tr: tail motor's viscous friction, N·m·s.
    pub tail_friction: f64,
    /// k_tvp: main rotor's drag torque per speed squared, turning forward.
    pub main_drag_forward: f64,
    /// k_tvn: main rotor's drag torque, turning backward.
    pub main_drag_reverse: f64,
    /// k_thp: tail rotor's drag torque, forward.
    pub tail_drag_forward: f64,
    /// k_thn: tail rotor's drag torque, backward.
    pub tail_drag_reverse: f64,
    /// k_fvp: main thrust per speed squared, forward.
    pub main_thrust_forward: f64,
    /// k_fvn: main thrust, backward.
    pub main_thrust_reverse: f64,
    /// k_fhp: tail thrust, forward.
    pub tail_thrust_forward: f64,
    /// k_fhn: tail thrust, backward.
    pub tail_thrust_reverse: f64,
    /// k_m: the main rotor's reaction on yaw per unit of its speed's rate.
    pub reaction: f64,
    /// k_g: the identified gyroscopic moment on pitch, per yaw rate and main thrust.
    pub gyroscopic: f64,
    /// k_ov: pitch friction, N·m·s/rad.
    pub pitch_friction: f64,
    /// k_oh: yaw friction, N·m·s/rad.
    pub yaw_friction: f64,
    /// k_chp: cable torque per radian of positive yaw, N·m/rad.
    pub cable_positive: f64,
    /// k_chn: cable torque per radian of negative yaw, N·m/rad.
    pub cable_negative: f64,
    /// k_cvp: pitch-dependent yaw torque k (αv − αv0)² above αv0, N·m/rad².
    pub yaw_torque_above: f64,
    /// k_cvn: the same below αv0, N·m/rad².
    pub yaw_torque_below: f64,
    /// αv0: the pitch about which the yaw torque is measured, rad.
    pub yaw_torque_pitch: f64,
}

impl Default for Identified {
    fn default() -> Self {
        Identified {
            torque_constant: 0.0202,
            resistance: 8.0,
            main_gain: 8.5,
            tail_gain: 6.5,
            main_inertia: 0.0254,
            tail_inertia: 0.0059,
            main_friction: 0.0026,
            tail_friction: 0.0086,
            main_drag_forward: 0.0168,
            main_drag_reverse: 0.0155,
            tail_drag_forward: 0.0027,
            tail_drag_reverse: 0.0028,
            main_thrust_forward: 0.3819,
            main_thrust_reverse: 0.2197,
            tail_thrust_forward: 0.0566,
            tail_thrust_reverse: 0.0660,
            reaction: 0.0017,
            gyroscopic: 0.2,
            pitch_friction: 0.1026,
            yaw_friction: 0.0185,
            cable_positive: 0.0158,
            cable_negative: 0.0111,
            yaw_torque_above: 0.0623,
            yaw_torque_below: 0.0563,
            yaw_torque_pitch: -0.619426178368110,
        }
    }
}

impl Default for TwinRotorParams {
    fn default() -> Self {
        let kf = 1.508e-7;
        TwinRotorParams {
            form: Form::Physical,
            beam: Beam::default(),
            main: RotorMotor::default(),
            tail: RotorMotor {
                time_constant: 0.43,
                speed_per_volt: 300.0,
                spin_inertia: 1.654e-5,
                thrust_forward: kf,
                thrust_reverse: kf * (0.0660 / 0.0566),
                drag_forward: kf * (0.0027 / 0.0566),
                drag_reverse: kf * (0.0028 / 0.0566),
            },
            limits: Limits::default(),
            initial: Initial::default(),
            control: Control::default(),
            identified: Identified::default(),
        }
    }
}

/// Masses and lengths of the beam assembly (point masses and uniform rods as in the Feedback
/// manual's model), and the pivot's viscous friction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Beam {
    /// l_m: pivot to main rotor, m.
    pub main_arm: f64,
    /// l_t: pivot to tail rotor, m.
    pub tail_arm: f64,
    /// l_b: counterweight rod length, m.
    pub counterweight_rod: f64,
    /// l_cb: pivot to counterweight, m.
    pub counterweight_arm: f64,
    /// m_m: main half of the beam (uniform rod), kg.
    pub main_beam_mass: f64,
    /// m_t: tail half of the beam (uniform rod), kg.
    pub tail_beam_mass: f64,
    /// m_mr: main DC motor with its rotor, kg.
    pub main_motor_mass: f64,
    /// m_tr: tail DC motor with its rotor, kg.
    pub tail_motor_mass: f64,
    /// m_ms: main shield, kg.
    pub main_shield_mass: f64,
    /// m_ts: tail shield, kg.
    pub tail_shield_mass: f64,
    /// r_ms: main shield radius, m.
    pub main_shield_radius: f64,
    /// r_ts: tail shield radius, m.
    pub tail_shield_radius: f64,
    /// m_b: counterweight rod (uniform), kg.
    pub counterweight_rod_mass: f64,
    /// m_cb: counterweight, kg.
    pub counterweight_mass: f64,
    /// k_v: viscous friction of the pitch pivot, N·m·s/rad.
    pub pitch_friction: f64,
    /// k_h: viscous friction of the yaw pivot, N·m·s/rad.
    pub yaw_friction: f64,
    /// Torsion spring of the cable that feeds the motors, about yaw, N·m/rad (0: none).
    pub yaw_cable: f64,
}

impl Default for Beam {
    fn default() -> Self {
        Beam {
            main_arm: 0.228,
            tail_arm: 0.282,
            counterweight_rod: 0.26,
            counterweight_arm: 0.23,
            main_beam_mass: 0.014,
            tail_beam_mass: 0.015,
            main_motor_mass: 0.1255,
            tail_motor_mass: 0.11,
            main_shield_mass: 0.15,
            tail_shield_mass: 0.09,
            main_shield_radius: 0.155,
            tail_shield_radius: 0.10,
            counterweight_rod_mass: 0.022,
            counterweight_mass: 0.068,
            pitch_friction: 0.0008,
            yaw_friction: 0.0065,
            yaw_cable: 0.0,
        }
    }
}

/// A rotor on its DC motor: first-order speed response to the voltage, and thrust and drag
/// torque quadratic in the speed with their own coefficients for each direction of rotation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RotorMotor {
    /// T: time constant of the speed response, s.
    pub time_constant: f64,
    /// k_ω: steady rotor speed per volt, rad/s/V.
    pub speed_per_volt: f64,
    /// J: spin inertia of rotor and motor armature, kg·m² (gyroscopic and reaction torques).
    pub spin_inertia: f64,
    /// Thrust F = k ω² for ω ≥ 0, N·s²/rad².
    pub thrust_forward: f64,
    /// Thrust F = −k ω² for ω < 0, N·s²/rad².
    pub thrust_reverse: f64,
    /// Aerodynamic drag torque Q = k ω² for ω ≥ 0, N·m·s²/rad².
    pub drag_forward: f64,
    /// Drag torque Q = −k ω² for ω < 0, N·m·s²/rad².
    pub drag_reverse: f64,
}

impl Default for RotorMotor {
    fn default() -> Self {
        let kf = 1.71e-6;
        RotorMotor {
            time_constant: 1.33,
            speed_per_volt: 250.0,
            spin_inertia: 2.65e-5,
            thrust_forward: kf,
            thrust_reverse: kf * (0.2197 / 0.3819),
            drag_forward: kf * (0.0168 / 0.3819),
            drag_reverse: kf * (0.2197 / 0.3819) * (0.0155 / 0.2197),
        }
    }
}

/// The rig's mechanical stops, as stiff spring–dampers past each limit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Limits {
    /// Lowest pitch αv, rad.
    pub pitch_lower: f64,
    /// Highest pitch αv, rad.
    pub pitch_upper: f64,
    /// Yaw αh limit on either side, rad.
    pub yaw_limit: f64,
    /// Stop stiffness past a limit, N·m/rad.
    pub stop_stiffness: f64,
    /// Stop damping past a limit, N·m·s/rad.
    pub stop_damping: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            pitch_lower: -60.0 * PI / 180.0,
            pitch_upper: 60.0 * PI / 180.0,
            yaw_limit: 170.0 * PI / 180.0,
            stop_stiffness: 50.0,
            stop_damping: 0.5,
        }
    }
}

/// State at t = 0.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Initial {
    /// αv, rad (positive: main rotor up).
    pub pitch: f64,
    /// αh, rad (positive: counterclockwise seen from above).
    pub yaw: f64,
    /// α̇v, rad/s.
    pub pitch_rate: f64,
    /// α̇h, rad/s.
    pub yaw_rate: f64,
    /// Main rotor speed ω_m, rad/s.
    pub main_speed: f64,
    /// Tail rotor speed ω_t, rad/s.
    pub tail_speed: f64,
}

/// The motor voltages: set by hand, or by a PID loop per axis added to them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Control {
    /// Main motor voltage (the feed-forward when the pitch loop is on), V.
    pub main_voltage: f64,
    /// Tail motor voltage (the feed-forward when the yaw loop is on), V.
    pub tail_voltage: f64,
    /// Cross-decoupling, V/V: the tail voltage gets this times the main rotor's speed in volts
    /// of the main motor (ω_m / k_ω,m) added, cancelling the main rotor's drag torque on the yaw
    /// axis at √(k_qm / (l_t k_ft)) · k_ω,m / k_ω,t (0: off).
    pub decoupling: f64,
    /// Output limit of both motor voltages, V (the rig's ±2.5 V).
    pub voltage_limit: f64,
    /// Pitch loop: αv → main voltage.
    pub pitch: Loop,
    /// Yaw loop: αh → tail voltage.
    pub yaw: Loop,
}

impl Default for Control {
    fn default() -> Self {
        Control {
            main_voltage: 0.0,
            tail_voltage: 0.0,
            decoupling: 0.0,
            voltage_limit: 2.5,
            pitch: Loop::default(),
            yaw: Loop::default(),
        }
    }
}

/// One PID loop on an angle, with its set-point r(t): `target` before `step_time`, then
/// `target + step`; with `square_period` > 0 it keeps switching between the two every half
/// period (a square wave).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Loop {
    /// Whether the loop is closed (else the voltage is the manual one).
    pub enabled: bool,
    /// Proportional gain, V/rad.
    pub kp: f64,
    /// Integral gain, V/(rad·s).
    pub ki: f64,
    /// Derivative gain, V·s/rad.
    pub kd: f64,
    /// Derivative filter time constant, s.
    pub tau_d: f64,
    /// Set-point before the step, rad.
    pub target: f64,
    /// Size of the set-point step, rad.
    pub step: f64,
    /// Time of the step, s.
    pub step_time: f64,
    /// Period of the square wave, s (0: a single step).
    pub square_period: f64,
}

impl Default for Loop {
    fn default() -> Self {
        Loop {
            enabled: false,
            kp: 0.0,
            ki: 0.0,
            kd: 0.0,
            tau_d: 0.05,
            target: 0.0,
            step: 0.0,
            step_time: 1.0,
            square_period: 0.0,
        }
    }
}

impl Control {
    /// Moves both loops' set-point steps to `at` (s) or later.
    pub fn hold_setpoints(&mut self, at: f64) {
        for l in [&mut self.pitch, &mut self.yaw] {
            l.step_time = l.step_time.max(at);
        }
    }
}

impl Loop {
    /// The set-point r(t), rad.
    pub fn reference(&self, t: f64) -> f64 {
        if t < self.step_time {
            return self.target;
        }
        if self.square_period > 0.0 {
            let half = ((t - self.step_time) / (0.5 * self.square_period)).floor();
            if half.rem_euclid(2.0) >= 1.0 {
                return self.target;
            }
        }
        self.target + self.step
    }
}

const LEN: (f64, f64, bool) = (0.0, 2.0, true);
const MASS: (f64, f64, bool) = (0.0, 10.0, true);
const MASS0: (f64, f64, bool) = (0.0, 10.0, false);
const FRICTION: (f64, f64, bool) = (0.0, 10.0, false);
const COEF: (f64, f64, bool) = (0.0, 1e-2, false);
const ANGLE: (f64, f64, bool) = (-PI, PI, false);
const RATE: (f64, f64, bool) = (-100.0, 100.0, false);
const SPEED: (f64, f64, bool) = (-5000.0, 5000.0, false);
const VOLT: (f64, f64, bool) = (-2.5, 2.5, false);
const GAIN: (f64, f64, bool) = (0.0, 1e3, false);
const TIME: (f64, f64, bool) = (0.0, 1e6, false);

const BEAM: &str = "Beam";
const ROTORS: &str = "Rotors";
const CONTROL: &str = "Control";
const START: &str = "Start and limits";
const IDENT: &str = "Identified form";

/// Every numeric key of `[twin_rotor]`, relative to the section.
pub const PARAMS: &[ParamInfo] = &[
    p(
        "beam.main_arm",
        "Main arm l_m",
        "m",
        LEN,
        BEAM,
        "Pivot to main rotor.",
    ),
    p(
        "beam.tail_arm",
        "Tail arm l_t",
        "m",
        LEN,
        BEAM,
        "Pivot to tail rotor.",
    ),
    p(
        "beam.counterweight_rod",
        "Counterweight rod l_b",
        "m",
        LEN,
        BEAM,
        "Length of the rod that carries the counterweight.",
    ),
    p(
        "beam.counterweight_arm",
        "Counterweight arm l_cb",
        "m",
        LEN,
        BEAM,
        "Pivot to counterweight: a longer arm stiffens the pitch pendulum.",
    ),
    p(
        "beam.main_beam_mass",
        "Main beam m_m",
        "kg",
        MASS0,
        BEAM,
        "Main half of the beam, a uniform rod.",
    ),
    p(
        "beam.tail_beam_mass",
        "Tail beam m_t",
        "kg",
        MASS0,
        BEAM,
        "Tail half of the beam, a uniform rod.",
    ),
    p(
        "beam.main_motor_mass",
        "Main motor m_mr",
        "kg",
        MASS,
        BEAM,
        "Main DC motor with its rotor.",
    ),
    p(
        "beam.tail_motor_mass",
        "Tail motor m_tr",
        "kg",
        MASS,
        BEAM,
        "Tail DC motor with its rotor.",
    ),
    p(
        "beam.main_shield_mass",
        "Main shield m_ms",
        "kg",
        MASS0,
        BEAM,
        "Main rotor's shield.",
    ),
    p(
        "beam.tail_shield_mass",
        "Tail shield m_ts",
        "kg",
        MASS0,
        BEAM,
        "Tail rotor's shield.",
    ),
    p(
        "beam.main_shield_radius",
        "Main shield r_ms",
        "m",
        LEN,
        BEAM,
        "Main shield radius.",
    ),
    p(
        "beam.tail_shield_radius",
        "Tail shield r_ts",
        "m",
        LEN,
        BEAM,
        "Tail shield radius.",
    ),
    p(
        "beam.counterweight_rod_mass",
        "Counterweight rod m_b",
        "kg",
        MASS0,
        BEAM,
        "Counterweight rod, uniform.",
    ),
    p(
        "beam.counterweight_mass",
        "Counterweight m_cb",
        "kg",
        MASS0,
        BEAM,
        "The counterweight: it sets the rest angle and the pitch pendulum.",
    ),
    p(
        "beam.pitch_friction",
        "Pitch friction k_v",
        "N·m·s/rad",
        FRICTION,
        BEAM,
        "Viscous friction of the pitch pivot.",
    ),
    p(
        "beam.yaw_friction",
        "Yaw friction k_h",
        "N·m·s/rad",
        FRICTION,
        BEAM,
        "Viscous friction of the yaw pivot.",
    ),
    p(
        "beam.yaw_cable",
        "Cable spring",
        "N·m/rad",
        FRICTION,
        BEAM,
        "Torsion of the motor cable about yaw (0: none).",
    ),
    p(
        "main.time_constant",
        "Main motor T_m",
        "s",
        (0.0, 100.0, true),
        ROTORS,
        "Time constant of the main rotor's speed response to voltage.",
    ),
    p(
        "main.speed_per_volt",
        "Main speed per volt",
        "rad/s/V",
        (0.0, 2000.0, true),
        ROTORS,
        "Steady main rotor speed per volt.",
    ),
    p(
        "main.spin_inertia",
        "Main spin inertia J_mr",
        "kg·m²",
        (0.0, 1.0, false),
        ROTORS,
        "Spin inertia of the main rotor and armature: gyroscopic and reaction torques.",
    ),
    p(
        "main.thrust_forward",
        "Main thrust k_fv+",
        "N·s²/rad²",
        COEF,
        ROTORS,
        "Main thrust per speed squared, turning forward.",
    ),
    p(
        "main.thrust_reverse",
        "Main thrust k_fv−",
        "N·s²/rad²",
        COEF,
        ROTORS,
        "Main thrust per speed squared, turning backward.",
    ),
    p(
        "main.drag_forward",
        "Main drag k_qv+",
        "N·m·s²/rad²",
        COEF,
        ROTORS,
        "Main rotor drag torque per speed squared, forward.",
    ),
    p(
        "main.drag_reverse",
        "Main drag k_qv−",
        "N·m·s²/rad²",
        COEF,
        ROTORS,
        "Main rotor drag torque per speed squared, backward.",
    ),
    p(
        "tail.time_constant",
        "Tail motor T_t",
        "s",
        (0.0, 100.0, true),
        ROTORS,
        "Time constant of the tail rotor's speed response to voltage.",
    ),
    p(
        "tail.speed_per_volt",
        "Tail speed per volt",
        "rad/s/V",
        (0.0, 2000.0, true),
        ROTORS,
        "Steady tail rotor speed per volt.",
    ),
    p(
        "tail.spin_inertia",
        "Tail spin inertia J_tr",
        "kg·m²",
        (0.0, 1.0, false),
        ROTORS,
        "Spin inertia of the tail rotor and armature.",
    ),
    p(
        "tail.thrust_forward",
        "Tail thrust k_fh+",
        "N·s²/rad²",
        COEF,
        ROTORS,
        "Tail thrust per speed squared, forward.",
    ),
    p(
        "tail.thrust_reverse",
        "Tail thrust k_fh−",
        "N·s²/rad²",
        COEF,
        ROTORS,
        "Tail thrust per speed squared, backward.",
    ),
    p(
        "tail.drag_forward",
        "Tail drag k_qh+",
        "N·m·s²/rad²",
        COEF,
        ROTORS,
        "Tail rotor drag torque per speed squared, forward.",
    ),
    p(
        "tail.drag_reverse",
        "Tail drag k_qh−",
        "N·m·s²/rad²",
        COEF,
        ROTORS,
        "Tail rotor drag torque per speed squared, backward.",
    ),
    p(
        "limits.pitch_lower",
        "Pitch stop, lower",
        "rad",
        (-PI / 2.0, 0.0, false),
        START,
        "Lowest pitch the rig allows (−60°).",
    ),
    p(
        "limits.pitch_upper",
        "Pitch stop, upper",
        "rad",
        (0.0, PI / 2.0, false),
        START,
        "Highest pitch the rig allows (+60°).",
    ),
    p(
        "limits.yaw_limit",
        "Yaw stop",
        "rad",
        (0.0, PI, true),
        START,
        "Yaw allowed on either side (170°).",
    ),
    p(
        "limits.stop_stiffness",
        "Stop stiffness",
        "N·m/rad",
        (0.0, 1e4, true),
        START,
        "Stiffness of the stops.",
    ),
    p(
        "limits.stop_damping",
        "Stop damping",
        "N·m·s/rad",
        (0.0, 1e3, false),
        START,
        "Damping of the stops.",
    ),
    p(
        "initial.pitch",
        "Initial pitch αv",
        "rad",
        ANGLE,
        START,
        "Pitch at t = 0.",
    ),
    p(
        "initial.yaw",
        "Initial yaw αh",
        "rad",
        ANGLE,
        START,
        "Yaw at t = 0.",
    ),
    p(
        "initial.pitch_rate",
        "Initial pitch rate",
        "rad/s",
        RATE,
        START,
        "Pitch rate at t = 0.",
    ),
    p(
        "initial.yaw_rate",
        "Initial yaw rate",
        "rad/s",
        RATE,
        START,
        "Yaw rate at t = 0.",
    ),
    p(
        "initial.main_speed",
        "Initial main speed",
        "rad/s",
        SPEED,
        START,
        "Main rotor speed at t = 0.",
    ),
    p(
        "initial.tail_speed",
        "Initial tail speed",
        "rad/s",
        SPEED,
        START,
        "Tail rotor speed at t = 0.",
    ),
    p(
        "control.main_voltage",
        "Main voltage U_v",
        "V",
        VOLT,
        CONTROL,
        "Main motor voltage (feed-forward when the pitch loop is on).",
    ),
    p(
        "control.tail_voltage",
        "Tail voltage U_h",
        "V",
        VOLT,
        CONTROL,
        "Tail motor voltage (feed-forward when the yaw loop is on).",
    ),
    p(
        "control.decoupling",
        "Decoupling",
        "V/V",
        (-10.0, 10.0, false),
        CONTROL,
        "Tail volts added per volt of main rotor speed (ω_m / k_ω,m), cancelling the main rotor's drag torque on yaw.",
    ),
    p(
        "control.voltage_limit",
        "Voltage limit",
        "V",
        (0.0, 2.5, true),
        CONTROL,
        "Limit of both motor voltages.",
    ),
    p(
        "control.pitch.kp",
        "Pitch k_p",
        "V/rad",
        GAIN,
        CONTROL,
        "Pitch loop proportional gain.",
    ),
    p(
        "control.pitch.ki",
        "Pitch k_i",
        "V/(rad·s)",
        GAIN,
        CONTROL,
        "Pitch loop integral gain.",
    ),
    p(
        "control.pitch.kd",
        "Pitch k_d",
        "V·s/rad",
        GAIN,
        CONTROL,
        "Pitch loop derivative gain.",
    ),
    p(
        "control.pitch.tau_d",
        "Pitch filter τ_d",
        "s",
        (1e-4, 10.0, false),
        CONTROL,
        "Pitch derivative filter time constant.",
    ),
    p(
        "control.pitch.target",
        "Pitch set-point",
        "rad",
        (-PI / 2.0, PI / 2.0, false),
        CONTROL,
        "Pitch set-point before the step.",
    ),
    p(
        "control.pitch.step",
        "Pitch step",
        "rad",
        (-PI / 2.0, PI / 2.0, false),
        CONTROL,
        "Size of the pitch set-point step.",
    ),
    p(
        "control.pitch.step_time",
        "Pitch step time",
        "s",
        TIME,
        CONTROL,
        "When the pitch set-point steps.",
    ),
    p(
        "control.pitch.square_period",
        "Pitch square period",
        "s",
        TIME,
        CONTROL,
        "Square-wave period of the pitch set-point (0: one step).",
    ),
    p(
        "control.yaw.kp",
        "Yaw k_p",
        "V/rad",
        GAIN,
        CONTROL,
        "Yaw loop proportional gain.",
    ),
    p(
        "control.yaw.ki",
        "Yaw k_i",
        "V/(rad·s)",
        GAIN,
        CONTROL,
        "Yaw loop integral gain.",
    ),
    p(
        "control.yaw.kd",
        "Yaw k_d",
        "V·s/rad",
        GAIN,
        CONTROL,
        "Yaw loop derivative gain.",
    ),
    p(
        "control.yaw.tau_d",
        "Yaw filter τ_d",
        "s",
        (1e-4, 10.0, false),
        CONTROL,
        "Yaw derivative filter time constant.",
    ),
    p(
        "control.yaw.target",
        "Yaw set-point",
        "rad",
        (-PI, PI, false),
        CONTROL,
        "Yaw set-point before the step.",
    ),
    p(
        "control.yaw.step",
        "Yaw step",
        "rad",
        (-PI, PI, false),
        CONTROL,
        "Size of the yaw set-point step.",
    ),
    p(
        "control.yaw.step_time",
        "Yaw step time",
        "s",
        TIME,
        CONTROL,
        "When the yaw set-point steps.",
    ),
    p(
        "control.yaw.square_period",
        "Yaw square period",
        "s",
        TIME,
        CONTROL,
        "Square-wave period of the yaw set-point (0: one step).",
    ),
    p(
        "identified.torque_constant",
        "k_a",
        "N·m/A",
        (0.0, 10.0, true),
        IDENT,
        "Identified form: motor torque constant.",
    ),
    p(
        "identified.resistance",
        "R_a",
        "Ω",
        (0.0, 1e3, true),
        IDENT,
        "Identified form: armature resistance.",
    ),
    p(
        "identified.main_gain",
        "k_2",
        "–",
        (0.0, 1e3, true),
        IDENT,
        "Identified form: main motor input gain.",
    ),
    p(
        "identified.tail_gain",
        "k_1",
        "–",
        (0.0, 1e3, true),
        IDENT,
        "Identified form: tail motor input gain.",
    ),
    p(
        "identified.main_inertia",
        "J_mr",
        "N·m·s/u",
        (0.0, 10.0, true),
        IDENT,
        "Identified form: main rotor inertia.",
    ),
    p(
        "identified.tail_inertia",
        "J_tr",
        "N·m·s/u",
        (0.0, 10.0, true),
        IDENT,
        "Identified form: tail rotor inertia.",
    ),
    p(
        "identified.main_friction",
        "B_mr",
        "N·m/u",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: main motor friction.",
    ),
    p(
        "identified.tail_friction",
        "B_tr",
        "N·m/u",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: tail motor friction.",
    ),
    p(
        "identified.main_drag_forward",
        "k_tvp",
        "N·m/u²",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: main drag torque per speed², forward.",
    ),
    p(
        "identified.main_drag_reverse",
        "k_tvn",
        "N·m/u²",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: main drag torque per speed², backward.",
    ),
    p(
        "identified.tail_drag_forward",
        "k_thp",
        "N·m/u²",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: tail drag torque per speed², forward.",
    ),
    p(
        "identified.tail_drag_reverse",
        "k_thn",
        "N·m/u²",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: tail drag torque per speed², backward.",
    ),
    p(
        "identified.main_thrust_forward",
        "k_fvp",
        "N/u²",
        (0.0, 100.0, false),
        IDENT,
        "Identified form: main thrust per speed², forward.",
    ),
    p(
        "identified.main_thrust_reverse",
        "k_fvn",
        "N/u²",
        (0.0, 100.0, false),
        IDENT,
        "Identified form: main thrust per speed², backward.",
    ),
    p(
        "identified.tail_thrust_forward",
        "k_fhp",
        "N/u²",
        (0.0, 100.0, false),
        IDENT,
        "Identified form: tail thrust per speed², forward.",
    ),
    p(
        "identified.tail_thrust_reverse",
        "k_fhn",
        "N/u²",
        (0.0, 100.0, false),
        IDENT,
        "Identified form: tail thrust per speed², backward.",
    ),
    p(
        "identified.reaction",
        "k_m",
        "N·m·s/u",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: main rotor's reaction on yaw.",
    ),
    p(
        "identified.gyroscopic",
        "k_g",
        "m·s",
        (0.0, 100.0, false),
        IDENT,
        "Identified form: gyroscopic moment per yaw rate and main thrust.",
    ),
    p(
        "identified.pitch_friction",
        "k_ov",
        "N·m·s/rad",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: pitch friction.",
    ),
    p(
        "identified.yaw_friction",
        "k_oh",
        "N·m·s/rad",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: yaw friction.",
    ),
    p(
        "identified.cable_positive",
        "k_chp",
        "N·m/rad",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: cable torque per radian of positive yaw.",
    ),
    p(
        "identified.cable_negative",
        "k_chn",
        "N·m/rad",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: cable torque per radian of negative yaw.",
    ),
    p(
        "identified.yaw_torque_above",
        "k_cvp",
        "N·m/rad²",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: pitch-dependent yaw torque above αv0.",
    ),
    p(
        "identified.yaw_torque_below",
        "k_cvn",
        "N·m/rad²",
        (0.0, 10.0, false),
        IDENT,
        "Identified form: pitch-dependent yaw torque below αv0.",
    ),
    p(
        "identified.yaw_torque_pitch",
        "αv0",
        "rad",
        (-PI / 2.0, PI / 2.0, false),
        IDENT,
        "Identified form: the pitch of the yaw torque's minimum.",
    ),
];

impl TwinRotorParams {
    /// Checks every key of [`PARAMS`] and the rules between them.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let tree = toml::Value::try_from(self).expect("plain tables of numbers and booleans");
        check_table(&tree, PARAMS)?;
        let l = &self.limits;
        let i = &self.initial;
        if !(l.pitch_lower..=l.pitch_upper).contains(&i.pitch) {
            return Err(inconsistent(
                "initial.pitch",
                crate::scenario::readable(i.pitch),
                format!(
                    "the beam starts between its stops, limits.pitch_lower = {} and limits.pitch_upper = {} rad",
                    crate::scenario::readable(l.pitch_lower),
                    crate::scenario::readable(l.pitch_upper)
                ),
            ));
        }
        if i.yaw.abs() > l.yaw_limit {
            return Err(inconsistent(
                "initial.yaw",
                crate::scenario::readable(i.yaw),
                format!(
                    "the beam starts inside its yaw stops, ±limits.yaw_limit = ±{} rad",
                    crate::scenario::readable(l.yaw_limit)
                ),
            ));
        }
        Ok(())
    }
}
