//! The headless commands: run, sweep, map, presets, atmosphere, and the shell completions and
//! manual page. The contract scripts rely on is `docs/cli.md`.

mod atmosphere;
mod completions;
pub mod interrupt;
mod map;
mod mc;
mod mc_exec;
mod mc_merge;
mod mc_plot;
mod mc_table;
mod output;
mod plot;
mod presets;
pub mod run;
mod sweep;
mod sweep_rows;
mod work;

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
    /// Draw the explorer with plain ASCII, for terminals without Unicode (chosen by itself
    /// when the locale is not UTF-8 or TERM is vt100, linux or dumb).
    #[arg(long)]
    pub ascii: bool,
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
    Sweep(Box<sweep::SweepArgs>),
    /// Map the fall mode over a grid of two inputs.
    Map(Box<map::MapArgs>),
    /// Disperse inputs around a preset (Monte Carlo) and summarise the impact footprint.
    Mc(Box<mc::McArgs>),
    /// List the embedded presets.
    Presets,
    /// Print the air density at some altitudes.
    Atmosphere(atmosphere::AtmosphereArgs),
    /// Print a completion script for a shell (bash, zsh, fish, elvish, powershell).
    Completions(completions::CompletionsArgs),
    /// Print the manual page, in roff (e.g. tumble man | man -l -).
    Man(completions::ManArgs),
}

#[derive(Debug, Clone, clap::Args)]
pub struct TuiArgs {
    /// An embedded preset name or a path to a preset file.
    #[arg(default_value = tumble_core::preset::DEFAULT_PRESET)]
    pub preset: String,
    /// Draw with plain ASCII, for terminals without Unicode (chosen by itself when the
    /// locale is not UTF-8 or TERM is vt100, linux or dumb).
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
    /// Write to this file instead of stdout (replaced whole, never half-written; a symlink is
    /// followed, a device or FIFO written directly).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Replace a read-only --out or --plot file instead of refusing it.
    #[arg(long)]
    pub force: bool,
    /// Start a sweep or map even when its work, estimated before any run, is above about ten
    /// minutes of one core (run ignores it).
    #[arg(long)]
    pub yes: bool,
}

impl Shared {
    /// The files this command writes: `--out`, and `plot` when the command draws one.
    pub fn outputs<'a>(&'a self, plot: Option<&'a std::path::Path>) -> Outputs<'a> {
        Outputs {
            out: self.out.as_deref(),
            plot,
            force: self.force,
        }
    }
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
    #[error("cannot write {0}{hint}", hint = force_hint(.0))]
    File(tumble_core::report::WriteError),
}

impl CliError {
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) | CliError::Usage(_) | CliError::Sim(RunError::Input(_)) => 2,
            CliError::File(e) if e.is_refusal() => 2,
            CliError::Sim(RunError::Solve(_)) | CliError::Failed(_) | CliError::File(_) => 1,
        }
    }
}

/// Runs one headless command (`main` opens the explorer itself).
pub fn dispatch(command: Headless) -> Result<(), CliError> {
    match command {
        Headless::Run(a) => run::run(a),
        Headless::Sweep(a) => sweep::run(*a),
        Headless::Map(a) => map::run(*a),
        Headless::Mc(a) => mc::run(*a),
        Headless::Presets => presets::list(),
        Headless::Atmosphere(a) => atmosphere::print(a),
        Headless::Completions(a) => completions::completions(a),
        Headless::Man(a) => completions::man(a),
    }
}

fn force_hint(e: &tumble_core::report::WriteError) -> &'static str {
    match e {
        tumble_core::report::WriteError::ReadOnly { .. }
        | tumble_core::report::WriteError::NotWritable { .. } => " (--force replaces it)",
        _ => "",
    }
}

pub use output::{Outputs, emit, emit_bytes};
