//! The mode map of Ariane 5 over α₀ × α̇₀: the boundary the pendulum picture of docs/model.md, "Reference cases"
//! predicts separates the simulated OM and FRM cells, except within one cell of it.

mod common;

use common::binary::{assert_success, stdout, tumble};
use common::reference_cases::CASES;
use std::sync::OnceLock;
use tumble_core::sim::mode::ModeKind;
use tumble_core::sweep::map::{self, Grid};
use tumble_core::sweep::{Control, parse_range};

#[test]
fn the_pendulum_picture_predicts_each_reference_mode() {
    // ½α̇₀² + ¼q₀C_Mα cos 2α₀ against the barrier −¼q₀C_Mα (docs/model.md, "Reference cases" note).
    for case in &CASES {
        let tumbles = map::predicts_tumbling(&case.inputs(&[]));
        assert_eq!(
            tumbles,
            case.kind() == ModeKind::FullRevolution,
            "{}",
            case.label()
        );
    }
}

/// Computed once for the tests that judge it.
fn ariane_grid() -> &'static Grid {
    static GRID: OnceLock<Grid> = OnceLock::new();
    GRID.get_or_init(|| {
        let base = tumble_core::preset::load("ariane5-frm").unwrap();
        let xs = parse_range("-180:180:10").unwrap();
        let ys = parse_range("-10:10:1").unwrap();
        map::map(
            &base,
            ("initial.alpha_deg", &xs),
            ("initial.alpha_rate_deg_s", &ys),
            &Control::none(),
        )
        .expect("valid grid")
        .expect("not cancelled")
    })
}

#[test]
fn predicted_boundary_separates_om_and_frm_cells_except_within_one_cell() {
    let g = ariane_grid();
    assert_eq!(g.cells.len(), 37 * 21);
    let simulated = |tumbles| {
        g.cells
            .iter()
            .filter(|c| c.simulated_tumbling() == Some(tumbles))
            .count()
    };
    assert!(
        simulated(true) > 100 && simulated(false) > 100,
        "both modes appear"
    );
    assert!(g.cells.iter().all(|c| c.mode.is_ok()));
    let off: Vec<_> = g
        .disagreements_off_boundary()
        .into_iter()
        .map(|(i, j)| (g.xs[i], g.ys[j]))
        .collect();
    assert!(
        off.is_empty(),
        "(α₀, α̇₀) far from the boundary yet mispredicted: {off:?}"
    );
    // Mispredictions next to the boundary are allowed, but they stay few.
    let near_misses = g.cells.iter().filter(|c| c.agrees() == Some(false)).count();
    assert!(near_misses < 20, "{near_misses}");
}

#[test]
fn a_wrong_boundary_would_be_caught() {
    // The same grid judged against "tumbles iff |α̇₀| ≥ 3 deg/s": the check must fail.
    let mut g = ariane_grid().clone();
    for c in &mut g.cells {
        c.predicted_tumbling = c.y.abs() >= 3.0;
    }
    assert!(!g.disagreements_off_boundary().is_empty());
}

#[test]
fn the_character_map_shows_modes_and_the_boundary() {
    let out = tumble(&[
        "map",
        "--x",
        "initial.alpha_deg",
        "--xs",
        "0:180:30",
        "--y",
        "initial.alpha_rate_deg_s",
        "--ys",
        "-8:8:4",
    ]);
    assert_success(&out, "a character map");
    let text = stdout(&out);
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.trim_start().starts_with(['8', '4', '0', '-']) && l.contains(['o', '#']))
        .collect();
    assert_eq!(rows.len(), 5, "{text}");
    assert!(rows[0].trim_start().starts_with('8'), "highest α̇₀ on top");
    assert!(
        text.contains('|'),
        "the predicted boundary is drawn: {text}"
    );
    assert!(text.contains("agrees with the simulated OM/FRM"));
}

#[test]
fn map_json_and_csv_hold_every_cell() {
    let run = |format: &str| {
        let out = tumble(&[
            "map",
            "ariane5-om",
            "--x",
            "initial.alpha_deg",
            "--xs",
            "5,85",
            "--y",
            "initial.alpha_rate_deg_s",
            "--ys",
            "1,8,-1",
            "--format",
            format,
        ]);
        assert_success(&out, format);
        stdout(&out)
    };
    let json: serde_json::Value = serde_json::from_str(&run("json")).unwrap();
    assert_eq!(json["x"]["param"], "initial.alpha_deg");
    assert_eq!(
        json["y"]["values"],
        serde_json::json!([-1.0, 1.0, 8.0]),
        "sorted"
    );
    let cells = json["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 6);
    let at = |x: f64, y: f64| cells.iter().find(|c| c["x"] == x && c["y"] == y).unwrap();
    assert_eq!(at(5.0, 1.0)["mode"]["kind"], "OM");
    assert_eq!(at(85.0, 1.0)["mode"]["kind"], "FRM");
    assert_eq!(at(5.0, 8.0)["predicted"], "FRM");
    let csv = run("csv");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 7);
    assert!(lines[0].starts_with("initial.alpha_deg,initial.alpha_rate_deg_s,mode,predicted"));
}
