//! The helicopter's lessons in air (paper 001's five-blade rotor on a fixed base, blade-element
//! aerodynamics on): thrust against collective beside momentum theory, flapping in forward
//! flight, and the loads a balanced or unbalanced rotor passes to its base. The physics behind
//! each is in `docs/model.md` §7.11–§7.13.

use crate::lesson::{LessonSpec, Tab, TeacherNotes};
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
        "Predict: the five blades hover at 8° collective (0.1396 rad). At 4° (0.0698 rad), half of it, is the thrust half? And the power the rotor takes?",
        "Try: type 0.0698 into the collective (4°), then 0.1396 (8°) again, and watch the thrust and power settle, each beside its classical value from blade-element momentum theory (the _bemt lines). Watch the induced velocity (rotor_inflow) too. Then lower the air density, as at altitude.",
        "Explain: each blade section lifts in proportion to its angle of attack, the pitch (from the airfoil's zero-lift angle, −1.2° for the cambered NACA 23012) less the inflow angle. Thrust pushes air down through the disc (momentum theory: v_i = √(T/2ρA)), which takes back part of the pitch: C_T = (σa/2)(θ/3 − λ/2) with λ = √(C_T/2). It takes back a larger share at low pitch than at high pitch, so thrust grows faster than the pitch: 4° gives less than half the thrust of 8° (about 17 against 38 kN). The induced power T·v_i grows like T^1.5, on top of the profile power of the blade drag. The simulation sits a few per cent off the formulas because they take small angles, no tip loss and a constant drag.",
    ],
    exaggeration: 1.0,
    fan: (5.0, 50.0, false),
    teacher: TeacherNotes {
        goals: "Students see that a rotor's thrust comes from the blade sections' angle of attack, which the induced downwash partly takes away, and compare the simulation with blade-element momentum theory. They learn why hover power grows faster than thrust, and why a rotor needs more pitch and power in thin air.",
        questions: &[
            (
                "Did the thrust double when you doubled the collective from 4° to 8°?",
                "No, it more than doubled, from about 17.2 kN to 38.5 kN (the _bemt line: 17.0 to 37.7 kN); from 8° up, the swashplate's 14.5° limit would not allow doubling at all. The NACA 23012 lifts from its zero-lift angle of −1.2°, so the pitch that counts goes from 5.2° to 9.2°, and the downwash λ = √(C_T/2) takes back a smaller share of it as thrust grows, so thrust rises faster than pitch, though less steeply than it would without inflow.",
            ),
            (
                "What induced velocity did rotor_inflow show at 8°, and where does it come from?",
                "About 11.7 m/s: momentum theory gives v_i = √(T/(2ρA)) with T ≈ 38.5 kN, ρ = 1.225 kg/m³ and A = π × 6.06² ≈ 115 m². The rotor makes its thrust by pushing air down through the disc, and that downwash lowers every blade section's angle of attack by the inflow angle.",
            ),
            (
                "Why does the power grow faster than the thrust?",
                "The induced power is T·v_i, and v_i itself grows as √T, so it grows like T^1.5: at 8° it is about 38.5 kN × 11.7 m/s ≈ 450 kW of the 551 kW the simulation reads, the rest mostly the blades' profile drag. Doubling the thrust multiplies the induced power by 2^1.5 ≈ 2.8.",
            ),
            (
                "What did lowering the air density do, and what does it mean for a helicopter on a hot day or at altitude?",
                "At the same collective and rotor speed C_T and λ do not change, so the induced velocity stays the same while thrust and power fall in proportion to ρ. To lift the same weight the pilot needs more collective and more power, since the induced power T·√(T/(2ρA)) grows as 1/√ρ, which is why hover ceilings drop on hot and high days.",
            ),
        ],
    },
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
    teacher: TeacherNotes {
        goals: "Students see that a flapping blade answers a once-per-revolution force about 90° later, so the faster advancing side tilts the disc back rather than sideways, and that coning and a non-uniform inflow add a sideways tilt. They learn how cyclic pitch trims the disc, as a pilot does for forward flight.",
        questions: &[
            (
                "Which way did the tip-path plane tilt in the 30 m/s wind, and why not away from the advancing side?",
                "It tilted back (tpp_a1 positive, a few degrees), with only a small sideways tilt (tpp_b1). The advancing blade (ψ = 90°) lifts most, but a blade flapping near 1/rev answers a once-per-revolution force 90° later, so it rises highest over the nose (ψ = 180°) and lowest over the tail: the disc tilts back.",
            ),
            (
                "What is the advance ratio at 30 m/s, and how different are the two blade tips' air speeds?",
                "μ = V/(ΩR) = 30/(35.374 × 6.06) ≈ 0.14, with a tip speed ΩR ≈ 214 m/s. The advancing tip meets about 244 m/s and the retreating tip about 184 m/s, so their dynamic pressures differ by a factor of about 1.76.",
            ),
            (
                "Why does the coning tilt the disc toward the advancing side, and why did the Pitt–Peters inflow make tpp_b1 grow?",
                "On a coned disc the wind from the front flows up through the front blade (ψ = 180°) and down onto the rear one, so the front blade gains angle of attack; the flap answers 90° later, raising the retreating side and lowering the advancing one: b1 = (4/3)μβ0/(1 + μ²/2). Pitt–Peters puts more downwash at the rear of the disc than at the front, which again favours the front blades and adds to b1, by about the fore–aft inflow gradient λ_c (Δb1 = λ_c/(1 + μ²/2)).",
            ),
            (
                "How does a pilot trim the disc for forward flight, and what did Trim now do?",
                "Pushing the longitudinal cyclic forward (θ1s < 0) lowers the pitch on the advancing side, and the flap answers 90° later by lowering the front of the disc, which cancels the blow-back and, on a real helicopter, tilts the thrust forward to pull the aircraft along. Trim now searches by Newton's method for the collective and both cyclics that give the chosen thrust with tpp_a1 = tpp_b1 = 0, and sets them.",
            ),
        ],
    },
};

/// What a balanced and an unbalanced rotor pass to the base in forward flight.
pub const BASE_LOADS: LessonSpec = LessonSpec {
    id: "base-loads",
    title: "13 · What reaches the fuselage",
    model: ModelKind::Helicopter,
    preset: "five-blade-hover",
    tabs: &[Tab::Spectrogram, Tab::TimeHistory],
    // A heavier blade shows as 1/rev in the in-plane hub force; the hub moments see it mostly at
    // 2/rev (docs/model.md §7.13), so the spectrogram watches the force.
    spectrogram_channel: "hub_fx",
    settings: &[("air.wind_x", "-50")],
    key_params: &["air.wind_x", "rotor.collective"],
    plotted_channels: &["hub_fz", "hub_mx", "hub_my"],
    text: [
        "Predict: in forward flight every blade sees a load that changes once per revolution, and more. Which of those frequencies reach the base of a balanced five-blade rotor?",
        "Try: watch the spectrogram of the base's fore–aft force (hub_fx): once the start-up transient has died (a few seconds), only the 5/rev line stands out. Then make one blade heavier in the blade table and watch a strong 1/rev line appear, about 3.9 kN for each extra kilogram. In the time history the base moments (hub_mx, hub_my) gain mostly a small 2/rev ripple instead.",
        "Explain: in the fixed frame the blades' loads add up. For N identical blades spaced 2π/N apart, every harmonic of the blade load cancels at the hub except multiples of N/rev (the p·N/rev loads, and the blade harmonics pN ± 1 through the in-plane forces and the hub moments). A heavier blade breaks the symmetry: it moves the rotor's centre of mass off the shaft, and its extra centrifugal pull, Δm·(e + r_g)·Ω², comes round once per revolution, so the base feels a 1/rev force, the vibration a track-and-balance crew hunts. The base moments see the extra mass mostly at 2/rev: the heavier blade flaps with the others at 1/rev, which takes an extra once-per-revolution vertical force at its hinge (a 1/rev in hub_fz), and at the hinge offset that force is a moment turning with the rotor, which the fixed frame sees at 0/rev and 2/rev (about 46 N·m per kg at 50 m/s, beside a 1/rev of only about 4 N·m).",
    ],
    exaggeration: 3.0,
    fan: (5.0, 50.0, false),
    teacher: TeacherNotes {
        goals: "Students see that the hub acts as a filter: the loads of N identical, evenly spaced blades cancel there except at multiples of N/rev, so a balanced five-blade rotor shakes its base only at 5/rev. They learn that any dissimilar blade breaks the cancellation and brings back low harmonics, the 1/rev that track-and-balance work removes.",
        questions: &[
            (
                "Which lines did the Spectrogram of hub_fx show for the balanced rotor, and at what frequency?",
                "Only the 5/rev line, at 5 × 35.374/2π ≈ 28.2 Hz (about 5 N; hub_my has 21 N·m there), although in the 50 m/s wind (μ ≈ 0.23) every blade's load varies at 1/rev, 2/rev and more. Nothing shows at 1/rev (5.6 Hz).",
            ),
            (
                "Why do the blades' 1/rev, 2/rev … loads cancel at the hub?",
                "Each blade carries the same load history shifted by 2π/5 in azimuth, so adding harmonic n of the five blades sums the phases e^{i2πnk/5}, which cancel unless n is a multiple of 5 (for the thrust and the torque). For the in-plane forces and the hub moments the turn from rotating to fixed axes shifts each harmonic by ±1, so only the blade harmonics 5p ± 1 get through, again at 5p/rev.",
            ),
            (
                "What appeared when you made one blade heavier, and in which channels is it strongest?",
                "A 1/rev line in hub_fx, as in hub_fy: the rotor's centre of mass leaves the shaft, giving a 1/rev in-plane force Δm·(e + r_g)·Ω² = Δm × 3.15 m × 35.374² ≈ 3.9 kN for each extra kilogram. The moments hub_mx and hub_my gain mostly a 2/rev line, about 46 N·m per kg at 50 m/s, and only about 4 N·m at 1/rev, beside their 21 N·m at 5/rev. The heavier blade flaps with the others (about 0.10 rad at 1/rev in this wind), so its extra mass needs an extra 1/rev vertical force at its hinge, about 385 N per kg (the 1/rev in hub_fz); at the hinge offset e = 0.24 m that is a 1/rev moment in the rotating hub, which the fixed frame sees half at 0/rev and half at 2/rev (0.24 m × 385 N/2 ≈ 46 N·m). In hover, with no 1/rev flapping, the 2/rev goes.",
            ),
            (
                "What does a track-and-balance crew do with these lines on a real helicopter?",
                "They measure the 1/rev vibration with an accelerometer and a once-per-revolution phase sensor, and the blade tip heights (the track), then adjust pitch links or trim tabs to bring a dissimilar blade's lift in line and add weights for mass balance until the 1/rev is below its limit. The N/rev that remains comes from the balanced rotor itself and is handled with vibration absorbers or isolation instead.",
            ),
        ],
    },
};
