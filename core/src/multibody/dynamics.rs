//! Forward dynamics in stages: kinematics (q) → velocities (v) → forces (τ, f_ext) →
//! accelerations (ABA, Featherstone Table 7.1).

use super::config::quat_at;
use super::data::Data;
use super::model::{Kind, Model, RotKind, ShiftKind, WORLD};
use crate::spatial::{ForceVec, MotionVec, Transform};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Relative pivot below which an articulated inertia counts as singular.
pub const SINGULAR_PIVOT: f64 = 1e-12;

/// Why forward dynamics could not produce accelerations.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// The articulated inertia seen by `body`'s joint lost rank (e.g. flap and feather axes aligned
    /// with massless links between them).
    #[error(
        "articulated inertia of body \"{body}\" is singular (relative pivot {pivot:e}); joint axes aligned or massless end body"
    )]
    Singular {
        /// The body whose joint pivot D = sᵀ I^A s vanished.
        body: String,
        /// D divided by the trace of the matching 3×3 block of I^A (or D itself when that is 0).
        pivot: f64,
    },
    /// An input or a result is NaN or infinite.
    #[error("{what} is not finite")]
    NonFinite {
        /// Which entry, e.g. `q[3] (body "fuselage")`.
        what: String,
    },
    /// A slice has the wrong length.
    #[error("{what}.len() = {len} but the model needs {expected}")]
    InvalidLength {
        /// The argument.
        what: &'static str,
        /// Its length.
        len: usize,
        /// The length required.
        expected: usize,
    },
}

pub(crate) fn check_lengths(
    model: &Model,
    q: &[f64],
    v: &[f64],
    tau: Option<&[f64]>,
) -> Result<(), DynamicsError> {
    let check = |what, len, expected| {
        if len == expected {
            Ok(())
        } else {
            Err(DynamicsError::InvalidLength {
                what,
                len,
                expected,
            })
        }
    };
    check("q", q.len(), model.nq())?;
    check("v", v.len(), model.nv())?;
    if let Some(t) = tau {
        check("tau", t.len(), model.nv())?;
    }
    Ok(())
}

/// True when every entry is finite; no early exit, so the loop vectorizes (the entry at fault is
/// looked for only when this fails).
#[inline]
fn all_finite(x: &[f64]) -> bool {
    !x.iter().fold(false, |bad, v| bad | !v.is_finite())
}

fn check_finite(
    model: &Model,
    name: &str,
    x: &[f64],
    owner: &[usize],
) -> Result<(), DynamicsError> {
    match x.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(DynamicsError::NonFinite {
            what: format!("{name}[{i}] (body \"{}\")", model.body_name(owner[i])),
        }),
    }
}

/// Runs `stage` compiled for x86-64-v3 (AVX2, FMA, BMI) where the CPU has it, else as built
/// (wasm, other CPUs, x86-64 before 2013). Both are the same arithmetic operation for operation:
/// Rust never contracts a product and a sum into a fused multiply-add on its own, and no
/// reduction is reordered, so the results agree bit for bit; the wider registers let LLVM do
/// more of the 3×3 block products at once. The stages' passes are `#[inline(always)]` so that
/// they are compiled inside the dispatched function, with its features. pulp (faer's SIMD
/// layer) detects the CPU once and keeps the answer.
#[inline(always)]
fn on_best_cpu<S: pulp::NullaryFnOnce>(stage: S) -> S::Output {
    #[cfg(target_arch = "x86_64")]
    if let Some(v3) = pulp::x86::V3::try_new() {
        return v3.vectorize(stage);
    }
    stage.call()
}

/// [`kinematics`] as a stage for [`on_best_cpu`].
struct Kinematics<'a, const WORLD_TOO: bool> {
    model: &'a Model,
    data: &'a mut Data,
    q: &'a [f64],
    v: &'a [f64],
}

impl<const WORLD_TOO: bool> pulp::NullaryFnOnce for Kinematics<'_, WORLD_TOO> {
    type Output = ();
    #[inline(always)]
    fn call(self) {
        kinematics_passes::<WORLD_TOO>(self.model, self.data, self.q, self.v)
    }
}

/// [`velocity_kinematics`] as a stage for [`on_best_cpu`].
struct VelocityKinematics<'a> {
    model: &'a Model,
    data: &'a mut Data,
    v: &'a [f64],
}

impl pulp::NullaryFnOnce for VelocityKinematics<'_> {
    type Output = ();
    #[inline(always)]
    fn call(self) {
        velocity_kinematics_passes(self.model, self.data, self.v)
    }
}

/// [`articulated_body`] (or with `velocities_only`, [`articulated_bias`]) as a stage for
/// [`on_best_cpu`].
struct ArticulatedBody<'a> {
    model: &'a Model,
    data: &'a mut Data,
    q: &'a [f64],
    v: &'a [f64],
    tau: &'a [f64],
    velocities_only: bool,
}

impl pulp::NullaryFnOnce for ArticulatedBody<'_> {
    type Output = Result<(), DynamicsError>;
    #[inline(always)]
    fn call(self) -> Self::Output {
        let Self {
            model,
            data,
            q,
            v,
            tau,
            velocities_only,
        } = self;
        if velocities_only {
            articulated_bias_passes(model, data, q, v, tau)
        } else {
            articulated_body_passes(model, data, q, v, tau)
        }
    }
}

/// [`forward_dynamics`] compiled as built, never dispatched by [`on_best_cpu`]: for the test that
/// the dispatched code computes the same bits.
#[cfg(test)]
pub(crate) fn forward_dynamics_as_built(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    use pulp::NullaryFnOnce;
    check_inputs(model, data, q, v, tau)?;
    Kinematics::<true> { model, data, q, v }.call();
    ArticulatedBody {
        model,
        data,
        q,
        v,
        tau,
        velocities_only: false,
    }
    .call()
}

/// The velocity passes of [`forward_dynamics_at_held_configuration`] (at the configuration
/// `data` holds) compiled as built, never dispatched: for the same test.
#[cfg(test)]
pub(crate) fn velocity_passes_as_built(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    use pulp::NullaryFnOnce;
    check_inputs(model, data, q, v, tau)?;
    assert!(
        data.holds_configuration(q),
        "the velocity passes need a held q"
    );
    VelocityKinematics { model, data, v }.call();
    ArticulatedBody {
        model,
        data,
        q,
        v,
        tau,
        velocities_only: true,
    }
    .call()
}

/// Joint transform X_J(q) and joint velocity v_J = S q̇ of body `id`, successor coordinates.
#[inline(always)]
fn joint_motion(kind: Kind, q: &[f64], v: &[f64], qi: usize, vi: usize) -> (Transform, MotionVec) {
    let x = match kind {
        Kind::Revolute(u) => Transform::rotation_about_unit(&u, q[qi]),
        Kind::Prismatic(u) => Transform::translation(u.into_inner() * q[qi]),
        Kind::Free => Transform {
            rot: quat_at(q, qi + 3).to_rotation_matrix().matrix().transpose(),
            trans: Vector3::new(q[qi], q[qi + 1], q[qi + 2]),
        },
        Kind::Fixed | Kind::World => Transform::identity(),
    };
    (x, joint_velocity(kind, v, vi))
}

/// Joint velocity v_J = S q̇ of body `id` ([`joint_motion`]'s second part).
#[inline(always)]
fn joint_velocity(kind: Kind, v: &[f64], vi: usize) -> MotionVec {
    match kind {
        Kind::Revolute(u) => MotionVec {
            ang: u.into_inner() * v[vi],
            lin: Vector3::zeros(),
        },
        Kind::Prismatic(u) => MotionVec {
            ang: Vector3::zeros(),
            lin: u.into_inner() * v[vi],
        },
        Kind::Free => MotionVec {
            ang: Vector3::new(v[vi], v[vi + 1], v[vi + 2]),
            lin: Vector3::new(v[vi + 3], v[vi + 4], v[vi + 5]),
        },
        Kind::Fixed | Kind::World => MotionVec::ZERO,
    }
}

/// E_J · M for E_J the joint rotation in the (I, J) plane: rows I and J of M mix.
#[inline(always)]
fn rotate_rows<const I: usize, const J: usize>(m: &Matrix3<f64>, c: f64, s: f64) -> Matrix3<f64> {
    let mut out = *m;
    for n in 0..3 {
        let (ra, rb) = (m[(I, n)], m[(J, n)]);
        out[(I, n)] = c * ra + s * rb;
        out[(J, n)] = -s * ra + c * rb;
    }
    out
}

/// E · M for E the rotation about e_k of [`rotate_about_axis`]: rows I and J of M mix (the
/// match folds away where k is a constant).
#[inline(always)]
fn rotate_rows_about(m: &Matrix3<f64>, k: usize, c: f64, s: f64) -> Matrix3<f64> {
    match k {
        0 => rotate_rows::<1, 2>(m, c, s),
        1 => rotate_rows::<2, 0>(m, c, s),
        _ => rotate_rows::<0, 1>(m, c, s),
    }
}

/// E v for the rotation about e_k with E_II = E_JJ = c, E_IJ = s, E_JI = −s.
#[inline(always)]
fn rotate_about_axis(v: &Vector3<f64>, k: usize, c: f64, s: f64) -> Vector3<f64> {
    match k {
        0 => rotate_in_plane::<1, 2>(v, c, s),
        1 => rotate_in_plane::<2, 0>(v, c, s),
        _ => rotate_in_plane::<0, 1>(v, c, s),
    }
}

/// [`rotate_about_axis`] with the plane's indices known at compile time.
#[inline(always)]
fn rotate_in_plane<const I: usize, const J: usize>(
    v: &Vector3<f64>,
    c: f64,
    s: f64,
) -> Vector3<f64> {
    let mut out = *v;
    out[I] = c * v[I] + s * v[J];
    out[J] = -s * v[I] + c * v[J];
    out
}

/// Eᵀ v for the rotation of [`rotate_about_axis`].
#[inline(always)]
fn rotate_about_axis_tr(v: &Vector3<f64>, k: usize, c: f64, s: f64) -> Vector3<f64> {
    rotate_about_axis(v, k, c, -s)
}

/// a × (w e_k).
#[inline(always)]
fn cross_axis(a: &Vector3<f64>, k: usize, w: f64) -> Vector3<f64> {
    match k {
        0 => Vector3::new(0.0, a.z * w, -a.y * w),
        1 => Vector3::new(-a.z * w, 0.0, a.x * w),
        _ => Vector3::new(a.y * w, -a.x * w, 0.0),
    }
}

/// The rotation E = E_J E_T of `x_up` for a revolute body about ±e_k, applied factor by factor.
#[derive(Clone, Copy)]
struct UpRotation<'a> {
    k: usize,
    c: f64,
    s: f64,
    place: RotKind,
    place_rot: &'a Matrix3<f64>,
}

impl<'a> UpRotation<'a> {
    #[inline(always)]
    fn new(model: &'a Model, i: usize, k: usize, (c, s): (f64, f64)) -> Self {
        UpRotation {
            k,
            c,
            s,
            place: model.place_rot[i],
            place_rot: &model.placements[i].rot,
        }
    }

    /// E v.
    #[inline(always)]
    fn apply(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let w = match self.place {
            RotKind::Identity => *v,
            RotKind::Axis(k2, c2, s2) => rotate_about_axis(v, k2, c2, s2),
            RotKind::General => self.place_rot * v,
        };
        rotate_about_axis(&w, self.k, self.c, self.s)
    }

    /// Eᵀ v.
    #[inline(always)]
    fn apply_tr(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let w = rotate_about_axis_tr(v, self.k, self.c, self.s);
        match self.place {
            RotKind::Identity => w,
            RotKind::Axis(k2, c2, s2) => rotate_about_axis_tr(&w, k2, c2, s2),
            RotKind::General => self.place_rot.tr_mul(&w),
        }
    }

    /// X m for X = (E, r): [E ω; E (v − r × ω)].
    #[inline(always)]
    fn apply_motion(&self, r: &Vector3<f64>, shift: ShiftKind, m: &MotionVec) -> MotionVec {
        let lin = match shift {
            ShiftKind::None => m.lin,
            _ => m.lin - r.cross(&m.ang),
        };
        MotionVec {
            ang: self.apply(&m.ang),
            lin: self.apply(&lin),
        }
    }

    /// X⁻¹ m for X = (E, r): [Eᵀ ω; Eᵀ v + r × Eᵀ ω].
    #[inline(always)]
    fn inv_apply_motion(&self, r: &Vector3<f64>, shift: ShiftKind, m: &MotionVec) -> MotionVec {
        let ang = self.apply_tr(&m.ang);
        let lin = self.apply_tr(&m.lin);
        MotionVec {
            lin: match shift {
                ShiftKind::None => lin,
                _ => lin + r.cross(&ang),
            },
            ang,
        }
    }

    /// Xᵀ f for X = (E, r): [Eᵀ n + r × Eᵀ f; Eᵀ f].
    #[inline(always)]
    fn inv_apply_force(&self, r: &Vector3<f64>, shift: ShiftKind, f: &ForceVec) -> ForceVec {
        let lin = self.apply_tr(&f.lin);
        let ang = self.apply_tr(&f.ang);
        ForceVec {
            ang: match shift {
                ShiftKind::None => ang,
                _ => ang + r.cross(&lin),
            },
            lin,
        }
    }
}

/// Position and velocity stages: x_up, world transforms, body velocities v, velocity-product
/// accelerations c and body-axis gravity. `q`: nq entries, `v`: nv entries (panics on other lengths).
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) {
    kinematics::<true>(model, data, q, v);
}

/// The kinematics, with the world transforms (`WORLD_TOO`) or only what the dynamics use: a
/// hinge's (cos, ±sin), the other joints' body-to-parent transforms, body velocities and
/// velocity-product accelerations.
fn kinematics<const WORLD_TOO: bool>(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) {
    on_best_cpu(Kinematics::<WORLD_TOO> { model, data, q, v })
}

/// [`kinematics`] compiled where it is inlined (see [`on_best_cpu`]).
#[inline(always)]
fn kinematics_passes<const WORLD_TOO: bool>(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) {
    data.configured = false;
    data.world_valid = WORLD_TOO;
    for &i in &model.by_depth {
        if let (Kind::Revolute(_), Some((k, sign))) = (model.kinds[i], model.axis_index[i]) {
            match k {
                0 => revolute_kinematics::<0, WORLD_TOO>(model, data, q, v, i, sign),
                1 => revolute_kinematics::<1, WORLD_TOO>(model, data, q, v, i, sign),
                _ => revolute_kinematics::<2, WORLD_TOO>(model, data, q, v, i, sign),
            }
            continue;
        }
        let p = model.parents[i];
        let (xj, vj) = joint_motion(model.kinds[i], q, v, model.q_start[i], model.v_start[i]);
        let x_up = xj * model.placements[i];
        if WORLD_TOO {
            data.x_world[i] = if p == WORLD {
                x_up
            } else {
                x_up * data.x_world[p]
            };
        }
        let vi = if p == WORLD {
            vj
        } else {
            x_up.apply_motion(&data.v[p]) + vj
        };
        data.c[i] = vi.cross_motion(&vj);
        data.v[i] = vi;
        data.x_up[i] = x_up;
    }
}

/// [`forward_dynamics`] without the world transforms, for an integrator's stages, whose sensors
/// nobody reads: the same accelerations bit for bit, with `data`'s world transforms (and the
/// body-to-parent transforms of hinges about a body axis, which the passes take factor by
/// factor) left from before; the sensor read-outs and [`super::joint_reactions`] need a
/// [`forward_kinematics`] (or [`forward_dynamics`]) first, which debug builds check.
pub fn forward_dynamics_local(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    check_inputs(model, data, q, v, tau)?;
    kinematics::<false>(model, data, q, v);
    articulated_body(model, data, q, v, tau)
}

/// [`forward_kinematics`] where `data` holds the configuration `q` already
/// ([`Data::holds_configuration`], with its world transforms): only the velocity stage runs
/// again (body velocities v and velocity-product accelerations c from the kept transforms),
/// with the same values as the full stage; otherwise the full [`forward_kinematics`]. A following
/// [`forward_dynamics_from_kinematics`] then runs only the velocity passes of the dynamics.
pub fn kinematics_at_held_configuration(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) {
    if data.holds_configuration(q) && data.world_valid {
        velocity_kinematics(model, data, v);
    } else {
        forward_kinematics(model, data, q, v);
    }
}

/// The velocity stage alone, from the transforms `data` holds.
fn velocity_kinematics(model: &Model, data: &mut Data, v: &[f64]) {
    on_best_cpu(VelocityKinematics { model, data, v })
}

/// [`velocity_kinematics`] compiled where it is inlined (see [`on_best_cpu`]).
#[inline(always)]
fn velocity_kinematics_passes(model: &Model, data: &mut Data, v: &[f64]) {
    for &i in &model.by_depth {
        if let (Kind::Revolute(_), Some((k, sign))) = (model.kinds[i], model.axis_index[i]) {
            match k {
                0 => revolute_velocity::<0>(model, data, v, i, sign),
                1 => revolute_velocity::<1>(model, data, v, i, sign),
                _ => revolute_velocity::<2>(model, data, v, i, sign),
            }
            continue;
        }
        let p = model.parents[i];
        let vj = joint_velocity(model.kinds[i], v, model.v_start[i]);
        let vi = if p == WORLD {
            vj
        } else {
            data.x_up[i].apply_motion(&data.v[p]) + vj
        };
        data.c[i] = vi.cross_motion(&vj);
        data.v[i] = vi;
    }
}

/// The velocity part of [`revolute_kinematics`], from the joint's kept (cos, ±sin).
#[inline(always)]
fn revolute_velocity<const K: usize>(
    model: &Model,
    data: &mut Data,
    v: &[f64],
    i: usize,
    sign: f64,
) {
    let p = model.parents[i];
    let w = sign * v[model.v_start[i]];
    let vi = if p == WORLD {
        let mut ang = Vector3::zeros();
        ang[K] = w;
        MotionVec {
            ang,
            lin: Vector3::zeros(),
        }
    } else {
        let up = UpRotation::new(model, i, K, data.joint_cs[i]);
        let mut vi = up.apply_motion(&model.placements[i].trans, model.place_shift[i], &data.v[p]);
        vi.ang[K] += w;
        vi
    };
    data.c[i] = MotionVec {
        ang: cross_axis(&vi.ang, K, w),
        lin: cross_axis(&vi.lin, K, w),
    };
    data.v[i] = vi;
}

/// [`forward_kinematics`] of one revolute body about ±e_k of its joint frame: E_J mixes two rows
/// of the placement's rotation, v_J = ±q̇ e_k, and X_up's rotation is applied factor by factor.
#[inline(always)]
fn revolute_kinematics<const K: usize, const WORLD_TOO: bool>(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    i: usize,
    sign: f64,
) {
    let p = model.parents[i];
    let (sn, c) = crate::trig::sin_cos(q[model.q_start[i]]);
    let s = sign * sn;
    data.joint_cs[i] = (c, s);
    if WORLD_TOO {
        let place = &model.placements[i];
        let rot = rotate_rows_about(&place.rot, K, c, s);
        data.x_world[i] = if p == WORLD {
            Transform {
                rot,
                trans: place.trans,
            }
        } else {
            let xw_p = &data.x_world[p];
            // E_up E_world(p) = E_J (E_T E_world(p)): each factor about a coordinate axis mixes
            // two rows.
            let world_rot = match model.place_rot[i] {
                RotKind::Identity => rotate_rows_about(&xw_p.rot, K, c, s),
                RotKind::Axis(k2, c2, s2) => {
                    rotate_rows_about(&rotate_rows_about(&xw_p.rot, k2, c2, s2), K, c, s)
                }
                RotKind::General => rotate_rows_about(&(place.rot * xw_p.rot), K, c, s),
            };
            let world_trans = match model.place_shift[i] {
                ShiftKind::None => xw_p.trans,
                _ => xw_p.trans + xw_p.rot.tr_mul(&place.trans),
            };
            Transform {
                rot: world_rot,
                trans: world_trans,
            }
        };
        data.x_up[i] = Transform {
            rot,
            trans: place.trans,
        };
    }
    revolute_velocity::<K>(model, data, v, i, sign);
}

/// The passive generalized force of one 1-DOF joint at (q, q̇), N·m or N (see [`super::JointParams`]).
#[inline]
pub(crate) fn passive_force(p: &super::JointParams, q: f64, qd: f64) -> f64 {
    let mut tau = -p.stiffness * (q - p.rest) + p.preload - p.damping * qd;
    if let Some(lo) = p.lower
        && q < lo
    {
        tau += (-p.stop_stiffness * (q - lo) - p.stop_damping * qd).max(0.0);
    }
    if let Some(hi) = p.upper
        && q > hi
    {
        tau += (-p.stop_stiffness * (q - hi) - p.stop_damping * qd).min(0.0);
    }
    tau
}

/// Force stage, joint part: spring, preload, damper and stop forces of every 1-DOF joint into
/// `data.tau_passive` (zero for free joints).
#[inline(always)]
pub fn passive_forces(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) {
    for i in 1..model.n_bodies() {
        let (qi, vi) = (model.q_start[i], model.v_start[i]);
        match model.kinds[i] {
            Kind::Revolute(_) | Kind::Prismatic(_) => {
                data.tau_passive[vi] = passive_force(&model.params[i], q[qi], v[vi])
            }
            Kind::Free => data.tau_passive[vi..vi + 6]
                .iter_mut()
                .for_each(|t| *t = 0.0),
            Kind::Fixed | Kind::World => {}
        }
    }
}

/// Lower Cholesky factor of a 6×6 articulated inertia, with the reciprocals of the pivots stored
/// on its diagonal; on a pivot ≤ SINGULAR_PIVOT relative to its diagonal entry (or non-finite),
/// returns that relative pivot.
#[inline(always)]
fn cholesky6(a: &Matrix6<f64>) -> Result<Matrix6<f64>, f64> {
    let mut l = Matrix6::zeros();
    for j in 0..6 {
        let mut s = a[(j, j)];
        for k in 0..j {
            s -= l[(j, k)] * l[(j, k)];
        }
        let scale = a[(j, j)];
        if !(s.is_finite() && scale > 0.0 && s > SINGULAR_PIVOT * scale) {
            return Err(if scale > 0.0 { s / scale } else { s });
        }
        let d_inv = 1.0 / s.sqrt();
        l[(j, j)] = d_inv;
        for i in j + 1..6 {
            let mut t = a[(i, j)];
            for k in 0..j {
                t -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = t * d_inv;
        }
    }
    Ok(l)
}

/// Solves L Lᵀ x = b with L from [`cholesky6`] (reciprocal pivots on the diagonal).
#[inline(always)]
fn cholesky6_solve(l: &Matrix6<f64>, b: &Vector6<f64>) -> Vector6<f64> {
    let mut y = *b;
    for i in 0..6 {
        for k in 0..i {
            y[i] -= l[(i, k)] * y[k];
        }
        y[i] *= l[(i, i)];
    }
    for i in (0..6).rev() {
        for k in i + 1..6 {
            y[i] -= l[(k, i)] * y[k];
        }
        y[i] *= l[(i, i)];
    }
    y
}

/// Forward dynamics: kinematics, passive joint forces (spring, preload, damper, stops) and the
/// articulated-body algorithm; writes `data.qdd` (nv). `tau`: actuator forces (nv), N·m or N, free
/// joints a body-frame wrench [moment; force]. Uses `data.f_ext` as set by the caller (not cleared).
/// No allocation except in the error path.
pub fn forward_dynamics(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    check_inputs(model, data, q, v, tau)?;
    forward_kinematics(model, data, q, v);
    articulated_body(model, data, q, v, tau)
}

/// [`forward_dynamics`] for a caller that has run [`forward_kinematics`] (or
/// [`kinematics_at_held_configuration`]) on (q, v) already, e.g. to compute external loads from
/// the body velocities (blade-element aerodynamics) before the dynamics: the same passes,
/// without the kinematics again. `data` must hold the kinematics of exactly this (q, v). When it
/// also holds the articulated inertias at q (kinematics at a held configuration), only the
/// velocity passes run: see [`forward_dynamics_at_held_configuration`].
pub fn forward_dynamics_from_kinematics(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    check_inputs(model, data, q, v, tau)?;
    if data.configured {
        articulated_bias(model, data, q, v, tau)
    } else {
        articulated_body(model, data, q, v, tau)
    }
}

/// [`forward_dynamics`] reusing what depends on the configuration alone when `data` holds `q`
/// ([`Data::holds_configuration`]: the last forward dynamics on this model succeeded at exactly
/// this q): the transforms and articulated inertias are kept and only the velocities, the
/// passive and bias forces and the accelerations are computed again at (q, v, τ, f_ext), about a
/// third of the work. For a Jacobian's columns that move only velocities or controller states.
/// Otherwise all of [`forward_dynamics_local`]. Either way the world transforms are not
/// updated. The accelerations are `forward_dynamics`'s up to rounding: a revolute joint about a
/// body axis passes its bias force to its parent by another association of the same products,
/// Xᵀ (p + U u / D) + (Xᵀ I_red X)(X⁻¹ c).
pub fn forward_dynamics_at_held_configuration(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    check_inputs(model, data, q, v, tau)?;
    if data.holds_configuration(q) {
        velocity_kinematics(model, data, v);
        articulated_bias(model, data, q, v, tau)
    } else {
        kinematics::<false>(model, data, q, v);
        articulated_body(model, data, q, v, tau)
    }
}

/// The lengths of q, v and τ, and every input finite (f_ext included).
fn check_inputs(
    model: &Model,
    data: &Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    check_lengths(model, q, v, Some(tau))?;
    if all_finite(q) && all_finite(v) && all_finite(tau) && data.f_ext.iter().all(|f| f.is_finite())
    {
        return Ok(());
    }
    check_finite(model, "q", q, &model.q_owner)?;
    check_finite(model, "v", v, &model.v_owner)?;
    check_finite(model, "tau", tau, &model.v_owner)?;
    if let Some(i) = data.f_ext.iter().position(|f| !f.is_finite()) {
        return Err(DynamicsError::NonFinite {
            what: format!("f_ext[{i}] (body \"{}\")", model.body_name(i)),
        });
    }
    Ok(())
}

/// Passive forces and the three articulated-body passes, after the kinematics.
fn articulated_body(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    on_best_cpu(ArticulatedBody {
        model,
        data,
        q,
        v,
        tau,
        velocities_only: false,
    })
}

/// [`articulated_body`] compiled where it is inlined (see [`on_best_cpu`]).
#[inline(always)]
fn articulated_body_passes(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    // Pass 1: rigid inertias, and the joint and bias forces.
    joint_and_bias_forces::<true>(model, data, q, v, tau);

    // Pass 2 (leaves to root): articulated inertias and bias forces.
    // Deepest bodies first (children before parents), a parent's children by decreasing index.
    for &i in model.by_depth.iter().rev() {
        let p = model.parents[i];
        let vi = model.v_start[i];
        if let (Kind::Revolute(_), Some((k, sign))) = (model.kinds[i], model.axis_index[i]) {
            match k {
                0 => revolute_about_axis::<0>(model, data, i, sign)?,
                1 => revolute_about_axis::<1>(model, data, i, sign)?,
                _ => revolute_about_axis::<2>(model, data, i, sign)?,
            }
            continue;
        }
        match model.kinds[i] {
            Kind::Revolute(_) | Kind::Prismatic(_) => {
                let ia = &data.ia[i];
                let (u_vec, d, scale, sp) = match model.kinds[i] {
                    Kind::Revolute(s) => {
                        let u = ForceVec {
                            ang: ia.ang * s.into_inner(),
                            lin: ia.cross.tr_mul(&s),
                        };
                        (u, s.dot(&u.ang), ia.ang.trace(), s.dot(&data.pa[i].ang))
                    }
                    Kind::Prismatic(s) => {
                        let u = ForceVec {
                            ang: ia.cross * s.into_inner(),
                            lin: ia.lin * s.into_inner(),
                        };
                        (u, s.dot(&u.lin), ia.lin.trace(), s.dot(&data.pa[i].lin))
                    }
                    _ => unreachable!("matched 1-DOF kinds above"),
                };
                if !(d.is_finite()
                    && scale.is_finite()
                    && scale > 0.0
                    && d > SINGULAR_PIVOT * scale)
                {
                    let rel = if scale > 0.0 { d / scale } else { d };
                    return Err(DynamicsError::Singular {
                        body: model.body_name(i).to_string(),
                        pivot: rel,
                    });
                }
                let d_inv = 1.0 / d;
                let u = data.tau_total[vi] - sp;
                data.u_vec[i] = u_vec;
                data.d_inv[i] = d_inv;
                data.u[i] = u;
                if p != WORLD {
                    let mut ia_red = data.ia[i];
                    ia_red.sub_outer(&u_vec, d_inv);
                    let pa = data.pa[i] + ia_red.mul_motion(&data.c[i]) + u_vec * (u * d_inv);
                    let x = data.x_up[i];
                    let ia_p = ia_red.to_parent(&x);
                    data.ia[p] += ia_p;
                    let pa_p = x.inv_apply_force(&pa);
                    data.pa[p] += pa_p;
                }
            }
            Kind::Free => {
                let m = data.ia[i].to_matrix6();
                let l = cholesky6(&m).map_err(|pivot| DynamicsError::Singular {
                    body: model.body_name(i).to_string(),
                    pivot,
                })?;
                let t6 = Vector6::from_column_slice(&data.tau_total[vi..vi + 6]);
                let u6 = t6 - data.pa[i].to_vector6();
                data.chol[i] = l;
                data.u6[i] = u6;
                if p != WORLD {
                    // I^A − I^A (I^A)⁻¹ I^A = 0 and p^A + u = τ: only the joint force reaches the parent.
                    let pa_p = data.x_up[i].inv_apply_force(&ForceVec::from_vector6(&t6));
                    data.pa[p] += pa_p;
                }
            }
            Kind::Fixed => {
                if p != WORLD {
                    let x = data.x_up[i];
                    let pa = data.pa[i] + data.ia[i].mul_motion(&data.c[i]);
                    let ia_p = data.ia[i].to_parent(&x);
                    data.ia[p] += ia_p;
                    data.pa[p] += x.inv_apply_force(&pa);
                }
            }
            Kind::World => {}
        }
    }

    accelerations(model, data)?;
    data.configured_q.copy_from_slice(q);
    data.configured = true;
    Ok(())
}

/// The joint forces τ + τ_passive and every body's rigid bias force p = v ×* I v − f_ext (the
/// velocity-dependent part of pass 1), and with `INERTIAS` every body's rigid inertia as the
/// start of its articulated inertia.
#[inline(always)]
fn joint_and_bias_forces<const INERTIAS: bool>(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) {
    passive_forces(model, data, q, v);
    for k in 0..model.nv() {
        data.tau_total[k] = tau[k] + data.tau_passive[k];
    }
    if INERTIAS {
        // One copy of the whole table (a body at a time, each 216-byte copy was a call).
        data.ia.copy_from_slice(&model.inertias6);
    }
    for i in 1..model.n_bodies() {
        let vi = data.v[i];
        data.pa[i] = if model.massless[i] {
            // A massless link (a hinge between hinges): v ×* I v is zero.
            -data.f_ext[i]
        } else {
            vi.cross_force(&model.inertias[i].mul_motion(&vi)) - data.f_ext[i]
        };
    }
}

/// The passes of [`articulated_body`] that depend on the velocities, at the configuration
/// `data` holds: passive and bias forces, the bias forces' pass from the leaves with the kept
/// articulated inertias, and the accelerations.
fn articulated_bias(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    on_best_cpu(ArticulatedBody {
        model,
        data,
        q,
        v,
        tau,
        velocities_only: true,
    })
}

/// [`articulated_bias`] compiled where it is inlined (see [`on_best_cpu`]).
#[inline(always)]
fn articulated_bias_passes(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), DynamicsError> {
    joint_and_bias_forces::<false>(model, data, q, v, tau);
    for &i in model.by_depth.iter().rev() {
        let p = model.parents[i];
        let vi = model.v_start[i];
        if let (Kind::Revolute(_), Some((k, sign))) = (model.kinds[i], model.axis_index[i]) {
            match k {
                0 => revolute_bias::<0>(model, data, i, sign),
                1 => revolute_bias::<1>(model, data, i, sign),
                _ => revolute_bias::<2>(model, data, i, sign),
            }
            continue;
        }
        match model.kinds[i] {
            Kind::Revolute(s) | Kind::Prismatic(s) => {
                let sp = match model.kinds[i] {
                    Kind::Revolute(_) => s.dot(&data.pa[i].ang),
                    _ => s.dot(&data.pa[i].lin),
                };
                let u = data.tau_total[vi] - sp;
                data.u[i] = u;
                if p != WORLD {
                    let (u_vec, d_inv) = (data.u_vec[i], data.d_inv[i]);
                    let mut ia_red = data.ia[i];
                    ia_red.sub_outer(&u_vec, d_inv);
                    let pa = data.pa[i] + ia_red.mul_motion(&data.c[i]) + u_vec * (u * d_inv);
                    let pa_p = data.x_up[i].inv_apply_force(&pa);
                    data.pa[p] += pa_p;
                }
            }
            Kind::Free => {
                let t6 = Vector6::from_column_slice(&data.tau_total[vi..vi + 6]);
                data.u6[i] = t6 - data.pa[i].to_vector6();
                if p != WORLD {
                    let pa_p = data.x_up[i].inv_apply_force(&ForceVec::from_vector6(&t6));
                    data.pa[p] += pa_p;
                }
            }
            Kind::Fixed => {
                if p != WORLD {
                    let pa = data.pa[i] + data.ia[i].mul_motion(&data.c[i]);
                    let pa_p = data.x_up[i].inv_apply_force(&pa);
                    data.pa[p] += pa_p;
                }
            }
            Kind::World => {}
        }
    }
    accelerations(model, data)
}

/// The bias-force part of [`revolute_about_axis`] with its kept U, D and projected inertia,
/// which pass 2 left in the parent's axes: Xᵀ (p + I_red c + U u / D) as
/// Xᵀ (p + U u / D) + (Xᵀ I_red X)(X⁻¹ c).
#[inline(always)]
fn revolute_bias<const K: usize>(model: &Model, data: &mut Data, i: usize, sign: f64) {
    let p = model.parents[i];
    let u = data.tau_total[model.v_start[i]] - sign * data.pa[i].ang[K];
    data.u[i] = u;
    if p == WORLD {
        return;
    }
    let place = &model.placements[i];
    let shift = model.place_shift[i];
    let up = UpRotation::new(model, i, K, data.joint_cs[i]);
    let pa = data.pa[i] + data.u_vec[i] * (u * data.d_inv[i]);
    let c_parent = up.inv_apply_motion(&place.trans, shift, &data.c[i]);
    let pa_p = up.inv_apply_force(&place.trans, shift, &pa) + data.ia[i].mul_motion(&c_parent);
    data.pa[p] += pa_p;
}

/// Pass 3 of the articulated-body algorithm (root to leaves): the accelerations from U, D, u
/// (and the free joints' factors), with gravity as the base acceleration −g.
#[inline(always)]
fn accelerations(model: &Model, data: &mut Data) -> Result<(), DynamicsError> {
    data.gravity = model.gravity;
    data.a[WORLD] = MotionVec {
        ang: Vector3::zeros(),
        lin: -model.gravity,
    };
    for &i in &model.by_depth {
        let p = model.parents[i];
        let vi = model.v_start[i];
        if let (Kind::Revolute(_), Some((k, sign))) = (model.kinds[i], model.axis_index[i]) {
            match k {
                0 => revolute_acceleration::<0>(model, data, i, sign),
                1 => revolute_acceleration::<1>(model, data, i, sign),
                _ => revolute_acceleration::<2>(model, data, i, sign),
            }
            continue;
        }
        let a_in = data.x_up[i].apply_motion(&data.a[p]) + data.c[i];
        data.a[i] = match model.kinds[i] {
            Kind::Revolute(s) => {
                let qdd = (data.u[i] - data.u_vec[i].dot_motion(&a_in)) * data.d_inv[i];
                data.qdd[vi] = qdd;
                MotionVec {
                    ang: a_in.ang + s.into_inner() * qdd,
                    lin: a_in.lin,
                }
            }
            Kind::Prismatic(s) => {
                let qdd = (data.u[i] - data.u_vec[i].dot_motion(&a_in)) * data.d_inv[i];
                data.qdd[vi] = qdd;
                MotionVec {
                    ang: a_in.ang,
                    lin: a_in.lin + s.into_inner() * qdd,
                }
            }
            Kind::Free => {
                let rhs = data.u6[i] - data.ia[i].mul_motion(&a_in).to_vector6();
                let qdd = cholesky6_solve(&data.chol[i], &rhs);
                data.qdd[vi..vi + 6].copy_from_slice(qdd.as_slice());
                a_in + MotionVec::from_vector6(&qdd)
            }
            Kind::Fixed | Kind::World => a_in,
        };
    }
    if all_finite(&data.qdd) {
        return Ok(());
    }
    check_finite(model, "qdd", &data.qdd, &model.v_owner)
}

/// Pass 2 for a revolute joint about ±e_k of its body frame (every rotor hinge): U = I^A s is
/// ±(column k of Ī; row k of H), D = Ī_kk, and the joint rotation of X_upᵀ I^A X_up is a plane
/// congruence; the projected inertia is formed in place in `data.ia[i]` (pass 3 needs only U, D
/// and u of this body) and added to the parent's.
#[inline(always)]
fn revolute_about_axis<const K: usize>(
    model: &Model,
    data: &mut Data,
    i: usize,
    sign: f64,
) -> Result<(), DynamicsError> {
    let k = K;
    let p = model.parents[i];
    let (head, tail) = data.ia.split_at_mut(i);
    let ia = &mut tail[0];
    let u_vec = ForceVec {
        ang: Vector3::new(ia.ang[(0, k)], ia.ang[(1, k)], ia.ang[(2, k)]) * sign,
        lin: Vector3::new(ia.cross[(k, 0)], ia.cross[(k, 1)], ia.cross[(k, 2)]) * sign,
    };
    let d = ia.ang[(k, k)];
    let scale = ia.ang.trace();
    if !(d.is_finite() && scale.is_finite() && scale > 0.0 && d > SINGULAR_PIVOT * scale) {
        let rel = if scale > 0.0 { d / scale } else { d };
        return Err(DynamicsError::Singular {
            body: model.body_name(i).to_string(),
            pivot: rel,
        });
    }
    let d_inv = 1.0 / d;
    let u = data.tau_total[model.v_start[i]] - sign * data.pa[i].ang[k];
    data.u_vec[i] = u_vec;
    data.d_inv[i] = d_inv;
    data.u[i] = u;
    if p == WORLD {
        return Ok(());
    }
    ia.project_out_axis(k, &u_vec, d_inv);
    let pa = data.pa[i] + ia.mul_motion_projected(k, &data.c[i]) + u_vec * (u * d_inv);
    // X_up = rot(E_J) xlt(E_T r) rot(E_T): X_upᵀ I X_up turns I by the joint rotation about ±e_k,
    // shifts it by the offset in joint axes (along an axis for a hinge offset), then turns it by
    // the placement's rotation.
    let (c, s) = data.joint_cs[i];
    ia.rotate_projected(k, c, s);
    match model.place_shift[i] {
        ShiftKind::None => {}
        ShiftKind::Axis(k2, rho) => ia.shift_axis(k2, rho),
        ShiftKind::General => ia.shift(&model.place_trans_joint[i]),
    }
    match model.place_rot[i] {
        RotKind::Identity => {}
        RotKind::Axis(k2, c2, s2) => ia.rotate_axis(k2, c2, s2),
        RotKind::General => *ia = ia.rotated(&model.placements[i].rot),
    }
    let place = &model.placements[i];
    head[p] += *ia;
    let up = UpRotation::new(model, i, k, (c, s));
    let pa_p = up.inv_apply_force(&place.trans, model.place_shift[i], &pa);
    data.pa[p] += pa_p;
    Ok(())
}

/// Pass 3 for a revolute joint about ±e_K: q̈ = (u − Uᵀ a_in) / D and a = a_in ± q̈ e_K.
#[inline(always)]
fn revolute_acceleration<const K: usize>(model: &Model, data: &mut Data, i: usize, sign: f64) {
    let p = model.parents[i];
    let up = UpRotation::new(model, i, K, data.joint_cs[i]);
    let place = &model.placements[i];
    let a_in = up.apply_motion(&place.trans, model.place_shift[i], &data.a[p]) + data.c[i];
    let qdd = (data.u[i] - data.u_vec[i].dot_motion(&a_in)) * data.d_inv[i];
    data.qdd[model.v_start[i]] = qdd;
    let mut a = a_in;
    a.ang[K] += sign * qdd;
    data.a[i] = a;
}
