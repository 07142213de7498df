//! Reading a preset file: only a regular file, and only as much as a preset can need, so that
//! a FIFO does not block and `/dev/zero` does not fill the memory.

use super::InputError;
use std::io::Read;
use std::path::Path;

/// Largest preset file read: a preset is a few kilobytes, so this is generous.
pub const MAX_PRESET_BYTES: u64 = 1 << 20;

/// The text of the preset file at `path`; `shown` names it in messages.
pub fn read_preset(path: &Path, shown: &str) -> Result<String, InputError> {
    let fail = |reason: String| InputError::Unreadable {
        path: shown.to_string(),
        reason,
    };
    let io = |e: std::io::Error| fail(e.kind().to_string());
    // Checked before opening: opening a FIFO for reading waits for a writer.
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(fail(format!("{}, not a regular file", kind(&meta))));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(io)?
        .take(MAX_PRESET_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_PRESET_BYTES {
        return Err(fail(format!(
            "larger than {} MiB, which no preset needs",
            MAX_PRESET_BYTES >> 20
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        fail(format!(
            "not UTF-8 text (byte {} is not)",
            e.utf8_error().valid_up_to() + 1
        ))
    })
}

fn kind(meta: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_dir() {
        "a folder"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else {
        "a socket"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fifo_and_devices_are_refused_without_reading() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("p.toml");
        if std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .is_ok_and(|s| s.success())
        {
            // Would block forever if it were opened.
            let e = read_preset(&fifo, "p.toml").unwrap_err().to_string();
            assert!(e.contains("a FIFO, not a regular file"), "{e}");
        }
        let e = read_preset(Path::new("/dev/zero"), "/dev/zero")
            .unwrap_err()
            .to_string();
        assert!(e.contains("character device"), "{e}");
        let e = read_preset(dir.path(), "dir").unwrap_err().to_string();
        assert!(e.contains("a folder"), "{e}");
    }

    #[test]
    fn a_file_larger_than_the_bound_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let big = dir.path().join("big.toml");
        std::fs::write(&big, vec![b'#'; MAX_PRESET_BYTES as usize + 1]).unwrap();
        let e = read_preset(&big, "big.toml").unwrap_err().to_string();
        assert!(e.contains("larger than 1 MiB"), "{e}");
        std::fs::write(&big, [b'a', 0xff]).unwrap();
        let e = read_preset(&big, "big.toml").unwrap_err().to_string();
        assert!(e.contains("not UTF-8"), "{e}");
    }
}
