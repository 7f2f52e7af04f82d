//! Forward dynamics (ABA; with the world transforms, as `mj_forward`, and without them, as an
//! integrator's stages run it) and one RK4 step on a 24-DOF helicopter-like tree: free
//! fuselage, main hub, 4 blades × (flap, lag, feather), tail hub, 2 tail blades × (flap, feather).
//! Target: one RK4 step (4 ABA calls) under 8 µs natively.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Matrix3, Vector3};
use rotorlab::integrate::{Rk4, System};
use rotorlab::multibody::{
    BodyId, BodySpec, JointParams, JointType, Model, ModelBuilder, MultibodySystem, WORLD,
    forward_dynamics, forward_dynamics_local, forward_kinematics,
};
use rotorlab::spatial::{RigidInertia, Transform};
use std::hint::black_box;

fn add(
    b: &mut ModelBuilder,
    name: &str,
    parent: BodyId,
    joint: JointType,
    placement: Transform,
    inertia: RigidInertia,
    k: f64,
    c: f64,
) -> BodyId {
    let joint_params = JointParams {
        stiffness: k,
        damping: c,
        lower: Some(-0.5),
        upper: Some(0.5),
        stop_stiffness: 1e4,
        stop_damping: 10.0,
        ..Default::default()
    };
    b.add_body(BodySpec {
        name: name.to_string(),
        parent,
        joint,
        joint_params,
        placement,
        inertia,
    })
    .expect("valid bench body")
}

fn helicopter_tree() -> Model {
    let mut b = ModelBuilder::new(Vector3::new(0.0, 0.0, -9.81));
    let fus_inertia = RigidInertia::new(
        600.0,
        Vector3::new(0.1, 0.0, -0.2),
        Matrix3::from_diagonal(&Vector3::new(180.0, 900.0, 850.0)),
    );
    let fus = add(
        &mut b,
        "fuselage",
        WORLD,
        JointType::Free,
        Transform::identity(),
        fus_inertia,
        0.0,
        0.0,
    );
    let hub = add(
        &mut b,
        "hub",
        fus,
        JointType::Revolute { axis: Vector3::z() },
        Transform::translation(Vector3::new(0.0, 0.0, 1.0)),
        RigidInertia::solid_box(20.0, Vector3::new(0.4, 0.4, 0.2), Vector3::zeros()),
        0.0,
        0.0,
    );
    for k in 0..4 {
        let psi = k as f64 * std::f64::consts::FRAC_PI_2;
        let place = Transform::rotation_about(Vector3::z(), psi)
            * Transform::translation(Vector3::new(0.3, 0.0, 0.0));
        let flap = add(
            &mut b,
            &format!("blade{k}_flap"),
            hub,
            JointType::Revolute {
                axis: -Vector3::y(),
            },
            place,
            RigidInertia::point_mass(0.5, Vector3::new(0.05, 0.0, 0.0)),
            100.0,
            5.0,
        );
        let lag = add(
            &mut b,
            &format!("blade{k}_lag"),
            flap,
            JointType::Revolute { axis: Vector3::z() },
            Transform::translation(Vector3::new(0.1, 0.0, 0.0)),
            RigidInertia::point_mass(0.5, Vector3::new(0.05, 0.0, 0.0)),
            1000.0,
            50.0,
        );
        add(
            &mut b,
            &format!("blade{k}"),
            lag,
            JointType::Revolute { axis: Vector3::x() },
            Transform::translation(Vector3::new(0.1, 0.0, 0.0)),
            RigidInertia::solid_box(
                12.0,
                Vector3::new(4.0, 0.3, 0.03),
                Vector3::new(2.0, 0.0, 0.0),
            ),
            5000.0,
            20.0,
        );
    }
    let tail = add(
        &mut b,
        "tail_hub",
        fus,
        JointType::Revolute { axis: Vector3::y() },
        Transform::translation(Vector3::new(-5.0, 0.3, 0.5)),
        RigidInertia::solid_box(3.0, Vector3::new(0.1, 0.1, 0.1), Vector3::zeros()),
        0.0,
        0.0,
    );
    for k in 0..2 {
        let place = Transform::rotation_about(Vector3::y(), k as f64 * std::f64::consts::PI)
            * Transform::translation(Vector3::new(0.05, 0.0, 0.0));
        let flap = add(
            &mut b,
            &format!("tail{k}_flap"),
            tail,
            JointType::Revolute { axis: Vector3::z() },
            place,
            RigidInertia::point_mass(0.1, Vector3::new(0.02, 0.0, 0.0)),
            50.0,
            1.0,
        );
        add(
            &mut b,
            &format!("tail{k}"),
            flap,
            JointType::Revolute { axis: Vector3::x() },
            Transform::translation(Vector3::new(0.05, 0.0, 0.0)),
            RigidInertia::solid_box(
                1.0,
                Vector3::new(0.7, 0.1, 0.01),
                Vector3::new(0.35, 0.0, 0.0),
            ),
            500.0,
            2.0,
        );
    }
    b.build().expect("valid bench tree")
}

/// A seeded, spinning state: rotor at 44.4 rad/s, tail at 5.25×, small hinge angles and rates.
fn state(model: &Model) -> (Vec<f64>, Vec<f64>) {
    let mut q = model.neutral_configuration();
    let mut v = vec![0.0; model.nv()];
    let mut s = 0x5eed_u64;
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    for x in q.iter_mut().skip(7) {
        *x = 0.1 * next();
    }
    for x in v.iter_mut() {
        *x = 0.2 * next();
    }
    v[6] = 44.4;
    v[19] = 44.4 * 5.25;
    (q, v)
}

fn bench(c: &mut Criterion) {
    let model = helicopter_tree();
    assert_eq!(model.nv(), 24);
    let (q, v) = state(&model);
    let tau = vec![0.0; model.nv()];
    let mut data = model.make_data();
    c.bench_function("forward_dynamics 24 dof", |b| {
        b.iter(|| {
            forward_dynamics(
                black_box(&model),
                &mut data,
                black_box(&q),
                black_box(&v),
                black_box(&tau),
            )
            .expect("regular state")
        })
    });
    c.bench_function("forward_dynamics_local 24 dof", |b| {
        b.iter(|| {
            forward_dynamics_local(
                black_box(&model),
                &mut data,
                black_box(&q),
                black_box(&v),
                black_box(&tau),
            )
            .expect("regular state")
        })
    });
    c.bench_function("forward_kinematics 24 dof", |b| {
        b.iter(|| forward_kinematics(black_box(&model), &mut data, black_box(&q), black_box(&v)))
    });
    let mut sys = MultibodySystem::new(model);
    let x0 = sys.state(&q, &v);
    let mut x = x0.clone();
    let mut rk = Rk4::new(sys.state_len());
    c.bench_function("rk4 step 24 dof (h = 1 ms)", |b| {
        b.iter(|| {
            x.copy_from_slice(&x0);
            rk.step(&mut sys, 0.0, black_box(&mut x), 1e-3)
                .expect("regular step");
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
