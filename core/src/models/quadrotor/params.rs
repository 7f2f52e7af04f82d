//! The `[quadrotor]` scenario section: the schema of the multirotor, its parameter table (the
//! one place its keys are spelled, with unit, range, group and help) and its validation.
//!
//! The defaults are the Crazyflie 2.0 of RotorPy (`crazyflie_params.py`, after Förster 2015);
//! see `core/presets/quad-*.toml` for every number and its source.

use crate::scenario::{ParamInfo, ScenarioError, check_table, inconsistent, param_info as p};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Most waypoints a mission may have.
pub const MAX_WAYPOINTS: usize = 100;

/// Rotor counts the frame may have (quad, hexa, octo).
pub const ROTOR_COUNTS: [usize; 3] = [4, 6, 8];

/// A multirotor: its frame, rotors, drag, the ground, the wind, the initial state, the flight
/// controller and the mission.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct QuadrotorParams {
    /// Mass, inertia and geometry.
    pub frame: Frame,
    /// The rotors on their motors.
    pub rotors: Rotors,
    /// Body drag (paper 002's K1–K6).
    pub drag: Drag,
    /// The ground plane z = 0 and the feet that stand on it.
    pub ground: Ground,
    /// Steady wind and a 1-cosine gust.
    pub wind: Wind,
    /// State at t = 0.
    pub initial: Initial,
    /// The flight controller.
    pub control: Control,
    /// A waypoint mission (followed when it has waypoints and the controller holds position).
    pub mission: Mission,
}

/// The rigid airframe (rotors included): mass, principal inertias about the centre of mass,
/// the arm and the legs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Frame {
    /// Total mass m, kg.
    pub mass: f64,
    /// I_xx about the body x axis (forward), kg·m².
    pub inertia_xx: f64,
    /// I_yy about the body y axis (left), kg·m².
    pub inertia_yy: f64,
    /// I_zz about the body z axis (up), kg·m².
    pub inertia_zz: f64,
    /// Arm: centre of mass to each rotor hub, m.
    pub arm: f64,
    /// Height of the centre of mass above the feet (one foot under each rotor), m.
    pub leg: f64,
}

impl Default for Frame {
    fn default() -> Self {
        Frame {
            mass: 0.03,
            inertia_xx: 1.43e-5,
            inertia_yy: 1.43e-5,
            inertia_zz: 2.89e-5,
            arm: 0.043,
            leg: 0.02,
        }
    }
}

/// The rotors: layout, thrust and drag-torque laws, the motors' speed response and limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Rotors {
    /// Number of rotors: 4, 6 or 8, equally spaced on a circle of radius `frame.arm`.
    pub count: usize,
    /// Azimuth of rotor 1 from the body x axis, counterclockwise seen from above, rad (π/4:
    /// the "x" layout of a quad; 0: the "+" layout). Rotor k+1 is 2π/count further round.
    pub first_azimuth: f64,
    /// Whether rotor 1 turns clockwise seen from above; the next rotor turns the other way.
    pub first_clockwise: bool,
    /// k_η: thrust F = k_η ω² along the body z axis, N·s²/rad².
    pub thrust: f64,
    /// k_m: drag torque Q = k_m ω² on the rotor, opposing its spin (the airframe feels it as the
    /// motor's reaction), N·m·s²/rad².
    pub torque: f64,
    /// k_d: rotor drag H = −k_d ω v⊥, against the in-plane air velocity of the hub, N·s²/(rad·m).
    pub drag: f64,
    /// k_z: induced-inflow thrust change −k_z ω v_z, with v_z the hub's air velocity along the
    /// rotor axis (a climbing or updraft-free rotor loses thrust, one in an updraft gains it),
    /// N·s²/(rad·m).
    pub inflow: f64,
    /// τ_m: motor time constant of the first-order speed response, s.
    pub time_constant: f64,
    /// Lowest commanded speed, rad/s.
    pub speed_min: f64,
    /// Highest commanded speed, rad/s.
    pub speed_max: f64,
    /// Propeller radius, m (for drawing only).
    pub radius: f64,
}

impl Default for Rotors {
    fn default() -> Self {
        Rotors {
            count: 4,
            first_azimuth: PI / 4.0,
            first_clockwise: true,
            thrust: 2.3e-8,
            torque: 7.8e-10,
            drag: 1.025e-6,
            inflow: 7.553e-7,
            time_constant: 0.072,
            speed_min: 0.0,
            speed_max: 2500.0,
            radius: 0.023,
        }
    }
}

/// Linear body drag against the air velocity, in body axes (paper 002's K1–K3 and, with the arm
/// folded in, K4–K6).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Drag {
    /// Along body x, N·s/m.
    pub x: f64,
    /// Along body y, N·s/m.
    pub y: f64,
    /// Along body z, N·s/m.
    pub z: f64,
    /// About body x, N·m·s/rad.
    pub roll: f64,
    /// About body y, N·m·s/rad.
    pub pitch: f64,
    /// About body z, N·m·s/rad.
    pub yaw: f64,
}

/// The ground z = 0: a spring–damper under each foot, with regularized Coulomb friction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Ground {
    /// Whether there is a ground (false: free space).
    pub enabled: bool,
    /// Stiffness under each foot, N/m.
    pub stiffness: f64,
    /// Damping under each foot while it sinks, N·s/m.
    pub damping: f64,
    /// Friction coefficient μ of a sliding foot, –.
    pub friction: f64,
}

impl Default for Ground {
    fn default() -> Self {
        Ground {
            enabled: true,
            stiffness: 50.0,
            damping: 1.2,
            friction: 0.5,
        }
    }
}

/// The wind: steady, plus one 1-cosine gust w = ½ A (1 − cos(2π (t − t₀)/T)) for t₀ ≤ t ≤ t₀ + T.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Wind {
    /// Steady wind toward world +x, m/s.
    pub x: f64,
    /// Steady wind toward world +y, m/s.
    pub y: f64,
    /// Steady wind toward world +z (up), m/s.
    pub z: f64,
    /// Gust amplitude toward world +x, m/s.
    pub gust_x: f64,
    /// Gust amplitude toward world +y, m/s.
    pub gust_y: f64,
    /// Gust amplitude toward world +z, m/s.
    pub gust_z: f64,
    /// Start of the gust t₀, s.
    pub gust_start: f64,
    /// Length of the gust T, s.
    pub gust_duration: f64,
    /// Turbulence intensity σ on each world axis, m/s (0: none); see [`super::turbulence`].
    pub turbulence: f64,
    /// Turbulence correlation time τ (Dryden's L/V), s.
    pub turbulence_time: f64,
    /// Seed of the turbulence's noise (the same seed gives the same gusts).
    pub seed: u64,
}

impl Default for Wind {
    fn default() -> Self {
        Wind {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            gust_x: 0.0,
            gust_y: 0.0,
            gust_z: 0.0,
            gust_start: 5.0,
            gust_duration: 2.0,
            turbulence: 0.0,
            turbulence_time: 1.0,
            seed: 1,
        }
    }
}

impl Wind {
    /// Steady wind and gust at time t, world axes, m/s (the turbulence, a state, comes on top).
    pub fn at(&self, t: f64) -> [f64; 3] {
        let mut w = [self.x, self.y, self.z];
        let tau = t - self.gust_start;
        if (0.0..=self.gust_duration).contains(&tau) {
            let shape = 0.5 * (1.0 - (2.0 * PI * tau / self.gust_duration).cos());
            w[0] += self.gust_x * shape;
            w[1] += self.gust_y * shape;
            w[2] += self.gust_z * shape;
        }
        w
    }
}

/// State at t = 0.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Initial {
    /// Position of the centre of mass, world x (m).
    pub x: f64,
    /// World y, m.
    pub y: f64,
    /// World z (up), m; on the ground when it equals `frame.leg`.
    pub z: f64,
    /// Roll φ (Z-Y-X Euler angles), rad.
    pub roll: f64,
    /// Pitch θ, rad.
    pub pitch: f64,
    /// Yaw ψ, rad.
    pub yaw: f64,
    /// Velocity, world x, m/s.
    pub vx: f64,
    /// Velocity, world y, m/s.
    pub vy: f64,
    /// Velocity, world z, m/s.
    pub vz: f64,
    /// Whether the motors start at the hover speed √(mg/(n k_η)) (else at rest).
    pub hovering: bool,
}

/// Which flight controller flies the vehicle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlMode {
    /// Cascaded loops: position → velocity (PI) → attitude → body rates (PI) → mixing.
    #[default]
    Cascaded,
    /// Paper 002's structure: feedback-linearized altitude, position and attitude PD.
    Linearized,
    /// Manual: thrust, roll and pitch angles and yaw rate from the sticks, through the
    /// cascade's attitude and rate loops.
    Manual,
}

/// A point in world coordinates with a heading.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Point {
    /// World x, m.
    pub x: f64,
    /// World y, m.
    pub y: f64,
    /// World z (up), m.
    pub z: f64,
    /// Heading ψ, rad.
    pub yaw: f64,
}

/// The flight controller: mode, set-point and its step, gains and limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Control {
    /// Which controller flies.
    pub mode: ControlMode,
    /// The point held before the step (position modes; a mission overrides it).
    pub target: Point,
    /// The step added to the target at `step_time` (for step responses).
    pub step: Point,
    /// When the set-point steps, s.
    pub step_time: f64,
    /// Gains of the cascade (and the attitude and rate loops of manual flight).
    pub cascade: Cascade,
    /// Gains of paper 002's feedback-linearized controller.
    pub linearized: Linearized,
    /// The sticks of manual flight.
    pub manual: Manual,
}

impl Default for Control {
    fn default() -> Self {
        Control {
            mode: ControlMode::Cascaded,
            target: Point {
                z: 1.0,
                ..Point::default()
            },
            step: Point::default(),
            step_time: 1.0,
            cascade: Cascade::default(),
            linearized: Linearized::default(),
            manual: Manual::default(),
        }
    }
}

impl Control {
    /// The set-point at time t (before any mission).
    pub fn setpoint(&self, t: f64) -> Point {
        if t < self.step_time {
            return self.target;
        }
        let (a, b) = (self.target, self.step);
        Point {
            x: a.x + b.x,
            y: a.y + b.y,
            z: a.z + b.z,
            yaw: a.yaw + b.yaw,
        }
    }
}

/// The cascade's gains and limits. Each loop's gain is its bandwidth in 1/s: the inner loops
/// are faster than the outer ones.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Cascade {
    /// Horizontal position → velocity gain, 1/s.
    pub position_kp: f64,
    /// Altitude → climb-rate gain, 1/s.
    pub altitude_kp: f64,
    /// Horizontal velocity → acceleration gain, 1/s.
    pub velocity_kp: f64,
    /// Horizontal velocity integral gain, 1/s².
    pub velocity_ki: f64,
    /// Climb rate → vertical acceleration gain, 1/s.
    pub climb_kp: f64,
    /// Climb-rate integral gain, 1/s².
    pub climb_ki: f64,
    /// Roll and pitch angle → rate gain, 1/s.
    pub attitude_kp: f64,
    /// Yaw angle → yaw-rate gain, 1/s.
    pub yaw_kp: f64,
    /// Roll and pitch rate → angular acceleration gain, 1/s.
    pub rate_kp: f64,
    /// Roll and pitch rate integral gain, 1/s².
    pub rate_ki: f64,
    /// Yaw rate → angular acceleration gain, 1/s.
    pub yaw_rate_kp: f64,
    /// Yaw-rate integral gain, 1/s².
    pub yaw_rate_ki: f64,
    /// Highest horizontal speed the position loop asks for, m/s.
    pub max_speed: f64,
    /// Highest climb or sink rate the altitude loop asks for, m/s.
    pub max_climb: f64,
    /// Highest tilt of the thrust from the vertical, rad.
    pub max_tilt: f64,
    /// Highest roll or pitch rate the attitude loop asks for, rad/s.
    pub max_rate: f64,
    /// Highest yaw rate the yaw loop asks for, rad/s.
    pub max_yaw_rate: f64,
    /// Anti-windup: the largest acceleration the velocity integrals may supply, m/s².
    pub velocity_integral_limit: f64,
    /// Anti-windup: the largest angular acceleration the rate integrals may supply, rad/s².
    pub rate_integral_limit: f64,
}

impl Default for Cascade {
    fn default() -> Self {
        Cascade {
            position_kp: 1.0,
            altitude_kp: 1.5,
            velocity_kp: 3.0,
            velocity_ki: 1.0,
            climb_kp: 5.0,
            climb_ki: 2.0,
            attitude_kp: 8.0,
            yaw_kp: 3.0,
            rate_kp: 40.0,
            rate_ki: 20.0,
            yaw_rate_kp: 15.0,
            yaw_rate_ki: 5.0,
            max_speed: 2.0,
            max_climb: 1.0,
            max_tilt: 0.5,
            max_rate: 6.0,
            max_yaw_rate: 2.0,
            velocity_integral_limit: 3.0,
            rate_integral_limit: 50.0,
        }
    }
}

/// Paper 002's controller: thrust u₁ = m (g + k_p e_z + k_d ė_z)/(cos φ cos θ), which makes the
/// altitude a second-order system z̈ = k_p e_z + k_d ė_z; horizontal PD on position giving roll
/// and pitch set-points; attitude PD giving torques J (k_p e − k_d ω).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Linearized {
    /// Altitude stiffness k_p = ω_n², 1/s².
    pub altitude_kp: f64,
    /// Altitude damping k_d = 2 ζ ω_n, 1/s.
    pub altitude_kd: f64,
    /// Horizontal position stiffness, 1/s².
    pub position_kp: f64,
    /// Horizontal position damping, 1/s.
    pub position_kd: f64,
    /// Roll and pitch stiffness, 1/s².
    pub attitude_kp: f64,
    /// Roll and pitch damping, 1/s.
    pub attitude_kd: f64,
    /// Yaw stiffness, 1/s².
    pub yaw_kp: f64,
    /// Yaw damping, 1/s.
    pub yaw_kd: f64,
}

impl Default for Linearized {
    fn default() -> Self {
        Linearized {
            altitude_kp: 4.0,
            altitude_kd: 2.8,
            position_kp: 1.0,
            position_kd: 1.6,
            attitude_kp: 100.0,
            attitude_kd: 16.0,
            yaw_kp: 16.0,
            yaw_kd: 6.0,
        }
    }
}

/// The sticks of manual flight.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Manual {
    /// Collective thrust as a fraction of the weight, – (1: hover thrust).
    pub thrust: f64,
    /// Roll angle set-point, rad (positive: right side down).
    pub roll: f64,
    /// Pitch angle set-point, rad (positive: nose down, flying forward).
    pub pitch: f64,
    /// Yaw-rate set-point, rad/s (positive: counterclockwise seen from above).
    pub yaw_rate: f64,
}

impl Default for Manual {
    fn default() -> Self {
        Manual {
            thrust: 1.0,
            roll: 0.0,
            pitch: 0.0,
            yaw_rate: 0.0,
        }
    }
}

/// A waypoint mission: from the start point through each waypoint in turn. A guide point runs
/// along the path at up to `speed`, slowing as the vehicle falls behind, and waits while the
/// vehicle is more than `radius` from it, so each waypoint is reached within `radius`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Mission {
    /// Waypoints [x, y, z] in world coordinates, m (none: no mission).
    pub waypoints: Vec<[f64; 3]>,
    /// Arrival radius, m.
    pub radius: f64,
    /// Cruise speed of the guide point, m/s.
    pub speed: f64,
    /// Heading held during the mission, rad.
    pub yaw: f64,
}

impl Default for Mission {
    fn default() -> Self {
        Mission {
            waypoints: Vec::new(),
            radius: 0.2,
            speed: 1.0,
            yaw: 0.0,
        }
    }
}

const MASS: (f64, f64, bool) = (0.0, 1e3, true);
const INERTIA: (f64, f64, bool) = (0.0, 1e3, true);
const LEN: (f64, f64, bool) = (0.0, 10.0, true);
const LEN0: (f64, f64, bool) = (0.0, 10.0, false);
const COEF: (f64, f64, bool) = (0.0, 1e-2, true);
const COEF0: (f64, f64, bool) = (0.0, 1e-2, false);
const SPEED: (f64, f64, bool) = (0.0, 2e4, false);
const DRAG: (f64, f64, bool) = (0.0, 1e3, false);
const WIND: (f64, f64, bool) = (-50.0, 50.0, false);
const TIME: (f64, f64, bool) = (0.0, 1e6, false);
const POS: (f64, f64, bool) = (-1e3, 1e3, false);
const VEL: (f64, f64, bool) = (-100.0, 100.0, false);
const ANGLE: (f64, f64, bool) = (-PI, PI, false);
const TILT: (f64, f64, bool) = (-PI / 2.0, PI / 2.0, false);
const GAIN: (f64, f64, bool) = (0.0, 1e3, false);
const GAIN2: (f64, f64, bool) = (0.0, 1e5, false);

const FRAME: &str = "Frame";
const ROTORS: &str = "Rotors";
const AIR: &str = "Air and ground";
const START: &str = "Start";
const CONTROL: &str = "Control";
const MISSION: &str = "Mission";

/// Every numeric key of `[quadrotor]`, relative to it.
pub const PARAMS: &[ParamInfo] = &[
    p(
        "frame.mass",
        "Mass m",
        "kg",
        MASS,
        FRAME,
        "Mass of the whole vehicle.",
    ),
    p(
        "frame.inertia_xx",
        "Roll inertia I_xx",
        "kg·m²",
        INERTIA,
        FRAME,
        "Inertia about the body x axis (forward).",
    ),
    p(
        "frame.inertia_yy",
        "Pitch inertia I_yy",
        "kg·m²",
        INERTIA,
        FRAME,
        "Inertia about the body y axis (left).",
    ),
    p(
        "frame.inertia_zz",
        "Yaw inertia I_zz",
        "kg·m²",
        INERTIA,
        FRAME,
        "Inertia about the body z axis (up).",
    ),
    p(
        "frame.arm",
        "Arm l",
        "m",
        LEN,
        FRAME,
        "Centre of mass to each rotor hub: a longer arm gives more roll and pitch moment.",
    ),
    p(
        "frame.leg",
        "Leg height",
        "m",
        LEN0,
        FRAME,
        "Height of the centre of mass above the feet.",
    ),
    p(
        "rotors.count",
        "Rotor count",
        "–",
        (4.0, 8.0, false),
        ROTORS,
        "Number of rotors: 4, 6 or 8.",
    ),
    p(
        "rotors.first_azimuth",
        "Rotor 1 azimuth",
        "rad",
        ANGLE,
        ROTORS,
        "Where rotor 1 sits, from the nose, counterclockwise seen from above (π/4: the x layout).",
    ),
    p(
        "rotors.thrust",
        "Thrust k_η",
        "N·s²/rad²",
        COEF,
        ROTORS,
        "Thrust per rotor speed squared.",
    ),
    p(
        "rotors.torque",
        "Drag torque k_m",
        "N·m·s²/rad²",
        COEF0,
        ROTORS,
        "Rotor drag torque per speed squared: what yaws the vehicle.",
    ),
    p(
        "rotors.drag",
        "Rotor drag k_d",
        "N·s²/(rad·m)",
        COEF0,
        ROTORS,
        "In-plane drag of a rotor per rotor speed and in-plane airspeed.",
    ),
    p(
        "rotors.inflow",
        "Inflow k_z",
        "N·s²/(rad·m)",
        COEF0,
        ROTORS,
        "Thrust lost per rotor speed and axial airspeed through the rotor (climb, updraft).",
    ),
    p(
        "rotors.time_constant",
        "Motor lag τ_m",
        "s",
        (0.0, 10.0, true),
        ROTORS,
        "Time constant of each motor's speed response.",
    ),
    p(
        "rotors.speed_min",
        "Lowest speed",
        "rad/s",
        SPEED,
        ROTORS,
        "Lowest commanded rotor speed.",
    ),
    p(
        "rotors.speed_max",
        "Highest speed",
        "rad/s",
        (0.0, 2e4, true),
        ROTORS,
        "Highest commanded rotor speed.",
    ),
    p(
        "rotors.radius",
        "Propeller radius",
        "m",
        LEN,
        ROTORS,
        "Propeller radius (drawing only).",
    ),
    p(
        "drag.x",
        "Drag K1 (x)",
        "N·s/m",
        DRAG,
        AIR,
        "Body drag along body x per airspeed.",
    ),
    p(
        "drag.y",
        "Drag K2 (y)",
        "N·s/m",
        DRAG,
        AIR,
        "Body drag along body y per airspeed.",
    ),
    p(
        "drag.z",
        "Drag K3 (z)",
        "N·s/m",
        DRAG,
        AIR,
        "Body drag along body z per airspeed.",
    ),
    p(
        "drag.roll",
        "Drag K4 (roll)",
        "N·m·s/rad",
        DRAG,
        AIR,
        "Aerodynamic damping of the roll rate.",
    ),
    p(
        "drag.pitch",
        "Drag K5 (pitch)",
        "N·m·s/rad",
        DRAG,
        AIR,
        "Aerodynamic damping of the pitch rate.",
    ),
    p(
        "drag.yaw",
        "Drag K6 (yaw)",
        "N·m·s/rad",
        DRAG,
        AIR,
        "Aerodynamic damping of the yaw rate.",
    ),
    p(
        "ground.stiffness",
        "Ground stiffness",
        "N/m",
        (0.0, 1e7, true),
        AIR,
        "Stiffness of the ground under each foot.",
    ),
    p(
        "ground.damping",
        "Ground damping",
        "N·s/m",
        (0.0, 1e5, false),
        AIR,
        "Damping of the ground under each foot.",
    ),
    p(
        "ground.friction",
        "Ground friction μ",
        "–",
        (0.0, 10.0, false),
        AIR,
        "Friction coefficient of a sliding foot.",
    ),
    p(
        "wind.x",
        "Wind x",
        "m/s",
        WIND,
        AIR,
        "Steady wind toward world +x.",
    ),
    p(
        "wind.y",
        "Wind y",
        "m/s",
        WIND,
        AIR,
        "Steady wind toward world +y.",
    ),
    p("wind.z", "Wind z", "m/s", WIND, AIR, "Steady wind upward."),
    p(
        "wind.gust_x",
        "Gust x",
        "m/s",
        WIND,
        AIR,
        "Peak of the 1-cosine gust toward world +x.",
    ),
    p(
        "wind.gust_y",
        "Gust y",
        "m/s",
        WIND,
        AIR,
        "Peak of the 1-cosine gust toward world +y.",
    ),
    p(
        "wind.gust_z",
        "Gust z",
        "m/s",
        WIND,
        AIR,
        "Peak of the 1-cosine gust upward.",
    ),
    p(
        "wind.gust_start",
        "Gust start",
        "s",
        TIME,
        AIR,
        "When the gust begins.",
    ),
    p(
        "wind.gust_duration",
        "Gust length",
        "s",
        (0.0, 1e6, true),
        AIR,
        "How long the gust lasts.",
    ),
    p(
        "wind.turbulence",
        "Turbulence σ",
        "m/s",
        (0.0, 20.0, false),
        AIR,
        "Intensity of the random turbulence on each axis (0: none).",
    ),
    p(
        "wind.turbulence_time",
        "Turbulence time τ",
        "s",
        (0.01, 1e3, false),
        AIR,
        "Correlation time of the turbulence (Dryden's L/V).",
    ),
    p(
        "wind.seed",
        "Turbulence seed",
        "–",
        (0.0, 4294967295.0, false),
        AIR,
        "Seed of the turbulence: the same seed gives the same gusts.",
    ),
    p(
        "initial.x",
        "Start x",
        "m",
        POS,
        START,
        "World x of the centre of mass at t = 0.",
    ),
    p("initial.y", "Start y", "m", POS, START, "World y at t = 0."),
    p(
        "initial.z",
        "Start z",
        "m",
        (0.0, 1e3, false),
        START,
        "Height of the centre of mass at t = 0 (frame.leg: on the ground).",
    ),
    p(
        "initial.roll",
        "Start roll",
        "rad",
        ANGLE,
        START,
        "Roll at t = 0.",
    ),
    p(
        "initial.pitch",
        "Start pitch",
        "rad",
        TILT,
        START,
        "Pitch at t = 0.",
    ),
    p(
        "initial.yaw",
        "Start yaw",
        "rad",
        ANGLE,
        START,
        "Yaw at t = 0.",
    ),
    p(
        "initial.vx",
        "Start vx",
        "m/s",
        VEL,
        START,
        "World x velocity at t = 0.",
    ),
    p(
        "initial.vy",
        "Start vy",
        "m/s",
        VEL,
        START,
        "World y velocity at t = 0.",
    ),
    p(
        "initial.vz",
        "Start vz",
        "m/s",
        VEL,
        START,
        "Vertical velocity at t = 0.",
    ),
    p(
        "control.target.x",
        "Target x",
        "m",
        POS,
        CONTROL,
        "World x the controller holds.",
    ),
    p(
        "control.target.y",
        "Target y",
        "m",
        POS,
        CONTROL,
        "World y the controller holds.",
    ),
    p(
        "control.target.z",
        "Target height",
        "m",
        (0.0, 1e3, false),
        CONTROL,
        "Height the controller holds.",
    ),
    p(
        "control.target.yaw",
        "Target yaw",
        "rad",
        ANGLE,
        CONTROL,
        "Heading the controller holds.",
    ),
    p(
        "control.step.x",
        "Step x",
        "m",
        POS,
        CONTROL,
        "Step of the x set-point at the step time.",
    ),
    p(
        "control.step.y",
        "Step y",
        "m",
        POS,
        CONTROL,
        "Step of the y set-point.",
    ),
    p(
        "control.step.z",
        "Step height",
        "m",
        POS,
        CONTROL,
        "Step of the height set-point.",
    ),
    p(
        "control.step.yaw",
        "Step yaw",
        "rad",
        ANGLE,
        CONTROL,
        "Step of the heading set-point.",
    ),
    p(
        "control.step_time",
        "Step time",
        "s",
        TIME,
        CONTROL,
        "When the set-point steps.",
    ),
    p(
        "control.cascade.position_kp",
        "Position gain",
        "1/s",
        GAIN,
        CONTROL,
        "Horizontal position error to velocity.",
    ),
    p(
        "control.cascade.altitude_kp",
        "Altitude gain",
        "1/s",
        GAIN,
        CONTROL,
        "Height error to climb rate.",
    ),
    p(
        "control.cascade.velocity_kp",
        "Velocity gain",
        "1/s",
        GAIN,
        CONTROL,
        "Horizontal velocity error to acceleration.",
    ),
    p(
        "control.cascade.velocity_ki",
        "Velocity integral",
        "1/s²",
        GAIN,
        CONTROL,
        "Integral of the horizontal velocity error (wind).",
    ),
    p(
        "control.cascade.climb_kp",
        "Climb gain",
        "1/s",
        GAIN,
        CONTROL,
        "Climb-rate error to vertical acceleration.",
    ),
    p(
        "control.cascade.climb_ki",
        "Climb integral",
        "1/s²",
        GAIN,
        CONTROL,
        "Integral of the climb-rate error (weight).",
    ),
    p(
        "control.cascade.attitude_kp",
        "Attitude gain",
        "1/s",
        GAIN,
        CONTROL,
        "Roll and pitch error to rate.",
    ),
    p(
        "control.cascade.yaw_kp",
        "Yaw gain",
        "1/s",
        GAIN,
        CONTROL,
        "Heading error to yaw rate.",
    ),
    p(
        "control.cascade.rate_kp",
        "Rate gain",
        "1/s",
        GAIN,
        CONTROL,
        "Roll and pitch rate error to angular acceleration.",
    ),
    p(
        "control.cascade.rate_ki",
        "Rate integral",
        "1/s²",
        GAIN,
        CONTROL,
        "Integral of the roll and pitch rate errors.",
    ),
    p(
        "control.cascade.yaw_rate_kp",
        "Yaw-rate gain",
        "1/s",
        GAIN,
        CONTROL,
        "Yaw-rate error to angular acceleration.",
    ),
    p(
        "control.cascade.yaw_rate_ki",
        "Yaw-rate integral",
        "1/s²",
        GAIN,
        CONTROL,
        "Integral of the yaw-rate error.",
    ),
    p(
        "control.cascade.max_speed",
        "Top speed",
        "m/s",
        (0.0, 100.0, true),
        CONTROL,
        "Highest horizontal speed the position loop asks for.",
    ),
    p(
        "control.cascade.max_climb",
        "Top climb rate",
        "m/s",
        (0.0, 100.0, true),
        CONTROL,
        "Highest climb or sink rate the altitude loop asks for.",
    ),
    p(
        "control.cascade.max_tilt",
        "Top tilt",
        "rad",
        (0.0, 1.4, true),
        CONTROL,
        "Highest tilt of the thrust from the vertical.",
    ),
    p(
        "control.cascade.max_rate",
        "Top roll rate",
        "rad/s",
        (0.0, 100.0, true),
        CONTROL,
        "Highest roll or pitch rate the attitude loop asks for.",
    ),
    p(
        "control.cascade.max_yaw_rate",
        "Top yaw rate",
        "rad/s",
        (0.0, 100.0, true),
        CONTROL,
        "Highest yaw rate the yaw loop asks for.",
    ),
    p(
        "control.cascade.velocity_integral_limit",
        "Velocity integral limit",
        "m/s²",
        (0.0, 100.0, false),
        CONTROL,
        "Anti-windup: most acceleration the velocity integrals may give.",
    ),
    p(
        "control.cascade.rate_integral_limit",
        "Rate integral limit",
        "rad/s²",
        (0.0, 1e4, false),
        CONTROL,
        "Anti-windup: most angular acceleration the rate integrals may give.",
    ),
    p(
        "control.linearized.altitude_kp",
        "Altitude k_p",
        "1/s²",
        GAIN2,
        CONTROL,
        "Feedback-linearized altitude loop: ω_n².",
    ),
    p(
        "control.linearized.altitude_kd",
        "Altitude k_d",
        "1/s",
        GAIN,
        CONTROL,
        "Feedback-linearized altitude loop: 2ζω_n.",
    ),
    p(
        "control.linearized.position_kp",
        "Position k_p",
        "1/s²",
        GAIN2,
        CONTROL,
        "Horizontal position stiffness.",
    ),
    p(
        "control.linearized.position_kd",
        "Position k_d",
        "1/s",
        GAIN,
        CONTROL,
        "Horizontal position damping.",
    ),
    p(
        "control.linearized.attitude_kp",
        "Attitude k_p",
        "1/s²",
        GAIN2,
        CONTROL,
        "Roll and pitch stiffness.",
    ),
    p(
        "control.linearized.attitude_kd",
        "Attitude k_d",
        "1/s",
        GAIN,
        CONTROL,
        "Roll and pitch damping.",
    ),
    p(
        "control.linearized.yaw_kp",
        "Yaw k_p",
        "1/s²",
        GAIN2,
        CONTROL,
        "Yaw stiffness.",
    ),
    p(
        "control.linearized.yaw_kd",
        "Yaw k_d",
        "1/s",
        GAIN,
        CONTROL,
        "Yaw damping.",
    ),
    p(
        "control.manual.thrust",
        "Throttle",
        "–",
        (0.0, 10.0, false),
        CONTROL,
        "Collective thrust as a fraction of the weight (1: hover).",
    ),
    p(
        "control.manual.roll",
        "Roll stick",
        "rad",
        TILT,
        CONTROL,
        "Roll angle set-point (positive: right side down).",
    ),
    p(
        "control.manual.pitch",
        "Pitch stick",
        "rad",
        TILT,
        CONTROL,
        "Pitch angle set-point (positive: nose down).",
    ),
    p(
        "control.manual.yaw_rate",
        "Yaw stick",
        "rad/s",
        VEL,
        CONTROL,
        "Yaw-rate set-point (positive: counterclockwise from above).",
    ),
    p(
        "mission.radius",
        "Arrival radius",
        "m",
        (0.0, 100.0, true),
        MISSION,
        "How close the vehicle must come to each waypoint.",
    ),
    p(
        "mission.speed",
        "Mission speed",
        "m/s",
        (0.0, 100.0, true),
        MISSION,
        "Cruise speed along the path.",
    ),
    p(
        "mission.yaw",
        "Mission heading",
        "rad",
        ANGLE,
        MISSION,
        "Heading held during the mission.",
    ),
];

impl QuadrotorParams {
    /// Checks every key of [`PARAMS`] and the rules between them.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let tree = toml::Value::try_from(self).expect("plain tables of numbers and booleans");
        check_table(&tree, PARAMS)?;
        let f = &self.frame;
        let moments = [
            (
                "frame.inertia_xx",
                f.inertia_xx,
                f.inertia_yy + f.inertia_zz,
            ),
            (
                "frame.inertia_yy",
                f.inertia_yy,
                f.inertia_xx + f.inertia_zz,
            ),
            (
                "frame.inertia_zz",
                f.inertia_zz,
                f.inertia_xx + f.inertia_yy,
            ),
        ];
        for (key, moment, others) in moments {
            if moment > others * (1.0 + 1e-9) {
                return Err(inconsistent(
                    key,
                    crate::scenario::readable(moment),
                    format!(
                        "no rigid body has a principal moment above the sum of the other two, {} kg·m²",
                        crate::scenario::readable(others)
                    ),
                ));
            }
        }
        let r = &self.rotors;
        if !ROTOR_COUNTS.contains(&r.count) {
            return Err(inconsistent(
                "rotors.count",
                r.count,
                "a frame has 4, 6 or 8 rotors".into(),
            ));
        }
        if r.speed_min >= r.speed_max {
            return Err(inconsistent(
                "rotors.speed_min",
                crate::scenario::readable(r.speed_min),
                format!(
                    "the lowest speed is below rotors.speed_max = {} rad/s",
                    crate::scenario::readable(r.speed_max)
                ),
            ));
        }
        if self.ground.enabled && self.initial.z < self.frame.leg {
            return Err(inconsistent(
                "initial.z",
                crate::scenario::readable(self.initial.z),
                format!(
                    "the feet start on or above the ground: initial.z ≥ frame.leg = {} m",
                    crate::scenario::readable(self.frame.leg)
                ),
            ));
        }
        let m = &self.mission;
        if m.waypoints.len() > MAX_WAYPOINTS {
            return Err(inconsistent(
                "mission.waypoints",
                m.waypoints.len(),
                format!("a mission has at most {MAX_WAYPOINTS} waypoints"),
            ));
        }
        for (i, w) in m.waypoints.iter().enumerate() {
            let ok = w.iter().all(|c| c.is_finite() && c.abs() <= 1e3) && w[2] >= 0.0;
            if !ok {
                return Err(inconsistent(
                    "mission.waypoints",
                    format!("waypoint {}: [{}, {}, {}]", i + 1, w[0], w[1], w[2]),
                    "each waypoint is [x, y, z] in metres with |x|, |y| ≤ 1000 and 0 ≤ z ≤ 1000"
                        .into(),
                ));
            }
        }
        Ok(())
    }
}
