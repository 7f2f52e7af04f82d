//! `rotorlab campbell`: fan (Campbell) data, modal frequencies against rotor speed in the
//! rotating frame (blade frequencies of the multi-blade modes, as the page's fan diagram shows
//! them) and the fixed (multi-blade) frame, with the k/rev lines, as JSON or CSV. The same
//! sweeps as the page's fan diagram (`rotorlab::analysis::campbell_sweeps`).

use super::args::{ScenarioArgs, parse_at, parse_range};
use clap::Args;
use rotorlab::analysis::{LocusPoint, campbell};
use std::fmt::Write as _;

/// Arguments of `rotorlab campbell`.
#[derive(Args, Debug)]
pub struct CampbellArgs {
    /// The scenario and its `--set` overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Rotor speeds FROM:TO:COUNT, rad/s (e.g. 4:40:37).
    #[arg(long)]
    pub omega: String,
    /// Operating point at each speed: `initial`, `equilibrium` or a time, s.
    #[arg(long, default_value = "equilibrium")]
    pub at: String,
    /// Print JSON {"per_rev_lines": [..], "rotating": [..], "fixed": [..]}.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV: frame,omega,branch,freq_rad_s,freq_hz,per_rev,re,damping_ratio,label
    /// (frame `line` rows hold the k/rev lines, branch = k).
    #[arg(long)]
    pub csv: bool,
}

fn rows(s: &mut String, frame: &str, pts: &[LocusPoint]) {
    for p in pts {
        for (b, m) in p.modes.iter().enumerate().filter(|(_, m)| m.im >= 0.0) {
            let per_rev = m.per_rev.map_or(String::new(), |x| format!("{x:e}"));
            let _ = writeln!(
                s,
                "{frame},{:e},{b},{:e},{:e},{per_rev},{:e},{:e},\"{}\"",
                p.omega, m.freq_rad_s, m.freq_hz, m.re, m.damping_ratio, m.label
            );
        }
    }
}

/// Runs `rotorlab campbell`.
pub fn run(args: &CampbellArgs) -> Result<(), String> {
    let s = args.scenario.load()?;
    let omegas = parse_range("--omega", &args.omega)?;
    let data = campbell(&s, &omegas, parse_at(&args.at)?).map_err(|e| e.to_string())?;
    if args.json {
        out!(
            "{}",
            serde_json::to_string_pretty(&data).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    let mut out =
        String::from("frame,omega,branch,freq_rad_s,freq_hz,per_rev,re,damping_ratio,label\n");
    rows(&mut out, "rotating", &data.rotating);
    rows(&mut out, "fixed", &data.fixed);
    for &w in &omegas {
        for &k in &data.per_rev_lines {
            let f = k as f64 * w;
            let _ = writeln!(
                out,
                "line,{w:e},{k},{f:e},{:e},{k},0,0,\"{k}/rev\"",
                f / std::f64::consts::TAU
            );
        }
    }
    if !args.csv {
        eprintln!("(CSV; use --json for JSON)");
    }
    out_raw!("{out}");
    Ok(())
}
