//! The helicopter's lessons in air (paper 001's five-blade rotor on a fixed base, blade-element
//! aerodynamics on): thrust against collective beside momentum theory, flapping in forward
//! flight, and the loads a balanced or unbalanced rotor passes to its base. The physics behind
//! each is in `docs/model.md` §8.

use crate::lesson::{LessonSpec, Tab};
use rotorlab::scenario::ModelKind;

/// The lessons in air, in teaching order.
pub const LESSONS: &[LessonSpec] = &[THRUST, FORWARD_FLAPPING, BASE_LOADS];

/// Thrust and power against collective in hover, beside blade-element momentum theory.
pub const THRUST: LessonSpec = LessonSpec {
    id: "thrust",
    title: "11 · Thrust and collective",
    model: ModelKind::Helicopter,
    preset: "five-blade-hover",
    tabs: &[Tab::TimeHistory, Tab::Spectrogram],
    spectrogram_channel: "hub_fz",
    settings: &[],
    key_params: &["rotor.collective", "rotor.speed.omega_set", "air.density"],
    plotted_channels: &[
        "rotor_thrust",
        "rotor_thrust_bemt",
        "rotor_power",
        "rotor_power_bemt",
        "rotor_inflow",
    ],
    text: [
        "Predict: the five blades hover at 8° collective. If you double the collective, does the thrust double? And the power the rotor takes?",
        "Try: drag the collective and watch the thrust and power settle, each beside its classical value from blade-element momentum theory (the _bemt lines). Watch the induced velocity (rotor_inflow) too. Then lower the air density, as at altitude.",
        "Explain: each blade section lifts in proportion to its angle of attack, the pitch less the inflow angle. More thrust pushes more air down through the disc (momentum theory: v_i = √(T/2ρA)), which takes back part of the pitch, so thrust grows less than in proportion: C_T = (σa/2)(θ/3 − λ/2) with λ = √(C_T/2). The induced power T·v_i grows like T^1.5, on top of the profile power of the blade drag. The simulation sits a few per cent off the formulas because they take small angles, no tip loss and a constant drag.",
    ],
    exaggeration: 1.0,
    fan: (5.0, 50.0, false),
};

/// Coning and first-harmonic flapping against advance ratio.
pub const FORWARD_FLAPPING: LessonSpec = LessonSpec {
    id: "forward-flapping",
    title: "12 · Flapping in forward flight",
    model: ModelKind::Helicopter,
    preset: "five-blade-hover",
    tabs: &[Tab::TimeHistory, Tab::Spectrogram],
    spectrogram_channel: "blade1_flap",
    settings: &[("air.wind_x", "-30")],
    key_params: &[
        "air.wind_x",
        "rotor.swashplate.cyclic_s",
        "rotor.swashplate.cyclic_c",
    ],
    plotted_channels: &["tpp_coning", "tpp_a1", "tpp_b1", "advance_ratio"],
    text: [
        "Predict: the rotor now meets a 30 m/s wind from the front (forward flight at 108 km/h). The advancing blade sees more air speed than the retreating one. Which way will the tip-path plane tilt?",
        "Try: raise the airspeed (a more negative wind x) and watch the tip-path plane: its tilt back (tpp_a1) and sideways (tpp_b1), and the coning. Then push the longitudinal cyclic negative until the disc stands level again: that is how a pilot trims the rotor for forward flight. Trim now (below) finds the collective and both cyclics for a chosen thrust and sets them. Last, switch the Inflow (below) to Pitt–Peters and watch tpp_b1 grow.",
        "Explain: the advancing blade lifts more, but a flapping blade answers a once-per-revolution force 90° later, so the disc tilts back, not sideways: a1 = 2μ(4θ/3 − λ)/(1 − μ²/2). The coning β0 meets a flow from the front that lifts the front blades, which tilts the disc toward the advancing side: b1 = (4/3)μβ0/(1 + μ²/2) (Gessow and Myers, for a hinge on the shaft). Cyclic pitch changes the lift once per revolution on purpose and tilts the disc back forward. Uniform inflow is the same downwash everywhere; in forward flight the wake trails behind, so the rear of the disc gets more downwash than the front (Pitt–Peters' fore–aft gradient), the front blades lift more again, and the disc tilts further sideways.",
    ],
    exaggeration: 3.0,
    fan: (5.0, 50.0, false),
};

/// What a balanced and an unbalanced rotor pass to the base in forward flight.
pub const BASE_LOADS: LessonSpec = LessonSpec {
    id: "base-loads",
    title: "13 · What reaches the fuselage",
    model: ModelKind::Helicopter,
    preset: "five-blade-hover",
    tabs: &[Tab::Spectrogram, Tab::TimeHistory],
    spectrogram_channel: "hub_my",
    settings: &[("air.wind_x", "-50")],
    key_params: &["air.wind_x", "rotor.collective"],
    plotted_channels: &["hub_fz", "hub_mx", "hub_my"],
    text: [
        "Predict: in forward flight every blade sees a load that changes once per revolution, and more. Which of those frequencies reach the base of a balanced five-blade rotor?",
        "Try: watch the spectrogram of the base pitch moment: only the 5/rev line stands out. Then make one blade heavier in the blade table (or give it a pitch offset) and watch a 1/rev line appear.",
        "Explain: in the fixed frame the blades' loads add up. For N identical blades spaced 2π/N apart, every harmonic of the blade load cancels at the hub except multiples of N/rev (the p·N/rev loads, and the blade harmonics pN ± 1 through the hub moments). A dissimilar blade breaks the symmetry: its extra load comes round once per revolution, so the base feels 1/rev, the vibration a track-and-balance crew hunts.",
    ],
    exaggeration: 3.0,
    fan: (5.0, 50.0, false),
};
