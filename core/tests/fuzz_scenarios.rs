//! A bounded fuzz pass of the scenario parser and builder, driven by a corpus: every preset's own
//! file and the hand-written hostile files of `tests/fuzz_corpus/` (non-finite, negative, huge and
//! mistyped values, unknown tables, absurd blade numbers, partial files). Each corpus file, and
//! random mutations of them (bytes flipped, inserted, deleted; lines dropped, repeated and spliced
//! from another file), is parsed, validated, built into a simulation and stepped a few times:
//! nothing may panic, and what builds must step or stop with an error (never a non-finite state
//! reported as fine).
//!
//! The test command runs 256 mutations from a fixed seed. A long run explores further:
//! `PROPTEST_CASES=20000 PROPTEST_RNG_SEED=$RANDOM cargo test --release -p rotorlab-core --test
//! fuzz_scenarios`; an input that fails belongs in `tests/fuzz_corpus/` once fixed.

use proptest::prelude::*;
use rotorlab::models::Simulation;
use rotorlab::scenario::{Scenario, preset_names, preset_source};
use std::path::Path;

/// The corpus: every preset's source, then the files of `tests/fuzz_corpus/` (name, text).
fn corpus() -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = preset_names()
        .map(|n| {
            (
                format!("preset {n}"),
                preset_source(n).expect("preset").to_owned(),
            )
        })
        .collect();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_corpus");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("the corpus folder")
        .map(|e| e.expect("a corpus entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    for p in files {
        let text = std::fs::read_to_string(&p).expect("a corpus file");
        let name = p
            .file_name()
            .expect("a file name")
            .to_string_lossy()
            .into_owned();
        out.push((name, text));
    }
    out
}

/// Parses, validates, builds and steps `text`: Ok(what happened) or a failure of the contract.
fn exercise(text: &str) -> Result<&'static str, String> {
    let s = match Scenario::from_toml(text) {
        Ok(s) => s,
        Err(e) => {
            let msg = e.to_string();
            return if msg.is_empty() || msg.len() > 20_000 {
                Err(format!("unreadable parse error ({} bytes)", msg.len()))
            } else {
                Ok("refused")
            };
        }
    };
    if s.validate().is_err() {
        return Ok("invalid");
    }
    let Ok(mut sim) = Simulation::new(&s) else {
        return Ok("not built");
    };
    for _ in 0..5 {
        if sim.step().is_err() {
            return Ok("stopped");
        }
    }
    if sim.state().iter().any(|x| !x.is_finite()) {
        return Err("a step reported success with a non-finite state".into());
    }
    Ok("ran")
}

#[test]
fn every_corpus_file_is_refused_or_runs() {
    let corpus = corpus();
    assert!(
        corpus.len() >= preset_names().count() + 16,
        "{} files",
        corpus.len()
    );
    let mut refused = 0;
    for (name, text) in &corpus {
        let outcome = exercise(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        if name.starts_with("preset ") {
            assert_eq!(outcome, "ran", "{name}");
        } else if outcome != "ran" {
            refused += 1;
        }
    }
    // Each hostile file but the plain `extends` is refused somewhere on the way.
    assert!(refused >= 15, "{refused} hostile files refused");
}

/// One mutation of a text.
#[derive(Clone, Debug)]
enum Edit {
    Flip(usize, u8),
    Insert(usize, String),
    Delete(usize, usize),
    DropLine(usize),
    RepeatLine(usize),
    SpliceLine(usize, usize, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Edit::Flip(i, b)),
        (
            any::<usize>(),
            prop_oneof![
                Just("nan".to_string()),
                Just("-1e308".to_string()),
                Just("1e400".to_string()),
                Just("\n[".to_string()),
                Just("\"".to_string()),
                Just("= 1\n".to_string()),
                Just("999999999".to_string()),
                "\\PC{0,12}",
            ]
        )
            .prop_map(|(i, s)| Edit::Insert(i, s)),
        (any::<usize>(), 0..40usize).prop_map(|(i, n)| Edit::Delete(i, n)),
        any::<usize>().prop_map(Edit::DropLine),
        any::<usize>().prop_map(Edit::RepeatLine),
        (any::<usize>(), any::<usize>(), any::<usize>())
            .prop_map(|(i, f, l)| Edit::SpliceLine(i, f, l)),
    ]
}

/// `text` with `edits` applied (positions taken modulo the current length, on char boundaries).
fn mutate(text: &str, edits: &[Edit], corpus: &[(String, String)]) -> String {
    let mut t = text.to_owned();
    let boundary = |t: &str, i: usize| {
        let mut k = if t.is_empty() { 0 } else { i % (t.len() + 1) };
        while !t.is_char_boundary(k) {
            k -= 1;
        }
        k
    };
    for e in edits {
        match e {
            Edit::Flip(i, b) => {
                let k = boundary(&t, *i);
                if k < t.len() {
                    let c = t[k..].chars().next().expect("a char at a boundary");
                    t.replace_range(k..k + c.len_utf8(), &char::from(*b).to_string());
                }
            }
            Edit::Insert(i, s) => {
                let k = boundary(&t, *i);
                t.insert_str(k, s);
            }
            Edit::Delete(i, n) => {
                let a = boundary(&t, *i);
                let b = boundary(&t, a + n).max(a);
                t.replace_range(a..b, "");
            }
            Edit::DropLine(i) | Edit::RepeatLine(i) => {
                let mut lines: Vec<&str> = t.lines().collect();
                if !lines.is_empty() {
                    let k = i % lines.len();
                    if matches!(e, Edit::DropLine(_)) {
                        lines.remove(k);
                    } else {
                        lines.insert(k, lines[k]);
                    }
                }
                t = lines.join("\n");
            }
            Edit::SpliceLine(i, f, l) => {
                let other: Vec<&str> = corpus[f % corpus.len()].1.lines().collect();
                if let Some(line) = other.get(l % other.len().max(1)) {
                    let mut lines: Vec<String> = t.lines().map(str::to_owned).collect();
                    let k = if lines.is_empty() { 0 } else { i % lines.len() };
                    lines.insert(k, (*line).to_owned());
                    t = lines.join("\n");
                }
            }
        }
    }
    t
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|c| c.parse().ok())
            .unwrap_or(256),
        rng_seed: match std::env::var("PROPTEST_RNG_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
        {
            Some(seed) => proptest::test_runner::RngSeed::Fixed(seed),
            None => proptest::test_runner::RngSeed::Fixed(20_261_221),
        },
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// The mutation pass: no mutated file may break the contract of [`exercise`]. Prints how the
/// inputs fared (`cargo test … -- --nocapture`): refused by the parser, refused by validation,
/// not built, stopped in its first steps, or run.
#[test]
fn mutated_corpus_files_never_panic() {
    let corpus = corpus();
    let counts = std::cell::RefCell::new(std::collections::BTreeMap::<&str, usize>::new());
    let mut runner = proptest::test_runner::TestRunner::new(config());
    let strategy = (any::<usize>(), prop::collection::vec(edit(), 1..6));
    let result = runner.run(&strategy, |(pick, edits)| {
        let (name, text) = &corpus[pick % corpus.len()];
        let mutated = mutate(text, &edits, &corpus);
        match exercise(&mutated) {
            Ok(outcome) => {
                *counts.borrow_mut().entry(outcome).or_default() += 1;
                Ok(())
            }
            Err(e) => Err(TestCaseError::fail(format!(
                "{name} mutated by {edits:?}: {e}\n{mutated}"
            ))),
        }
    });
    println!("mutated inputs by outcome: {:?}", counts.borrow());
    if let Err(e) = result {
        panic!("{e}");
    }
}
