//! The headless commands: run, sweep, map, presets, atmosphere. The contract scripts rely on
//! is `docs/cli.md`.

mod atmosphere;
mod map;
mod mc;
mod mc_exec;
mod mc_merge;
mod mc_plot;
mod mc_table;
mod plot;
mod presets;
pub mod run;
mod sweep;
mod sweep_rows;

use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;
use tumble_core::RunError;
use tumble_core::preset::InputError;

#[derive(Debug, Parser)]
#[command(
    name = "tumble",
    version,
    about = "How a rocket, a spent stage or debris falls once its engines stop",
    long_about = "Predicts the trajectory, the fall mode (oscillation about an equilibrium attitude, or \
                  tumbling end over end) and the impact point of a body falling without thrust. \
                  With no command, opens the explorer on the ariane5-frm preset."
)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Open the explorer on a preset (the default command).
    Tui(TuiArgs),
    #[command(flatten)]
    Headless(Headless),
}

/// The commands that print or write and exit; [`dispatch`] runs them.
#[derive(Debug, Subcommand)]
pub enum Headless {
    /// Run one preset and print its fall-mode summary or time series.
    Run(run::RunArgs),
    /// Sweep one input over a list or a range of values.
    Sweep(sweep::SweepArgs),
    /// Map the fall mode over a grid of two inputs.
    Map(map::MapArgs),
    /// Disperse inputs around a preset (Monte Carlo) and summarise the impact footprint.
    Mc(Box<mc::McArgs>),
    /// List the embedded presets.
    Presets,
    /// Print the air density at some altitudes.
    Atmosphere(atmosphere::AtmosphereArgs),
}

#[derive(Debug, Clone, clap::Args)]
pub struct TuiArgs {
    /// An embedded preset name or a path to a preset file.
    #[arg(default_value = tumble_core::preset::DEFAULT_PRESET)]
    pub preset: String,
    /// Draw with plain ASCII, for terminals without Unicode.
    #[arg(long)]
    pub ascii: bool,
}

impl Default for TuiArgs {
    fn default() -> Self {
        Self {
            preset: tumble_core::preset::DEFAULT_PRESET.into(),
            ascii: false,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum Format {
    #[default]
    Table,
    Json,
    Csv,
}

/// The flags of every command that runs a preset.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct Shared {
    /// Override a preset key, e.g. --set rocket.mass_kg=5000 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Write to this file instead of stdout (replaced whole, never half-written).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// Why a command failed, and so its exit code: 2 for bad input, 1 for a failed run.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error(transparent)]
    Sim(#[from] RunError),
    #[error("{0}")]
    Usage(String),
    /// Some runs of a sweep or map failed; the output still holds every row.
    #[error("{0}")]
    Failed(String),
    #[error("cannot write {path}: {reason}")]
    Write { path: String, reason: String },
}

impl CliError {
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) | CliError::Usage(_) | CliError::Sim(RunError::Input(_)) => 2,
            CliError::Sim(RunError::Solve(_)) | CliError::Failed(_) | CliError::Write { .. } => 1,
        }
    }
}

/// Runs one headless command (`main` opens the explorer itself).
pub fn dispatch(command: Headless) -> Result<(), CliError> {
    match command {
        Headless::Run(a) => run::run(a),
        Headless::Sweep(a) => sweep::run(a),
        Headless::Map(a) => map::run(a),
        Headless::Mc(a) => mc::run(*a),
        Headless::Presets => presets::list(),
        Headless::Atmosphere(a) => atmosphere::print(a),
    }
}

/// Prints `text` to stdout, or writes it to `out` whole (never a half-written file).
pub fn emit(text: &str, out: Option<&std::path::Path>) -> Result<(), CliError> {
    match out {
        None => {
            use std::io::Write;
            match std::io::stdout().lock().write_all(text.as_bytes()) {
                // A closed pipe (`| head`) is the reader's choice, not an error.
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Write {
                    path: "standard output".into(),
                    reason: e.to_string(),
                }),
                _ => Ok(()),
            }
        }
        Some(path) => {
            tumble_core::report::write_atomically(path, text).map_err(|e| CliError::Write {
                path: path.display().to_string(),
                reason: e.to_string(),
            })
        }
    }
}
