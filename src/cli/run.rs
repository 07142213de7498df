//! `tumble run`: one run, printed as a summary table, a JSON object or the CSV time series.

use super::{CliError, Format, Shared};
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use tumble_core::preset;
use tumble_core::report;

#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    /// An embedded preset name or a path to a preset file.
    #[arg(default_value = preset::DEFAULT_PRESET)]
    pub preset: String,
    #[command(flatten)]
    pub shared: Shared,
    /// Also draw the trajectory, α(t) and V(t) to FILE.svg or FILE.png.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// The figure's format when the --plot name does not end in .svg or .png (e.g. /dev/stdout).
    #[arg(long, value_enum, value_name = "FORMAT", requires = "plot")]
    pub plot_format: Option<super::plot::PlotFormat>,
}

/// Loads a preset and applies `--set` overrides: shared by every command that runs one.
pub fn load_inputs(name: &str, set: &[String]) -> Result<tumble_core::model::Inputs, CliError> {
    let mut inputs = preset::load(name)?;
    preset::apply_overrides(&mut inputs, set)?;
    Ok(inputs)
}

pub fn run(args: RunArgs) -> Result<(), CliError> {
    let inputs = load_inputs(&args.preset, &args.shared.set)?;
    let plot = super::plot::Target::of(args.plot.as_deref(), args.plot_format)?;
    let outputs = args.shared.outputs(args.plot.as_deref());
    outputs.check(&args.preset)?;
    let result = tumble_core::run(&inputs, &AtomicBool::new(false)).map_err(|e| match e {
        tumble_core::RunError::Solve(_) => CliError::Failed(report::run_failure(&e, &inputs)),
        input => input.into(),
    })?;
    let text = match args.shared.format {
        Format::Table => report::summary_table(&inputs, &result.summary),
        Format::Json => report::json(&result.summary),
        Format::Csv => report::time_series_csv(&result.samples),
    };
    outputs.emit(&text)?;
    match &plot {
        Some(target) => super::plot::save(
            target,
            &super::plot::Curves::single(&inputs, &result),
            outputs.force,
        ),
        None => Ok(()),
    }
}
