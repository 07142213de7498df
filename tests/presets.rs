//! Shipped presets load; invalid fixtures are refused with a message naming their field;
//! `--set` validates like the file; saving never leaves a half-written file.

use tumble_core::model::Inputs;
use tumble_core::preset::{self, EMBEDDED, apply_overrides, fields, parse, to_toml};
use tumble_core::report;

#[test]
fn every_shipped_preset_loads_from_the_binary_and_from_its_file() {
    let files: Vec<_> = std::fs::read_dir("presets")
        .expect("presets folder")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    assert_eq!(
        files.len(),
        EMBEDDED.len(),
        "every file in presets/ is embedded"
    );
    for (name, _) in EMBEDDED {
        let embedded = preset::load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        let file = preset::load(&format!("presets/{name}.toml")).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(embedded, file);
        assert_eq!(embedded.name, *name);
        assert!(!embedded.description.is_empty());
    }
}

#[test]
fn the_two_ariane_presets_differ_only_in_the_initial_angle() {
    let frm = preset::load("ariane5-frm").expect("loads");
    let mut om = preset::load("ariane5-om").expect("loads");
    assert_eq!((frm.initial.alpha_deg, om.initial.alpha_deg), (85.0, 5.0));
    om.initial.alpha_deg = frm.initial.alpha_deg;
    om.name = frm.name.clone();
    om.description = frm.description.clone();
    assert_eq!(om, frm);
    // docs/model.md, "Inputs" defaults, 200 s, not stopped at the ground.
    assert_eq!(frm.rocket, Inputs::default().rocket);
    assert_eq!((frm.run.duration_s, frm.run.stop_at_ground), (200.0, false));
}

#[test]
fn every_invalid_fixture_is_refused_with_a_message_naming_its_field() {
    let mut count = 0;
    for entry in std::fs::read_dir("tests/fixtures/invalid").expect("fixtures") {
        let path = entry.expect("entry").path();
        let text = std::fs::read_to_string(&path).expect("readable");
        let expected = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# refused: "))
            .unwrap_or_else(|| panic!("{}: first line must be `# refused: WHAT`", path.display()));
        let shown = path.display().to_string();
        match preset::load(&shown) {
            Ok(_) => panic!("{shown} was accepted"),
            Err(e) => {
                let message = e.to_string();
                assert!(
                    message.contains(expected),
                    "{shown}: `{message}` lacks `{expected}`"
                );
                assert!(
                    !message.contains('\n'),
                    "{shown}: one line, got `{message}`"
                );
            }
        }
        count += 1;
    }
    assert!(count >= 25, "only {count} fixtures");
}

#[test]
fn overrides_are_validated_like_the_file_and_leave_the_inputs_alone_when_refused() {
    let mut inputs = preset::load("ariane5-om").expect("loads");
    let before = inputs.clone();
    for (arg, names) in [
        ("rocket.mass_kg=abc", "rocket.mass_kg"),
        ("rocket.mass_kg=NaN", "rocket.mass_kg"),
        ("rocket.mass_kg=0", "rocket.mass_kg"),
        ("initial.altitude_m=2e6", "initial.altitude_m"),
        ("run.root=both", "run.root"),
        ("run.stop_at_ground=maybe", "run.stop_at_ground"),
        ("rocket.masss_kg=5", "rocket.masss_kg"),
        ("rocket.mass_kg", "KEY=VALUE"),
        ("run.output_step_s=1e-7", "run.output_step_s"),
    ] {
        let err = apply_overrides(&mut inputs, &[arg.to_string()]).expect_err(arg);
        assert!(err.to_string().contains(names), "{arg}: {err}");
        assert_eq!(inputs, before, "{arg} changed the inputs");
    }
    let mut inputs = before.clone();
    apply_overrides(
        &mut inputs,
        &[
            "rocket.inertia_kg_m2=1.67e8".into(),
            "run.root=minus".into(),
        ],
    )
    .expect("valid");
    assert_eq!(inputs.rocket.inertia_kg_m2, Some(1.67e8));
    assert_eq!(
        fields::display(&inputs, "run.root").as_deref(),
        Some("minus")
    );
    fields::set(&mut inputs, "rocket.inertia_kg_m2", "default").expect("resets");
    assert_eq!(inputs.rocket.inertia_kg_m2, None);
}

#[test]
fn every_field_reads_back_what_was_set() {
    let mut inputs = preset::load("ariane5-frm").expect("loads");
    for field in fields::FIELDS {
        let shown = fields::display(&inputs, field.key).expect("every field displays");
        fields::set(&mut inputs, field.key, &shown)
            .unwrap_or_else(|e| panic!("{}: {e}", field.key));
        assert_eq!(
            fields::display(&inputs, field.key).as_deref(),
            Some(shown.as_str())
        );
    }
}

#[test]
fn a_preset_survives_a_round_trip_through_toml() {
    let mut inputs = preset::load("ariane5-frm").expect("loads");
    inputs.rocket.inertia_kg_m2 = Some(1.67e8);
    inputs.run.root = tumble_core::model::Root::Minus;
    assert_eq!(
        parse(&to_toml(&inputs), "round trip").expect("parses"),
        inputs
    );
}

#[test]
fn writing_replaces_a_file_whole_and_a_failed_write_keeps_the_old_one() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("saved.toml");
    report::write_atomically(&path, "old", false).expect("writes");
    report::write_atomically(&path, "new contents", false).expect("replaces");
    assert_eq!(
        std::fs::read_to_string(&path).expect("reads"),
        "new contents"
    );
    let blocked = dir.path().join("missing-folder").join("x.toml");
    assert!(report::write_atomically(&blocked, "x", false).is_err());
    assert_eq!(
        std::fs::read_dir(dir.path()).expect("dir").count(),
        1,
        "no temporary file left behind"
    );
}
