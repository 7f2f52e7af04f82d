//! The golden runs: every preset stepped [`GOLDEN_STEPS`] times from its start, and the value of
//! every channel at the end. The native tests (`core/tests/golden.rs`) and the browser test (the
//! page's wasm build, through its `golden()` export) each compare their values with the same
//! stored table, `core/tests/golden/runs.txt`, so the two targets are held to the same numbers.
//!
//! They agree to rounding, not bit for bit: the standard library's `sin`, `cos` and `atan2` come
//! from the system's C library natively (glibc) and from Rust's port of musl's in wasm, and the
//! two may differ in the last bit. [`compare`] therefore allows a relative difference of
//! [`GOLDEN_RELATIVE`] (plus [`GOLDEN_ABSOLUTE`] for values that are zero up to noise) and
//! reports how many values are bit-identical and the largest difference found.

use crate::models::Simulation;
use crate::scenario::{Scenario, preset_names};

/// Steps of each golden run (0.5 s at the presets' usual 1 ms).
pub const GOLDEN_STEPS: usize = 500;
/// Relative difference allowed between a value and its golden value.
pub const GOLDEN_RELATIVE: f64 = 1e-9;
/// Absolute difference allowed on top (in the channel's SI unit), for values that are zero up to
/// rounding noise.
pub const GOLDEN_ABSOLUTE: f64 = 1e-12;

/// The table of every preset's golden run: one line `PRESET CHANNEL VALUE` per channel, the
/// value in shortest round-trip decimals.
pub fn golden_table() -> Result<String, String> {
    let mut out = String::new();
    for name in preset_names() {
        let s = Scenario::preset(name).map_err(|e| format!("preset {name}: {e}"))?;
        for (channel, value) in golden_run(&s).map_err(|e| format!("preset {name}: {e}"))? {
            out.push_str(&format!("{name} {channel} {value:?}\n"));
        }
    }
    Ok(out)
}

/// Every channel of `s` after [`GOLDEN_STEPS`] steps from its start.
pub fn golden_run(s: &Scenario) -> Result<Vec<(String, f64)>, String> {
    let mut sim = Simulation::new(s).map_err(|e| e.to_string())?;
    for _ in 0..GOLDEN_STEPS {
        sim.step().map_err(|e| e.to_string())?;
    }
    let mut values = vec![0.0; sim.channel_names().len()];
    sim.try_sample(&mut values).map_err(|e| e.to_string())?;
    Ok(sim.channel_names().iter().cloned().zip(values).collect())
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

/// Parses a table of [`golden_table`]'s form into (key "PRESET CHANNEL", value).
fn parse(table: &str) -> Result<Vec<(String, f64)>, String> {
    table
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (key, value) = l
                .rsplit_once(' ')
                .ok_or_else(|| format!("golden line without a value: {l:?}"))?;
            let v = value
                .parse::<f64>()
                .map_err(|e| format!("golden line {l:?}: {e}"))?;
            Ok((key.to_owned(), v))
        })
        .collect()
}

/// Compares table `got` with table `golden` (both of [`golden_table`]'s form).
pub fn compare(golden: &str, got: &str) -> Result<GoldenReport, String> {
    let want = parse(golden)?;
    let have = parse(got)?;
    let lookup: std::collections::HashMap<&str, f64> =
        have.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    let mut report = GoldenReport::default();
    for (key, w) in &want {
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
        let within = diff <= GOLDEN_RELATIVE * w.abs().max(g.abs()) + GOLDEN_ABSOLUTE;
        if !within {
            report.failures.push(format!(
                "{key}: {g:?}, golden {w:?} (relative difference {rel:.1e})"
            ));
        }
    }
    let known: std::collections::HashSet<&str> = want.iter().map(|(k, _)| k.as_str()).collect();
    for (key, _) in &have {
        if !known.contains(key.as_str()) {
            report
                .failures
                .push(format!("{key}: not in the golden table (regenerate it)"));
        }
    }
    Ok(report)
}
