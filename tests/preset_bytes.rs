//! The preset reader on arbitrary bytes (cargo-fuzz needs a nightly toolchain): it never
//! panics, and its message is short whatever the file holds.

use proptest::prelude::*;
use std::io::Write;

/// Bytes that are mostly preset-like, so that the parser gets past the first line.
fn preset_like() -> impl Strategy<Value = Vec<u8>> {
    let piece = prop_oneof![
        Just(b"[rocket]\n".to_vec()),
        Just(b"[initial]\n".to_vec()),
        Just(b"[run]\n".to_vec()),
        Just(b"alpha_deg = ".to_vec()),
        Just(b"model = \"".to_vec()),
        Just(b"mass_kg = 1e308\n".to_vec()),
        Just(b"\"\n".to_vec()),
        Just(b"\\u0000".to_vec()),
        Just(b"= = =".to_vec()),
        proptest::collection::vec(any::<u8>(), 0..40),
    ];
    proptest::collection::vec(piece, 0..20).prop_map(|p| p.concat())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn any_bytes_load_or_fail_with_a_short_message(
        bytes in prop_oneof![proptest::collection::vec(any::<u8>(), 0..2000), preset_like()]
    ) {
        let mut file = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
        file.write_all(&bytes).unwrap();
        let path = file.path().to_str().unwrap().to_string();
        if let Err(e) = tumble_core::preset::load(&path) {
            let line = tumble_core::report::one_line(&e.to_string());
            prop_assert!(!line.contains('\n') && !line.contains('\0'));
            // The path, the TOML message and at most one quoted cut of the input.
            prop_assert!(line.chars().count() < path.len() + 900, "{line}");
        }
    }
}
