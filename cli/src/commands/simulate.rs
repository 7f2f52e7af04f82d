//! `rotorlab simulate SCENARIO`: runs a scenario (a TOML file or a preset name) headless and
//! writes every channel as CSV; `rotorlab channels SCENARIO` lists the channels with units.

use super::args::{ScenarioArgs, load_scenario};
use crate::row_writer::{RowFormat, RowSource, RowWriter};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rotorlab::models::helicopter::Simulation;
use rotorlab::scenario::{IntegratorKind, Scenario, readable};
use rotorlab::signal::{Stft, StftConfig, Window, order_lines};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Bytes the output file (or stdout) is written in: a write per 1 MiB, not per 8 KiB, so a long
/// CSV run makes a few hundred system calls rather than tens of thousands.
const SINK_BUFFER: usize = 1 << 20;

/// Steps of the run per chunk of states handed to the writer thread (at most 512 states): the
/// writer, which evaluates the channels, is never more than a few chunks behind the run, so a
/// row it refuses stops the run soon after.
const CHUNK_STEPS: usize = 512;

/// The channel list printed by `--help` (the module documentation of
/// `rotorlab::models::helicopter` has the same table).
pub const CHANNEL_HELP: &str = "\
CSV CHANNELS (header names; `rotorlab channels SCENARIO` lists them for one scenario):
  time                                   s      simulated time
  omega, omega_ref                       rad/s  main rotor speed and its reference
  azimuth                                rad    main hub angle in [0, 2π)
  torque                                 N·m    main drive torque (PID + input)
  tail_omega, tail_omega_ref, tail_torque        tail rotor (when enabled)
  bladeN_flap, bladeN_lag, bladeN_feather rad   main blade N (from 1); locked hinges show their fixed angle
  bladeN_flap_rate, ..._lag_rate, ..._feather_rate  rad/s
  tail_bladeN_flap, tail_bladeN_feather (+ _rate)   rad, rad/s
  fus_x, fus_y, fus_z                    m      fuselage CG position, world (stand: inner carriage)
  fus_roll, fus_pitch, fus_yaw           rad    Z-Y-X Euler angles
  fus_vx, fus_vy, fus_vz                 m/s    CG velocity, world axes
  fus_p, fus_q, fus_r                    rad/s  body rates, fuselage axes
  acc_cg_x, acc_cg_y, acc_cg_z           m/s²   accelerometer (a − g) at the CG, fuselage axes
  acc_pt_x, acc_pt_y, acc_pt_z           m/s²   accelerometer at fuselage.sensor_x/y/z
  hub_fx, hub_fy, hub_fz                 N      load of the main rotor on the fuselage at the hub, fuselage axes
  hub_mx, hub_my, hub_mz                 N·m    its moment about the hub center

EXAMPLES:
  rotorlab simulate seed-spinup --out run.csv
  rotorlab simulate seed-lag-cg --set rotor.blades.2.cg_radius=2.1 --duration 10 --out run.csv
  rotorlab simulate my.toml --integrator dopri5 --spectrogram acc_cg_x --png spec.png";

/// Integrator choice on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// Fixed-step Runge–Kutta 4 at --dt.
    Rk4,
    /// Adaptive Dormand–Prince 5(4), output every --dt.
    Dopri5,
}

/// Arguments of `rotorlab simulate`.
#[derive(Args, Debug)]
#[command(after_help = CHANNEL_HELP, after_long_help = CHANNEL_HELP)]
pub struct SimulateArgs {
    /// The scenario and its `--set` overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Simulated time, s (overrides run.duration).
    #[arg(long, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Step or output interval, s (overrides run.dt).
    #[arg(long, allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Integrator (overrides run.integrator).
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorArg>,
    /// Write the run here (default: standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output format: `csv` (one row per sample, a header of channel names) or `npy` (NumPy's
    /// binary format, one float64 field per channel: `numpy.load(FILE)["pitch"]`; needs --out).
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Write every N-th step only (>= 1).
    #[arg(long, default_value_t = 1)]
    pub every: usize,
    /// After the run, compute the spectrogram of this channel (needs --png).
    #[arg(long, value_name = "CHANNEL", requires = "png")]
    pub spectrogram: Option<String>,
    /// Write the spectrogram image here (needs --spectrogram).
    #[arg(long, requires = "spectrogram")]
    pub png: Option<PathBuf>,
    /// Spectrogram window length, samples.
    #[arg(long, default_value_t = 1024)]
    pub window_length: usize,
}

/// The output formats of `rotorlab simulate`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Comma-separated text, shortest round-trip decimals.
    Csv,
    /// NumPy's .npy: a structured array, a little-endian float64 field per channel.
    Npy,
}

/// Applies `--set`, `--duration`, `--dt` and `--integrator`, then validates.
fn configure(args: &SimulateArgs) -> Result<Scenario, String> {
    let mut s = args.scenario.load_unvalidated()?;
    if let Some(d) = args.duration {
        s.run.duration = d;
    }
    if let Some(dt) = args.dt {
        s.run.dt = dt;
    }
    if let Some(i) = args.integrator {
        s.run.integrator = match i {
            IntegratorArg::Rk4 => IntegratorKind::Rk4,
            IntegratorArg::Dopri5 => IntegratorKind::Dopri5,
        };
    }
    s.validate().map_err(|e| e.to_string())?;
    if args.every == 0 {
        return Err("--every = 0 is outside the allowed range [1, inf)".into());
    }
    let rows = output_rows(&s, args.every);
    if rows > MAX_OUTPUT_ROWS {
        let every = (s.run.duration / s.run.dt / MAX_OUTPUT_ROWS as f64).ceil();
        return Err(format!(
            "the run would write {} CSV rows ({} s every {} s), more than the {} allowed: \
             use --every {every} or more, or a shorter --duration",
            readable(rows as f64),
            readable(s.run.duration),
            readable(s.run.dt * args.every as f64),
            readable(MAX_OUTPUT_ROWS as f64),
        ));
    }
    Ok(s)
}

/// The most CSV rows `rotorlab simulate` writes (about 1.5 GB with 40 channels), checked
/// before the run starts.
pub const MAX_OUTPUT_ROWS: u64 = 2_000_000;

/// CSV rows of a run written every `every` steps (the initial row included).
fn output_rows(s: &Scenario, every: usize) -> u64 {
    let steps = (s.run.duration / s.run.dt).round();
    (steps / every as f64).floor() as u64 + 1
}

/// Runs `rotorlab simulate`.
pub fn run(args: &SimulateArgs) -> Result<(), String> {
    let scenario = configure(args)?;
    let mut sim = Simulation::new(&scenario).map_err(|e| e.to_string())?;
    let names: Vec<String> = sim.channel_names().to_vec();
    let spectrogram_index = match &args.spectrogram {
        Some(ch) => Some(names.iter().position(|n| n == ch).ok_or_else(|| {
            format!(
                "--spectrogram {ch}: no such channel; the channels are: {}",
                names.join(", ")
            )
        })?),
        None => None,
    };
    if let Some(png) = &args.png {
        check_writable_dir(png, "--png")?;
    }
    let npy = args.format == Format::Npy;
    if npy && args.out.is_none() {
        return Err("--format npy writes a binary file: give it one with --out FILE.npy".into());
    }
    let rows = output_rows(&scenario, args.every);
    let npy_header = if npy {
        Some(crate::npy::header(&names, rows)?)
    } else {
        None
    };
    let sink: Box<dyn Write + Send> = match &args.out {
        Some(p) => Box::new(BufWriter::with_capacity(
            SINK_BUFFER,
            File::create(p).map_err(|e| format!("{}: {e}", p.display()))?,
        )),
        None => Box::new(BufWriter::with_capacity(SINK_BUFFER, std::io::stdout())),
    };
    // CSV: the header through the csv crate (it quotes a name that needs it); the rows, finite
    // numbers only, are made from the run's states on a writer thread (a copy of the run set to
    // each state evaluates the channels; shortest round-trip decimals into one reused line, no
    // allocation per value or per row) while the run goes on. NPY: the header, then each row's
    // raw float64 bytes, the same way.
    let sink = match &npy_header {
        Some(h) => {
            let mut sink = sink;
            sink.write_all(h).map_err(io_error)?;
            sink
        }
        None => {
            let mut header = csv::Writer::from_writer(sink);
            header.write_record(&names).map_err(csv_error)?;
            header.into_inner().map_err(|e| io_error(e.into_error()))?
        }
    };
    let format = if npy { RowFormat::Npy } else { RowFormat::Csv };
    let sampler = Sampler {
        sim: sim.clone(),
        names: names.clone(),
        spectrogram: spectrogram_index,
        collected: Vec::new(),
        speeds: Vec::new(),
    };
    let per_chunk = CHUNK_STEPS / args.every.max(1);
    let mut rows_out = RowWriter::start(sink, sampler, format, io_error, per_chunk);
    // About 19 characters a value (shortest round-trip decimals and a comma), or 8 bytes.
    let per_value = if npy { 8.0 } else { 19.0 };
    let estimate_mb = rows as f64 * names.len() as f64 * per_value / 1e6;
    if estimate_mb > 100.0 {
        eprintln!(
            "writing {rows} rows × {} channels, about {estimate_mb:.0} MB of {}",
            names.len(),
            if npy { "NPY" } else { "CSV" }
        );
    }

    let steps = (scenario.run.duration / scenario.run.dt).round() as u64;
    let bar = ProgressBar::with_draw_target(Some(steps), ProgressDrawTarget::hidden());
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {percent:>3}% t = {msg} s, eta {eta}")
    {
        bar.set_style(style);
    }
    let started = Instant::now();
    let mut shown = false;
    let mut record = Vec::with_capacity(1 + sim.state().len());
    let mut record_state = |sim: &Simulation, out: &mut RowWriter<Sampler>| {
        record.clear();
        record.push(sim.time());
        record.extend_from_slice(sim.state());
        out.push(&record)
    };
    // A writer that has stopped (a refused row, a write error) ends the run: finish() says why.
    let mut writing = record_state(&sim, &mut rows_out).is_ok();
    let mut failure = None;
    let interrupt = crate::interrupt::Interrupt::install();
    for k in 1..=steps {
        if !writing {
            break;
        }
        if interrupt.requested() {
            let output = match &args.out {
                Some(p) => p.display().to_string(),
                None => "the output".to_string(),
            };
            failure = Some(format!(
                "{} at t = {:.4} s: {output} holds the whole rows up to there",
                crate::interrupt::INTERRUPTED,
                sim.time()
            ));
            break;
        }
        if let Err(e) = sim.step() {
            failure = Some(with_cause(
                &sim,
                format!(
                    "the simulation stopped at t = {:.4} s (the CSV holds the run up to there): {e}",
                    sim.time()
                ),
            ));
            break;
        }
        if k % args.every as u64 == 0 {
            writing = record_state(&sim, &mut rows_out).is_ok();
        }
        if k % 200 == 0 {
            if !shown && started.elapsed() > Duration::from_secs(1) {
                bar.set_draw_target(ProgressDrawTarget::stderr());
                shown = true;
            }
            bar.set_position(k);
            bar.set_message(format!("{:.1}", sim.time()));
        }
    }
    bar.finish_and_clear();
    let done = rows_out.finish()?;
    let written = done.rows;
    if let Some(e) = done.refused {
        // The refused row comes before any stop of the run: the rows were recorded before it.
        failure = Some(if written == 0 {
            e
        } else {
            with_cause(&done.source.sim, format!("the simulation stopped: {e}"))
        });
    }
    let Sampler {
        collected, speeds, ..
    } = done.source;
    if let (true, Some(path)) = (npy && written != rows, &args.out) {
        // The run stopped early: the header's row count says how many rows it holds.
        let mut file = File::options()
            .write(true)
            .open(path)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        crate::npy::fix_count(&mut file, &names, rows, written)?;
    }
    if let Some(message) = failure {
        return Err(message);
    }
    let wall = started.elapsed().as_secs_f64();
    eprintln!(
        "simulated {:.3} s in {steps} steps of {} s ({:?}) in {wall:.2} s wall ({:.2} µs per step){}",
        sim.time(),
        scenario.run.dt,
        scenario.run.integrator,
        wall * 1e6 / steps.max(1) as f64,
        args.out
            .as_ref()
            .map(|p| format!("; wrote {}", p.display()))
            .unwrap_or_default()
    );
    if let (Some(channel), Some(png)) = (&args.spectrogram, &args.png) {
        let fs = args.every as f64 * scenario.run.dt;
        spectrogram_png(
            channel,
            &collected,
            &speeds,
            1.0 / fs,
            args.window_length,
            scenario.helicopter().map_or(0, |h| h.rotor.blade_count),
            png,
        )?;
    }
    Ok(())
}

/// The channels of each recorded state ([time, state]), evaluated on the writer thread by a
/// copy of the run set to that state: the same evaluation the run would make there.
struct Sampler {
    /// The copy of the run, set to each state in turn.
    sim: Simulation,
    names: Vec<String>,
    /// The channel `--spectrogram` keeps, with the rotor speed beside it.
    spectrogram: Option<usize>,
    collected: Vec<f64>,
    speeds: Vec<f64>,
}

impl RowSource for Sampler {
    fn record_len(&self) -> usize {
        1 + self.sim.state().len()
    }

    fn row_len(&self) -> usize {
        self.names.len()
    }

    /// A row is written whole and finite, or not at all.
    fn row(&mut self, record: &[f64], row: &mut [f64]) -> Result<(), String> {
        let (t, x) = (record[0], &record[1..]);
        self.sim.set_state(t, x).map_err(|e| e.to_string())?;
        let time = self.sim.time();
        self.sim
            .try_sample(row)
            .map_err(|e| format!("the channels cannot be evaluated at t = {time:.4} s: {e}"))?;
        if let Some(i) = row.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "channel `{}` is {} at t = {time:.4} s: the run has left its physical \
                 meaning; the CSV ends at the row before",
                self.names[i], row[i]
            ));
        }
        if let Some(i) = self.spectrogram {
            self.collected.push(row[i]);
            self.speeds.push(row[1]);
        }
        Ok(())
    }
}

/// `message` about a stopped run, with the step-size cause when the step explains it.
fn with_cause(sim: &Simulation, message: String) -> String {
    rotorlab::analysis::stop_message(sim, &message)
}

/// A CSV error in words; a closed pipe (`| head`) is [`crate::output::STDOUT_CLOSED`], which
/// ends the command quietly.
/// A write error in words; a closed pipe is [`crate::output::STDOUT_CLOSED`].
fn io_error(e: std::io::Error) -> String {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        crate::output::STDOUT_CLOSED.to_owned()
    } else {
        format!("writing the CSV: {e}")
    }
}

fn csv_error(e: csv::Error) -> String {
    match e.kind() {
        csv::ErrorKind::Io(io) if io.kind() == std::io::ErrorKind::BrokenPipe => {
            crate::output::STDOUT_CLOSED.to_owned()
        }
        _ => format!("writing the CSV: {e}"),
    }
}

/// Checks, before the run, that the folder of `path` exists (named after the flag `flag`).
fn check_writable_dir(path: &Path, flag: &str) -> Result<(), String> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(format!(
            "{flag} {}: the folder {} does not exist",
            path.display(),
            dir.display()
        ));
    }
    Ok(())
}

/// The spectrogram of `signal` (Hann window, 95 % overlap) with the 1/rev and N/rev order lines.
fn spectrogram_png(
    channel: &str,
    signal: &[f64],
    speeds: &[f64],
    sample_rate: f64,
    length: usize,
    blades: usize,
    png: &Path,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("--spectrogram {channel}: {e}");
    let window = Window::parse("hann").map_err(|e| err(&e))?;
    let config = StftConfig::new(window, length.min(signal.len()), sample_rate)
        .with_overlap(0.95)
        .map_err(|e| err(&e))?;
    let mut stft = Stft::new(config).map_err(|e| err(&e))?;
    let spec = stft.spectrogram(signal, 0.0).map_err(|e| err(&e))?;
    let means = stft.frame_means(speeds).map_err(|e| err(&e))?;
    let orders = order_lines(spec.times(), &means, &[1.0, blades as f64]).map_err(|e| err(&e))?;
    super::spectrogram::render_png(&spec, &orders, png).map_err(|e| err(&e))?;
    eprintln!("wrote the spectrogram of {channel} to {}", png.display());
    Ok(())
}

/// Runs `rotorlab channels SCENARIO`: one line per channel, name and unit.
pub fn run_channels(scenario: &str) -> Result<(), String> {
    let s = load_scenario(scenario)?;
    let sim = Simulation::new(&s).map_err(|e| e.to_string())?;
    for (n, u) in sim.channel_names().iter().zip(sim.channel_units()) {
        out!("{n},{u}");
    }
    Ok(())
}
