//! Forward dynamics at a held configuration (only the velocity passes again) and without the
//! world transforms, against the full forward dynamics at the same state, on trees that reach
//! every joint path.

use super::common::*;
use super::cross_check::hinge_cases_tree;
use crate::multibody::*;
use crate::spatial::{ForceVec, Transform};
use nalgebra::Vector3;

/// A floating chain with a prismatic joint, a fixed bracket, a hinge about a body axis, a hinge
/// about an oblique axis (the general revolute path) and a free leaf, with a damper.
pub(super) fn mixed_chain() -> Model {
    let (mut b, arm) = floating_chain_to_arm();
    let oblique = b
        .add_body(spec(
            "oblique",
            arm,
            JointType::Revolute {
                axis: Vector3::new(1.0, 2.0, -0.5),
            },
            Transform::translation(Vector3::new(0.8, 0.0, 0.1)),
            lumpy(0.6, Vector3::new(0.2, 0.1, 0.0)),
        ))
        .unwrap();
    b.add_body(spec(
        "float",
        oblique,
        JointType::Free,
        Transform::translation(Vector3::new(0.3, 0.0, 0.0)),
        lumpy(0.3, Vector3::new(0.0, 0.0, 0.1)),
    ))
    .unwrap();
    let mut model = b.build().unwrap();
    let damped = JointParams {
        stiffness: 40.0,
        damping: 3.0,
        ..JointParams::default()
    };
    model.set_joint_params(arm, damped).unwrap();
    model
}

/// Sets a body-frame wrench on every body that depends on the velocities (as aerodynamic loads
/// do).
pub(super) fn set_loads(model: &Model, data: &mut Data, v: &[f64]) {
    data.clear_external();
    for i in 1..model.n_bodies() {
        let s = v[i % v.len()];
        data.add_body_wrench(
            i,
            ForceVec::new(
                Vector3::new(0.3 * s, -0.1, 0.05 * s * s),
                Vector3::new(-s, 0.2 * s, 1.0),
            ),
        );
    }
}

/// The velocities, and actuator forces, after `v0` with every entry moved.
fn moved(x: &[f64], by: f64) -> Vec<f64> {
    x.iter()
        .enumerate()
        .map(|(i, a)| a + by * (1.0 + 0.1 * i as f64))
        .collect()
}

fn check_tree(model: &Model) {
    for seed in [2, 11] {
        let (q, v0) = sample_state(model, seed);
        let nv = model.nv();
        let tau0: Vec<f64> = (0..nv).map(|i| (i as f64 * 0.7).sin() * 3.0).collect();
        let mut data = model.make_data();
        assert!(
            !data.holds_configuration(&q),
            "a new workspace holds nothing"
        );
        set_loads(model, &mut data, &v0);
        forward_dynamics(model, &mut data, &q, &v0, &tau0).unwrap();
        assert!(data.holds_configuration(&q));
        // Without the world transforms: the same accelerations bit for bit.
        let mut local = model.make_data();
        set_loads(model, &mut local, &v0);
        forward_dynamics_local(model, &mut local, &q, &v0, &tau0).unwrap();
        assert_eq!(local.qdd, data.qdd);
        assert!(local.holds_configuration(&q));
        let mut q_other = q.clone();
        q_other[q.len() - 1] += 1e-12;
        assert!(!data.holds_configuration(&q_other), "one entry moved");

        for (dv, dtau) in [(0.3, 0.0), (-0.7, 1.5), (0.0, -2.0)] {
            let (v1, tau1) = (moved(&v0, dv), moved(&tau0, dtau));
            let mut fresh = model.make_data();
            set_loads(model, &mut fresh, &v1);
            forward_dynamics(model, &mut fresh, &q, &v1, &tau1).unwrap();

            set_loads(model, &mut data, &v1);
            forward_dynamics_at_held_configuration(model, &mut data, &q, &v1, &tau1).unwrap();
            assert!(
                data.holds_configuration(&q),
                "still held after the velocity passes"
            );
            for i in 1..model.n_bodies() {
                assert_eq!(data.v[i], fresh.v[i], "v of {}", model.body_name(i));
                assert_eq!(data.c[i], fresh.c[i], "c of {}", model.body_name(i));
            }
            assert_eq!(data.tau_passive, fresh.tau_passive);
            let scale = fresh.qdd.iter().fold(1.0f64, |m, a| m.max(a.abs()));
            for k in 0..nv {
                let d = (data.qdd[k] - fresh.qdd[k]).abs();
                assert!(
                    d <= 1e-12 * scale,
                    "seed {seed}, q̈[{k}]: {} held, {} fresh",
                    data.qdd[k],
                    fresh.qdd[k]
                );
            }
        }

        // The loads from the body velocities first, then the dynamics, as the aerodynamics does.
        let v2 = moved(&v0, 0.45);
        kinematics_at_held_configuration(model, &mut data, &q, &v2);
        set_loads(model, &mut data, &v2);
        forward_dynamics_from_kinematics(model, &mut data, &q, &v2, &tau0).unwrap();
        let mut fresh = model.make_data();
        set_loads(model, &mut fresh, &v2);
        forward_dynamics(model, &mut fresh, &q, &v2, &tau0).unwrap();
        let scale = fresh.qdd.iter().fold(1.0f64, |m, a| m.max(a.abs()));
        for k in 0..nv {
            assert!(
                (data.qdd[k] - fresh.qdd[k]).abs() <= 1e-12 * scale,
                "q̈[{k}]"
            );
        }

        // Another configuration: the full passes, bit for bit forward_dynamics's.
        let (q3, v3) = sample_state(model, seed + 100);
        set_loads(model, &mut data, &v3);
        forward_dynamics_at_held_configuration(model, &mut data, &q3, &v3, &tau0).unwrap();
        let mut fresh = model.make_data();
        set_loads(model, &mut fresh, &v3);
        forward_dynamics(model, &mut fresh, &q3, &v3, &tau0).unwrap();
        assert_eq!(data.qdd, fresh.qdd);
        assert!(data.holds_configuration(&q3) && !data.holds_configuration(&q));

        // Kinematics alone overwrites the position passes: nothing is held after it.
        forward_kinematics(model, &mut data, &q3, &v3);
        assert!(!data.holds_configuration(&q3));
    }
}

#[test]
fn velocity_passes_at_a_held_configuration_match_the_full_dynamics_on_every_joint_path() {
    check_tree(&mixed_chain());
    check_tree(&hinge_cases_tree());
    check_tree(&helicopter_tree());
}

/// A sensor read after the dynamics without the world transforms is caught (debug builds): the
/// positions there are an earlier state's.
#[cfg(debug_assertions)]
#[test]
#[should_panic(expected = "world transforms read after forward_dynamics_local")]
fn positions_after_the_local_dynamics_are_refused() {
    let model = helicopter_tree();
    let (q, v) = sample_state(&model, 4);
    let mut data = model.make_data();
    forward_dynamics_local(&model, &mut data, &q, &v, &vec![0.0; model.nv()]).unwrap();
    let _ = data.body_position(model.n_bodies() - 1);
}
