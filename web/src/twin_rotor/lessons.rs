//! The twin-rotor lessons (predict → try → explain): presets, texts and the views that show each
//! point. The physics is in `docs/model.md` §7b.

use crate::lesson::{LessonSpec, Tab, TeacherNotes};
use rotorlab::scenario::ModelKind;

/// The twin-rotor lessons, in teaching order.
pub const LESSONS: &[LessonSpec] = &[PID, COUPLING];

/// Pitch equilibrium and PID tuning (paper 002 §2).
pub const PID: LessonSpec = LessonSpec {
    id: "trms-pid",
    title: "6 · Twin rotor: pitch and PID",
    model: ModelKind::TwinRotor,
    preset: "trms-pid",
    tabs: &[Tab::TimeHistory, Tab::RootLocus],
    // The spectrogram tab is not offered for the rig; its channel is the pitch.
    spectrogram_channel: "pitch",
    settings: &[],
    key_params: &[
        "control.pitch.kp",
        "control.pitch.ki",
        "control.pitch.kd",
        "control.main_voltage",
    ],
    plotted_channels: &["pitch", "pitch_ref", "main_voltage"],
    text: PID_TEXT,
    exaggeration: 1.0,
    fan: (5.0, 50.0, false),
    teacher: TeacherNotes {
        goals: "Students connect a static moment balance (the beam's rest angle on its counterweight) with closed-loop behaviour, and see how a slow actuator, the main motor's 1.33 s lag, limits how hard a PID loop can push. They read rise, overshoot and settling from a step, and pole positions from a root locus.",
        questions: &[
            (
                "At what angle did the beam come to rest with the motors and gains off, and why is it not level?",
                "Gravity's moment g[(A − B) cos α − C sin α] vanishes where tan α = (A − B)/C; with A ≈ 0.0585, B ≈ 0.0644 and C ≈ 0.0185 kg·m from the preset's masses and arms, α ≈ −17.7°. The main-rotor side is heavier (B > A), so it sinks until the counterweight's moment balances it.",
            ),
            (
                "How did the loop answer the 0.2 rad step with the preset gains (k_p = 1, k_i = 0.6, k_d = 6)?",
                "Slowly but well: the pitch rises in about 7 s, overshoots by about 10 % and then settles on 0.2 rad with no steady error (rotorlab step trms-pid gives the same metrics).",
            ),
            (
                "Why does raising k_p make the beam oscillate rather than simply answer faster?",
                "The voltage sets the rotor speed only through the motor's 1.33 s lag, and the thrust follows ω², so the loop's correction arrives late; on the Root locus & modes tab the lightly damped beam-pitch pair near 3.5 rad/s moves right as k_p grows and crosses into the right half-plane just above k_p ≈ 2.5 V/rad. The derivative gain buys the phase back, which is why the preset leans on k_d = 6.",
            ),
            (
                "What happens to the step if you set k_i to 0, and why?",
                "A large steady error remains and the beam stops well short of 0.2 rad: the 1.5 V feed-forward holds it level, but at 0.2 rad gravity's moment is larger and needs more thrust, which P and D can only supply from a standing error. The integral builds up that extra voltage until the error is zero, as an autopilot's integrator does when the load changes.",
            ),
        ],
    },
};

/// Cross-coupling and decoupling.
pub const COUPLING: LessonSpec = LessonSpec {
    id: "trms-coupling",
    title: "7 · Twin rotor: cross-coupling",
    model: ModelKind::TwinRotor,
    preset: "trms-pid",
    tabs: &[Tab::TimeHistory, Tab::RootLocus],
    spectrogram_channel: "pitch",
    settings: &[],
    key_params: &[
        "control.decoupling",
        "control.tail_voltage",
        "control.yaw.kp",
        "control.pitch.step",
    ],
    plotted_channels: &["pitch", "yaw", "tail_voltage"],
    text: COUPLING_TEXT,
    exaggeration: 1.0,
    fan: (5.0, 50.0, false),
    teacher: TeacherNotes {
        goals: "Students see that in a multi-input system one loop's action disturbs another: speeding up the main rotor twists the beam in yaw through the motor's reaction and the rotor's drag torque. They learn how a feed-forward decoupling term, built from the physics of the disturbance, removes most of it before the feedback loop has to.",
        questions: &[
            (
                "Which way did the beam yaw when the pitch stepped at 2 s, and why?",
                "It turned opposite to the main rotor's spin (negative yaw, clockwise seen from above): the main motor's torque that speeds the rotor up, and the rotor's drag k_qm·ω_m², react on the beam. The yaw loop acts only once the yaw error has appeared, so the beam is kicked before the tail rotor catches it.",
            ),
            (
                "Where does the decoupling gain of about 1.1 V/V come from?",
                "In steady state the tail's thrust moment must match the main rotor's drag torque, l_t·k_ft·ω_t² = k_qm·ω_m², so ω_t/ω_m = √(k_qm/(l_t·k_ft)) = √(7.522e-8/(0.282 × 1.508e-7)) ≈ 1.33. Converted to motor volts (250 and 300 rad/s/V) that is 1.33 × 250/300 ≈ 1.1 V of tail voltage per volt of main-rotor speed, and with it (tail voltage 0) the yaw kick of the step falls to less than half.",
            ),
            (
                "Why does the decoupling feed the main rotor's speed forward rather than its voltage?",
                "The disturbance is the drag torque, which follows the rotor speed, and the main motor reaches a new speed only with its 1.33 s lag. The tail motor answers in 0.43 s, so fed with the main voltage it would push back before the disturbance arrives and swing with every correction of the pitch loop.",
            ),
            (
                "What does the pilot of a single-rotor helicopter do when raising the collective, and what does the aircraft do to help?",
                "More collective needs more engine torque, whose reaction yaws the fuselage against the rotor's spin, so the pilot adds anti-torque pedal at the same time. Many helicopters mix collective into tail-rotor pitch mechanically or in the flight-control computer, the same feed-forward idea as the decoupling here, and leave the rest to the pilot or a yaw damper.",
            ),
        ],
    },
};

/// "Pitch equilibrium and PID tuning".
pub const PID_TEXT: [&str; 3] = [
    "Predict: with the motors off the beam hangs on its counterweight. At what angle does it rest (the mass moments of the two sides, A and B, against the counterweight's C)? And once a PID loop holds the pitch, what happens when its set-point steps up by 0.2 rad?",
    "Try: press Play: at t = 2 s the pitch set-point steps from level to 0.2 rad (the yellow rod). Read the rise, the overshoot and the settling in the time history. Then set the main voltage and the three pitch gains to 0: the beam swings down and oscillates about its rest angle, about −17.7° (the pivot's friction is small: the swing takes minutes to die away). Back with \"Reset to preset\", open the root locus: it sweeps the pitch gain k_p and shows where the closed-loop poles go.",
    "Explain: at rest gravity's moment g[(A − B) cos α − C sin α] is zero, so tan α = (A − B)/C. Closing the loop, the voltage drives the rotor speed through the motor's 1.33 s lag, and thrust grows as ω². That lag costs phase: raising k_p speeds the response but pushes a pair of poles toward the right half-plane until the beam oscillates; k_d buys the phase back, k_i removes the steady error.",
];

/// "Cross-coupling".
pub const COUPLING_TEXT: [&str; 3] = [
    "Predict: the pitch step makes the main rotor spin faster. The motor that speeds it up pushes back on the beam. Which way will the beam yaw, and what can the tail rotor do about it?",
    "Try: press Play and watch the yaw in the time history when the pitch steps at 2 s: the yaw loop has to catch a kick. Then set the decoupling to 1.1 V/V and the tail voltage to 0, so that the tail voltage follows the main rotor's speed, and run it again.",
    "Explain: the main motor's torque spins the rotor up and twists the beam the other way about the vertical: the reaction torque, plus the rotor's drag, which grows as ω². The yaw loop only reacts once the yaw error appears. Decoupling feeds the main rotor's speed forward to the tail: the tail's thrust moment grows with ω_m² just as the drag torque does, and most of the kick disappears.",
];
