//! `rotorlab stability`: real part of the least stable mode against rotor speed (eigenvalues
//! of the multi-blade system where it is time-invariant, Floquet where it is periodic), as a
//! table or JSON (a list of `{"omega": .., "max_re": .., "label": ..}`).

use super::args::{ScenarioArgs, parse_range};
use clap::Args;
use rotorlab::analysis::stability;

/// Arguments of `rotorlab stability`.
#[derive(Args, Debug)]
pub struct StabilityArgs {
    /// The scenario and its `--set` overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Rotor speeds FROM:TO:COUNT, rad/s (e.g. 4:40:37).
    #[arg(long)]
    pub omega: String,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs `rotorlab stability`.
pub fn run(args: &StabilityArgs) -> Result<(), String> {
    let s = args.scenario.load()?;
    let omegas = parse_range("--omega", &args.omega)?;
    let pts = stability(&s, &omegas).map_err(|e| e.to_string())?;
    if args.json {
        out!(
            "{}",
            serde_json::to_string_pretty(&pts).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    out!(
        "{:>10} {:>12} {:>12} {:>8}  label",
        "Ω (rad/s)",
        "max re (1/s)",
        "freq (rad/s)",
        "method"
    );
    for p in &pts {
        out!(
            "{:>10.4} {:>12.5} {:>12.4} {:>8}  {}",
            p.omega,
            p.max_re,
            p.freq_rad_s,
            p.method,
            p.label
        );
    }
    Ok(())
}
