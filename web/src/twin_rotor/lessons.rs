//! The twin-rotor lessons (predict → try → explain): presets, texts and the views that show each
//! point. The physics is in `docs/model.md` §7b.

use crate::lesson::{LessonSpec, Tab};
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
