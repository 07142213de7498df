//! Where a figure goes and in which format: the `--plot` name's extension, or `--plot-format`
//! for a name without one (`/dev/stdout`, a named pipe).

use crate::cli::CliError;
use std::path::{Path, PathBuf};
use tumble_core::report::quote;

/// A figure's file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PlotFormat {
    Svg,
    Png,
}

impl PlotFormat {
    fn name(self) -> &'static str {
        match self {
            PlotFormat::Svg => "svg",
            PlotFormat::Png => "png",
        }
    }

    /// The format a file name's extension names, in any case.
    fn of_name(path: &Path) -> Option<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("svg") => Some(PlotFormat::Svg),
            Some("png") => Some(PlotFormat::Png),
            _ => None,
        }
    }
}

/// A `--plot` path with the format it is drawn in.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Target {
    pub path: PathBuf,
    pub format: PlotFormat,
}

impl Target {
    /// The target of `--plot path [--plot-format format]`, checked before any run so that a
    /// typo costs nothing. The flag chooses when the name has no `.svg` or `.png`; when it has
    /// one, the flag must agree with it, since a PNG in a file named `.svg` would mislead.
    pub fn new(path: &Path, format: Option<PlotFormat>) -> Result<Self, CliError> {
        let shown = || quote(&path.display().to_string());
        let format = match (PlotFormat::of_name(path), format) {
            (Some(named), Some(chosen)) if named != chosen => {
                return Err(CliError::Usage(format!(
                    "--plot-format {}: --plot {} names a .{} file; drop --plot-format or make \
                     them agree",
                    chosen.name(),
                    shown(),
                    named.name()
                )));
            }
            (Some(named), _) => named,
            (None, Some(chosen)) => chosen,
            (None, None) => {
                return Err(CliError::Usage(format!(
                    "--plot {}: the file name must end in .svg or .png, or --plot-format svg|png \
                     must say which (e.g. for /dev/stdout)",
                    shown()
                )));
            }
        };
        Ok(Target {
            path: path.to_path_buf(),
            format,
        })
    }

    /// [`Target::new`] for an optional `--plot`.
    pub fn of(path: Option<&Path>, format: Option<PlotFormat>) -> Result<Option<Self>, CliError> {
        path.map(|p| Target::new(p, format)).transpose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn format(path: &str, flag: Option<PlotFormat>) -> Result<PlotFormat, String> {
        Target::new(Path::new(path), flag)
            .map(|t| t.format)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn the_extension_chooses_in_any_case() {
        assert_eq!(format("a/fig.svg", None), Ok(PlotFormat::Svg));
        assert_eq!(format("fig.PNG", None), Ok(PlotFormat::Png));
        assert_eq!(
            format("fig.Svg", Some(PlotFormat::Svg)),
            Ok(PlotFormat::Svg)
        );
    }

    #[test]
    fn the_flag_chooses_for_a_name_without_an_extension() {
        assert_eq!(
            format("/dev/stdout", Some(PlotFormat::Svg)),
            Ok(PlotFormat::Svg)
        );
        assert_eq!(format("pipe", Some(PlotFormat::Png)), Ok(PlotFormat::Png));
        assert_eq!(
            format("fig.pdf", Some(PlotFormat::Png)),
            Ok(PlotFormat::Png)
        );
    }

    #[test]
    fn no_format_at_all_is_refused_with_both_ways_out() {
        let e = format("/dev/stdout", None).unwrap_err();
        assert_eq!(
            e,
            "--plot /dev/stdout: the file name must end in .svg or .png, or --plot-format \
             svg|png must say which (e.g. for /dev/stdout)"
        );
    }

    #[test]
    fn a_flag_against_the_extension_is_refused() {
        let e = format("fig.png", Some(PlotFormat::Svg)).unwrap_err();
        assert_eq!(
            e,
            "--plot-format svg: --plot fig.png names a .png file; drop --plot-format or make \
             them agree"
        );
    }
}
