use super::*;
use std::os::unix::fs::{FileTypeExt, PermissionsExt, symlink};

fn mode(path: &Path) -> u32 {
    fs::metadata(path).unwrap().permissions().mode() & 0o7777
}

/// The names in `dir`, sorted: a write must leave no temporary file behind.
fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn replaces_a_file_whole_and_leaves_nothing_else() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.csv");
    write_atomically(&path, "old", false).unwrap();
    write_atomically(&path, "new contents", false).unwrap();
    assert_eq!(fs::read_to_string(&path).unwrap(), "new contents");
    assert_eq!(names(dir.path()), ["out.csv"]);
}

#[test]
fn keeps_the_permissions_of_the_file_it_replaces() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("private.csv");
    fs::write(&path, "old").unwrap();
    fs::set_permissions(&path, Permissions::from_mode(0o600)).unwrap();
    write_atomically(&path, "new", false).unwrap();
    assert_eq!(mode(&path), 0o600);
    fs::set_permissions(&path, Permissions::from_mode(0o664)).unwrap();
    write_atomically(&path, "newer", false).unwrap();
    assert_eq!(mode(&path), 0o664);
}

#[test]
fn a_new_file_is_not_private_to_the_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("new.csv");
    write_atomically(&path, "x", false).unwrap();
    // 0666 less the umask; tempfile alone would give 0600.
    assert_ne!(mode(&path), 0o600, "{:o}", mode(&path));
    assert_eq!(mode(&path) & 0o400, 0o400);
}

#[test]
fn a_read_only_file_is_kept_unless_forced() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("locked.csv");
    fs::write(&path, "old").unwrap();
    fs::set_permissions(&path, Permissions::from_mode(0o444)).unwrap();
    let e = write_atomically(&path, "new", false).unwrap_err();
    assert!(
        matches!(e, WriteError::ReadOnly { .. }) && e.is_refusal(),
        "{e}"
    );
    assert!(check(&path, false).is_err());
    assert_eq!(fs::read_to_string(&path).unwrap(), "old");
    write_atomically(&path, "new", true).unwrap();
    assert_eq!(fs::read_to_string(&path).unwrap(), "new");
    assert_eq!(mode(&path), 0o444);
}

#[test]
fn a_symlink_is_followed_to_the_file_it_names() {
    let dir = tempfile::tempdir().unwrap();
    let (target, link) = (dir.path().join("target.csv"), dir.path().join("link.csv"));
    fs::write(&target, "old").unwrap();
    symlink("target.csv", &link).unwrap();
    write_atomically(&link, "new", false).unwrap();
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(fs::read_to_string(&target).unwrap(), "new");
    // A dangling link names the file to create.
    let (later, dangling) = (dir.path().join("later.csv"), dir.path().join("d.csv"));
    symlink(&later, &dangling).unwrap();
    write_atomically(&dangling, "made", false).unwrap();
    assert_eq!(fs::read_to_string(&later).unwrap(), "made");
    assert_eq!(
        names(dir.path()),
        ["d.csv", "later.csv", "link.csv", "target.csv"]
    );
}

#[test]
fn a_device_is_written_directly_not_replaced() {
    write_atomically(Path::new("/dev/null"), "gone", false).unwrap();
    let m = fs::metadata("/dev/null").unwrap();
    assert!(m.file_type().is_char_device());
    let e = write_atomically(Path::new("/dev/full"), "x", false).unwrap_err();
    assert!(
        !e.is_refusal() && e.to_string().contains("No space left"),
        "{e}"
    );
    assert!(!e.to_string().contains("os error"), "{e}");
}

#[test]
fn a_fifo_is_written_directly() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(
        made.is_ok_and(|s| s.success()),
        "mkfifo (coreutils) could not make {}",
        fifo.display()
    );
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
    };
    write_atomically(&fifo, "through the pipe", false).unwrap();
    assert_eq!(reader.join().unwrap(), "through the pipe");
    assert!(fs::metadata(&fifo).unwrap().file_type().is_fifo());
}

#[test]
fn an_anonymous_pipe_named_through_proc_is_written_directly() {
    use std::os::fd::AsRawFd;
    let (mut reader, writer) = std::io::pipe().unwrap();
    // What `/dev/stdout` leads to when stdout is a pipe: a link to `pipe:[inode]`.
    let path = PathBuf::from(format!("/proc/self/fd/{}", writer.as_raw_fd()));
    let link = fs::read_link(&path).unwrap();
    assert!(
        link.to_string_lossy().starts_with("pipe:"),
        "{}",
        link.display()
    );
    write_atomically(&path, "through /proc", false).unwrap();
    check(&path, false).unwrap();
    drop(writer);
    let mut read = String::new();
    std::io::Read::read_to_string(&mut reader, &mut read).unwrap();
    assert_eq!(read, "through /proc");
}

#[test]
fn a_pipe_its_reader_closed_is_not_an_error() {
    use std::os::fd::AsRawFd;
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let path = PathBuf::from(format!("/proc/self/fd/{}", writer.as_raw_fd()));
    write_atomically(&path, "nobody reads this", false).unwrap();
}

#[test]
fn the_temporary_name_is_short_and_unpredictable() {
    let dir = tempfile::tempdir().unwrap();
    let long = dir.path().join(format!("{}.csv", "n".repeat(246)));
    write_atomically(&long, "fits", false).unwrap();
    assert_eq!(fs::read_to_string(&long).unwrap(), "fits");
    // A link planted at the old predictable name is never written through.
    let victim = dir.path().join("victim.txt");
    fs::write(&victim, "safe").unwrap();
    let planted = dir
        .path()
        .join(format!(".out.csv.{}.tmp.csv", std::process::id()));
    symlink(&victim, &planted).unwrap();
    let out = dir.path().join("out.csv");
    write_atomically(&out, "data", false).unwrap();
    assert_eq!(fs::read_to_string(&victim).unwrap(), "safe");
    assert!(!fs::symlink_metadata(&out).unwrap().file_type().is_symlink());
}

#[test]
fn missing_folders_and_folders_are_refused_before_writing() {
    let dir = tempfile::tempdir().unwrap();
    let e = check(&dir.path().join("no/such/out.csv"), false).unwrap_err();
    assert!(matches!(e, WriteError::NoFolder { .. }), "{e}");
    assert!(e.to_string().contains("does not exist"), "{e}");
    let e = write_atomically(dir.path(), "x", false).unwrap_err();
    assert!(matches!(e, WriteError::NotAFile { .. }), "{e}");
    assert!(names(dir.path()).is_empty());
}

#[test]
fn same_file_sees_through_links_and_dots() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.toml");
    fs::write(&a, "").unwrap();
    symlink(&a, dir.path().join("l.toml")).unwrap();
    assert!(same_file(&a, &dir.path().join("./l.toml")));
    assert!(!same_file(&a, &dir.path().join("b.toml")));
}

#[test]
fn a_file_with_hard_links_is_rewritten_in_place_so_every_link_sees_it() {
    use std::os::unix::fs::MetadataExt;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.csv");
    let other = dir.path().join("other-name.csv");
    fs::write(&path, "old, and longer than what replaces it").unwrap();
    fs::hard_link(&path, &other).unwrap();
    let inode = fs::metadata(&path).unwrap().ino();
    write_atomically(&path, "new", false).unwrap();
    assert_eq!(fs::read_to_string(&other).unwrap(), "new");
    assert_eq!(fs::metadata(&path).unwrap().ino(), inode);
    assert_eq!(fs::metadata(&path).unwrap().nlink(), 2);
    assert_eq!(names(dir.path()), ["other-name.csv", "out.csv"]);
}
