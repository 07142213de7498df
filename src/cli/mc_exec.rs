//! Runs a dispersion block with a progress bar and Ctrl-C handling, streaming its records
//! through a writer thread to a temporary file that is renamed over `--out` only once
//! complete.

use super::CliError;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::sync::mpsc;
use std::time::Instant;
use tumble_core::dispersion::records::{self, RecordWriter};
use tumble_core::dispersion::{Accumulator, Job, Outcome, Summary};
use tumble_core::sweep::Control;

/// A finished run: its summary and what the table and plots draw from.
pub struct Done {
    pub summary: Summary,
    pub accumulator: Accumulator,
}

/// A progress bar with samples per second and the time left, on a terminal only.
fn progress(total: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    if let Ok(style) = ProgressStyle::with_template(
        "{bar:40} {human_pos}/{human_len} samples, {per_sec}, {elapsed} so far, {eta} left",
    ) {
        bar.set_style(style);
    }
    bar
}

/// The error of a temporary-file writer: the command's own, or the rename's.
pub enum Wrapped {
    Io(std::io::Error),
    File(tumble_core::report::WriteError),
    Cli(CliError),
}

impl From<tumble_core::report::WriteError> for Wrapped {
    fn from(e: tumble_core::report::WriteError) -> Self {
        Wrapped::File(e)
    }
}

impl From<std::io::Error> for Wrapped {
    fn from(e: std::io::Error) -> Self {
        Wrapped::Io(e)
    }
}

impl From<CliError> for Wrapped {
    fn from(e: CliError) -> Self {
        Wrapped::Cli(e)
    }
}

pub fn write_error(path: &Path, e: std::io::Error) -> CliError {
    CliError::File(tumble_core::report::WriteError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    })
}

/// Feeds `outcomes` in order to the accumulator and, through a thread, to `writer`.
pub fn stream_to(
    writer: Option<Box<dyn RecordWriter + Send>>,
    produce: impl FnOnce(&mut dyn FnMut(Vec<Outcome>) -> Result<(), CliError>) -> Result<(), CliError>,
) -> Result<(Accumulator, Option<Box<dyn RecordWriter + Send>>), CliError> {
    let mut accumulator = Accumulator::default();
    let Some(mut writer) = writer else {
        produce(&mut |batch| {
            batch.iter().for_each(|o| accumulator.add(o));
            Ok(())
        })?;
        return Ok((accumulator, None));
    };
    let (send, receive) = mpsc::sync_channel::<Vec<Outcome>>(2);
    let thread = std::thread::spawn(move || -> std::io::Result<Box<dyn RecordWriter + Send>> {
        for batch in receive {
            writer.write(&batch)?;
        }
        Ok(writer)
    });
    let produced = produce(&mut |batch| {
        batch.iter().for_each(|o| accumulator.add(o));
        send.send(batch)
            .map_err(|_| CliError::Failed("the record writer stopped".into()))
    });
    drop(send);
    let written = thread
        .join()
        .map_err(|_| CliError::Failed("the record writer failed".into()))?;
    produced?;
    let writer = written.map_err(|e| CliError::Failed(format!("cannot write the records: {e}")))?;
    Ok((accumulator, Some(writer)))
}

/// Runs the block, writing records to `out` whole or not at all.
pub fn execute(run: &Job, out: Option<&Path>, force: bool) -> Result<Done, CliError> {
    let header = run.header();
    let meta = run.meta(&header, env!("CARGO_PKG_VERSION"));
    let range = run.shard.block(run.samples);
    let bar = progress(range.end - range.start);
    // A signal ends the process through `cli::interrupt`, which removes the unfinished file.
    let cancel = AtomicBool::new(false);
    let control = Control {
        cancel: &cancel,
        on_done: &|_| bar.inc(1),
    };
    let started = Instant::now();
    let go = |writer| {
        stream_to(writer, |sink| {
            tumble_core::dispersion::run_block::<CliError>(&run.plan, range.clone(), &control, sink)
        })
    };
    let accumulator = match out {
        None => go(None)?.0,
        Some(path) => {
            let format = records::Format::of(path).unwrap_or(records::Format::Parquet);
            let mut kept = None;
            tumble_core::report::file::write_with(path, force, |tmp| -> Result<(), Wrapped> {
                let writer =
                    records::create(tmp, format, &meta).map_err(|e| write_error(path, e))?;
                let (acc, writer) = go(Some(writer))?;
                if let Some(w) = writer {
                    w.finish().map_err(|e| write_error(path, e))?;
                }
                kept = Some(acc);
                Ok(())
            })
            .map_err(|w| match w {
                Wrapped::Cli(e) => e,
                Wrapped::Io(e) => write_error(path, e),
                Wrapped::File(e) => CliError::File(e),
            })?;
            kept.unwrap_or_default()
        }
    };
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let stats = accumulator.run_stats(wall);
    Ok(Done {
        summary: accumulator.summary(header, stats),
        accumulator,
    })
}
