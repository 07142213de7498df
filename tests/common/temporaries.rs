//! What a failed or interrupted write may leave behind in a folder.

use std::fs;
use std::path::Path;

/// The names in `dir` that look like a temporary file.
pub fn temporaries(dir: &Path) -> Vec<String> {
    temporaries_larger_than(dir, 0).0
}

/// The temporary files in `dir`, and whether one has more than `bytes` in it.
pub fn temporaries_larger_than(dir: &Path, bytes: u64) -> (Vec<String>, bool) {
    let mut names = Vec::new();
    let mut large = false;
    for entry in fs::read_dir(dir).unwrap().flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.contains("tmp") {
            large |= entry.metadata().is_ok_and(|m| m.len() > bytes);
            names.push(name);
        }
    }
    (names, large)
}
