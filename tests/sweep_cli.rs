//! `tumble sweep` from the outside: each row is exactly `tumble run` for its value, the output
//! does not depend on the thread count, and bad input is refused in one line with exit 2.

mod common;

use common::binary::{Tumble, assert_success, json, one_line_error, stderr, stdout, tumble};
use serde_json::Value;

#[test]
fn each_row_is_exactly_what_run_gives_for_its_value() {
    let rows = json(&[
        "sweep",
        "ariane5-om",
        "--param",
        "initial.alpha_deg",
        "--values",
        "85,5,-115",
        "--roots",
        "plus,minus",
        "--models",
        "reduced,direct,planar",
        "--set",
        "run.rtol=1e-9",
        "--format",
        "json",
    ]);
    let rows = rows.as_array().expect("an array");
    // Per value: reduced with each root, and direct and planar (which have none) once each.
    assert_eq!(rows.len(), 3 * 4);
    for row in rows {
        assert_eq!(row["param"], "initial.alpha_deg");
        let (value, root, model) = (&row["value"], &row["root"], &row["model"]);
        // A model without a root reports `null`; it runs under any.
        let root_name = root.as_str().unwrap_or("plus");
        let one = json(&[
            "run",
            "ariane5-om",
            "--set",
            "run.rtol=1e-9",
            "--set",
            &format!("initial.alpha_deg={value}"),
            "--set",
            &format!("run.root={root_name}"),
            "--set",
            &format!("run.model={}", model.as_str().unwrap()),
            "--format",
            "json",
        ]);
        assert_eq!(row["summary"], one, "α₀ = {value}, {root}, {model}");
        assert_eq!(row["summary"]["root"], *root);
    }
    let values: Vec<f64> = rows.iter().map(|r| r["value"].as_f64().unwrap()).collect();
    assert_eq!(
        values,
        [
            85.0, 85.0, 85.0, 85.0, 5.0, 5.0, 5.0, 5.0, -115.0, -115.0, -115.0, -115.0
        ],
        "value-major order"
    );
}

#[test]
fn output_is_the_same_on_one_thread_and_on_several() {
    let run = |threads: &str, format: &str| {
        let args = [
            "sweep",
            "--param",
            "initial.alpha_rate_deg_s",
            "--range",
            "-8:8:0.5",
            "--roots",
            "plus,minus",
            "--format",
            format,
        ];
        let out = Tumble::new(&args)
            .env("RAYON_NUM_THREADS", threads)
            .output();
        assert_success(&out, &format!("{threads} threads, {format}"));
        out.stdout
    };
    for format in ["json", "csv", "table"] {
        let one = run("1", format);
        assert_eq!(one, run("2", format), "{format}");
        assert_eq!(one, run("5", format), "{format}");
    }
}

#[test]
fn csv_has_one_line_per_run_under_its_header() {
    let out = tumble(&[
        "sweep",
        "--param",
        "rocket.mass_kg",
        "--values",
        "390000,780000",
        "--format",
        "csv",
    ]);
    assert_success(&out, "a csv sweep");
    let text = stdout(&out);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    let columns = lines[0].split(',').count();
    assert!(lines[0].starts_with("param,value,model,root,mode,period_s"));
    for line in &lines[1..] {
        assert_eq!(line.split(',').count(), columns, "{line}");
        assert!(line.starts_with("rocket.mass_kg,"));
    }
}

/// Runs a command that must be refused: exit 2, one line on stderr containing `words`.
fn refused(args: &[&str], words: &[&str]) {
    let out = tumble(args);
    let err = one_line_error(&out, 2, &format!("{args:?}"));
    for w in words {
        assert!(err.contains(w), "{args:?}: `{err}` lacks `{w}`");
    }
    assert!(out.stdout.is_empty());
}

#[test]
fn bad_input_is_refused_in_one_line_naming_flag_value_and_rule() {
    let alpha = ["sweep", "--param", "initial.alpha_deg"];
    let with = |rest: &[&'static str]| [&alpha[..], rest].concat();
    refused(
        &with(&["--range", "0:10"]),
        &["--range 0:10", "START:STOP:STEP"],
    );
    refused(
        &with(&["--range", "0:10:0"]),
        &["--range 0:10:0", "not be zero"],
    );
    refused(&with(&["--range", "0:10:-1"]), &["--range 0:10:-1", "sign"]);
    refused(
        &with(&["--range", "-10:10:-1"]),
        &["--range -10:10:-1", "sign"],
    );
    refused(
        &with(&["--range", "0:1e9:1"]),
        &["--range 0:1e9:1", "at most"],
    );
    refused(
        &with(&["--values", "5,x"]),
        &["--values 5,x", "`x` is not a number"],
    );
    refused(
        &with(&["--values", "5", "--roots", "up"]),
        &["--roots up", "plus, minus"],
    );
    refused(
        &with(&["--values", "5", "--models", "sideways"]),
        &["--models sideways", "reduced, direct, planar"],
    );
    refused(
        &with(&["--values", "5", "--plot", "a.jpg"]),
        &["--plot a.jpg", ".svg or .png"],
    );
    refused(
        &["sweep", "--param", "rocket.mass_kg", "--values", "1,-5"],
        &["rocket.mass_kg = -5", "must be > 0"],
    );
    refused(
        &["sweep", "--param", "rocket.colour", "--values", "1"],
        &["unknown key `rocket.colour`"],
    );
    refused(
        &["sweep", "--param", "run.model", "--values", "1"],
        &["--param run.model", "not a numeric key"],
    );
    refused(
        &[
            "map",
            "--x",
            "name",
            "--xs",
            "1",
            "--y",
            "initial.alpha_deg",
            "--ys",
            "1",
        ],
        &["--x name", "not a numeric key"],
    );
    refused(
        &[
            "map",
            "--x",
            "initial.alpha_deg",
            "--xs",
            "0:360:0.01",
            "--y",
            "initial.alpha_rate_deg_s",
            "--ys",
            "1,2,3",
        ],
        &["36001 × 3 cells gives 108003 runs", "at most"],
    );
}

#[test]
fn a_failed_run_keeps_its_row_and_exits_1() {
    let out = tumble(&[
        "sweep",
        "--param",
        "initial.speed_m_s",
        "--values",
        "150,20000",
        "--set",
        "initial.altitude_m=100000",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(
        err.contains("1 of 2 runs failed") && err.contains("initial.speed_m_s = 20000"),
        "{err}"
    );
    let rows: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(rows[0]["summary"].is_object());
    assert!(rows[1]["summary"].is_null());
    assert!(rows[1]["error"].as_str().unwrap().contains("diverged"));
}

/// Splits one CSV line into fields, honouring double quotes.
fn csv_fields(line: &str) -> Vec<String> {
    let (mut fields, mut field, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(std::mem::take(&mut field)),
            _ => field.push(c),
        }
    }
    fields.push(field);
    fields
}

#[test]
fn a_failed_row_keeps_every_column_and_puts_its_error_last() {
    let out = tumble(&[
        "sweep",
        "--param",
        "initial.speed_m_s",
        "--values",
        "150,3000",
        "--set",
        "initial.flight_path_deg=90",
        "--format",
        "csv",
    ]);
    assert_eq!(out.status.code(), Some(1), "one run diverges");
    let text = stdout(&out);
    let rows: Vec<Vec<String>> = text.lines().map(csv_fields).collect();
    assert_eq!(rows.len(), 3);
    let width = rows[0].len();
    assert!(rows.iter().all(|r| r.len() == width), "{rows:?}");
    assert_eq!(rows[0].last().map(String::as_str), Some("error"));
    assert!(rows[1].last().is_some_and(String::is_empty));
    assert!(
        rows[2].last().is_some_and(|e| e.contains("diverged")),
        "{:?}",
        rows[2]
    );
    assert!(rows[2][4..width - 1].iter().all(String::is_empty));
}
