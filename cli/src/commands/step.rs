//! `rotorlab step`: the response of a closed loop to the step of its set-point, as the step
//! metrics (JSON on stdout) and, with `--out`, the response as CSV (time, reference, response).

use super::args::ScenarioArgs;
use clap::Args;
use rotorlab::analysis::step_metrics;
use rotorlab::models::{Model, Simulation};
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `rotorlab step`.
#[derive(Args, Debug)]
pub struct StepArgs {
    /// The scenario and its `--set` overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Which set-point (twin-rotor system: `pitch`, `yaw`; multirotor: `altitude`, `x`, `y`,
    /// `yaw`); default: the first closed loop that steps.
    #[arg(long)]
    pub axis: Option<String>,
    /// Write the response as CSV (time_s, reference, response) to this file.
    #[arg(long, short)]
    pub out: Option<PathBuf>,
}

/// Runs `rotorlab step`.
pub fn run(args: &StepArgs) -> Result<(), String> {
    let s = args.scenario.load()?;
    let mut sim = Simulation::new(&s).map_err(|e| e.to_string())?;
    let setpoints = sim.model().setpoints();
    if setpoints.is_empty() {
        return Err(format!(
            "the {} has no set-point to step (the twin-rotor and multirotor presets have)",
            s.kind().title()
        ));
    }
    let sp = match &args.axis {
        Some(a) => *setpoints.iter().find(|p| p.name == a).ok_or_else(|| {
            let names: Vec<&str> = setpoints.iter().map(|p| p.name).collect();
            format!("--axis {a}: the set-points are {}", names.join(", "))
        })?,
        None => *setpoints
            .iter()
            .find(|p| p.closed && p.steps)
            .or_else(|| setpoints.iter().find(|p| p.closed))
            .ok_or_else(|| {
                format!(
                    "no loop is closed in this scenario: close one, e.g. --set {}",
                    setpoints[0].close_with
                )
            })?,
    };
    if !sp.closed {
        return Err(format!(
            "the {} loop is open: --set {} closes it",
            sp.name, sp.close_with
        ));
    }
    let names = sim.channel_names().to_vec();
    let col = |c: &str| names.iter().position(|n| n == c);
    let (iy, ir) = match (col(sp.channel), col(sp.reference)) {
        (Some(a), Some(b)) => (a, b),
        _ => {
            return Err(format!(
                "the model has no channels {} / {}",
                sp.channel, sp.reference
            ));
        }
    };
    let steps = (s.run.duration / s.run.dt).round() as u64;
    let mut buf = vec![0.0; names.len()];
    let (mut t, mut y, mut r) = (Vec::new(), Vec::new(), Vec::new());
    sim.try_sample(&mut buf).map_err(|e| e.to_string())?;
    t.push(sim.time());
    y.push(buf[iy]);
    r.push(buf[ir]);
    for _ in 0..steps {
        sim.step().map_err(|e| format!("the run stopped: {e}"))?;
        sim.try_sample(&mut buf).map_err(|e| e.to_string())?;
        t.push(sim.time());
        y.push(buf[iy]);
        r.push(buf[ir]);
    }
    // The first change of the reference is the step; a later change (a square wave) ends it.
    let Some(k) = (1..r.len()).find(|&i| r[i] != r[0]) else {
        return Err(format!(
            "the {} set-point does not step within the run (run.duration = {} s): set {} below it",
            sp.name, s.run.duration, sp.step_keys
        ));
    };
    let end = (k + 1..r.len()).find(|&i| r[i] != r[k]).unwrap_or(r.len());
    let metrics =
        step_metrics(&t[..end], &y[..end], t[k], y[k - 1], r[k]).map_err(|e| e.to_string())?;
    if let Some(path) = &args.out {
        let mut f = std::io::BufWriter::new(
            std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?,
        );
        let w = |f: &mut std::io::BufWriter<std::fs::File>, line: String| {
            writeln!(f, "{line}").map_err(|e| format!("{}: {e}", path.display()))
        };
        w(&mut f, format!("time_s,{},{}", sp.reference, sp.channel))?;
        for i in 0..t.len() {
            w(&mut f, format!("{},{},{}", t[i], r[i], y[i]))?;
        }
        f.flush().map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let mut json = serde_json::to_value(&metrics).map_err(|e| e.to_string())?;
    json["axis"] = sp.name.into();
    json["record_end_s"] = t[end - 1].into();
    out!(
        "{}",
        serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?
    );
    Ok(())
}
