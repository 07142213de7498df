//! A run's time series cut to what a figure can show, so that a sweep's plot holds a few
//! thousand points per run whatever its output step.

use tumble_core::model::formulation::Sample;

/// Most points one curve of a figure keeps: more than the pixels across it.
pub const MAX_POINTS: usize = 2000;

/// Every k-th sample, with k chosen to keep at most [`MAX_POINTS`] (plus the two below), and
/// always the last sample and the first one at or below the ground, where the trajectory
/// panel ends.
pub fn thin(samples: Vec<Sample>) -> Vec<Sample> {
    let n = samples.len();
    if n <= MAX_POINTS {
        return samples;
    }
    let every = n.div_ceil(MAX_POINTS);
    let ground = samples.iter().position(|s| s.altitude <= 0.0);
    let mut kept: Vec<Sample> = samples
        .into_iter()
        .enumerate()
        .filter(|&(i, _)| i % every == 0 || i == n - 1 || Some(i) == ground)
        .map(|(_, s)| s)
        .collect();
    // The collect reuses the full series' allocation; give it back.
    kept.shrink_to_fit();
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_series_keeps_few_points_with_its_ends_and_the_ground() {
        let samples: Vec<Sample> = (0..1_000_003)
            .map(|i| Sample {
                t: i as f64,
                altitude: 500_000.0 - i as f64,
                ..Sample::default()
            })
            .collect();
        let thinned = thin(samples);
        assert!(thinned.len() <= MAX_POINTS + 2, "{}", thinned.len());
        assert!(
            thinned.capacity() <= MAX_POINTS + 2,
            "{}",
            thinned.capacity()
        );
        assert_eq!(thinned[0].t, 0.0);
        assert_eq!(thinned.last().unwrap().t, 1_000_002.0);
        assert!(thinned.iter().any(|s| s.t == 500_000.0));
        let short = vec![Sample::default(); 10];
        assert_eq!(thin(short).len(), 10);
    }
}
