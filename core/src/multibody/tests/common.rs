//! Small models shared by the tests.

use crate::multibody::{BodyId, BodySpec, JointParams, JointType, Model, ModelBuilder, WORLD};
use crate::spatial::{RigidInertia, Transform};
use nalgebra::{Matrix3, Vector3};

pub const G: f64 = 9.81;

pub fn spec(
    name: &str,
    parent: BodyId,
    joint: JointType,
    placement: Transform,
    inertia: RigidInertia,
) -> BodySpec {
    BodySpec {
        name: name.to_string(),
        parent,
        joint,
        joint_params: JointParams::default(),
        placement,
        inertia,
    }
}

/// A general inertia with an off-center COM, for cross-checks.
pub fn lumpy(m: f64, com: Vector3<f64>) -> RigidInertia {
    RigidInertia::new(
        m,
        com,
        Matrix3::new(0.30, 0.02, -0.01, 0.02, 0.25, 0.03, -0.01, 0.03, 0.40) * m,
    )
}

/// A floating base with a slider (prismatic, oblique axis), a fixed bracket on it and a hinge
/// about a body axis ("arm") on the bracket, under an oblique gravity: the builder and the
/// arm, for the caller to hang more bodies on.
pub fn floating_chain_to_arm() -> (ModelBuilder, BodyId) {
    let mut b = ModelBuilder::new(Vector3::new(0.3, -0.2, -G));
    let base = b
        .add_body(spec(
            "base",
            WORLD,
            JointType::Free,
            Transform::translation(Vector3::new(0.0, 0.0, 2.0)),
            lumpy(5.0, Vector3::new(0.1, 0.0, 0.0)),
        ))
        .unwrap();
    let slider = b
        .add_body(spec(
            "slider",
            base,
            JointType::Prismatic {
                axis: Vector3::new(1.0, 1.0, 0.0),
            },
            Transform::rotation_about(Vector3::x(), 0.3),
            lumpy(1.0, Vector3::new(0.0, 0.2, 0.0)),
        ))
        .unwrap();
    let bracket = b
        .add_body(spec(
            "bracket",
            slider,
            JointType::Fixed,
            Transform::translation(Vector3::new(0.0, 0.0, 0.5)),
            lumpy(0.5, Vector3::new(0.1, 0.1, 0.1)),
        ))
        .unwrap();
    let arm = b
        .add_body(spec(
            "arm",
            bracket,
            JointType::Revolute { axis: Vector3::z() },
            Transform::translation(Vector3::new(0.2, 0.0, 0.0)),
            lumpy(0.8, Vector3::new(0.4, 0.0, 0.0)),
        ))
        .unwrap();
    (b, arm)
}

/// The 24-DOF helicopter-like tree of the bench: free fuselage, hub, 4 × (flap, lag, feather),
/// tail hub, 2 × (flap, feather).
pub fn helicopter_tree() -> Model {
    let mut b = ModelBuilder::new(Vector3::new(0.0, 0.0, -G));
    let fus = b
        .add_body(spec(
            "fuselage",
            WORLD,
            JointType::Free,
            Transform::identity(),
            RigidInertia::solid_box(
                600.0,
                Vector3::new(4.0, 1.2, 1.5),
                Vector3::new(0.1, 0.0, -0.2),
            ),
        ))
        .unwrap();
    let hub = b
        .add_body(spec(
            "hub",
            fus,
            JointType::Revolute { axis: Vector3::z() },
            Transform::translation(Vector3::new(0.0, 0.0, 1.0)),
            lumpy(20.0, Vector3::zeros()),
        ))
        .unwrap();
    for k in 0..4 {
        let psi = k as f64 * core::f64::consts::FRAC_PI_2;
        let place = Transform::rotation_about(Vector3::z(), psi)
            * Transform::translation(Vector3::new(0.3, 0.0, 0.0));
        let flap = b
            .add_body(spec(
                &format!("flap{k}"),
                hub,
                JointType::Revolute {
                    axis: -Vector3::y(),
                },
                place,
                RigidInertia::point_mass(0.5, Vector3::new(0.05, 0.0, 0.0)),
            ))
            .unwrap();
        let lag = b
            .add_body(spec(
                &format!("lag{k}"),
                flap,
                JointType::Revolute { axis: Vector3::z() },
                Transform::translation(Vector3::new(0.1, 0.0, 0.0)),
                RigidInertia::point_mass(0.5, Vector3::new(0.05, 0.0, 0.0)),
            ))
            .unwrap();
        b.add_body(spec(
            &format!("blade{k}"),
            lag,
            JointType::Revolute { axis: Vector3::x() },
            Transform::translation(Vector3::new(0.1, 0.0, 0.0)),
            RigidInertia::slender_rod(
                12.0,
                Vector3::new(0.0, 0.0, 0.0),
                Vector3::new(4.0, 0.02, 0.0),
            ),
        ))
        .unwrap();
    }
    let tail = b
        .add_body(spec(
            "tail_hub",
            fus,
            JointType::Revolute { axis: Vector3::y() },
            Transform::translation(Vector3::new(-5.0, 0.3, 0.5)),
            lumpy(3.0, Vector3::zeros()),
        ))
        .unwrap();
    for k in 0..2 {
        let psi = k as f64 * core::f64::consts::PI;
        let place = Transform::rotation_about(Vector3::y(), psi)
            * Transform::translation(Vector3::new(0.05, 0.0, 0.0));
        let flap = b
            .add_body(spec(
                &format!("tflap{k}"),
                tail,
                JointType::Revolute { axis: Vector3::z() },
                place,
                RigidInertia::point_mass(0.1, Vector3::new(0.02, 0.0, 0.0)),
            ))
            .unwrap();
        b.add_body(spec(
            &format!("tblade{k}"),
            flap,
            JointType::Revolute { axis: Vector3::x() },
            Transform::translation(Vector3::new(0.05, 0.0, 0.0)),
            RigidInertia::slender_rod(1.0, Vector3::zeros(), Vector3::new(0.7, 0.0, 0.01)),
        ))
        .unwrap();
    }
    b.build().unwrap()
}

/// A deterministic, non-trivial state for a model (seeded LCG; no external crates).
pub fn sample_state(model: &Model, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let mut q: Vec<f64> = (0..model.nq()).map(|_| 0.6 * next()).collect();
    let v: Vec<f64> = (0..model.nv()).map(|_| 1.5 * next()).collect();
    model.normalize_configuration(&mut q);
    (q, v)
}
