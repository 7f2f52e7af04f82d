//! The [`Quadrotor`] as an integrable [`System`]: the airframe on the multibody engine's free
//! joint, the motors' speeds and the controller's states. The equations are in the module
//! documentation.

use super::mission::{Path, distance, guide_rate};
use super::params::{ControlMode, Point, QuadrotorParams};
use crate::integrate::{System, SystemError};
use crate::multibody::{
    BodyId, BodySpec, Data, JointParams, JointType, Model as Tree, ModelBuilder, WORLD,
};
use crate::scenario::{Scenario, ScenarioError};
use crate::spatial::{RigidInertia, Transform};
use nalgebra::{DMatrix, Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Index of the centre of mass's world position [x, y, z] in the state (m).
pub const POSITION: usize = 0;
/// Index of the attitude quaternion [w, x, y, z] (body → world).
pub const ATTITUDE: usize = 3;
/// Index of the body angular velocity [p, q, r] (rad/s, body axes).
pub const BODY_RATES: usize = 7;
/// Index of the body velocity [u, v, w] (m/s, body axes).
pub const BODY_VELOCITY: usize = 10;
/// Index of the first motor speed (rad/s).
pub const MOTORS: usize = 13;

/// The longest state: the plant, 8 rotors, both integrals, the guide point and the turbulence.
pub(crate) const MAX_STATE: usize = MOTORS + 8 + 3 + 3 + 1 + 3;

/// A foot's friction velocity scale: below it a sliding foot's friction falls off, m/s.
const FRICTION_SLIP: f64 = 0.01;
/// The feedback-linearized thrust divides by cos φ cos θ; this floor keeps it finite, –.
const MIN_TILT_COSINE: f64 = 0.2;

/// One rotor's place and spin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorGeometry {
    /// Hub position in body axes, m.
    pub hub: Vector3<f64>,
    /// +1: counterclockwise seen from above (spin along +z), −1: clockwise.
    pub spin: f64,
}

/// Forces and references at one state, for the channels.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    /// Total rotor thrust, N.
    pub thrust: f64,
    /// The position and heading the controller flies to (the guide point on a mission).
    pub reference: Point,
    /// Distance from the reference, m.
    pub tracking_error: f64,
    /// Wind velocity, world axes, m/s.
    pub wind: [f64; 3],
    /// Weight carried by the ground, N.
    pub ground_force: f64,
}

/// Where the controller's states sit in the state vector.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Layout {
    /// Velocity-loop integrals (3, world axes), if the cascade holds position.
    pub(crate) velocity_integral: Option<usize>,
    /// Rate-loop integrals (3, body axes), in the cascade and manual flight.
    pub(crate) rate_integral: Option<usize>,
    /// The mission's guide point (arc length, m), on a mission.
    pub(crate) guide: Option<usize>,
    /// The turbulence velocities (3, world axes, m/s), when there is turbulence.
    pub(crate) turbulence: Option<usize>,
    /// State length.
    pub(crate) n: usize,
}

/// The multirotor of a scenario.
#[derive(Clone, Debug)]
pub struct Quadrotor {
    pub(crate) p: QuadrotorParams,
    pub(crate) g: f64,
    pub(crate) tree: Tree,
    pub(crate) data: Data,
    /// The airframe's body in the tree (the engine's forward dynamics is the reference the
    /// written-out Newton–Euler is tested against).
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) body: BodyId,
    pub(crate) rotors: Vec<RotorGeometry>,
    /// Rows of the mixer's (pseudo-)inverse: ω_i² = Σ_k mix[i][k] · [T, τx, τy, τz]_k.
    pub(crate) mix: Vec<[f64; 4]>,
    pub(crate) layout: Layout,
    pub(crate) path: Option<Path>,
    /// Live inputs: the target [x, y, z, ψ] in position modes, the sticks [thrust, roll,
    /// pitch, yaw rate] in manual flight.
    pub(crate) inputs: [f64; 4],
    /// Channel names and units, in `Model::sample` order.
    pub(crate) channels: (Vec<String>, Vec<&'static str>),
    /// tan of the cascade's tilt limit.
    pub(crate) max_tilt_tan: f64,
}

impl Quadrotor {
    /// Builds the multirotor of scenario `s` (which must have a `[quadrotor]` section).
    pub fn new(s: &Scenario) -> Result<Self, ScenarioError> {
        s.validate()?;
        let p = s
            .quadrotor()
            .ok_or_else(|| ScenarioError::Inconsistent {
                key: s.kind().section().into(),
                value: s.name.clone(),
                reason: "the scenario does not build the quadrotor".into(),
            })?
            .clone();
        let f = &p.frame;
        let mut b = ModelBuilder::new(Vector3::new(0.0, 0.0, -s.run.gravity));
        let inertia = RigidInertia::new(
            f.mass,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(f.inertia_xx, f.inertia_yy, f.inertia_zz)),
        );
        let built = b
            .add_body(BodySpec {
                name: "airframe".into(),
                parent: WORLD,
                joint: JointType::Free,
                joint_params: JointParams::default(),
                placement: Transform::identity(),
                inertia,
            })
            .and_then(|body| b.build().map(|tree| (body, tree)));
        let (body, tree) = built.map_err(|e| ScenarioError::Inconsistent {
            key: "frame".into(),
            value: String::new(),
            reason: e.to_string(),
        })?;
        let rotors = rotor_geometry(&p);
        let n_rotors = rotors.len();
        let mix = mixer_inverse(&rotors, p.rotors.thrust, p.rotors.torque);
        let mut n = MOTORS + rotors.len();
        let mut take = |k: usize| {
            n += k;
            Some(n - k)
        };
        let position_mode = p.control.mode != ControlMode::Manual;
        let layout_states = match p.control.mode {
            ControlMode::Cascaded => (take(3), take(3)),
            ControlMode::Manual => (None, take(3)),
            ControlMode::Linearized => (None, None),
        };
        let start = [p.initial.x, p.initial.y, p.initial.z];
        let on_mission = position_mode && !p.mission.waypoints.is_empty();
        let guide = on_mission.then(|| take(1)).flatten();
        let path = on_mission.then(|| Path::new(start, &p.mission.waypoints));
        let turbulence = (p.wind.turbulence > 0.0).then(|| take(3)).flatten();
        let inputs = if position_mode {
            let t = p.control.target;
            [t.x, t.y, t.z, t.yaw]
        } else {
            let m = &p.control.manual;
            [m.thrust, m.roll, m.pitch, m.yaw_rate]
        };
        let data = tree.make_data();
        Ok(Quadrotor {
            g: s.run.gravity,
            tree,
            data,
            body,
            rotors,
            mix,
            layout: Layout {
                velocity_integral: layout_states.0,
                rate_integral: layout_states.1,
                guide,
                turbulence,
                n,
            },
            path,
            inputs,
            channels: super::channels(n_rotors),
            max_tilt_tan: p.control.cascade.max_tilt.tan(),
            p,
        })
    }

    /// The parameters it was built from.
    pub fn params(&self) -> &QuadrotorParams {
        &self.p
    }

    /// The rotors' hub positions and spins.
    pub fn rotors(&self) -> &[RotorGeometry] {
        &self.rotors
    }

    /// The mission's path, when it flies one.
    pub fn path(&self) -> Option<&Path> {
        self.path.as_ref()
    }

    /// Gravitational acceleration, m/s².
    pub fn gravity(&self) -> f64 {
        self.g
    }

    /// Hover speed of every rotor, √(m g / (n k_η)), rad/s.
    pub fn hover_speed(&self) -> f64 {
        (self.p.frame.mass * self.g / (self.rotors.len() as f64 * self.p.rotors.thrust)).sqrt()
    }

    /// The live inputs (see [`Quadrotor::input_names`]).
    pub fn live_inputs(&self) -> [f64; 4] {
        self.inputs
    }

    /// Sets the live inputs.
    pub fn set_live_inputs(&mut self, u: [f64; 4]) {
        self.inputs = u;
    }

    /// Names of the four inputs, with units.
    pub fn input_names(&self) -> [&'static str; 4] {
        if self.p.control.mode == ControlMode::Manual {
            [
                "throttle (–)",
                "roll stick (rad)",
                "pitch stick (rad)",
                "yaw-rate stick (rad/s)",
            ]
        } else {
            [
                "target x (m)",
                "target y (m)",
                "target z (m)",
                "target yaw (rad)",
            ]
        }
    }

    /// The state at t = 0.
    pub fn initial_state(&self) -> Vec<f64> {
        let i = &self.p.initial;
        let mut x = vec![0.0; self.layout.n];
        x[POSITION..POSITION + 3].copy_from_slice(&[i.x, i.y, i.z]);
        let r = UnitQuaternion::from_euler_angles(i.roll, i.pitch, i.yaw);
        x[ATTITUDE..ATTITUDE + 4].copy_from_slice(&[r.w, r.i, r.j, r.k]);
        let v_body = r.inverse() * Vector3::new(i.vx, i.vy, i.vz);
        x[BODY_VELOCITY..BODY_VELOCITY + 3].copy_from_slice(v_body.as_slice());
        if i.hovering {
            let w = self.hover_speed();
            x[MOTORS..MOTORS + self.rotors.len()].fill(w);
        }
        x
    }

    /// The attitude body → world at x.
    pub fn attitude(x: &[f64]) -> UnitQuaternion<f64> {
        UnitQuaternion::from_quaternion(Quaternion::new(
            x[ATTITUDE],
            x[ATTITUDE + 1],
            x[ATTITUDE + 2],
            x[ATTITUDE + 3],
        ))
    }

    /// Velocity of the centre of mass in world axes at x, m/s.
    pub fn world_velocity(x: &[f64]) -> Vector3<f64> {
        Self::attitude(x) * vec3(x, BODY_VELOCITY)
    }

    /// The position and heading the controller flies to at (t, x): the set-point, or the
    /// mission's guide point.
    pub fn reference_at(&self, t: f64, x: &[f64]) -> Point {
        self.reference(t, x).0
    }

    /// The reference (position and heading) the controller flies to at (t, x), and the
    /// guide point's velocity (feed-forward, world axes, m/s) and rate ṡ on a mission.
    fn reference(&self, t: f64, x: &[f64]) -> (Point, Vector3<f64>, f64) {
        if let (Some(path), Some(j)) = (&self.path, self.layout.guide) {
            let (r, tangent) = path.at(x[j]);
            let d = distance(&r, &[x[POSITION], x[POSITION + 1], x[POSITION + 2]]);
            let m = &self.p.mission;
            let rate = guide_rate(path, x[j], d, m.speed, m.radius);
            let ff = Vector3::from(tangent) * rate;
            let point = Point {
                x: r[0],
                y: r[1],
                z: r[2],
                yaw: m.yaw,
            };
            return (point, ff, rate);
        }
        let u = self.inputs;
        let mut sp = Point {
            x: u[0],
            y: u[1],
            z: u[2],
            yaw: u[3],
        };
        let c = &self.p.control;
        if t >= c.step_time {
            sp.x += c.step.x;
            sp.y += c.step.y;
            sp.z += c.step.z;
            sp.yaw += c.step.yaw;
        }
        (sp, Vector3::zeros(), 0.0)
    }

    /// Collective thrust T (N) and body torques τ (N·m) the controller asks for at (t, x), with
    /// the controller's state rates written into `dx` (state layout) and the reference.
    fn control(
        &self,
        t: f64,
        x: &[f64],
        rm: &Matrix3<f64>,
        dx: &mut [f64],
    ) -> (f64, Vector3<f64>, Point) {
        let p = &self.p;
        let f = &p.frame;
        let c = &p.control.cascade;
        let m = f.mass;
        let g = self.g;
        let w = vec3(x, BODY_RATES);
        let pos = vec3(x, POSITION);
        let vel = rm * vec3(x, BODY_VELOCITY);
        let j = Vector3::new(f.inertia_xx, f.inertia_yy, f.inertia_zz);
        let (sp, ff, guide_rate) = self.reference(t, x);
        if let Some(k) = self.layout.guide {
            dx[k] = guide_rate;
        }
        let target = Vector3::new(sp.x, sp.y, sp.z);
        match p.control.mode {
            ControlMode::Linearized => {
                let l = &p.control.linearized;
                let (roll, pitch, yaw) = euler_angles(rm);
                let e = target - pos;
                let de = ff - vel;
                let tilt = (roll.cos() * pitch.cos()).max(MIN_TILT_COSINE);
                let thrust = m * (g + l.altitude_kp * e.z + l.altitude_kd * de.z) / tilt;
                let ax = l.position_kp * e.x + l.position_kd * de.x;
                let ay = l.position_kp * e.y + l.position_kd * de.y;
                let (s, co) = crate::trig::sin_cos(yaw);
                let lim = c.max_tilt;
                let gg = g.max(1e-9);
                let pitch_ref = ((ax * co + ay * s) / gg).clamp(-lim, lim);
                let roll_ref = ((ax * s - ay * co) / gg).clamp(-lim, lim);
                let torque = Vector3::new(
                    j.x * (l.attitude_kp * (roll_ref - roll) - l.attitude_kd * w.x),
                    j.y * (l.attitude_kp * (pitch_ref - pitch) - l.attitude_kd * w.y),
                    j.z * (l.yaw_kp * wrap(sp.yaw - yaw) - l.yaw_kd * w.z),
                );
                (thrust.max(0.0), torque, sp)
            }
            ControlMode::Cascaded | ControlMode::Manual => {
                let manual = p.control.mode == ControlMode::Manual;
                let (thrust, rd, yaw_rate_ref) = if manual {
                    let u = self.inputs;
                    let (_, _, yaw) = euler_angles(rm);
                    let rd = UnitQuaternion::from_euler_angles(u[1], u[2], yaw)
                        .to_rotation_matrix()
                        .into_inner();
                    (u[0] * m * g, rd, Some(u[3]))
                } else {
                    // Position → velocity.
                    let e = target - pos;
                    let mut v_ref =
                        ff + Vector3::new(c.position_kp * e.x, c.position_kp * e.y, 0.0);
                    let horizontal = v_ref.xy().norm();
                    if horizontal > c.max_speed {
                        v_ref.x *= c.max_speed / horizontal;
                        v_ref.y *= c.max_speed / horizontal;
                    }
                    v_ref.z = (ff.z + c.altitude_kp * e.z).clamp(-c.max_climb, c.max_climb);
                    // Velocity → acceleration (PI, the integral limited).
                    let ev = v_ref - vel;
                    let k = self
                        .layout
                        .velocity_integral
                        .expect("the cascade has its integrals");
                    let kp = Vector3::new(c.velocity_kp, c.velocity_kp, c.climb_kp);
                    let ki = Vector3::new(c.velocity_ki, c.velocity_ki, c.climb_ki);
                    let a_ref = pi(x, dx, k, (&kp, &ki), &ev, c.velocity_integral_limit);
                    // Acceleration → thrust vector, its tilt limited.
                    let mut force = m * (a_ref + Vector3::new(0.0, 0.0, g));
                    force.z = force.z.max(0.1 * m * g);
                    let horizontal = force.xy().norm();
                    let most = force.z * self.max_tilt_tan;
                    if horizontal > most {
                        force.x *= most / horizontal;
                        force.y *= most / horizontal;
                    }
                    let b3 = rm.column(2).into_owned();
                    let b3d = force.normalize();
                    let b1c = Vector3::new(sp.yaw.cos(), sp.yaw.sin(), 0.0);
                    let b2d = b3d.cross(&b1c).normalize();
                    let b1d = b2d.cross(&b3d);
                    let rd = Matrix3::from_columns(&[b1d, b2d, b3d]);
                    (force.dot(&b3).max(0.0), rd, None)
                };
                // Attitude → rates: e_R = ½ vee(R_dᵀ R − Rᵀ R_d) (Lee et al. 2010).
                let er = rd.transpose() * rm - rm.transpose() * rd;
                let e_r = 0.5 * Vector3::new(er[(2, 1)], er[(0, 2)], er[(1, 0)]);
                let mut w_ref = Vector3::new(
                    (-c.attitude_kp * e_r.x).clamp(-c.max_rate, c.max_rate),
                    (-c.attitude_kp * e_r.y).clamp(-c.max_rate, c.max_rate),
                    (-c.yaw_kp * e_r.z).clamp(-c.max_yaw_rate, c.max_yaw_rate),
                );
                if let Some(rate) = yaw_rate_ref {
                    w_ref.z = rate;
                }
                // Rates → angular acceleration (PI), then torque τ = J α + ω × J ω.
                let ew = w_ref - w;
                let k = self
                    .layout
                    .rate_integral
                    .expect("the cascade has its integrals");
                let kp = Vector3::new(c.rate_kp, c.rate_kp, c.yaw_rate_kp);
                let ki = Vector3::new(c.rate_ki, c.rate_ki, c.yaw_rate_ki);
                let alpha = pi(x, dx, k, (&kp, &ki), &ew, c.rate_integral_limit);
                let jw = j.component_mul(&w);
                let torque = j.component_mul(&alpha) + w.cross(&jw);
                (thrust, torque, sp)
            }
        }
    }

    /// Commanded rotor speeds for thrust T and torques τ: the mixer's inverse, each ω² held to
    /// [ω_min², ω_max²], rad/s.
    pub fn mix(&self, thrust: f64, torque: &Vector3<f64>, out: &mut [f64]) {
        let r = &self.p.rotors;
        let u = [thrust, torque.x, torque.y, torque.z];
        for (o, row) in out.iter_mut().zip(&self.mix) {
            let w2: f64 = row.iter().zip(&u).map(|(a, b)| a * b).sum();
            *o = w2
                .clamp(r.speed_min * r.speed_min, r.speed_max * r.speed_max)
                .sqrt();
        }
    }

    /// ẋ (state layout, or tangent layout when `tangent`) and the loads at (t, x).
    pub(crate) fn evaluate(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
        tangent: bool,
    ) -> Result<Loads, SystemError> {
        let n = self.rotors.len();
        let r = Self::attitude(x);
        let rm = r.to_rotation_matrix().into_inner();
        let mut dx = [0.0; MAX_STATE];
        let dx = &mut dx[..self.layout.n];
        let (thrust_cmd, torque_cmd, reference) = self.control(t, x, &rm, dx);
        let mut cmd = [0.0; 8];
        self.mix(thrust_cmd, &torque_cmd, &mut cmd[..n]);

        let p = &self.p;
        let rp = &p.rotors;
        let w_body = vec3(x, BODY_RATES);
        let v_body = vec3(x, BODY_VELOCITY);
        let mut wind = p.wind.at(t);
        if let Some(k) = self.layout.turbulence {
            let w = &p.wind;
            for axis in 0..3 {
                wind[axis] += x[k + axis];
                dx[k + axis] = super::turbulence::rate(
                    x[k + axis],
                    w.turbulence,
                    w.turbulence_time,
                    w.seed,
                    t,
                    axis as u64,
                );
            }
        }
        let v_air = v_body - rm.transpose() * Vector3::from(wind);
        // The wrench on the airframe about its centre of mass, body axes: force and moment.
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        let mut thrust_total = 0.0;
        for (i, rotor) in self.rotors.iter().enumerate() {
            let speed = x[MOTORS + i];
            let thrust = rp.thrust * speed * speed.abs();
            // Rotor drag: against the hub's in-plane air velocity, growing with the rotor speed.
            let v_hub = v_air + w_body.cross(&rotor.hub);
            let h = -rp.drag * speed.abs();
            // Induced inflow: axial air through the rotor (a climb) lowers its thrust.
            let axial = -rp.inflow * speed.abs() * v_hub.z;
            let f = Vector3::new(h * v_hub.x, h * v_hub.y, thrust + axial);
            thrust_total += f.z;
            force += f;
            moment += rotor.hub.cross(&f);
            // The motor's reaction to the rotor's drag torque turns the airframe against the spin.
            moment.z -= rotor.spin * rp.torque * speed * speed.abs();
            dx[MOTORS + i] = (cmd[i] - speed) / rp.time_constant;
        }
        let d = &p.drag;
        force -= Vector3::new(d.x * v_air.x, d.y * v_air.y, d.z * v_air.z);
        moment -= Vector3::new(d.roll * w_body.x, d.pitch * w_body.y, d.yaw * w_body.z);
        let ground_force = if p.ground.enabled {
            self.ground(x, &rm, &w_body, &v_body, &mut force, &mut moment)
        } else {
            0.0
        };
        force += rm.transpose() * Vector3::new(0.0, 0.0, -self.g * p.frame.mass);
        let accel = self.newton_euler(&w_body, &v_body, &force, &moment);
        if !accel.iter().all(|a| a.is_finite()) {
            return Err(SystemError(format!(
                "non-finite airframe acceleration at t = {t} s (force {force:?} N, moment {moment:?} N·m)"
            )));
        }

        let (q, v) = x[..MOTORS].split_at(ATTITUDE + 4);
        // The tangent layout has 6 configuration components, the state layout 7.
        let (nq, off) = if tangent { (6, 1) } else { (7, 0) };
        if tangent {
            out[..6].copy_from_slice(v);
        } else {
            self.tree.configuration_rate(q, v, &mut out[..7]);
        }
        out[nq..nq + 6].copy_from_slice(&accel);
        let n = self.layout.n;
        out[MOTORS - off..n - off].copy_from_slice(&dx[MOTORS..n]);
        let pos = [x[POSITION], x[POSITION + 1], x[POSITION + 2]];
        Ok(Loads {
            thrust: thrust_total,
            tracking_error: distance(&pos, &[reference.x, reference.y, reference.z]),
            reference,
            wind,
            ground_force,
        })
    }

    /// The free joint's accelerations [ω̇; v̇] (body axes) under the wrench (`force`, `moment`
    /// about the centre of mass, body axes, gravity included): Newton–Euler for one body,
    /// m (v̇ + ω × v) = F and J ω̇ + ω × J ω = τ, the rates of the engine's free-joint velocity
    /// components. For one body this is what the engine's articulated-body recursion reduces to
    /// (a test checks the two agree); written out, it costs a fraction of the recursion.
    fn newton_euler(
        &self,
        w: &Vector3<f64>,
        v: &Vector3<f64>,
        force: &Vector3<f64>,
        moment: &Vector3<f64>,
    ) -> [f64; 6] {
        let f = &self.p.frame;
        let j = Vector3::new(f.inertia_xx, f.inertia_yy, f.inertia_zz);
        let jw = j.component_mul(w);
        let w_dot = (moment - w.cross(&jw)).component_div(&j);
        let v_dot = force / f.mass - w.cross(v);
        [w_dot.x, w_dot.y, w_dot.z, v_dot.x, v_dot.y, v_dot.z]
    }

    /// The engine's forward dynamics of the airframe under the same wrench, for the test that
    /// [`Quadrotor::newton_euler`] is what the engine computes.
    #[cfg(test)]
    pub(crate) fn engine_accelerations(
        &mut self,
        x: &[f64],
        force_without_gravity: &Vector3<f64>,
        moment: &Vector3<f64>,
    ) -> ([f64; 6], [f64; 6]) {
        let (q, v) = x[..MOTORS].split_at(ATTITUDE + 4);
        self.data.clear_external();
        self.data.add_body_wrench(
            self.body,
            crate::spatial::ForceVec::new(*moment, *force_without_gravity),
        );
        crate::multibody::forward_dynamics(&self.tree, &mut self.data, q, v, &[0.0; 6]).unwrap();
        let mut engine = [0.0; 6];
        engine.copy_from_slice(&self.data.qdd);
        let rm = Self::attitude(x).to_rotation_matrix().into_inner();
        let gravity = rm.transpose() * Vector3::new(0.0, 0.0, -self.g * self.p.frame.mass);
        let mine = self.newton_euler(
            &vec3(x, BODY_RATES),
            &vec3(x, BODY_VELOCITY),
            &(force_without_gravity + gravity),
            moment,
        );
        (engine, mine)
    }

    /// Adds the ground's forces on the feet to the body wrench (`force`, `moment` about the
    /// centre of mass, body axes); returns the total normal force, N.
    fn ground(
        &self,
        x: &[f64],
        rm: &Matrix3<f64>,
        w_body: &Vector3<f64>,
        v_body: &Vector3<f64>,
        force: &mut Vector3<f64>,
        moment: &mut Vector3<f64>,
    ) -> f64 {
        let gp = &self.p.ground;
        let leg = self.p.frame.leg;
        let pos = vec3(x, POSITION);
        let mut total = 0.0;
        for rotor in &self.rotors {
            let foot = rotor.hub - Vector3::new(0.0, 0.0, leg);
            let z = pos.z + (rm * foot).z;
            if z >= 0.0 {
                continue;
            }
            let v = rm * (v_body + w_body.cross(&foot));
            let normal = (-gp.stiffness * z - gp.damping * v.z).max(0.0);
            let slip = (v.x * v.x + v.y * v.y + FRICTION_SLIP * FRICTION_SLIP).sqrt();
            let friction = gp.friction * normal / slip;
            let world = Vector3::new(-friction * v.x, -friction * v.y, normal);
            let f = rm.transpose() * world;
            *force += f;
            *moment += foot.cross(&f);
            total += normal;
        }
        total
    }

    /// Linear momentum m v (world axes, kg·m/s) and angular momentum about the world origin
    /// (kg·m²/s) at x.
    pub fn momentum(&mut self, x: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        let (q, v) = x[..MOTORS].split_at(ATTITUDE + 4);
        crate::multibody::forward_kinematics(&self.tree, &mut self.data, q, v);
        crate::multibody::total_momentum(&self.tree, &self.data)
    }
}

/// The hubs on a circle of radius `frame.arm`, rotor 1 at `first_azimuth`, spins alternating.
pub fn rotor_geometry(p: &QuadrotorParams) -> Vec<RotorGeometry> {
    let r = &p.rotors;
    let n = r.count;
    (0..n)
        .map(|i| {
            let az = r.first_azimuth + 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            let first = if r.first_clockwise { -1.0 } else { 1.0 };
            RotorGeometry {
                hub: Vector3::new(p.frame.arm * az.cos(), p.frame.arm * az.sin(), 0.0),
                spin: if i % 2 == 0 { first } else { -first },
            }
        })
        .collect()
}

/// The mixer B: [T, τx, τy, τz] = B · [ω₁², …, ωₙ²], one column per rotor
/// [k_η, k_η y_i, −k_η x_i, −s_i k_m].
pub fn mixer(rotors: &[RotorGeometry], thrust: f64, torque: f64) -> DMatrix<f64> {
    DMatrix::from_fn(4, rotors.len(), |row, i| {
        let r = &rotors[i];
        match row {
            0 => thrust,
            1 => thrust * r.hub.y,
            2 => -thrust * r.hub.x,
            _ => -r.spin * torque,
        }
    })
}

/// Rows of B⁺ = Bᵀ (B Bᵀ)⁻¹ (B⁻¹ for a quad), one per rotor.
fn mixer_inverse(rotors: &[RotorGeometry], thrust: f64, torque: f64) -> Vec<[f64; 4]> {
    let b = mixer(rotors, thrust, torque);
    let bbt = &b * b.transpose();
    // B Bᵀ is invertible for every layout with k_η > 0, k_m > 0 and a nonzero arm; with k_m = 0
    // yaw cannot be commanded and its column of the inverse is zero.
    let inv = bbt.clone().try_inverse().unwrap_or_else(|| {
        let mut d = DMatrix::zeros(4, 4);
        for k in 0..4 {
            if bbt[(k, k)] > 0.0 {
                d[(k, k)] = 1.0 / bbt[(k, k)];
            }
        }
        d
    });
    let pinv = b.transpose() * inv;
    (0..rotors.len())
        .map(|i| [pinv[(i, 0)], pinv[(i, 1)], pinv[(i, 2)], pinv[(i, 3)]])
        .collect()
}

/// The output k_p ⊙ e + clamp(k_i ⊙ I, ±limit) of a three-axis PI loop with its integrals at
/// `x[k..k+3]` (their rates into `dx`, see [`integral_term`]).
fn pi(
    x: &[f64],
    dx: &mut [f64],
    k: usize,
    (kp, ki): (&Vector3<f64>, &Vector3<f64>),
    e: &Vector3<f64>,
    limit: f64,
) -> Vector3<f64> {
    kp.component_mul(e) + integral_term(x, dx, k, ki, e, limit)
}

/// Integral term clamp(k_i ⊙ I, ±limit) of a PI loop with its integrals at `x[k..k+3]`, writing
/// İ = e into `dx`, except where the term is at its limit and e would push it further
/// (conditional integration).
fn integral_term(
    x: &[f64],
    dx: &mut [f64],
    k: usize,
    ki: &Vector3<f64>,
    e: &Vector3<f64>,
    limit: f64,
) -> Vector3<f64> {
    let mut term = Vector3::zeros();
    for a in 0..3 {
        let raw = ki[a] * x[k + a];
        term[a] = raw.clamp(-limit, limit);
        let winding = (raw >= limit && e[a] > 0.0) || (raw <= -limit && e[a] < 0.0);
        dx[k + a] = if winding || ki[a] == 0.0 { 0.0 } else { e[a] };
    }
    term
}

/// Z-Y-X Euler angles (roll φ, pitch θ, yaw ψ) of the rotation body → world `r`, rad.
pub fn euler_angles(r: &Matrix3<f64>) -> (f64, f64, f64) {
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let pitch = -r[(2, 0)].clamp(-1.0, 1.0).asin();
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    (roll, pitch, yaw)
}

/// The angle a wrapped into (−π, π], rad.
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w == -PI { PI } else { w }
}

fn vec3(x: &[f64], i: usize) -> Vector3<f64> {
    Vector3::new(x[i], x[i + 1], x[i + 2])
}

impl System for Quadrotor {
    fn state_len(&self) -> usize {
        self.layout.n
    }

    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        self.evaluate(t, x, dxdt, false).map(|_| ())
    }

    fn project(&self, x: &mut [f64]) {
        self.tree.normalize_configuration(&mut x[..ATTITUDE + 4]);
    }

    fn tangent_len(&self) -> usize {
        self.layout.n - 1
    }

    fn retract(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        self.tree
            .integrate_configuration(&x[..7], &dx[..6], 1.0, &mut out[..7]);
        for i in 7..self.layout.n {
            out[i] = x[i] + dx[i - 1];
        }
    }

    fn local_difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        self.tree
            .difference_configuration(&x0[..7], &x1[..7], &mut out[..6]);
        for i in 7..self.layout.n {
            out[i - 1] = x1[i] - x0[i];
        }
    }

    fn tangent_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), SystemError> {
        self.evaluate(t, x, out, true).map(|_| ())
    }

    fn state_name(&self, i: usize) -> String {
        const PLANT: [&str; MOTORS] = [
            "x",
            "y",
            "z",
            "qw",
            "qx",
            "qy",
            "qz",
            "roll_rate",
            "pitch_rate",
            "yaw_rate",
            "u",
            "v",
            "w",
        ];
        if i < MOTORS {
            return PLANT[i].into();
        }
        if i < MOTORS + self.rotors.len() {
            return format!("rotor_{}_speed", i - MOTORS + 1);
        }
        controller_state_name(&self.layout, i).unwrap_or_else(|| format!("x{i}"))
    }

    fn tangent_name(&self, i: usize) -> String {
        const PLANT: [&str; 12] = [
            "roll",
            "pitch",
            "yaw",
            "x_body",
            "y_body",
            "z_body",
            "roll_rate",
            "pitch_rate",
            "yaw_rate",
            "u",
            "v",
            "w",
        ];
        if i < 12 {
            return PLANT[i].into();
        }
        self.state_name(i + 1)
    }
}

/// The name of controller state i, if it is one.
fn controller_state_name(l: &Layout, i: usize) -> Option<String> {
    let axis = ["x", "y", "z"];
    if let Some(k) = l.velocity_integral.filter(|&k| (k..k + 3).contains(&i)) {
        return Some(format!("velocity_integral_{}", axis[i - k]));
    }
    if let Some(k) = l.rate_integral.filter(|&k| (k..k + 3).contains(&i)) {
        return Some(format!("rate_integral_{}", ["roll", "pitch", "yaw"][i - k]));
    }
    if let Some(k) = l.turbulence.filter(|&k| (k..k + 3).contains(&i)) {
        return Some(format!("turbulence_{}", axis[i - k]));
    }
    (l.guide == Some(i)).then(|| "mission_guide".to_string())
}
