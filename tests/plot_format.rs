//! `--plot-format` for a `--plot` name without `.svg` or `.png`: a figure on stdout, into a
//! pipe or a named FIFO, for `run`, `sweep`, `map` and `mc` alike.

mod common;

use common::binary::{Tumble, assert_success, one_line_error, stderr, tumble};
use std::process::Output;

/// One whole SVG document and nothing around it.
fn assert_only_svg(bytes: &[u8], what: &str) {
    let text = String::from_utf8_lossy(bytes);
    assert!(
        text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
        "{what}: {text:.200}"
    );
    assert_eq!(text.matches("<svg").count(), 1, "{what}");
}

fn to_stdout(args: &[&str], format: &str) -> Output {
    let out = Tumble::new(args)
        .arg("--plot")
        .arg("/dev/stdout")
        .arg("--plot-format")
        .arg(format)
        .output();
    assert_success(&out, &format!("{args:?}"));
    out
}

#[test]
fn every_command_draws_its_figure_alone_on_a_piped_stdout() {
    let commands: [&[&str]; 4] = [
        &["run", "ariane5-om"],
        &["sweep", "--param", "initial.alpha_deg", "--values", "5,45"],
        &[
            "map",
            "--x",
            "initial.alpha_deg",
            "--xs",
            "0:90:45",
            "--y",
            "initial.alpha_rate_deg_s",
            "--ys",
            "0:2:1",
            "--format",
            "json",
        ],
        &["mc", "ariane5-om", "--samples", "8"],
    ];
    for args in commands {
        let out = to_stdout(args, "svg");
        assert_only_svg(&out.stdout, &format!("{args:?}"));
    }
}

#[test]
fn a_png_on_stdout_decodes_to_the_figure() {
    let out = to_stdout(&["run", "ariane5-frm"], "png");
    let decoder = png::Decoder::new(std::io::Cursor::new(out.stdout));
    let mut reader = decoder.read_info().expect("a PNG header");
    let mut pixels = vec![0; reader.output_buffer_size()];
    let info = reader
        .next_frame(&mut pixels)
        .expect("PNG data that decodes");
    assert_eq!((info.width, info.height), (1200, 900));
}

#[test]
fn with_out_the_table_goes_to_its_file_and_the_figure_to_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let table = dir.path().join("summary.txt");
    let out = Tumble::new(&["run", "ariane5-om", "--plot", "/dev/stdout"])
        .arg("--plot-format=svg")
        .arg("--out")
        .arg(&table)
        .output();
    assert_success(&out, "run --out --plot /dev/stdout");
    assert_only_svg(&out.stdout, "stdout");
    let text = std::fs::read_to_string(&table).unwrap();
    assert!(text.starts_with("preset"), "{text}");
}

#[test]
fn a_named_fifo_takes_the_figure_and_stdout_keeps_the_table() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("figure");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo (coreutils)");
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    let out = Tumble::new(&["run", "ariane5-om", "--plot"])
        .arg(&fifo)
        .arg("--plot-format")
        .arg("svg")
        .output();
    assert_success(&out, "run --plot FIFO");
    assert_only_svg(&reader.join().unwrap(), "the FIFO");
    assert!(
        String::from_utf8_lossy(&out.stdout).starts_with("preset"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_name_without_a_format_says_both_ways_out() {
    for command in ["run", "mc"] {
        let out = tumble(&[command, "--plot", "/dev/stdout"]);
        let err = one_line_error(&out, 2, command);
        assert_eq!(
            err.trim_end(),
            "tumble: --plot /dev/stdout: the file name must end in .svg or .png, or \
             --plot-format svg|png must say which (e.g. for /dev/stdout)"
        );
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn a_format_against_the_extension_or_without_a_plot_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("fig.png");
    let out = Tumble::new(&["sweep", "--param", "initial.alpha_deg", "--values", "5"])
        .arg("--plot")
        .arg(&png)
        .arg("--plot-format")
        .arg("svg")
        .output();
    let err = one_line_error(&out, 2, "--plot fig.png --plot-format svg");
    assert!(err.contains("names a .png file"), "{err}");
    assert!(!png.exists());
    let out = tumble(&["run", "--plot-format", "svg"]);
    let err = one_line_error(&out, 2, "--plot-format alone");
    assert!(err.contains("--plot <FILE>"), "{err}");
    let out = tumble(&["run", "--plot", "x", "--plot-format", "pdf"]);
    let err = one_line_error(&out, 2, "--plot-format pdf");
    assert!(err.contains("[possible values: svg, png]"), "{err}");
}

#[test]
fn a_reader_that_stops_early_is_not_an_error() {
    use std::io::Read;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args(["run", "--plot", "/dev/stdout", "--plot-format", "png"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut head = [0u8; 8];
    stdout.read_exact(&mut head).unwrap();
    drop(stdout);
    let out = child.wait_with_output().unwrap();
    assert_eq!(&head, b"\x89PNG\r\n\x1a\n");
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(out.stderr.is_empty(), "{}", stderr(&out));
}

/// The runtime puts `/dev/null` on a closed stdout, where a figure would vanish unseen.
#[test]
fn a_figure_for_a_closed_stdout_is_a_failure_with_a_line() {
    for command in ["run", "mc"] {
        let out = std::process::Command::new("sh")
            .args([
                "-c",
                "exec \"$0\" \"$1\" --plot /dev/stdout --plot-format svg >&-",
                env!("CARGO_BIN_EXE_tumble"),
                command,
            ])
            .output()
            .unwrap();
        let err = one_line_error(&out, 1, command);
        assert_eq!(
            err,
            "tumble: cannot write standard output: it is closed, so the output was lost\n"
        );
    }
}
