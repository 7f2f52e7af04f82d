//! Energy and momentum of the whole tree.

use super::data::Data;
use super::model::{Kind, Model};
use nalgebra::Vector3;

/// Kinetic energy Σ ½ v_iᵀ I_i v_i, J (after `forward_kinematics`).
pub fn kinetic_energy(model: &Model, data: &Data) -> f64 {
    (1..model.n_bodies())
        .map(|i| model.inertias[i].kinetic_energy(&data.v[i]))
        .sum()
}

/// Potential energy, J: gravity −Σ m_i g · c_i (c_i the world center of mass; zero at the world
/// origin) plus, per 1-DOF joint, the spring ½ k (q − q_rest)², the preload −τ_preload q and the
/// stop springs ½ k_s (q − q_lim)² past a limit. Uses the positions of the last
/// `forward_kinematics` and the joint values in `q` (nq).
pub fn potential_energy(model: &Model, data: &Data, q: &[f64]) -> f64 {
    let g = model.gravity;
    let mut e = 0.0;
    for i in 1..model.n_bodies() {
        let inertia = &model.inertias[i];
        e -= inertia.mass * g.dot(&data.point_position(i, inertia.com));
        if let Kind::Revolute(_) | Kind::Prismatic(_) = model.kinds[i] {
            let p = &model.params[i];
            let x = q[model.q_start[i]];
            e += 0.5 * p.stiffness * (x - p.rest).powi(2) - p.preload * x;
            if let Some(lo) = p.lower
                && x < lo
            {
                e += 0.5 * p.stop_stiffness * (x - lo).powi(2);
            }
            if let Some(hi) = p.upper
                && x > hi
            {
                e += 0.5 * p.stop_stiffness * (x - hi).powi(2);
            }
        }
    }
    e
}

/// Total linear momentum (kg·m/s) and angular momentum about the world origin (kg·m²/s), both in
/// world axes (after `forward_kinematics`).
pub fn total_momentum(model: &Model, data: &Data) -> (Vector3<f64>, Vector3<f64>) {
    let mut lin = Vector3::zeros();
    let mut ang = Vector3::zeros();
    for i in 1..model.n_bodies() {
        let h = model.inertias[i].mul_motion(&data.v[i]);
        let hw = data.world(i).inv_apply_force(&h);
        lin += hw.lin;
        ang += hw.ang;
    }
    (lin, ang)
}

/// World position of the center of mass of all bodies, m (after `forward_kinematics`; the
/// world origin when the total mass is zero).
pub fn center_of_mass(model: &Model, data: &Data) -> Vector3<f64> {
    let mut m = 0.0;
    let mut s = Vector3::zeros();
    for i in 1..model.n_bodies() {
        let inertia = &model.inertias[i];
        m += inertia.mass;
        s += data.point_position(i, inertia.com) * inertia.mass;
    }
    if m > 0.0 { s / m } else { Vector3::zeros() }
}
