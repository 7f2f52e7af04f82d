//! Recursive Newton–Euler passes: joint reaction loads, inverse dynamics, and the joint-space
//! mass matrix by the composite-rigid-body algorithm (Featherstone Tables 5.1 and 6.2).

use super::data::Data;
use super::dynamics::{DynamicsError, check_lengths, forward_kinematics};
use super::model::{Kind, Model, WORLD};
use crate::spatial::{ForceVec, MotionVec};
use nalgebra::Vector3;

/// Column `k` of body `id`'s motion subspace S (successor coordinates).
#[inline]
pub(crate) fn subspace_column(kind: Kind, k: usize) -> MotionVec {
    match kind {
        Kind::Revolute(u) => MotionVec {
            ang: u.into_inner(),
            lin: Vector3::zeros(),
        },
        Kind::Prismatic(u) => MotionVec {
            ang: Vector3::zeros(),
            lin: u.into_inner(),
        },
        Kind::Free => {
            let mut e = nalgebra::Vector6::zeros();
            e[k] = 1.0;
            MotionVec::from_vector6(&e)
        }
        Kind::Fixed | Kind::World => MotionVec::ZERO,
    }
}

/// Backward force pass: f_i = I_i a_i + v_i ×* I_i v_i − f_ext,i, accumulated leaves to root
/// into `data.f` (each joint's reaction, parent on child, child frame).
fn backward_forces(model: &Model, data: &mut Data) {
    let n = model.n_bodies();
    for i in 1..n {
        let inertia = &model.inertias[i];
        let vi = data.v[i];
        data.f[i] = inertia.mul_motion(&data.a[i]) + vi.cross_force(&inertia.mul_motion(&vi))
            - data.f_ext[i];
    }
    for i in (1..n).rev() {
        let p = model.parents[i];
        if p != WORLD {
            let fp = data.x_up[i].inv_apply_force(&data.f[i]);
            data.f[p] += fp;
        }
    }
}

/// Joint reaction wrenches from the state and accelerations of the last `forward_dynamics`
/// (the RNEA backward pass with `data.qdd`, gravity and `data.f_ext`); read them with
/// [`Data::reaction`]. The component along each joint's axis equals the joint's total generalized
/// force (actuator plus passive).
pub fn joint_reactions(model: &Model, data: &mut Data) {
    debug_assert!(
        data.world_valid,
        "joint reactions need the body-to-parent transforms of forward_kinematics or \
         forward_dynamics, not forward_dynamics_local's"
    );
    backward_forces(model, data);
}

/// Inverse dynamics (RNEA): τ_out = M(q) q̈ + C(q, v) v + g(q) − Jᵀ f_ext, the generalized forces
/// (nv) that produce `qdd` at (q, v) with `data.f_ext` applied, excluding the passive joint
/// forces (spring, damper, stops). Overwrites the kinematics, accelerations and reactions in `data`.
pub fn inverse_dynamics(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    qdd: &[f64],
    tau_out: &mut [f64],
) -> Result<(), DynamicsError> {
    check_lengths(model, q, v, Some(qdd))?;
    if tau_out.len() != model.nv() {
        return Err(DynamicsError::InvalidLength {
            what: "tau_out",
            len: tau_out.len(),
            expected: model.nv(),
        });
    }
    forward_kinematics(model, data, q, v);
    data.gravity = model.gravity;
    data.a[WORLD] = MotionVec {
        ang: Vector3::zeros(),
        lin: -model.gravity,
    };
    for i in 1..model.n_bodies() {
        let p = model.parents[i];
        let vs = model.v_start[i];
        let kind = model.kinds[i];
        let mut a = data.x_up[i].apply_motion(&data.a[p]) + data.c[i];
        for k in 0..model.joints[i].nv() {
            a += subspace_column(kind, k) * qdd[vs + k];
        }
        data.a[i] = a;
    }
    data.qdd.copy_from_slice(qdd);
    backward_forces(model, data);
    for i in 1..model.n_bodies() {
        let vs = model.v_start[i];
        for k in 0..model.joints[i].nv() {
            tau_out[vs + k] = subspace_column(model.kinds[i], k).dot(&data.f[i]);
        }
    }
    Ok(())
}

/// Joint-space mass matrix M(q) (nv × nv, row-major into `m_out`; kg·m², kg·m or kg) by the
/// composite-rigid-body algorithm. Overwrites the kinematics in `data` with those of (q, v = 0).
pub fn mass_matrix(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    m_out: &mut [f64],
) -> Result<(), DynamicsError> {
    let nv = model.nv();
    if q.len() != model.nq() {
        return Err(DynamicsError::InvalidLength {
            what: "q",
            len: q.len(),
            expected: model.nq(),
        });
    }
    if m_out.len() != nv * nv {
        return Err(DynamicsError::InvalidLength {
            what: "m_out",
            len: m_out.len(),
            expected: nv * nv,
        });
    }
    // Velocities do not enter M; reuse the qdd buffer as a zero velocity without allocating.
    data.qdd.iter_mut().for_each(|x| *x = 0.0);
    let zero_v = core::mem::take(&mut data.qdd);
    forward_kinematics(model, data, q, &zero_v);
    data.qdd = zero_v;
    let n = model.n_bodies();
    for i in 1..n {
        data.ia[i] = model.inertias6[i];
    }
    for i in (1..n).rev() {
        let p = model.parents[i];
        if p != WORLD {
            let ic = data.ia[i].to_parent(&data.x_up[i]);
            data.ia[p] += ic;
        }
    }
    m_out.iter_mut().for_each(|x| *x = 0.0);
    for i in 1..n {
        let vi = model.v_start[i];
        for k in 0..model.joints[i].nv() {
            let col = vi + k;
            let mut f: ForceVec = data.ia[i].mul_motion(&subspace_column(model.kinds[i], k));
            let mut j = i;
            loop {
                let vj = model.v_start[j];
                for kj in 0..model.joints[j].nv() {
                    let row = vj + kj;
                    let val = subspace_column(model.kinds[j], kj).dot(&f);
                    m_out[row * nv + col] = val;
                    m_out[col * nv + row] = val;
                }
                let p = model.parents[j];
                if p == WORLD {
                    break;
                }
                f = data.x_up[j].inv_apply_force(&f);
                j = p;
            }
        }
    }
    Ok(())
}
