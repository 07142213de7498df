//! `tumble mc merge`: checks that record files are the complete, distinct blocks of one run,
//! then summarises their records in sample order (and writes them merged with `--out`).

use super::CliError;
use super::mc::{MergeArgs, finish};
use super::mc_exec::{Done, Wrapped, stream_to, write_error};
use std::time::Instant;
use tumble_core::dispersion::merge::{Block, check, read_block};
use tumble_core::dispersion::records::{self, Meta};
use tumble_core::dispersion::{Header, Shard};

pub fn run(args: MergeArgs) -> Result<(), CliError> {
    // An input record file is a preset of sorts here: writing over it would lose a block.
    for file in &args.files {
        super::mc::check_output(&args.output, &file.display().to_string())?;
    }
    let started = Instant::now();
    let blocks: Vec<Block> = args
        .files
        .iter()
        .map(|p| read_block(p))
        .collect::<Result<_, _>>()?;
    let blocks = check(blocks)?;
    let first = &blocks[0].meta;
    let meta = Meta {
        shard: Shard::WHOLE,
        ..first.clone()
    };
    let header = Header {
        preset: first.preset.clone(),
        seed: first.seed,
        shard: None,
        dispersed: serde_json::from_str(&first.dispersed).unwrap_or_default(),
    };
    let produce = |sink: &mut dyn FnMut(Vec<_>) -> Result<(), CliError>| {
        for b in &blocks {
            sink(b.records.clone())?;
        }
        Ok(())
    };
    let accumulator = match &args.output.out {
        None => stream_to(None, produce)?.0,
        Some(path) => {
            let format = records::Format::of(path).unwrap_or(records::Format::Parquet);
            let mut kept = None;
            tumble_core::report::file::write_with(
                path,
                args.output.force,
                |tmp| -> Result<(), Wrapped> {
                    let writer = records::create(tmp, format, &meta)?;
                    let (acc, writer) = stream_to(Some(writer), produce)?;
                    if let Some(w) = writer {
                        w.finish()?;
                    }
                    kept = Some(acc);
                    Ok(())
                },
            )
            .map_err(|w| match w {
                Wrapped::Cli(e) => e,
                Wrapped::Io(e) => write_error(path, e),
                Wrapped::File(e) => CliError::File(e),
            })?;
            kept.unwrap_or_default()
        }
    };
    let wall = started.elapsed().as_secs_f64();
    // Records carry no solver cost, so the merged accumulator's is 0.
    let stats = accumulator.run_stats(wall);
    let done = Done {
        summary: accumulator.summary(header, stats),
        accumulator,
    };
    finish(&done, &args.output)
}
