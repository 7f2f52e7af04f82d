//! `rotorlab linearize`: A, B, C, D of a scenario about an operating point, written as JSON,
//! CSV or a MATLAB/Octave script (by the extension of `--out`). Also holds the argument
//! helpers the other analysis commands share (`--set`, `--at`, `--frame`).

use super::simulate::load_scenario;
use clap::{Args, ValueEnum};
use rotorlab::analysis::{Frame, OperatingPoint, linearize_scenario};
use rotorlab::scenario::{Scenario, clip};
use std::path::PathBuf;

/// Loads a scenario (file or preset) and applies `--set KEY=VALUE` overrides, naming the bad one.
pub fn scenario_with_sets(arg: &str, sets: &[String]) -> Result<Scenario, String> {
    let mut s = load_scenario(arg)?;
    for kv in sets {
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| format!("--set {}: expected KEY=VALUE", clip(kv)))?;
        s.set(k.trim(), v.trim())
            .map_err(|e| format!("--set {}: {e}", clip(kv)))?;
    }
    s.validate().map_err(|e| e.to_string())?;
    Ok(s)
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

/// The frame of the modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FrameArg {
    /// Multi-blade coordinates when the hub support moves and N ≥ 3, else blade coordinates.
    Auto,
    /// Blade (rotating-frame hinge) coordinates, as modeled.
    Rotating,
    /// Multi-blade (Coleman) coordinates: the fixed frame.
    MultiBlade,
    /// Blade frequencies of the multi-blade modes (what the page's root locus shows): exact
    /// real parts when the hub moves, cyclic modes at |ω_f − hΩ|.
    BladeView,
}

impl From<FrameArg> for Frame {
    fn from(f: FrameArg) -> Frame {
        match f {
            FrameArg::Auto => Frame::Auto,
            FrameArg::Rotating => Frame::Rotating,
            FrameArg::MultiBlade => Frame::MultiBlade,
            FrameArg::BladeView => Frame::RotatingFromMultiBlade,
        }
    }
}

/// Arguments of `rotorlab linearize`.
#[derive(Args, Debug)]
pub struct LinearizeArgs {
    /// Scenario: a TOML file or a preset name.
    pub scenario: String,
    /// Override a scenario value, e.g. `--set rotor.speed.omega_set=30` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Operating point: `initial`, `equilibrium` (Newton, hub azimuths frozen) or a time, s.
    #[arg(long, default_value = "initial")]
    pub at: String,
    /// Output file; the extension picks the format: .json, .csv (long format) or .m (MATLAB/Octave).
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `rotorlab linearize`.
pub fn run(args: &LinearizeArgs) -> Result<(), String> {
    let ext = args
        .out
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    if !matches!(ext.as_str(), "json" | "csv" | "m") {
        return Err(format!(
            "--out {}: the extension must be .json, .csv or .m",
            args.out.display()
        ));
    }
    let s = scenario_with_sets(&args.scenario, &args.set)?;
    let at = parse_at(&args.at)?;
    let lm = linearize_scenario(&s, at).map_err(|e| e.to_string())?;
    let text = match ext.as_str() {
        "json" => serde_json::to_string_pretty(&lm).map_err(|e| e.to_string())?,
        "csv" => lm.to_csv(),
        _ => lm.to_matlab(),
    };
    std::fs::write(&args.out, text).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let res = lm
        .equilibrium_residual
        .map(|r| format!(", equilibrium residual {r:.3e}"))
        .unwrap_or_default();
    eprintln!(
        "wrote {} ({} states, {} inputs, {} outputs, t = {} s{res})",
        args.out.display(),
        lm.n_states(),
        lm.input_names.len(),
        lm.output_names.len(),
        lm.time
    );
    Ok(())
}
