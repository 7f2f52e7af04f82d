//! The golden runs: every preset stepped [`GOLDEN_STEPS`] times from its start, and the value of
//! every channel at the end. The native tests (`core/tests/golden.rs`) and the browser test (the
//! page's wasm build, through its `golden_report()` export) each compare their values with the
//! same stored table, `core/tests/golden/runs.txt`, by [`compare`], so the two targets are held to
//! the same numbers by the same rule.
//!
//! They agree to rounding, not bit for bit: the standard library's `sin`, `cos` and `atan2` come
//! from the system's C library natively (glibc) and from Rust's port of musl's in wasm, and the
//! two may differ in the last bit. [`compare`] therefore allows a relative difference of
//! [`GOLDEN_RELATIVE`], or [`GOLDEN_FLOOR`] of the largest value in the same run: a quantity
//! that is zero by symmetry (a balanced rotor's hub force, a hovering quadrotor's sideways
//! speed) is zero only up to the rounding of the large ones it is computed from (blade forces ten
//! orders of magnitude larger, gravity integrated over the run), in any unit, and that noise
//! differs between the targets. It reports how many values are bit-identical and the largest
//! difference found. Bit-identical runs would need every transcendental function from one
//! library on both targets.

use crate::models::Simulation;
use crate::scenario::{Scenario, preset_names};

/// Steps of each golden run (0.5 s at the presets' usual 1 ms).
pub const GOLDEN_STEPS: usize = 500;
/// Relative difference allowed between a value and its golden value.
pub const GOLDEN_RELATIVE: f64 = 1e-9;
/// Difference allowed on top, as a share of the largest value in the same run (any unit): for
/// values that are zero up to the rounding noise of larger ones.
pub const GOLDEN_FLOOR: f64 = 1e-12;

/// The table of every preset's golden run: one line `PRESET CHANNEL UNIT VALUE` per channel,
/// the value in shortest round-trip decimals.
pub fn golden_table() -> Result<String, String> {
    let mut out = String::new();
    for name in preset_names() {
        let s = Scenario::preset(name).map_err(|e| format!("preset {name}: {e}"))?;
        for (channel, unit, value) in golden_run(&s).map_err(|e| format!("preset {name}: {e}"))? {
            out.push_str(&format!("{name} {channel} {unit} {value:?}\n"));
        }
    }
    Ok(out)
}

/// Every channel of `s` (name, unit, value) after [`GOLDEN_STEPS`] steps from its start.
pub fn golden_run(s: &Scenario) -> Result<Vec<(String, &'static str, f64)>, String> {
    let mut sim = Simulation::new(s).map_err(|e| e.to_string())?;
    for _ in 0..GOLDEN_STEPS {
        sim.step().map_err(|e| e.to_string())?;
    }
    let mut values = vec![0.0; sim.channel_names().len()];
    sim.try_sample(&mut values).map_err(|e| e.to_string())?;
    Ok(sim
        .channel_names()
        .iter()
        .zip(sim.channel_units())
        .zip(values)
        .map(|((n, u), v)| (n.clone(), *u, v))
        .collect())
}

/// How a table of values compares with the golden one.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GoldenReport {
    /// Values compared.
    pub values: usize,
    /// Of those, bit-identical to the golden value.
    pub identical: usize,
    /// The largest relative difference found, and where ("PRESET CHANNEL").
    pub worst: (f64, String),
    /// Each difference beyond the tolerance, and each line missing on either side, in words.
    pub failures: Vec<String>,
}

/// One parsed line: "PRESET CHANNEL", the preset, value.
struct Line {
    key: String,
    run: String,
    value: f64,
}

/// Parses a table of [`golden_table`]'s form.
fn parse(table: &str) -> Result<Vec<Line>, String> {
    table
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let words: Vec<&str> = l.split_whitespace().collect();
            let [preset, channel, _unit, value] = words[..] else {
                return Err(format!("golden line not PRESET CHANNEL UNIT VALUE: {l:?}"));
            };
            let value = value
                .parse::<f64>()
                .map_err(|e| format!("golden line {l:?}: {e}"))?;
            Ok(Line {
                key: format!("{preset} {channel}"),
                run: preset.to_owned(),
                value,
            })
        })
        .collect()
}

/// Compares table `got` with table `golden` (both of [`golden_table`]'s form).
pub fn compare(golden: &str, got: &str) -> Result<GoldenReport, String> {
    use std::collections::{HashMap, HashSet};
    let want = parse(golden)?;
    let have = parse(got)?;
    let lookup: HashMap<&str, f64> = have.iter().map(|l| (l.key.as_str(), l.value)).collect();
    // The largest golden value of each run.
    let mut largest: HashMap<&str, f64> = HashMap::new();
    for l in &want {
        let m = largest.entry(l.run.as_str()).or_insert(0.0);
        *m = m.max(l.value.abs());
    }
    let mut report = GoldenReport::default();
    for l in &want {
        let (key, w) = (&l.key, l.value);
        let Some(&g) = lookup.get(key.as_str()) else {
            report.failures.push(format!("{key}: missing"));
            continue;
        };
        report.values += 1;
        if g.to_bits() == w.to_bits() {
            report.identical += 1;
            continue;
        }
        let diff = (g - w).abs();
        let rel = diff / w.abs().max(g.abs()).max(f64::MIN_POSITIVE);
        if rel > report.worst.0 {
            report.worst = (rel, key.clone());
        }
        // A NaN on either side fails too.
        let floor = GOLDEN_FLOOR * largest.get(l.run.as_str()).copied().unwrap_or(0.0);
        let within = diff <= GOLDEN_RELATIVE * w.abs().max(g.abs()) + floor;
        if !within {
            report.failures.push(format!(
                "{key}: {g:?}, golden {w:?} (relative difference {rel:.1e})"
            ));
        }
    }
    let known: HashSet<&str> = want.iter().map(|l| l.key.as_str()).collect();
    for l in &have {
        if !known.contains(l.key.as_str()) {
            report.failures.push(format!(
                "{}: not in the golden table (regenerate it)",
                l.key
            ));
        }
    }
    Ok(report)
}
