//! `tumble map` (issue 4): not built yet.

use super::CliError;

#[derive(Debug, Clone, clap::Args)]
pub struct MapArgs {
    /// An embedded preset name or a path to a preset file.
    #[arg(default_value = tumble::preset::DEFAULT_PRESET)]
    pub preset: String,
}

pub fn run(_args: MapArgs) -> Result<(), CliError> {
    Err(CliError::Usage("tumble map is not built yet".into()))
}
