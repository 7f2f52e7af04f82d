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

    /// The tabs a model offers, in display order: all with a bladed rotor (`bladed`), else those
    /// that need none.
    pub fn offered(bladed: bool) -> impl Iterator<Item = Tab> {
        Tab::ALL
            .into_iter()
            .filter(move |t| bladed || !t.needs_bladed_rotor())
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

/// What a lesson is: a preset, a short text in the predict → try → explain pattern, and the
/// views that show its point. Each model pack lists its own (`helicopter::lessons`,
/// `twin_rotor::lessons`); [`Lesson`] is a handle to one.
#[derive(Debug, PartialEq)]
pub struct LessonSpec {
    /// Identifier used in links (`#lesson=…`).
    pub id: &'static str,
    /// Title shown in the picker.
    pub title: &'static str,
    /// The model the lesson is about.
    pub model: ModelKind,
    /// The preset the lesson starts from (of `model`).
    pub preset: &'static str,
    /// Tabs the lesson opens with, the first selected.
    pub tabs: &'static [Tab],
    /// Channel the live spectrogram analyses.
    pub spectrogram_channel: &'static str,
    /// Scenario settings the lesson adds to its preset (part of the lesson, not a student change).
    pub settings: &'static [(&'static str, &'static str)],
    /// Scenario keys shown first in the side panel: the controls this lesson is about.
    pub key_params: &'static [&'static str],
    /// Channels plotted in the time history at the start.
    pub plotted_channels: &'static [&'static str],
    /// The lesson text: predict, try, explain.
    pub text: [&'static str; 3],
    /// How many times the 3D view exaggerates the small motions (flap, lag, fuselage) at the start.
    pub exaggeration: f64,
    /// The fan diagram's initial speed range, rad/s, and whether it starts in the fixed frame
    /// (with hub modes: for ground resonance).
    pub fan: (f64, f64, bool),
    /// What a teacher needs to run the lesson: its goals, and questions with expected answers
    /// (the physics behind them is in `docs/model.md` §7).
    pub teacher: TeacherNotes,
}

/// A lesson's notes for the teacher, shown in the page's "For teachers" panel and printed on
/// the lesson's worksheet.
#[derive(Debug, PartialEq)]
pub struct TeacherNotes {
    /// What the students should take away, in one or two sentences.
    pub goals: &'static str,
    /// Questions to ask, each with the answer a student should reach (numbers from the lesson's
    /// preset and the closed forms of `docs/model.md`).
    pub questions: &'static [(&'static str, &'static str)],
}

/// The lessons of every model pack, in teaching order (the first is the default). A model adds
/// its pack's list here.
const PACKS: &[&[LessonSpec]] = &[
    crate::helicopter::lessons::LESSONS,
    crate::twin_rotor::lessons::LESSONS,
    crate::quadrotor::lessons::LESSONS,
    crate::helicopter::air_lessons::LESSONS,
];

/// A lesson: a handle to its [`LessonSpec`] in a model pack.
#[derive(Clone, Copy)]
pub struct Lesson(&'static LessonSpec);

impl PartialEq for Lesson {
    fn eq(&self, other: &Self) -> bool {
        self.0.id == other.0.id
    }
}

impl Eq for Lesson {}

impl std::fmt::Debug for Lesson {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Lesson({})", self.0.id)
    }
}

impl Default for Lesson {
    fn default() -> Self {
        Lesson(&PACKS[0][0])
    }
}

/// The model a preset builds, if the preset exists.
pub fn preset_kind(name: &str) -> Option<ModelKind> {
    Scenario::preset(name).ok().map(|s| s.kind())
}

impl Lesson {
    /// Every lesson, in teaching order (the first is the default).
    pub fn all() -> impl Iterator<Item = Lesson> {
        PACKS.iter().flat_map(|pack| pack.iter()).map(Lesson)
    }

    /// The lesson of `spec` (one of a pack's).
    pub const fn of(spec: &'static LessonSpec) -> Lesson {
        Lesson(spec)
    }

    /// The lesson's description.
    pub fn spec(self) -> &'static LessonSpec {
        self.0
    }

    /// The model the lesson is about.
    pub fn model(self) -> ModelKind {
        self.0.model
    }

    /// The first lesson about model `kind`.
    pub fn first_of(kind: ModelKind) -> Lesson {
        Lesson::all()
            .find(|l| l.model() == kind)
            .unwrap_or_default()
    }

    /// Identifier used in links (`#lesson=…`).
    pub fn id(self) -> &'static str {
        self.0.id
    }

    /// The lesson with identifier `id`.
    pub fn from_id(id: &str) -> Option<Lesson> {
        Lesson::all().find(|l| l.id() == id)
    }

    /// Title shown in the picker.
    pub fn title(self) -> &'static str {
        self.0.title
    }

    /// The preset the lesson starts from.
    pub fn preset(self) -> &'static str {
        self.0.preset
    }

    /// Tabs the lesson opens with, the first selected.
    pub fn tabs(self) -> &'static [Tab] {
        self.0.tabs
    }

    /// Channel the live spectrogram analyses.
    pub fn spectrogram_channel(self) -> &'static str {
        self.0.spectrogram_channel
    }

    /// Scenario settings the lesson adds to its preset (part of the lesson, not a student change).
    pub fn settings(self) -> &'static [(&'static str, &'static str)] {
        self.0.settings
    }

    /// Scenario keys shown first in the side panel: the controls this lesson is about.
    pub fn key_params(self) -> &'static [&'static str] {
        self.0.key_params
    }

    /// Channels plotted in the time history at the start.
    pub fn plotted_channels(self) -> &'static [&'static str] {
        self.0.plotted_channels
    }

    /// The lesson text: predict, try, explain.
    pub fn text(self) -> [&'static str; 3] {
        self.0.text
    }

    /// Step `k` of the text (0 predict, 1 try, 2 explain) without its "Predict: " head and with
    /// a capital first letter, as the page and the worksheet show it under their own heading.
    pub fn step_body(self, k: usize) -> String {
        let text = self.0.text[k.min(2)];
        let body = text.split_once(": ").map_or(text, |(_, rest)| rest);
        let mut chars = body.chars();
        chars
            .next()
            .map_or_else(String::new, |c| c.to_uppercase().chain(chars).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lesson_settings_validate_and_build() {
        use rotorlab::models::Simulation;
        for lesson in Lesson::all() {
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
    fn a_step_reads_without_its_head_and_with_a_capital() {
        let l = Lesson::default();
        for k in 0..3 {
            let body = l.step_body(k);
            assert!(
                body.chars().next().is_some_and(char::is_uppercase),
                "{body}"
            );
            assert!(
                !body.starts_with("Predict") && !body.starts_with("Try:"),
                "{body}"
            );
            assert!(
                l.text()[k]
                    .to_lowercase()
                    .ends_with(&body[1..].to_lowercase())
            );
        }
    }

    #[test]
    fn every_lesson_has_teacher_notes() {
        for lesson in Lesson::all() {
            let notes = &lesson.spec().teacher;
            assert!(notes.goals.len() > 40, "{lesson:?}: goals");
            assert!(notes.questions.len() >= 2, "{lesson:?}: questions");
            for (q, a) in notes.questions {
                assert!(
                    q.ends_with('?'),
                    "{lesson:?}: a question ends with '?': {q}"
                );
                assert!(a.len() > 20, "{lesson:?}: the answer to \"{q}\"");
            }
        }
    }

    #[test]
    fn ids_round_trip_and_presets_exist() {
        for lesson in Lesson::all() {
            assert_eq!(Lesson::from_id(lesson.id()), Some(lesson));
            assert!(
                rotorlab::scenario::preset_source(lesson.preset()).is_some(),
                "{lesson:?} preset {}",
                lesson.preset()
            );
        }
    }
}
