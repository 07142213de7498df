//! A signal that stops tumble in the middle of writing a file leaves the old file or the whole
//! new one, never a part, and no temporary file. Whether a write is caught in progress is up
//! to the scheduler: when ten tries never catch one, the test is reported as ignored with that
//! reason, not passed. libtest-mimic (harness = false) is what lets a test decide at run time
//! that it is ignored.

use libtest_mimic::{Arguments, Completion, Failed, Trial};
use std::fs;
use std::process::{Command, ExitCode, Stdio};
use std::time::Duration;

mod common;
use common::temporaries::{temporaries, temporaries_larger_than};

fn main() -> ExitCode {
    let trials = vec![Trial::ignorable_test(
        "sigterm_during_a_large_write_leaves_no_temporary_file",
        sigterm_during_a_large_write_leaves_no_temporary_file,
    )];
    libtest_mimic::run(&Arguments::from_args(), trials).exit_code()
}

fn sigterm_during_a_large_write_leaves_no_temporary_file() -> Result<Completion, Failed> {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("keep.csv"), "old").unwrap();
    // About 14 MB of CSV: the write takes long enough to be caught in the act.
    let args = [
        "run",
        "--format",
        "csv",
        "--set",
        "run.duration_s=10000",
        "--set",
        "run.output_step_s=0.1",
        "--set",
        "run.stop_at_ground=false",
        "--out",
        "keep.csv",
    ];
    for _ in 0..10 {
        let mut child = Command::new(env!("CARGO_BIN_EXE_tumble"))
            .args(args)
            .current_dir(dir.path())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let caught = loop {
            if child.try_wait().unwrap().is_some() {
                break false;
            }
            // The write has begun (the empty probe of the folder does not count).
            if temporaries_larger_than(dir.path(), 0).1 {
                let pid = child.id().to_string();
                Command::new("kill").args(["-TERM", &pid]).status().unwrap();
                break true;
            }
            std::thread::sleep(Duration::from_micros(200));
        };
        let status = child.wait().unwrap();
        if caught && status.code() == Some(143) {
            assert!(
                temporaries(dir.path()).is_empty(),
                "{:?}",
                temporaries(dir.path())
            );
            // The signal may land just after the rename: then the file is the whole new
            // output. Either way it is never a part of one.
            let kept = fs::read_to_string(dir.path().join("keep.csv")).unwrap();
            let whole = kept.starts_with("t_s,") && kept.ends_with('\n') && {
                let last = kept.lines().last().unwrap_or_default();
                last.starts_with("10000,")
            };
            assert!(
                kept == "old" || whole,
                "a partial file: {} bytes",
                kept.len()
            );
            return Ok(Completion::Completed);
        }
        fs::write(dir.path().join("keep.csv"), "old").unwrap();
    }
    Ok(Completion::ignored_with(
        "the write was never caught in progress in 10 tries",
    ))
}
