//! Where a command's output goes: stdout, or files written whole through
//! [`tumble_core::report::write_atomically`], each checked before any run starts.

use super::CliError;
use std::io::Write;
use std::path::Path;
use tumble_core::report::{self, WriteError};

/// The files one command writes, and whether read-only ones may be replaced.
#[derive(Debug, Clone, Copy, Default)]
pub struct Outputs<'a> {
    pub out: Option<&'a Path>,
    pub plot: Option<&'a Path>,
    pub force: bool,
}

impl Outputs<'_> {
    /// Refuses, before any work, an output that is the preset being read, the two outputs
    /// naming one file, and a path that cannot be written (no folder, read-only, a folder).
    pub fn check(&self, preset: &str) -> Result<(), CliError> {
        let named = [("--out", self.out), ("--plot", self.plot)];
        for (flag, path) in named.iter().filter_map(|(f, p)| p.map(|p| (*f, p))) {
            if report::file::same_file(path, Path::new(preset)) {
                return Err(CliError::Usage(format!(
                    "{flag} {}: the same file as the preset {}, which would be lost",
                    report::quote(&path.display().to_string()),
                    report::quote(preset)
                )));
            }
            report::file::check(path, self.force).map_err(CliError::File)?;
        }
        if let (Some(out), Some(plot)) = (self.out, self.plot)
            && (out == plot || report::file::same_file(out, plot))
        {
            return Err(CliError::Usage(format!(
                "--plot {}: the same file as --out; give each its own",
                report::quote(&plot.display().to_string())
            )));
        }
        Ok(())
    }

    /// Prints `text` to stdout, or writes it to `--out` whole; leaves it out when the figure
    /// takes stdout and there is no `--out`.
    pub fn emit(&self, text: &str) -> Result<(), CliError> {
        if self.out.is_none() && leaves_stdout_to_the_figure(self.plot)? {
            return Ok(());
        }
        emit(text, self.out, self.force)
    }
}

/// Prints `text` to stdout, or writes it to `out` whole (never a half-written file).
pub fn emit(text: &str, out: Option<&Path>, force: bool) -> Result<(), CliError> {
    match out {
        Some(path) => report::write_atomically(path, text, force).map_err(CliError::File),
        None => print(text),
    }
}

/// Writes `bytes` to `path` whole (a figure).
pub fn emit_bytes(bytes: &[u8], path: &Path, force: bool) -> Result<(), CliError> {
    report::write_atomically(path, bytes, force).map_err(CliError::File)
}

/// Whether stdout is left to the figure ([`figure_takes_stdout`]); an error when that stdout
/// is closed, where the figure would go to the `/dev/null` Rust's runtime puts there.
pub fn leaves_stdout_to_the_figure(plot: Option<&Path>) -> Result<bool, CliError> {
    if !plot.is_some_and(figure_takes_stdout) {
        return Ok(false);
    }
    if !stdout_is_open() {
        return Err(closed_stdout());
    }
    Ok(true)
}

/// Whether `--plot path` is stdout itself (`/dev/stdout`, `/dev/fd/1`, the file stdout is
/// redirected to) while stdout is not a terminal: the figure is then all that goes there, since
/// a table around it would spoil the SVG or PNG a pipe reads. On a terminal both are shown.
fn figure_takes_stdout(path: &Path) -> bool {
    use std::io::IsTerminal;
    use std::os::fd::AsFd;
    use std::os::unix::fs::MetadataExt;
    let stdout = std::io::stdout();
    if stdout.is_terminal() {
        return false;
    }
    let Ok(fd) = stdout.as_fd().try_clone_to_owned() else {
        return false;
    };
    match (std::fs::File::from(fd).metadata(), std::fs::metadata(path)) {
        (Ok(out), Ok(plot)) => out.dev() == plot.dev() && out.ino() == plot.ino(),
        _ => false,
    }
}

fn print(text: &str) -> Result<(), CliError> {
    let failed = |reason: String| {
        CliError::File(WriteError::Io {
            path: "standard output".into(),
            reason,
        })
    };
    // Rust's stdout drops writes to a closed descriptor silently; the output would be lost.
    if !stdout_is_open() {
        return Err(closed_stdout());
    }
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        // A closed pipe (`| head`) is the reader's choice, not an error.
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(failed(e.to_string())),
        _ => Ok(()),
    }
}

fn closed_stdout() -> CliError {
    CliError::File(WriteError::Io {
        path: "standard output".into(),
        reason: "it is closed, so the output was lost".into(),
    })
}

/// Whether stdout leads somewhere. Rust's runtime opens `/dev/null` read-write on a descriptor
/// the shell closed (`>&-`), where a redirection (`>/dev/null`) opens it write-only: that
/// difference, read from /proc, is what a closed stdout looks like from inside.
fn stdout_is_open() -> bool {
    let is_null = std::fs::read_link("/proc/self/fd/1").is_ok_and(|p| p == Path::new("/dev/null"));
    if !is_null {
        return true;
    }
    let flags = std::fs::read_to_string("/proc/self/fdinfo/1")
        .ok()
        .and_then(|info| {
            let line = info.lines().find(|l| l.starts_with("flags:"))?;
            u32::from_str_radix(line["flags:".len()..].trim(), 8).ok()
        });
    // O_ACCMODE = 3, O_RDWR = 2.
    flags.is_none_or(|f| f & 3 != 2)
}
