//! The lessons of the page: each is a preset, a short text in the predict → try → explain
//! pattern, and the views that show its point. The physics behind each is in `docs/model.md`.

use rotorlab::scenario::{ModelKind, Scenario};

/// A plot tab.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tab {
    /// Time histories of chosen channels.
    TimeHistory,
    /// The live spectrogram with order lines.
    Spectrogram,
    /// Root locus of the flap/lag roots with the mode table.
    RootLocus,
    /// Modal frequencies against rotor speed (fan / Campbell diagram).
    Campbell,
    /// Least-stable real part against rotor speed.
    Stability,
}

impl Tab {
    /// Every tab, in display order.
    pub const ALL: [Tab; 5] = [
        Tab::TimeHistory,
        Tab::Spectrogram,
        Tab::RootLocus,
        Tab::Campbell,
        Tab::Stability,
    ];

    /// Title shown on the tab.
    pub fn title(self) -> &'static str {
        match self {
            Tab::TimeHistory => "Time history",
            Tab::Spectrogram => "Spectrogram",
            Tab::RootLocus => "Root locus & modes",
            Tab::Campbell => "Fan diagram",
            Tab::Stability => "Stability",
        }
    }

    /// Whether the tab studies a bladed rotor (its spectrum orders, its speed): not offered for
    /// a model without one.
    pub fn needs_bladed_rotor(self) -> bool {
        matches!(self, Tab::Spectrogram | Tab::Campbell | Tab::Stability)
    }

    /// A short name for file names and links.
    pub fn slug(self) -> &'static str {
        match self {
            Tab::TimeHistory => "time-history",
            Tab::Spectrogram => "spectrogram",
            Tab::RootLocus => "root-locus",
            Tab::Campbell => "fan-diagram",
            Tab::Stability => "stability",
        }
    }
}

/// A lesson.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lesson {
    /// Spin-up and unbalance (paper 000 §5.1, §5.3.1).
    SpinUp,
    /// Flap-hinge offset (§5.3.1, second case).
    HingeOffset,
    /// Lag hinge and blade CG (§5.3.2).
    LagCg,
    /// Flap and lag modes (§5.2).
    Modes,
    /// Ground resonance (Hammond rotor).
    GroundResonance,
    /// Twin-rotor MIMO system: pitch equilibrium and PID tuning (paper 002 §2).
    TrmsPid,
    /// Twin-rotor MIMO system: cross-coupling and decoupling.
    TrmsCoupling,
}

/// The model a preset builds, if the preset exists.
pub fn preset_kind(name: &str) -> Option<ModelKind> {
    Scenario::preset(name).ok().map(|s| s.kind())
}

impl Lesson {
    /// Every lesson, in teaching order (the first is the default).
    pub const ALL: [Lesson; 7] = [
        Lesson::SpinUp,
        Lesson::HingeOffset,
        Lesson::LagCg,
        Lesson::Modes,
        Lesson::GroundResonance,
        Lesson::TrmsPid,
        Lesson::TrmsCoupling,
    ];

    /// The model the lesson is about.
    pub fn model(self) -> ModelKind {
        match self {
            Lesson::TrmsPid | Lesson::TrmsCoupling => ModelKind::TwinRotor,
            _ => ModelKind::Helicopter,
        }
    }

    /// The first lesson about model `kind`.
    pub fn first_of(kind: ModelKind) -> Lesson {
        Lesson::ALL
            .into_iter()
            .find(|l| l.model() == kind)
            .unwrap_or(Lesson::ALL[0])
    }

    /// Identifier used in links (`#lesson=…`).
    pub fn id(self) -> &'static str {
        match self {
            Lesson::SpinUp => "spinup",
            Lesson::HingeOffset => "offset",
            Lesson::LagCg => "lag-cg",
            Lesson::Modes => "modes",
            Lesson::GroundResonance => "ground-resonance",
            Lesson::TrmsPid => "trms-pid",
            Lesson::TrmsCoupling => "trms-coupling",
        }
    }

    /// The lesson with identifier `id`.
    pub fn from_id(id: &str) -> Option<Lesson> {
        Lesson::ALL.into_iter().find(|l| l.id() == id)
    }

    /// Title shown in the picker.
    pub fn title(self) -> &'static str {
        match self {
            Lesson::SpinUp => "1 · Spin-up and unbalance",
            Lesson::HingeOffset => "2 · Hinge offset",
            Lesson::LagCg => "3 · Lag hinge and blade CG",
            Lesson::Modes => "4 · Flap and lag modes",
            Lesson::GroundResonance => "5 · Ground resonance",
            Lesson::TrmsPid => "6 · Twin rotor: pitch and PID",
            Lesson::TrmsCoupling => "7 · Twin rotor: cross-coupling",
        }
    }

    /// The preset the lesson starts from.
    pub fn preset(self) -> &'static str {
        match self {
            Lesson::SpinUp => "seed-spinup",
            Lesson::HingeOffset => "seed-offset-large",
            Lesson::LagCg => "seed-lag-cg",
            Lesson::Modes => "seed-spinup",
            Lesson::GroundResonance => "hammond-gr",
            Lesson::TrmsPid | Lesson::TrmsCoupling => "trms-pid",
        }
    }

    /// Tabs the lesson opens with, the first selected.
    pub fn tabs(self) -> &'static [Tab] {
        match self {
            Lesson::SpinUp | Lesson::HingeOffset | Lesson::LagCg => {
                &[Tab::Spectrogram, Tab::TimeHistory]
            }
            Lesson::Modes => &[Tab::RootLocus, Tab::Campbell, Tab::TimeHistory],
            Lesson::GroundResonance => &[Tab::Stability, Tab::Campbell, Tab::TimeHistory],
            Lesson::TrmsPid => &[Tab::TimeHistory, Tab::RootLocus],
            Lesson::TrmsCoupling => &[Tab::TimeHistory, Tab::RootLocus],
        }
    }

    /// Channel the live spectrogram analyses.
    pub fn spectrogram_channel(self) -> &'static str {
        match self {
            Lesson::GroundResonance => "hub_fx",
            // The flap hinge passes (K + e·S·Ω²)·β to the hub as a moment: watch it directly.
            Lesson::HingeOffset => "hub_mx",
            // The spectrogram tab is not offered for the rig; its channel is the pitch.
            Lesson::TrmsPid | Lesson::TrmsCoupling => "pitch",
            _ => "acc_pt_y",
        }
    }

    /// Scenario settings the lesson adds to its preset (part of the lesson, not a student change).
    pub fn settings(self) -> &'static [(&'static str, &'static str)] {
        match self {
            // Free the lag hinges of the seed helicopter so that the lag roots exist, with paper
            // 000 §5.2's lag damper and the lag spring of seed-lag-cg (derived from §5.2's lag
            // root): on this blade they give the paper's −1.5448 ± 35.376i at 44.4 rad/s.
            Lesson::Modes => &[
                ("rotor.lag.mode", "free"),
                ("rotor.lag.stiffness", "1.4187e5"),
                ("rotor.lag.damping", "349.58"),
            ],
            _ => &[],
        }
    }

    /// Scenario keys shown first in the side panel: the controls this lesson is about.
    pub fn key_params(self) -> &'static [&'static str] {
        match self {
            Lesson::SpinUp => &["rotor.speed.omega_set", "rotor.speed.alpha"],
            Lesson::HingeOffset => &["rotor.hinge_offset", "rotor.flap.stiffness"],
            Lesson::LagCg => &[
                "rotor.lag.stiffness",
                "rotor.lag.damping",
                "rotor.speed.alpha",
            ],
            Lesson::Modes => &[
                "rotor.speed.omega_set",
                "rotor.flap.stiffness",
                "rotor.lag.damping",
                "rotor.hinge_offset",
            ],
            Lesson::GroundResonance => &[
                "rotor.lag.damping",
                "rotor.speed.omega_set",
                "stand.damping_x",
                "stand.damping_y",
            ],
            Lesson::TrmsPid => &[
                "control.pitch.kp",
                "control.pitch.ki",
                "control.pitch.kd",
                "control.main_voltage",
            ],
            Lesson::TrmsCoupling => &[
                "control.decoupling",
                "control.tail_voltage",
                "control.yaw.kp",
                "control.pitch.step",
            ],
        }
    }

    /// Channels plotted in the time history at the start.
    pub fn plotted_channels(self) -> &'static [&'static str] {
        match self {
            Lesson::SpinUp | Lesson::HingeOffset => &["fus_roll", "fus_pitch", "acc_pt_y"],
            Lesson::LagCg => &["blade1_lag", "blade2_lag", "acc_pt_y"],
            Lesson::Modes => &["blade1_flap", "blade2_flap", "omega"],
            Lesson::GroundResonance => &["hub_fx", "hub_fy", "blade1_lag"],
            Lesson::TrmsPid => &["pitch", "pitch_ref", "main_voltage"],
            Lesson::TrmsCoupling => &["pitch", "yaw", "tail_voltage"],
        }
    }

    /// The lesson text: predict, try, explain.
    pub fn text(self) -> [&'static str; 3] {
        match self {
            Lesson::SpinUp => [
                "Predict: the four blades differ in mass by a few hundred grams and start at different flap angles. Will the fuselage notice? At what frequency?",
                "Try: press Play and watch the spectrogram of the lateral acceleration while the rotor spins up to 44.4 rad/s. Then make one blade heavier in the blade table and watch the 1/rev line grow. Compare with the 'balanced' preset.",
                "Explain: an unbalanced rotor's center of mass is off the shaft, so it pulls the hub round once per revolution with a force Δm·r·Ω²: a 1/rev line whose frequency rises with Ω and whose strength grows with Ω². A balanced rotor shows no 1/rev line.",
            ],
            Lesson::HingeOffset => [
                "Predict: moving the flap hinge outboard stiffens flapping (ν² = 1 + e·S/I + K/(IΩ²)). What happens to the moments the hub passes to the fuselage?",
                "Try: run this preset (a larger flap-hinge offset) and watch the spectrogram of the hub roll moment; compare with lesson 1, or change the hinge offset and reset.",
                "Explain: a flapping blade passes the moment (K + e·S·Ω²)·β to the hub: the spring part K·β and, with offset, the centrifugal part e·S·Ω²·β, which grows with Ω². A larger offset multiplies the centrifugal part, so flap motion now shakes the fuselage in roll and pitch, adding spectral lines. (Moving the hinge out also moves the unequal blade masses out, which strengthens the 1/rev line too.)",
            ],
            Lesson::LagCg => [
                "Predict: the lag hinges are free, on a stiff lag spring (rotating-frame lag frequency ω_ζ ≈ 35 rad/s, paper 000 §5.2), and the blade CGs sit at different radii. What will the fuselage see during the spin-up?",
                "Try: run it and watch the lag angles and the spectrogram. Look for the 1/rev line of the CG unbalance and for the lag lines, which the fuselage sees at ω_ζ − Ω and ω_ζ + Ω. Where does the transient band die out?",
                "Explain: the unequal CG radii are a mass unbalance: a 1/rev line that grows with Ω². The spin-up torque excites the lag mode; seen from the fuselage its regressive line ω_ζ − Ω falls as Ω rises. Paper 000 reports the transient band gone above about 21 rad/s, near where ω_ζ − Ω meets the 1/rev line (Ω ≈ ω_ζ/2, about 18 rad/s with this blade).",
            ],
            Lesson::Modes => [
                "Predict: a flap hinge with a spring: how does the flap frequency per rev change as Ω grows? And the lag frequency of a lag hinge with a spring and a damper?",
                "Try: in the root-locus tab sweep the rotor speed (or the hinge spring, lag damper or offset), hover a root for its numbers, click one to pick its parameter value for the mode table. Open the fan diagram to compare the roots with the k/rev lines.",
                "Explain: centrifugal stiffening gives ν_β² = 1 + e·S/I + K/(IΩ²) and ν_ζ² = e·S/I + K_ζ/(IΩ²): as Ω grows both spring terms fade, the flap root tends to just above 1/rev and the lag root to √(e·S/I) per rev, far below 1/rev for an articulated rotor. The lag damper moves the lag root left by c/(2I). Two lag roots move off these formulas, and their labels say why: the collective lag (all blades together) turns the light shaft against the speed loop, so it sits near 2/rev (\"collective lag + shaft\"); the progressive lag whirl moves the hub and the fuselage, which lifts it 18 % above the others (\"+ airframe\").",
            ],
            Lesson::GroundResonance => [
                "Predict: the hub sits on springs (the landing gear). The regressive lag mode, seen from the fuselage at Ω(1 − ν_ζ), can meet a hub mode. What happens then without enough damping?",
                "Try: look at the stability tab (least-stable real part against Ω), then dial the lag dampers down, or switch one blade's damper off in the blade table, and watch the instability band open. Set Ω inside the band and run in time to see the hub whirl grow.",
                "Explain: where the regressive lag frequency Ω(1 − ν_ζ) comes close to a hub frequency, blade lag and hub motion exchange energy (Coleman and Feingold). Damping in the blades and in the gear must both be present to keep the coupled mode stable.",
            ],
            Lesson::TrmsPid => crate::twin_rotor::lessons::PID_TEXT,
            Lesson::TrmsCoupling => crate::twin_rotor::lessons::COUPLING_TEXT,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lesson_settings_validate_and_build() {
        use rotorlab::models::Simulation;
        for lesson in Lesson::ALL {
            let mut s = Scenario::preset(lesson.preset()).unwrap();
            for (k, v) in lesson.settings() {
                s.set(k, v).unwrap();
            }
            s.validate().unwrap();
            let mut sim = Simulation::new(&s).unwrap();
            for _ in 0..100 {
                sim.step().unwrap();
            }
            let names = sim.channel_names();
            assert!(
                names.iter().any(|n| n == lesson.spectrogram_channel()),
                "{lesson:?}"
            );
            for c in lesson.plotted_channels() {
                assert!(names.iter().any(|n| n == c), "{lesson:?} channel {c}");
            }
            for k in lesson.key_params() {
                assert!(s.get(k).is_ok(), "{lesson:?} key {k}");
            }
            assert_eq!(s.kind(), lesson.model(), "{lesson:?}");
            if lesson.model() != ModelKind::Helicopter {
                assert!(lesson.tabs().iter().all(|t| !t.needs_bladed_rotor()));
            }
        }
    }

    #[test]
    fn ids_round_trip_and_presets_exist() {
        for lesson in Lesson::ALL {
            assert_eq!(Lesson::from_id(lesson.id()), Some(lesson));
            assert!(
                rotorlab::scenario::preset_source(lesson.preset()).is_some(),
                "{lesson:?} preset {}",
                lesson.preset()
            );
        }
    }
}
