//! The [`Helicopter`]: the multibody tree of a scenario plus its controllers, as an
//! integrable [`System`] with x = [q (nq); v (nv); controller states (nc)].

use super::aero::{RotorAeroState, rotor_loads};
use super::build::{Layout, RotorLayout, build, controller_labels};
use super::labels::{BodyKind, DofLabel, RotorKind, TangentLabel};
use crate::control::{Pid, PidState};
use crate::integrate::{System, SystemError};
use crate::multibody::{
    Data, DynamicsError, Model, forward_dynamics, forward_dynamics_at_held_configuration,
    forward_dynamics_from_kinematics, forward_dynamics_local, forward_kinematics,
    kinematics_at_held_configuration, total_momentum,
};
use crate::scenario::{
    GearAxis, HelicopterParams, HoldAxis, Mount, Scenario, ScenarioError, SpeedMode,
};
use crate::spatial::ForceVec;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use std::f64::consts::PI;

/// Lag angle (rad) past which a blade with free flap, lag and feather hinges stops the run:
/// at ±90° the feather axis lies along the flap axis and the mass matrix is singular.
pub const LAG_GUARD: f64 = 85.0 * PI / 180.0;

/// Flap or lag angle (rad) past which any free hinge stops the run: beyond ±90° a blade has
/// left every physical range (real hinges have stops well inside it), e.g. blades spinning
/// through full turns about their lag hinges in ground resonance.
pub const HINGE_GUARD: f64 = 90.0 * PI / 180.0;
/// The words with which the hinge guard's message turns to its guess of a cause (a spring or
/// damper too weak), a guess that holds for a step small enough for the model:
/// `analysis::stop_message` leaves the guess out where the step explains the stop.
pub const HINGE_GUARD_GUESS: &str = " motion grew without bound: ";

/// The helicopter section of scenario `s`, or an error naming the model it builds instead.
pub(crate) fn helicopter_params(s: &Scenario) -> Result<&HelicopterParams, ScenarioError> {
    s.helicopter().ok_or_else(|| ScenarioError::Inconsistent {
        key: s.kind().section().into(),
        value: s.name.clone(),
        reason: format!(
            "the scenario builds the {}, not the helicopter",
            s.kind().title()
        ),
    })
}

/// The helicopter's live parameters (see [`Helicopter::set_live`]).
pub const LIVE_KEYS: &[&str] = &[
    "rotor.collective",
    "rotor.swashplate.cyclic_c",
    "rotor.swashplate.cyclic_s",
    "rotor.swashplate.hhc_amplitude",
    "rotor.swashplate.hhc_phase",
    "rotor.speed.omega_set",
    "tail_rotor.collective",
    "air.wind_x",
    "air.wind_y",
    "air.wind_z",
];

/// Wraps an angle to (−π, π].
pub(crate) fn wrap(a: f64) -> f64 {
    let r = a.rem_euclid(2.0 * PI);
    if r > PI { r - 2.0 * PI } else { r }
}

/// Roll, pitch, yaw (Z-Y-X Euler angles, rad) of a rotation body → world.
pub(crate) fn euler_zyx(r: &Matrix3<f64>) -> [f64; 3] {
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let pitch = (-r[(2, 0)]).clamp(-1.0, 1.0).asin();
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    [roll, pitch, yaw]
}

/// Euler-angle rates from body rates ω_b = (p, q, r), rad/s.
fn euler_rates(roll: f64, pitch: f64, w: &Vector3<f64>) -> [f64; 3] {
    let (sr, cr) = crate::trig::sin_cos(roll);
    let cp = pitch.cos().max(1e-9);
    let tp = pitch.tan();
    [
        w.x + (w.y * sr + w.z * cr) * tp,
        w.y * cr - w.z * sr,
        (w.y * sr + w.z * cr) / cp,
    ]
}

/// Quantities of the last evaluation, for the channels.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Evaluated {
    pub omega_ref: f64,
    pub torque: f64,
    pub tail_omega_ref: f64,
    pub tail_torque: f64,
    /// The main and tail rotors' aerodynamics (zero when off).
    pub main_aero: RotorAeroState,
    pub tail_aero: RotorAeroState,
}

/// The articulated helicopter of a scenario (see the module documentation for the tree, the
/// equations and the channels).
#[derive(Clone, Debug)]
pub struct Helicopter {
    pub(crate) scenario: Scenario,
    pub(crate) params: HelicopterParams,
    pub(crate) model: Model,
    pub(crate) data: Data,
    pub(crate) tau: Vec<f64>,
    pub(crate) layout: Layout,
    pub(crate) dof_labels: Vec<DofLabel>,
    pub(crate) inputs: Vec<f64>,
    pub(crate) input_names: Vec<&'static str>,
    pub(crate) holds: [HoldAxis; 6],
    pub(crate) gear: [GearAxis; 6],
    pub(crate) mount: Mount,
    pub(crate) last: Evaluated,
    pub(crate) scratch: Vec<f64>,
    pub(crate) channel_names: Vec<String>,
    pub(crate) channel_units: Vec<&'static str>,
    /// The air velocity, m/s, world axes, and density, kg/m³.
    pub(crate) wind: Vector3<f64>,
    pub(crate) rho: f64,
}

/// Index of the first fuselage-force input in [`Helicopter::input_names`] order.
fn force_input_start(tail: bool) -> usize {
    if tail { 4 } else { 2 }
}

impl Helicopter {
    /// Builds the helicopter of scenario `s` (validated first).
    pub fn new(s: &Scenario) -> Result<Self, ScenarioError> {
        s.validate()?;
        let hp = helicopter_params(s)?;
        let (model, layout, dof_labels) = build(s)?;
        let data = model.make_data();
        let tau = vec![0.0; model.nv()];
        let tail = layout.tail.is_some();
        let mut input_names = vec!["main_torque", "main_collective"];
        if tail {
            input_names.extend(["tail_torque", "tail_collective"]);
        }
        input_names.extend(["force_x", "force_y", "force_z"]);
        let h = &hp.fuselage.hold;
        let g = &hp.fuselage.gear;
        let n = model.nq() + model.nv() + layout.nc;
        let mut heli = Helicopter {
            scenario: s.clone(),
            params: hp.clone(),
            inputs: vec![0.0; input_names.len()],
            input_names,
            holds: [h.x, h.y, h.z, h.roll, h.pitch, h.yaw],
            gear: [g.x, g.y, g.z, g.roll, g.pitch, g.yaw],
            mount: hp.fuselage.mount,
            model,
            data,
            tau,
            layout,
            dof_labels,
            last: Evaluated::default(),
            scratch: vec![0.0; n],
            channel_names: Vec::new(),
            channel_units: Vec::new(),
            wind: Vector3::new(hp.air.wind_x, hp.air.wind_y, hp.air.wind_z),
            rho: hp.air.density,
        };
        let (names, units) = heli.channel_layout();
        heli.channel_names = names;
        heli.channel_units = units;
        Ok(heli)
    }

    /// Sets live parameter `key` (one of [`LIVE_KEYS`]) to `value` in the running model: the
    /// collective (every blade's pitch, its offset kept), the cyclic, the speed set-point and
    /// the wind. The value's range is checked by the scenario's timeline validation.
    pub fn set_live(&mut self, key: &str, value: f64) -> Result<(), ScenarioError> {
        let l = &mut self.layout;
        match key {
            "rotor.collective" => {
                self.params.rotor.collective = value;
                l.main.collective = value;
            }
            "tail_rotor.collective" => {
                self.params.tail_rotor.collective = value;
                if let Some(t) = l.tail.as_mut() {
                    t.collective = value;
                }
            }
            "rotor.swashplate.hhc_amplitude" => l.main.swash.hhc_amplitude = value,
            "rotor.swashplate.hhc_phase" => l.main.swash.hhc_phase = value,
            "rotor.swashplate.cyclic_c" => l.main.swash.cyclic_c = value,
            "rotor.swashplate.cyclic_s" => l.main.swash.cyclic_s = value,
            "rotor.speed.omega_set" => l.main.ramp.omega_set = value,
            "air.wind_x" => self.wind.x = value,
            "air.wind_y" => self.wind.y = value,
            "air.wind_z" => self.wind.z = value,
            _ => {
                return Err(ScenarioError::Inconsistent {
                    key: key.into(),
                    value: value.to_string(),
                    reason: format!(
                        "not a live parameter of the helicopter: {}",
                        LIVE_KEYS.join(", ")
                    ),
                });
            }
        }
        Ok(())
    }

    /// The scenario this helicopter was built from.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The multibody tree.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The multibody workspace as left by the last evaluation: after a sensor read (a sample,
    /// the channels) everything, reactions included; after an integrator's stage in vacuum only
    /// the joint-local passes (its world transforms are an earlier state's).
    pub fn data(&self) -> &Data {
        &self.data
    }

    /// Number of controller states appended after [q; v].
    pub fn controller_len(&self) -> usize {
        self.layout.nc
    }

    /// What velocity index i (and tangent index i and nv + i) of the multibody state moves.
    pub fn dof_labels(&self) -> &[DofLabel] {
        &self.dof_labels
    }

    /// The label of every tangent coordinate: [δq (nv); v (nv); controller states].
    pub fn tangent_labels(&self) -> Vec<TangentLabel> {
        let mut out: Vec<TangentLabel> = self
            .dof_labels
            .iter()
            .map(|d| TangentLabel::Position(*d))
            .collect();
        out.extend(self.dof_labels.iter().map(|d| TangentLabel::Velocity(*d)));
        out.extend(
            controller_labels(&self.layout)
                .into_iter()
                .map(TangentLabel::Controller),
        );
        out
    }

    /// Velocity index of a rotor's hub joint (None for an absent tail rotor).
    pub fn hub_velocity_index(&self, rotor: RotorKind) -> Option<usize> {
        match rotor {
            RotorKind::Main => Some(self.layout.main.hub.v),
            RotorKind::Tail => self.layout.tail.as_ref().map(|t| t.hub.v),
        }
    }

    /// Names of the inputs u of [`Helicopter::set_inputs`]: `main_torque` (N·m, added to the drive
    /// PID output), `main_collective` (rad, added to every main blade's pitch command), the same
    /// two for the tail rotor when it is built, and `force_x/y/z` (N, world axes, at the CG of
    /// the fuselage, or on the stand's inner carriage).
    pub fn input_names(&self) -> &[&'static str] {
        &self.input_names
    }

    /// Units of the inputs, in [`Helicopter::input_names`] order.
    pub fn input_units(&self) -> Vec<&'static str> {
        self.input_names
            .iter()
            .map(|n| {
                if n.ends_with("torque") {
                    "N·m"
                } else if n.ends_with("collective") {
                    "rad"
                } else {
                    "N"
                }
            })
            .collect()
    }

    /// The current inputs.
    pub fn inputs(&self) -> &[f64] {
        &self.inputs
    }

    /// Sets the inputs (held constant by the integrator), in [`Helicopter::input_names`] order.
    pub fn set_inputs(&mut self, u: &[f64]) -> Result<(), ScenarioError> {
        if u.len() != self.inputs.len() {
            return Err(ScenarioError::Inconsistent {
                key: "inputs".into(),
                value: format!("{} values", u.len()),
                reason: format!(
                    "the helicopter has {} inputs: {}",
                    self.inputs.len(),
                    self.input_names.join(", ")
                ),
            });
        }
        if let Some(i) = u.iter().position(|x| !x.is_finite()) {
            return Err(ScenarioError::OutOfRange {
                key: format!("inputs.{}", self.input_names[i]),
                value: u[i],
                range: "(-inf, inf)".into(),
                unit: "",
            });
        }
        self.inputs.copy_from_slice(u);
        Ok(())
    }

    /// The initial state of the scenario: hinges at their initial angles, the hub at Ω0 (ramp)
    /// or Ωset (constant), the tail hub at gearing × that, the stand at (x0, y0), controllers at zero.
    pub fn initial_state(&self) -> Vec<f64> {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        let mut x = vec![0.0; nq + nv + self.layout.nc];
        x[..nq].copy_from_slice(&self.model.neutral_configuration());
        let main = &self.layout.main;
        let omega0 = match main.mode {
            SpeedMode::Ramp => main.ramp.omega0,
            SpeedMode::Constant => main.ramp.omega_set,
        };
        x[nq + main.hub.v] = omega0;
        let init_blades = |r: &RotorLayout, x: &mut [f64]| {
            for b in &r.blades {
                if let Some(d) = b.flap {
                    x[d.q] = b.params.flap0;
                }
                if let Some(d) = b.lag {
                    x[d.q] = b.params.lag0;
                }
                if let Some(d) = b.feather {
                    x[d.q] = b.params.pitch;
                }
            }
        };
        init_blades(main, &mut x);
        if let Some(t) = &self.layout.tail {
            x[nq + t.hub.v] = t.gearing * omega0;
            init_blades(t, &mut x);
        }
        if let Some(i) = main.actuator {
            let c0 = nq + nv + i;
            x[c0..c0 + 3].copy_from_slice(&main.commanded().values());
        }
        let st = &self.params.stand;
        for (_, d, axis) in &self.layout.carriages {
            x[d.q] = if *axis == 0 { st.x0 } else { st.y0 };
        }
        x
    }

    /// Main rotor speed Ω (hub rate relative to its support) in state `x`, rad/s.
    pub fn rotor_speed(&self, x: &[f64]) -> f64 {
        x[self.model.nq() + self.layout.main.hub.v]
    }

    /// Total linear momentum (kg·m/s) and angular momentum about the world origin (kg·m²/s),
    /// world axes, in state `x`.
    pub fn momentum(&mut self, x: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        let nq = self.model.nq();
        let nv = self.model.nv();
        forward_kinematics(&self.model, &mut self.data, &x[..nq], &x[nq..nq + nv]);
        total_momentum(&self.model, &self.data)
    }

    /// Label of body `id` for messages, e.g. "blade 2 of the main rotor (body main_b2_lag)".
    fn body_label(&self, name: &str) -> String {
        let kind = self
            .model
            .body_id(name)
            .and_then(|id| self.layout.body_kinds.get(id).copied().flatten());
        match kind {
            Some(BodyKind::Blade { rotor, index }) => {
                format!(
                    "blade {} of the {} rotor (body {name})",
                    index + 1,
                    rotor_word(rotor)
                )
            }
            Some(BodyKind::Hub { rotor }) => {
                format!("the {} rotor hub (body {name})", rotor_word(rotor))
            }
            _ => format!("body {name}"),
        }
    }

    fn dynamics_error(&self, e: DynamicsError) -> SystemError {
        match e {
            DynamicsError::Singular { body, pivot } => SystemError(format!(
                "the mass matrix became singular at {} (relative pivot {pivot:.2e}): its hinge axes have aligned, \
                 e.g. a blade lagged to ±90° puts the feather axis on the flap axis. At spin-up with a small hinge offset \
                 there is almost no centrifugal lag stiffness: give the lag hinge a damper, spring or stops \
                 (rotor.lag.damping, rotor.lag.stiffness, rotor.lag.lower/upper)",
                self.body_label(&body)
            )),
            other => SystemError(other.to_string()),
        }
    }

    /// Stops before the lag-back singularity (see [`LAG_GUARD`]), and stops any free flap or lag
    /// hinge that swings past [`HINGE_GUARD`]: there the run has left what the model means (a
    /// real blade meets its stops or breaks), and the message says so in words.
    fn check_hinge_range(&self, q: &[f64]) -> Result<(), SystemError> {
        for (i, b) in self.layout.main.blades.iter().enumerate() {
            if let (Some(lag), Some(_), Some(_)) = (b.lag, b.flap, b.feather) {
                let zeta = q[lag.q];
                if zeta.abs() >= LAG_GUARD {
                    return Err(SystemError(format!(
                        "blade {} of the main rotor: lag angle {:.1}° reached the ±{:.0}° guard of the lag hinge (body main_b{}_lag). \
                         At ±90° the flap and feather hinge axes align and the mass matrix is singular. At spin-up with a small \
                         hinge offset there is almost no centrifugal lag stiffness, so the drive torque must be carried by a lag \
                         damper, spring or stops (rotor.lag.damping, rotor.lag.stiffness, rotor.lag.lower/upper; paper 001 uses \
                         stops at −11°…+13°)",
                        i + 1,
                        zeta.to_degrees(),
                        LAG_GUARD.to_degrees(),
                        i + 1
                    )));
                }
            }
        }
        let rotors = std::iter::once(&self.layout.main).chain(self.layout.tail.as_ref());
        for rotor in rotors {
            let (name, key) = match rotor.kind {
                RotorKind::Main => ("main", "rotor"),
                RotorKind::Tail => ("tail", "tail_rotor"),
            };
            for (i, b) in rotor.blades.iter().enumerate() {
                for (dof, motion) in [(b.lag, "lag"), (b.flap, "flap")] {
                    let Some(dof) = dof else { continue };
                    let angle = q[dof.q];
                    if angle.abs() < HINGE_GUARD {
                        continue;
                    }
                    let cause = match (motion, self.mount) {
                        ("lag", Mount::Fixed) => format!(
                            "too little lag damping or stiffness for the drive torque \
                             ({key}.lag.damping, {key}.lag.stiffness)"
                        ),
                        ("lag", _) => format!(
                            "on a hub that can move, this is ground resonance: the lag motion \
                             and the hub motion feed each other, and the lag dampers \
                             ({key}.lag.damping) or the support dampers are too weak to stop \
                             it (see the Stability tab)"
                        ),
                        _ => format!(
                            "too little flap stiffness or damping for this load \
                             ({key}.flap.stiffness, {key}.flap.damping)"
                        ),
                    };
                    return Err(SystemError(format!(
                        "blade {} of the {name} rotor: the {motion} angle reached {:.0}°, beyond \
                         the ±{:.0}° any real hinge allows (a real blade meets its stops or \
                         breaks first), so the run stops here. The {motion}\
                         {HINGE_GUARD_GUESS}{cause}",
                        i + 1,
                        angle.to_degrees(),
                        HINGE_GUARD.to_degrees(),
                    )));
                }
            }
        }
        Ok(())
    }

    /// The right-hand side: `dx` gets the state derivative (tangent = false: dq/dt with the
    /// quaternion rate; tangent = true: the tangent derivative [v; q̈; ċ]), for `purpose`.
    pub(crate) fn evaluate(
        &mut self,
        t: f64,
        x: &[f64],
        dx: &mut [f64],
        tangent: bool,
        purpose: Evaluation,
    ) -> Result<(), SystemError> {
        self.check_hinge_range(&x[..self.model.nq()])?;
        self.evaluate_unguarded(t, x, dx, tangent, purpose)
    }

    /// [`Helicopter::evaluate`] without the lag guard: the sensors of a state the integrator
    /// accepted stay readable even when its next step will stop at the guard.
    pub(crate) fn evaluate_unguarded(
        &mut self,
        t: f64,
        x: &[f64],
        dx: &mut [f64],
        tangent: bool,
        purpose: Evaluation,
    ) -> Result<(), SystemError> {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        let (q, rest) = x.split_at(nq);
        let (v, c) = rest.split_at(nv);
        let dc_start = if tangent { 2 * nv } else { nq + nv };
        let Self {
            model,
            data,
            tau,
            layout,
            inputs,
            holds,
            gear,
            mount,
            last,
            wind,
            rho,
            ..
        } = self;
        tau.iter_mut().for_each(|x| *x = 0.0);
        let dc = &mut dx[dc_start..];

        // Main rotor drive: PID on Ω_ref − Ω, torque between support and hub.
        let main = &layout.main;
        let omega = v[main.hub.v];
        let omega_ref = match main.mode {
            SpeedMode::Ramp => main.ramp.reference(t),
            SpeedMode::Constant => main.ramp.omega_set,
        };
        let torque = drive(main, omega_ref - omega, c, dc) + inputs[0];
        tau[main.hub.v] += torque;
        pitch_links(main, q, c, inputs[1], tau);
        droop_stops(main, omega, q, v, tau);
        if let Some(i) = main.actuator {
            // Built only with a positive time constant.
            let t = main.swash.actuator_lag;
            for (k, want) in main.commanded().values().into_iter().enumerate() {
                dc[i + k] = (want - c[i + k]) / t;
            }
        }
        last.omega_ref = omega_ref;
        last.torque = torque;

        if let Some(tail) = &layout.tail {
            let tail_ref = tail.gearing * omega;
            let tail_torque = drive(tail, tail_ref - v[tail.hub.v], c, dc) + inputs[2];
            tau[tail.hub.v] += tail_torque;
            pitch_links(tail, q, c, inputs[3], tau);
            last.tail_omega_ref = tail_ref;
            last.tail_torque = tail_torque;
        }

        data.clear_external();
        // Aerodynamics needs the body velocities first; the dynamics then reuse the kinematics.
        let aero =
            layout.main.aero.is_some() || layout.tail.as_ref().is_some_and(|t| t.aero.is_some());
        let column = purpose == Evaluation::Column;
        if aero {
            if column {
                kinematics_at_held_configuration(model, data, q, v);
            } else {
                forward_kinematics(model, data, q, v);
            }
            let collective = [
                inputs[1],
                if layout.tail.is_some() {
                    inputs[3]
                } else {
                    0.0
                },
            ];
            let rotors = std::iter::once(&layout.main).chain(layout.tail.as_ref());
            for (i, r) in rotors.enumerate() {
                let state = match &r.aero {
                    Some(a) => {
                        let sw = r.setting(c);
                        let extra = |k: usize| {
                            let b = &r.blades[k];
                            if b.feather.is_some() {
                                0.0
                            } else {
                                r.pitch_command(k, q, &sw, collective[i]) - b.fixed_pitch
                            }
                        };
                        rotor_loads(r, a, data, *wind, *rho, extra, (q[r.hub.q], c), dc)
                    }
                    None => RotorAeroState::default(),
                };
                if i == 0 {
                    last.main_aero = state;
                } else {
                    last.tail_aero = state;
                }
            }
        }
        let fi = force_input_start(layout.tail.is_some());
        let f_in = Vector3::new(inputs[fi], inputs[fi + 1], inputs[fi + 2]);
        if let (Some(fb), Some(hc)) = (layout.free_base, layout.hold_ctrl) {
            let (qf, vf) = (&q[fb.q..fb.q + 7], &v[fb.v..fb.v + 6]);
            let r = UnitQuaternion::from_quaternion(Quaternion::new(qf[3], qf[4], qf[5], qf[6]));
            let rm = *r.to_rotation_matrix().matrix();
            let w_b = Vector3::new(vf[0], vf[1], vf[2]);
            let vel_w = rm * Vector3::new(vf[3], vf[4], vf[5]);
            let [roll, pitch, yaw] = euler_zyx(&rm);
            let rates = euler_rates(roll, pitch, &w_b);
            let meas = [qf[0], qf[1], qf[2], roll, pitch, yaw];
            let rate = [vel_w.x, vel_w.y, vel_w.z, rates[0], rates[1], rates[2]];
            let mut load = [0.0; 6];
            for k in 0..6 {
                let h = &holds[k];
                if h.enabled {
                    let mut e = h.target - meas[k];
                    if k >= 3 {
                        e = wrap(e);
                    }
                    // The hold is a PID on e = target − x with ė = −ẋ (the target is
                    // constant), no output limit: its one state is the error integral.
                    let pid = Pid {
                        kp: h.kp,
                        ki: h.ki,
                        kd: h.kd,
                        tau_d: 1.0,
                        limit: f64::INFINITY,
                    };
                    let state = PidState {
                        integral: c[hc + k],
                        filter: 0.0,
                    };
                    load[k] += pid.output_with_rate(e, -rate[k], &state);
                    dc[hc + k] = e;
                } else {
                    dc[hc + k] = 0.0;
                }
                if *mount == Mount::Gear {
                    load[k] -= gear[k].stiffness * meas[k] + gear[k].damping * rate[k];
                }
            }
            let force_w = Vector3::new(load[0], load[1], load[2]) + f_in;
            let (sy, cy) = crate::trig::sin_cos(yaw);
            let torque_w = rm.column(0) * load[3]
                + Vector3::new(-sy, cy, 0.0) * load[4]
                + Vector3::z() * load[5];
            data.add_body_wrench(
                layout.support,
                ForceVec::new(rm.transpose() * torque_w, rm.transpose() * force_w),
            );
        } else if *mount == Mount::Stand {
            // The carriages only translate: body axes are world axes.
            data.add_body_wrench(layout.support, ForceVec::new(Vector3::zeros(), f_in));
        }

        let result = match (aero, purpose) {
            (true, _) => forward_dynamics_from_kinematics(model, data, q, v, tau),
            (false, Evaluation::Stage) => forward_dynamics_local(model, data, q, v, tau),
            (false, Evaluation::Sensors) => forward_dynamics(model, data, q, v, tau),
            (false, Evaluation::Column) => {
                forward_dynamics_at_held_configuration(model, data, q, v, tau)
            }
        };
        if let Err(e) = result {
            return Err(self.dynamics_error(e));
        }
        let Self { model, data, .. } = self;
        if tangent {
            dx[..nv].copy_from_slice(v);
            dx[nv..2 * nv].copy_from_slice(&data.qdd);
        } else {
            model.configuration_rate(q, v, &mut dx[..nq]);
            dx[nq..nq + nv].copy_from_slice(&data.qdd);
        }
        Ok(())
    }
}

fn rotor_word(r: RotorKind) -> &'static str {
    match r {
        RotorKind::Main => "main",
        RotorKind::Tail => "tail",
    }
}

/// Drive PID of rotor `r` for speed error `e`: returns the torque and writes the PID state rates.
fn drive(r: &RotorLayout, e: f64, c: &[f64], dc: &mut [f64]) -> f64 {
    let st = PidState::from_slice(&c[r.ctrl..r.ctrl + PidState::LEN]);
    let rate = r.pid.filtered_rate(e, &st);
    r.pid
        .state_rates(e, rate, &st, &mut dc[r.ctrl..r.ctrl + PidState::LEN]);
    r.pid.output_with_rate(e, rate, &st)
}

/// Pitch links: V = ½ k (θ − θ_c)² with θ_c the swashplate's command
/// ([`RotorLayout::pitch_command`], less tan δ3 · β), acting on the feather and (through δ3) the
/// flap coordinate.
fn pitch_links(r: &RotorLayout, q: &[f64], c: &[f64], collective_in: f64, tau: &mut [f64]) {
    let sw = r.setting(c);
    for (k, b) in r.blades.iter().enumerate() {
        if let Some(fe) = b.feather {
            let cmd = r.pitch_command(k, q, &sw, collective_in);
            let m = -r.feather_k * (q[fe.q] - cmd);
            tau[fe.v] += m;
            if let Some(fl) = b.flap {
                tau[fl.v] += r.tan_delta3 * m;
            }
        }
    }
}

/// Droop stops: below the rotor speed `droop.omega`, a free flap hinge below `droop.angle` gets
/// the penalty −k (β − β_d) − c β̇.
fn droop_stops(r: &RotorLayout, omega: f64, q: &[f64], v: &[f64], tau: &mut [f64]) {
    let d = &r.droop;
    if d.stiffness == 0.0 || omega.abs() >= d.omega {
        return;
    }
    for b in &r.blades {
        if let Some(fl) = b.flap {
            let past = q[fl.q] - d.angle;
            if past < 0.0 {
                tau[fl.v] += -d.stiffness * past - d.damping * v[fl.v];
            }
        }
    }
}

/// What an evaluation is for, which decides what of the multibody work it does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Evaluation {
    /// An integrator's stage: in vacuum the dynamics without the world transforms
    /// ([`forward_dynamics_local`]: nobody reads the sensors of a stage); in air the
    /// aerodynamics needs them.
    Stage,
    /// The sensors read the workspace after it: every pass, world transforms included.
    Sensors,
    /// A Jacobian's column: the multibody work that depends on the configuration alone is kept
    /// when the configuration is bit for bit the previous evaluation's (see
    /// [`forward_dynamics_at_held_configuration`]).
    Column,
}

impl System for Helicopter {
    fn state_len(&self) -> usize {
        self.model.nq() + self.model.nv() + self.layout.nc
    }

    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        self.evaluate(t, x, dxdt, false, Evaluation::Stage)
    }

    fn admissible(&mut self, x: &[f64]) -> Result<(), SystemError> {
        self.check_hinge_range(&x[..self.model.nq()])
    }

    fn project(&self, x: &mut [f64]) {
        let nq = self.model.nq();
        self.model.normalize_configuration(&mut x[..nq]);
    }

    fn tangent_len(&self) -> usize {
        2 * self.model.nv() + self.layout.nc
    }

    fn retract(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        self.model
            .integrate_configuration(&x[..nq], &dx[..nv], 1.0, &mut out[..nq]);
        for i in 0..nv + self.layout.nc {
            out[nq + i] = x[nq + i] + dx[nv + i];
        }
    }

    fn local_difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        self.model
            .difference_configuration(&x0[..nq], &x1[..nq], &mut out[..nv]);
        for i in 0..nv + self.layout.nc {
            out[nv + i] = x1[nq + i] - x0[nq + i];
        }
    }

    fn tangent_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), SystemError> {
        self.evaluate(t, x, out, true, Evaluation::Stage)
    }

    fn tangent_derivative_reusing(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), SystemError> {
        self.evaluate(t, x, out, true, Evaluation::Column)
    }

    fn state_name(&self, i: usize) -> String {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        if i < nq {
            match self.model.q_owner(i) {
                Some(b) => format!(
                    "{}.q{}",
                    self.model.body_name(b),
                    i - self.model.q_range(b).start
                ),
                None => format!("x{i}"),
            }
        } else if i < nq + nv {
            format!("{:?}.rate", self.dof_labels[i - nq])
        } else {
            format!("{:?}", controller_labels(&self.layout)[i - nq - nv])
        }
    }

    fn tangent_name(&self, i: usize) -> String {
        let labels = self.tangent_labels();
        match labels.get(i) {
            Some(l) => format!("{l:?}"),
            None => format!("dx{i}"),
        }
    }
}
