//! The file tests that depend on who runs them: root replacing another user's file, and an
//! unprivileged user meeting what it may not write. Where this machine cannot set a case up
//! (not root; root without setpriv) the test is reported as ignored with the reason, and under
//! `CI=true` it fails instead: CI runs as root and must run them all. libtest-mimic
//! (harness = false) is what lets a test decide at run time that it is ignored.

use libtest_mimic::{Arguments, Completion, Failed, Trial};
use std::fs;
use std::os::unix::fs::{MetadataExt, PermissionsExt};
use std::path::Path;
use std::process::{Command, ExitCode, Output};

mod common;
use common::binary::stderr;

/// The uid and gid of `nobody`, who owns nothing here.
const NOBODY: u32 = 65534;

fn main() -> ExitCode {
    let trials = vec![
        needs_root(
            "root_keeps_the_owner_of_the_file_it_replaces",
            root_keeps_the_owner_of_the_file_it_replaces,
        ),
        needs_root(
            "run_out_as_root_keeps_the_owner_of_the_file_it_replaces",
            run_out_as_root_keeps_the_owner_of_the_file_it_replaces,
        ),
        needs_an_unprivileged_user(
            "a_folder_that_takes_no_new_file_is_refused_before_the_work",
            a_folder_that_takes_no_new_file_is_refused_before_the_work,
        ),
        needs_an_unprivileged_user(
            "a_file_this_user_may_not_write_is_kept_unless_forced",
            a_file_this_user_may_not_write_is_kept_unless_forced,
        ),
        needs_an_unprivileged_user(
            "dev_full_fails_with_its_reason_for_an_unprivileged_user",
            dev_full_fails_with_its_reason_for_an_unprivileged_user,
        ),
    ];
    libtest_mimic::run(&Arguments::from_args(), trials).exit_code()
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| o.stdout == b"0\n")
}

fn cannot_set_up(reason: &str) -> Result<Completion, Failed> {
    common::unavailable(reason, "this test must run (CI runs as root)")
}

fn needs_root(name: &'static str, test: fn()) -> Trial {
    Trial::ignorable_test(name, move || {
        if !is_root() {
            return cannot_set_up("needs root: only root can give a file to another owner");
        }
        test();
        Ok(Completion::Completed)
    })
}

/// Whether root can run a program as `nobody` here.
fn setpriv_works() -> bool {
    unprivileged(Command::new("setpriv"))
        .arg("true")
        .status()
        .is_ok_and(|s| s.success())
}

fn unprivileged(mut setpriv: Command) -> Command {
    setpriv.args([
        format!("--reuid={NOBODY}"),
        format!("--regid={NOBODY}"),
        "--clear-groups".into(),
    ]);
    setpriv
}

fn needs_an_unprivileged_user(name: &'static str, test: fn()) -> Trial {
    Trial::ignorable_test(name, move || {
        if is_root() && !setpriv_works() {
            return cannot_set_up("needs setpriv, to run as nobody from root");
        }
        test();
        Ok(Completion::Completed)
    })
}

/// Runs the binary with `args` in `dir` as an unprivileged user: this one, or `nobody`
/// through setpriv when the test is root.
fn tumble_unprivileged(args: &[&str], dir: &Path) -> Output {
    let mut command = if is_root() {
        let mut c = unprivileged(Command::new("setpriv"));
        c.arg(env!("CARGO_BIN_EXE_tumble"));
        c
    } else {
        Command::new(env!("CARGO_BIN_EXE_tumble"))
    };
    command
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

/// A folder every user may enter and read (a temporary folder is private to its maker).
fn open_folder() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    fs::set_permissions(dir.path(), fs::Permissions::from_mode(0o755)).unwrap();
    dir
}

fn root_keeps_the_owner_of_the_file_it_replaces() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("theirs.csv");
    fs::write(&path, "old").unwrap();
    std::os::unix::fs::chown(&path, Some(NOBODY), Some(NOBODY)).unwrap();
    tumble_core::report::write_atomically(&path, "new", false).unwrap();
    let m = fs::metadata(&path).unwrap();
    assert_eq!((m.uid(), m.gid()), (NOBODY, NOBODY));
    assert_eq!(fs::read_to_string(&path).unwrap(), "new");
}

fn run_out_as_root_keeps_the_owner_of_the_file_it_replaces() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("theirs.json");
    fs::write(&path, "old").unwrap();
    fs::set_permissions(&path, fs::Permissions::from_mode(0o640)).unwrap();
    std::os::unix::fs::chown(&path, Some(NOBODY), Some(NOBODY)).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args(["run", "--format", "json", "--out"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let m = fs::metadata(&path).unwrap();
    assert_eq!(
        (m.uid(), m.gid(), m.mode() & 0o7777),
        (NOBODY, NOBODY, 0o640)
    );
    assert!(fs::read_to_string(&path).unwrap().starts_with('{'));
}

fn a_folder_that_takes_no_new_file_is_refused_before_the_work() {
    let dir = open_folder();
    let locked = dir.path().join("locked");
    fs::create_dir(&locked).unwrap();
    fs::set_permissions(&locked, fs::Permissions::from_mode(0o555)).unwrap();
    let args = [
        "sweep",
        "--param",
        "initial.alpha_deg",
        "--range",
        "0:90:0.01",
        "--yes",
        "--out",
        "locked/out.csv",
    ];
    let out = tumble_unprivileged(&args, dir.path());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert_eq!(
        stderr(&out),
        "tumble: cannot write locked/out.csv: cannot create a file in locked: Permission denied\n"
    );
    assert_eq!(fs::read_dir(&locked).unwrap().count(), 0);
}

fn dev_full_fails_with_its_reason_for_an_unprivileged_user() {
    let dir = open_folder();
    let out_args: &[&str] = &["run", "--out", "/dev/full"];
    let plot_args: &[&str] = &["run", "--plot", "/dev/full", "--plot-format", "svg"];
    for args in [out_args, plot_args] {
        let out = tumble_unprivileged(args, dir.path());
        assert_eq!(out.status.code(), Some(1), "{args:?}: {}", stderr(&out));
        assert_eq!(
            stderr(&out),
            "tumble: cannot write /dev/full: No space left on device\n",
            "{args:?}"
        );
    }
}

/// A file with a write bit that is not this user's: root's 0600 file seen by nobody, or, for
/// a user who is not root, its own file writable by its group alone. The folder lets anyone
/// rename over it; a `>` would be refused, and so is `--out` unless `--force`.
fn a_file_this_user_may_not_write_is_kept_unless_forced() {
    let dir = open_folder();
    fs::set_permissions(dir.path(), fs::Permissions::from_mode(0o777)).unwrap();
    let path = dir.path().join("theirs.json");
    fs::write(&path, "old").unwrap();
    let mode = if is_root() { 0o600 } else { 0o060 };
    fs::set_permissions(&path, fs::Permissions::from_mode(mode)).unwrap();
    let out = tumble_unprivileged(&["run", "--out", "theirs.json"], dir.path());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert_eq!(
        stderr(&out),
        "tumble: cannot write theirs.json: this user may not write the file, so it was kept \
         (--force replaces it)\n"
    );
    let out = tumble_unprivileged(&["run", "--out", "theirs.json", "--force"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    let m = fs::metadata(&path).unwrap();
    assert_eq!(m.mode() & 0o7777, mode);
    // Root reads it back whatever its mode; a user of mode 060 only through its group.
    if is_root() {
        assert!(fs::read_to_string(&path).unwrap().starts_with("preset"));
    }
}
