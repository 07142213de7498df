//! `tumble map`: the fall mode over a grid of two inputs, as a character map with the
//! pendulum picture's predicted boundary drawn in, or the grid as JSON or CSV.

use super::sweep::{progress, sweep_error};
use super::{CliError, Format, Shared, plot};
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use tumble_core::model::{Inputs, ModelKind};
use tumble_core::preset::fields::format_number;
use tumble_core::preset::{self, Field};
use tumble_core::report::json;
use tumble_core::report::map::{JsonGrid, predicted};
use tumble_core::sim::mode::ModeKind;
use tumble_core::sweep::map::{self, Cell, Grid};
use tumble_core::sweep::{self, Control};

#[derive(Debug, Clone, clap::Args)]
#[command(
    after_help = "VALUES is a list V1,V2,... or a range START:STOP:STEP (STOP included); \
                        the grid is sorted. Exit status: 0 when every run succeeded, 1 when some \
                        run failed (its cell shows x), 2 for bad input."
)]
pub struct MapArgs {
    /// An embedded preset name or a path to a preset file.
    #[arg(default_value = preset::DEFAULT_PRESET)]
    pub preset: String,
    /// The numeric key along the horizontal axis, e.g. initial.alpha_deg.
    #[arg(long, value_name = "KEY")]
    pub x: String,
    /// Its values.
    #[arg(long, value_name = "VALUES", allow_hyphen_values = true)]
    pub xs: String,
    /// The numeric key along the vertical axis, e.g. initial.alpha_rate_deg_s.
    #[arg(long, value_name = "KEY")]
    pub y: String,
    /// Its values.
    #[arg(long, value_name = "VALUES", allow_hyphen_values = true)]
    pub ys: String,
    /// One map for each of these formulations (default: the preset's alone).
    #[arg(long, value_name = "reduced,direct,planar")]
    pub models: Option<String>,
    #[command(flatten)]
    pub shared: Shared,
    /// Also draw the map to FILE.svg or FILE.png (one model only).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// The figure's format when the --plot name does not end in .svg or .png (e.g. /dev/stdout).
    #[arg(long, value_enum, value_name = "FORMAT", requires = "plot")]
    pub plot_format: Option<super::plot::PlotFormat>,
}

fn axis(
    flag: &str,
    key: &str,
    values_flag: &str,
    text: &str,
) -> Result<(&'static Field, Vec<f64>), CliError> {
    let field = sweep::numeric_field(key).map_err(|e| sweep_error(flag, e))?;
    let values = map::axis_values(text).map_err(|e| sweep_error(values_flag, e))?;
    Ok((field, values))
}

pub fn run(args: MapArgs) -> Result<(), CliError> {
    let base = super::run::load_inputs(&args.preset, &args.shared.set)?;
    let (xf, xs) = axis("--x", &args.x, "--xs", &args.xs)?;
    let (yf, ys) = axis("--y", &args.y, "--ys", &args.ys)?;
    if xf.key == yf.key {
        return Err(CliError::Usage(format!(
            "--y {}: the same key as --x; a map needs two different inputs",
            yf.key
        )));
    }
    let models: Vec<ModelKind> = super::sweep::names(
        "--models",
        args.models.as_deref(),
        &ModelKind::NAMES.join(", "),
    )?;
    let plot = plot::Target::of(args.plot.as_deref(), args.plot_format)?;
    if let Some(path) = &args.plot {
        if models.len() > 1 {
            return Err(CliError::Usage(format!(
                "--plot {}: a figure holds one map; give one model to --models",
                path.display()
            )));
        }
    }
    let outputs = args.shared.outputs(args.plot.as_deref());
    outputs.check(&args.preset)?;
    // Each model's base, validated like `--set run.model=...` (wind and damping refusals).
    let bases: Vec<Inputs> = if models.is_empty() {
        vec![base]
    } else {
        models
            .iter()
            .map(|&m| {
                let mut b = base.clone();
                b.run.model = m;
                preset::validate(&b).map_err(CliError::Input)?;
                Ok(b)
            })
            .collect::<Result<_, CliError>>()?
    };
    if bases.len() * xs.len() * ys.len() <= sweep::MAX_RUNS {
        let mut jobs = Vec::new();
        for b in &bases {
            jobs.extend(
                map::cell_inputs(b, (xf.key, &xs), (yf.key, &ys))
                    .map_err(|e| sweep_error("--xs/--ys", e))?,
            );
        }
        super::work::check("--xs/--ys", &jobs, args.shared.yes)?;
    }
    let bar = progress(bases.len() * xs.len() * ys.len());
    let control = Control {
        cancel: &AtomicBool::new(false),
        on_done: &|_| bar.inc(1),
    };
    let mut grids = Vec::new();
    for b in &bases {
        let grid = map::map(b, (xf.key, &xs), (yf.key, &ys), &control)
            .map_err(|e| sweep_error("--xs/--ys", e))?
            .map_err(|_| CliError::Usage("the map was cancelled".into()))?;
        grids.push(grid);
    }
    bar.finish_and_clear();
    let several = args.models.is_some();
    let text = match (args.shared.format, several) {
        (Format::Table, _) => bases
            .iter()
            .zip(&grids)
            .map(|(b, g)| character_map(b, (xf, yf), g))
            .collect::<Vec<_>>()
            .join("\n"),
        (Format::Json, false) => json(&JsonGrid::new(&grids[0])),
        (Format::Json, true) => json(
            &bases
                .iter()
                .zip(&grids)
                .map(|(b, g)| JsonModelGrid {
                    model: b.run.model,
                    map: JsonGrid::new(g),
                })
                .collect::<Vec<_>>(),
        ),
        (Format::Csv, false) => csv(&grids[0]),
        (Format::Csv, true) => {
            let mut out = String::new();
            for (k, (b, g)) in bases.iter().zip(&grids).enumerate() {
                for (n, line) in csv(g).lines().enumerate() {
                    if n == 0 && k > 0 {
                        continue;
                    }
                    let model = if n == 0 { "model" } else { b.run.model.name() };
                    let _ = writeln!(out, "{model},{line}");
                }
            }
            out
        }
    };
    outputs.emit(&text)?;
    let base = &bases[0];
    let grid = &grids[0];
    if let Some(target) = &plot {
        let desc = |f: &Field| format!("{} ({}, {})", f.label, f.key, f.unit);
        plot::save(
            target,
            &plot::ModeMap {
                title: format!("{}: fall mode", base.name),
                x_desc: desc(xf),
                y_desc: desc(yf),
                grid,
            },
            outputs.force,
        )?;
    }
    let cells = || grids.iter().flat_map(|g| g.cells.iter());
    let failed = cells().filter(|c| c.mode.is_err()).count();
    let total = cells().count();
    match cells().find_map(|c| c.mode.as_ref().err().map(|e| (c, e))) {
        None => Ok(()),
        Some((c, e)) => {
            // The cell's inputs, to name those that set extreme scales.
            let inputs = sweep::with_value(base, &grid.x_key, c.x)
                .and_then(|i| sweep::with_value(&i, &grid.y_key, c.y))
                .unwrap_or_else(|_| base.clone());
            Err(CliError::Failed(format!(
                "{failed} of {total} runs failed; the first, {} = {}, {} = {}: {}",
                grid.x_key,
                format_number(c.x),
                grid.y_key,
                format_number(c.y),
                tumble_core::report::run_failure(e, &inputs)
            )))
        }
    }
}

/// One model's map, when `--models` asks for several.
#[derive(Serialize)]
struct JsonModelGrid<'a> {
    model: ModelKind,
    map: JsonGrid<'a>,
}

fn symbol(cell: &Cell) -> char {
    match &cell.mode {
        Err(_) => 'x',
        Ok(m) => match m.kind {
            ModeKind::Oscillatory => 'o',
            ModeKind::FullRevolution => '#',
            ModeKind::FrmToOm => '>',
            ModeKind::OmToFrm => '<',
            ModeKind::Undetermined => '?',
        },
    }
}

/// One character per cell, highest y on top; `|` and `-` between two cells mark where the
/// pendulum picture's prediction changes, i.e. its boundary.
fn character_map(base: &Inputs, (xf, yf): (&Field, &Field), g: &Grid) -> String {
    let (nx, ny) = (g.xs.len(), g.ys.len());
    let labels: Vec<String> = g.ys.iter().map(|&y| format_number(y)).collect();
    let w = labels.iter().map(String::len).max().unwrap_or(0);
    let mut out = format!(
        "{}: fall mode over {} ({}) × {} ({}); model {}{}\n\
         o OM   # FRM   > FRM->OM   < OM->FRM   ? undetermined   x run failed\n\
         | and - : the boundary a pendulum in 2α predicts from the initial state\n\n{} ({})\n",
        base.name,
        xf.label,
        xf.key,
        yf.label,
        yf.key,
        base.run.model.name(),
        if base.run.model.has_root() {
            format!(", root {}", tumble_core::report::name(&base.run.root))
        } else {
            String::new()
        },
        yf.key,
        yf.unit,
    );
    let predicted = |i: usize, j: usize| g.cell(i, j).predicted_tumbling;
    for j in (0..ny).rev() {
        let mut line = format!("{:>w$} ", labels[j]);
        for i in 0..nx {
            line.push(if i > 0 && predicted(i - 1, j) != predicted(i, j) {
                '|'
            } else {
                ' '
            });
            line.push(symbol(g.cell(i, j)));
        }
        let _ = writeln!(out, "{}", line.trim_end());
        if j > 0 && (0..nx).any(|i| predicted(i, j) != predicted(i, j - 1)) {
            let marks: String = (0..nx)
                .map(|i| {
                    if predicted(i, j) != predicted(i, j - 1) {
                        " -"
                    } else {
                        "  "
                    }
                })
                .collect();
            let _ = writeln!(out, "{:w$} {}", "", marks.trim_end());
        }
    }
    let (first, last) = (format_number(g.xs[0]), format_number(g.xs[nx - 1]));
    // The last label ends under the last column, at least a space after the first one.
    let span = (2 * nx).saturating_sub(1 + first.len()).max(last.len() + 1);
    let _ = writeln!(out, "{:w$}  {first}{last:>span$}", "");
    let _ = writeln!(out, "{:w$}  {} ({})", "", xf.key, xf.unit);
    let compared = g.cells.iter().filter(|c| c.agrees().is_some()).count();
    let agree = g.cells.iter().filter(|c| c.agrees() == Some(true)).count();
    let off = g.disagreements_off_boundary().len();
    let _ = writeln!(
        out,
        "\nthe pendulum picture agrees with the simulated OM/FRM in {agree} of {compared} cells; \
         {} disagree, {off} of them more than one cell from its boundary",
        compared - agree
    );
    out
}

fn csv(g: &Grid) -> String {
    let mut out = format!(
        "{},{},mode,predicted,agrees,period_s,centre_deg,amplitude_deg,transition_time_s,error\n",
        g.x_key, g.y_key
    );
    let opt = |v: Option<f64>| v.map(format_number).unwrap_or_default();
    for c in &g.cells {
        let head = format!("{},{}", format_number(c.x), format_number(c.y));
        let _ = match &c.mode {
            Ok(m) => writeln!(
                out,
                "{head},{},{},{},{},{},{},{},",
                m.kind.label(),
                predicted(c),
                c.agrees().map(|a| a.to_string()).unwrap_or_default(),
                opt(m.period_s),
                opt(m.centre_deg),
                opt(m.amplitude_deg),
                opt(m.transition_time_s)
            ),
            Err(e) => writeln!(
                out,
                "{head},,{},,,,,,\"{}\"",
                predicted(c),
                e.to_string().replace('"', "\"\"")
            ),
        };
    }
    out
}
