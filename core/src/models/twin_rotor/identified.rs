//! The identified form of the TRMS (Rotondo, Nejjari & Puig 2013, as published with
//! CHRONOS-MPC `examples/TRMS/TRMS.m`), transcribed term for term. Speeds ω are in the
//! identification's units u; K_A … K_F, K_H are its mass coefficients (its K_D is RotorLab's E
//! and its K_E RotorLab's D), and J_v its pitch inertia (with ½ m_ts r_ts², where the Feedback
//! manual has m_ts r_ts²):
//! - motors: J ω̇ = (k_a k/R_a) u − (B + k_a²/R_a) ω − f_drag(ω), f = k± ω|ω|;
//! - pitch: J_v α̈v = l_m f_v(ω_m) + k_g α̇h f_v(ω_m) cos αv − k_ov α̇v +
//!   g[(K_A − K_B) cos αv − K_C sin αv] − α̇h² K_H sin αv cos αv;
//! - yaw: α̈h = (l_t f_h(ω_t) cos αv − k_oh α̇h − f_cable(αh) + f6(αv))/J_h +
//!   k_m ω_m α̇v sin αv (K_D c² − K_E s² − K_F − 2 K_E c²)/J_h² + k_m ω̇_m cos αv/J_h, with
//!   J_h = K_D c² + K_E s² + K_F, f_cable = k_ch± αh and f6 = k_cv± (αv − αv0)².
//!
//! The source's signs and its K_H = K_A l_t + K_B l_m + ½ m_b l_b² + m_cb l_cb (whose last term
//! is not l_cb², as a moment of inertia would have it) are kept as identified. The rig's stops
//! are RotorLab's (`limits`): the identified model has none.

use super::params::{Identified, TwinRotorParams};
use super::system::{BeamCoefficients, signed_square};

/// The identified model's mass coefficients. Its K_A, K_B, K_C, K_F are the Feedback manual's
/// A, B, C, F ([`BeamCoefficients`]), its K_D is E and its K_E is D; it adds K_H and its own J_v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdentifiedCoefficients {
    /// A, B, C, D, E, F of the beam (its J_v is not the identified one).
    pub beam: BeamCoefficients,
    /// K_H = K_A l_t + K_B l_m + m_b l_b²/2 + m_cb l_cb, as the source writes it.
    pub kh: f64,
    /// The identified J_v (½ m_ts r_ts² for the tail shield), kg·m².
    pub jv: f64,
}

impl IdentifiedCoefficients {
    /// The coefficients of a parameter set's beam.
    pub fn of(p: &TwinRotorParams) -> Self {
        let beam = BeamCoefficients::of(p);
        let b = &p.beam;
        let (lm, lt, lb, lcb) = (
            b.main_arm,
            b.tail_arm,
            b.counterweight_rod,
            b.counterweight_arm,
        );
        let kh = beam.a * lt
            + beam.b * lm
            + 0.5 * b.counterweight_rod_mass * lb * lb
            + b.counterweight_mass * lcb;
        // The Feedback J_v with the tail shield's ½ m_ts r_ts² in place of m_ts r_ts².
        let jv = beam.jv - 0.5 * b.tail_shield_mass * b.tail_shield_radius.powi(2);
        IdentifiedCoefficients { beam, kh, jv }
    }

    /// J_h(αv) = K_D cos²αv + K_E sin²αv + K_F, kg·m².
    pub fn jh(&self, pitch: f64) -> f64 {
        self.beam.jh(pitch)
    }

    /// The rest angle with the motors off, atan((K_A − K_B)/K_C), rad.
    pub fn rest_pitch(&self) -> f64 {
        self.beam.rest_pitch()
    }
}

/// The identified model's rates at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdentifiedRates {
    /// α̈v, rad/s².
    pub pitch_acc: f64,
    /// α̈h, rad/s².
    pub yaw_acc: f64,
    /// ω̇_m, u/s.
    pub main_acc: f64,
    /// ω̇_t, u/s.
    pub tail_acc: f64,
    /// Main and tail thrust, N.
    pub thrust: [f64; 2],
    /// Main and tail motor torque k_a i = k_a (k u − k_a ω)/R_a, N·m.
    pub motor_torque: [f64; 2],
}

/// The motor's rate ω̇ = [(k_a k/R_a) u − (B + k_a²/R_a) ω − f_drag(ω)]/J and its torque.
fn motor(
    id: &Identified,
    gain: f64,
    friction: f64,
    inertia: f64,
    drag: (f64, f64),
    u: f64,
    w: f64,
) -> (f64, f64) {
    let (ka, ra) = (id.torque_constant, id.resistance);
    let torque = ka * (gain * u - ka * w) / ra;
    let rate = (torque - friction * w - signed_square(drag.0, drag.1, w)) / inertia;
    (rate, torque)
}

/// The identified equations at state (αv, αh, α̇v, α̇h, ω_m, ω_t) with motor voltages u, plus
/// the stop moments `stops` (pitch, yaw), N·m.
#[allow(clippy::too_many_arguments)]
pub fn rates(
    p: &TwinRotorParams,
    k: &IdentifiedCoefficients,
    g: f64,
    (av, ah, wv, wh, wm, wt): (f64, f64, f64, f64, f64, f64),
    u: [f64; 2],
    stops: [f64; 2],
) -> IdentifiedRates {
    let id = &p.identified;
    let (lm, lt) = (p.beam.main_arm, p.beam.tail_arm);
    let (s, c) = crate::trig::sin_cos(av);
    let (main_acc, main_torque) = motor(
        id,
        id.main_gain,
        id.main_friction,
        id.main_inertia,
        (id.main_drag_forward, id.main_drag_reverse),
        u[0],
        wm,
    );
    let (tail_acc, tail_torque) = motor(
        id,
        id.tail_gain,
        id.tail_friction,
        id.tail_inertia,
        (id.tail_drag_forward, id.tail_drag_reverse),
        u[1],
        wt,
    );
    let fv = signed_square(id.main_thrust_forward, id.main_thrust_reverse, wm);
    let fh = signed_square(id.tail_thrust_forward, id.tail_thrust_reverse, wt);
    let cable = if ah >= 0.0 {
        id.cable_positive * ah
    } else {
        id.cable_negative * ah
    };
    let d = av - id.yaw_torque_pitch;
    let f6 = if av >= id.yaw_torque_pitch {
        id.yaw_torque_above * d * d
    } else {
        id.yaw_torque_below * d * d
    };
    let (kb, jh) = (&k.beam, k.jh(av));
    let yaw_acc = (lt * fh * c - id.yaw_friction * wh - cable + f6 + stops[1]) / jh
        + id.reaction * wm * s * wv * (kb.e * c * c - kb.d * s * s - kb.f - 2.0 * kb.d * c * c)
            / (jh * jh)
        + id.reaction * c * main_acc / jh;
    let pitch_acc = (lm * fv + id.gyroscopic * wh * fv * c - id.pitch_friction * wv
        + g * ((kb.a - kb.b) * c - kb.c * s)
        - wh * wh * k.kh * s * c
        + stops[0])
        / k.jv;
    IdentifiedRates {
        pitch_acc,
        yaw_acc,
        main_acc,
        tail_acc,
        thrust: [fv, fh],
        motor_torque: [main_torque, tail_torque],
    }
}
