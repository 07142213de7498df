//! The terminal explorer (issue 3). Until it exists, prints the summary table.

use crate::cli::{CliError, TuiArgs};

pub fn open(args: TuiArgs) -> Result<(), CliError> {
    let _ = args.ascii;
    crate::cli::run::run(crate::cli::run::RunArgs {
        preset: args.preset,
        ..Default::default()
    })
}
