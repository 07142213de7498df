//! Files written whole or not at all. A regular file (or a new one) is written to a temporary
//! file beside it, made with an unpredictable name and exclusive creation, given the old
//! file's permissions (and, when root writes, its owner), synced and renamed over it; on any
//! failure the temporary file is removed and the old file is untouched. A file with other
//! hard links is rewritten in place from the complete temporary copy instead, so the links
//! stay one file. A symlink is followed to the file it names. A
//! character device or a FIFO (`/dev/null`, `/dev/stdout`, a pipe) is written directly, never
//! replaced; a reader that closes such a pipe early is not an error.

use std::fs::{self, File, Permissions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Why a file cannot be written. Refusals ([`WriteError::is_refusal`]) are found before any
/// byte is written, by [`check`] as well as by [`write_atomically`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum WriteError {
    #[error("{path}: the file is read-only, so it was kept")]
    ReadOnly { path: String },
    /// Writable by someone, not by this user (another's 0600 file in a shared folder).
    #[error("{path}: this user may not write the file, so it was kept")]
    NotWritable { path: String },
    #[error("{path}: the folder {folder} does not exist")]
    NoFolder { path: String, folder: String },
    #[error("{path}: {what}, not a file")]
    NotAFile { path: String, what: &'static str },
    #[error("{path}: cannot create a file in {folder}: {reason}")]
    Folder {
        path: String,
        folder: String,
        reason: String,
    },
    #[error("{path}: {reason}")]
    Io { path: String, reason: String },
}

impl WriteError {
    /// Whether the path itself is unusable (bad input), rather than the write failing.
    pub fn is_refusal(&self) -> bool {
        !matches!(self, WriteError::Io { .. })
    }
}

/// Where the bytes go once symlinks are followed.
enum Target {
    /// A character device or FIFO, opened and written as it is.
    Direct(PathBuf),
    /// A regular file, or none yet: replaced through a temporary file in `folder`.
    Replace {
        path: PathBuf,
        folder: PathBuf,
        permissions: Option<Permissions>,
        old: Option<Old>,
    },
}

/// What of an existing file its replacement keeps besides the mode.
#[derive(Clone, Copy)]
struct Old {
    uid: u32,
    gid: u32,
    /// Other hard links name the same file: it is rewritten in place, after a complete
    /// temporary copy, so that every link sees the new contents.
    linked: bool,
}

/// Checks everything [`write_atomically`] would, short of writing: the folder exists and takes
/// new files, the path is not a folder, and a read-only file, or one this user may not write,
/// is only replaced with `force`.
pub fn check(path: &Path, force: bool) -> Result<(), WriteError> {
    prepare(path, force).map(drop)
}

/// Writes `contents` to `path` whole or not at all (see the module comment). A read-only file
/// is refused unless `force`.
pub fn write_atomically(
    path: &Path,
    contents: impl AsRef<[u8]>,
    force: bool,
) -> Result<(), WriteError> {
    let io = |e: std::io::Error| WriteError::Io {
        path: path.display().to_string(),
        reason: plain(&e),
    };
    match prepare(path, force)? {
        Target::Direct(device) => {
            let mut file = fs::OpenOptions::new()
                .write(true)
                .open(device)
                .map_err(io)?;
            match file
                .write_all(contents.as_ref())
                .and_then(|()| file.flush())
            {
                // A reader that closes its pipe early (`| head`) chose to read no more.
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
                other => other.map_err(io),
            }
        }
        Target::Replace {
            path: target,
            folder,
            permissions,
            old,
        } => {
            let tmp = temporary(&folder, permissions.as_ref()).map_err(io)?;
            let pending = Pending::register(tmp.path()).map_err(io)?;
            // `fill` consumes the temporary file: renamed, or removed on its error.
            let filled = fill(tmp, contents.as_ref(), permissions, old, &target);
            drop(pending);
            filled.map_err(io)?;
            // The rename is durable once the folder is synced; a failure here loses nothing.
            let _ = File::open(&folder).and_then(|d| d.sync_all());
            Ok(())
        }
    }
}

/// [`write_atomically`] for a writer that streams more than fits in memory: `write` fills the
/// file at the path it is given (the temporary file, or the device itself), then the
/// temporary file takes the old permissions, is synced and renamed. On an error of `write` or
/// of the rename, the temporary file is removed and the old file is untouched.
pub fn write_with<E: From<WriteError>>(
    path: &Path,
    force: bool,
    write: impl FnOnce(&Path) -> Result<(), E>,
) -> Result<(), E> {
    let io = |e: std::io::Error| WriteError::Io {
        path: path.display().to_string(),
        reason: plain(&e),
    };
    match prepare(path, force)? {
        Target::Direct(device) => write(&device),
        Target::Replace {
            path: target,
            folder,
            permissions,
            old,
        } => {
            let tmp = temporary(&folder, permissions.as_ref()).map_err(io)?;
            let pending = Pending::register(tmp.path()).map_err(io)?;
            let written = write(tmp.path());
            let finished = match written {
                Ok(()) => finish(tmp, permissions, old, &target).map_err(|e| E::from(io(e))),
                Err(e) => Err(e),
            };
            drop(pending);
            finished?;
            let _ = File::open(&folder).and_then(|d| d.sync_all());
            Ok(())
        }
    }
}

fn fill(
    mut tmp: tempfile::NamedTempFile,
    contents: &[u8],
    permissions: Option<Permissions>,
    old: Option<Old>,
    target: &Path,
) -> std::io::Result<()> {
    tmp.write_all(contents)?;
    finish(tmp, permissions, old, target)
}

/// Gives the filled temporary file the old mode and owner, syncs it and renames it over
/// `target`; a file with other hard links is rewritten in place instead.
fn finish(
    tmp: tempfile::NamedTempFile,
    permissions: Option<Permissions>,
    old: Option<Old>,
    target: &Path,
) -> std::io::Result<()> {
    if let Some(old) = old {
        if old.linked {
            return rewrite_in_place(tmp, target);
        }
        // Only root may give a file away; anyone else's replacement is theirs, as a new file
        // they wrote would be.
        let _ = std::os::unix::fs::fchown(tmp.as_file(), Some(old.uid), Some(old.gid));
    }
    if let Some(p) = permissions {
        // Exactly the old mode, which the umask (or a change of owner) may have narrowed.
        tmp.as_file().set_permissions(p)?;
    }
    tmp.as_file().sync_all()?;
    tmp.persist(target).map_err(|e| e.error)?;
    Ok(())
}

/// Copies the complete temporary file over `target`'s contents, keeping its inode (so its
/// links, mode and owner). Should the copy fail, the temporary file is kept and named in the
/// error, so the output is not lost with the old contents.
fn rewrite_in_place(tmp: tempfile::NamedTempFile, target: &Path) -> std::io::Result<()> {
    tmp.as_file().sync_all()?;
    let copied = File::open(tmp.path()).and_then(|mut from| {
        let mut to = fs::OpenOptions::new()
            .write(true)
            .truncate(true)
            .open(target)?;
        std::io::copy(&mut from, &mut to)?;
        to.sync_all()
    });
    match copied {
        Ok(()) => Ok(()),
        Err(e) => {
            let (_, kept) = tmp.keep().map_err(|k| k.error)?;
            Err(std::io::Error::new(
                e.kind(),
                format!(
                    "{} (the complete output is in {})",
                    plain(&e),
                    kept.display()
                ),
            ))
        }
    }
}

/// Whether two paths name the same existing file (through links, `.` and `..`).
pub fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (fs::metadata(a), fs::metadata(b)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

/// Removes every temporary file still being written and makes new writes fail: for a signal
/// handler that is about to end the process.
pub fn remove_unfinished() {
    let mut pending = PENDING.lock().unwrap_or_else(|e| e.into_inner());
    pending.closed = true;
    for path in pending.paths.drain(..) {
        let _ = fs::remove_file(path);
    }
}

fn prepare(path: &Path, force: bool) -> Result<Target, WriteError> {
    let shown = || path.display().to_string();
    // Through the kernel's own links first: `/dev/stdout` on a pipe ends in
    // `/proc/self/fd/1 -> pipe:[…]`, a name no folder holds, which only opening it resolves.
    if let Ok(m) = fs::metadata(path)
        && is_device_or_fifo(&m)
    {
        return Ok(Target::Direct(path.to_path_buf()));
    }
    let target = follow_links(path).map_err(|e| WriteError::Io {
        path: shown(),
        reason: plain(&e),
    })?;
    let folder = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let existing = match fs::metadata(&target) {
        Ok(m) if is_device_or_fifo(&m) => return Ok(Target::Direct(target)),
        Ok(m) if m.is_dir() => {
            return Err(WriteError::NotAFile {
                path: shown(),
                what: "a folder",
            });
        }
        Ok(m) if !m.is_file() => {
            return Err(WriteError::NotAFile {
                path: shown(),
                what: "a block device or socket",
            });
        }
        Ok(m) if m.permissions().readonly() && !force => {
            return Err(WriteError::ReadOnly { path: shown() });
        }
        // The folder's permission alone decides a rename: without this, a user could replace
        // a file it may not even open, where `>` would be refused.
        Ok(_) if !force && may_not_write(&target) => {
            return Err(WriteError::NotWritable { path: shown() });
        }
        Ok(m) => Some(m),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            if !folder.is_dir() {
                return Err(WriteError::NoFolder {
                    path: shown(),
                    folder: folder.display().to_string(),
                });
            }
            None
        }
        Err(e) => {
            return Err(WriteError::Io {
                path: shown(),
                reason: plain(&e),
            });
        }
    };
    // The one sure test that the folder takes a new file is making one.
    let probe = temporary(&folder, None).map_err(|e| WriteError::Folder {
        path: shown(),
        folder: folder.display().to_string(),
        reason: plain(&e),
    })?;
    let pending = Pending::register(probe.path());
    drop(probe);
    drop(pending);
    use std::os::unix::fs::MetadataExt;
    Ok(Target::Replace {
        path: target,
        folder,
        permissions: existing.as_ref().map(fs::Metadata::permissions),
        old: existing.map(|m| Old {
            uid: m.uid(),
            gid: m.gid(),
            linked: m.nlink() > 1,
        }),
    })
}

/// `path` with every symlink along its last component followed, even to a file that does not
/// exist yet (a dangling link names the file to create).
fn follow_links(path: &Path) -> std::io::Result<PathBuf> {
    let mut current = path.to_path_buf();
    for _ in 0..40 {
        match fs::symlink_metadata(&current) {
            Ok(m) if m.file_type().is_symlink() => {
                let next = fs::read_link(&current)?;
                current = match current.parent() {
                    Some(dir) if next.is_relative() => dir.join(next),
                    _ => next,
                };
            }
            _ => return Ok(current),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// A new file in `folder` with a short random name, so that any legal target name fits.
fn temporary(
    folder: &Path,
    permissions: Option<&Permissions>,
) -> std::io::Result<tempfile::NamedTempFile> {
    use std::os::unix::fs::PermissionsExt;
    let mut builder = tempfile::Builder::new();
    builder.prefix(".tumble-").suffix(".tmp");
    // A new file gets the usual mode less the umask, as any program's output would.
    builder.permissions(
        permissions
            .cloned()
            .unwrap_or_else(|| Permissions::from_mode(0o666)),
    );
    builder.tempfile_in(folder)
}

/// Whether opening the regular file `path` for writing (not truncating it) is denied.
fn may_not_write(path: &Path) -> bool {
    fs::OpenOptions::new()
        .write(true)
        .open(path)
        .is_err_and(|e| e.kind() == std::io::ErrorKind::PermissionDenied)
}

fn is_device_or_fifo(m: &fs::Metadata) -> bool {
    use std::os::unix::fs::FileTypeExt;
    m.file_type().is_char_device() || m.file_type().is_fifo()
}

/// An I/O error as a person reads it: "Permission denied", not `Os { code: 13, .. }`.
fn plain(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.find(" (os error") {
        Some(i) => text[..i].to_string(),
        None => text,
    }
}

struct Registry {
    paths: Vec<PathBuf>,
    closed: bool,
}

static PENDING: Mutex<Registry> = Mutex::new(Registry {
    paths: Vec::new(),
    closed: false,
});

/// A temporary file [`remove_unfinished`] removes if the process is stopped while it exists.
struct Pending(PathBuf);

impl Pending {
    fn register(path: &Path) -> std::io::Result<Self> {
        let mut pending = PENDING.lock().unwrap_or_else(|e| e.into_inner());
        if pending.closed {
            return Err(std::io::Error::other("interrupted"));
        }
        pending.paths.push(path.to_path_buf());
        Ok(Pending(path.to_path_buf()))
    }
}

impl Drop for Pending {
    fn drop(&mut self) {
        let mut pending = PENDING.lock().unwrap_or_else(|e| e.into_inner());
        pending.paths.retain(|p| p != &self.0);
    }
}

#[cfg(test)]
#[path = "file_tests.rs"]
mod tests;
