//! The `tumble` binary: parses the command line and hands over to the explorer or to a
//! headless command.

use clap::Parser;
use clap::error::ErrorKind;
use std::io::Write;
use std::process::ExitCode;
use tumble::cli::{self, Args, Command, TuiArgs};
use tumble::tui;

fn main() -> ExitCode {
    let args = match Args::try_parse() {
        Ok(args) => args,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            // Help goes to stdout; when that fails (a full disk, a closed pipe) say so.
            return match e.print() {
                Ok(()) => ExitCode::SUCCESS,
                Err(why) => fail(&format!("cannot write standard output: {why}"), 1),
            };
        }
        Err(e) => {
            // One line, like every other error: clap's first paragraph, which names the flag,
            // without the usage that follows it.
            let text = e.to_string();
            let first = text.split("\n\n").next().unwrap_or_default();
            let line = first.lines().map(str::trim).collect::<Vec<_>>().join(" ");
            let line = format!("{} (see tumble --help)", line.trim_start_matches("error: "));
            return fail(&line, 2);
        }
    };
    // `tumble --ascii` and `tumble tui --ascii` both draw in ASCII.
    let ascii = args.ascii;
    let outcome = match args.command {
        None => explore(TuiArgs {
            ascii,
            ..TuiArgs::default()
        }),
        Some(Command::Tui(a)) => explore(TuiArgs {
            ascii: a.ascii || ascii,
            ..a
        }),
        Some(Command::Headless(_)) if ascii => Err((
            "--ascii is for the explorer (tumble --ascii, tumble tui --ascii); the other \
             commands print plain text already"
                .to_string(),
            2,
        )),
        Some(Command::Headless(command)) => {
            cli::interrupt::install();
            cli::dispatch(command).map_err(|e| (e.to_string(), e.exit_code()))
        }
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err((message, code)) => fail(&message, code),
    }
}

/// Prints `message` as one line on stderr, if stderr takes it, and exits with `code`: a
/// stderr that cannot be written changes nothing about why the command failed.
fn fail(message: &str, code: u8) -> ExitCode {
    let line = tumble_core::report::one_line(message);
    let _ = writeln!(std::io::stderr(), "tumble: {line}");
    ExitCode::from(code)
}

fn explore(args: TuiArgs) -> Result<(), (String, u8)> {
    let options = tui::Options {
        preset: args.preset,
        ascii: args.ascii,
    };
    tui::open(options).map_err(|e| (e.to_string(), e.exit_code()))
}
