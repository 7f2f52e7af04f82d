//! `rotorlab`: run RotorLab scenarios headless.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod npy;
#[macro_use]
mod output;
mod commands;
mod interrupt;
mod row_writer;

/// RotorLab: rotorcraft dynamics from the command line.
#[derive(Parser)]
#[command(name = "rotorlab", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Lists the built-in presets.
    Presets,
    /// Prints a model's parameter table: every key with its unit, allowed range and meaning.
    Params {
        /// The model's section name: `helicopter` or `twin_rotor`.
        model: String,
        /// Print JSON rows instead of Markdown tables.
        #[arg(long)]
        json: bool,
    },
    /// Spectrogram (STFT), order lines and order tracking of one channel of a run CSV.
    Spectrogram(commands::spectrogram::SpectrogramArgs),
    /// Prints a built-in preset's TOML.
    /// The output starts with `extends = "PRESET"`, so saved to a file it is a scenario file
    /// that builds on the preset; `--full` prints every key instead (a complete scenario).
    Show {
        /// Preset name (see `rotorlab presets`).
        preset: String,
        /// Print the complete scenario, every key with its value (no comments, no `extends`).
        #[arg(long)]
        full: bool,
    },
    /// Runs a scenario (file or preset) and writes its channels as CSV.
    Simulate(commands::simulate::SimulateArgs),
    /// Lists the CSV channels of a scenario (file or preset) with their units.
    Channels {
        /// Scenario: a TOML file or a preset name.
        scenario: String,
    },
    /// Linearizes a scenario about an operating point: A, B, C, D as JSON, CSV or MATLAB (.m).
    Linearize(commands::linearize::LinearizeArgs),
    /// Eigenvalues of a scenario with frequency, per-rev, damping ratio and mode label.
    Modes(commands::modes::ModesArgs),
    /// Root locus over a scenario parameter, branches tracked.
    Locus(commands::locus::LocusArgs),
    /// Floquet analysis over one rotor revolution (periodic systems).
    Floquet(commands::floquet::FloquetArgs),
    /// Campbell (fan) data: modal frequencies against rotor speed, both frames.
    Campbell(commands::campbell::CampbellArgs),
    /// Least-stable real part against rotor speed (ground resonance).
    Stability(commands::stability::StabilityArgs),
    /// Step response of a closed loop (e.g. the twin-rotor pitch loop): metrics as JSON, CSV with --out.
    Step(commands::step::StepArgs),
    /// Collective and cyclic for a target rotor thrust with the tip-path plane square to the shaft, as JSON.
    Trim(commands::trim::TrimArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Presets => commands::presets::run(),
        Command::Params { model, json } => commands::params::run(&model, json),
        Command::Spectrogram(args) => commands::spectrogram::run(&args),
        Command::Show { preset, full } => commands::show::run(&preset, full),
        Command::Simulate(args) => commands::simulate::run(&args),
        Command::Channels { scenario } => commands::simulate::run_channels(&scenario),
        Command::Linearize(args) => commands::linearize::run(&args),
        Command::Modes(args) => commands::modes::run(&args),
        Command::Locus(args) => commands::locus::run(&args),
        Command::Floquet(args) => commands::floquet::run(&args),
        Command::Campbell(args) => commands::campbell::run(&args),
        Command::Stability(args) => commands::stability::run(&args),
        Command::Step(args) => commands::step::run(&args),
        Command::Trim(args) => commands::trim::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader of our output went away (`| head`): nothing more to say.
        Err(message) if message == output::STDOUT_CLOSED => ExitCode::SUCCESS,
        Err(message) if message.starts_with(interrupt::INTERRUPTED) => {
            eprintln!("{message}");
            ExitCode::from(130)
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
