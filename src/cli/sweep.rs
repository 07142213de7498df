//! `tumble sweep`: one input over a list or a range of values, for one or more roots and
//! formulations, on all cores; printed as a table, JSON or CSV in the order of the values.

use super::{CliError, Format, Shared, plot, sweep_rows};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use tumble_core::model::{ModelKind, Root};
use tumble_core::preset;
use tumble_core::sim::Keep;
use tumble_core::sweep::{self, Control, SweepError};

/// Most points of one curve of a sweep's figure: more than the pixels across it.
const PLOT_POINTS: usize = 2000;

#[derive(Debug, Clone, clap::Args)]
#[command(
    after_help = "Exit status: 0 when every run succeeded, 1 when some run failed (the \
                        output still has every row, failed ones with their error), 2 for bad input."
)]
pub struct SweepArgs {
    /// An embedded preset name or a path to a preset file.
    #[arg(default_value = preset::DEFAULT_PRESET)]
    pub preset: String,
    /// The numeric preset key to sweep, e.g. initial.alpha_deg.
    #[arg(long, value_name = "KEY")]
    pub param: String,
    /// The values, comma-separated, e.g. --values 5,45,85.
    #[arg(
        long,
        value_name = "V1,V2,...",
        allow_hyphen_values = true,
        required_unless_present = "range",
        conflicts_with = "range"
    )]
    pub values: Option<String>,
    /// START:STOP:STEP, STOP included, e.g. --range 0:90:5.
    #[arg(long, value_name = "START:STOP:STEP", allow_hyphen_values = true)]
    pub range: Option<String>,
    /// The roots of α‴ to run each value with (default: the preset's).
    #[arg(long, value_name = "plus,minus")]
    pub roots: Option<String>,
    /// The formulations to run each value with (default: the preset's).
    #[arg(long, value_name = "reduced,direct,planar")]
    pub models: Option<String>,
    #[command(flatten)]
    pub shared: Shared,
    /// Also draw trajectories, α(t) and V(t) of every run to FILE.svg or FILE.png.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// The figure's format when the --plot name does not end in .svg or .png (e.g. /dev/stdout).
    #[arg(long, value_enum, value_name = "FORMAT", requires = "plot")]
    pub plot_format: Option<super::plot::PlotFormat>,
}

/// A sweep's problem as one line naming the flag.
pub fn sweep_error(flag: &str, e: SweepError) -> CliError {
    match e {
        SweepError::Input(e) => CliError::Input(e),
        other => CliError::Usage(format!("{flag} {other}")),
    }
}

/// A comma-separated list of serde names (`plus,minus`, `reduced,direct`).
pub(super) fn names<T: serde::de::DeserializeOwned>(
    flag: &str,
    text: Option<&str>,
    allowed: &str,
) -> Result<Vec<T>, CliError> {
    let Some(text) = text else {
        return Ok(Vec::new());
    };
    text.split(',')
        .map(|s| {
            serde_json::from_value(serde_json::Value::String(s.trim().into())).map_err(|_| {
                CliError::Usage(format!(
                    "{flag} {}: `{}` must be one of {allowed}",
                    tumble_core::report::quote(text),
                    tumble_core::report::quote(s.trim())
                ))
            })
        })
        .collect()
}

/// A progress bar on stderr when it is a terminal; hidden otherwise (scripts, pipes).
pub fn progress(total: usize) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total as u64);
    if let Ok(style) = ProgressStyle::with_template(
        "{bar:40} {human_pos}/{human_len} runs, {elapsed} so far, {eta} left",
    ) {
        bar.set_style(style);
    }
    bar
}

pub fn run(args: SweepArgs) -> Result<(), CliError> {
    let base = super::run::load_inputs(&args.preset, &args.shared.set)?;
    let field = sweep::numeric_field(&args.param).map_err(|e| sweep_error("--param", e))?;
    let values = match (&args.values, &args.range) {
        (Some(text), _) => sweep::parse_list(text).map_err(|e| sweep_error("--values", e))?,
        (None, Some(text)) => sweep::parse_range(text).map_err(|e| sweep_error("--range", e))?,
        (None, None) => unreachable!("clap requires --values or --range"),
    };
    let roots: Vec<Root> = names("--roots", args.roots.as_deref(), "plus, minus")?;
    let models: Vec<ModelKind> = names(
        "--models",
        args.models.as_deref(),
        &ModelKind::NAMES.join(", "),
    )?;
    let plot = plot::Target::of(args.plot.as_deref(), args.plot_format)?;
    let outputs = args.shared.outputs(args.plot.as_deref());
    outputs.check(&args.preset)?;
    let cases = sweep::cases(&base, field.key, &values, &models, &roots)
        .map_err(|e| sweep_error("--param", e))?;
    if args.plot.is_some() && cases.len() > plot::MAX_CURVES {
        return Err(CliError::Usage(format!(
            "--plot: a figure overlays at most {} runs; this sweep has {}",
            plot::MAX_CURVES,
            cases.len()
        )));
    }
    let jobs: Vec<_> = cases.iter().map(|c| c.inputs.clone()).collect();
    let what = match (&args.values, &args.range) {
        (Some(text), _) => format!("--values {}", tumble_core::report::quote(text)),
        (None, Some(text)) => format!("--range {}", tumble_core::report::quote(text)),
        (None, None) => String::new(),
    };
    super::work::check(&what, &jobs, args.shared.yes)?;
    let bar = progress(jobs.len());
    let control = Control {
        cancel: &AtomicBool::new(false),
        on_done: &|_| bar.inc(1),
    };
    // A figure's worth of each curve, thinned while the run records: memory does not grow
    // with the output grid.
    let points = match args.plot {
        Some(_) => Keep::AtMost(PLOT_POINTS),
        None => Keep::Events,
    };
    let results = sweep::run_all(&jobs, &control, points, |run| (run.summary, run.samples))
        .map_err(|_| CliError::Usage("the sweep was cancelled".into()))?;
    bar.finish_and_clear();

    let rows = sweep_rows::Rows::new(field, &base, &cases, results);
    let text = match args.shared.format {
        Format::Table => rows.table(),
        Format::Json => rows.json(),
        Format::Csv => rows.csv(),
    };
    outputs.emit(&text)?;
    if let Some(target) = &plot {
        plot::save(target, &rows.figure(), outputs.force)?;
    }
    rows.failure()
}
