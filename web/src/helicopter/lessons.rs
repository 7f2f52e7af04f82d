//! The helicopter's lessons (paper 000 and the Hammond ground-resonance rotor): presets, texts
//! in the predict → try → explain pattern, and the views that show each point. The physics
//! behind each is in `docs/model.md`.

use crate::lesson::{LessonSpec, Tab};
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
};
