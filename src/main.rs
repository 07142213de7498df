//! The `tumble` binary: parses the command line and hands over to `cli` or `tui`.

mod cli;
mod tui;

use clap::Parser;
use clap::error::ErrorKind;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = match cli::Args::try_parse() {
        Ok(args) => args,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            e.exit()
        }
        Err(e) => {
            // One line, like every other error (DESIGN.md): clap's first paragraph, which names
            // the flag, without the usage that follows it.
            let text = e.to_string();
            let first = text.split("\n\n").next().unwrap_or_default();
            let line = first.lines().map(str::trim).collect::<Vec<_>>().join(" ");
            eprintln!(
                "tumble: {} (see tumble --help)",
                line.trim_start_matches("error: ")
            );
            return ExitCode::from(2);
        }
    };
    match cli::dispatch(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tumble: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
