//! The per-model workspace [`Data`] and its sensor read-outs.

use super::model::{BodyId, Model};
use crate::spatial::{ArticulatedInertia, ForceVec, MotionVec, Transform};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Preallocated workspace of one [`Model`]: every stage writes here, nothing allocates per step.
/// Per-body arrays are indexed by [`BodyId`] (entry 0 is the world) and hold body-frame quantities.
#[derive(Clone, Debug)]
pub struct Data {
    /// Joint accelerations q̈ (nv), written by `forward_dynamics`: rad/s², m/s², free joints [ω̇; v̇_O] in body axes.
    pub qdd: Vec<f64>,
    /// External wrench on each body, body frame, about the body origin, N·m and N. Kept between
    /// calls; clear with [`Data::clear_external`].
    pub f_ext: Vec<ForceVec>,
    /// Passive joint forces τ_p (nv): spring, preload, damper and stops, N·m or N (from `forward_dynamics`).
    pub tau_passive: Vec<f64>,
    /// `x_up[i]`: parent frame → body i (Plücker transform).
    pub(crate) x_up: Vec<Transform>,
    /// `x_world[i]`: world → body i.
    pub(crate) x_world: Vec<Transform>,
    /// `v[i]`: spatial velocity of body i, body frame.
    pub(crate) v: Vec<MotionVec>,
    /// `c[i]`: velocity-product acceleration v_i ×m v_J.
    pub(crate) c: Vec<MotionVec>,
    /// `a[i]`: spatial acceleration of body i plus the base's fictitious −g (so gravity enters ABA as a base acceleration).
    pub(crate) a: Vec<MotionVec>,
    /// `ia[i]`: articulated-body inertia (scratch: after `forward_dynamics`, a revolute joint
    /// about a body axis leaves its projected inertia in its parent's axes here).
    pub(crate) ia: Vec<ArticulatedInertia>,
    /// `pa[i]`: articulated bias force.
    pub(crate) pa: Vec<ForceVec>,
    /// `u_vec[i]`: U = I^A s for a 1-DOF joint.
    pub(crate) u_vec: Vec<ForceVec>,
    /// `d_inv[i]`: 1 / D with D = sᵀ U.
    pub(crate) d_inv: Vec<f64>,
    /// `u[i]`: u = τ − sᵀ p^A for a 1-DOF joint.
    pub(crate) u: Vec<f64>,
    /// `chol[i]`: lower Cholesky factor of D = I^A for a free joint.
    pub(crate) chol: Vec<Matrix6<f64>>,
    /// `u6[i]`: u = τ − p^A for a free joint.
    pub(crate) u6: Vec<Vector6<f64>>,
    /// `f[i]`: joint reaction wrench (parent on child), body frame.
    pub(crate) f: Vec<ForceVec>,
    /// Actuator plus passive generalized force (nv).
    pub(crate) tau_total: Vec<f64>,
    /// Gravity of the model at the last acceleration pass, m/s², world frame.
    pub(crate) gravity: Vector3<f64>,
    /// `joint_cs[i]`: (cos, ±sin) of a revolute joint about ±e_k, from the kinematics.
    pub(crate) joint_cs: Vec<(f64, f64)>,
    /// The configuration q (nq) whose position passes (`x_up` where the dynamics use it,
    /// `joint_cs`) and articulated inertias (`ia` as pass 2 leaves it, `u_vec`, `d_inv`, `chol`)
    /// this workspace holds, when `configured` is set.
    pub(crate) configured_q: Vec<f64>,
    /// Whether the last forward dynamics succeeded at `configured_q` with nothing since that
    /// overwrote its position passes (a later `forward_kinematics` clears it).
    pub(crate) configured: bool,
    /// Whether `x_world` (and `x_up` of the hinges about a body axis, which the dynamics take
    /// factor by factor) belong to the last kinematics: false after the joint-local kinematics of
    /// [`super::forward_dynamics_local`], true after [`super::forward_kinematics`].
    pub(crate) world_valid: bool,
}

impl Data {
    /// A workspace sized for `model` (all zero; world transforms identity).
    pub fn new(model: &Model) -> Self {
        let n = model.n_bodies();
        let nv = model.nv();
        Data {
            qdd: vec![0.0; nv],
            f_ext: vec![ForceVec::ZERO; n],
            tau_passive: vec![0.0; nv],
            x_up: vec![Transform::identity(); n],
            x_world: vec![Transform::identity(); n],
            v: vec![MotionVec::ZERO; n],
            c: vec![MotionVec::ZERO; n],
            a: vec![MotionVec::ZERO; n],
            ia: vec![ArticulatedInertia::zero(); n],
            pa: vec![ForceVec::ZERO; n],
            u_vec: vec![ForceVec::ZERO; n],
            d_inv: vec![0.0; n],
            u: vec![0.0; n],
            chol: vec![Matrix6::zeros(); n],
            u6: vec![Vector6::zeros(); n],
            f: vec![ForceVec::ZERO; n],
            tau_total: vec![0.0; nv],
            gravity: model.gravity(),
            joint_cs: vec![(1.0, 0.0); n],
            configured_q: vec![0.0; model.nq()],
            configured: false,
            world_valid: true,
        }
    }

    /// The world → body transform of body `id`, checked in debug builds to be the last
    /// kinematics' (not left from before a [`super::forward_dynamics_local`]).
    #[inline]
    pub(crate) fn world(&self, id: BodyId) -> &Transform {
        debug_assert!(
            self.world_valid,
            "world transforms read after forward_dynamics_local: run forward_kinematics first"
        );
        &self.x_world[id]
    }

    /// Whether this workspace holds the position passes and articulated inertias of its model
    /// at exactly the configuration `q` (bit for bit), from a successful forward dynamics there:
    /// then [`super::forward_dynamics_at_held_configuration`] needs only the velocity passes.
    pub fn holds_configuration(&self, q: &[f64]) -> bool {
        self.configured
            && q.len() == self.configured_q.len()
            && q.iter()
                .zip(&self.configured_q)
                .all(|(a, b)| a.to_bits() == b.to_bits())
    }

    /// Sets every external wrench to zero.
    pub fn clear_external(&mut self) {
        self.f_ext.iter_mut().for_each(|f| *f = ForceVec::ZERO);
    }

    /// Adds a force `force_world` (N, world axes) acting at `point_body` (m, body frame) to body
    /// `body`'s external wrench. Uses the orientation of the last `forward_kinematics`.
    pub fn add_world_force_at_point(
        &mut self,
        body: BodyId,
        point_body: Vector3<f64>,
        force_world: Vector3<f64>,
    ) {
        let f = self.world(body).rot * force_world;
        self.f_ext[body] += ForceVec::from_force_at_point(f, point_body);
    }

    /// Adds a pure torque `torque_world` (N·m, world axes) to body `body`. Uses the orientation of
    /// the last `forward_kinematics`.
    pub fn add_world_torque(&mut self, body: BodyId, torque_world: Vector3<f64>) {
        let torque = self.world(body).rot * torque_world;
        self.f_ext[body].ang += torque;
    }

    /// Adds a force `force_body` (N, body axes) acting at `point_body` (m, body frame).
    pub fn add_body_force_at_point(
        &mut self,
        body: BodyId,
        point_body: Vector3<f64>,
        force_body: Vector3<f64>,
    ) {
        self.f_ext[body] += ForceVec::from_force_at_point(force_body, point_body);
    }

    /// Adds a wrench given in the body frame about the body origin (N·m, N).
    pub fn add_body_wrench(&mut self, body: BodyId, wrench: ForceVec) {
        self.f_ext[body] += wrench;
    }

    /// Position of body `id`'s origin, m, world frame (after `forward_kinematics`).
    pub fn body_position(&self, id: BodyId) -> Vector3<f64> {
        self.world(id).trans
    }

    /// Rotation body → world of body `id` (columns: body axes in world coordinates).
    pub fn body_rotation(&self, id: BodyId) -> Matrix3<f64> {
        self.world(id).rot.transpose()
    }

    /// The transform world → body `id`.
    pub fn body_transform(&self, id: BodyId) -> &Transform {
        self.world(id)
    }

    /// Spatial velocity of body `id` in its own frame ([ω; v_O], rad/s and m/s).
    pub fn body_velocity(&self, id: BodyId) -> MotionVec {
        self.v[id]
    }

    /// Position of the body-frame point `p_body` (m) of body `id`, m, world frame.
    pub fn point_position(&self, id: BodyId, p_body: Vector3<f64>) -> Vector3<f64> {
        self.world(id).inv_apply_point(&p_body)
    }

    /// Velocity of the body-fixed point `p_body` (m) of body `id`, m/s, world frame.
    pub fn point_velocity(&self, id: BodyId, p_body: Vector3<f64>) -> Vector3<f64> {
        self.world(id)
            .rot
            .tr_mul(&self.v[id].point_velocity(&p_body))
    }

    /// Classical (inertial) acceleration of the body-fixed point `p_body` (m) of body `id`,
    /// m/s², world frame, after `forward_dynamics` (an accelerometer reads this minus gravity).
    pub fn point_acceleration(&self, id: BodyId, p_body: Vector3<f64>) -> Vector3<f64> {
        let v = &self.v[id];
        let a_ang = self.a[id].ang;
        // Remove the fictitious base acceleration −g that ABA carries in `a`.
        let a_lin = self.a[id].lin + self.world(id).rot * self.gravity;
        let vp = v.point_velocity(&p_body);
        let acc = a_lin + a_ang.cross(&p_body) + v.ang.cross(&vp);
        self.world(id).rot.tr_mul(&acc)
    }

    /// Angular velocity of body `id`, rad/s, world frame.
    pub fn body_angular_velocity(&self, id: BodyId) -> Vector3<f64> {
        self.world(id).rot.tr_mul(&self.v[id].ang)
    }

    /// Angular acceleration of body `id`, rad/s², world frame (after `forward_dynamics`).
    pub fn body_angular_acceleration(&self, id: BodyId) -> Vector3<f64> {
        self.world(id).rot.tr_mul(&self.a[id].ang)
    }

    /// Joint reaction wrench of body `id`'s joint after `joint_reactions`: the load the parent
    /// applies to the child across the joint (including the joint's own generalized force), child
    /// frame, about the child origin, N·m and N.
    pub fn reaction(&self, id: BodyId) -> ForceVec {
        self.f[id]
    }

    /// The reaction of body `id`'s joint in world axes, moment about the body origin (N·m, N).
    pub fn reaction_world(&self, id: BodyId) -> ForceVec {
        let e = &self.world(id).rot;
        ForceVec {
            ang: e.tr_mul(&self.f[id].ang),
            lin: e.tr_mul(&self.f[id].lin),
        }
    }
}

impl Model {
    /// A workspace sized for this model.
    pub fn make_data(&self) -> Data {
        Data::new(self)
    }
}
