//! `rotorlab floquet`: Floquet analysis of a scenario over its period (one rotor revolution, or
//! the common period of two rotors), along the relative equilibrium or the settled orbit:
//! multipliers, exponents with the frequency resolved modulo 2π/T, and the stability verdict.

use super::args::ScenarioArgs;
use clap::Args;
use rotorlab::analysis::scenario_floquet;

/// Arguments of `rotorlab floquet`.
#[derive(Args, Debug)]
pub struct FloquetArgs {
    /// The scenario and its `--set` overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Print JSON (the full result, monodromy matrix included).
    #[arg(long)]
    pub json: bool,
}

/// Runs `rotorlab floquet`.
pub fn run(args: &FloquetArgs) -> Result<(), String> {
    let s = args.scenario.load()?;
    let fl = scenario_floquet(&s).map_err(|e| e.to_string())?;
    if args.json {
        out!(
            "{}",
            serde_json::to_string_pretty(&fl).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    let revs = match fl.revolutions {
        0 => String::new(),
        1 => "one revolution, ".to_string(),
        k => format!("{k} main-rotor revolutions, "),
    };
    out!(
        "period {:.6} s ({revs}2π/T = {:.4} rad/s), verdict {:?}, max |μ| = {:.6}, max re = {:.5} 1/s, frequencies: {}",
        fl.period,
        fl.omega,
        fl.verdict,
        fl.max_multiplier,
        fl.max_re,
        fl.frame
    );
    out!(
        "{:>4} {:>12} {:>12} {:>10} {:>9} {:>9} {:>10} {:>5} {:>6}  label",
        "#",
        "re (1/s)",
        "im (rad/s)",
        "freq (Hz)",
        "per rev",
        "zeta",
        "|mu|",
        "h",
        "share"
    );
    for (i, m) in fl.modes.iter().filter(|m| m.mode.im >= 0.0).enumerate() {
        let md = &m.mode;
        let per_rev = md.per_rev.map_or("-".to_string(), |p| format!("{p:.4}"));
        out!(
            "{:>4} {:>12.5} {:>12.5} {:>10.4} {:>9} {:>9.4} {:>10.4e} {:>5} {:>6.3}  {}{}",
            i + 1,
            md.re,
            md.im,
            md.freq_hz,
            per_rev,
            md.damping_ratio,
            m.multiplier_abs,
            m.harmonic,
            m.harmonic_share,
            md.label,
            if m.ambiguous {
                format!(" (frequency ambiguous modulo {:.4} rad/s)", fl.omega)
            } else {
                String::new()
            }
        );
    }
    Ok(())
}
