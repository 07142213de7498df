//! The `tumble` binary: parses the command line and hands over to `cli` or `tui`.

mod cli;
mod tui;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = cli::Args::parse();
    match cli::dispatch(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tumble: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
