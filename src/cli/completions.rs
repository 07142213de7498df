//! `tumble completions SHELL` and `tumble man [COMMAND]`: shell completions and the manual
//! pages, generated from the command-line definition itself, so neither falls behind a flag.

use super::{Args, CliError, emit};
use clap::CommandFactory;
use clap_complete::Shell;

#[derive(Debug, Clone, clap::Args)]
pub struct CompletionsArgs {
    /// The shell to complete for.
    #[arg(value_enum)]
    pub shell: Shell,
}

pub fn completions(args: CompletionsArgs) -> Result<(), CliError> {
    let mut script = Vec::new();
    clap_complete::generate(args.shell, &mut Args::command(), "tumble", &mut script);
    emit(&String::from_utf8_lossy(&script), None, false)
}

#[derive(Debug, Clone, clap::Args)]
pub struct ManArgs {
    /// A command's own page, tumble-COMMAND(1), which the main page lists.
    pub command: Option<String>,
}

pub fn man(args: ManArgs) -> Result<(), CliError> {
    let mut tumble = Args::command();
    // Gives each command its full name, "tumble run", for its synopsis.
    tumble.build();
    let (page, title) = match args.command {
        None => (tumble, "tumble".to_string()),
        Some(name) => {
            let command = tumble.find_subcommand(&name).cloned().ok_or_else(|| {
                let names: Vec<&str> = tumble.get_subcommands().map(|c| c.get_name()).collect();
                CliError::Usage(format!(
                    "man {name}: no such command; the commands are {}",
                    names.join(", ")
                ))
            })?;
            (command, format!("tumble-{name}"))
        }
    };
    let mut roff = Vec::new();
    clap_mangen::Man::new(page)
        .title(title)
        .source(concat!("tumble ", env!("CARGO_PKG_VERSION")))
        .render(&mut roff)
        .expect("writing to memory cannot fail");
    emit(&String::from_utf8_lossy(&roff), None, false)
}
