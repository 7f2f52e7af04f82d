//! Turns the helicopter's body poses from `rotorlab-core` into the solids of the 3D view:
//! fuselage (or stand carriages), hubs, hinges and blades with per-blade colours, the tip path of
//! blade 1 as a line (from the runner's samples at the history rate), and an adjustable
//! exaggeration of the support's motion so that a millimetre shake can be seen.

use crate::render::{Instance, Shape};
use glam::{DMat3, DQuat, DVec3, Mat4, Quat, Vec3};
use rotorlab::models::helicopter::{BodyKind, BodyPose, RotorKind};

/// Colours of blades 1, 2, 3, … (linear RGB), repeating; distinct so a student can follow one blade.
pub const BLADE_COLORS: [[f32; 3]; 6] = [
    [0.85, 0.18, 0.15],
    [0.15, 0.45, 0.85],
    [0.95, 0.75, 0.10],
    [0.20, 0.70, 0.30],
    [0.65, 0.30, 0.80],
    [0.95, 0.50, 0.15],
];

fn to_dvec(v: &nalgebra::Vector3<f64>) -> DVec3 {
    DVec3::new(v.x, v.y, v.z)
}

fn to_dmat(m: &nalgebra::Matrix3<f64>) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(m[(0, 0)], m[(1, 0)], m[(2, 0)]),
        DVec3::new(m[(0, 1)], m[(1, 1)], m[(2, 1)]),
        DVec3::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]),
    )
}

/// A rigid transform world ← body.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Rigid {
    rot: DQuat,
    pos: DVec3,
}

impl Rigid {
    fn of(pose: &BodyPose) -> Self {
        Self {
            rot: DQuat::from_mat3(&to_dmat(&pose.rotation)).normalize(),
            pos: to_dvec(&pose.position),
        }
    }

    fn inverse(self) -> Self {
        let rot = self.rot.inverse();
        Self {
            rot,
            pos: -(rot * self.pos),
        }
    }

    fn then(self, inner: Rigid) -> Self {
        Self {
            rot: self.rot * inner.rot,
            pos: self.pos + self.rot * inner.pos,
        }
    }

    /// The point `p` moved by this transform.
    fn apply(self, p: DVec3) -> DVec3 {
        self.pos + self.rot * p
    }
}

/// Scene state kept between frames: the support's reference pose.
#[derive(Default)]
pub struct HelicopterScene {
    reference: Option<Rigid>,
}

/// Where the tip of a blade is (world, m): the outer end of its box on the span axis.
pub fn blade_tip(pose: &BodyPose) -> DVec3 {
    let body = Rigid::of(pose);
    let tip = to_dvec(&pose.center) + DVec3::new(0.5 * pose.size.x, 0.0, 0.0);
    body.pos + body.rot * tip
}

/// The tip of the main rotor's first blade in `poses`, if there is one (world, m).
pub fn first_blade_tip(poses: &[BodyPose]) -> Option<DVec3> {
    poses
        .iter()
        .find(|p| {
            p.kind
                == BodyKind::Blade {
                    rotor: RotorKind::Main,
                    index: 0,
                }
        })
        .map(blade_tip)
}

impl HelicopterScene {
    /// Forgets the reference pose (after a reset or a new preset).
    pub fn reset(&mut self) {
        self.reference = None;
    }

    /// Appends the solids for `poses` to `out`, and the tip path `trail` (world positions of
    /// blade 1's tip, oldest first, m) as a line that fades with age. The support (fuselage, or
    /// the inner stand carriage) is drawn with its displacement from its first pose multiplied by
    /// `exaggeration`, and everything it carries moves with it (the trail too).
    pub fn instances(
        &mut self,
        poses: &[BodyPose],
        trail: &[DVec3],
        exaggeration: f64,
        out: &mut Vec<Instance>,
    ) {
        let support = poses
            .iter()
            .find(|p| p.kind == BodyKind::Fuselage)
            .or_else(|| {
                poses
                    .iter()
                    .rfind(|p| matches!(p.kind, BodyKind::Carriage { .. }))
            })
            .map(Rigid::of);
        let correction = match support {
            Some(now) => {
                let reference = *self.reference.get_or_insert(now);
                let rel = reference.inverse().then(now);
                let (axis, angle) = rel.rot.to_axis_angle();
                let scaled = Rigid {
                    rot: if angle.abs() > 1e-12 {
                        DQuat::from_axis_angle(axis, angle * exaggeration)
                    } else {
                        DQuat::IDENTITY
                    },
                    pos: rel.pos * exaggeration,
                };
                // world ← exaggerated support ← actual support ← world
                reference.then(scaled).then(now.inverse())
            }
            None => Rigid {
                rot: DQuat::IDENTITY,
                pos: DVec3::ZERO,
            },
        };
        for pose in poses {
            let body = correction.then(Rigid::of(pose));
            let size = to_dvec(&pose.size);
            let center = to_dvec(&pose.center);
            let (shape, color) = match pose.kind {
                BodyKind::Fuselage => (Shape::Cube, [0.32, 0.36, 0.42]),
                BodyKind::Carriage { index } => (
                    Shape::Cube,
                    if index == 0 {
                        [0.30, 0.32, 0.30]
                    } else {
                        [0.40, 0.42, 0.46]
                    },
                ),
                BodyKind::Hub { .. } => (Shape::Cylinder, [0.60, 0.62, 0.66]),
                BodyKind::Blade { rotor, index } => (
                    Shape::Cube,
                    match rotor {
                        RotorKind::Main => BLADE_COLORS[index % BLADE_COLORS.len()],
                        RotorKind::Tail => [0.85, 0.85, 0.85],
                    },
                ),
            };
            out.push(instance(shape, body, center, size, color));
            if let BodyKind::Blade { .. } = pose.kind {
                // The hinge: a small dark block at the blade root.
                let hinge = (size.y.max(size.z) * 0.9).max(0.03);
                out.push(instance(
                    Shape::Cube,
                    body,
                    DVec3::ZERO,
                    DVec3::splat(hinge),
                    [0.15, 0.15, 0.17],
                ));
            }
        }
        let radius = poses
            .iter()
            .find(|p| matches!(p.kind, BodyKind::Blade { .. }))
            .map_or(0.02, |p| (p.size.y * 0.12).max(0.01));
        let n = trail.len();
        for (k, pair) in trail.windows(2).enumerate() {
            let (a, b) = (correction.apply(pair[0]), correction.apply(pair[1]));
            if (b - a).length() < 1e-6 {
                continue;
            }
            // Newest bright, oldest dim.
            let age = 1.0 - (k + 1) as f32 / n.max(1) as f32;
            let fade = 1.0 - 0.75 * age;
            out.push(Instance::rod(a, b, radius, TRAIL_COLOR.map(|c| c * fade)));
        }
    }
}

/// Colour of the tip-path line at its newest end (linear RGB).
const TRAIL_COLOR: [f32; 3] = [0.95, 0.45, 0.40];

fn instance(shape: Shape, body: Rigid, center: DVec3, size: DVec3, color: [f32; 3]) -> Instance {
    let pos = body.pos + body.rot * center;
    Instance {
        shape,
        model: Mat4::from_scale_rotation_translation(
            size.as_vec3().max(Vec3::splat(1e-3)),
            Quat::from_xyzw(
                body.rot.x as f32,
                body.rot.y as f32,
                body.rot.z as f32,
                body.rot.w as f32,
            ),
            pos.as_vec3(),
        ),
        color,
    }
}

/// Radius about the origin that holds every body of `poses` whole (for the camera), m: each
/// body's box centre (its frame origin, a hinge for a blade, plus its centre offset) and half its
/// diagonal, so a blade counts to its tip, not to its hinge.
pub fn scene_radius(poses: &[BodyPose]) -> f64 {
    poses
        .iter()
        .map(|p| {
            let centre = p.position + p.rotation * p.center;
            to_dvec(&centre).length() + 0.5 * to_dvec(&p.size).length()
        })
        .fold(1.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Vector3};

    fn pose(kind: BodyKind, x: f64) -> BodyPose {
        BodyPose {
            kind,
            position: Vector3::new(x, 0.0, 0.0),
            rotation: Matrix3::identity(),
            size: Vector3::new(1.0, 0.2, 0.1),
            center: Vector3::new(0.5, 0.0, 0.0),
        }
    }

    /// A blade hinged at 0.3 m whose box runs to 5.8 m: the radius reaches its tip (and a
    /// little beyond, by its half-width), not 0.3 m plus half its length.
    #[test]
    fn the_scene_radius_reaches_the_blade_tips() {
        let mut blade = pose(
            BodyKind::Blade {
                rotor: RotorKind::Main,
                index: 0,
            },
            0.3,
        );
        blade.size = Vector3::new(5.5, 0.4, 0.0);
        blade.center = Vector3::new(2.75, 0.0, 0.0);
        let r = scene_radius(&[blade]);
        let half_diagonal = 0.5 * (5.5_f64.powi(2) + 0.4_f64.powi(2)).sqrt();
        assert!((r - (0.3 + 2.75 + half_diagonal)).abs() < 1e-12, "{r}");
        assert!(r >= 5.8);
    }

    #[test]
    fn exaggeration_scales_the_support_displacement_and_carries_the_rotor() {
        let mut scene = HelicopterScene::default();
        let mut out = Vec::new();
        scene.instances(&[pose(BodyKind::Fuselage, 0.0)], &[], 10.0, &mut out);
        out.clear();
        let blade = BodyKind::Blade {
            rotor: RotorKind::Main,
            index: 0,
        };
        // The fuselage moved 1 mm; the blade with it.
        scene.instances(
            &[pose(BodyKind::Fuselage, 0.001), pose(blade, 0.001)],
            &[],
            10.0,
            &mut out,
        );
        let fus = out[0].model.w_axis.x;
        let blade_x = out[1].model.w_axis.x;
        assert!((fus - (0.5 + 0.01)).abs() < 1e-6, "fuselage box at {fus}");
        assert!(
            (blade_x - (0.5 + 0.01)).abs() < 1e-6,
            "blade box at {blade_x}"
        );
    }
}
