//! Analyses of a whole scenario: operating points, linearization, modes in the rotating or
//! multi-blade frame, root loci over any scenario key, Campbell (fan) data, and stability
//! against rotor speed (eigenvalues where the multi-blade system is time-invariant, Floquet
//! where it stays periodic).
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | Ω | main rotor speed (`rotor.speed.omega_set`) | rad/s |
//! | ψ | main hub azimuth (blade 1 azimuth) | rad |
//! | A, A_M | state matrix in blade / multi-blade coordinates | 1/s |
//! | T = 2π/Ω | period of the fixed-frame system | s |

use super::{
    AnalysisError, DofInfo, EquilibriumOptions, FloquetOptions, FloquetResult, LinearModel,
    Linearizable, LinearizeOptions, LocusModel, LocusPoint, LocusSweep, MbcTransform, Mode,
    SweepSpec, find_equilibrium, linearize, modes_of, state_jacobian,
};
use super::{floquet, floquet_magnus};
use crate::integrate::System;
use crate::models::helicopter::{RotorKind, tangent_names};
use crate::models::{AnyModel, Model, Simulation};
use crate::scenario::{Mount, Scenario};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::f64::consts::TAU;
use std::sync::{Arc, Mutex};

/// The scenario key of the main rotor speed, rad/s.
pub const OMEGA_KEY: &str = "rotor.speed.omega_set";

/// Where to linearize.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OperatingPoint {
    /// The scenario's initial state at t = 0.
    Initial,
    /// The state reached by simulating the scenario (its own integrator and step) to time t, s.
    Time(f64),
    /// A (relative) equilibrium found by Newton from the initial state, with the hub azimuths
    /// frozen (a rotor at constant speed keeps turning).
    Equilibrium,
}

/// The coordinates the modes are given in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Frame {
    /// Multi-blade coordinates when the hub support moves and the main rotor has N ≥ 3
    /// blades (the blade-coordinate system is then periodic), else blade coordinates.
    Auto,
    /// Blade (rotating-frame hinge) coordinates, as modeled.
    Rotating,
    /// Multi-blade (Coleman) coordinates of the main rotor: fixed frame.
    MultiBlade,
    /// Rotating-frame frequencies from the multi-blade system, for a root locus or fan diagram
    /// in blade terms. When the hub moves and N ≥ 3 the blade-coordinate system is periodic,
    /// and freezing it at one azimuth (`Rotating`) misplaces real parts (a slightly "unstable"
    /// flap root of a conservative rotor); the multi-blade system is time-invariant, so its
    /// eigenvalues are used, each cyclic mode shown at its rotating-frame frequency |ω_f − hΩ|
    /// (collective and differential modes have the same frequency in both frames, and real
    /// parts are the same in both). Otherwise the same as `Rotating`.
    RotatingFromMultiBlade,
}

fn scenario_err(e: impl std::fmt::Display) -> AnalysisError {
    AnalysisError::Scenario(e.to_string())
}

/// Applies `key=value` settings to a scenario, naming the key on error.
pub fn apply_settings(
    s: &mut Scenario,
    settings: &[(String, String)],
) -> Result<(), AnalysisError> {
    for (k, v) in settings {
        s.set(k, v).map_err(scenario_err)?;
    }
    Ok(())
}

/// A linearization-ready operating point of a scenario's model.
pub struct Operating {
    /// The model (inputs as in the scenario).
    pub model: AnyModel,
    /// Time of the operating point, s.
    pub time: f64,
    /// State (length `state_len`).
    pub state: Vec<f64>,
    /// Equilibrium residual when found by Newton, SI units of the state rate.
    pub residual: Option<f64>,
}

/// How long a closed-loop rig is flown to give Newton a second start, s (at most its run).
const SETTLE_TIME: f64 = 30.0;

/// The state of `s` after `seconds` (at most its run's duration) of simulation, holding the
/// set-point of t = 0 (its steps moved past the simulated time).
fn settle(s: &Scenario, seconds: f64) -> Result<Vec<f64>, AnalysisError> {
    let t = seconds.min(s.run.duration);
    let mut held = s.clone();
    held.model.hold_setpoints(t);
    let mut sim = Simulation::new(&held).map_err(scenario_err)?;
    while sim.time() < t - 0.5 * sim.dt() {
        sim.step()?;
    }
    Ok(sim.state().to_vec())
}

/// Builds the model of `s` and finds the operating point `at`.
pub fn operating_point(s: &Scenario, at: OperatingPoint) -> Result<Operating, AnalysisError> {
    let mut heli = AnyModel::new(s).map_err(scenario_err)?;
    match at {
        OperatingPoint::Initial => {
            let state = heli.initial_state();
            Ok(Operating {
                model: heli,
                time: 0.0,
                state,
                residual: None,
            })
        }
        OperatingPoint::Time(t) => {
            // Reaching t takes t / dt steps: bounded like a run, before any step is taken.
            let t_max = crate::scenario::MAX_RUN_STEPS * s.run.dt;
            if !(t.is_finite() && (0.0..=t_max).contains(&t)) {
                return Err(AnalysisError::OutOfRange {
                    name: "at (time)".into(),
                    value: t,
                    range: format!(
                        "[0, {t_max:e}] s (at most {:e} steps of run.dt = {} s)",
                        crate::scenario::MAX_RUN_STEPS,
                        s.run.dt
                    ),
                });
            }
            let mut sim = Simulation::new(s).map_err(scenario_err)?;
            while sim.time() < t - 0.5 * sim.dt() {
                sim.step()?;
            }
            let state = sim.state().to_vec();
            Ok(Operating {
                model: heli,
                time: sim.time(),
                state,
                residual: None,
            })
        }
        OperatingPoint::Equilibrium => {
            let options = EquilibriumOptions {
                frozen: heli.equilibrium_frozen(),
                tolerance: 1e-8,
                ..Default::default()
            };
            let x0 = heli.initial_state();
            let eq = match find_equilibrium(&mut heli, 0.0, &x0, &options) {
                Ok(eq) => eq,
                // A closed-loop rig may start outside Newton's basin (a multirotor in wind starts
                // from its still-air hover): fly it for a while and start Newton where it settles.
                Err(first) if heli.capabilities().setpoints => {
                    let settled = settle(s, SETTLE_TIME).map_err(|_| first.clone())?;
                    find_equilibrium(&mut heli, 0.0, &settled, &options).map_err(|_| first)?
                }
                Err(e) => return Err(e),
            };
            Ok(Operating {
                model: heli,
                time: 0.0,
                state: eq.state,
                residual: Some(eq.residual),
            })
        }
    }
}

/// Linearizes scenario `s` about `at`: A, B, C, D with inputs (drive torques, collective
/// pitch, external forces) and every sensor channel as an output.
pub fn linearize_scenario(s: &Scenario, at: OperatingPoint) -> Result<LinearModel, AnalysisError> {
    let mut op = operating_point(s, at)?;
    let mut lm = linearize(
        &mut op.model,
        op.time,
        &op.state,
        &LinearizeOptions::default(),
    )?;
    lm.equilibrium_residual = op.residual;
    lm.state_names = tangent_names(&op.model);
    Ok(lm)
}

/// The modes of a scenario, as the stable JSON shape `{"omega": .., "modes": [..]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModesReport {
    /// Main rotor speed at the operating point, rad/s.
    pub omega: f64,
    /// Coordinates of the modes: "rotating" (blade) or "multi_blade" (fixed frame).
    pub frame: Frame,
    /// Time of the operating point, s.
    pub time: f64,
    /// Equilibrium residual when the operating point came from Newton.
    pub equilibrium_residual: Option<f64>,
    /// The modes, by frequency.
    pub modes: Vec<Mode>,
}

/// Whether the rotor hub moves (so that multi-blade coordinates make the system
/// time-invariant): a helicopter not welded to the ground, with 3 or more blades.
fn hub_moves_with_blades(s: &Scenario, model: &AnyModel) -> bool {
    let moves = s
        .helicopter()
        .is_some_and(|h| h.fuselage.mount != Mount::Fixed);
    moves && model.capabilities().blade_count >= 3
}

fn resolve_frame(s: &Scenario, model: &AnyModel, frame: Frame) -> Frame {
    match frame {
        Frame::Auto if hub_moves_with_blades(s, model) => Frame::MultiBlade,
        Frame::Auto => Frame::Rotating,
        Frame::RotatingFromMultiBlade if !hub_moves_with_blades(s, model) => Frame::Rotating,
        Frame::MultiBlade if model.capabilities().blade_count == 0 => Frame::Rotating,
        f => f,
    }
}

/// A (and the DOFs labeling it) at the operating point, in the requested frame.
fn state_matrix(
    heli: &mut AnyModel,
    t: f64,
    x: &[f64],
    frame: Frame,
) -> Result<(DMatrix<f64>, Vec<DofInfo>, f64), AnalysisError> {
    let n = heli.tangent_len();
    let mut a = DMatrix::zeros(n, n);
    let rel = LinearizeOptions::default().rel_step;
    state_jacobian(heli, t, x, rel, |h, j| h.tangent_scale(x, j), &mut a)?;
    let dofs = heli.dofs();
    // The rotor speed that labels blade modes (per rev); none for a model without blades.
    let omega = if heli.capabilities().blade_count > 0 {
        heli.main_rotor_speed(x)
    } else {
        0.0
    };
    if matches!(frame, Frame::MultiBlade | Frame::RotatingFromMultiBlade) {
        let tr = MbcTransform::new(&dofs, n, 0)?;
        let psi = Linearizable::rotor_azimuth(heli, x, 0).unwrap_or(0.0);
        let am = tr.transform_state_matrix(&a, psi, omega)?;
        return Ok((am, tr.mbc_dofs(&dofs), omega));
    }
    Ok((a, dofs, omega))
}

/// Modes of scenario `s` at `at`, in `frame`.
pub fn scenario_modes(
    s: &Scenario,
    at: OperatingPoint,
    frame: Frame,
) -> Result<ModesReport, AnalysisError> {
    let mut op = operating_point(s, at)?;
    let frame = resolve_frame(s, &op.model, frame);
    let (a, dofs, omega) = state_matrix(&mut op.model, op.time, &op.state, frame)?;
    let eig = super::eigen_decomposition(&a)?;
    let modes = super::modes::modes_from_eigen_in(
        &eig,
        &dofs,
        omega,
        frame == Frame::RotatingFromMultiBlade,
    );
    Ok(ModesReport {
        omega,
        frame,
        time: op.time,
        equilibrium_residual: op.residual,
        modes,
    })
}

/// A root-locus sweep of scenario `s` over `spec.param` (any numeric scenario key), one
/// parameter value per `step()`. The key is checked before the sweep starts.
pub fn scenario_locus(
    s: &Scenario,
    spec: SweepSpec,
    at: OperatingPoint,
    frame: Frame,
) -> Result<
    LocusSweep<impl Fn(f64) -> Result<LocusModel, AnalysisError> + Send + Sync + use<>>,
    AnalysisError,
> {
    scenario_locus_sharing(s, spec, at, frame, None)
}

/// Operating points one sweep found, for another sweep over the same scenario and values (the
/// two frames of a fan diagram): by the value's bits, taken out by the first sweep to ask for a
/// value the other computed. An operating point is a function of the value alone, so a shared
/// one is the one the sweep would have found, bit for bit.
#[derive(Default)]
struct SharedOperatingPoints(Mutex<HashMap<u64, FoundPoint>>);

/// What [`Operating`] holds besides its model: time, state and equilibrium residual.
struct FoundPoint {
    time: f64,
    state: Vec<f64>,
    residual: Option<f64>,
}

impl SharedOperatingPoints {
    /// The operating point of `sc` at sweep value `value`: the other sweep's if it found it
    /// first (rebuilt around its time and state), else found here and left for the other sweep.
    fn get(
        &self,
        sc: &Scenario,
        value: f64,
        at: OperatingPoint,
    ) -> Result<Operating, AnalysisError> {
        let found = self
            .0
            .lock()
            .expect("no sweep panics holding the lock")
            .remove(&value.to_bits());
        if let Some(p) = found {
            return Ok(Operating {
                model: AnyModel::new(sc).map_err(scenario_err)?,
                time: p.time,
                state: p.state,
                residual: p.residual,
            });
        }
        let op = operating_point(sc, at)?;
        let p = FoundPoint {
            time: op.time,
            state: op.state.clone(),
            residual: op.residual,
        };
        self.0
            .lock()
            .expect("no sweep panics holding the lock")
            .insert(value.to_bits(), p);
        Ok(op)
    }
}

/// [`scenario_locus`], its operating points shared with another sweep through `shared`.
fn scenario_locus_sharing(
    s: &Scenario,
    spec: SweepSpec,
    at: OperatingPoint,
    frame: Frame,
    shared: Option<Arc<SharedOperatingPoints>>,
) -> Result<
    LocusSweep<impl Fn(f64) -> Result<LocusModel, AnalysisError> + Send + Sync + use<>>,
    AnalysisError,
> {
    s.get(&spec.param).map_err(scenario_err)?;
    let base = s.clone();
    let key = spec.param.clone();
    LocusSweep::new(spec, move |value: f64| {
        let mut sc = base.clone();
        sc.set(&key, &format!("{value:e}")).map_err(scenario_err)?;
        let mut op = match &shared {
            Some(points) => points.get(&sc, value, at)?,
            None => operating_point(&sc, at)?,
        };
        let fr = resolve_frame(&sc, &op.model, frame);
        let (a, dofs, omega) = state_matrix(&mut op.model, op.time, &op.state, fr)?;
        Ok(LocusModel {
            a,
            dofs,
            omega,
            rotating_view: fr == Frame::RotatingFromMultiBlade,
        })
    })
}

/// Campbell (fan) data: modal frequencies against rotor speed in both frames.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CampbellData {
    /// The k of the k/rev lines to draw (ω = kΩ), 1 ..= N + 1.
    pub per_rev_lines: Vec<usize>,
    /// Blade-coordinate (rotating frame) modes per rotor speed, branch-tracked.
    pub rotating: Vec<LocusPoint>,
    /// Multi-blade-coordinate (fixed frame) modes per rotor speed, branch-tracked; empty when
    /// the main rotor has fewer than 3 blades.
    pub fixed: Vec<LocusPoint>,
}

/// The rotor-speed key of the model of `s`, or an error saying that the study needs a
/// bladed rotor to sweep.
fn speed_key(s: &Scenario, study: &str) -> Result<&'static str, AnalysisError> {
    let model = AnyModel::new(s).map_err(scenario_err)?;
    model.capabilities().rotor_speed_key.ok_or_else(|| {
        AnalysisError::Unsupported(format!(
            "{study} sweeps a bladed rotor's speed, and the {} has none; a root locus over \
             any parameter (`rotorlab locus`) or the modes (`rotorlab modes`) work on it",
            s.kind().title()
        ))
    })
}

/// `s` with its rotor held at constant speed, for `study` (refused without a bladed rotor).
fn constant_speed(s: &Scenario, study: &str) -> Result<Scenario, AnalysisError> {
    speed_key(s, study)?;
    let mut sc = s.clone();
    sc.set("rotor.speed.mode", "constant")
        .map_err(scenario_err)?;
    Ok(sc)
}

/// The two sliceable sweeps of a fan (Campbell) diagram over rotor speed, the rotor held at
/// constant speed: the rotating frame as blade frequencies of the multi-blade modes
/// ([`Frame::RotatingFromMultiBlade`]: exact real parts when the hub moves, cyclic modes at
/// |ω_f − hΩ|), and the fixed frame in multi-blade coordinates (None below 3 blades). The page's
/// fan diagram and `rotorlab campbell` both run these, so they give the same numbers.
pub fn campbell_sweeps(
    s: &Scenario,
    spec: SweepSpec,
    at: OperatingPoint,
) -> Result<(LocusSweepBox, Option<LocusSweepBox>), AnalysisError> {
    let sc = constant_speed(s, "a fan (Campbell) diagram")?;
    let nb = sc.helicopter().map_or(0, |h| h.rotor.blade_count);
    if nb < 3 {
        let rotating = scenario_locus(&sc, spec, at, Frame::RotatingFromMultiBlade)?;
        return Ok((Box::new(rotating), None));
    }
    // Both frames at the same operating points: each found once, by whichever sweep comes first.
    let shared = Arc::new(SharedOperatingPoints::default());
    let rotating: LocusSweepBox = Box::new(scenario_locus_sharing(
        &sc,
        spec.clone(),
        at,
        Frame::RotatingFromMultiBlade,
        Some(Arc::clone(&shared)),
    )?);
    let fixed: Option<LocusSweepBox> = Some(Box::new(scenario_locus_sharing(
        &sc,
        spec,
        at,
        Frame::MultiBlade,
        Some(shared),
    )?));
    Ok((rotating, fixed))
}

/// A root-locus sweep with its closure type erased, so that front ends can hold and slice it.
pub type LocusSweepBox = Box<dyn SliceableSweep>;

/// What a front end needs of a running sweep: one value per [`SliceableSweep::step`].
pub trait SliceableSweep {
    /// Computes the next parameter value.
    fn step(&mut self) -> Result<(), AnalysisError>;
    /// Whether every value is computed.
    fn is_done(&self) -> bool;
    /// (values done, values in all).
    fn progress(&self) -> (usize, usize);
    /// The points computed so far.
    fn points(&self) -> &[LocusPoint];
    /// Computes every remaining value (on every core natively, see [`LocusSweep::finish`]).
    fn finish(&mut self) -> Result<(), AnalysisError>;
}

impl<F: Fn(f64) -> Result<super::LocusModel, AnalysisError> + Sync> SliceableSweep
    for LocusSweep<F>
{
    fn step(&mut self) -> Result<(), AnalysisError> {
        LocusSweep::step(self).map(|_| ())
    }
    fn finish(&mut self) -> Result<(), AnalysisError> {
        LocusSweep::finish(self)
    }
    fn is_done(&self) -> bool {
        LocusSweep::is_done(self)
    }
    fn progress(&self) -> (usize, usize) {
        LocusSweep::progress(self)
    }
    fn points(&self) -> &[LocusPoint] {
        LocusSweep::points(self)
    }
}

/// Campbell data of `s` at the rotor speeds `omegas` (rad/s), the rotor held at constant speed
/// (the sweeps of [`campbell_sweeps`], run to the end).
pub fn campbell(
    s: &Scenario,
    omegas: &[f64],
    at: OperatingPoint,
) -> Result<CampbellData, AnalysisError> {
    let (from, to) = match (omegas.first(), omegas.last()) {
        (Some(a), Some(b)) => (*a, *b),
        _ => {
            return Err(AnalysisError::EmptySweep {
                param: "omega".into(),
            });
        }
    };
    let spec = SweepSpec {
        param: OMEGA_KEY.into(),
        from,
        to,
        steps: omegas.len(),
        spacing: super::Spacing::Linear,
    };
    let nb = s.helicopter().map_or(0, |h| h.rotor.blade_count);
    let (mut rotating, fixed) = campbell_sweeps(s, spec, at)?;
    let run = |sw: &mut LocusSweepBox| -> Result<Vec<LocusPoint>, AnalysisError> {
        sw.finish()?;
        Ok(sw.points().to_vec())
    };
    let rotating = run(&mut rotating)?;
    let fixed = match fixed {
        Some(mut f) => run(&mut f)?,
        None => Vec::new(),
    };
    Ok(CampbellData {
        per_rev_lines: (1..=nb + 1).collect(),
        rotating,
        fixed,
    })
}

/// One point of a stability sweep: `{"omega": .., "max_re": .., "label": ..}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilityPoint {
    /// Rotor speed, rad/s.
    pub omega: f64,
    /// Real part of the least stable mode, 1/s. Neutral zeros and the drive-train / controller
    /// modes (led by a hub rotation or a controller state: the speed-hold poles) are excluded.
    pub max_re: f64,
    /// Label of that mode.
    pub label: String,
    /// Its frequency (fixed frame where resolved), rad/s.
    pub freq_rad_s: f64,
    /// "eigen" (time-invariant multi-blade or rotating system) or "floquet" (periodic).
    pub method: String,
}

/// Whether the multi-blade state matrix of the operating point changes with azimuth.
fn is_periodic(op: &mut Operating) -> Result<bool, AnalysisError> {
    let AnyModel::Helicopter(h) = &mut op.model else {
        return Ok(false);
    };
    let n = h.tangent_len();
    let dofs = h.dofs();
    let Ok(tr) = MbcTransform::new(&dofs, n, 0) else {
        return Ok(true);
    };
    let omega = h.rotor_speed(&op.state);
    let q_hub = h.layout.main.hub.q;
    let mut mats = Vec::new();
    for dpsi in [0.0, 0.37] {
        let mut x = op.state.clone();
        x[q_hub] += dpsi;
        let mut a = DMatrix::zeros(n, n);
        state_jacobian(
            &mut **h,
            op.time,
            &x,
            1e-6,
            |hh, j| hh.tangent_scale(&x, j),
            &mut a,
        )?;
        mats.push(tr.transform_state_matrix(&a, x[q_hub], omega)?);
    }
    let scale = mats[0].amax().max(1e-300);
    Ok((&mats[1] - &mats[0]).amax() > 1e-5 * scale)
}

/// Floquet analysis of `s` over one main-rotor revolution along its periodic orbit.
///
/// Where the relative equilibrium (the Newton equilibrium with the hubs turning at their speeds:
/// x(t) = x_eq with each hub angle advanced by Ω t) is a solution, as for a rotor in vacuum or in
/// axial flow, the orbit is that (in vacuum it is used always: with a small unbalance it is nearly
/// one), and the fourth-order Magnus integrator of the variational
/// equation runs along it with 256 steps per revolution (see [`floquet_magnus`]; stiff speed
/// loops need no small steps). In forward flight it is not a solution (the blades flap once per
/// revolution), or Newton finds none: the run settles from it (or from the initial state) for [`ORBIT_SETTLE_REVS`] revolutions, must then repeat
/// itself to 1e-6 over a revolution (else the analysis says so and gives no verdict), and the
/// monodromy comes from [`floquet`] along that orbit (RK4, 512 steps per revolution).
pub fn scenario_floquet(s: &Scenario) -> Result<FloquetResult, AnalysisError> {
    speed_key(s, "Floquet analysis over one rotor revolution")?;
    // In forward flight there may be no relative equilibrium at all (Newton then fails): the
    // orbit is found by settling from the initial state instead.
    let (mut op, equilibrium) = match operating_point(s, OperatingPoint::Equilibrium) {
        Ok(op) => (op, true),
        Err(AnalysisError::EquilibriumNotFound { .. }) => {
            (operating_point(s, OperatingPoint::Initial)?, false)
        }
        Err(e) => return Err(e),
    };
    let AnyModel::Helicopter(heli) = &mut op.model else {
        return Err(AnalysisError::Unsupported(
            "Floquet analysis needs a periodic model".into(),
        ));
    };
    let omega = heli.rotor_speed(&op.state);
    if !(omega.is_finite() && omega.abs() > 1e-6) {
        return Err(AnalysisError::OutOfRange {
            name: "rotor speed (Floquet period 2π/Ω)".into(),
            value: omega,
            range: "nonzero rad/s".into(),
        });
    }
    let nq = heli.model().nq();
    let hubs: Vec<(usize, f64)> = [RotorKind::Main, RotorKind::Tail]
        .into_iter()
        .filter_map(|r| {
            let v = heli.hub_velocity_index(r)?;
            let q = heli.model().q_range(heli.model().v_owner(v)?).start;
            Some((q, op.state[nq + v]))
        })
        .collect();
    // The system repeats when every rotor has made whole turns: a tail rotor geared 5.25:1
    // after 4 main-rotor revolutions.
    let revs = common_revolutions(omega, hubs.iter().skip(1).map(|&(_, w)| w))?;
    let period = revs as f64 * TAU / omega.abs();
    let (x_eq, t0) = (op.state.clone(), op.time);
    let relative = |t: f64, x: &mut [f64]| {
        x.copy_from_slice(&x_eq);
        for &(q, w) in &hubs {
            x[q] += w * (t - t0);
        }
    };
    // In vacuum (and in air about an axisymmetric flow) the relative equilibrium is the
    // nominal, as it has always been: a small unbalance makes it only nearly a solution, and
    // the linearization about it stays accurate to the unbalance's square. In air a relative
    // equilibrium that does not hold means forward flight, and the orbit is settled for.
    let in_air = s.helicopter().is_some_and(|h| h.rotor.aero.enabled);
    let revolution = TAU / omega.abs();
    if equilibrium
        && (!in_air || relative_equilibrium_holds(&mut **heli, t0, revolution, &relative)?)
    {
        let opts = FloquetOptions {
            steps: 256 * revs,
            ..FloquetOptions::new(period)
        };
        return floquet_magnus(&mut **heli, t0, relative, &opts);
    }
    let opts = FloquetOptions {
        steps: 512 * revs,
        ..FloquetOptions::new(period)
    };
    let periods = (
        ORBIT_SETTLE_REVS.div_ceil(revs),
        ORBIT_SETTLE_MAX_REVS.div_ceil(revs),
    );
    let (t1, x1) = settle_orbit(&mut **heli, t0, &x_eq, period, periods, opts.steps)?;
    floquet(&mut **heli, t1, &x1, &opts)
}

/// Main-rotor revolutions a forward-flight run settles for at least before its Floquet analysis
/// (rounded up to whole common periods).
pub const ORBIT_SETTLE_REVS: usize = 40;
/// Main-rotor revolutions it may settle for at most, waiting for the orbit to repeat itself.
pub const ORBIT_SETTLE_MAX_REVS: usize = 400;

/// Most main-rotor revolutions a common period of the rotors may span.
pub const MAX_COMMON_REVS: usize = 12;

/// The fewest main-rotor revolutions k (1 ..= [`MAX_COMMON_REVS`]) after which every other rotor
/// of speed in `others` (rad/s) has turned a whole number of times too, for a main rotor at
/// `omega` (rad/s): the period of the system is k·2π/Ω. Speed ratios are taken to 1e-9.
pub(crate) fn common_revolutions(
    omega: f64,
    others: impl Iterator<Item = f64>,
) -> Result<usize, AnalysisError> {
    let ratios: Vec<f64> = others.map(|w| (w / omega).abs()).collect();
    let whole = |x: f64| (x - x.round()).abs() <= 1e-9 * x.max(1.0);
    (1..=MAX_COMMON_REVS)
        .find(|&k| ratios.iter().all(|&r| whole(k as f64 * r)))
        .ok_or_else(|| {
            let list: Vec<String> = ratios.iter().map(|r| format!("{r:.6}")).collect();
            AnalysisError::Unsupported(format!(
                "the rotors turn at {} times the main rotor's speed, which repeats only after more than {MAX_COMMON_REVS} main-rotor revolutions (or never): the system has no period short enough for a Floquet analysis",
                list.join(", ")
            ))
        })
}

/// Whether the relative equilibrium `relative(t, x)` solves the dynamics: the rates at a quarter
/// of a revolution later are those at t0 (every acceleration and controller rate zero, the hub
/// angles advancing), to 1e-7 of the largest rate.
fn relative_equilibrium_holds<S: Linearizable + ?Sized>(
    sys: &mut S,
    t0: f64,
    period: f64,
    relative: &dyn Fn(f64, &mut [f64]),
) -> Result<bool, AnalysisError> {
    let (ns, n) = (sys.state_len(), sys.tangent_len());
    let mut x = vec![0.0; ns];
    let mut rates = [vec![0.0; n], vec![0.0; n]];
    for (k, t) in [t0, t0 + 0.2317 * period].into_iter().enumerate() {
        relative(t, &mut x);
        sys.tangent_derivative(t, &x, &mut rates[k])?;
    }
    let scale = rates[0].iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    let diff = rates[0]
        .iter()
        .zip(&rates[1])
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    Ok(diff <= 1e-7 * scale)
}

/// Runs `sys` from (t0, x0) for at least `periods` periods of `period` s at `steps` RK4 steps
/// each, and on, up to `max_periods`, until a period repeats itself (every tangent component but
/// the hub angles' within 1e-6 of its scale: slow loops such as a position hold's integrator take
/// longer to settle than the rotor). Returns the time and state on the orbit, or says which
/// component still drifts.
fn settle_orbit<S: Linearizable + ?Sized>(
    sys: &mut S,
    t0: f64,
    x0: &[f64],
    period: f64,
    (periods, max_periods): (usize, usize),
    steps: usize,
) -> Result<(f64, Vec<f64>), AnalysisError> {
    let h = period / steps as f64;
    let mut rk = crate::integrate::Rk4::new(sys.state_len());
    let mut x = x0.to_vec();
    let mut t = t0;
    let mut last = x.clone();
    let n = sys.tangent_len();
    let mut d = vec![0.0; n];
    let dofs = sys.dofs();
    let mut worst = (f64::NAN, 0usize);
    for done in 1..=max_periods.max(periods) {
        last.clone_from(&x);
        for _ in 0..steps {
            rk.step(sys, t, &mut x, h)?;
            t += h;
        }
        if done < periods {
            continue;
        }
        sys.local_difference(&last, &x, &mut d);
        worst = (0.0, 0);
        for (j, dj) in d.iter().enumerate() {
            // A hub angle advances by whole turns each period: that is the orbit, not a drift.
            let is_hub = dofs
                .iter()
                .any(|f| f.position == j && f.role == crate::models::DofRole::Drive);
            let rel = if is_hub {
                0.0
            } else {
                dj.abs() / sys.tangent_scale(&x, j).max(1.0)
            };
            if rel.is_nan() || rel > worst.0 {
                worst = (rel, j);
            }
        }
        if worst.0 <= 1e-6 {
            return Ok((t, x));
        }
    }
    // The DOF's own label ("tail blade 1 flap rate"), as the mode tables name it.
    let j = worst.1;
    let name = dofs
        .iter()
        .find_map(|f| {
            if f.position == j {
                Some(f.label.clone())
            } else if f.rate == Some(j) {
                Some(format!("{} rate", f.label))
            } else {
                None
            }
        })
        .unwrap_or_else(|| sys.tangent_name(j));
    Err(AnalysisError::Unsupported(format!(
        "the response did not settle into a periodic orbit in {:.0} s (the {name} still changes by {:.1e} per period of {period:.4} s), so there is no Floquet verdict: an unstable or lightly damped mode",
        max_periods.max(periods) as f64 * period,
        worst.0
    )))
}

/// Whether a mode belongs to the drive train or a controller (its leading DOF's role): the slow
/// speed-hold and integrator poles, not rotor or airframe dynamics.
fn is_drive_mode(m: &Mode) -> bool {
    m.role.is_drive_or_controller()
}

fn least_stable_of<'a>(modes: impl Iterator<Item = &'a Mode>, omega: f64) -> Option<&'a Mode> {
    let tol = 1e-5 * omega.abs().max(1.0);
    modes
        .filter(|m| m.natural_freq_rad_s > tol && !is_drive_mode(m))
        .max_by(|a, b| a.re.total_cmp(&b.re))
}

/// Least-stable real part against rotor speed (rad/s), the rotor at constant speed, from the
/// (relative) equilibrium at each speed: eigenvalues of the multi-blade (or, on a fixed
/// support, blade-coordinate) state matrix where it is time-invariant, Floquet where not.
pub fn stability(s: &Scenario, omegas: &[f64]) -> Result<Vec<StabilityPoint>, AnalysisError> {
    if omegas.is_empty() {
        return Err(AnalysisError::EmptySweep {
            param: "omega".into(),
        });
    }
    let base = constant_speed(s, "stability against rotor speed")?;
    let threads = super::parallel::worker_threads();
    super::parallel::map_ordered(omegas, threads, |&w| stability_point(&base, w))
        .into_iter()
        .collect()
}

/// One point of [`stability`]: the least stable mode of `base` at rotor speed `w`, by Floquet
/// where the multi-blade system is periodic, else by the eigenvalues.
fn stability_point(base: &Scenario, w: f64) -> Result<StabilityPoint, AnalysisError> {
    let mut sc = base.clone();
    sc.set(OMEGA_KEY, &format!("{w:e}")).map_err(scenario_err)?;
    let mut op = operating_point(&sc, OperatingPoint::Equilibrium)?;
    let frame = resolve_frame(&sc, &op.model, Frame::Auto);
    let periodic = frame == Frame::MultiBlade && is_periodic(&mut op)?;
    let point = if periodic {
        let fl = scenario_floquet(&sc)?;
        let m = least_stable_of(fl.modes.iter().map(|m| &m.mode), w)
            .ok_or_else(|| AnalysisError::Unsupported("no non-neutral Floquet mode".into()))?;
        StabilityPoint {
            omega: w,
            max_re: m.re,
            label: m.label.clone(),
            freq_rad_s: m.freq_rad_s,
            method: "floquet".into(),
        }
    } else {
        let (a, dofs, omega) = state_matrix(&mut op.model, op.time, &op.state, frame)?;
        let modes = modes_of(&a, &dofs, omega)?;
        let m = least_stable_of(modes.iter(), w)
            .ok_or_else(|| AnalysisError::Unsupported("no non-neutral mode".into()))?;
        StabilityPoint {
            omega: w,
            max_re: m.re,
            label: m.label.clone(),
            freq_rad_s: m.freq_rad_s,
            method: "eigen".into(),
        }
    };
    Ok(point)
}
