//! ABA against the composite-rigid-body mass matrix and RNEA bias forces (independent algorithms):
//! M(q) q̈ + h(q, v) = τ, with h = RNEA(q, v, 0).

use super::common::*;
use crate::multibody::*;
use crate::spatial::{MotionVec, RigidInertia, Transform};
use nalgebra::{DMatrix, DVector, Vector3};

fn check_aba_against_crba(model: &Model, seed: u64, tol: f64) {
    let mut data = model.make_data();
    let (q, v) = sample_state(model, seed);
    let nv = model.nv();
    let tau: Vec<f64> = (0..nv).map(|i| ((i as f64) * 0.7).sin() * 3.0).collect();
    forward_dynamics(model, &mut data, &q, &v, &tau).unwrap();
    let qdd = DVector::from_column_slice(&data.qdd);
    let tau_total = DVector::from_iterator(nv, (0..nv).map(|i| tau[i] + data.tau_passive[i]));
    let mut m = vec![0.0; nv * nv];
    mass_matrix(model, &mut data, &q, &mut m).unwrap();
    let m = DMatrix::from_row_slice(nv, nv, &m);
    let mut h = vec![0.0; nv];
    inverse_dynamics(model, &mut data, &q, &v, &vec![0.0; nv], &mut h).unwrap();
    let h = DVector::from_column_slice(&h);
    let residual = &m * &qdd + &h - &tau_total;
    let scale = tau_total.norm() + h.norm() + (&m * &qdd).norm();
    assert!(
        residual.norm() <= tol * scale,
        "residual {} (scale {scale})",
        residual.norm()
    );
    // M is symmetric positive definite and each column is RNEA(q, 0, e_j) without gravity.
    assert!((&m - m.transpose()).norm() <= 1e-12 * m.norm());
    assert!(m.clone().cholesky().is_some());
}

#[test]
fn two_body_chain_aba_matches_crba_and_rnea() {
    let mut b = ModelBuilder::new(Vector3::new(0.0, 0.0, -G));
    let a = b
        .add_body(spec(
            "upper",
            WORLD,
            JointType::Revolute {
                axis: Vector3::new(0.0, 1.0, 0.2),
            },
            Transform::translation(Vector3::new(0.1, 0.0, 0.3)),
            lumpy(2.0, Vector3::new(0.5, 0.1, 0.0)),
        ))
        .unwrap();
    b.add_body(spec(
        "lower",
        a,
        JointType::Revolute {
            axis: Vector3::new(1.0, 0.0, 1.0),
        },
        Transform::rotation_about(Vector3::z(), 0.4)
            * Transform::translation(Vector3::new(1.0, 0.0, 0.0)),
        lumpy(1.0, Vector3::new(0.3, -0.2, 0.1)),
    ))
    .unwrap();
    let model = b.build().unwrap();
    check_aba_against_crba(&model, 1, 1e-12);
}

#[test]
fn two_body_chain_mass_matrix_closed_form() {
    // Planar double pendulum of point masses (axes ∥ y, links along x): the textbook
    // M = [[(m1+m2) l1² + m2 l2² + 2 m2 l1 l2 cos θ2, m2 l2² + m2 l1 l2 cos θ2], [·, m2 l2²]].
    let (m1, m2, l1, l2) = (1.5, 0.7, 0.9, 0.6);
    let mut b = ModelBuilder::new(Vector3::zeros());
    let a = b
        .add_body(spec(
            "a",
            WORLD,
            JointType::Revolute { axis: Vector3::y() },
            Transform::identity(),
            RigidInertia::point_mass(m1, Vector3::new(l1, 0.0, 0.0)),
        ))
        .unwrap();
    b.add_body(spec(
        "b",
        a,
        JointType::Revolute { axis: Vector3::y() },
        Transform::translation(Vector3::new(l1, 0.0, 0.0)),
        RigidInertia::point_mass(m2, Vector3::new(l2, 0.0, 0.0)),
    ))
    .unwrap();
    let model = b.build().unwrap();
    let mut data = model.make_data();
    let th2 = 0.8_f64;
    let mut m = [0.0; 4];
    mass_matrix(&model, &mut data, &[0.3, th2], &mut m).unwrap();
    let m11 = (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2.0 * m2 * l1 * l2 * th2.cos();
    let m12 = m2 * l2 * l2 + m2 * l1 * l2 * th2.cos();
    let m22 = m2 * l2 * l2;
    for (got, want) in m.iter().zip([m11, m12, m12, m22]) {
        assert!((got - want).abs() < 1e-13, "{got} vs {want}");
    }
}

#[test]
fn helicopter_tree_aba_matches_crba_and_rnea() {
    let model = helicopter_tree();
    assert_eq!(model.nv(), 24);
    assert_eq!(model.nq(), 25);
    for seed in 0..4 {
        check_aba_against_crba(&model, seed, 1e-11);
    }
}

#[test]
fn floating_chain_with_prismatic_and_fixed_matches_crba() {
    let (mut b, arm) = floating_chain_to_arm();
    b.add_body(spec(
        "float",
        arm,
        JointType::Free,
        Transform::translation(Vector3::new(0.8, 0.0, 0.0)),
        lumpy(0.3, Vector3::new(0.0, 0.0, 0.1)),
    ))
    .unwrap();
    let model = b.build().unwrap();
    for seed in 0..4 {
        check_aba_against_crba(&model, seed, 1e-11);
    }
}

#[test]
fn bodies_by_depth_put_every_parent_first_and_keep_siblings_in_order() {
    let model = helicopter_tree();
    let order = &model.by_depth;
    assert_eq!(order.len(), model.n_bodies() - 1);
    let position = |b: usize| {
        order
            .iter()
            .position(|&x| x == b)
            .expect("every body is in the order")
    };
    let depth = |mut b: usize| {
        let mut d = 0;
        while b != WORLD {
            b = model.parent(b);
            d += 1;
        }
        d
    };
    for i in 1..model.n_bodies() {
        let p = model.parent(i);
        if p != WORLD {
            assert!(position(p) < position(i), "parent {p} after child {i}");
        }
    }
    for w in order.windows(2) {
        // By depth, then by index: siblings (one depth) keep their order, so sums into a parent
        // are taken in the same order as a loop over the indices.
        assert!((depth(w[0]), w[0]) < (depth(w[1]), w[1]));
    }
    assert_eq!(depth(order[0]), 1);
}

/// A floating base with two hinge chains whose placements reach every case of the hinge path:
/// joint axes ±e_x, ±e_y, ±e_z; placement rotations about e_x, e_y (a real angle) and general;
/// offsets general, along an axis and none below another hinge; a massless link.
pub(super) fn hinge_cases_tree() -> Model {
    let mut b = ModelBuilder::new(Vector3::new(0.0, 0.0, -G));
    let base = b
        .add_body(spec(
            "base",
            WORLD,
            JointType::Free,
            Transform::identity(),
            lumpy(5.0, Vector3::new(0.1, -0.05, 0.02)),
        ))
        .unwrap();
    let revolute = |axis: Vector3<f64>| JointType::Revolute { axis };
    let a = b
        .add_body(spec(
            "a",
            base,
            revolute(-Vector3::z()),
            Transform::rotation_about(Vector3::x(), 0.7)
                * Transform::translation(Vector3::new(0.2, 0.1, 0.0)),
            lumpy(1.2, Vector3::new(0.3, 0.02, -0.01)),
        ))
        .unwrap();
    let bb = b
        .add_body(spec(
            "b",
            a,
            revolute(-Vector3::x()),
            Transform::from_rotation_translation(
                *nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 0.5).matrix(),
                Vector3::new(0.1, -0.2, 0.3),
            ),
            lumpy(0.8, Vector3::new(0.0, 0.25, 0.05)),
        ))
        .unwrap();
    let c = b
        .add_body(spec(
            "c",
            bb,
            revolute(Vector3::y()),
            Transform::rotation_about(Vector3::y(), 0.9),
            lumpy(0.6, Vector3::new(0.1, 0.1, 0.2)),
        ))
        .unwrap();
    let d = b
        .add_body(spec(
            "d_massless",
            c,
            revolute(Vector3::z()),
            Transform::translation(Vector3::new(0.3, 0.0, 0.0)),
            RigidInertia::zero(),
        ))
        .unwrap();
    b.add_body(spec(
        "e",
        d,
        revolute(Vector3::x()),
        Transform::identity(),
        lumpy(0.9, Vector3::new(0.4, 0.0, 0.03)),
    ))
    .unwrap();
    b.add_body(spec(
        "f",
        base,
        revolute(Vector3::x()),
        Transform::translation(Vector3::new(0.0, 0.4, 0.0)),
        lumpy(0.7, Vector3::new(0.0, 0.2, 0.1)),
    ))
    .unwrap();
    b.build().unwrap()
}

#[test]
fn every_hinge_path_case_matches_crba_and_the_general_kinematics() {
    use crate::multibody::model::{RotKind, ShiftKind};
    let model = hinge_cases_tree();
    // The tree reaches the cases it is built for.
    let id = |name| model.body_id(name).expect("a body of the tree");
    assert!(matches!(model.place_rot[id("a")], RotKind::Axis(0, _, s) if s.abs() > 0.5));
    assert_eq!(model.place_shift[id("a")], ShiftKind::General);
    assert_eq!(model.place_rot[id("b")], RotKind::General);
    assert!(matches!(model.place_rot[id("c")], RotKind::Axis(1, _, s) if s.abs() > 0.5));
    assert_eq!(model.place_shift[id("c")], ShiftKind::None);
    assert_eq!(model.place_shift[id("d_massless")], ShiftKind::Axis(0, 0.3));
    assert!(model.massless[id("d_massless")]);
    assert_eq!(model.place_shift[id("e")], ShiftKind::None);
    for seed in [3, 17, 29] {
        check_aba_against_crba(&model, seed, 1e-11);
    }
    // The kinematics of the hinge path against the general formulas: X_up = X_J(q) X_T,
    // world transform X_up X_world(p), v = X_up v_p + S q̇, c = v ×m S q̇.
    let (q, v) = sample_state(&model, 5);
    let mut data = model.make_data();
    forward_kinematics(&model, &mut data, &q, &v);
    for i in 2..model.n_bodies() {
        let p = model.parent(i);
        let JointType::Revolute { axis } = *model.joint_type(i) else {
            panic!("every body after the base is a hinge")
        };
        let (qi, vi) = (q[model.q_range(i).start], v[model.v_range(i).start]);
        let x_up = Transform::rotation_about(axis, qi) * *model.placement(i);
        let vj = MotionVec::new(axis * vi, Vector3::zeros());
        let v_i = x_up.apply_motion(&data.v[p]) + vj;
        let close = |a: &Transform, b: &Transform| {
            (a.rot - b.rot).norm() < 1e-14 && (a.trans - b.trans).norm() < 1e-14
        };
        assert!(
            close(&data.x_up[i], &x_up),
            "x_up of {}",
            model.body_name(i)
        );
        assert!(
            close(&data.x_world[i], &(x_up * data.x_world[p])),
            "x_world of {}",
            model.body_name(i)
        );
        assert!((data.v[i].to_vector6() - v_i.to_vector6()).norm() < 1e-13);
        assert!((data.c[i].to_vector6() - v_i.cross_motion(&vj).to_vector6()).norm() < 1e-13);
    }
}
