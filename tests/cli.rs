//! The command-line contract of `docs/cli.md`, on the real binary.

mod common;

use common::binary::{Tumble, json, one_line_error, stdout, tumble};
use serde_json::Value;

fn keys(v: &Value) -> Vec<&str> {
    let mut k: Vec<&str> = v
        .as_object()
        .expect("an object")
        .keys()
        .map(String::as_str)
        .collect();
    k.sort_unstable();
    k
}

#[test]
fn run_json_has_the_contract_shape() {
    let v = json(&["run", "ariane5-om", "--format", "json"]);
    for key in [
        "model",
        "root",
        "mode",
        "alpha_acc_max_rad_s2",
        "analytic",
        "gamma_min_deg",
        "gamma_max_deg",
        "impact",
        "end",
        "stats",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(
        keys(&v["mode"]),
        [
            "alpha_rate_max_rad_s",
            "alpha_rate_min_rad_s",
            "amplitude_deg",
            "centre_deg",
            "kind",
            "period_s",
            "transition_time_s"
        ]
    );
    assert_eq!(
        keys(&v["analytic"]),
        ["case", "epsilon_bar", "nu_minus", "nu_plus"]
    );
    assert_eq!(
        keys(&v["impact"]),
        ["flight_path_deg", "speed_m_s", "time_s", "x_m"]
    );
    assert_eq!(
        keys(&v["end"]),
        ["alpha_deg", "altitude_m", "speed_m_s", "time_s", "x_m"]
    );
    assert_eq!(
        keys(&v["stats"]),
        ["rhs_evals", "steps_accepted", "steps_rejected"]
    );
    assert_eq!(
        (v["model"].as_str(), v["root"].as_str()),
        (Some("reduced"), Some("plus"))
    );
    assert_eq!(v["mode"]["kind"], "OM");
    assert!(v["mode"]["transition_time_s"].is_null());
    assert_eq!(v["analytic"]["case"], "oscillatory");
    assert_eq!(v["analytic"]["nu_plus"][0], 0.5);
    assert_eq!(v["end"]["time_s"], 200.0);
}

#[test]
fn run_without_ground_contact_reports_a_null_impact() {
    let v = json(&["run", "--set", "run.duration_s=10", "--format", "json"]);
    assert!(v["impact"].is_null());
    assert_eq!(v["mode"]["kind"], "undetermined");
    assert!(v["mode"]["period_s"].is_null());
}

#[test]
fn set_overrides_reach_the_run() {
    let v = json(&["run", "--set", "run.root=minus", "--format", "json"]);
    assert_eq!(
        (v["root"].as_str(), v["model"].as_str()),
        (Some("minus"), Some("reduced"))
    );
}

/// Only a model with a root reports one: the others give `null`, whatever `run.root` says.
#[test]
fn models_without_a_root_report_a_null_root() {
    for model in ["direct", "planar"] {
        let set = format!("run.model={model}");
        let v = json(&[
            "run",
            "--set",
            "run.root=minus",
            "--set",
            &set,
            "--format",
            "json",
        ]);
        assert_eq!(v["model"].as_str(), Some(model));
        assert!(v["root"].is_null(), "{model}: {}", v["root"]);
        assert!(v["pitch_min_deg"].as_f64().is_some() && v["pitch_max_deg"].as_f64().is_some());
    }
}

#[test]
fn wind_profile_is_read_as_toml_and_refused_outside_planar() {
    let v = json(&[
        "run",
        "--set",
        "run.model=planar",
        "--set",
        "wind.profile=[[0,5],[10000,30]]",
        "--format",
        "json",
    ]);
    assert_eq!(v["model"].as_str(), Some("planar"));
    let out = tumble(&["run", "--set", "wind.speed_m_s=5", "--format", "json"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("wind.speed_m_s") && err.contains("run.model = reduced"),
        "{err}"
    );
    let out = tumble(&["run", "--set", "rocket.pitch_damping=-5"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("rocket.pitch_damping") && err.contains("run.model = reduced"),
        "{err}"
    );
}

#[test]
fn run_csv_is_the_time_series_on_the_output_grid_plus_events() {
    let out = tumble(&["run", "ariane5-om", "--format", "csv"]);
    assert!(out.status.success());
    let text = stdout(&out);
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("t_s,alpha_deg,alpha_rate_deg_s,alpha_acc_rad_s2,speed_m_s,gamma_deg,x_m,altitude_m")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().expect("a number")).collect())
        .collect();
    assert!(rows.iter().all(|r| r.len() == 8));
    let grid = rows.iter().filter(|r| r[0].fract() == 0.0).count();
    assert!(grid >= 201, "{grid} grid rows");
    assert!(rows.len() > grid, "events add rows");
    assert!(rows.windows(2).all(|w| w[0][0] <= w[1][0]), "time order");
    assert_eq!(rows[0][1], 5.0);
}

#[test]
fn out_writes_the_same_text_to_a_file() {
    let path = std::env::temp_dir().join(format!("tumble-cli-{}.json", std::process::id()));
    let p = path.to_str().expect("utf-8 path");
    let out = tumble(&["run", "--format", "json", "--out", p]);
    assert!(out.status.success() && out.stdout.is_empty());
    let written = std::fs::read(&path).expect("written");
    assert_eq!(written, tumble(&["run", "--format", "json"]).stdout);
    let _ = std::fs::remove_file(&path);
}

#[test]
fn table_is_for_people() {
    let text = stdout(&tumble(&["run", "ariane5-frm"]));
    assert!(text.contains("fall mode") && text.contains("FRM") && text.contains("impact"));
}

#[test]
fn presets_lists_the_embedded_presets() {
    let text = stdout(&tumble(&["presets"]));
    assert!(text.contains("ariane5-frm") && text.contains("ariane5-om"));
}

#[test]
fn atmosphere_json_gives_density_per_altitude() {
    let v = json(&[
        "atmosphere",
        "--altitudes-m",
        "0,11000,100000",
        "--format",
        "json",
    ]);
    let rows = v.as_array().expect("an array");
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[0]["altitude_m"], 0.0);
    assert!((rows[0]["density_kg_m3"].as_f64().expect("number") - 1.225).abs() < 1e-4);
    assert!(
        rows[2].get("temperature_k").is_none(),
        "not defined above 86 km"
    );
    let v = json(&[
        "atmosphere",
        "--altitudes-m",
        "5000",
        "--model",
        "constant",
        "--format",
        "json",
    ]);
    assert_eq!(v[0]["density_kg_m3"], 1.225);
}

#[test]
fn bad_input_exits_2_with_one_line_naming_the_key() {
    let fixture = "tests/fixtures/invalid/unknown_key.toml";
    let cases: &[(&[&str], &str)] = &[
        (&["run", "--set", "rocket.mass_kg=abc"], "rocket.mass_kg"),
        (
            &["run", "--set", "initial.speed_m_s=NaN"],
            "initial.speed_m_s",
        ),
        (&["run", "--set", "rocket.radius_m=0"], "rocket.radius_m"),
        (&["run", "--set", "rocket.mass_kg=-1"], "rocket.mass_kg"),
        (&["run", "--set", "rocket.colour=red"], "rocket.colour"),
        (&["run", "--set", "run.model=planer"], "run.model"),
        (
            &["run", "--set", "initial.altitude_m=1000001"],
            "initial.altitude_m",
        ),
        (
            &["run", "--set", "initial.altitude_m=-5"],
            "initial.altitude_m",
        ),
        (
            &["run", "--set", "run.output_step_s=1e-12"],
            "run.output_step_s",
        ),
        (&["run", "--set", "run.duration_s=1e300"], "run.duration_s"),
        (&["run", "missing-preset.toml"], "missing-preset.toml"),
        (&["run", "no-such-preset"], "no-such-preset"),
        (&["run", fixture], "masss_kg"),
        (&["atmosphere", "--altitudes-m", "2000000"], "--altitudes-m"),
        (&["atmosphere", "--altitudes-m", "-1"], "--altitudes-m"),
        (&["atmosphere", "--altitudes-m", "high"], "--altitudes-m"),
        (&["run", "--format", "xml"], "--format"),
        (&["run", "--bogus"], "--bogus"),
        (&["sweep"], "--param"),
        (
            &[
                "map",
                "--x",
                "initial.alpha_deg",
                "--xs",
                "0,1",
                "--y",
                "initial.alpha_deg",
                "--ys",
                "0,1",
            ],
            "--y",
        ),
    ];
    for (args, names) in cases {
        let out = tumble(args);
        let err = one_line_error(&out, 2, &format!("{args:?}"));
        assert!(err.contains(names), "{args:?}: `{err}` lacks `{names}`");
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn a_diverged_run_exits_1_and_says_when_and_why() {
    // Straight up at 3 km/s: in `reduced` the speed follows the falling density without bound.
    let out = tumble(&[
        "run",
        "--set",
        "initial.flight_path_deg=90",
        "--set",
        "initial.speed_m_s=3000",
    ]);
    let err = one_line_error(&out, 1, "a diverging run");
    assert!(
        err.contains("diverged at t =") && err.contains("V0"),
        "{err}"
    );
    assert!(!err.contains("NaN") && out.stdout.is_empty());
}

#[test]
fn the_explorer_without_a_terminal_says_so_and_writes_nothing() {
    // Keys on a pipe are not a terminal either.
    let out = Tumble::new(&[]).stdin("q\n").output();
    let err = one_line_error(&out, 2, "the explorer on pipes");
    assert!(out.stdout.is_empty(), "no escape codes on a pipe");
    assert!(err.contains("needs a terminal"), "{err}");
}

#[test]
fn completions_cover_every_shell_and_know_the_commands_and_flags() {
    let bash = tumble(&["completions", "bash"]);
    assert!(bash.status.success() && bash.stderr.is_empty());
    let script = stdout(&bash);
    assert!(
        script.contains("_tumble()"),
        "a bash function: {script:.200}"
    );
    assert!(script.contains("sweep") && script.contains("--set"));
    for shell in ["zsh", "fish", "elvish", "powershell"] {
        let out = tumble(&["completions", shell]);
        assert!(out.status.success(), "{shell}");
        assert!(stdout(&out).contains("sweep"), "{shell}");
    }
}

#[test]
fn man_prints_roff_that_names_the_commands() {
    let page = stdout(&tumble(&["man"]));
    let lines: Vec<&str> = page.lines().collect();
    assert!(
        lines.first().is_some_and(|l| l.starts_with('.')),
        "a roff request first: {page:.200}"
    );
    // The header, .TH NAME SECTION, comes before the first section.
    let at = |prefix: &str| lines.iter().position(|l| l.starts_with(prefix));
    assert!(at(".TH tumble 1 ") < at(".SH NAME"), "{page:.200}");
    assert!(at(".TH tumble 1 ").is_some());
    for command in [
        "tui",
        "run",
        "sweep",
        "map",
        "presets",
        "atmosphere",
        "completions",
        "man",
    ] {
        assert!(
            page.contains(&format!("tumble\\-{command}(1)")),
            "{command}"
        );
    }
    // Each command listed there has its page, with its flags.
    let run = stdout(&tumble(&["man", "run"]));
    assert!(
        run.contains(".TH tumble-run 1") && run.contains("\\-\\-set"),
        "{run:.400}"
    );
}

#[test]
fn an_unknown_shell_or_page_exits_2_with_one_line() {
    let out = tumble(&["completions", "tcsh"]);
    let err = one_line_error(&out, 2, "completions tcsh");
    assert!(err.contains("tcsh") && err.contains("bash"), "{err}");
    assert!(out.stdout.is_empty());
    let out = tumble(&["man", "fly"]);
    let err = one_line_error(&out, 2, "man fly");
    assert!(err.contains("fly") && err.contains("sweep"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn map_takes_a_list_of_models_and_gives_one_map_each() {
    let base = [
        "map",
        "--x",
        "initial.alpha_deg",
        "--xs",
        "5,85",
        "--y",
        "initial.alpha_rate_deg_s",
        "--ys",
        "1",
    ];
    let mut args = base.to_vec();
    args.extend(["--models", "reduced,direct,planar", "--format", "json"]);
    let v = json(&args);
    let models: Vec<&str> = v
        .as_array()
        .expect("one entry per model")
        .iter()
        .map(|m| m["model"].as_str().unwrap())
        .collect();
    assert_eq!(models, ["reduced", "direct", "planar"]);
    assert!(
        v[2]["map"]["cells"]
            .as_array()
            .is_some_and(|c| c.len() == 2)
    );
    let mut args = base.to_vec();
    args.extend(["--models", "reduced,planar", "--plot", "two.svg"]);
    let err = one_line_error(&tumble(&args), 2, "--plot with two models");
    assert!(err.contains("one model"), "{err}");
}
