//! Merging the record files of a sharded run: they must be the complete, distinct blocks of
//! one run (same preset, inputs, dispersion, seed, sample count and program version); the
//! records are then taken in sample order.

use super::error::DispersionError;
use super::outcome::Outcome;
use super::records::Meta;
use std::path::{Path, PathBuf};

/// One record file, read.
pub struct Block {
    pub path: PathBuf,
    pub meta: Meta,
    pub records: Vec<Outcome>,
}

fn file_error(path: &Path, message: impl Into<String>) -> DispersionError {
    DispersionError::File {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// Reads one Parquet record file and checks that it holds exactly its block's samples.
pub fn read_block(path: &Path) -> Result<Block, DispersionError> {
    if super::records::Format::of(path) != Some(super::records::Format::Parquet) {
        return Err(file_error(
            path,
            "merge reads the .parquet record files of tumble mc --out (they carry the run's metadata)",
        ));
    }
    let (meta, records) = super::records::parquet::read(path).map_err(|m| file_error(path, m))?;
    let range = meta.shard.block(meta.samples);
    let in_order = records.iter().map(|o| o.sample).eq(range.clone());
    if !in_order {
        return Err(file_error(
            path,
            format!(
                "holds {} records where block {} of {} samples has {} ({}..{}): incomplete or altered",
                records.len(),
                meta.shard.label(),
                meta.samples,
                range.end - range.start,
                range.start,
                range.end
            ),
        ));
    }
    Ok(Block {
        path: path.to_path_buf(),
        meta,
        records,
    })
}

/// What must agree between the blocks of one run, with its name for messages.
fn identity(m: &Meta) -> [(&'static str, String); 6] {
    [
        ("preset", m.preset.clone()),
        ("inputs", m.inputs.clone()),
        ("dispersed keys", m.dispersed.clone()),
        ("seed", m.seed.to_string()),
        ("samples", m.samples.to_string()),
        ("program version", m.version.clone()),
    ]
}

/// Checks that `blocks` are every block of one run, once each, and puts them in order.
pub fn check(mut blocks: Vec<Block>) -> Result<Vec<Block>, DispersionError> {
    let Some(first) = blocks.first() else {
        return Err(DispersionError::Usage(
            "merge needs at least one record file".into(),
        ));
    };
    let reference = identity(&first.meta);
    let count = first.meta.shard.count;
    for b in &blocks[1..] {
        for ((what, a), (_, b_value)) in reference.iter().zip(identity(&b.meta)) {
            if *a != b_value {
                let show = |v: &str| {
                    if v.len() > 40 || v.contains('\n') {
                        String::new()
                    } else {
                        format!(" ({v})")
                    }
                };
                return Err(DispersionError::Usage(format!(
                    "{} and {} are not blocks of one run: their {what} differ{}{}",
                    first.path.display(),
                    b.path.display(),
                    show(a),
                    show(&b_value).replace(" (", " vs (")
                )));
            }
        }
        if b.meta.shard.count != count {
            return Err(DispersionError::Usage(format!(
                "{} is block {} but {} is block {}: the runs were split differently",
                first.path.display(),
                first.meta.shard.label(),
                b.path.display(),
                b.meta.shard.label()
            )));
        }
    }
    blocks.sort_by_key(|b| b.meta.shard.index);
    for pair in blocks.windows(2) {
        if pair[0].meta.shard.index == pair[1].meta.shard.index {
            return Err(DispersionError::Usage(format!(
                "block {} is given twice: {} and {}",
                pair[0].meta.shard.label(),
                pair[0].path.display(),
                pair[1].path.display()
            )));
        }
    }
    let missing: Vec<String> = (0..count)
        .filter(|k| !blocks.iter().any(|b| b.meta.shard.index == *k))
        .map(|k| format!("{k}/{count}"))
        .collect();
    if !missing.is_empty() {
        return Err(DispersionError::Usage(format!(
            "block{} {} missing",
            if missing.len() > 1 { "s" } else { "" },
            missing.join(", ")
        )));
    }
    Ok(blocks)
}
