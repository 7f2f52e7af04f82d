//! The articulated [`Helicopter`] as a [`Linearizable`] system: its inputs (drive torques,
//! collective pitch, external forces), its sensor channels as outputs, and its degrees of
//! freedom with their generalized inertias (the mass-matrix diagonal) for mode labels.

use super::{BodyKind, ControllerLabel, Helicopter, JointLabel, RotorKind, TangentLabel};
use crate::integrate::{System, SystemError};
use crate::models::{BladeDof, Capabilities, DofInfo, DofRole, Linearizable, Model};
use crate::multibody::mass_matrix;
use crate::scenario::ModelKind;

fn rotor_index(r: RotorKind) -> usize {
    match r {
        RotorKind::Main => 0,
        RotorKind::Tail => 1,
    }
}

fn joint_word(j: JointLabel) -> &'static str {
    match j {
        JointLabel::Flap => "flap",
        JointLabel::Lag => "lag",
        JointLabel::Feather => "feather",
        JointLabel::Hub => "rotation",
        JointLabel::FuselageX => "x",
        JointLabel::FuselageY => "y",
        JointLabel::FuselageZ => "z",
        JointLabel::FuselageRoll => "roll",
        JointLabel::FuselagePitch => "pitch",
        JointLabel::FuselageYaw => "yaw",
        JointLabel::StandX => "x",
        JointLabel::StandY => "y",
    }
}

/// Readable name of a controller state.
fn controller_name(c: ControllerLabel) -> String {
    let rotor = |r: RotorKind| if r == RotorKind::Main { "main" } else { "tail" };
    match c {
        ControllerLabel::SpeedIntegral(r) => format!("{} speed integral", rotor(r)),
        ControllerLabel::SpeedFilter(r) => format!("{} speed filter", rotor(r)),
        ControllerLabel::HoldIntegral(j) => format!("hold integral {}", joint_word(j)),
        ControllerLabel::Inflow(r) => format!("{} rotor inflow", rotor(r)),
        ControllerLabel::InflowGradient(r, k) => {
            format!(
                "{} rotor inflow gradient {}",
                rotor(r),
                ["x", "y"][k.min(1)]
            )
        }
        ControllerLabel::Actuator(k) => format!(
            "swashplate {} actuator",
            ["collective", "lateral cyclic", "longitudinal cyclic"][k.min(2)]
        ),
    }
}

/// Readable names of the tangent components ("blade 1 flap", "blade 1 flap rate", "hub x",
/// "main speed integral", …), from [`Linearizable::dofs`].
pub fn tangent_names<M: Linearizable>(h: &M) -> Vec<String> {
    let n = crate::integrate::System::tangent_len(h);
    let mut names: Vec<String> = (0..n)
        .map(|i| crate::integrate::System::tangent_name(h, i))
        .collect();
    for d in h.dofs() {
        names[d.position] = d.label.clone();
        if let Some(r) = d.rate {
            names[r] = format!("{} rate", d.label);
        }
    }
    names
}

/// Blade count of a rotor of the helicopter (0 when absent).
pub fn blade_count(h: &Helicopter, rotor: RotorKind) -> usize {
    match rotor {
        RotorKind::Main => h.layout.main.blades.len(),
        RotorKind::Tail => h.layout.tail.as_ref().map_or(0, |t| t.blades.len()),
    }
}

/// Tangent index of a rotor's hub angle (its azimuth perturbation), if the rotor exists.
pub fn hub_azimuth_tangent(h: &Helicopter, rotor: RotorKind) -> Option<usize> {
    h.hub_velocity_index(rotor)
}

impl Linearizable for Helicopter {
    fn input_len(&self) -> usize {
        self.input_names().len()
    }
    fn inputs(&self, u: &mut [f64]) {
        u.copy_from_slice(Helicopter::inputs(self));
    }
    fn set_inputs(&mut self, u: &[f64]) -> Result<(), SystemError> {
        Helicopter::set_inputs(self, u).map_err(|e| SystemError(e.to_string()))
    }
    fn input_name(&self, i: usize) -> String {
        format!("{} ({})", self.input_names()[i], self.input_units()[i])
    }
    fn output_len(&self) -> usize {
        self.channel_names().len()
    }
    fn outputs(&mut self, t: f64, x: &[f64], y: &mut [f64]) -> Result<(), SystemError> {
        self.sample(t, x, y)
    }
    fn output_name(&self, i: usize) -> String {
        format!("{} ({})", self.channel_names()[i], self.channel_units()[i])
    }
    fn tangent_scale(&self, x: &[f64], j: usize) -> f64 {
        let (nq, nv) = (self.model().nq(), self.model().nv());
        if j < nv { 1.0 } else { x[nq + j - nv].abs() }
    }
    fn dofs(&self) -> Vec<DofInfo> {
        let model = self.model();
        let nv = model.nv();
        let x0 = self.initial_state();
        let mut data = model.make_data();
        let mut m = vec![0.0; nv * nv];
        let diag: Vec<f64> = match mass_matrix(model, &mut data, &x0[..model.nq()], &mut m) {
            Ok(()) => (0..nv).map(|i| m[i * nv + i].abs().max(1e-12)).collect(),
            Err(_) => vec![1.0; nv],
        };
        let n_main = blade_count(self, RotorKind::Main);
        let n_tail = blade_count(self, RotorKind::Tail);
        let mut out: Vec<DofInfo> = self
            .dof_labels()
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let word = joint_word(d.joint);
                let role = match d.body {
                    BodyKind::Blade { .. } => DofRole::Blade,
                    BodyKind::Hub { .. } => DofRole::Drive,
                    BodyKind::Fuselage | BodyKind::Carriage { .. } => DofRole::Airframe,
                };
                let (label, blade) = match d.body {
                    BodyKind::Blade { rotor, index } => {
                        let prefix = if rotor == RotorKind::Tail {
                            "tail "
                        } else {
                            ""
                        };
                        let n = if rotor == RotorKind::Tail {
                            n_tail
                        } else {
                            n_main
                        };
                        (
                            format!("{prefix}blade {} {word}", index + 1),
                            Some(BladeDof {
                                rotor: rotor_index(rotor),
                                blade: index,
                                n_blades: n,
                                motion: word.to_string(),
                            }),
                        )
                    }
                    BodyKind::Hub {
                        rotor: RotorKind::Main,
                    } => ("hub rotation".to_string(), None),
                    BodyKind::Hub {
                        rotor: RotorKind::Tail,
                    } => ("tail hub rotation".to_string(), None),
                    BodyKind::Fuselage => (format!("fuselage {word}"), None),
                    BodyKind::Carriage { .. } => (format!("hub {word}"), None),
                };
                let mut info = DofInfo::plain(label, i, Some(nv + i), diag[i]).with_role(role);
                info.blade = blade;
                info
            })
            .collect();
        let labels = self.tangent_labels();
        for c in 0..self.controller_len() {
            let name = match labels.get(2 * nv + c) {
                Some(TangentLabel::Controller(l)) => controller_name(*l),
                _ => self.tangent_name(2 * nv + c),
            };
            let role = match labels.get(2 * nv + c) {
                Some(TangentLabel::Controller(
                    ControllerLabel::Inflow(_) | ControllerLabel::InflowGradient(..),
                )) => DofRole::Inflow,
                _ => DofRole::Controller,
            };
            out.push(DofInfo::plain(name, 2 * nv + c, None, 1.0).with_role(role));
        }
        out
    }
    fn rotor_speed(&self, x: &[f64], rotor: usize) -> Option<f64> {
        let nq = self.model().nq();
        let kind = if rotor == 0 {
            RotorKind::Main
        } else {
            RotorKind::Tail
        };
        (rotor <= 1).then_some(())?;
        self.hub_velocity_index(kind).map(|v| x[nq + v])
    }
    fn rotor_azimuth(&self, x: &[f64], rotor: usize) -> Option<f64> {
        match rotor {
            0 => Some(x[self.layout.main.hub.q]),
            1 => self.layout.tail.as_ref().map(|t| x[t.hub.q]),
            _ => None,
        }
    }
}

impl Model for Helicopter {
    fn kind(&self) -> ModelKind {
        ModelKind::Helicopter
    }
    fn initial_state(&self) -> Vec<f64> {
        Helicopter::initial_state(self)
    }
    fn channel_names(&self) -> &[String] {
        Helicopter::channel_names(self)
    }
    fn channel_units(&self) -> &[&'static str] {
        Helicopter::channel_units(self)
    }
    fn sample(&mut self, t: f64, x: &[f64], out: &mut [f64]) -> Result<(), SystemError> {
        Helicopter::sample(self, t, x, out)
    }
    fn sample_with_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
        dxdt: &mut [f64],
    ) -> Result<bool, SystemError> {
        Helicopter::sample_into(self, t, x, out, dxdt)?;
        Ok(true)
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            rotor_speed_key: Some("rotor.speed.omega_set"),
            blade_count: blade_count(self, RotorKind::Main),
            periodic: true,
            setpoints: false,
        }
    }
    fn equilibrium_frozen(&self) -> Vec<usize> {
        [RotorKind::Main, RotorKind::Tail]
            .into_iter()
            .filter_map(|r| hub_azimuth_tangent(self, r))
            .collect()
    }
    fn main_rotor_speed(&self, x: &[f64]) -> f64 {
        Helicopter::rotor_speed(self, x)
    }
    fn set_live(&mut self, key: &str, value: f64) -> Result<(), crate::scenario::ScenarioError> {
        Helicopter::set_live(self, key, value)
    }
}
