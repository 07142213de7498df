//! Distributions: sample moments within their standard errors, truncation honoured and
//! refused where it leaves almost nothing, parameters checked with the key named.

use std::collections::BTreeMap;
use tumble_core::dispersion::spec::RawDist;
use tumble_core::dispersion::{DispersionError, Spec, stream};
use tumble_core::model::Inputs;

const N: u64 = 100_000;
/// How many standard errors a sample moment may stray: a correct sampler fails one such check
/// about once in 16 000.
const SE: f64 = 4.0;

fn spec(key: &str, text: &str) -> Result<Spec, DispersionError> {
    let (k, raw) = tumble_core::dispersion::spec::parse_disperse(&format!("{key}={text}"))?;
    let mut map = BTreeMap::new();
    map.insert(k, raw);
    Spec::resolve(&map, &Inputs::default())
}

fn draws(key: &str, text: &str) -> Vec<f64> {
    let spec = spec(key, text).unwrap_or_else(|e| panic!("{e}"));
    (0..N)
        .map(|i| {
            let (v, ok) = stream::draw(&spec, 7, i);
            ok.expect("drawn");
            v[0].expect("a value")
        })
        .collect()
}

fn mean_var(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    (
        m,
        v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0),
    )
}

/// Checks the sample mean and variance against the distribution's, with the standard errors
/// σ/√N and √((μ₄ − σ⁴)/N).
fn check_moments(v: &[f64], mean: f64, var: f64, fourth: f64) {
    let n = v.len() as f64;
    let (m, s2) = mean_var(v);
    assert!(
        (m - mean).abs() < SE * (var / n).sqrt(),
        "mean {m} vs {mean}"
    );
    assert!(
        (s2 - var).abs() < SE * ((fourth - var * var) / n).sqrt(),
        "variance {s2} vs {var}"
    );
}

#[test]
fn normal_draws_have_the_normal_moments() {
    let v = draws("initial.speed_m_s", "{ dist = \"normal\", sigma = 10 }");
    check_moments(&v, 150.0, 100.0, 3.0 * 1e4);
}

#[test]
fn sigma_rel_scales_with_the_mean() {
    let v = draws(
        "rocket.friction_drag",
        "{ dist = \"normal\", mean = 2, sigma_rel = 0.1 }",
    );
    check_moments(&v, 2.0, 0.04, 3.0 * 0.04 * 0.04);
}

#[test]
fn uniform_draws_have_the_uniform_moments() {
    let v = draws(
        "initial.alpha_deg",
        "{ dist = \"uniform\", min = 60, max = 110 }",
    );
    let w: f64 = 50.0;
    check_moments(&v, 85.0, w * w / 12.0, w.powi(4) / 80.0);
    assert!(v.iter().all(|&x| (60.0..=110.0).contains(&x)));
    let v = draws(
        "initial.alpha_deg",
        "{ dist = \"uniform\", half_width = 5 }",
    );
    check_moments(&v, 85.0, 100.0 / 12.0, 10f64.powi(4) / 80.0);
}

#[test]
fn lognormal_draws_are_normal_in_the_logarithm() {
    let v = draws("rocket.mass_kg", "{ dist = \"lognormal\", sigma_ln = 0.2 }");
    let logs: Vec<f64> = v.iter().map(|x| x.ln()).collect();
    check_moments(&logs, 780_000f64.ln(), 0.04, 3.0 * 0.04 * 0.04);
}

#[test]
fn a_truncated_normal_stays_inside_and_has_the_half_normal_moments() {
    // N(0, 1) cut at 0 is the half-normal: mean √(2/π), variance 1 − 2/π, E[(X − μ)⁴] from
    // its raw moments 1, √(2/π), 1, 2√(2/π), 3.
    let v = draws(
        "initial.x_m",
        "{ dist = \"normal\", mean = 0, sigma = 1, min = 0 }",
    );
    assert!(v.iter().all(|&x| x >= 0.0));
    let m = (2.0 / std::f64::consts::PI).sqrt();
    let var = 1.0 - m * m;
    let fourth = 3.0 - 4.0 * m * (2.0 * m) + 6.0 * m * m * 1.0 - 3.0 * m.powi(4);
    check_moments(&v, m, var, fourth);
}

#[test]
fn draws_outside_the_keys_rule_are_redrawn() {
    // friction drag must be ≥ 0: a normal around 0.05 with σ = 0.05 is cut there.
    let v = draws(
        "rocket.friction_drag",
        "{ dist = \"normal\", sigma = 0.05 }",
    );
    assert!(v.iter().all(|&x| x >= 0.0));
    assert!(v.iter().any(|&x| x < 0.01));
}

#[test]
fn an_impossible_truncation_is_refused_with_the_key() {
    let e = spec(
        "initial.speed_m_s",
        "{ dist = \"normal\", sigma = 1, min = 160 }",
    )
    .expect_err("10 σ out");
    assert!(matches!(e, DispersionError::Refused { ref key, .. } if key == "initial.speed_m_s"));
    assert!(e.to_string().starts_with("initial.speed_m_s:"), "{e}");
    // Outside the key's rule: speed must be > 0.
    let e = spec(
        "initial.speed_m_s",
        "{ dist = \"uniform\", min = -100, max = -1 }",
    )
    .expect_err("no positive value");
    assert!(e.to_string().contains("initial.speed_m_s"), "{e}");
    // Just above 1e-3 is allowed: Φ(−3) = 1.35e-3.
    spec(
        "initial.speed_m_s",
        "{ dist = \"normal\", sigma = 10, min = 180 }",
    )
    .expect("kept");
}

#[test]
fn bad_parameters_are_refused_with_the_key() {
    let cases = [
        (
            "initial.speed_m_s",
            "{ dist = \"gauss\", sigma = 1 }",
            "unknown distribution",
        ),
        ("initial.speed_m_s", "{ dist = \"normal\" }", "sigma"),
        (
            "initial.speed_m_s",
            "{ dist = \"normal\", sigma = -1 }",
            "sigma",
        ),
        (
            "initial.speed_m_s",
            "{ dist = \"normal\", sigma = 1, sigma_rel = 0.1 }",
            "not both",
        ),
        (
            "initial.speed_m_s",
            "{ dist = \"normal\", sigma = 1, median = 3 }",
            "median",
        ),
        (
            "initial.speed_m_s",
            "{ dist = \"uniform\", min = 3, max = 1 }",
            "min",
        ),
        (
            "initial.speed_m_s",
            "{ dist = \"uniform\", min = 1, max = 3, half_width = 1 }",
            "both",
        ),
        (
            "initial.speed_m_s",
            "{ dist = \"uniform\", min = 1 }",
            "max",
        ),
        (
            "initial.x_m",
            "{ dist = \"lognormal\", sigma_ln = 0.1 }",
            "median",
        ),
        (
            "initial.speed_m_s",
            "{ dist = \"lognormal\", median = 100 }",
            "sigma_ln",
        ),
    ];
    for (key, text, word) in cases {
        let e = spec(key, text).expect_err(text).to_string();
        assert!(e.starts_with(key) && e.contains(word), "{text}: {e}");
    }
    let e = spec("rocket.colour", "{ dist = \"normal\", sigma = 1 }").expect_err("unknown");
    assert!(e.to_string().contains("rocket.colour"), "{e}");
    let e = spec("run.model", "{ dist = \"normal\", sigma = 1 }").expect_err("not numeric");
    assert!(e.to_string().contains("run.model"), "{e}");
    let e = spec(
        "initial.speed_m_s",
        "{ dist = \"normal\", sigma = 1, spread = 2 }",
    )
    .expect_err("unknown field");
    assert!(e.to_string().contains("spread"), "{e}");
}

#[test]
fn a_samples_draws_depend_on_the_seed_and_index_only() {
    let s = spec("initial.speed_m_s", "{ dist = \"normal\", sigma = 10 }").expect("spec");
    let a = stream::draw(&s, 3, 12_345).0;
    // Drawing other samples first changes nothing.
    for i in 0..100 {
        let _ = stream::draw(&s, 3, i);
    }
    assert_eq!(stream::draw(&s, 3, 12_345).0, a);
    assert_ne!(stream::draw(&s, 4, 12_345).0, a);
    assert_ne!(stream::draw(&s, 3, 12_346).0, a);
}

#[test]
fn unset_keys_need_an_explicit_centre() {
    let e = spec(
        "rocket.inertia_kg_m2",
        "{ dist = \"normal\", sigma_rel = 0.1 }",
    )
    .expect_err("inertia is unset in the defaults");
    assert!(e.to_string().contains("mean"), "{e}");
    let _: RawDist = Default::default();
    spec(
        "rocket.inertia_kg_m2",
        "{ dist = \"normal\", mean = 3e6, sigma_rel = 0.1 }",
    )
    .expect("given");
}

#[test]
fn every_shipped_dispersion_table_resolves() {
    for (name, _) in tumble_core::preset::EMBEDDED {
        let s = tumble_core::dispersion::setup(name, &[], &[], None, None)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((s.samples, s.plan.seed), (1000, 1), "{name}");
        assert!(s.plan.spec.keys.len() >= 3, "{name}");
        // Their draws are in the byte-wise order of the names.
        let names = s.plan.spec.names();
        assert!(
            names.windows(2).all(|w| w[0].as_bytes() < w[1].as_bytes()),
            "{names:?}"
        );
    }
}
