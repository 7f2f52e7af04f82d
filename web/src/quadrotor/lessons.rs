//! The multirotor lessons (predict → try → explain): presets, texts and the views that show each
//! point. The physics is in `docs/model.md` §7c.

use crate::lesson::{LessonSpec, Tab, TeacherNotes};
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
    teacher: TeacherNotes {
        goals: "Students see that a quadrotor steers only by changing its four rotor speeds: thrust differences give roll and pitch, and an imbalance of the motors' reaction torques gives yaw. They learn why yaw is the weak axis and how the arm length sets that.",
        questions: &[
            (
                "Which rotors sped up when the heading set-point turned by +0.5 rad (counterclockwise) at t = 2 s, and what happened to the total thrust?",
                "The clockwise (orange) rotors 1 and 3 sped up and the counterclockwise pair 2 and 4 slowed, around the hover speed √(mg/4k_η) = √(0.03 × 9.81/(4 × 2.3e-8)) ≈ 1789 rad/s. A clockwise rotor's reaction torque turns the body counterclockwise, and because the sum of ω² stays the same the thrust stays equal to the weight; near the end of the turn the split reverses to stop the rotation.",
            ),
            (
                "Why is yaw the weak axis of most quadrotors, and why is this Crazyflie an exception?",
                "Per unit of ω² a rotor gives k_η·l/√2 of roll or pitch moment but only k_m of yaw moment, and the yaw inertia is twice the roll inertia. On the Crazyflie the 43 mm arm makes k_η·l/√2 = 2.3e-8 × 0.043/√2 ≈ 7.0e-10 N·m·s², about k_m = 7.8e-10, so only the inertia ratio remains; on the 0.5 kg frame of lesson 10 the arm is 0.17 m while k_m/k_η stays a propeller-sized length, and the same speed change yaws it about ten times more slowly than it rolls it.",
            ),
            (
                "What changed when you halved the drag torque k_m (rotors.torque) and turned again?",
                "The heading followed just as before, but the speed split between the two pairs roughly doubled. The mixer's inverse divides the yaw torque it wants by k_m (ω_k² contains −s_k·τ_z/(n·k_m)), so a weaker yaw moment per ω² is paid for with larger speed differences, until the motors reach their limits.",
            ),
            (
                "When you stepped the target x forward, which rotors changed, and why did the heading stay put?",
                "To pitch nose down the rear pair (rotors 2 and 3, at negative x) sped up and the front pair (1 and 4) slowed, and the tilted thrust then accelerated the vehicle forward. Each pair holds one clockwise and one counterclockwise rotor, so their reaction torques still cancel and yaw is untouched.",
            ),
        ],
    },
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
    teacher: TeacherNotes {
        goals: "Students see that a feedback-linearized altitude loop is an exact second-order system, so its overshoot and peak time follow from ω_n = √k_p and ζ = k_d/(2√k_p) alone. They also see where that closed form stops holding: when the motor lag is no longer fast compared with the loop.",
        questions: &[
            (
                "How far did the 1 m step overshoot, and when did it peak?",
                "With k_p = 4/s² and k_d = 2.8/s, ω_n = 2 rad/s and ζ = 0.7, so the overshoot is exp(−πζ/√(1 − ζ²)) ≈ 4.6 % and the peak comes π/(ω_n√(1 − ζ²)) ≈ 2.2 s after the step, at t ≈ 3.2 s. The simulation agrees to within the effect of the 20 ms motor lag (4.57 % at 2.16 s).",
            ),
            (
                "What k_d doubles the overshoot, and how do the roots move?",
                "An overshoot of about 9.2 % needs ζ ≈ 0.60, so k_d = 2ζ√k_p ≈ 2.4/s, and the peak then comes a little sooner, about 2.0 s after the step. The roots −k_d/2 ± i√(k_p − k_d²/4) move from −1.4 ± 1.43i toward the imaginary axis, staying at the distance ω_n = 2 rad/s from the origin.",
            ),
            (
                "Why does the root locus over k_p run along a vertical line, and what does a larger k_p do?",
                "The real part of the altitude pair is −k_d/2, set by k_d alone, so once k_p > k_d²/4 = 1.96/s² the pair climbs the line σ = −1.4 1/s while its distance from the origin grows as √k_p. A larger k_p therefore makes the response faster (higher ω_n) but less damped (ζ = k_d/(2√k_p) falls), so the overshoot grows.",
            ),
            (
                "How slow may the motors get before the closed form stops holding?",
                "The motor lag adds a pole at −1/τ_m, −50 1/s at the preset's 20 ms, far to the left of the pair, so it hardly matters; as τ_m grows the pole moves in and pulls the pair right, and the height loop alone, τ_m·s³ + s² + k_d·s + k_p, goes unstable for τ_m > k_d/k_p = 0.7 s (Routh). Long before that the faster attitude loop (k_p = 25/s², k_d = 8/s) suffers, as by the same rule it needs τ_m well below 8/25 ≈ 0.3 s, which is why real vehicles keep their motors several times faster than their fastest loop.",
            ),
        ],
    },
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
    teacher: TeacherNotes {
        goals: "Students see a cascade of loops at work on a real task, position to velocity to tilt, with a guide point that waits for the vehicle. They learn that holding a track in a steady wind needs a steady lean, and that it is the velocity loop's integral that finds it.",
        questions: &[
            (
                "Where on the eight was the tracking error largest?",
                "At the turns, mostly near the ends of the two loops and at the crossing, where the velocity feed-forward changes direction at a waypoint and the cascade needs time to turn, and while the gust blows, from t = 12 s. The guide point waits whenever the vehicle falls more than the 0.2 m arrival radius behind, so every waypoint is still reached within 0.2 m.",
            ),
            (
                "How does the quadrotor hold its track in the steady 2 m/s side wind?",
                "It leans into the wind (right side down, as the wind blows toward +y) so that part of its thrust cancels the drag: the rotors' H-force 4·k_d·ω_h·V plus the body drag K2·V is about (4 × 1.19e-4 × 469 + 0.005) × 2 ≈ 0.46 N, which for 0.5 kg × 9.81 m/s² needs a roll of about 0.46/4.9 ≈ 0.09 rad (5°). Nobody gives the controller that angle: the velocity loop's integral builds up the extra acceleration until the drift stops.",
            ),
            (
                "What happened when you set the velocity integral to 0 with the wind on?",
                "The vehicle hung downwind of its guide point, since without the integral the lean comes only from a standing error, 0.46 N/(m·k_v·k_p) = 0.46/(0.5 × 3.0 × 1.2) ≈ 0.25 m. That is more than the 0.2 m arrival radius, so the guide point (ds/dt = V·max(0, 1 − d/R)) stops and the mission stalls before the first waypoint.",
            ),
            (
                "Why does the gust still show as a bump, and what can you read from a drone that hovers tilted?",
                "The 3 m/s gust rises and dies within 3 s, too quickly for the integral, whose time scale is k_v/k_i = 3.0/1.0 = 3 s, so the error grows until the proportional loops push back. Conversely, a drone hovering in place at a steady tilt is leaning into a wind, and the tilt tells how strong that wind is; some flight controllers estimate the wind this way.",
            ),
        ],
    },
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
