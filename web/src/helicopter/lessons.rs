//! The helicopter's lessons (paper 000 and the Hammond ground-resonance rotor): presets, texts
//! in the predict → try → explain pattern, and the views that show each point. The physics
//! behind each is in `docs/model.md`.

use crate::lesson::{LessonSpec, Tab, TeacherNotes};
use rotorlab::scenario::ModelKind;

/// The helicopter's lessons, in teaching order.
pub const LESSONS: &[LessonSpec] = &[SPIN_UP, HINGE_OFFSET, LAG_CG, MODES, GROUND_RESONANCE];

/// Spin-up and unbalance (paper 000 §5.1, §5.3.1).
pub const SPIN_UP: LessonSpec = LessonSpec {
    id: "spinup",
    title: "1 · Spin-up and unbalance",
    model: ModelKind::Helicopter,
    preset: "seed-spinup",
    tabs: &[Tab::Spectrogram, Tab::TimeHistory],
    spectrogram_channel: "acc_pt_y",
    settings: &[],
    key_params: &["rotor.speed.omega_set", "rotor.speed.alpha"],
    plotted_channels: &["fus_roll", "fus_pitch", "acc_pt_y"],
    text: [
        "Predict: the four blades differ in mass by a few hundred grams and start at different flap angles. Will the fuselage notice? At what frequency?",
        "Try: press Play and watch the spectrogram of the lateral acceleration while the rotor spins up to 44.4 rad/s. Then make one blade heavier in the blade table and watch the 1/rev line grow. Compare with the 'balanced' preset.",
        "Explain: an unbalanced rotor's center of mass is off the shaft, so it pulls the hub round once per revolution with a force Δm·r·Ω²: a 1/rev line whose frequency rises with Ω and whose strength grows with Ω². A balanced rotor shows no 1/rev line.",
    ],
    exaggeration: 20.0,
    fan: (5.0, 50.0, false),
    teacher: TeacherNotes {
        goals: "Students see that a rotor whose centre of mass is off the shaft pulls the fuselage round once per revolution, with a force Δm·r·Ω² that grows with the square of the rotor speed. They learn to find the 1/rev order line in a spectrogram and to read it as the signature of unbalance.",
        questions: &[
            (
                "What did the strongest line in the Spectrogram of acc_pt_y do during the spin-up, and where did it end?",
                "It followed the 1/rev order line, f = Ω/2π, rising with the rotor speed to about 7.07 Hz at 44.4 rad/s. It was faint at first and grew steadily, because the unbalance force grows as Ω².",
            ),
            (
                "Why do a few hundred grams matter on a 2200 kg helicopter?",
                "The blade CGs sit 1.8946 m from the shaft (e + r_g), so the rotor's first moment is off the shaft by 1.8946 m × |(m1 − m3, m2 − m4)| = 1.8946 × |(−0.30, 0.10)| ≈ 0.60 kg·m, and the hub feels that times Ω². At 44.4 rad/s that is about 0.60 × 44.4² ≈ 1.2 kN, turning with the rotor once per revolution.",
            ),
            (
                "How strong is the unbalance force at half speed, 22.2 rad/s, compared with full speed?",
                "A quarter, because it grows as Ω²: about 0.3 kN instead of 1.2 kN. Its line also sits at half the frequency, about 3.5 Hz.",
            ),
            (
                "Why is the 'balanced' preset quiet, and what does a maintenance crew do about a 1/rev vibration on a real helicopter?",
                "With identical blades the rotor's centre of mass stays on the shaft, so there is no 1/rev force; 1 kg added to one blade of 'balanced' would give about 1 kg × 1.8946 m × 44.4² ≈ 3.7 kN. Crews measure the 1/rev vibration with an accelerometer and a once-per-revolution phase reference, then add balance weights (and adjust blade track) until the line falls below its limit.",
            ),
        ],
    },
};

/// Flap-hinge offset (§5.3.1, second case).
pub const HINGE_OFFSET: LessonSpec = LessonSpec {
    id: "offset",
    title: "2 · Hinge offset",
    model: ModelKind::Helicopter,
    preset: "seed-offset-large",
    tabs: &[Tab::Spectrogram, Tab::TimeHistory],
    // The flap hinge passes (K + e·S·Ω²)·β to the hub as a moment: the spectrogram watches it.
    spectrogram_channel: "hub_mx",
    settings: &[],
    key_params: &["rotor.hinge_offset", "rotor.flap.stiffness"],
    plotted_channels: &["fus_roll", "fus_pitch", "acc_pt_y"],
    text: [
        "Predict: moving the flap hinge outboard stiffens flapping (ν² = 1 + e·S/I + K/(IΩ²)). What happens to the moments the hub passes to the fuselage?",
        "Try: run this preset (a larger flap-hinge offset) and watch the spectrogram of the hub roll moment; compare with lesson 1, or change the hinge offset and reset.",
        "Explain: a flapping blade passes the moment (K + e·S·Ω²)·β to the hub: the spring part K·β and, with offset, the centrifugal part e·S·Ω²·β, which grows with Ω². A larger offset multiplies the centrifugal part, so flap motion now shakes the fuselage in roll and pitch, adding spectral lines. (Moving the hinge out also moves the unequal blade masses out, which strengthens the 1/rev line too.)",
    ],
    exaggeration: 20.0,
    fan: (5.0, 50.0, false),
    teacher: TeacherNotes {
        goals: "Students see that moving the flap hinge away from the shaft both stiffens flapping and lets a flapping blade pass a moment to the hub, so flap motion now shakes the fuselage. They also learn that the same change moves the blade masses outward and strengthens any unbalance.",
        questions: &[
            (
                "What happened to the flap frequency when the hinge moved from 0.01 m to 0.982 m?",
                "It rose: with S = 58.82 kg·m and I = 112.544 kg·m², e·S/I grows from about 0.005 to about 0.51, so ν² = 1 + e·S/I + K/(IΩ²) gives about 1.10/rev (49 rad/s) before and about 1.31/rev (58 rad/s, 9.3 Hz) after, at 44.4 rad/s. The cyclic flap lines the fuselage sees, ω_β ± Ω, move with it.",
            ),
            (
                "Why does the hub roll moment (hub_mx) grow so much with the large offset?",
                "A hinge on the shaft passes no moment except through its spring, but a hinge at a distance e from the shaft turns the flapping blade's centrifugal pull into a moment about the hub: e·S·Ω²·β on top of the spring's K·β. At 44.4 rad/s e·S·Ω² is about 1.2e3 N·m/rad at 0.01 m but about 1.1e5 N·m/rad at 0.982 m, more than twice the spring's 46772 N·m/rad, so every flap line now reaches the fuselage strongly.",
            ),
            (
                "Why did the 1/rev line also grow, although no blade's mass changed?",
                "The blade CGs moved out with the hinge, from 1.8946 m to 2.8666 m from the shaft, so the same mass differences put the rotor's first moment about 0.91 kg·m off the shaft instead of 0.60 kg·m. At 44.4 rad/s the 1/rev force rises from about 1.2 kN to about 1.8 kN, half as much again.",
            ),
            (
                "Hingeless rotors such as the Bo105's behave like a large hinge offset: what does a pilot gain, and what is the price?",
                "A large effective offset lets the tilted disc put a large moment on the hub, so the helicopter answers the cyclic quickly and strongly (high control power). The price is that flap motions and blade load changes also reach the fuselage as moments, so such rotors shake the cabin more and need vibration absorbers or isolation.",
            ),
        ],
    },
};

/// Lag hinge and blade CG (§5.3.2).
pub const LAG_CG: LessonSpec = LessonSpec {
    id: "lag-cg",
    title: "3 · Lag hinge and blade CG",
    model: ModelKind::Helicopter,
    preset: "seed-lag-cg",
    tabs: &[Tab::Spectrogram, Tab::TimeHistory],
    spectrogram_channel: "acc_pt_y",
    settings: &[],
    key_params: &[
        "rotor.lag.stiffness",
        "rotor.lag.damping",
        "rotor.speed.alpha",
    ],
    plotted_channels: &["blade1_lag", "blade2_lag", "acc_pt_y"],
    text: [
        "Predict: the lag hinges are free, on a stiff lag spring (rotating-frame lag frequency ω_ζ ≈ 35 rad/s, paper 000 §5.2), and the blade CGs sit at different radii. What will the fuselage see during the spin-up?",
        "Try: run it and watch the lag angles and the spectrogram. Look for the 1/rev line of the CG unbalance and for the lag lines, which the fuselage sees at ω_ζ − Ω and ω_ζ + Ω. Where does the transient band die out?",
        "Explain: the unequal CG radii are a mass unbalance: a 1/rev line that grows with Ω². The spin-up torque excites the lag mode; seen from the fuselage its regressive line ω_ζ − Ω falls as Ω rises. Paper 000 reports the transient band gone above about 21 rad/s, near where ω_ζ − Ω meets the 1/rev line (Ω ≈ ω_ζ/2, about 18 rad/s with this blade).",
    ],
    exaggeration: 20.0,
    fan: (5.0, 50.0, false),
    teacher: TeacherNotes {
        goals: "Students learn that a blade's first moment (mass times CG radius), not its mass alone, sets the rotor's balance, and that a lag hinge adds modes the fuselage sees at ω_ζ − Ω and ω_ζ + Ω. They practise reading a fixed-frame spectrogram in which one line falls while the others rise.",
        questions: &[
            (
                "What did the lag angles do when the spin-up started, and how long did the ringing last?",
                "The drive torque that starts the spin-up swings each blade back to a steady lag of under a milliradian, (I + e·S)·α/K_ζ ≈ 0.7–0.9 mrad for these blades, far from the stops, and sets it ringing at its lag frequency, about 34–40 rad/s (5.4–6.3 Hz). The damper takes the ringing away at σ = c_ζ/(2I) ≈ 1.4–1.9 1/s, so it is gone within about two seconds.",
            ),
            (
                "Why is there a 1/rev line although all four blades weigh the same 31.21 kg?",
                "The CGs sit at different radii, so the rotor's first moment is off the shaft by m_b·|(r1 − r3, r2 − r4)| = 31.21 kg × |(0.1, 0.1)| m ≈ 4.41 kg·m, about seven times lesson 1's. It pulls the hub round with 4.41 × Ω², about 8.7 kN at 44.4 rad/s, and as a CG on the span axis exerts no lag moment, the line stays.",
            ),
            (
                "Why do the lag lines seen by the fuselage move as Ω rises, and what happens near Ω ≈ 18 rad/s?",
                "The blades lag at ω_ζ ≈ 34–40 rad/s in the rotating frame, almost independent of Ω because the spring dominates (e·S·Ω² ≈ 1.2e3 N·m/rad at full speed is under 1 % of K_ζ), and the fuselage sees the cyclic lag at ω_ζ − Ω and ω_ζ + Ω. The falling line ω_ζ − Ω meets the rising 1/rev line where Ω ≈ ω_ζ/2, about 17–20 rad/s (18 rad/s for the nominal blade), so the unbalance can drive the lag there; paper 000 saw the transient band vanish above about 21 rad/s.",
            ),
            (
                "A blade shop matches new blades by weight alone: is that enough to keep a rotor smooth?",
                "No: what must match is each blade's static moment about the shaft, mass times CG radius, as this lesson's equal-mass blades show. Real blades are therefore moment-balanced against a master blade, with adjustable weights near the tip, before they are fitted.",
            ),
        ],
    },
};

/// Flap and lag modes (§5.2).
pub const MODES: LessonSpec = LessonSpec {
    id: "modes",
    title: "4 · Flap and lag modes",
    model: ModelKind::Helicopter,
    preset: "seed-spinup",
    tabs: &[Tab::RootLocus, Tab::Campbell, Tab::TimeHistory],
    spectrogram_channel: "acc_pt_y",
    // Free the lag hinges of the seed helicopter so that the lag roots exist, with paper 000
    // §5.2's lag damper and the lag spring of seed-lag-cg (derived from §5.2's lag root): on this
    // blade they give the paper's −1.5448 ± 35.376i at 44.4 rad/s.
    settings: &[
        ("rotor.lag.mode", "free"),
        ("rotor.lag.stiffness", "1.4187e5"),
        ("rotor.lag.damping", "349.58"),
    ],
    key_params: &[
        "rotor.speed.omega_set",
        "rotor.flap.stiffness",
        "rotor.lag.damping",
        "rotor.hinge_offset",
    ],
    plotted_channels: &["blade1_flap", "blade2_flap", "omega"],
    text: [
        "Predict: a flap hinge with a spring: how does the flap frequency per rev change as Ω grows? And the lag frequency of a lag hinge with a spring and a damper?",
        "Try: in the root-locus tab sweep the rotor speed (or the hinge spring, lag damper or offset), hover a root for its numbers, click one to pick its parameter value for the mode table. Open the fan diagram to compare the roots with the k/rev lines.",
        "Explain: centrifugal stiffening gives ν_β² = 1 + e·S/I + K/(IΩ²) and ν_ζ² = e·S/I + K_ζ/(IΩ²): as Ω grows both spring terms fade, the flap root tends to just above 1/rev and the lag root to √(e·S/I) per rev, far below 1/rev for an articulated rotor. The lag damper moves the lag root left by c/(2I). Two lag roots move off these formulas, and their labels say why: the collective lag (all blades together) turns the light shaft against the speed loop, so it sits near 2/rev (\"collective lag + shaft\"); the progressive lag whirl moves the hub and the fuselage, which lifts it 18 % above the others (\"+ airframe\").",
    ],
    exaggeration: 1.0,
    fan: (5.0, 50.0, false),
    teacher: TeacherNotes {
        goals: "Students see how centrifugal stiffening sets the flap and lag frequencies: the flap root stays just above 1/rev, the lag root of an articulated rotor sits well below it, and the lag damper moves its root to the left. They learn to read a root locus and a fan diagram, and to notice when a mode also moves the shaft or the airframe.",
        questions: &[
            (
                "What happened to the flap root's frequency per rev as you swept Ω up to 44.4 rad/s?",
                "It fell toward 1/rev from above: ν_β² = 1 + e·S/I + K/(IΩ²) = 1.005 + 415.6/Ω² (K = 46772 N·m/rad, I = 112.544 kg·m², e·S = 0.59 kg·m²), so ν_β ≈ 1.10 (about 49 rad/s) at 44.4 rad/s and it tends to about 1.003 at high speed. At rest only the spring holds the blade, √(K/I) ≈ 20.4 rad/s.",
            ),
            (
                "Where did the lag root sit at 44.4 rad/s, and what did the lag damper do to it?",
                "With the lesson's spring K_ζ = 1.4187e5 N·m/rad, ω_ζ = √((K_ζ + e·S·Ω²)/I) ≈ 35.5 rad/s, about 0.80/rev, and it barely moves with Ω because e·S·Ω² is under 1 % of K_ζ, so in the Fan diagram its per-rev value falls as 1/Ω. The damper moves the root left by c_ζ/(2I) = 349.58/(2 × 113.147) ≈ 1.5 1/s, the paper's −1.5448 ± 35.376i (the locus reads a little lower in frequency, as the preset's four blades are not identical).",
            ),
            (
                "Why does an articulated rotor with no lag spring have a lag frequency far below 1/rev while flapping stays near 1/rev, and why does it matter?",
                "A raised blade is pulled back into the disc by the whole centrifugal force, so ν_β ≈ 1 whatever the hinge, but a lag rotation is about an axis parallel to the shaft and only the offset gives the centrifugal force a lever arm: ν_ζ = √(e·S/I) = √(0.5882/113.147) ≈ 0.07/rev. Such a low lag frequency puts the regressive lag whirl near the frequencies of a fuselage on its landing gear, the seed of ground resonance (lesson 5), which is why articulated rotors carry lag dampers.",
            ),
            (
                "Why is the \"collective lag + shaft\" root near 2/rev and not with the other lag roots?",
                "When all four blades lag together they push back on the shaft, and the light hub (50 kg·m² against about 4 × 113 kg·m² of blades) turns with them against the speed loop, so the mode is mostly shaft motion. With the seed speed PI it sits near −61 ± 90i 1/s (about 2.0/rev, ξ ≈ 0.56), while the cyclic and differential lag roots do not turn the shaft and keep the blade formula.",
            ),
        ],
    },
};

/// Ground resonance (the Hammond rotor).
pub const GROUND_RESONANCE: LessonSpec = LessonSpec {
    id: "ground-resonance",
    title: "5 · Ground resonance",
    model: ModelKind::Helicopter,
    preset: "hammond-gr",
    tabs: &[Tab::Stability, Tab::Campbell, Tab::TimeHistory],
    spectrogram_channel: "hub_fx",
    settings: &[],
    key_params: &[
        "rotor.lag.damping",
        "rotor.speed.omega_set",
        "stand.damping_x",
        "stand.damping_y",
    ],
    plotted_channels: &["hub_fx", "hub_fy", "blade1_lag"],
    text: [
        "Predict: the hub sits on springs (the landing gear). The regressive lag mode, seen from the fuselage at Ω(1 − ν_ζ), can meet a hub mode. What happens then without enough damping?",
        "Try: look at the stability tab (least-stable real part against Ω), then dial the lag dampers down, or switch one blade's damper off in the blade table, and watch the instability band open. Set Ω inside the band and run in time to see the hub whirl grow.",
        "Explain: where the regressive lag frequency Ω(1 − ν_ζ) comes close to a hub frequency, blade lag and hub motion exchange energy (Coleman and Feingold). Damping in the blades and in the gear must both be present to keep the coupled mode stable.",
    ],
    exaggeration: 1.0,
    fan: (4.0, 40.0, true),
    teacher: TeacherNotes {
        goals: "Students see that ground resonance is a self-excited instability, not a forced vibration: where the regressive lag whirl Ω(1 − ν_ζ) meets a mode of the hub on its springs, the two exchange energy. They learn that it takes damping both in the blades and in the gear to keep the coupled mode stable over the whole speed range.",
        questions: &[
            (
                "At which rotor speeds can the undamped rotor go unstable, and why there?",
                "ν_ζ = √(e·S/I) = √(0.3048 × 289.1/1084.7) ≈ 0.285, so the regressive lag whirl turns at about 0.715 Ω in the fixed frame, and the hub modes are ω_x = √(k_x/(m_x + 4m_b)) ≈ 12.15 rad/s and ω_y ≈ 18.40 rad/s. They meet at Ω ≈ 17.0 and 25.7 rad/s; without dampers the unstable bands are about 14–19 rad/s and 21–32 rad/s.",
            ),
            (
                "What happened in the Stability tab when you halved the lag dampers?",
                "With all the preset dampers the least-stable real part stays negative from 5 to 40 rad/s, closest to zero (about −0.33 1/s) near 26 rad/s. Halving every lag damper lifts it above zero between about 22.4 and 32.3 rad/s: run inside that band and the hub whirl grows in the Time history instead of dying out.",
            ),
            (
                "Why are both dampers needed, in the blades and in the stand (the landing gear)?",
                "The regressive lag mode carries negative energy in the fixed frame, so damping the hub alone can feed it: with the stand dampers but no lag dampers the rotor is weakly unstable above about 5 rad/s, and with the lag dampers but no stand dampers it is unstable from about 12 rad/s up. Only damping on both sides of the coupling keeps the coupled mode stable, as Coleman and Feingold found.",
            ),
            (
                "What can a pilot do when ground resonance starts, and how do designers prevent it?",
                "The instability needs the ground springs and the band of rotor speed, so the pilot either lifts off into a hover if the rotor is at flying speed, or cuts the power to take the rotor speed out of the band. Designers choose lag dampers and landing-gear stiffness and damping so that no coincidence inside the operating speeds is unstable, and dampers are checked in maintenance because one failed damper can open a band.",
            ),
        ],
    },
};
