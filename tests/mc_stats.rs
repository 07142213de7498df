//! The dispersion summary's statistics against closed forms and published values.

use tumble_core::dispersion::binomial::{
    Binomial, quantile_needs, quantile_ranks, wilks_needs, wilks_rank,
};
use tumble_core::dispersion::stats::{Interval, MetricStats, Tolerance, Z95, quantile, wilson};

#[test]
fn binomial_probabilities_are_exact_sums() {
    // Bin(10, 1/2): P(B ≤ 2) = (1 + 10 + 45)/1024, P(B ≥ 9) = 11/1024.
    let b = Binomial::new(10, 0.5);
    assert!((b.cdf(2) - 56.0 / 1024.0).abs() < 1e-15);
    assert!((b.sf(9) - 11.0 / 1024.0).abs() < 1e-15);
    assert_eq!(b.cdf(-1), 0.0);
    assert_eq!(b.cdf(10), 1.0);
    // Bin(59, 0.05): P(B ≥ 1) = 1 − 0.95⁵⁹.
    let b = Binomial::new(59, 0.05);
    assert!((b.sf(1) - (1.0 - 0.95f64.powi(59))).abs() < 1e-14);
}

#[test]
fn wilks_ranks_are_the_published_ones() {
    for (n, p) in [(59, 0.95), (299, 0.99), (2995, 0.999)] {
        assert_eq!(wilks_rank(n, p), Some(1), "n = {n}, p = {p}");
        assert_eq!(wilks_rank(n - 1, p), None, "n = {}, p = {p}", n - 1);
    }
    assert_eq!(wilks_rank(10_000, 0.95), Some(464));
    assert_eq!(wilks_rank(10_000, 0.99), Some(84));
    assert_eq!(wilks_rank(10_000, 0.999), Some(5));
    assert_eq!(wilks_needs(0.95), 59);
    assert_eq!(wilks_needs(0.99), 299);
    assert_eq!(wilks_needs(0.999), 2995);
}

#[test]
fn order_statistic_intervals_need_the_published_sample_counts() {
    assert_eq!(quantile_needs(0.5), 6);
    assert_eq!(quantile_needs(0.05), 72);
    assert_eq!(quantile_needs(0.95), 72);
    assert_eq!(quantile_needs(0.01), 368);
    assert_eq!(quantile_needs(0.99), 368);
    assert_eq!(quantile_needs(0.001), 3688);
    assert_eq!(quantile_needs(0.999), 3688);
}

#[test]
fn the_median_interval_of_a_hundred_values_is_ranks_40_and_61() {
    // P(B ≤ 39) = 0.0176 ≤ 0.025 < P(B ≤ 40) = 0.0284 for B ~ Bin(100, 1/2), and by symmetry
    // P(B ≥ 61) = 0.0176.
    assert_eq!(quantile_ranks(100, 0.5), Some((40, 61)));
    // n = 6: P(B ≤ 0) = P(B ≥ 6) = 1/64 ≤ 0.025, so the extremes; n = 5: 1/32 > 0.025.
    assert_eq!(quantile_ranks(6, 0.5), Some((1, 6)));
    assert_eq!(quantile_ranks(5, 0.5), None);
}

#[test]
fn wilson_intervals_match_the_closed_form() {
    // k = 0: [0, z²/(n + z²)].
    let [lo, hi] = wilson(0, 10).expect("n > 0");
    let z2 = Z95 * Z95;
    assert_eq!(lo, 0.0);
    assert!((hi - z2 / (10.0 + z2)).abs() < 1e-15);
    // k = n/2: centred on 1/2, half-width z/(1 + z²/n)·√(1/(4n) + z²/(4n²)).
    let n = 40.0;
    let [lo, hi] = wilson(20, 40).expect("n > 0");
    let half = Z95 / (1.0 + z2 / n) * (0.25 / n + z2 / (4.0 * n * n)).sqrt();
    assert!((lo - (0.5 - half)).abs() < 1e-15 && (hi - (0.5 + half)).abs() < 1e-15);
    // A published value: 3 of 20, 95 % Wilson interval [0.0524, 0.3604].
    let [lo, hi] = wilson(3, 20).expect("n > 0");
    assert!((lo - 0.05236).abs() < 5e-5 && (hi - 0.36041).abs() < 5e-5);
    assert_eq!(wilson(0, 0), None);
}

#[test]
fn type_7_quantiles_of_evenly_spaced_values_are_linear() {
    // Values 0, 1, …, n − 1: the p-quantile is (n − 1)·p.
    let values: Vec<f64> = (0..1001).map(f64::from).collect();
    for p in [0.001, 0.01, 0.05, 0.5, 0.95, 0.99, 0.999] {
        let q = quantile(&values, p).expect("values");
        assert!((q - 1000.0 * p).abs() < 1e-9, "p = {p}: {q}");
    }
    assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0], 0.5), Some(2.5));
    assert_eq!(quantile(&[7.0], 0.999), Some(7.0));
    assert_eq!(quantile(&[], 0.5), None);
}

#[test]
fn a_group_of_uniform_values_gets_every_statistic() {
    // 1, 2, …, 10000 in a shuffled order: sorting must not depend on it.
    let n = 10_000u64;
    let values = (0..n).map(|i| ((i * 7919) % n + 1) as f64);
    let m = MetricStats::new(values);
    assert_eq!(m.n, n);
    assert_eq!(m.mean, Some(5000.5));
    // Sample variance of 1..n is n(n + 1)/12.
    let std = (n as f64 * (n + 1) as f64 / 12.0).sqrt();
    assert!((m.std.expect("n ≥ 2") - std).abs() < 1e-9);
    assert_eq!((m.min, m.max), (Some(1.0), Some(10_000.0)));
    assert_eq!(m.quantiles.get("0.5"), Some(&Some(5000.5)));
    // The Wilks bounds are the k-th smallest and largest values.
    assert_eq!(
        m.tolerance_95conf.get("0.95"),
        Some(&Tolerance::Bounds {
            lower: 464.0,
            upper: 10_000.0 - 463.0,
            k: 464
        })
    );
    assert_eq!(
        m.tolerance_95conf.get("0.999"),
        Some(&Tolerance::Bounds {
            lower: 5.0,
            upper: 9996.0,
            k: 5
        })
    );
    let Some(Interval::Bounds([lo, hi])) = m.quantile_ci95.get("0.5") else {
        panic!("n = 10000 has a median interval")
    };
    let (l, u) = quantile_ranks(n, 0.5).expect("ranks");
    assert_eq!((*lo, *hi), (l as f64, u as f64));
}

#[test]
fn small_groups_say_how_many_samples_they_need() {
    let m = MetricStats::new([3.0, 1.0].into_iter());
    assert_eq!(
        m.quantile_ci95.get("0.5"),
        Some(&Interval::Needs { needs_samples: 6 })
    );
    assert_eq!(
        m.tolerance_95conf.get("0.95"),
        Some(&Tolerance::Needs { needs_samples: 59 })
    );
    let empty = MetricStats::new(std::iter::empty());
    assert_eq!((empty.n, empty.mean, empty.std), (0, None, None));
    assert_eq!(empty.quantiles.get("0.5"), Some(&None));
    let one = MetricStats::new([f64::NAN, 2.0].into_iter());
    assert_eq!((one.n, one.mean, one.std), (1, Some(2.0), None));
    assert_eq!(one.quantiles.get("0.001"), Some(&Some(2.0)));
}

#[test]
fn the_needed_counts_are_the_least_that_work() {
    // Checked against the ranks themselves, not only the closed form.
    for p in [0.001, 0.01, 0.05, 0.5, 0.95, 0.99, 0.999] {
        let m = quantile_needs(p);
        assert!(
            quantile_ranks(m, p).is_some() && quantile_ranks(m - 1, p).is_none(),
            "{p}"
        );
    }
    for p in [0.95, 0.99, 0.999] {
        let m = wilks_needs(p);
        assert!(
            wilks_rank(m, p).is_some() && wilks_rank(m - 1, p).is_none(),
            "{p}"
        );
    }
}
