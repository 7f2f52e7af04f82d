//! The multirotor lessons (predict → try → explain): presets, texts and the views that show each
//! point. The physics is in `docs/model.md` §7c.

use crate::lesson::{LessonSpec, Tab};
use rotorlab::scenario::ModelKind;

/// The multirotor lessons, in teaching order.
pub const LESSONS: &[LessonSpec] = &[MIXING, ALTITUDE, MISSION];

/// "Hover and mixing".
pub const MIXING: LessonSpec = LessonSpec {
    id: "quad-mixing",
    title: "8 · Quadrotor: hover and mixing",
    model: ModelKind::Quadrotor,
    preset: "quad-hover",
    tabs: &[Tab::TimeHistory, Tab::RootLocus],
    spectrogram_channel: "z",
    settings: &[],
    key_params: &[
        "control.step.yaw",
        "control.target.x",
        "control.target.z",
        "rotors.torque",
    ],
    plotted_channels: &[
        "rotor_1_speed",
        "rotor_2_speed",
        "rotor_3_speed",
        "rotor_4_speed",
    ],
    text: MIXING_TEXT,
    exaggeration: 1.0,
    fan: (5.0, 50.0, false),
};

/// "Tune the altitude loop".
pub const ALTITUDE: LessonSpec = LessonSpec {
    id: "quad-altitude",
    title: "9 · Quadrotor: tune the altitude loop",
    model: ModelKind::Quadrotor,
    preset: "quad-altitude",
    tabs: &[Tab::TimeHistory, Tab::RootLocus],
    spectrogram_channel: "z",
    settings: &[],
    key_params: &[
        "control.linearized.altitude_kp",
        "control.linearized.altitude_kd",
        "control.step.z",
        "rotors.time_constant",
    ],
    plotted_channels: &["z", "z_ref", "thrust"],
    text: ALTITUDE_TEXT,
    exaggeration: 1.0,
    fan: (5.0, 50.0, false),
};

/// "Fly a mission".
pub const MISSION: LessonSpec = LessonSpec {
    id: "quad-mission",
    title: "10 · Quadrotor: fly a mission",
    model: ModelKind::Quadrotor,
    preset: "quad-figure8",
    tabs: &[Tab::TimeHistory],
    spectrogram_channel: "z",
    settings: &[],
    key_params: &[
        "wind.y",
        "wind.gust_x",
        "mission.speed",
        "control.cascade.velocity_ki",
    ],
    plotted_channels: &["tracking_error", "roll", "pitch"],
    text: MISSION_TEXT,
    exaggeration: 1.0,
    fan: (5.0, 50.0, false),
};

/// "Hover and mixing".
pub const MIXING_TEXT: [&str; 3] = [
    "Predict: a quadrotor has four fixed rotors and no swashplate. To roll, to pitch, to climb it changes their speeds. Which rotors must speed up to turn it counterclockwise (seen from above), and why is yaw the weak axis of most quadrotors?",
    "Try: press Play. At t = 2 s the heading set-point turns by 0.5 rad: watch the four rotor speeds in the time history (orange discs turn clockwise, blue ones counterclockwise). Then step the target x or height in the panel and see which pairs change. Halve the drag torque k_m and turn again.",
    "Explain: thrust F = k_η ω² and each motor's reaction torque Q = k_m ω² against its rotor's spin. At hover every rotor runs at √(mg/4k_η) and the clockwise and counterclockwise torques cancel. To yaw counterclockwise the clockwise pair speeds up and the other slows: the thrust stays, the torques no longer cancel. Roll and pitch use the thrust difference times the arm, yaw only k_m, and the yaw inertia is twice the roll inertia. On this tiny Crazyflie (43 mm arms) the two moments are alike; on the 0.5 kg frame of lesson 10 the arm is four times longer and k_m/k_η smaller, and the same speed change yaws it ten times more slowly than it rolls it.",
];

/// "Tune the altitude loop".
pub const ALTITUDE_TEXT: [&str; 3] = [
    "Predict: paper 002's controller divides the thrust by cos φ cos θ so that the height obeys z̈ + k_d ż + k_p z = k_p z_ref exactly. With k_p = 4/s² and k_d = 2.8/s, how far will a 1 m step overshoot, and when will it peak?",
    "Try: press Play and read the step at t = 1 s in the time history: the closed form says 4.6 % at 2.2 s after the step. Open the root locus: it sweeps k_p, and the altitude pair (blue) climbs the vertical line σ = −k_d/2, its distance from the origin ω_n = √k_p. Lower k_d until the overshoot doubles; make the motors slower (τ_m) and see where the closed form stops holding.",
    "Explain: the two roots of s² + k_d s + k_p are −ζω_n ± iω_n√(1 − ζ²) with ω_n = √k_p and ζ = k_d/(2√k_p): the overshoot exp(−πζ/√(1 − ζ²)) depends on ζ alone, the peak time π/(ω_n√(1 − ζ²)) on both. The motor lag adds a third pole at −1/τ_m: while it is far to the left it hardly matters, as it comes closer it pulls the pair toward instability.",
];

/// "Fly a mission".
pub const MISSION_TEXT: [&str; 3] = [
    "Predict: the vehicle flies a figure eight in a 2 m/s side wind, and a 3 m/s gust arrives from behind at t = 12 s. Where on the eight will the tracking error be largest, and how does the quadrotor hold its track in a steady wind?",
    "Try: press Play and watch the trail against the path (yellow: waypoints, white: the guide point it chases). The time history shows the tracking error and the roll and pitch it uses. Set the wind to 0 and fly again; then set the velocity integral to 0 with the wind on.",
    "Explain: a guide point runs along the path and waits whenever the vehicle falls more than the arrival radius behind, so every waypoint is reached within it. The position loop turns the error into a velocity, the velocity loop into a tilt: to hold still in a wind the vehicle must lean into it, and it is the velocity loop's integral that finds that lean. Without it a steady offset remains; the gust is too quick for the integral and shows as a bump in the error.",
];
