//! What each sample reports, checked on cases whose answer is known.

use std::sync::atomic::AtomicBool;
use tumble_core::dispersion::summary::RunStats;
use tumble_core::dispersion::{Accumulator, Header, Outcome, Setup, Shard, run_block, setup};
use tumble_core::sweep::Control;

/// A shipped preset written to a file without its dispersion table, so that only the keys a
/// test disperses vary.
fn plain(preset: &str) -> String {
    let inputs = tumble_core::preset::load(preset).expect("shipped preset");
    // One file per call: the tests run at the same time.
    static NEXT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path = std::env::temp_dir().join(format!(
        "tumble-plain-{preset}-{}-{n}.toml",
        std::process::id()
    ));
    std::fs::write(&path, tumble_core::preset::to_toml(&inputs)).expect("written");
    path.display().to_string()
}

fn run(preset: &str, set: &[&str], disperse: &[&str], samples: u64) -> (Setup, Vec<Outcome>) {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    let disperse: Vec<String> = disperse.iter().map(|s| s.to_string()).collect();
    let file = plain(preset);
    let s = setup(&file, &set, &disperse, Some(samples), Some(5));
    let _ = std::fs::remove_file(&file);
    let s = s.unwrap_or_else(|e| panic!("{e}"));
    let cancel = AtomicBool::new(false);
    let control = Control {
        cancel: &cancel,
        on_done: &|_| {},
    };
    let mut out = Vec::new();
    run_block::<tumble_core::dispersion::DispersionError>(
        &s.plan,
        Shard::WHOLE.block(samples),
        &control,
        &mut |b| {
            out.extend(b);
            Ok(())
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    (s, out)
}

fn width(outcomes: &[Outcome]) -> (f64, f64) {
    let xs: Vec<f64> = outcomes
        .iter()
        .map(|o| o.impact_x_m.expect("landed"))
        .collect();
    let lo = xs.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (hi - lo, hi)
}

#[test]
fn dispersing_a_length_that_cancels_out_gives_a_footprint_of_zero_width() {
    // With the default inertia m R²/2, the length l cancels from α̈ = q·C_M (q ∝ l and
    // C_Mα ∝ 1/l), so the impact moves only by the solver's own error: within its relative
    // tolerance run.rtol = 1e-8. Dispersing the speed instead moves it by hundreds of metres.
    for model in ["reduced", "direct"] {
        let set = ["run.stop_at_ground=true", &format!("run.model={model}")];
        let (_, o) = run(
            "ariane5-om",
            &set,
            &["rocket.height_m={ dist = \"uniform\", min = 30, max = 70 }"],
            24,
        );
        let (w, x) = width(&o);
        assert!(w <= 1e-8 * x, "{model}: width {w} m at x = {x} m");
        assert!(o.iter().all(|s| s.mode == o[0].mode));
        let (_, o) = run(
            "ariane5-om",
            &set,
            &["initial.speed_m_s={ dist = \"normal\", sigma = 10 }"],
            24,
        );
        assert!(width(&o).0 > 10.0, "{model}: speed moves the impact");
    }
}

#[test]
fn a_long_fall_tumbles_before_impact_and_a_short_one_does_not() {
    let speed = ["initial.speed_m_s={ dist = \"normal\", sigma = 1 }"];
    // From 2 km the 85° case turns about 120° before it lands: no tumble yet.
    let (_, short) = run("ariane5-frm", &["run.stop_at_ground=true"], &speed, 8);
    assert!(short.iter().all(|o| o.tumbled_before_impact == Some(false)));
    // Spun up to 5°/s it turns about 250° on the same fall, never stopping on the way.
    let (_, long) = run(
        "ariane5-frm",
        &["run.stop_at_ground=true", "initial.alpha_rate_deg_s=5"],
        &speed,
        8,
    );
    assert!(long.iter().all(|o| o.tumbled_before_impact == Some(true)));
    // The oscillating 5° case never sweeps 180°.
    let (_, om) = run("ariane5-om", &["run.stop_at_ground=true"], &speed, 8);
    assert!(om.iter().all(|o| o.tumbled_before_impact == Some(false)));
}

#[test]
fn samples_that_never_land_are_counted_apart() {
    // 10 s is too short to fall 2 km.
    let (s, o) = run(
        "ariane5-om",
        &["run.stop_at_ground=true", "run.duration_s=10"],
        &["initial.speed_m_s={ dist = \"normal\", sigma = 1 }"],
        6,
    );
    assert!(
        o.iter()
            .all(|x| x.impact_x_m.is_none() && x.tumbled_before_impact.is_none())
    );
    let mut acc = Accumulator::default();
    o.iter().for_each(|x| acc.add(x));
    let summary = acc.summary(
        Header::new("ariane5-om", 5, None, &s.plan.spec),
        RunStats::default(),
    );
    assert_eq!(
        (summary.not_landed, summary.failed, summary.impact.x_m.n),
        (6, 0, 0)
    );
    let counted: u64 = summary.modes.0.iter().map(|(_, m)| m.count).sum();
    assert_eq!(counted, 6, "every run that did not fail has a mode");
}

#[test]
fn a_sample_whose_draws_are_all_refused_fails_and_is_kept() {
    // Kept with probability Φ(−3) = 1.35e-3 per draw: after 1001 draws a sample is still
    // refused with probability (1 − 1.35e-3)^1001 ≈ 0.26.
    let (s, o) = run(
        "ariane5-om",
        &["run.stop_at_ground=true"],
        &["initial.speed_m_s={ dist = \"normal\", sigma = 10, min = 180 }"],
        60,
    );
    let failed: Vec<&Outcome> = o.iter().filter(|x| x.error.is_some()).collect();
    assert!(
        !failed.is_empty() && failed.len() < 40,
        "{} failed",
        failed.len()
    );
    for f in &failed {
        assert!(
            f.error
                .as_deref()
                .is_some_and(|e| e.contains("initial.speed_m_s"))
        );
        assert_eq!((f.mode, f.drawn[0]), (None, None));
    }
    assert!(
        o.iter()
            .filter(|x| x.error.is_none())
            .all(|x| x.drawn[0] >= Some(180.0))
    );
    let mut acc = Accumulator::default();
    o.iter().for_each(|x| acc.add(x));
    let summary = acc.summary(Header::new("p", 5, None, &s.plan.spec), RunStats::default());
    assert_eq!(summary.failed as usize, failed.len());
    let om = summary.modes.get("OM").expect("OM listed");
    assert_eq!(
        om.probability,
        Some(om.count as f64 / (60 - failed.len()) as f64)
    );
}
