//! The multirotor in 3D: the ground with a 1 m grid, the airframe with its arms, legs and a nose
//! marker, each rotor as a disc coloured by its spin (orange clockwise, blue counterclockwise
//! seen from above) with a blade turning in its true direction at 1/200 of its speed, the trail
//! of the last seconds, the mission's path and waypoints, and the point the controller flies to.

use crate::render::{Instance, Shape};
use glam::{DQuat, DVec3, Vec3};
use rotorlab::models::quadrotor::{ATTITUDE, MOTORS, POSITION, Quadrotor};
use std::collections::VecDeque;
use std::f64::consts::TAU;

/// Rotor blades turn on screen at this fraction of their speed.
pub const DISPLAY_SPEED: f64 = 0.005;
/// Simulated time between two trail points, s.
const TRAIL_EVERY: f64 = 0.05;
/// Trail points kept (the last 20 s).
const TRAIL_LEN: usize = 400;

const FRAME: [f32; 3] = [0.75, 0.77, 0.80];
const NOSE: [f32; 3] = [0.90, 0.20, 0.15];
const CLOCKWISE: [f32; 3] = [0.95, 0.55, 0.15];
const COUNTERCLOCKWISE: [f32; 3] = [0.25, 0.55, 0.95];
const GROUND: [f32; 3] = [0.16, 0.19, 0.17];
const GRID: [f32; 3] = [0.24, 0.28, 0.25];
const TRAIL: [f32; 3] = [0.55, 0.80, 0.55];
const WAYPOINT: [f32; 3] = [0.95, 0.85, 0.30];
const PATH: [f32; 3] = [0.60, 0.55, 0.30];
const TARGET: [f32; 3] = [1.0, 1.0, 1.0];

/// Scene state between frames: the blades' display angles, the trail and the last time drawn.
#[derive(Default)]
pub struct QuadrotorScene {
    angles: Vec<f64>,
    trail: VecDeque<DVec3>,
    last_time: Option<f64>,
    last_trail: f64,
}

fn instance(shape: Shape, rot: DQuat, center: DVec3, size: DVec3, color: [f32; 3]) -> Instance {
    Instance::placed(shape, rot, center, size, color)
}

fn rod(a: DVec3, b: DVec3, radius: f64, color: [f32; 3]) -> Instance {
    Instance::rod(a, b, radius, color)
}

/// The attitude body → world at state x.
fn attitude(x: &[f64]) -> DQuat {
    DQuat::from_xyzw(
        x[ATTITUDE + 1],
        x[ATTITUDE + 2],
        x[ATTITUDE + 3],
        x[ATTITUDE],
    )
    .normalize()
}

/// What the camera frames: centre and radius, m. A mission is framed whole (its start and
/// waypoints, down to the ground); without one the view frames the vehicle and its set-point,
/// and [`follows`] says the camera should follow the vehicle.
pub fn framing(quad: &Quadrotor) -> (Vec3, f32) {
    let p = quad.params();
    let mut points = vec![
        [p.initial.x, p.initial.y, p.initial.z],
        [p.control.target.x, p.control.target.y, p.control.target.z],
    ];
    points.extend(p.mission.waypoints.iter().copied());
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for q in &points {
        let v = DVec3::from_array(*q);
        lo = lo.min(v);
        hi = hi.max(v);
    }
    let span = p.frame.arm + p.rotors.radius;
    if follows(quad) {
        let c = DVec3::from_array(points[0]);
        return (c.as_vec3(), (6.0 * span) as f32);
    }
    lo.z = 0.0;
    let center = 0.5 * (lo + hi);
    let radius = (0.5 * (hi - lo).length() + 3.0 * span).max(6.0 * span);
    (center.as_vec3(), radius as f32)
}

/// Whether the camera follows the vehicle (when it flies no mission).
pub fn follows(quad: &Quadrotor) -> bool {
    quad.path().is_none()
}

impl QuadrotorScene {
    /// Forgets the blade angles and the trail (after a reset or a new preset).
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// The solids of `quad` at state `x`, time `t` (s).
    pub fn instances(&mut self, quad: &Quadrotor, t: f64, x: &[f64], out: &mut Vec<Instance>) {
        let rotors = quad.rotors();
        let p = quad.params();
        if self.angles.len() != rotors.len() || self.last_time.is_some_and(|t0| t < t0) {
            self.reset();
            self.angles = vec![0.0; rotors.len()];
        }
        let dt = self.last_time.map_or(0.0, |t0| (t - t0).clamp(0.0, 0.2));
        self.last_time = Some(t);
        for (k, r) in rotors.iter().enumerate() {
            let a = self.angles[k] + r.spin * DISPLAY_SPEED * x[MOTORS + k] * dt;
            self.angles[k] = a.rem_euclid(TAU);
        }
        let center = DVec3::new(x[POSITION], x[POSITION + 1], x[POSITION + 2]);
        if self.trail.is_empty() || t - self.last_trail >= TRAIL_EVERY {
            self.trail.push_back(center);
            self.last_trail = t;
            if self.trail.len() > TRAIL_LEN {
                self.trail.pop_front();
            }
        }
        let span = p.frame.arm + p.rotors.radius;
        self.ground(quad, span, out);
        // The path and its waypoints, and the point the controller flies to.
        let dot = 0.25 * span;
        if let Some(path) = quad.path() {
            let mut corners = vec![DVec3::new(p.initial.x, p.initial.y, p.initial.z)];
            corners.extend(p.mission.waypoints.iter().map(|w| DVec3::from_array(*w)));
            for w in corners.windows(2) {
                out.push(rod(w[0], w[1], 0.03 * span, PATH));
            }
            for w in &corners[1..] {
                out.push(instance(
                    Shape::Cube,
                    DQuat::IDENTITY,
                    *w,
                    DVec3::splat(dot),
                    WAYPOINT,
                ));
            }
            debug_assert_eq!(path.waypoint_count(), corners.len() - 1);
        }
        let r = quad.reference_at(t, x);
        let target = DVec3::new(r.x, r.y, r.z);
        out.push(instance(
            Shape::Cube,
            DQuat::from_rotation_z(r.yaw),
            target,
            DVec3::splat(0.6 * dot),
            TARGET,
        ));
        out.push(rod(target, DVec3::new(r.x, r.y, 0.0), 0.01 * span, PATH));
        for q in &self.trail {
            out.push(instance(
                Shape::Cube,
                DQuat::IDENTITY,
                *q,
                DVec3::splat(0.12 * span),
                TRAIL,
            ));
        }
        // The airframe.
        let rot = attitude(x);
        let at = |v: DVec3| center + rot * v;
        let arm = p.frame.arm;
        out.push(instance(
            Shape::Cube,
            rot,
            center,
            DVec3::new(0.45 * arm, 0.45 * arm, 0.2 * arm),
            FRAME,
        ));
        out.push(instance(
            Shape::Cube,
            rot,
            at(DVec3::new(0.3 * arm, 0.0, 0.05 * arm)),
            DVec3::new(0.15 * arm, 0.1 * arm, 0.1 * arm),
            NOSE,
        ));
        let leg = p.frame.leg;
        let radius = p.rotors.radius;
        for (k, rotor) in rotors.iter().enumerate() {
            let hub = DVec3::new(rotor.hub.x, rotor.hub.y, rotor.hub.z);
            out.push(rod(center, at(hub), 0.05 * arm, FRAME));
            out.push(rod(
                at(hub),
                at(hub - DVec3::new(0.0, 0.0, leg)),
                0.03 * arm,
                FRAME,
            ));
            let color = if rotor.spin < 0.0 {
                CLOCKWISE
            } else {
                COUNTERCLOCKWISE
            };
            let disc = hub + DVec3::new(0.0, 0.0, 0.12 * arm);
            out.push(instance(
                Shape::Cylinder,
                rot,
                at(disc),
                DVec3::new(2.0 * radius, 2.0 * radius, 0.02 * arm),
                color,
            ));
            out.push(instance(
                Shape::Cube,
                rot * DQuat::from_rotation_z(self.angles[k]),
                at(disc + DVec3::new(0.0, 0.0, 0.02 * arm)),
                DVec3::new(2.0 * radius, 0.15 * radius, 0.02 * arm),
                FRAME,
            ));
        }
    }

    /// The ground z = 0 and a 1 m grid over the framed area.
    fn ground(&self, quad: &Quadrotor, span: f64, out: &mut Vec<Instance>) {
        let (c, radius) = framing(quad);
        let half = (radius as f64 * 1.2).max(1.0).ceil();
        let (cx, cy) = (c.x.round() as f64, c.y.round() as f64);
        out.push(instance(
            Shape::Cube,
            DQuat::IDENTITY,
            DVec3::new(cx, cy, -0.005),
            DVec3::new(2.0 * half, 2.0 * half, 0.01),
            GROUND,
        ));
        let step = if half > 4.0 { 1.0 } else { 0.5 };
        let n = (half / step) as i64;
        let width = (0.02 * span).max(0.004);
        for i in -n..=n {
            let o = i as f64 * step;
            out.push(instance(
                Shape::Cube,
                DQuat::IDENTITY,
                DVec3::new(cx + o, cy, 0.0005),
                DVec3::new(width, 2.0 * half, 0.001),
                GRID,
            ));
            out.push(instance(
                Shape::Cube,
                DQuat::IDENTITY,
                DVec3::new(cx, cy + o, 0.0005),
                DVec3::new(2.0 * half, width, 0.001),
                GRID,
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotorlab::scenario::Scenario;

    #[test]
    fn the_quad_draws_and_each_blade_turns_in_its_rotors_direction() {
        let s = Scenario::preset("quad-hover").unwrap();
        let quad = Quadrotor::new(&s).unwrap();
        let x = quad.initial_state();
        let mut scene = QuadrotorScene::default();
        let mut out = Vec::new();
        scene.instances(&quad, 0.0, &x, &mut out);
        assert!(out.len() > 20);
        scene.instances(&quad, 0.01, &x, &mut out);
        for (k, r) in quad.rotors().iter().enumerate() {
            let turned = DISPLAY_SPEED * x[MOTORS + k] * 0.01;
            let expect = (r.spin * turned).rem_euclid(TAU);
            assert!((scene.angles[k] - expect).abs() < 1e-12, "rotor {}", k + 1);
        }
        // Rotor 1 turns clockwise seen from above: its angle about +z decreases.
        assert!(scene.angles[0] > std::f64::consts::PI);
    }

    #[test]
    fn a_mission_is_framed_whole() {
        let s = Scenario::preset("quad-square").unwrap();
        let quad = Quadrotor::new(&s).unwrap();
        let (c, r) = framing(&quad);
        for w in &quad.params().mission.waypoints {
            let d = (DVec3::from_array(*w) - c.as_dvec3()).length();
            assert!(d <= r as f64, "{w:?} outside the frame");
        }
    }
}
