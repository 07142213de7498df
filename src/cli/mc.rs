//! `tumble mc`: a dispersion (Monte Carlo) run of a preset on all cores, or one block of it
//! (`--shard K/N`), with per-sample records streamed to a file and a summary printed; and
//! `tumble mc merge`, which checks and combines the record files of a sharded run.

use super::CliError;
use super::mc_exec::execute;
use std::path::PathBuf;
use tumble_core::dispersion::{self, DispersionError, Job, Shard};
use tumble_core::preset;

#[derive(Debug, Clone, clap::Args)]
#[command(
    args_conflicts_with_subcommands = true,
    after_help = "Distributions (in the preset's [dispersion.inputs] table or --disperse):\n  \
        { dist = \"normal\", sigma = 10 }            mean defaults to the preset's value; or sigma_rel\n  \
        { dist = \"uniform\", min = 60, max = 110 }  or half_width around mean\n  \
        { dist = \"lognormal\", sigma_ln = 0.1 }     median defaults to the preset's value\n\
        normal and lognormal take min/max to truncate them; out-of-range draws are redrawn.\n\n\
        Exit status: 0 when the run completed (failed samples are counted in the summary and \
        kept in the records), 1 when it was cancelled or a file could not be written, 2 for bad input."
)]
pub struct McArgs {
    #[command(subcommand)]
    pub command: Option<McCommand>,
    /// An embedded preset name or a path to a preset file.
    #[arg(default_value = preset::DEFAULT_PRESET)]
    pub preset: String,
    /// Number of samples (default: the preset's [dispersion] samples, else 1000).
    #[arg(long, value_name = "N")]
    pub samples: Option<u64>,
    /// Seed of the random streams, 0 ≤ S < 2^64 (default: the preset's, else 1).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Add or replace one distribution, e.g. --disperse 'initial.speed_m_s={ dist = "normal", sigma = 10 }'.
    #[arg(long, value_name = "KEY=DIST")]
    pub disperse: Vec<String>,
    /// Run block K of N (0 ≤ K < N) and write its records, for `tumble mc merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Override a preset key, e.g. --set run.stop_at_ground=true (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    #[command(flatten)]
    pub output: Output,
}

#[derive(Debug, Clone, clap::Subcommand)]
pub enum McCommand {
    /// Check that record files are the complete blocks of one run, and summarise them.
    Merge(MergeArgs),
}

#[derive(Debug, Clone, clap::Args)]
pub struct MergeArgs {
    /// The .parquet record files of every block, in any order.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    #[command(flatten)]
    pub output: Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum McFormat {
    #[default]
    Table,
    Json,
}

#[derive(Debug, Clone, clap::Args)]
pub struct Output {
    #[arg(long, value_enum, default_value = "table")]
    pub format: McFormat,
    /// Write one record per sample, in sample order, to FILE.parquet, FILE.csv or FILE.jsonl.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Draw the impact-X histogram by mode and its empirical CDF to FILE.svg or FILE.png.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// The figure's format when the --plot name does not end in .svg or .png (e.g. /dev/stdout).
    #[arg(long, value_enum, value_name = "FORMAT", requires = "plot")]
    pub plot_format: Option<super::plot::PlotFormat>,
    /// Replace a read-only --out or --plot file instead of refusing it.
    #[arg(long)]
    pub force: bool,
}

/// A dispersion problem as the command's error: bad input exits 2.
pub fn mc_error(e: DispersionError) -> CliError {
    match e {
        DispersionError::Input(e) => CliError::Input(e),
        DispersionError::Cancelled => {
            CliError::Failed("cancelled: no record file was written or replaced".into())
        }
        other => CliError::Usage(other.to_string()),
    }
}

impl From<DispersionError> for CliError {
    fn from(e: DispersionError) -> Self {
        mc_error(e)
    }
}

/// Refuses unusable outputs before any sample runs; `preset` is the file being read, if any.
pub fn check_output(output: &Output, preset: &str) -> Result<(), CliError> {
    if let Some(path) = &output.out
        && dispersion::records::Format::of(path).is_none()
    {
        return Err(CliError::Usage(format!(
            "--out {}: the records go to a .parquet, .csv or .jsonl file",
            path.display()
        )));
    }
    super::plot::Target::of(output.plot.as_deref(), output.plot_format)?;
    super::output::Outputs {
        out: output.out.as_deref(),
        plot: output.plot.as_deref(),
        force: output.force,
    }
    .check(preset)
}

pub fn run(args: McArgs) -> Result<(), CliError> {
    if let Some(McCommand::Merge(m)) = args.command {
        return super::mc_merge::run(m);
    }
    check_output(&args.output, &args.preset)?;
    let shard = match &args.shard {
        Some(text) => Shard::parse(text).map_err(mc_error)?,
        None => Shard::WHOLE,
    };
    let setup = dispersion::setup(
        &args.preset,
        &args.set,
        &args.disperse,
        args.samples,
        args.seed,
    )
    .map_err(mc_error)?;
    let job = Job {
        preset: args.preset.clone(),
        plan: setup.plan,
        samples: setup.samples,
        shard,
    };
    let done = execute(&job, args.output.out.as_deref(), args.output.force)?;
    finish(&done, &args.output)
}

/// Prints the summary and draws the plot of a finished run or merge.
pub fn finish(done: &super::mc_exec::Done, output: &Output) -> Result<(), CliError> {
    let text = match output.format {
        McFormat::Json => tumble_core::report::json(&done.summary),
        McFormat::Table => super::mc_table::table(&done.summary, &done.accumulator),
    };
    let plot = super::plot::Target::of(output.plot.as_deref(), output.plot_format)?;
    // The summary goes to stdout: `--out` holds the records.
    let summary = super::Outputs {
        out: None,
        plot: output.plot.as_deref(),
        force: output.force,
    };
    summary.emit(&text)?;
    if let Some(target) = &plot {
        super::mc_plot::save(target, &done.summary, &done.accumulator, output.force)?;
    }
    Ok(())
}
