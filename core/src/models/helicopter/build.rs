//! Building the multibody tree of a helicopter scenario and remembering where everything is.

use super::aero::RotorAeroLayout;
use super::labels::{BodyKind, ControllerLabel, DofLabel, JointLabel, RotorKind};
use super::params::{AirfoilKind, DroopStop, InflowMode, RotorAero, Swashplate};
use crate::aero::{Airfoil, BladeStation, Polar, naca23012, stations};
use crate::control::{Pid, PidState, SpeedRamp};
use crate::multibody::{BodyId, BodySpec, JointParams, JointType, Model, ModelBuilder, WORLD};
use crate::scenario::{
    Hinge, HingeMode, Mount, ResolvedBlade, Scenario, ScenarioError, Speed, SpeedMode,
};
use crate::spatial::{RigidInertia, Transform};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::TAU;

/// A 1-DOF joint of the tree: its body and its q and v indices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Dof {
    pub body: BodyId,
    pub q: usize,
    pub v: usize,
}

/// One blade: its hinge joints (None when locked), the body carrying its inertia and the fixed
/// transform from that body to the blade frame.
#[derive(Clone, Debug)]
pub(crate) struct BladeLayout {
    pub flap: Option<Dof>,
    pub lag: Option<Dof>,
    pub feather: Option<Dof>,
    /// The body carrying the blade inertia (the last free hinge's body, or a fixed body).
    pub body: BodyId,
    /// Body frame → blade frame (locked hinge rotations after the last free hinge).
    pub to_blade: Transform,
    /// Parameters after per-blade overrides (`pitch` follows the live collective).
    pub params: ResolvedBlade,
    /// The pitch at build time: a locked feather hinge's angle, folded into the geometry.
    pub fixed_pitch: f64,
    /// This blade's pitch offset from the collective (a mistracked blade), rad.
    pub pitch_offset: f64,
}

/// One rotor: hub joint, blades, speed control and pitch links.
#[derive(Clone, Debug)]
pub(crate) struct RotorLayout {
    pub kind: RotorKind,
    pub hub: Dof,
    pub blades: Vec<BladeLayout>,
    pub pid: Pid,
    pub ramp: SpeedRamp,
    pub mode: SpeedMode,
    /// Index of the PID states in the controller block.
    pub ctrl: usize,
    /// Pitch-link stiffness and tan δ3.
    pub feather_k: f64,
    pub tan_delta3: f64,
    /// Tail only: Ω_tail,ref = gearing · Ω_main.
    pub gearing: f64,
    pub hub_radius: f64,
    /// Cyclic and pitch limits (the tail rotor's: no cyclic, no limits).
    pub swash: Swashplate,
    /// Droop stops (the tail rotor's: none).
    pub droop: DroopStop,
    /// Blade-element aerodynamics, when on.
    pub aero: Option<RotorAeroLayout>,
    /// The collective command θ0 (live), rad.
    pub collective: f64,
    /// Index of the three actuator-lag states (θ0, θ1c, θ1s) in the controller block, when the
    /// swashplate has an actuator lag.
    pub actuator: Option<usize>,
}

/// The swashplate's collective and cyclic as the blades see them in one evaluation: the
/// commands, or with an actuator lag the lagged states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SwashSetting {
    /// Collective θ0, rad (the blade pitch at 0.75 R before offsets and inputs).
    pub collective: f64,
    /// Lateral cyclic θ1c, rad.
    pub cyclic_c: f64,
    /// Longitudinal cyclic θ1s, rad.
    pub cyclic_s: f64,
}

impl SwashSetting {
    /// (θ0, θ1c, θ1s), the order of the actuator-lag states.
    pub fn values(&self) -> [f64; 3] {
        [self.collective, self.cyclic_c, self.cyclic_s]
    }
}

impl RotorLayout {
    /// The swashplate commands: the collective and the cyclic (live values).
    pub fn commanded(&self) -> SwashSetting {
        SwashSetting {
            collective: self.collective,
            cyclic_c: self.swash.cyclic_c,
            cyclic_s: self.swash.cyclic_s,
        }
    }

    /// The setting the blades see in controller state `c`: the lagged states when the rotor has
    /// an actuator lag, the commands otherwise.
    pub fn setting(&self, c: &[f64]) -> SwashSetting {
        match self.actuator {
            Some(i) => SwashSetting {
                collective: c[i],
                cyclic_c: c[i + 1],
                cyclic_s: c[i + 2],
            },
            None => self.commanded(),
        }
    }

    /// Blade `k`'s pitch command in hinge state `q` at swashplate setting `sw` with collective
    /// input `collective_in` (rad): θ0 + the blade's offset + θ1c cos(ψ + ψ0) + θ1s sin(ψ + ψ0)
    /// plus the harmonic pitch A cos(k_h ψ + φ), clamped to the swashplate's limits, less
    /// tan δ3 · β. ψ is the blade's azimuth from the tail (the hub angle + 2πk/N − π).
    pub fn pitch_command(&self, k: usize, q: &[f64], sw: &SwashSetting, collective_in: f64) -> f64 {
        let b = &self.blades[k];
        let p = &self.swash;
        let mut theta = sw.collective + b.pitch_offset + collective_in;
        if sw.cyclic_c != 0.0 || sw.cyclic_s != 0.0 || p.hhc_amplitude != 0.0 {
            let n = self.blades.len() as f64;
            let psi = q[self.hub.q] + TAU * k as f64 / n - std::f64::consts::PI;
            let (s, c) = crate::trig::sin_cos(psi + p.phase);
            theta += sw.cyclic_c * c + sw.cyclic_s * s;
            theta += p.hhc_amplitude * (p.hhc_harmonic as f64 * psi + p.hhc_phase).cos();
        }
        let beta = b.flap.map_or(b.params.flap0, |d| q[d.q]);
        theta.clamp(p.pitch_min, p.pitch_max) - self.tan_delta3 * beta
    }
}

/// The fuselage's free joint indices (free and gear mounts).
#[derive(Clone, Copy, Debug)]
pub(crate) struct FreeBase {
    pub q: usize,
    pub v: usize,
}

/// Where everything is in the tree and the state.
#[derive(Clone, Debug)]
pub(crate) struct Layout {
    /// The body the main hub turns on (fuselage or the stand's inner carriage).
    pub support: BodyId,
    pub free_base: Option<FreeBase>,
    /// Stand carriages (body, dof, world axis 0 = x, 1 = y), outer first.
    pub carriages: Vec<(BodyId, Dof, usize)>,
    pub main: RotorLayout,
    pub tail: Option<RotorLayout>,
    /// Start of the six hold integrals in the controller block (free or gear mount).
    pub hold_ctrl: Option<usize>,
    /// Number of controller states.
    pub nc: usize,
    pub body_kinds: Vec<Option<BodyKind>>,
}

fn link(
    name: String,
    parent: BodyId,
    joint: JointType,
    params: JointParams,
    placement: Transform,
    inertia: RigidInertia,
) -> BodySpec {
    BodySpec {
        name,
        parent,
        joint,
        joint_params: params,
        placement,
        inertia,
    }
}

fn joint_params(h: &Hinge) -> JointParams {
    JointParams {
        stiffness: h.stiffness,
        rest: 0.0,
        preload: 0.0,
        damping: h.damping,
        lower: h.lower,
        upper: h.upper,
        stop_stiffness: h.stop_stiffness,
        stop_damping: h.stop_damping,
    }
}

fn model_error(e: crate::multibody::ModelError) -> ScenarioError {
    ScenarioError::Inconsistent {
        key: "model".into(),
        value: "the multibody tree".into(),
        reason: e.to_string(),
    }
}

/// Rotation matrix about z by `a` (child → parent).
fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = crate::trig::sin_cos(a);
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Blade inertia in the blade frame: CG on the span axis, principal axes along the blade axes.
fn blade_inertia(b: &ResolvedBlade) -> RigidInertia {
    RigidInertia::new(
        b.mass,
        Vector3::new(b.cg_radius, 0.0, 0.0),
        Matrix3::from_diagonal(&Vector3::new(b.i_feather, b.i_flap, b.i_lag)),
    )
}

/// The blade inertia expressed in a body whose frame maps to the blade frame by `x` (body → blade).
fn inertia_through(x: &Transform, i: &RigidInertia) -> RigidInertia {
    let r = x.rot_child_to_parent();
    RigidInertia::new(
        i.mass,
        x.trans + r * i.com,
        r * i.inertia_com * r.transpose(),
    )
}

/// Hinge axes in the blade-azimuth frame (x radial, y leading edge, z up).
const FLAP_AXIS: Vector3<f64> = Vector3::new(0.0, -1.0, 0.0);
const LAG_AXIS: Vector3<f64> = Vector3::new(0.0, 0.0, -1.0);
const FEATHER_AXIS: Vector3<f64> = Vector3::new(1.0, 0.0, 0.0);

struct RotorSpec<'a> {
    kind: RotorKind,
    prefix: &'static str,
    blade_count: usize,
    hub_mass: f64,
    hub_inertia: f64,
    hub_radius: f64,
    hub_placement: Transform,
    hinge_offset: f64,
    lag_offset: f64,
    flap_mode: HingeMode,
    lag_mode: HingeMode,
    feather: &'a Hinge,
    delta3: f64,
    speed: &'a Speed,
    gearing: f64,
    blade: &'a dyn Fn(usize) -> ResolvedBlade,
    swash: Swashplate,
    droop: DroopStop,
    aero: &'a RotorAero,
    collective: f64,
}

/// The aerodynamics of a rotor of radius-defining blade `b` (the first blade's length), or None
/// when off; `root` is the feather hinge's radius, `inflow` the index its v_i state gets.
fn aero_layout(
    aero: &RotorAero,
    (root, length, chord, blades): (f64, f64, f64, usize),
    inflow: &mut dyn FnMut() -> usize,
) -> Option<RotorAeroLayout> {
    if !aero.enabled {
        return None;
    }
    let radius = root + length;
    let airfoil = match aero.airfoil {
        AirfoilKind::Thin => Airfoil::Thin {
            lift_slope: aero.lift_slope,
            drag: aero.drag,
        },
        AirfoilKind::Naca23012 => Airfoil::Naca23012,
    };
    let start = (aero.root_cutout * radius).max(root);
    let (lift_slope, zero_lift, profile_drag) = match aero.airfoil {
        AirfoilKind::Thin => (aero.lift_slope, 0.0, aero.drag),
        AirfoilKind::Naca23012 => (
            naca23012::LIFT_SLOPE,
            naca23012::ZERO_LIFT_DEG.to_radians(),
            naca23012::MIN_DRAG,
        ),
    };
    let strips = stations(start, radius, aero.stations, aero.tip_loss);
    let blade_stations = strips
        .iter()
        .map(|st| BladeStation {
            span: st.radius - root,
            width: st.width,
            lift_share: st.lift_share,
            twist: aero.twist * (st.radius / radius - 0.75),
        })
        .collect();
    Some(RotorAeroLayout {
        polar: Polar::new(&airfoil),
        blade_stations,
        radius,
        inflow: match aero.inflow {
            InflowMode::None => None,
            InflowMode::Uniform => Some(inflow()),
            InflowMode::PittPeters => {
                let mean = inflow();
                // The gradient states follow the mean: the counter hands out consecutive indices.
                inflow();
                inflow();
                Some(mean)
            }
        },
        gradient: aero.inflow == InflowMode::PittPeters,
        solidity: blades as f64 * chord / (std::f64::consts::PI * radius),
        lift_slope,
        zero_lift,
        profile_drag,
        tip_loss: aero.tip_loss,
    })
}

struct Builder {
    mb: ModelBuilder,
    nq: usize,
    nv: usize,
    kinds: Vec<Option<BodyKind>>,
    dofs: Vec<DofLabel>,
}

impl Builder {
    fn add(
        &mut self,
        spec: BodySpec,
        kind: Option<BodyKind>,
        label: Option<JointLabel>,
    ) -> Result<(BodyId, Option<Dof>), ScenarioError> {
        let (nq, nv) = (spec.joint.nq(), spec.joint.nv());
        let free = matches!(spec.joint, JointType::Free);
        let id = self.mb.add_body(spec).map_err(model_error)?;
        self.kinds.push(kind);
        let dof = (nv == 1).then_some(Dof {
            body: id,
            q: self.nq,
            v: self.nv,
        });
        if let Some(kind) = kind {
            if free {
                // Free-joint tangent order: ω (body x, y, z), then v_O (body x, y, z).
                for joint in [
                    JointLabel::FuselageRoll,
                    JointLabel::FuselagePitch,
                    JointLabel::FuselageYaw,
                    JointLabel::FuselageX,
                    JointLabel::FuselageY,
                    JointLabel::FuselageZ,
                ] {
                    self.dofs.push(DofLabel { body: kind, joint });
                }
            } else if let (Some(joint), 1) = (label, nv) {
                self.dofs.push(DofLabel { body: kind, joint });
            }
        }
        self.nq += nq;
        self.nv += nv;
        Ok((id, dof))
    }

    fn rotor(
        &mut self,
        parent: BodyId,
        r: &RotorSpec,
        ctrl: usize,
        inflow: &mut dyn FnMut() -> usize,
    ) -> Result<RotorLayout, ScenarioError> {
        let hub_kind = BodyKind::Hub { rotor: r.kind };
        let it = r.hub_inertia / 2.0;
        let (_, hub) = self.add(
            link(
                format!("{}_hub", r.prefix),
                parent,
                JointType::Revolute { axis: Vector3::z() },
                JointParams::default(),
                r.hub_placement,
                RigidInertia::new(
                    r.hub_mass,
                    Vector3::zeros(),
                    Matrix3::from_diagonal(&Vector3::new(it, it, r.hub_inertia)),
                ),
            ),
            Some(hub_kind),
            Some(JointLabel::Hub),
        )?;
        let hub = hub.expect("a revolute joint has one DOF");
        let mut blades = Vec::with_capacity(r.blade_count);
        for k in 0..r.blade_count {
            let b = (r.blade)(k);
            let kind = BodyKind::Blade {
                rotor: r.kind,
                index: k,
            };
            let psi = TAU * k as f64 / r.blade_count as f64;
            let mut pending = Transform::from_rotation_translation(
                rot_z(psi),
                Vector3::new(psi.cos(), psi.sin(), 0.0) * r.hinge_offset,
            );
            let hinges = [
                (
                    "flap",
                    r.flap_mode,
                    FLAP_AXIS,
                    joint_params(&b.flap),
                    b.flap0,
                    JointLabel::Flap,
                ),
                (
                    "lag",
                    r.lag_mode,
                    LAG_AXIS,
                    joint_params(&b.lag),
                    b.lag0,
                    JointLabel::Lag,
                ),
                (
                    "feather",
                    r.feather.mode,
                    FEATHER_AXIS,
                    JointParams {
                        stiffness: 0.0,
                        ..joint_params(r.feather)
                    },
                    b.pitch,
                    JointLabel::Feather,
                ),
            ];
            // Placement of each free hinge (locked hinges fold their rotation into the next
            // placement), and the fixed transform from the last free hinge body to the blade.
            let mut placements = Vec::with_capacity(3);
            for (h, (_, mode, axis, _, angle0, _)) in hinges.iter().enumerate() {
                if h == 1 {
                    pending =
                        Transform::translation(Vector3::new(r.lag_offset, 0.0, 0.0)) * pending;
                }
                match mode {
                    HingeMode::Free => {
                        placements.push((h, pending));
                        pending = Transform::identity();
                    }
                    HingeMode::Locked => {
                        pending = Transform::rotation_about(*axis, *angle0) * pending
                    }
                }
            }
            let inertia = blade_inertia(&b);
            let mut dofs: [Option<Dof>; 3] = [None; 3];
            let mut parent_body = hub.body;
            for (j, (h, placement)) in placements.iter().enumerate() {
                let (name, _, axis, params, _, label) = &hinges[*h];
                let body_inertia = if j + 1 == placements.len() {
                    inertia_through(&pending, &inertia)
                } else {
                    RigidInertia::zero()
                };
                let (id, dof) = self.add(
                    link(
                        format!("{}_b{}_{name}", r.prefix, k + 1),
                        parent_body,
                        JointType::Revolute { axis: *axis },
                        params.clone(),
                        *placement,
                        body_inertia,
                    ),
                    Some(kind),
                    Some(*label),
                )?;
                dofs[*h] = dof;
                parent_body = id;
            }
            let (body, to_blade) = if placements.is_empty() {
                let (id, _) = self.add(
                    link(
                        format!("{}_b{}_blade", r.prefix, k + 1),
                        hub.body,
                        JointType::Fixed,
                        JointParams::default(),
                        pending,
                        inertia,
                    ),
                    Some(kind),
                    None,
                )?;
                (id, Transform::identity())
            } else {
                (parent_body, pending)
            };
            blades.push(BladeLayout {
                flap: dofs[0],
                lag: dofs[1],
                feather: dofs[2],
                body,
                to_blade,
                fixed_pitch: b.pitch,
                pitch_offset: b.pitch - r.collective,
                params: b,
            });
        }
        let s = r.speed;
        Ok(RotorLayout {
            kind: r.kind,
            hub,
            pid: Pid {
                kp: s.kp,
                ki: s.ki,
                kd: s.kd,
                tau_d: s.tau_d,
                limit: s.torque_limit,
            },
            ramp: SpeedRamp {
                omega0: s.omega0,
                alpha: s.alpha,
                omega_set: s.omega_set,
            },
            mode: s.mode,
            ctrl,
            feather_k: r.feather.stiffness,
            tan_delta3: r.delta3.tan(),
            gearing: r.gearing,
            hub_radius: r.hub_radius,
            swash: r.swash,
            droop: r.droop,
            collective: r.collective,
            actuator: None,
            aero: aero_layout(
                r.aero,
                (
                    r.hinge_offset + r.lag_offset,
                    blades[0].params.length,
                    blades[0].params.chord,
                    blades.len(),
                ),
                inflow,
            ),
            blades,
        })
    }
}

/// The tree of scenario `s` (validated), its layout and the label of each velocity index.
pub(crate) fn build(s: &Scenario) -> Result<(Model, Layout, Vec<DofLabel>), ScenarioError> {
    let hp = super::system::helicopter_params(s)?;
    let mut b = Builder {
        mb: ModelBuilder::new(Vector3::new(0.0, 0.0, -s.run.gravity)),
        nq: 0,
        nv: 0,
        kinds: vec![None],
        dofs: Vec::new(),
    };
    let f = &hp.fuselage;
    let fus_inertia = RigidInertia::new(
        f.mass,
        Vector3::zeros(),
        Matrix3::from_diagonal(&Vector3::new(f.ixx, f.iyy, f.izz)),
    );
    let mut carriages = Vec::new();
    let (support, free_base) = match f.mount {
        Mount::Free | Mount::Gear => {
            let (id, _) = b.add(
                link(
                    "fuselage".into(),
                    WORLD,
                    JointType::Free,
                    JointParams::default(),
                    Transform::identity(),
                    fus_inertia,
                ),
                Some(BodyKind::Fuselage),
                None,
            )?;
            (id, Some(FreeBase { q: 0, v: 0 }))
        }
        Mount::Fixed => {
            let (id, _) = b.add(
                link(
                    "fuselage".into(),
                    WORLD,
                    JointType::Fixed,
                    JointParams::default(),
                    Transform::identity(),
                    fus_inertia,
                ),
                Some(BodyKind::Fuselage),
                None,
            )?;
            (id, None)
        }
        Mount::Stand => {
            // The outer carriage moves along the axis of the larger effective mass and carries
            // the inner one: outer mass m_big − m_small, inner mass m_small − m_hub, so the
            // non-rotating mass moving along each axis is exactly its effective mass.
            let st = &hp.stand;
            let axes = [
                (
                    0usize,
                    st.mass_x,
                    st.stiffness_x,
                    st.damping_x,
                    st.x0,
                    JointLabel::StandX,
                ),
                (
                    1usize,
                    st.mass_y,
                    st.stiffness_y,
                    st.damping_y,
                    st.y0,
                    JointLabel::StandY,
                ),
            ];
            let (outer, inner) = if st.mass_x >= st.mass_y {
                (axes[0], axes[1])
            } else {
                (axes[1], axes[0])
            };
            let masses = [outer.1 - inner.1, inner.1 - hp.rotor.hub_mass];
            let mut parent = WORLD;
            for (index, (axis, _, k, c, _, label)) in [outer, inner].into_iter().enumerate() {
                let mut dir = Vector3::zeros();
                dir[axis] = 1.0;
                let (id, dof) = b.add(
                    link(
                        format!("stand_{}", ["x", "y"][axis]),
                        parent,
                        JointType::Prismatic { axis: dir },
                        JointParams {
                            stiffness: k,
                            damping: c,
                            ..JointParams::default()
                        },
                        Transform::identity(),
                        RigidInertia::point_mass(masses[index], Vector3::zeros()),
                    ),
                    Some(BodyKind::Carriage { index }),
                    Some(label),
                )?;
                carriages.push((id, dof.expect("a prismatic joint has one DOF"), axis));
                parent = id;
            }
            (parent, None)
        }
    };

    let m = &hp.rotor;
    let main_blade = |i: usize| m.resolved_blade(i);
    let main_spec = RotorSpec {
        kind: RotorKind::Main,
        prefix: "main",
        blade_count: m.blade_count,
        hub_mass: m.hub_mass,
        hub_inertia: m.hub_inertia,
        hub_radius: m.hub_radius,
        hub_placement: Transform::translation(Vector3::new(0.0, 0.0, m.hub_height)),
        hinge_offset: m.hinge_offset,
        lag_offset: m.lag_offset,
        flap_mode: m.flap.mode,
        lag_mode: m.lag.mode,
        feather: &m.feather,
        delta3: m.delta3,
        speed: &m.speed,
        gearing: 1.0,
        blade: &main_blade,
        swash: m.swashplate,
        droop: m.droop,
        aero: &m.aero,
        collective: m.collective,
    };
    // Inflow states come after every controller state: numbered here, placed at the end.
    let mut inflows = 0usize;
    let mut next_inflow = || {
        inflows += 1;
        inflows - 1
    };
    let mut main = b.rotor(support, &main_spec, 0, &mut next_inflow)?;
    let mut nc = PidState::LEN;

    let t = &hp.tail_rotor;
    let tail = if t.enabled {
        let tail_blade = |i: usize| t.resolved_blade(i);
        // Hub axes in fuselage axes: x → x, y → −z, z (shaft) → +y.
        let rot = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0);
        let spec = RotorSpec {
            kind: RotorKind::Tail,
            prefix: "tail",
            blade_count: t.blade_count,
            hub_mass: t.hub_mass,
            hub_inertia: t.hub_inertia,
            hub_radius: t.hub_radius,
            hub_placement: Transform::from_rotation_translation(rot, Vector3::new(t.x, t.y, t.z)),
            hinge_offset: t.hinge_offset,
            lag_offset: 0.0,
            flap_mode: t.flap.mode,
            lag_mode: HingeMode::Locked,
            feather: &t.feather,
            delta3: t.delta3,
            speed: &t.speed,
            gearing: t.gearing,
            blade: &tail_blade,
            swash: Swashplate {
                pitch_min: f64::NEG_INFINITY,
                pitch_max: f64::INFINITY,
                ..Swashplate::default()
            },
            droop: DroopStop::default(),
            aero: &t.aero,
            collective: t.collective,
        };
        let layout = b.rotor(support, &spec, nc, &mut next_inflow)?;
        nc += PidState::LEN;
        Some(layout)
    } else {
        None
    };
    let mut tail = tail;
    let hold_ctrl = free_base.map(|_| {
        let start = nc;
        nc += 6;
        start
    });
    for a in std::iter::once(&mut main)
        .chain(tail.as_mut())
        .filter_map(|r| r.aero.as_mut())
    {
        if let Some(i) = a.inflow.as_mut() {
            *i += nc;
        }
    }
    nc += inflows;
    if m.swashplate.actuator_lag > 0.0 {
        main.actuator = Some(nc);
        nc += 3;
    }
    let Builder {
        mb, kinds, dofs, ..
    } = b;
    let model = mb.build().map_err(model_error)?;
    let layout = Layout {
        support,
        free_base,
        carriages,
        main,
        tail,
        hold_ctrl,
        nc,
        body_kinds: kinds,
    };
    Ok((model, layout, dofs))
}

/// Controller labels of the controller block, in order.
pub(crate) fn controller_labels(layout: &Layout) -> Vec<ControllerLabel> {
    let mut out = vec![
        ControllerLabel::SpeedIntegral(RotorKind::Main),
        ControllerLabel::SpeedFilter(RotorKind::Main),
    ];
    if layout.tail.is_some() {
        out.push(ControllerLabel::SpeedIntegral(RotorKind::Tail));
        out.push(ControllerLabel::SpeedFilter(RotorKind::Tail));
    }
    if layout.hold_ctrl.is_some() {
        for j in [
            JointLabel::FuselageX,
            JointLabel::FuselageY,
            JointLabel::FuselageZ,
            JointLabel::FuselageRoll,
            JointLabel::FuselagePitch,
            JointLabel::FuselageYaw,
        ] {
            out.push(ControllerLabel::HoldIntegral(j));
        }
    }
    for r in std::iter::once(&layout.main).chain(layout.tail.as_ref()) {
        if let Some(a) = r.aero.as_ref().filter(|a| a.inflow.is_some()) {
            out.push(ControllerLabel::Inflow(r.kind));
            if a.gradient {
                out.extend((0..2).map(|k| ControllerLabel::InflowGradient(r.kind, k)));
            }
        }
    }
    if layout.main.actuator.is_some() {
        out.extend((0..3).map(ControllerLabel::Actuator));
    }
    out
}
