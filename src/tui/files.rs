//! The files the explorer reads and writes: preset lists, saved presets, exported CSV.
//! Every write goes through a temporary file and a rename.

use std::path::{Path, PathBuf};
use tumble_core::preset::EMBEDDED;

/// Where `p` looks for preset files and `s` saves them, relative to the working folder.
pub const PRESET_DIR: &str = "presets";

/// The embedded presets by name, then the `*.toml` files of `dir` by path, sorted.
pub fn preset_choices(dir: &Path) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| p.display().to_string())
        .collect();
    files.sort();
    EMBEDDED
        .iter()
        .map(|(name, _)| name.to_string())
        .chain(files)
        .collect()
}

/// A bare name is a file in `dir` with `extension`; anything with a folder is used as given.
pub fn target_path(name: &str, dir: &Path, extension: &str) -> PathBuf {
    let mut path = if name.contains('/') {
        PathBuf::from(name)
    } else {
        dir.join(name)
    };
    if path.extension().is_none() {
        path.set_extension(extension);
    }
    path
}

pub fn write(path: &Path, contents: &str) -> Result<(), String> {
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
    }
    tumble_core::report::write_atomically(path, contents, false)
        .map_err(|e| format!("cannot write {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bare_names_land_in_the_folder_with_an_extension() {
        let dir = Path::new("presets");
        assert_eq!(
            target_path("mine", dir, "toml"),
            PathBuf::from("presets/mine.toml")
        );
        assert_eq!(target_path("a/b.csv", dir, "csv"), PathBuf::from("a/b.csv"));
    }

    #[test]
    fn lists_embedded_presets_then_toml_files() {
        let dir = std::env::temp_dir().join(format!("tumble-tui-list-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("z.toml"), "").unwrap();
        std::fs::write(dir.join("notes.txt"), "").unwrap();
        let choices = preset_choices(&dir);
        std::fs::remove_dir_all(&dir).unwrap();
        let embedded: Vec<&str> = tumble_core::preset::EMBEDDED.iter().map(|p| p.0).collect();
        let n = embedded.len();
        assert_eq!(choices[..n], embedded[..]);
        assert_eq!(choices.len(), n + 1);
        assert!(choices[n].ends_with("z.toml"));
    }
}
