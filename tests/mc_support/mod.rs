//! What the tests that run shards on real engines share: the run they split, the single
//! run they compare with, and an honest skip (reported as ignored, never as passed; a
//! failure under CI, where `.ci/dispersion-deps.sh` installs the engines).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

pub const BIN: &str = env!("CARGO_BIN_EXE_tumble");
pub const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/mc/dispersed.toml"
);
/// Samples of the run the engines split into four blocks.
pub const SAMPLES: &str = "400";

/// The arguments of block `shard` (e.g. "2/4", or a shell expression) writing to `out`.
pub fn block_args(shard: &str, out: &str) -> Vec<String> {
    [
        "mc",
        FIXTURE,
        "--samples",
        SAMPLES,
        "--shard",
        shard,
        "--out",
        out,
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

/// The summary of the whole run in one process, without `stats`.
pub fn single_run_summary() -> serde_json::Value {
    let o = Command::new(BIN)
        .args(["mc", FIXTURE, "--samples", SAMPLES, "--format", "json"])
        .output()
        .expect("the binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    without_stats(serde_json::from_slice(&o.stdout).expect("json"))
}

pub fn without_stats(mut v: serde_json::Value) -> serde_json::Value {
    if let Some(map) = v.as_object_mut() {
        map.remove("stats");
    }
    v
}

/// `tumble mc merge --format json` of `files`, without `stats`.
pub fn merge(files: &[PathBuf]) -> Result<serde_json::Value, String> {
    let o = Command::new(BIN)
        .args(["mc", "merge", "--format", "json"])
        .args(files)
        .output()
        .map_err(|e| e.to_string())?;
    if !o.status.success() {
        return Err(String::from_utf8_lossy(&o.stderr).into_owned());
    }
    Ok(without_stats(
        serde_json::from_slice(&o.stdout).map_err(|e| e.to_string())?,
    ))
}

/// A fresh scratch folder.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tumble-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

pub fn has(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Runs one trial, or skips it when `missing` names absent programs: under CI=true a skip
/// is a failure; elsewhere it prints why and is reported as ignored.
pub fn trial(
    name: &'static str,
    missing: Vec<&'static str>,
    body: fn() -> Result<(), String>,
) -> libtest_mimic::Trial {
    let ci = std::env::var("CI").is_ok_and(|v| v == "true");
    if missing.is_empty() {
        return libtest_mimic::Trial::test(name, move || body().map_err(Into::into));
    }
    let why = format!(
        "{} not installed (.ci/dispersion-deps.sh installs them)",
        missing.join(", ")
    );
    if ci {
        return libtest_mimic::Trial::test(name, move || Err(why.into()));
    }
    eprintln!("SKIPPED: {name}: {why}");
    libtest_mimic::Trial::test(name, || Ok(())).with_ignored_flag(true)
}

pub fn check(cond: bool, what: impl FnOnce() -> String) -> Result<(), String> {
    if cond { Ok(()) } else { Err(what()) }
}

pub fn exists(p: &Path) -> bool {
    p.exists()
}
