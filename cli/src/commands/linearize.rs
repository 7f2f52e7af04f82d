//! `rotorlab linearize`: A, B, C, D of a scenario about an operating point, written as JSON,
//! CSV or a MATLAB/Octave script (by the extension of `--out`). Also holds `--frame`, which the
//! other analysis commands share.

use super::args::{ScenarioArgs, parse_at};
use clap::{Args, ValueEnum};
use rotorlab::analysis::{Frame, linearize_scenario};
use std::path::PathBuf;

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
    /// The scenario and its `--set` overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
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
    let s = args.scenario.load()?;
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
