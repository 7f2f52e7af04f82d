//! Blade-element aerodynamics of the helicopter's rotors: the stations of each blade, the
//! relative air velocity there from the multibody kinematics, the loads applied to the blade
//! bodies, and the rotor's inflow states (uniform, or Pitt–Peters' three).
//!
//! Each station is a strip at radius r of the undeflected span. Its section axes are the blade
//! axes (x span, y leading edge, z up at zero pitch), which already hold the feather angle (a
//! free hinge's angle, or a locked one's fixed pitch); to them are added the twist
//! θ_tw (r/R − 0.75) and, for a locked feather hinge, the swashplate's departure from the
//! fixed pitch (a rigid pitch link, its inertia neglected). The air at a station is
//! w = V_wind − v_i ẑ_shaft − v_station, all from the state: hub, fuselage, flap, lag and
//! feather motion are in the station's velocity. The strip's force acts at the station on the
//! span axis (the quarter chord) and its moment about the span; paper 001 applies the resultant at
//! the blade CG instead, which loses the spanwise distribution that sets the flap moment.

use super::build::RotorLayout;
use crate::aero::{
    BladeStation, DiscFlow, DiscLoads, MomentumTheory, PittPetersInflow, Polar, blade_load,
    momentum_theory, pitt_peters_rate, uniform_inflow_rate,
};
use crate::multibody::Data;
use crate::spatial::ForceVec;
use nalgebra::Vector3;

/// The aerodynamics of one rotor, built from its `aero` section.
#[derive(Clone, Debug)]
pub(crate) struct RotorAeroLayout {
    /// The airfoil of every blade.
    pub polar: Polar,
    /// The strips of each blade: span from the feather hinge, width, lift share, twist.
    pub blade_stations: Vec<BladeStation>,
    /// Rotor radius R, m.
    pub radius: f64,
    /// Index of the induced-velocity state v_i (the mean v₀ with Pitt–Peters) in the controller
    /// block (None: no inflow).
    pub inflow: Option<usize>,
    /// Pitt–Peters: the two gradient states follow v₀ (their components along the hub's
    /// non-rotating placement axes e1, e2).
    pub gradient: bool,
    /// For the closed-form comparison: solidity σ = N c/(πR), the attached-flow lift slope
    /// (1/rad) and zero-lift angle (rad), the profile drag and the tip-loss factor.
    pub solidity: f64,
    pub lift_slope: f64,
    pub zero_lift: f64,
    pub profile_drag: f64,
    pub tip_loss: f64,
}

/// What one rotor's aerodynamics did in the last evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct RotorAeroState {
    /// Thrust along +shaft, N.
    pub thrust: f64,
    /// Aerodynamic power absorbed by the blades, W (−Σ f·v over the stations).
    pub power: f64,
    /// Induced velocity v_i (the mean v₀ with Pitt–Peters), m/s.
    pub inflow: f64,
    /// Pitt–Peters lateral gradient v_s (toward shaft × downstream), m/s.
    pub inflow_lateral: f64,
    /// Pitt–Peters fore–aft gradient v_c (positive: more downwash downstream), m/s.
    pub inflow_longitudinal: f64,
    /// Advance ratio μ = V_p/(ΩR) of the free stream in the disc plane (0 with the rotor still).
    pub advance_ratio: f64,
    /// Axial inflow ratio λ_c = V_c/(ΩR) of the free stream down through the disc.
    pub axial_ratio: f64,
    /// Tip speed ΩR, m/s.
    pub tip_speed: f64,
}

/// The loads of rotor `r` (with aerodynamics `a`) in the kinematics held by `data`: adds them
/// to the blade bodies' external wrenches and writes the inflow rates into `dc`. `pitch(k)` is
/// blade k's extra pitch (rad) beyond its blade frame (the swashplate's departure from a locked
/// feather's fixed pitch; 0 for a free feather), `wind` the air velocity (m/s, world), `rho` the
/// density, `hub_angle` the hub joint's angle (rad), `c` the controller states.
#[allow(clippy::too_many_arguments)]
pub(crate) fn rotor_loads(
    r: &RotorLayout,
    a: &RotorAeroLayout,
    data: &mut Data,
    wind: Vector3<f64>,
    rho: f64,
    pitch: impl Fn(usize) -> f64,
    (hub_angle, c): (f64, &[f64]),
    dc: &mut [f64],
) -> RotorAeroState {
    let hub = r.hub.body;
    let r_hub = data.body_rotation(hub);
    let shaft = r_hub.column(2).into_owned();
    let hub_pos = data.body_position(hub);
    let v_mean = a.inflow.map_or(0.0, |i| c[i]);
    // Pitt–Peters only: the non-rotating disc axes e1, e2 (the hub's placement axes) and the
    // inflow gradient G in world axes, v(p) = v₀ + G·p/R at a point p of the disc (from the hub
    // center).
    let gradient = match (a.inflow, a.gradient) {
        (Some(i), true) => {
            let (s, co) = crate::trig::sin_cos(hub_angle);
            let e1 = r_hub * Vector3::new(co, -s, 0.0);
            let e2 = shaft.cross(&e1);
            Some((i, e1, e2, e1 * c[i + 1] + e2 * c[i + 2]))
        }
        _ => None,
    };
    let mut thrust = 0.0;
    let mut power = 0.0;
    let mut first_moment = Vector3::zeros();
    for (k, b) in r.blades.iter().enumerate() {
        // Blade axes: the rotations body → blade and world → body, the origin's velocity and the
        // angular velocity in blade axes (matrix–vector products only).
        let to_blade = &b.to_blade.rot;
        let world_to_body = &data.body_transform(b.body).rot;
        let vel = data.body_velocity(b.body);
        let w_bl = to_blade * vel.ang;
        let v0_bl = to_blade * vel.point_velocity(&b.to_blade.trans);
        let shaft_bl = to_blade * (world_to_body * shaft);
        // With Pitt–Peters the induced velocity along the blade is v₀ + G·p_o/R at the origin,
        // growing by G·x̂/R per metre of span; that growth enters the strips as a rotation would.
        let (mut v_origin, mut w_strips, mut place) = (v_mean, w_bl, None);
        if let Some((.., g)) = gradient {
            let origin = data.point_position(b.body, b.to_blade.trans) - hub_pos;
            // The span axis x̂ of the blade in world axes.
            let span = world_to_body.tr_mul(&to_blade.row(0).transpose());
            v_origin += g.dot(&origin) / a.radius;
            let slope = -shaft_bl * (g.dot(&span) / a.radius);
            w_strips = Vector3::new(w_bl.x, w_bl.y + slope.z, w_bl.z - slope.y);
            place = Some((origin, span));
        }
        let air_bl = to_blade * (world_to_body * wind) - shaft_bl * v_origin;
        let load = blade_load(
            &a.polar,
            rho,
            b.params.chord,
            pitch(k),
            &a.blade_stations,
            air_bl,
            v0_bl,
            w_strips,
        );
        let (force, moment) = (load.force, load.moment);
        // The air's work on a rigid blade: F·v0 + M·ω (M about the blade origin).
        power -= force.dot(&v0_bl) + moment.dot(&w_bl);
        let blade_thrust = force.dot(&shaft_bl);
        thrust += blade_thrust;
        if let Some((origin, span)) = place {
            // ∫ s f ds = M × x̂ in blade axes: the thrust's first moment along the span.
            let span_moment = Vector3::new(0.0, moment.z, -moment.y).dot(&shaft_bl);
            first_moment += origin * blade_thrust + span * span_moment;
        }
        // Into the body frame: force R f, moment R m + t × R f about the body origin.
        let f_body = to_blade.tr_mul(&force);
        let m_body = to_blade.tr_mul(&moment) + b.to_blade.trans.cross(&f_body);
        data.add_body_wrench(b.body, ForceVec::new(m_body, f_body));
    }
    let hub_v = data.point_velocity(hub, Vector3::zeros());
    let rel = wind - hub_v;
    let axial = -rel.dot(&shaft);
    let in_disc = rel + shaft * axial;
    let inplane = in_disc.norm();
    let flow = DiscFlow { inplane, axial };
    let mut state_gradient = (0.0, 0.0);
    match gradient {
        Some((i, e1, e2, g)) => {
            // Wind axes of the disc: downstream, and shaft × downstream (e1 with no in-plane
            // flow).
            let downstream = if inplane > 1e-9 {
                in_disc / inplane
            } else {
                e1
            };
            let lateral = shaft.cross(&downstream);
            let v = PittPetersInflow {
                mean: v_mean,
                lateral: g.dot(&lateral),
                longitudinal: g.dot(&downstream),
            };
            let loads = DiscLoads {
                thrust,
                lateral: first_moment.dot(&lateral) / a.radius,
                longitudinal: first_moment.dot(&downstream) / a.radius,
            };
            let rate = pitt_peters_rate(v, loads, rho, a.radius, flow);
            let g_rate = downstream * rate.longitudinal + lateral * rate.lateral;
            dc[i] = rate.mean;
            dc[i + 1] = g_rate.dot(&e1);
            dc[i + 2] = g_rate.dot(&e2);
            state_gradient = (v.lateral, v.longitudinal);
        }
        None => {
            if let Some(i) = a.inflow {
                dc[i] = uniform_inflow_rate(v_mean, thrust, rho, a.radius, flow);
            }
        }
    }
    let tip_speed = data.body_velocity(hub).ang.z.abs() * a.radius;
    let ratio = |v: f64| if tip_speed > 0.0 { v / tip_speed } else { 0.0 };
    RotorAeroState {
        thrust,
        power,
        inflow: v_mean,
        inflow_lateral: state_gradient.0,
        inflow_longitudinal: state_gradient.1,
        advance_ratio: ratio(inplane),
        axial_ratio: ratio(axial),
        tip_speed,
    }
}

impl RotorAeroLayout {
    /// Classical blade-element momentum theory for this rotor at collective `theta` (the pitch at
    /// three-quarter radius, rad; measured from the zero-lift line for a cambered airfoil) in
    /// the flow of `state` (see [`momentum_theory`]).
    pub fn momentum_theory(&self, theta: f64, state: &RotorAeroState) -> MomentumTheory {
        momentum_theory(
            self.solidity,
            self.lift_slope,
            theta - self.zero_lift,
            self.profile_drag,
            self.tip_loss,
            state.advance_ratio,
            state.axial_ratio,
        )
    }
}
