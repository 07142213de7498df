//! Error messages and exit codes on the real binary: one line naming what was wrong, whatever
//! the input holds and wherever stderr and stdout lead.

use std::fs;
use std::os::unix::fs::symlink;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn tumble(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Exit `code` with exactly one line on stderr, which holds every one of `words`.
fn assert_one_line(out: &Output, code: i32, words: &[&str]) {
    let e = stderr(out);
    assert_eq!(out.status.code(), Some(code), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
    for w in words {
        assert!(e.contains(w), "`{w}` not in {e}");
    }
}

#[test]
fn an_unwritable_stderr_is_no_panic() {
    let status = Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args(["run", "--set", "rocket.colour=red"])
        .stderr(
            fs::OpenOptions::new()
                .write(true)
                .open("/dev/full")
                .unwrap(),
        )
        .status()
        .unwrap();
    assert_eq!(status.code(), Some(2));
}

#[test]
fn a_closed_stdout_is_a_failure_with_a_line() {
    let out = Command::new("sh")
        .args([
            "-c",
            "exec \"$0\" presets >&-",
            env!("CARGO_BIN_EXE_tumble"),
        ])
        .output()
        .unwrap();
    assert_one_line(&out, 1, &["standard output", "closed"]);
}

#[test]
fn control_characters_are_escaped_and_long_input_cut() {
    let out = tumble(&["run", "--set", "run.model=plus\nminus\u{1b}[2J"]);
    assert_one_line(&out, 2, &["plus\\nminus\\u{1b}[2J", "must be one of"]);
    let out = tumble(&[
        "sweep",
        "--param",
        "initial.alpha_deg",
        "--values",
        "1,\u{7}x",
    ]);
    assert_one_line(&out, 2, &["\\u{7}x"]);
    let long = format!("run.model={}", "x".repeat(100_000));
    let out = tumble(&["run", "--set", &long]);
    assert_one_line(&out, 2, &["run.model", "…"]);
    assert!(stderr(&out).len() < 400, "{}", stderr(&out).len());
}

/// A name titles every table and figure: a newline or an escape sequence in it would break
/// the table, drive the terminal or make the SVG unreadable, so it is refused as input.
#[test]
fn a_name_with_control_characters_is_refused() {
    let out = tumble(&["run", "--set", "name=two\nlines"]);
    assert_eq!(
        stderr(&out),
        "tumble: name = \"two\\nlines\": must be one line of printable text (no control \
         characters)\n"
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let dir = tempfile::tempdir().unwrap();
    let preset = dir.path().join("escape.toml");
    fs::write(&preset, "name = \"red\\u001b[31m\"\n").unwrap();
    let out = tumble(&[
        "sweep",
        preset.to_str().unwrap(),
        "--param",
        "rocket.mass_kg",
        "--values",
        "1",
    ]);
    assert_one_line(
        &out,
        2,
        &["name = \"red\\u{1b}[31m\"", "no control characters"],
    );
    assert!(!stderr(&out).contains('\u{1b}') && out.stdout.is_empty());
}

#[test]
fn a_preset_with_a_nul_or_a_huge_line_gives_a_short_line() {
    let dir = tempfile::tempdir().unwrap();
    let nul = dir.path().join("nul.toml");
    fs::write(&nul, "[run]\nmodel = \"plus\\u0000\"\n").unwrap();
    let out = tumble(&["run", nul.to_str().unwrap()]);
    assert_one_line(&out, 2, &["plus\\0"]);
    assert!(!stderr(&out).contains('\0'));
    let huge = dir.path().join("huge.toml");
    fs::write(&huge, format!("name = {}\n", "y".repeat(500_000))).unwrap();
    let out = tumble(&["run", huge.to_str().unwrap()]);
    assert_one_line(&out, 2, &["huge.toml:1"]);
    assert!(stderr(&out).len() < 600, "{}", stderr(&out).len());
}

#[test]
fn a_fifo_or_a_device_as_preset_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("p.toml");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let start = Instant::now();
    for path in [fifo.to_str().unwrap(), "/dev/zero"] {
        let out = tumble(&["run", path]);
        assert_one_line(&out, 2, &["not a regular file"]);
    }
    assert!(start.elapsed() < Duration::from_secs(10));
}

#[test]
fn angles_and_downrange_have_physical_ranges() {
    for (set, rule) in [
        ("initial.alpha_deg=1e308", "between -3600 and 3600 deg"),
        (
            "initial.flight_path_deg=-3601",
            "between -3600 and 3600 deg",
        ),
        ("initial.x_m=1.72e308", "between -1e8 and 1e8 m"),
    ] {
        let out = tumble(&["run", "--set", set, "--plot", "/nonexistent/p.svg"]);
        assert_one_line(&out, 2, &[set.split('=').next().unwrap(), rule]);
    }
}

#[test]
fn atmosphere_density_has_the_rule_of_the_preset_key() {
    let out = tumble(&[
        "atmosphere",
        "--altitudes-m",
        "0",
        "--model",
        "constant",
        "--density-kg-m3",
        "1e308",
    ]);
    assert_one_line(&out, 2, &["--density-kg-m3 = 1e308", "≤ 10000 kg/m³"]);
}

#[test]
fn a_failed_solve_names_the_inputs_that_make_the_scales_extreme() {
    let out = tumble(&["run", "--set", "initial.alpha_rate_deg_s=1e300"]);
    assert_one_line(
        &out,
        1,
        &[
            "the run failed: its step size fell",
            "initial.alpha_rate_deg_s = 1e300",
        ],
    );
}

#[test]
fn a_png_that_cannot_be_written_says_why_in_words() {
    let dir = tempfile::tempdir().unwrap();
    let full = dir.path().join("full.png");
    symlink("/dev/full", &full).unwrap();
    let out = tumble(&["run", "--plot", full.to_str().unwrap()]);
    assert_one_line(&out, 1, &["No space left on device"]);
    assert!(!stderr(&out).contains("Os {") && !stderr(&out).contains("Error("));
}

#[test]
fn too_much_work_is_refused_unless_yes() {
    let args = [
        "sweep",
        "--param",
        "initial.alpha_deg",
        "--range",
        "0:3599:0.1",
        "--set",
        "initial.alpha_rate_deg_s=1e6",
    ];
    let out = tumble(&args);
    assert_one_line(&out, 2, &["--range 0:3599:0.1", "35991 runs", "--yes"]);
    let help = stdout_of(&["sweep", "--help"]);
    assert!(help.contains("--yes") && help.contains("--force"), "{help}");
}

fn stdout_of(args: &[&str]) -> String {
    String::from_utf8_lossy(&tumble(args).stdout).into_owned()
}

#[test]
fn ctrl_c_stops_a_sweep_promptly() {
    let child = Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args([
            "sweep",
            "--param",
            "initial.alpha_deg",
            "--range",
            "0:3599:0.1",
            "--set",
            "initial.alpha_rate_deg_s=1e6",
            "--yes",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(500));
    let start = Instant::now();
    Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        start.elapsed() < Duration::from_secs(3),
        "{:?}",
        start.elapsed()
    );
    assert_eq!(out.status.code(), Some(130));
    assert_eq!(stderr(&out).lines().count(), 1, "{}", stderr(&out));
}
