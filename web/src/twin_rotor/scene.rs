//! The twin-rotor rig in 3D: base and column, the beam on its two-axis pivot, both rotors
//! spinning (drawn at 1/20 of their speed, so that the eye can follow them, in their true
//! direction), their shields, the counterweight, and a faint rod along the pitch and yaw
//! set-point.

use crate::render::{Instance, Shape};
use glam::{DQuat, DVec3};
use rotorlab::models::twin_rotor::{MAIN_SPEED, PITCH, TAIL_SPEED, TwinRotor, YAW};
use std::f64::consts::TAU;

/// Height of the pivot above the world origin (the camera's target), m; the base sits at
/// `PIVOT_HEIGHT − COLUMN` so that the rig is centred on the view.
const PIVOT_HEIGHT: f64 = 0.2;
/// Height of the column from the base to the pivot, m.
const COLUMN: f64 = 0.45;
/// Rotor blades turn on screen at this fraction of their speed.
pub const DISPLAY_SPEED: f64 = 0.05;
/// Radius the camera frames, m.
pub const SCENE_RADIUS: f32 = 0.42;

const BEAM: [f32; 3] = [0.70, 0.72, 0.75];
const MAIN: [f32; 3] = [0.85, 0.18, 0.15];
const TAIL: [f32; 3] = [0.15, 0.45, 0.85];
const SHIELD: [f32; 3] = [0.35, 0.37, 0.40];
const WEIGHT: [f32; 3] = [0.25, 0.25, 0.28];
const BASE: [f32; 3] = [0.30, 0.31, 0.33];
const TARGET: [f32; 3] = [0.95, 0.85, 0.30];

/// Scene state between frames: the blades' display angles and the time they were drawn at.
#[derive(Default)]
pub struct TwinRotorScene {
    main_angle: f64,
    tail_angle: f64,
    last_time: Option<f64>,
}

/// Beam attitude world ← body: yaw αh about world z, then pitch αv raising body +x.
fn attitude(pitch: f64, yaw: f64) -> DQuat {
    DQuat::from_rotation_z(yaw) * DQuat::from_rotation_y(-pitch)
}

fn instance(shape: Shape, rot: DQuat, center: DVec3, size: DVec3, color: [f32; 3]) -> Instance {
    Instance::placed(shape, rot, center, size, color)
}

fn rod(a: DVec3, b: DVec3, radius: f64, color: [f32; 3]) -> Instance {
    Instance::rod(a, b, radius, color)
}

/// A ring of `n` small boxes of radius `r` about `axis` through `center` (a shield).
fn ring(center: DVec3, rot: DQuat, axis_is_y: bool, r: f64, out: &mut Vec<Instance>) {
    let n = 16;
    for k in 0..n {
        let a = TAU * k as f64 / n as f64;
        let (s, c) = a.sin_cos();
        let local = if axis_is_y {
            DVec3::new(r * c, 0.0, r * s)
        } else {
            DVec3::new(r * c, r * s, 0.0)
        };
        let spin = if axis_is_y {
            DQuat::from_rotation_y(-a)
        } else {
            DQuat::from_rotation_z(a)
        };
        out.push(instance(
            Shape::Cube,
            rot * spin,
            center + rot * local,
            DVec3::new(0.012, TAU * r / n as f64, 0.02),
            SHIELD,
        ));
    }
}

impl TwinRotorScene {
    /// Forgets the blade angles (after a reset or a new preset).
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// The solids of `trms` at state `x`, time `t` (s).
    pub fn instances(&mut self, trms: &TwinRotor, t: f64, x: &[f64], out: &mut Vec<Instance>) {
        let dt = self.last_time.map_or(0.0, |t0| (t - t0).clamp(0.0, 0.2));
        self.last_time = Some(t);
        self.main_angle = (self.main_angle + DISPLAY_SPEED * x[MAIN_SPEED] * dt).rem_euclid(TAU);
        self.tail_angle = (self.tail_angle + DISPLAY_SPEED * x[TAIL_SPEED] * dt).rem_euclid(TAU);
        let p = trms.params();
        let b = &p.beam;
        let pivot = DVec3::new(0.0, 0.0, PIVOT_HEIGHT);
        let q = attitude(x[PITCH], x[YAW]);
        let at = |v: DVec3| pivot + q * v;
        // Base plate and column.
        let floor = DVec3::new(0.0, 0.0, PIVOT_HEIGHT - COLUMN);
        out.push(instance(
            Shape::Cube,
            DQuat::IDENTITY,
            floor + DVec3::new(0.0, 0.0, 0.01),
            DVec3::new(0.35, 0.35, 0.02),
            BASE,
        ));
        out.push(rod(floor, pivot - DVec3::new(0.0, 0.0, 0.03), 0.015, BASE));
        out.push(instance(Shape::Cube, q, pivot, DVec3::splat(0.05), BASE));
        // Beam: main arm along +x, tail arm along −x.
        let main = DVec3::new(b.main_arm, 0.0, 0.0);
        let tail = DVec3::new(-b.tail_arm, 0.0, 0.0);
        out.push(rod(at(DVec3::ZERO), at(main), 0.007, BEAM));
        out.push(rod(at(DVec3::ZERO), at(tail), 0.007, BEAM));
        // Counterweight rod along −z of the beam, weight at l_cb.
        out.push(rod(
            at(DVec3::ZERO),
            at(DVec3::new(0.0, 0.0, -b.counterweight_rod)),
            0.004,
            BEAM,
        ));
        out.push(instance(
            Shape::Cylinder,
            q,
            at(DVec3::new(0.0, 0.0, -b.counterweight_arm)),
            DVec3::new(0.05, 0.05, 0.04),
            WEIGHT,
        ));
        // Main rotor: motor, blades spinning about the beam normal, shield.
        out.push(instance(Shape::Cube, q, at(main), DVec3::splat(0.04), MAIN));
        let r_main = 0.9 * b.main_shield_radius;
        out.push(instance(
            Shape::Cube,
            q * DQuat::from_rotation_z(self.main_angle),
            at(main + DVec3::new(0.0, 0.0, 0.03)),
            DVec3::new(2.0 * r_main, 0.025, 0.004),
            MAIN,
        ));
        ring(
            at(main + DVec3::new(0.0, 0.0, 0.03)),
            q,
            false,
            b.main_shield_radius,
            out,
        );
        // Tail rotor: blades spinning about the pitch axis (thrust along it), shield.
        out.push(instance(
            Shape::Cube,
            q,
            at(tail),
            DVec3::splat(0.035),
            TAIL,
        ));
        let hub = tail + DVec3::new(0.0, -0.03, 0.0);
        let r_tail = 0.9 * b.tail_shield_radius;
        out.push(instance(
            Shape::Cube,
            q * DQuat::from_rotation_y(self.tail_angle),
            at(hub),
            DVec3::new(2.0 * r_tail, 0.004, 0.02),
            TAIL,
        ));
        ring(at(hub), q, true, b.tail_shield_radius, out);
        // The set-point: a faint rod where the main arm should point.
        let c = &p.control;
        let (rp, ry) = (c.pitch.reference(t), c.yaw.reference(t));
        let show_pitch = c.pitch.enabled;
        let show_yaw = c.yaw.enabled;
        if show_pitch || show_yaw {
            let target = attitude(
                if show_pitch { rp } else { x[PITCH] },
                if show_yaw { ry } else { x[YAW] },
            );
            out.push(rod(
                pivot,
                pivot + target * DVec3::new(b.main_arm * 1.4, 0.0, 0.0),
                0.003,
                TARGET,
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DMat3;

    fn attitude_matrix(pitch: f64, yaw: f64) -> DMat3 {
        DMat3::from_quat(attitude(pitch, yaw))
    }

    #[test]
    fn positive_pitch_raises_the_main_arm_and_positive_yaw_turns_it_left() {
        let up = attitude_matrix(0.3, 0.0) * DVec3::X;
        assert!(up.z > 0.0 && (up.z - 0.3_f64.sin()).abs() < 1e-12);
        let left = attitude_matrix(0.0, 0.3) * DVec3::X;
        assert!(left.y > 0.0 && (left.y - 0.3_f64.sin()).abs() < 1e-12);
    }

    #[test]
    fn the_rig_draws_and_its_blades_turn_in_their_direction() {
        let s = rotorlab::scenario::Scenario::preset("trms-pid").unwrap();
        let trms = TwinRotor::new(&s).unwrap();
        let x = trms.initial_state();
        let mut scene = TwinRotorScene::default();
        let mut out = Vec::new();
        scene.instances(&trms, 0.0, &x, &mut out);
        assert!(out.len() > 20);
        out.clear();
        scene.instances(&trms, 0.01, &x, &mut out);
        let expect = DISPLAY_SPEED * x[MAIN_SPEED] * 0.01;
        assert!((scene.main_angle - expect).abs() < 1e-12);
    }
}
