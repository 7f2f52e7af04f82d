//! Output channels (sensors) and body poses of the [`Helicopter`].

use super::build::RotorLayout;
use super::labels::{BodyKind, BodyPose};
use super::system::{Evaluation, Helicopter, euler_zyx};
use crate::integrate::SystemError;
use crate::multibody::{forward_kinematics, joint_reactions};
use nalgebra::Vector3;
use std::f64::consts::TAU;

/// Where channel values go: names (once, at construction) or values (every sample, no allocation).
enum Sink<'a> {
    Names(&'a mut Vec<String>, &'a mut Vec<&'static str>),
    Values(&'a mut [f64], usize),
}

impl Sink<'_> {
    fn put(&mut self, name: impl FnOnce() -> String, unit: &'static str, value: f64) {
        match self {
            Sink::Names(n, u) => {
                n.push(name());
                u.push(unit);
            }
            Sink::Values(out, i) => {
                out[*i] = value;
                *i += 1;
            }
        }
    }
}

/// The blade hinge channels of rotor `r`; a locked feather hinge of a rotor with aerodynamics
/// reports the swashplate's command (what its air sees, `collective_in` included).
fn blade_channels(
    sink: &mut Sink,
    r: &RotorLayout,
    prefix: &'static str,
    lag: bool,
    (q, v, c): (&[f64], &[f64], &[f64]),
    collective_in: f64,
) {
    let sw = r.setting(c);
    for (i, b) in r.blades.iter().enumerate() {
        let n = i + 1;
        let mut hinge = |name: &'static str, dof: Option<super::build::Dof>, locked: f64| {
            let (a, w) = dof.map_or((locked, 0.0), |d| (q[d.q], v[d.v]));
            sink.put(|| format!("{prefix}{n}_{name}"), "rad", a);
            sink.put(|| format!("{prefix}{n}_{name}_rate"), "rad/s", w);
        };
        hinge("flap", b.flap, b.params.flap0);
        if lag {
            hinge("lag", b.lag, b.params.lag0);
        }
        let locked_pitch = if r.aero.is_some() {
            r.pitch_command(i, q, &sw, collective_in)
        } else {
            b.fixed_pitch
        };
        hinge("feather", b.feather, locked_pitch);
    }
}

/// The tip-path plane of a rotor of three or more blades, from the blade flap angles by the
/// multi-blade transform: β0 = Σβ_k/N (coning), and β = β0 − a1 cos ψ − b1 sin ψ with ψ from
/// the tail: a1 = −(2/N)Σβ_k cos ψ_k (tilt back), b1 = −(2/N)Σβ_k sin ψ_k (tilt toward ψ = 90°,
/// the advancing side in forward flight along the nose).
fn tip_path_plane(sink: &mut Sink, r: &RotorLayout, q: &[f64]) {
    let n = r.blades.len();
    if n < 3 || r.blades.iter().all(|b| b.flap.is_none()) {
        return;
    }
    let (mut b0, mut bc, mut bs) = (0.0, 0.0, 0.0);
    for (k, b) in r.blades.iter().enumerate() {
        let beta = b.flap.map_or(b.params.flap0, |d| q[d.q]);
        let psi = q[r.hub.q] + TAU * k as f64 / n as f64 - std::f64::consts::PI;
        b0 += beta;
        bc += beta * psi.cos();
        bs += beta * psi.sin();
    }
    let nf = n as f64;
    sink.put(|| "tpp_coning".into(), "rad", b0 / nf);
    sink.put(|| "tpp_a1".into(), "rad", -2.0 * bc / nf);
    sink.put(|| "tpp_b1".into(), "rad", -2.0 * bs / nf);
}

/// Thrust, power and inflow of a rotor with aerodynamics on.
fn aero_channels(
    sink: &mut Sink,
    prefix: &'static str,
    layout: &super::aero::RotorAeroLayout,
    a: &super::aero::RotorAeroState,
) {
    sink.put(|| format!("{prefix}_thrust"), "N", a.thrust);
    sink.put(|| format!("{prefix}_power"), "W", a.power);
    sink.put(|| format!("{prefix}_inflow"), "m/s", a.inflow);
    if layout.gradient {
        sink.put(|| format!("{prefix}_inflow_lat"), "m/s", a.inflow_lateral);
        sink.put(
            || format!("{prefix}_inflow_long"),
            "m/s",
            a.inflow_longitudinal,
        );
    }
}

impl Helicopter {
    /// Names and units of the channels, in [`Helicopter::sample`] order.
    pub(crate) fn channel_layout(&mut self) -> (Vec<String>, Vec<&'static str>) {
        let (mut names, mut units) = (Vec::new(), Vec::new());
        let x = self.initial_state();
        let mut sink = Sink::Names(&mut names, &mut units);
        self.write_channels(0.0, &x, &mut sink);
        (names, units)
    }

    /// Channel names (see the module documentation for their meaning).
    pub fn channel_names(&self) -> &[String] {
        &self.channel_names
    }

    /// Channel units, in [`Helicopter::channel_names`] order.
    pub fn channel_units(&self) -> &[&'static str] {
        &self.channel_units
    }

    /// Evaluates every channel at time `t` (s) and state `x` into `out` (one value per channel).
    pub fn sample(&mut self, t: f64, x: &[f64], out: &mut [f64]) -> Result<(), SystemError> {
        let mut scratch = std::mem::take(&mut self.scratch);
        let r = self.sample_into(t, x, out, &mut scratch);
        self.scratch = scratch;
        r
    }

    /// As [`Helicopter::sample`], leaving dx/dt at (t, x) in `dxdt` (the evaluation the channels
    /// read: it is the derivative, without the lag guard of
    /// [`crate::integrate::System::derivative`]).
    pub(crate) fn sample_into(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
        dxdt: &mut [f64],
    ) -> Result<(), SystemError> {
        self.evaluate_unguarded(t, x, dxdt, false, Evaluation::Sensors)?;
        joint_reactions(&self.model, &mut self.data);
        let mut sink = Sink::Values(out, 0);
        self.write_channels(t, x, &mut sink);
        Ok(())
    }

    /// Writes the channels from the workspace (valid after evaluate + joint_reactions).
    fn write_channels(&self, t: f64, x: &[f64], sink: &mut Sink) {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        let (q, v) = (&x[..nq], &x[nq..nq + nv]);
        let d = &self.data;
        let l = &self.layout;
        sink.put(|| "time".into(), "s", t);
        sink.put(|| "omega".into(), "rad/s", v[l.main.hub.v]);
        sink.put(|| "omega_ref".into(), "rad/s", self.last.omega_ref);
        sink.put(|| "azimuth".into(), "rad", q[l.main.hub.q].rem_euclid(TAU));
        sink.put(|| "torque".into(), "N·m", self.last.torque);
        if let Some(tail) = &l.tail {
            sink.put(|| "tail_omega".into(), "rad/s", v[tail.hub.v]);
            sink.put(
                || "tail_omega_ref".into(),
                "rad/s",
                self.last.tail_omega_ref,
            );
            sink.put(|| "tail_torque".into(), "N·m", self.last.tail_torque);
        }
        let c = &x[nq + nv..];
        blade_channels(sink, &l.main, "blade", true, (q, v, c), self.inputs[1]);
        if let Some(tail) = &l.tail {
            blade_channels(sink, tail, "tail_blade", false, (q, v, c), self.inputs[3]);
        }
        if let Some(a) = &l.main.aero {
            let st = &self.last.main_aero;
            aero_channels(sink, "rotor", a, st);
            sink.put(|| "advance_ratio".into(), "–", st.advance_ratio);
            // The classical formulas beside the simulation, at the current collective and flow.
            let theta = l.main.setting(c).collective + self.inputs[1];
            let mt = a.momentum_theory(theta, st);
            let area = std::f64::consts::PI * a.radius * a.radius;
            let dynamic = self.rho * area * st.tip_speed * st.tip_speed;
            sink.put(|| "rotor_thrust_bemt".into(), "N", mt.thrust * dynamic);
            sink.put(
                || "rotor_power_bemt".into(),
                "W",
                mt.power * dynamic * st.tip_speed,
            );
            tip_path_plane(sink, &l.main, q);
        }
        if let Some(a) = l.tail.as_ref().and_then(|t| t.aero.as_ref()) {
            aero_channels(sink, "tail", a, &self.last.tail_aero);
        }
        let s = l.support;
        let rs = d.body_rotation(s);
        let pos = d.body_position(s);
        let att = euler_zyx(&rs);
        let vel = d.point_velocity(s, Vector3::zeros());
        let w_b = rs.transpose() * d.body_angular_velocity(s);
        for (k, n) in ["x", "y", "z"].into_iter().enumerate() {
            sink.put(|| format!("fus_{n}"), "m", pos[k]);
        }
        for (k, n) in ["roll", "pitch", "yaw"].into_iter().enumerate() {
            sink.put(|| format!("fus_{n}"), "rad", att[k]);
        }
        for (k, n) in ["vx", "vy", "vz"].into_iter().enumerate() {
            sink.put(|| format!("fus_{n}"), "m/s", vel[k]);
        }
        for (k, n) in ["p", "q", "r"].into_iter().enumerate() {
            sink.put(|| format!("fus_{n}"), "rad/s", w_b[k]);
        }
        let g = Vector3::new(0.0, 0.0, -self.scenario.run.gravity);
        let f = &self.params.fuselage;
        for (name, p) in [
            ("acc_cg", Vector3::zeros()),
            ("acc_pt", Vector3::new(f.sensor_x, f.sensor_y, f.sensor_z)),
        ] {
            let a = rs.transpose() * (d.point_acceleration(s, p) - g);
            for (k, n) in ["x", "y", "z"].into_iter().enumerate() {
                sink.put(|| format!("{name}_{n}"), "m/s²", a[k]);
            }
        }
        // The load the rotor applies to its support at the hub center: −(support on hub).
        let hub = l.main.hub.body;
        let r_sh = rs.transpose() * d.body_rotation(hub);
        let react = d.reaction(hub);
        let force = -(r_sh * react.lin);
        let moment = -(r_sh * react.ang);
        for (k, n) in ["fx", "fy", "fz"].into_iter().enumerate() {
            sink.put(|| format!("hub_{n}"), "N", force[k]);
        }
        for (k, n) in ["mx", "my", "mz"].into_iter().enumerate() {
            sink.put(|| format!("hub_{n}"), "N·m", moment[k]);
        }
        if l.main.aero.is_some() {
            // The same load in the hub's own axes, turning with it (blade 1 along +x).
            for (k, n) in ["fx", "fy", "fz"].into_iter().enumerate() {
                sink.put(|| format!("hub_rot_{n}"), "N", -react.lin[k]);
            }
            for (k, n) in ["mx", "my", "mz"].into_iter().enumerate() {
                sink.put(|| format!("hub_rot_{n}"), "N·m", -react.ang[k]);
            }
        }
    }

    /// World poses and visual boxes of the fuselage (or stand carriages), hubs and blades in
    /// state `x`, written into `out` (cleared first).
    pub fn body_poses(&mut self, x: &[f64], out: &mut Vec<BodyPose>) {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        forward_kinematics(&self.model, &mut self.data, &x[..nq], &x[nq..nq + nv]);
        out.clear();
        let d = &self.data;
        let f = &self.params.fuselage;
        let hub_r = self.layout.main.hub_radius;
        for id in 1..self.model.n_bodies() {
            let pose = |kind, size: Vector3<f64>, center| BodyPose {
                kind,
                position: d.body_position(id),
                rotation: d.body_rotation(id),
                size,
                center,
            };
            match self.layout.body_kinds[id] {
                Some(BodyKind::Fuselage) => {
                    out.push(pose(
                        BodyKind::Fuselage,
                        Vector3::new(f.length, f.width, f.height),
                        Vector3::zeros(),
                    ));
                }
                Some(k @ BodyKind::Carriage { .. }) => {
                    out.push(pose(
                        k,
                        Vector3::new(4.0 * hub_r, 4.0 * hub_r, 0.4 * hub_r),
                        Vector3::new(0.0, 0.0, -0.3 * hub_r),
                    ));
                }
                Some(k @ BodyKind::Hub { rotor }) => {
                    let r = match rotor {
                        super::labels::RotorKind::Main => hub_r,
                        super::labels::RotorKind::Tail => {
                            self.layout.tail.as_ref().map_or(hub_r, |t| t.hub_radius)
                        }
                    };
                    out.push(pose(
                        k,
                        Vector3::new(2.0 * r, 2.0 * r, 0.5 * r),
                        Vector3::zeros(),
                    ));
                }
                _ => {}
            }
        }
        for r in std::iter::once(&self.layout.main).chain(self.layout.tail.as_ref()) {
            for (index, b) in r.blades.iter().enumerate() {
                let rb = d.body_rotation(b.body);
                let p = b.params;
                out.push(BodyPose {
                    kind: BodyKind::Blade {
                        rotor: r.kind,
                        index,
                    },
                    position: d.point_position(b.body, b.to_blade.trans),
                    rotation: rb * b.to_blade.rot_child_to_parent(),
                    size: Vector3::new(p.length, p.chord, 0.12 * p.chord),
                    center: Vector3::new(p.length / 2.0, 0.0, 0.0),
                });
            }
        }
    }
}
