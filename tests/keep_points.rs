//! A run that keeps few of its points (a sweep's figure, a dispersion's samples) has the
//! summary of the run that keeps them all, bit for bit, and its kept points are the full
//! run's points.

mod common;

use common::preset_with;
use std::f64::consts::PI;
use std::sync::atomic::AtomicBool;
use tumble_core::model::Inputs;
use tumble_core::sim::{Keep, PointKind, Run};

const PRESETS: [&str; 4] = [
    "ariane5-om",
    "ariane5-frm",
    "ariane5-frm-planar",
    "light-debris-65km",
];

fn run(inputs: &Inputs, keep: Keep) -> Run {
    tumble_core::run_keeping(inputs, &AtomicBool::new(false), keep)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Each preset as shipped, stopped at the ground, on a fine output grid (20 001 points), and
/// started on the ground.
fn cases() -> Vec<(String, Inputs)> {
    let variations: [&[(&str, &str)]; 4] = [
        &[],
        &[("run.stop_at_ground", "true")],
        &[("run.output_step_s", "0.01")],
        &[
            ("initial.altitude_m", "0"),
            ("initial.flight_path_deg", "-10"),
        ],
    ];
    PRESETS
        .iter()
        .flat_map(|name| {
            variations
                .iter()
                .map(move |sets| (format!("{name} {sets:?}"), preset_with(name, sets)))
        })
        .collect()
}

/// The definition, on the full series: α swept half a turn between consecutive marks, the
/// marks being the start, each turning point before the impact, and the impact.
fn tumbled_on_the_full_series(run: &Run) -> Option<bool> {
    let impact = run.kinds.iter().position(|&k| k == PointKind::Impact)?;
    let mut previous = run.samples[0].alpha;
    for (s, &k) in run.samples[..=impact].iter().zip(&run.kinds).skip(1) {
        if matches!(k, PointKind::TurningPoint | PointKind::Impact) {
            if (s.alpha - previous).abs() >= PI {
                return Some(true);
            }
            previous = s.alpha;
        }
    }
    Some(false)
}

#[test]
fn few_points_give_the_summary_of_all_points() {
    for (name, inputs) in cases() {
        let all = run(&inputs, Keep::All);
        for keep in [Keep::AtMost(2000), Keep::AtMost(7), Keep::Events] {
            let few = run(&inputs, keep);
            assert_eq!(few.summary, all.summary, "{name}, {keep:?}");
            assert_eq!(
                few.tumbled_before_impact, all.tumbled_before_impact,
                "{name}"
            );
        }
        assert_eq!(
            all.tumbled_before_impact,
            tumbled_on_the_full_series(&all),
            "{name}"
        );
    }
}

#[test]
fn kept_points_are_the_full_runs_points_with_every_event_and_the_last() {
    for (name, inputs) in cases() {
        let all = run(&inputs, Keep::All);
        let grid = all.kinds.iter().filter(|&&k| k == PointKind::Grid).count();
        let events = all.kinds.len() - grid;
        for (keep, most) in [
            (Keep::AtMost(2000), 2000),
            (Keep::AtMost(7), 7),
            (Keep::Events, 0),
        ] {
            let few = run(&inputs, keep);
            let kept_grid = few.kinds.iter().filter(|&&k| k == PointKind::Grid).count();
            // The last point may be a grid point kept beyond the stride.
            assert!(
                kept_grid <= most.min(grid) + 1,
                "{name} {keep:?}: {kept_grid}"
            );
            assert_eq!(few.kinds.len() - kept_grid, events, "{name} {keep:?}");
            assert_eq!(few.samples.last(), all.samples.last(), "{name} {keep:?}");
            let mut from = all.samples.iter().zip(&all.kinds);
            for (s, k) in few.samples.iter().zip(&few.kinds) {
                assert!(
                    from.any(|(a, b)| a == s && b == k),
                    "{name} {keep:?}: a kept point at t = {} is not the full run's",
                    s.t
                );
            }
        }
    }
}

#[test]
fn a_fine_grid_is_kept_to_the_figures_worth() {
    let inputs = preset_with("ariane5-om", &[("run.output_step_s", "0.001")]);
    let few = run(&inputs, Keep::AtMost(2000));
    let grid = few.kinds.iter().filter(|&&k| k == PointKind::Grid).count();
    assert!(
        (1900..=2001).contains(&grid),
        "{grid} of 200 001 grid points kept"
    );
}
