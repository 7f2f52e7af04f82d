//! `rotorlab locus`: root locus of a scenario over any numeric scenario key, branches tracked,
//! optionally normalized by the rotor speed, as JSON (a list of `{"param": .., "modes": [..]}`)
//! or CSV (one row per branch and point).

use super::args::{ScenarioArgs, parse_at};
use super::linearize::FrameArg;
use clap::Args;
use rotorlab::analysis::{LocusPoint, Mode, Spacing, SweepSpec, scenario_locus};
use serde::Serialize;
use std::fmt::Write as _;

/// Arguments of `rotorlab locus`.
#[derive(Args, Debug)]
pub struct LocusArgs {
    /// The scenario and its `--set` overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Scenario key to sweep, e.g. rotor.speed.omega_set, rotor.lag.damping, rotor.blades.1.mass.
    #[arg(long)]
    pub param: String,
    /// First value.
    #[arg(long)]
    pub from: f64,
    /// Last value.
    #[arg(long)]
    pub to: f64,
    /// Number of values (at least 1).
    #[arg(long)]
    pub steps: usize,
    /// Logarithmic spacing (both ends positive).
    #[arg(long)]
    pub log: bool,
    /// Add σ/Ω and ω/Ω (the locus normalized by the rotor speed).
    #[arg(long)]
    pub normalize: bool,
    /// Operating point at each value: `initial`, `equilibrium` or a time, s.
    #[arg(long, default_value = "initial")]
    pub at: String,
    /// Coordinates of the modes.
    #[arg(long, value_enum, default_value = "auto")]
    pub frame: FrameArg,
    /// Print JSON.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV: param,branch,re,im,freq_hz,per_rev,damping_ratio,label[,re_norm,im_norm].
    #[arg(long)]
    pub csv: bool,
}

/// One mode of the JSON output: the mode's fields and, with `--normalize`, σ/Ω and ω/Ω
/// (`null` when Ω = 0).
#[derive(Serialize)]
struct ModeOut<'a> {
    #[serde(flatten)]
    mode: &'a Mode,
    #[serde(skip_serializing_if = "Option::is_none")]
    re_norm: Option<Option<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    im_norm: Option<Option<f64>>,
}

/// One point of the JSON output: the fields of a [`LocusPoint`], its modes as [`ModeOut`].
#[derive(Serialize)]
struct PointOut<'a> {
    param: f64,
    omega: f64,
    modes: Vec<ModeOut<'a>>,
}

/// The locus as pretty-printed JSON, serialized straight from the points (a tree of
/// `serde_json::Value`s cost a third of a 200-point run of the 58-state model).
fn to_json(points: &[LocusPoint], normalize: bool) -> Result<String, String> {
    let out: Vec<PointOut> = points
        .iter()
        .map(|p| {
            let norm = p.normalized();
            let modes = p
                .modes
                .iter()
                .enumerate()
                .map(|(k, mode)| {
                    let n = norm.as_ref().map(|n| n[k]);
                    ModeOut {
                        mode,
                        re_norm: normalize.then(|| n.map(|n| n.0)),
                        im_norm: normalize.then(|| n.map(|n| n.1)),
                    }
                })
                .collect();
            PointOut {
                param: p.param,
                omega: p.omega,
                modes,
            }
        })
        .collect();
    serde_json::to_string_pretty(&out).map_err(|e| e.to_string())
}

/// CSV of a locus (one row per point and branch).
pub fn to_csv(points: &[LocusPoint], normalize: bool) -> String {
    let mut s = String::from("param,branch,re,im,freq_hz,per_rev,damping_ratio,label");
    s.push_str(if normalize {
        ",re_norm,im_norm\n"
    } else {
        "\n"
    });
    for p in points {
        let norm = p.normalized();
        for (b, m) in p.modes.iter().enumerate() {
            let per_rev = m.per_rev.map_or(String::new(), |x| format!("{x:e}"));
            let _ = write!(
                s,
                "{:e},{b},{:e},{:e},{:e},{per_rev},{:e},\"{}\"",
                p.param, m.re, m.im, m.freq_hz, m.damping_ratio, m.label
            );
            if normalize {
                match &norm {
                    Some(n) => {
                        let _ = write!(s, ",{:e},{:e}", n[b].0, n[b].1);
                    }
                    None => s.push_str(",,"),
                }
            }
            s.push('\n');
        }
    }
    s
}

/// Runs `rotorlab locus`.
pub fn run(args: &LocusArgs) -> Result<(), String> {
    let s = args.scenario.load()?;
    let spec = SweepSpec {
        param: args.param.clone(),
        from: args.from,
        to: args.to,
        steps: args.steps,
        spacing: if args.log {
            Spacing::Log
        } else {
            Spacing::Linear
        },
    };
    let sweep = scenario_locus(&s, spec, parse_at(&args.at)?, args.frame.into())
        .map_err(|e| e.to_string())?;
    let points = sweep.run().map_err(|e| e.to_string())?;
    if args.csv {
        out_raw!("{}", to_csv(&points, args.normalize));
    } else if args.json {
        out!("{}", to_json(&points, args.normalize)?);
    } else {
        for p in &points {
            out!("{} = {}", args.param, p.param);
            out_raw!("{}", super::modes::mode_table(&p.modes));
        }
    }
    Ok(())
}
