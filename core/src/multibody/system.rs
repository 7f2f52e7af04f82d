//! The multibody tree as an integrable [`System`] with x = [q; v].

use super::data::Data;
use super::dynamics::forward_dynamics_local;
use super::model::{Kind, Model};
use crate::integrate::{System, SystemError};

/// A model, its workspace and its actuator inputs, integrable with x = [q (nq); v (nv)] and the
/// tangent space [δq (nv); v (nv)] (see [`Model::integrate_configuration`]).
///
/// State names: `"<body>.q{k}"` for configuration entry k of the body's joint (free joints:
/// `q0..q2` position, then `qw, qx, qy, qz`), `"<body>.v{k}"` for velocities; tangent names are
/// `"<body>.dq{k}"` for free joints and the state names otherwise.
#[derive(Clone, Debug)]
pub struct MultibodySystem {
    /// The body tree.
    pub model: Model,
    /// Its workspace (set `data.f_ext` for external loads; they persist across steps). The
    /// derivatives run [`super::forward_dynamics_local`]: run [`super::forward_kinematics`]
    /// before reading positions or world-frame sensors from it.
    pub data: Data,
    /// Actuator generalized forces (nv), N·m or N, held constant by the integrator.
    pub tau: Vec<f64>,
}

impl MultibodySystem {
    /// Wraps `model` with a fresh workspace and zero actuator forces.
    pub fn new(model: Model) -> Self {
        let data = model.make_data();
        let tau = vec![0.0; model.nv()];
        MultibodySystem { model, data, tau }
    }

    /// The state [q; v] for configuration `q` (nq) and velocity `v` (nv).
    pub fn state(&self, q: &[f64], v: &[f64]) -> Vec<f64> {
        let mut x = Vec::with_capacity(q.len() + v.len());
        x.extend_from_slice(q);
        x.extend_from_slice(v);
        x
    }

    /// The neutral state: neutral configuration and zero velocity.
    pub fn neutral_state(&self) -> Vec<f64> {
        let q = self.model.neutral_configuration();
        self.state(&q, &vec![0.0; self.model.nv()])
    }

    fn dof_name(&self, body: usize, prefix: &str, k: usize) -> String {
        format!("{}.{prefix}{k}", self.model.body_name(body))
    }
}

impl System for MultibodySystem {
    fn state_len(&self) -> usize {
        self.model.nq() + self.model.nv()
    }

    fn derivative(&mut self, _t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        let nq = self.model.nq();
        let (q, v) = x.split_at(nq);
        forward_dynamics_local(&self.model, &mut self.data, q, v, &self.tau)
            .map_err(|e| SystemError(e.to_string()))?;
        let (dq, dv) = dxdt.split_at_mut(nq);
        self.model.configuration_rate(q, v, dq);
        dv.copy_from_slice(&self.data.qdd);
        Ok(())
    }

    fn project(&self, x: &mut [f64]) {
        let nq = self.model.nq();
        self.model.normalize_configuration(&mut x[..nq]);
    }

    fn tangent_len(&self) -> usize {
        2 * self.model.nv()
    }

    fn retract(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        self.model
            .integrate_configuration(&x[..nq], &dx[..nv], 1.0, &mut out[..nq]);
        for i in 0..nv {
            out[nq + i] = x[nq + i] + dx[nv + i];
        }
    }

    fn local_difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        self.model
            .difference_configuration(&x0[..nq], &x1[..nq], &mut out[..nv]);
        for i in 0..nv {
            out[nv + i] = x1[nq + i] - x0[nq + i];
        }
    }

    fn tangent_derivative(
        &mut self,
        _t: f64,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), SystemError> {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        let (q, v) = x.split_at(nq);
        forward_dynamics_local(&self.model, &mut self.data, q, v, &self.tau)
            .map_err(|e| SystemError(e.to_string()))?;
        // With the retraction of `integrate_configuration`, d/dt (q(t) ⊖ q(t0)) at t0 is v itself.
        out[..nv].copy_from_slice(v);
        out[nv..].copy_from_slice(&self.data.qdd);
        Ok(())
    }

    fn state_name(&self, i: usize) -> String {
        let nq = self.model.nq();
        if i < nq {
            let Some(body) = self.model.q_owner(i) else {
                return format!("x{i}");
            };
            let k = i - self.model.q_range(body).start;
            match (self.model.kinds[body], k) {
                (Kind::Free, 3) => format!("{}.qw", self.model.body_name(body)),
                (Kind::Free, 4) => format!("{}.qx", self.model.body_name(body)),
                (Kind::Free, 5) => format!("{}.qy", self.model.body_name(body)),
                (Kind::Free, 6) => format!("{}.qz", self.model.body_name(body)),
                _ => self.dof_name(body, "q", k),
            }
        } else {
            let j = i - nq;
            match self.model.v_owner(j) {
                Some(body) => self.dof_name(body, "v", j - self.model.v_range(body).start),
                None => format!("x{i}"),
            }
        }
    }

    fn tangent_name(&self, i: usize) -> String {
        let nv = self.model.nv();
        if i < nv {
            let Some(body) = self.model.v_owner(i) else {
                return format!("dx{i}");
            };
            let k = i - self.model.v_range(body).start;
            match self.model.kinds[body] {
                Kind::Free => self.dof_name(body, "dq", k),
                _ => self.dof_name(body, "q", k),
            }
        } else {
            match self.model.v_owner(i - nv) {
                Some(body) => self.dof_name(body, "v", i - nv - self.model.v_range(body).start),
                None => format!("dx{i}"),
            }
        }
    }
}
