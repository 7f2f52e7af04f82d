//! The arguments the scenario commands share: the scenario (a preset or a file) with its
//! `--set` overrides (one block, flattened into every command), the operating point `--at`, and
//! sweep ranges `FROM:TO:COUNT`.

use clap::Args;
use rotorlab::analysis::{OperatingPoint, Spacing, SweepSpec};
use rotorlab::scenario::{Scenario, clip, preset_names, preset_source};
use std::path::Path;

/// The scenario of a command and its overrides.
#[derive(Args, Debug)]
pub struct ScenarioArgs {
    /// Scenario: a preset name (see `rotorlab presets`) or a TOML scenario file, which starts
    /// with `extends = "PRESET"` or gives every key (see the README).
    pub scenario: String,
    /// Override a parameter by dotted key (repeatable), e.g. `--set rotor.speed.omega_set=30`
    /// or `--set rotor.blades.2.lag_damping=0`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

impl ScenarioArgs {
    /// The scenario with the overrides applied (naming a bad one), not yet validated.
    pub fn load_unvalidated(&self) -> Result<Scenario, String> {
        let mut s = load_scenario(&self.scenario)?;
        for kv in &self.set {
            let (k, v) = kv
                .split_once('=')
                .ok_or_else(|| format!("--set {}: expected KEY=VALUE", clip(kv)))?;
            s.set(k.trim(), v.trim())
                .map_err(|e| format!("--set {}: {e}", clip(kv)))?;
        }
        Ok(s)
    }

    /// The scenario with the overrides applied, validated.
    pub fn load(&self) -> Result<Scenario, String> {
        let s = self.load_unvalidated()?;
        s.validate().map_err(|e| e.to_string())?;
        Ok(s)
    }
}

/// Reads a scenario from a file path or a preset name.
pub fn load_scenario(arg: &str) -> Result<Scenario, String> {
    let path = Path::new(arg);
    if path.is_file() {
        let src = std::fs::read_to_string(path).map_err(|e| format!("{arg}: {e}"))?;
        return Scenario::from_file_toml(&src).map_err(|e| format!("{arg}: {e}"));
    }
    if preset_source(arg).is_some() {
        return Scenario::preset(arg).map_err(|e| e.to_string());
    }
    Err(format!(
        "`{arg}` is neither a scenario file nor a preset; the presets are: {}",
        preset_names().collect::<Vec<_>>().join(", ")
    ))
}

/// Parses `--at`: `initial`, `equilibrium`, or a time in seconds.
pub fn parse_at(text: &str) -> Result<OperatingPoint, String> {
    match text.trim() {
        "initial" | "0" => Ok(OperatingPoint::Initial),
        "equilibrium" | "eq" => Ok(OperatingPoint::Equilibrium),
        t => {
            let v: f64 = t.parse().map_err(|_| {
                format!("--at `{t}`: expected `initial`, `equilibrium` or a time in seconds")
            })?;
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!(
                    "--at {v}: the time must be finite and at least 0 s"
                ));
            }
            Ok(OperatingPoint::Time(v))
        }
    }
}

/// Parses `A:B:N` (from, to, count) into N evenly spaced values, naming the argument on error.
pub fn parse_range(name: &str, text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let bad = || {
        format!(
            "{name} `{}`: expected FROM:TO:COUNT, e.g. 4:40:37",
            clip(text)
        )
    };
    if parts.len() != 3 {
        return Err(bad());
    }
    let from: f64 = parts[0].trim().parse().map_err(|_| bad())?;
    let to: f64 = parts[1].trim().parse().map_err(|_| bad())?;
    let steps: usize = parts[2].trim().parse().map_err(|_| bad())?;
    SweepSpec {
        param: name.into(),
        from,
        to,
        steps,
        spacing: Spacing::Linear,
    }
    .values()
    .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_parse_and_bad_ones_name_the_argument() {
        let v = parse_range("--omega", "4:40:37").unwrap();
        assert_eq!(v.len(), 37);
        assert_eq!((v[0], v[36]), (4.0, 40.0));
        for bad in ["4:40", "a:40:3", "4:40:0", "4:40:1000000000", "4:inf:3"] {
            let e = parse_range("--omega", bad).unwrap_err();
            assert!(e.contains("--omega"), "{bad}: {e}");
        }
    }
}
