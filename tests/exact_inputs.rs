//! What a sweep or map runs is exactly what it was asked for, and its output says so.

use std::process::{Command, Output};

fn tumble(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn stdout(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn range_values_are_start_plus_k_steps_and_read_back_exactly() {
    let out = tumble(&[
        "sweep",
        "--param",
        "rocket.inertia_kg_m2",
        "--range",
        "10000000000000:10000000000010:1",
        "--format",
        "csv",
    ]);
    let csv = stdout(&out);
    let values: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    let expected: Vec<f64> = (0..=10).map(|k| 1e13 + k as f64).collect();
    assert_eq!(values, expected);
}

#[test]
fn a_map_keeps_every_column_of_a_fine_range() {
    let out = tumble(&[
        "map",
        "--x",
        "rocket.inertia_kg_m2",
        "--xs",
        "10000000000000:10000000000002:1",
        "--y",
        "initial.alpha_deg",
        "--ys",
        "0,1",
        "--format",
        "json",
    ]);
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let xs: Vec<f64> = json["x"]["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(xs, [1e13, 1e13 + 1.0, 1e13 + 2.0]);
}

#[test]
fn map_axis_labels_never_run_together() {
    let out = tumble(&[
        "map",
        "--x",
        "rocket.mass_kg",
        "--xs",
        "5,780000",
        "--y",
        "initial.alpha_deg",
        "--ys",
        "0,1",
    ]);
    let text = stdout(&out);
    let labels = text
        .lines()
        .find(|l| l.contains("780000") && !l.contains("rocket"))
        .unwrap_or_else(|| panic!("no axis labels in\n{text}"));
    let words: Vec<&str> = labels.split_whitespace().collect();
    assert_eq!(words, ["5", "780000"], "{labels:?}");
}
