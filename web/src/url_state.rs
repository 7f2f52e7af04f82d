//! The state that lives in the URL fragment, so that a link reproduces what a student sees:
//! `#lesson=ID&preset=NAME&KEY=VALUE…` where each dotted KEY is a scenario parameter changed
//! from the preset (e.g. `rotor.blades.1.mass=32.5`). `omega=W` is short for
//! `rotor.speed.omega_set=W`, `speed=S` sets the speed of time (0.1 … 10, or max), and
//! `debug_panic=1` makes the app panic on purpose so that the
//! page's panic message can be tested. Unknown lessons and presets, malformed values and unknown
//! keys produce a message and fall back to the defaults.

use crate::lesson::Lesson;
use rotorlab::scenario::clip_to;

/// Characters of a link's key or value that its messages repeat (a 100 kB value is shown cut,
/// with its length).
pub const SHOWN_CHARS: usize = 24;

/// `text` cut to [`SHOWN_CHARS`] for a message.
fn clip(text: &str) -> String {
    clip_to(text, SHOWN_CHARS)
}

/// State carried in the URL fragment.
#[derive(Clone, Debug, PartialEq)]
pub struct UrlState {
    /// The open lesson.
    pub lesson: Lesson,
    /// Preset name (by default the lesson's).
    pub preset: String,
    /// Scenario changes, dotted key → TOML value text, in order.
    pub overrides: Vec<(String, String)>,
    /// Speed of time: simulated seconds per real second, `None` for as fast as possible.
    pub speed: Option<f64>,
    /// Panic on the first frame (for the page's panic test).
    pub debug_panic: bool,
}

/// Speed of time used when the link does not say.
pub const DEFAULT_SPEED: Option<f64> = Some(1.0);

impl UrlState {
    /// Parses a fragment (with or without the leading '#'). Returns the state and the problems
    /// found, each one sentence naming the key and what was wrong. Values of scenario keys are
    /// checked later, when the scenario is built.
    pub fn parse(fragment: &str, is_preset: impl Fn(&str) -> bool) -> (Self, Vec<String>) {
        let mut lesson = Lesson::default();
        let mut preset: Option<String> = None;
        let mut overrides = Vec::new();
        let mut debug_panic = false;
        let mut speed = DEFAULT_SPEED;
        let mut problems = Vec::new();
        for pair in fragment
            .trim_start_matches('#')
            .split('&')
            .filter(|p| !p.is_empty())
        {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            let value = decode(value);
            match key {
                "lesson" => match Lesson::from_id(&value) {
                    Some(l) => lesson = l,
                    None => problems.push(format!(
                        "Unknown lesson \"{}\" in the link; opening \"{}\".",
                        clip(&value),
                        Lesson::default().title()
                    )),
                },
                "preset" => {
                    if is_preset(&value) {
                        preset = Some(value);
                    } else {
                        problems.push(format!(
                            "Unknown preset \"{}\" in the link; using the lesson's preset.",
                            clip(&value)
                        ));
                    }
                }
                "omega" => match value.parse::<f64>() {
                    Ok(w) if w.is_finite() => {
                        overrides.push(("rotor.speed.omega_set".to_owned(), value));
                    }
                    _ => problems.push(format!(
                        "omega = \"{}\" in the link is not a number; using the preset's rotor speed.",
                        clip(&value)
                    )),
                },
                "debug_panic" => debug_panic = value == "1",
                "speed" => match value.parse::<f64>() {
                    _ if value == "max" => speed = None,
                    Ok(f) if f.is_finite() && (0.1..=10.0).contains(&f) => speed = Some(f),
                    _ => problems.push(format!(
                        "speed = \"{}\" in the link is not 0.1 … 10 or max; running at 1×.",
                        clip(&value)
                    )),
                },
                k if k.contains('.') => overrides.push((k.to_owned(), value)),
                other => problems.push(format!(
                    "Ignoring unknown key \"{}\" in the link.",
                    clip(other)
                )),
            }
        }
        let preset = preset.unwrap_or_else(|| lesson.preset().to_owned());
        (
            Self {
                lesson,
                preset,
                overrides,
                speed,
                debug_panic,
            },
            problems,
        )
    }

    /// The fragment (without '#') for this state.
    pub fn to_fragment(&self) -> String {
        let mut out = format!("lesson={}&preset={}", self.lesson.id(), self.preset);
        if self.speed != DEFAULT_SPEED {
            match self.speed {
                Some(f) => out.push_str(&format!("&speed={f}")),
                None => out.push_str("&speed=max"),
            }
        }
        for (k, v) in &self.overrides {
            out.push('&');
            out.push_str(k);
            out.push('=');
            out.push_str(&encode(v));
        }
        out
    }
}

/// Percent-encodes the few characters that would break a fragment pair.
fn encode(v: &str) -> String {
    v.replace('%', "%25")
        .replace('&', "%26")
        .replace('=', "%3D")
        .replace(' ', "%20")
        .replace('"', "%22")
}

fn decode(v: &str) -> String {
    v.replace("%20", " ")
        .replace("%22", "\"")
        .replace("%26", "&")
        .replace("%3D", "=")
        .replace("%25", "%")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(f: &str) -> (UrlState, Vec<String>) {
        UrlState::parse(f, |p| {
            p == "seed-spinup" || p == "balanced" || p == "hammond-gr"
        })
    }

    #[test]
    fn round_trip() {
        let s = UrlState {
            lesson: Lesson::of(&crate::helicopter::lessons::GROUND_RESONANCE),
            preset: "hammond-gr".into(),
            overrides: vec![
                ("rotor.lag.damping".into(), "1000".into()),
                ("rotor.blades.2.lag_damping".into(), "0".into()),
            ],
            speed: None,
            debug_panic: false,
        };
        let (back, problems) = parse(&format!("#{}", s.to_fragment()));
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(back, s);
    }

    #[test]
    fn a_mission_round_trips_through_the_link() {
        let s = UrlState {
            lesson: Lesson::of(&crate::quadrotor::lessons::MISSION),
            preset: "quad-figure8".into(),
            overrides: vec![(
                "mission.waypoints".into(),
                "[[0.0, 0.0, 1.0], [2.5, -1.0, 1.5]]".into(),
            )],
            speed: DEFAULT_SPEED,
            debug_panic: false,
        };
        let (back, problems) =
            UrlState::parse(&format!("#{}", s.to_fragment()), |p| p == "quad-figure8");
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(back, s);
    }

    #[test]
    fn defaults_follow_the_lesson() {
        let (s, problems) = parse("lesson=ground-resonance");
        assert!(problems.is_empty());
        assert_eq!(s.preset, "hammond-gr");
        let (s, _) = parse("");
        assert_eq!(s.lesson, Lesson::default());
        assert_eq!(s.preset, Lesson::default().preset());
    }

    #[test]
    fn bad_input_falls_back_with_a_message() {
        let (s, problems) = parse("#lesson=nope&preset=no-such&omega=abc&zoom=3");
        assert_eq!(s.lesson, Lesson::default());
        assert_eq!(s.preset, "seed-spinup");
        assert!(s.overrides.is_empty());
        assert_eq!(problems.len(), 4, "{problems:?}");
        assert!(problems[0].contains("nope"));
        assert!(problems[1].contains("no-such"));
        assert!(problems[2].contains("omega"));
        assert!(problems[3].contains("zoom"));
    }

    /// A 100 kB value or key in a link gives a message of ordinary length, not a copy of it.
    #[test]
    fn long_values_give_short_messages() {
        let long = "9".repeat(100_000);
        let (_, problems) = parse(&format!(
            "lesson={long}&preset={long}&omega=x{long}&speed={long}&{long}"
        ));
        assert_eq!(problems.len(), 5, "{problems:?}");
        for p in &problems {
            assert!(p.len() < 200, "{} bytes: {}…", p.len(), &p[..100]);
        }
    }

    #[test]
    fn omega_is_short_for_the_speed_key() {
        let (s, _) = parse("omega=30");
        assert_eq!(
            s.overrides,
            vec![("rotor.speed.omega_set".to_owned(), "30".to_owned())]
        );
    }

    /// Bad links found by hand and by the page soak, one fragment per line.
    const CORPUS: &str = include_str!("../tests/url_corpus.txt");

    /// `fragment` parsed, round-tripped, and its overrides applied to its preset: each is taken
    /// or refused with an error, none panics.
    fn exercise(fragment: &str) -> Result<(), String> {
        let any_preset = |p: &str| rotorlab::scenario::preset_names().any(|n| n == p);
        let (state, _) = UrlState::parse(fragment, any_preset);
        let (back, problems) = UrlState::parse(&state.to_fragment(), any_preset);
        if !problems.is_empty() || back != state {
            return Err(format!("{fragment:?} does not round-trip: {problems:?}"));
        }
        let mut s = rotorlab::scenario::Scenario::preset(&state.preset)
            .map_err(|e| format!("{fragment:?}: preset {}: {e}", state.preset))?;
        for (key, value) in &state.overrides {
            let _ = s.set(key, value);
        }
        let _ = s.validate();
        Ok(())
    }

    #[test]
    fn every_corpus_fragment_parses_and_is_taken_or_refused() {
        let lines: Vec<&str> = CORPUS.lines().filter(|l| !l.is_empty()).collect();
        assert!(lines.len() >= 20);
        for f in lines {
            exercise(f).unwrap();
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig {
            cases: 128,
            rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_221),
            ..proptest::prelude::ProptestConfig::default()
        })]

        /// Corpus fragments with text cut out and random text put in never panic and still
        /// round-trip.
        #[test]
        fn mutated_corpus_fragments_never_panic(
            pick in proptest::prelude::any::<usize>(),
            at in proptest::prelude::any::<usize>(),
            cut in 0..20usize,
            put in "\\PC{0,12}",
        ) {
            let lines: Vec<&str> = CORPUS.lines().filter(|l| !l.is_empty()).collect();
            let mut f = lines[pick % lines.len()].to_owned();
            let mut a = at % (f.len() + 1);
            while !f.is_char_boundary(a) {
                a -= 1;
            }
            let mut b = (a + cut).min(f.len());
            while !f.is_char_boundary(b) {
                b -= 1;
            }
            f.replace_range(a..b.max(a), &put);
            proptest::prop_assert!(exercise(&f).is_ok(), "{:?}", exercise(&f));
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig {
            cases: 128,
            // Repeatable in the test command.
            rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_216),
            ..proptest::prelude::ProptestConfig::default()
        })]

        /// Any fragment parses (with messages), never panics, and what it parses to writes a
        /// fragment that parses back to the same state.
        #[test]
        fn any_fragment_parses_and_round_trips(f in "\\PC{0,200}") {
            let (state, _) = parse(&f);
            let (back, problems) = parse(&state.to_fragment());
            proptest::prop_assert!(problems.is_empty(), "{:?}", problems);
            proptest::prop_assert_eq!(back, state);
        }
    }
}
