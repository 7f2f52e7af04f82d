//! The body tree: joint types and parameters, the builder, and the immutable [`Model`].

use crate::spatial::{ArticulatedInertia, RigidInertia, Transform};
use core::ops::Range;
use nalgebra::{Unit, Vector3};

/// Index of a body in a [`Model`]; bodies are numbered parent before child.
pub type BodyId = usize;

/// The world (inertial frame) is body 0; the bodies added to the model are 1, 2, ….
pub const WORLD: BodyId = 0;

/// The joint that connects a body to its parent.
///
/// Generalized coordinates (q) and velocities (v) per joint:
///
/// | joint | q | v |
/// |---|---|---|
/// | `Free` | [x, y, z, qw, qx, qy, qz]: body origin in the joint frame (m), unit quaternion body → joint frame | [ω (3), v_O (3)]: angular velocity (rad/s) and velocity of the body origin (m/s), both relative to the joint frame and in body coordinates |
/// | `Revolute` | [θ]: rotation about the axis, rad | [θ̇], rad/s |
/// | `Prismatic` | [d]: displacement along the axis, m | [ḋ], m/s |
/// | `Fixed` | – | – |
#[derive(Clone, Debug, PartialEq)]
pub enum JointType {
    /// Six degrees of freedom: a unit quaternion plus a position.
    Free,
    /// Rotation about `axis` (joint frame; normalized when the body is added; right-hand rule).
    Revolute {
        /// Rotation axis, joint-frame coordinates (nonzero).
        axis: Vector3<f64>,
    },
    /// Translation along `axis` (joint frame; normalized when the body is added).
    Prismatic {
        /// Translation direction, joint-frame coordinates (nonzero).
        axis: Vector3<f64>,
    },
    /// Rigid attachment: no degree of freedom.
    Fixed,
}

impl JointType {
    /// Number of configuration entries (7, 1, 1, 0).
    pub fn nq(&self) -> usize {
        match self {
            JointType::Free => 7,
            JointType::Revolute { .. } | JointType::Prismatic { .. } => 1,
            JointType::Fixed => 0,
        }
    }

    /// Number of velocity entries (6, 1, 1, 0).
    pub fn nv(&self) -> usize {
        match self {
            JointType::Free => 6,
            JointType::Revolute { .. } | JointType::Prismatic { .. } => 1,
            JointType::Fixed => 0,
        }
    }
}

/// Passive and limit behavior of a 1-DOF joint (ignored for `Free` and `Fixed`).
///
/// Generalized passive force (N·m for revolute, N for prismatic):
/// τ_p = −k (q − q_rest) + τ_preload − c q̇ + τ_stop, with the stop law
/// τ_stop = max(0, −k_s (q − q_lo) − c_s q̇) below `lower` and min(0, −k_s (q − q_hi) − c_s q̇)
/// above `upper` (the stop pushes, never pulls), and zero between the limits.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct JointParams {
    /// Spring stiffness k, N·m/rad or N/m (≥ 0).
    pub stiffness: f64,
    /// Spring rest position q_rest, rad or m.
    pub rest: f64,
    /// Constant generalized force τ_preload, N·m or N.
    pub preload: f64,
    /// Damping c, N·m·s/rad or N·s/m (≥ 0).
    pub damping: f64,
    /// Lower stop q_lo, rad or m (None: no stop).
    pub lower: Option<f64>,
    /// Upper stop q_hi, rad or m (None: no stop; ≥ lower when both are set).
    pub upper: Option<f64>,
    /// Penalty stiffness k_s of the stops, N·m/rad or N/m (≥ 0).
    pub stop_stiffness: f64,
    /// Penalty damping c_s of the stops, N·m·s/rad or N·s/m (≥ 0).
    pub stop_damping: f64,
}

/// One body and the joint to its parent, as given to [`ModelBuilder::add_body`].
#[derive(Clone, Debug, PartialEq)]
pub struct BodySpec {
    /// Unique, nonempty name (used in errors and state names).
    pub name: String,
    /// Parent body: [`WORLD`] or a body added earlier.
    pub parent: BodyId,
    /// The joint to the parent.
    pub joint: JointType,
    /// Spring, damper, preload and stops of a 1-DOF joint.
    pub joint_params: JointParams,
    /// Joint frame relative to the parent body frame (at q = 0 the body frame is the joint frame).
    pub placement: Transform,
    /// Inertia in the body frame (the joint frame moved by the joint).
    pub inertia: RigidInertia,
}

/// A model that cannot be built; every variant names the body and the parameter.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A body name is empty.
    #[error("body {index}: name must not be empty")]
    EmptyName {
        /// Index the body would have had.
        index: BodyId,
    },
    /// A body name is used twice (or is the reserved "world").
    #[error("body name \"{name}\" is already used (names are unique; \"world\" is reserved)")]
    DuplicateName {
        /// The repeated name.
        name: String,
    },
    /// The parent is not the world or an earlier body.
    #[error(
        "body \"{body}\": parent = {parent} is outside the allowed range 0..={max} (parents come before children)"
    )]
    InvalidParent {
        /// The body being added.
        body: String,
        /// The parent index given.
        parent: BodyId,
        /// The largest allowed parent index.
        max: BodyId,
    },
    /// A revolute or prismatic axis is zero or non-finite.
    #[error("body \"{body}\": joint axis {axis:?} must be finite and nonzero")]
    InvalidAxis {
        /// The body.
        body: String,
        /// The axis given.
        axis: [f64; 3],
    },
    /// The inertia is unphysical.
    #[error("body \"{body}\": inertia invalid: {reason}")]
    InvalidInertia {
        /// The body.
        body: String,
        /// What is wrong.
        reason: &'static str,
    },
    /// A joint parameter is outside its range.
    #[error(
        "body \"{body}\": joint_params.{parameter} = {value} is outside the allowed range {allowed}"
    )]
    InvalidJointParam {
        /// The body.
        body: String,
        /// The field of [`JointParams`].
        parameter: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
    /// The placement is non-finite or its rotation is not a proper rotation.
    #[error("body \"{body}\": placement must be finite with an orthonormal, right-handed rotation")]
    InvalidPlacement {
        /// The body.
        body: String,
    },
    /// The gravity vector is non-finite.
    #[error("gravity = {gravity:?} must be finite (m/s^2)")]
    InvalidGravity {
        /// The gravity given.
        gravity: [f64; 3],
    },
    /// A body index is not in the model.
    #[error("body index {id} is outside the allowed range 1..={max}")]
    UnknownBody {
        /// The index given.
        id: BodyId,
        /// The largest body index.
        max: BodyId,
    },
    /// The model has no bodies.
    #[error("the model has no bodies (add at least one)")]
    NoBodies,
}

/// The joint kind with the axis as a unit vector, as the algorithms use it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kind {
    World,
    Free,
    Revolute(Unit<Vector3<f64>>),
    Prismatic(Unit<Vector3<f64>>),
    Fixed,
}

/// How a constant rotation E is applied cheaply (precomputed from the placements).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum RotKind {
    /// E = 1.
    Identity,
    /// A rotation about coordinate axis k with E_ii = E_jj = c, E_ij = s (see `ArticulatedInertia::rotate_axis`).
    Axis(usize, f64, f64),
    /// Any other rotation.
    General,
}

impl RotKind {
    fn classify(e: &nalgebra::Matrix3<f64>) -> RotKind {
        let tol = 1e-15;
        if (e - nalgebra::Matrix3::identity()).abs().max() <= tol {
            return RotKind::Identity;
        }
        for k in 0..3 {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            let axis_fixed = (e[(k, k)] - 1.0).abs() <= tol
                && e[(k, i)].abs() <= tol
                && e[(k, j)].abs() <= tol
                && e[(i, k)].abs() <= tol
                && e[(j, k)].abs() <= tol;
            if axis_fixed {
                return RotKind::Axis(k, e[(i, i)], e[(i, j)]);
            }
        }
        RotKind::General
    }
}

/// How a constant translation r is applied cheaply (precomputed from the placements).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum ShiftKind {
    /// r = 0.
    None,
    /// r = ρ e_k: (k, ρ).
    Axis(usize, f64),
    /// Any other translation.
    General,
}

impl ShiftKind {
    /// `None` only for r exactly zero (the passes then drop r, as `x_up` has it). Otherwise
    /// entries within 1e-15 of the largest count as zero: a rotated offset such as
    /// (cos ψ, sin ψ, 0) e at ψ = 90° carries a rounding residue (6e-17 e) that is not a model's
    /// intent.
    fn classify(r: &Vector3<f64>) -> ShiftKind {
        if *r == Vector3::zeros() {
            return ShiftKind::None;
        }
        let tol = 1e-15 * r.amax();
        let nonzero: Vec<usize> = (0..3).filter(|&k| r[k].abs() > tol).collect();
        match nonzero.as_slice() {
            [k] => ShiftKind::Axis(*k, r[*k]),
            _ => ShiftKind::General,
        }
    }
}

/// A unit axis that is ±e_k: (k, ±1).
fn coordinate_axis(u: &Vector3<f64>) -> Option<(usize, f64)> {
    (0..3).find_map(|k| {
        let others_zero = (0..3).filter(|&m| m != k).all(|m| u[m] == 0.0);
        (others_zero && u[k].abs() == 1.0).then_some((k, u[k]))
    })
}

/// The immutable body tree. Build with [`ModelBuilder`]; index 0 is the world.
#[derive(Clone, Debug)]
pub struct Model {
    pub(crate) names: Vec<String>,
    pub(crate) parents: Vec<BodyId>,
    pub(crate) joints: Vec<JointType>,
    pub(crate) kinds: Vec<Kind>,
    pub(crate) params: Vec<JointParams>,
    pub(crate) placements: Vec<Transform>,
    pub(crate) inertias: Vec<RigidInertia>,
    /// Whether each body has no mass and no rotational inertia (a link between hinges).
    pub(crate) massless: Vec<bool>,
    /// The rigid inertias as 6×6 block inertias (precomputed for ABA).
    pub(crate) inertias6: Vec<ArticulatedInertia>,
    pub(crate) q_start: Vec<usize>,
    pub(crate) v_start: Vec<usize>,
    /// Body owning each velocity entry.
    pub(crate) v_owner: Vec<BodyId>,
    /// Body owning each configuration entry.
    pub(crate) q_owner: Vec<BodyId>,
    /// Revolute axes that are ±e_k: (k, ±1), for the cheap joint rotation.
    pub(crate) axis_index: Vec<Option<(usize, f64)>>,
    /// Classification of each placement rotation.
    pub(crate) place_rot: Vec<RotKind>,
    /// Classification of each placement translation r written in the joint frame, E r: a hinge
    /// offset is along a body axis there however the hinge is turned on its parent (X_T = rot(E)
    /// xlt(r) = xlt(E r) rot(E)).
    pub(crate) place_shift: Vec<ShiftKind>,
    /// Each placement translation in the joint frame, E r, m.
    pub(crate) place_trans_joint: Vec<Vector3<f64>>,
    /// The bodies (world excluded) by increasing depth in the tree, by increasing index within a
    /// depth: every parent before its children, and bodies next to each other in the order are
    /// rarely parent and child, so the passes' successive bodies do not wait on each other.
    pub(crate) by_depth: Vec<BodyId>,
    pub(crate) nq: usize,
    pub(crate) nv: usize,
    pub(crate) gravity: Vector3<f64>,
}

/// Builds a [`Model`] body by body, checking each body as it is added.
#[derive(Clone, Debug)]
pub struct ModelBuilder {
    gravity: Vector3<f64>,
    bodies: Vec<BodySpec>,
}

fn check_params(body: &str, p: &JointParams) -> Result<(), ModelError> {
    let err = |parameter, value, allowed| {
        Err(ModelError::InvalidJointParam {
            body: body.to_string(),
            parameter,
            value,
            allowed,
        })
    };
    let nonneg = [
        ("stiffness", p.stiffness),
        ("damping", p.damping),
        ("stop_stiffness", p.stop_stiffness),
        ("stop_damping", p.stop_damping),
    ];
    for (name, value) in nonneg {
        if !(value.is_finite() && value >= 0.0) {
            return err(name, value, "[0, inf)");
        }
    }
    if !p.rest.is_finite() {
        return err("rest", p.rest, "finite");
    }
    if !p.preload.is_finite() {
        return err("preload", p.preload, "finite");
    }
    if let Some(lo) = p.lower
        && !lo.is_finite()
    {
        return err("lower", lo, "finite");
    }
    if let Some(hi) = p.upper
        && !hi.is_finite()
    {
        return err("upper", hi, "finite");
    }
    if let (Some(lo), Some(hi)) = (p.lower, p.upper)
        && hi < lo
    {
        return err("upper", hi, "[lower, inf)");
    }
    Ok(())
}

fn check_placement(x: &Transform) -> bool {
    if !x.is_finite() {
        return false;
    }
    let orth = (x.rot * x.rot.transpose() - nalgebra::Matrix3::identity())
        .abs()
        .max();
    orth < 1e-9 && x.rot.determinant() > 0.0
}

impl ModelBuilder {
    /// A new, empty tree with gravitational acceleration `gravity` (m/s², world frame; e.g.
    /// [0, 0, −9.81] for z up; zero turns gravity off).
    pub fn new(gravity: Vector3<f64>) -> Self {
        ModelBuilder {
            gravity,
            bodies: Vec::new(),
        }
    }

    /// Adds a body and returns its id (1 for the first body). The parent must already exist;
    /// axes are normalized; the name, inertia, placement and joint parameters are checked.
    pub fn add_body(&mut self, mut spec: BodySpec) -> Result<BodyId, ModelError> {
        let id = self.bodies.len() + 1;
        if spec.name.is_empty() {
            return Err(ModelError::EmptyName { index: id });
        }
        if spec.name == "world" || self.bodies.iter().any(|b| b.name == spec.name) {
            return Err(ModelError::DuplicateName { name: spec.name });
        }
        if spec.parent >= id {
            return Err(ModelError::InvalidParent {
                body: spec.name,
                parent: spec.parent,
                max: id - 1,
            });
        }
        match &mut spec.joint {
            JointType::Revolute { axis } | JointType::Prismatic { axis } => {
                let n = axis.norm();
                if !(n.is_finite() && n > 1e-12) {
                    return Err(ModelError::InvalidAxis {
                        body: spec.name,
                        axis: [axis.x, axis.y, axis.z],
                    });
                }
                *axis /= n;
                check_params(&spec.name, &spec.joint_params)?;
            }
            JointType::Free | JointType::Fixed => {}
        }
        if let Err(reason) = spec.inertia.check() {
            return Err(ModelError::InvalidInertia {
                body: spec.name,
                reason,
            });
        }
        if !check_placement(&spec.placement) {
            return Err(ModelError::InvalidPlacement { body: spec.name });
        }
        self.bodies.push(spec);
        Ok(id)
    }

    /// Finishes the tree: lays out q and v (bodies in order) and precomputes the model constants.
    pub fn build(self) -> Result<Model, ModelError> {
        if self.bodies.is_empty() {
            return Err(ModelError::NoBodies);
        }
        if !self.gravity.iter().all(|g| g.is_finite()) {
            return Err(ModelError::InvalidGravity {
                gravity: [self.gravity.x, self.gravity.y, self.gravity.z],
            });
        }
        let n = self.bodies.len() + 1;
        let mut m = Model {
            names: Vec::with_capacity(n),
            parents: Vec::with_capacity(n),
            joints: Vec::with_capacity(n),
            kinds: Vec::with_capacity(n),
            params: Vec::with_capacity(n),
            placements: Vec::with_capacity(n),
            inertias: Vec::with_capacity(n),
            inertias6: Vec::with_capacity(n),
            massless: Vec::with_capacity(n),
            q_start: Vec::with_capacity(n),
            v_start: Vec::with_capacity(n),
            v_owner: Vec::new(),
            q_owner: Vec::new(),
            axis_index: Vec::with_capacity(n),
            place_rot: Vec::with_capacity(n),
            place_shift: Vec::with_capacity(n),
            place_trans_joint: Vec::with_capacity(n),
            by_depth: Vec::with_capacity(n),
            nq: 0,
            nv: 0,
            gravity: self.gravity,
        };
        m.names.push("world".to_string());
        m.parents.push(WORLD);
        m.joints.push(JointType::Fixed);
        m.kinds.push(Kind::World);
        m.params.push(JointParams::default());
        m.placements.push(Transform::identity());
        m.inertias.push(RigidInertia::zero());
        m.inertias6.push(ArticulatedInertia::zero());
        m.massless.push(true);
        m.q_start.push(0);
        m.v_start.push(0);
        m.axis_index.push(None);
        m.place_rot.push(RotKind::Identity);
        m.place_shift.push(ShiftKind::None);
        m.place_trans_joint.push(Vector3::zeros());
        for (k, b) in self.bodies.into_iter().enumerate() {
            let id = k + 1;
            let kind = match &b.joint {
                JointType::Free => Kind::Free,
                JointType::Revolute { axis } => Kind::Revolute(Unit::new_unchecked(*axis)),
                JointType::Prismatic { axis } => Kind::Prismatic(Unit::new_unchecked(*axis)),
                JointType::Fixed => Kind::Fixed,
            };
            m.q_start.push(m.nq);
            m.v_start.push(m.nv);
            m.nq += b.joint.nq();
            m.nv += b.joint.nv();
            m.q_owner.extend(core::iter::repeat_n(id, b.joint.nq()));
            m.v_owner.extend(core::iter::repeat_n(id, b.joint.nv()));
            m.axis_index.push(match &b.joint {
                JointType::Revolute { axis } => coordinate_axis(axis),
                _ => None,
            });
            m.place_rot.push(RotKind::classify(&b.placement.rot));
            let trans_joint = b.placement.rot * b.placement.trans;
            m.place_shift.push(ShiftKind::classify(&trans_joint));
            m.place_trans_joint.push(trans_joint);
            m.names.push(b.name);
            m.parents.push(b.parent);
            m.joints.push(b.joint);
            m.kinds.push(kind);
            m.params.push(b.joint_params);
            m.placements.push(b.placement);
            m.massless.push(b.inertia == RigidInertia::zero());
            m.inertias6.push(b.inertia.to_articulated());
            m.inertias.push(b.inertia);
        }
        let mut depth = vec![0usize; n];
        for i in 1..n {
            depth[i] = depth[m.parents[i]] + 1;
        }
        m.by_depth = (1..n).collect();
        m.by_depth.sort_by_key(|&i| (depth[i], i));
        Ok(m)
    }
}

impl Model {
    /// Number of configuration entries.
    pub fn nq(&self) -> usize {
        self.nq
    }

    /// Number of velocity entries (degrees of freedom).
    pub fn nv(&self) -> usize {
        self.nv
    }

    /// Number of bodies including the world.
    pub fn n_bodies(&self) -> usize {
        self.names.len()
    }

    /// Name of body `id` ("world" for 0). Panics if `id >= n_bodies()`.
    pub fn body_name(&self, id: BodyId) -> &str {
        &self.names[id]
    }

    /// The id of the body called `name`, if any ("world" gives [`WORLD`]).
    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.names.iter().position(|n| n == name)
    }

    /// Parent of body `id` (the world's parent is the world). Panics if `id >= n_bodies()`.
    pub fn parent(&self, id: BodyId) -> BodyId {
        self.parents[id]
    }

    /// The joint of body `id` (axes normalized; the world reports `Fixed`). Panics if out of range.
    pub fn joint_type(&self, id: BodyId) -> &JointType {
        &self.joints[id]
    }

    /// Passive parameters of body `id`'s joint. Panics if out of range.
    pub fn joint_params(&self, id: BodyId) -> &JointParams {
        &self.params[id]
    }

    /// Replaces the passive parameters of body `id`'s joint (checked as in `add_body`).
    pub fn set_joint_params(&mut self, id: BodyId, params: JointParams) -> Result<(), ModelError> {
        self.check_id(id)?;
        check_params(&self.names[id], &params)?;
        self.params[id] = params;
        Ok(())
    }

    /// The inertia of body `id` in its body frame. Panics if out of range.
    pub fn inertia(&self, id: BodyId) -> &RigidInertia {
        &self.inertias[id]
    }

    /// The joint placement of body `id` in its parent frame. Panics if out of range.
    pub fn placement(&self, id: BodyId) -> &Transform {
        &self.placements[id]
    }

    /// Gravitational acceleration, m/s², world frame.
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// Sets the gravitational acceleration (m/s², world frame, finite; zero turns gravity off).
    pub fn set_gravity(&mut self, gravity: Vector3<f64>) -> Result<(), ModelError> {
        if !gravity.iter().all(|g| g.is_finite()) {
            return Err(ModelError::InvalidGravity {
                gravity: [gravity.x, gravity.y, gravity.z],
            });
        }
        self.gravity = gravity;
        Ok(())
    }

    /// Total mass of all bodies, kg.
    pub fn total_mass(&self) -> f64 {
        self.inertias.iter().map(|i| i.mass).sum()
    }

    /// Range of body `id`'s entries in q (empty for fixed joints and the world). Panics if out of range.
    pub fn q_range(&self, id: BodyId) -> Range<usize> {
        let s = self.q_start[id];
        s..s + if id == WORLD { 0 } else { self.joints[id].nq() }
    }

    /// Range of body `id`'s entries in v (empty for fixed joints and the world). Panics if out of range.
    pub fn v_range(&self, id: BodyId) -> Range<usize> {
        let s = self.v_start[id];
        s..s + if id == WORLD { 0 } else { self.joints[id].nv() }
    }

    /// The body whose joint owns velocity entry `i` (`i < nv`).
    pub fn v_owner(&self, i: usize) -> Option<BodyId> {
        self.v_owner.get(i).copied()
    }

    /// The body whose joint owns configuration entry `i` (`i < nq`).
    pub fn q_owner(&self, i: usize) -> Option<BodyId> {
        self.q_owner.get(i).copied()
    }

    pub(crate) fn check_id(&self, id: BodyId) -> Result<(), ModelError> {
        if id == WORLD || id >= self.n_bodies() {
            Err(ModelError::UnknownBody {
                id,
                max: self.n_bodies() - 1,
            })
        } else {
            Ok(())
        }
    }
}
