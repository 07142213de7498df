//! Four blocks of a dispersion run through GNU parallel, two at a time, merged: the same
//! summary as one process.

mod mc_support;

use mc_support::*;
use std::process::Command;

fn four_blocks_through_gnu_parallel() -> Result<(), String> {
    let dir = scratch("parallel");
    let out = dir.join("block-{}.parquet").display().to_string();
    let joblog = dir.join("joblog");
    let mut args = vec![
        "--will-cite".to_string(),
        "-j2".into(),
        "--halt".into(),
        "now,fail=1".into(),
        "--joblog".into(),
        joblog.display().to_string(),
        BIN.into(),
    ];
    args.extend(block_args("{}/4", &out));
    args.extend([":::", "0", "1", "2", "3"].iter().map(|s| s.to_string()));
    let o = Command::new("parallel")
        .args(&args)
        .output()
        .map_err(|e| e.to_string())?;
    check(o.status.success(), || {
        format!("parallel failed: {}", String::from_utf8_lossy(&o.stderr))
    })?;
    // The job log has a header and one line per task, each with exit value 0 (column 7).
    let log = std::fs::read_to_string(&joblog).map_err(|e| e.to_string())?;
    let exits: Vec<&str> = log
        .lines()
        .skip(1)
        .filter_map(|l| l.split('\t').nth(6))
        .collect();
    check(exits == ["0"; 4], || format!("job log: {log}"))?;
    let files: Vec<_> = (0..4)
        .map(|k| dir.join(format!("block-{k}.parquet")))
        .collect();
    let merged = merge(&files)?;
    check(merged == single_run_summary(), || {
        "the merged summary differs from the single run's".into()
    })?;
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}

fn main() {
    let args = libtest_mimic::Arguments::from_args();
    let missing = if has("parallel") {
        vec![]
    } else {
        vec!["parallel"]
    };
    let trials = vec![trial(
        "four_blocks_through_gnu_parallel",
        missing,
        four_blocks_through_gnu_parallel,
    )];
    libtest_mimic::run(&args, trials).exit();
}
