//! `--out` and `--plot` on the real binary: what is at the path is written as its owner would
//! expect, and every refusal comes before any run.

use std::fs;
use std::os::unix::fs::{FileTypeExt, PermissionsExt, symlink};
use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

mod common;
use common::binary::stderr;
use common::temporaries::temporaries;

fn tumble(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("binary runs")
}

#[test]
fn out_through_a_symlink_writes_the_file_it_names() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("target.csv"), "old").unwrap();
    symlink("target.csv", dir.path().join("link.csv")).unwrap();
    let out = tumble(&["run", "--out", "link.csv"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    let link = fs::symlink_metadata(dir.path().join("link.csv")).unwrap();
    assert!(link.file_type().is_symlink());
    let text = fs::read_to_string(dir.path().join("target.csv")).unwrap();
    assert!(text.starts_with("preset"), "{text}");
}

#[test]
fn plots_go_through_the_same_writer() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("fig.svg"), "old").unwrap();
    fs::set_permissions(
        dir.path().join("fig.svg"),
        fs::Permissions::from_mode(0o640),
    )
    .unwrap();
    symlink("fig.svg", dir.path().join("link.svg")).unwrap();
    let out = tumble(&["run", "--plot", "link.svg"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    let svg = fs::read_to_string(dir.path().join("fig.svg")).unwrap();
    assert!(svg.starts_with("<svg"));
    let mode = fs::metadata(dir.path().join("fig.svg"))
        .unwrap()
        .permissions()
        .mode();
    assert_eq!(mode & 0o777, 0o640);
}

#[test]
fn a_device_is_written_not_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let out = tumble(&["run", "--out", "/dev/null"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device()
    );
    let out = tumble(&["run", "--out", "/dev/full"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        stderr(&out),
        "tumble: cannot write /dev/full: No space left on device\n"
    );
}

#[test]
fn a_read_only_file_is_refused_unless_forced() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("locked.csv");
    fs::write(&path, "old").unwrap();
    fs::set_permissions(&path, fs::Permissions::from_mode(0o444)).unwrap();
    let out = tumble(&["run", "--out", "locked.csv"], dir.path());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("read-only") && stderr(&out).contains("--force"));
    assert_eq!(fs::read_to_string(&path).unwrap(), "old");
    let out = tumble(&["run", "--out", "locked.csv", "--force"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    assert_ne!(fs::read_to_string(&path).unwrap(), "old");
    assert_eq!(
        fs::metadata(&path).unwrap().permissions().mode() & 0o777,
        0o444
    );
}

#[test]
fn an_output_that_is_the_preset_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let preset = include_str!("../presets/ariane5-om.toml");
    fs::write(dir.path().join("p.toml"), preset).unwrap();
    for args in [
        &["run", "p.toml", "--out", "./p.toml"][..],
        &["run", "p.toml", "--plot", "p.toml"],
        &[
            "sweep",
            "p.toml",
            "--param",
            "initial.alpha_deg",
            "--values",
            "1",
            "--out",
            "p.toml",
        ],
        &["run", "--out", "same.svg", "--plot", "same.svg"],
    ] {
        let out = tumble(args, dir.path());
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert_eq!(stderr(&out).lines().count(), 1, "{}", stderr(&out));
    }
    assert_eq!(
        fs::read_to_string(dir.path().join("p.toml")).unwrap(),
        preset
    );
}

#[test]
fn a_missing_folder_is_refused_before_a_long_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let start = Instant::now();
    let out = tumble(
        &[
            "sweep",
            "--param",
            "initial.alpha_deg",
            "--range",
            "0:90:0.01",
            "--yes",
            "--out",
            "no/such/folder/out.csv",
        ],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("does not exist"), "{}", stderr(&out));
    assert!(
        start.elapsed() < Duration::from_secs(5),
        "refused only after the runs"
    );
}

#[test]
fn a_name_of_250_characters_works() {
    let dir = tempfile::tempdir().unwrap();
    let name = format!("{}.csv", "n".repeat(246));
    let out = tumble(&["run", "--out", &name], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(dir.path().join(&name).is_file());
    assert!(temporaries(dir.path()).is_empty());
}
