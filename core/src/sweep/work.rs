//! How much work a sweep or map asks for, estimated before it starts, so that one typo in a
//! range cannot start tens of hours of runs.

use crate::model::Inputs;
use crate::sim::STEP_BUDGET;

/// Solver steps one run is expected to take: enough to cover its output grid (no step spans
/// more than two output steps) and to resolve its initial pitch rate (about
/// [`STEPS_PER_TURN`] per turn), plus a few hundred for the motion itself; at most the step
/// budget, where a run gives up.
pub fn expected_steps(inputs: &Inputs) -> f64 {
    let r = &inputs.run;
    let grid = r.duration_s / (2.0 * r.output_step_s);
    let turns = r.duration_s * inputs.initial.alpha_rate_deg_s.abs() / 360.0;
    (BASE_STEPS + grid + STEPS_PER_TURN * turns).min(STEP_BUDGET as f64)
}

/// Steps a run takes for its motion alone (a 200-s Ariane run takes about 200).
pub const BASE_STEPS: f64 = 300.0;
/// Steps per turn of the body at its initial pitch rate.
pub const STEPS_PER_TURN: f64 = 20.0;
/// Steps one core takes per second, measured on a release build (a run at its step budget
/// of 2e6 steps took 3.2 s of CPU).
pub const STEPS_PER_CORE_SECOND: f64 = 6e5;
/// Most work a sweep or map starts without being told to: about ten minutes on one core.
pub const MAX_STEPS: f64 = 6e5 * 600.0;

/// The expected work of some runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Work {
    pub runs: usize,
    pub steps: f64,
}

impl Work {
    pub fn of(jobs: &[Inputs]) -> Self {
        Work {
            runs: jobs.len(),
            steps: jobs.iter().map(expected_steps).sum(),
        }
    }

    /// Expected wall-clock seconds on `cores` cores.
    pub fn seconds(&self, cores: usize) -> f64 {
        self.steps / STEPS_PER_CORE_SECOND / cores.max(1) as f64
    }

    pub fn is_large(&self) -> bool {
        self.steps > MAX_STEPS
    }
}

/// Seconds as a person reads them: "40 s", "12 min", "3.5 h".
pub fn duration_words(seconds: f64) -> String {
    if seconds < 120.0 {
        format!("{:.0} s", seconds.ceil())
    } else if seconds < 7200.0 {
        format!("{:.0} min", seconds / 60.0)
    } else {
        format!("{:.1} h", seconds / 3600.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_that_spins_costs_its_whole_budget_and_a_plain_one_little() {
        let mut inputs = Inputs::default();
        assert!(
            expected_steps(&inputs) < 2000.0,
            "{}",
            expected_steps(&inputs)
        );
        inputs.initial.alpha_rate_deg_s = 1e6;
        assert_eq!(expected_steps(&inputs), STEP_BUDGET as f64);
        let spinning = vec![inputs; 100_000];
        let work = Work::of(&spinning);
        assert!(work.is_large() && work.seconds(2) > 3600.0 * 10.0);
        let plain = vec![Inputs::default(); 1000];
        assert!(!Work::of(&plain).is_large());
    }

    #[test]
    fn durations_read_as_words() {
        assert_eq!(duration_words(39.2), "40 s");
        assert_eq!(duration_words(720.0), "12 min");
        assert_eq!(duration_words(3.0 * 3600.0), "3.0 h");
    }
}
