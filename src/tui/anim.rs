//! Playing the fall: a clock over the run that the charts follow with a marker and cursors.

use std::time::Duration;
use tumble_core::model::formulation::Sample;
use tumble_core::sim::Run;

/// Playback speeds, in simulated seconds per real second: real time to 100×.
pub const SPEEDS: [f64; 7] = [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0];
const DEFAULT_SPEED: usize = 2;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anim {
    pub t: f64,
    pub playing: bool,
    pub speed: usize,
}

impl Default for Anim {
    fn default() -> Self {
        Self {
            t: 0.0,
            playing: false,
            speed: DEFAULT_SPEED,
        }
    }
}

/// Playback runs the whole run, through the impact to `run.duration_s` (or wherever the
/// run stopped): the fall mode shows in the motion after the impact as well.
pub fn end_time(run: &Run) -> f64 {
    run.samples.last().map_or(0.0, |s| s.t)
}

impl Anim {
    pub fn speed_factor(&self) -> f64 {
        SPEEDS[self.speed]
    }

    pub fn toggle(&mut self, run: Option<&Run>) {
        let end = run.map_or(0.0, end_time);
        if !self.playing && self.t >= end {
            self.t = 0.0;
        }
        self.playing = !self.playing;
    }

    pub fn change_speed(&mut self, delta: isize) {
        self.speed = (self.speed as isize + delta).clamp(0, SPEEDS.len() as isize - 1) as usize;
    }

    pub fn tick(&mut self, real: Duration, run: Option<&Run>) {
        if self.playing {
            self.t += real.as_secs_f64() * self.speed_factor();
            self.clamp(run);
        }
    }

    /// `←`/`→`: pauses and moves `steps` output samples on (back when negative), so that
    /// every sample can be reached whatever the output step.
    pub fn scrub(&mut self, steps: isize, run: Option<&Run>) {
        self.playing = false;
        let Some(samples) = run.map(|r| r.samples.as_slice()).filter(|s| !s.is_empty()) else {
            return;
        };
        // The sample at or just before the clock, then `steps` from there.
        let at = samples
            .partition_point(|s| s.t <= self.t + 1e-9)
            .saturating_sub(1) as isize;
        let from = if steps < 0 && samples[at as usize].t < self.t - 1e-9 {
            at + 1
        } else {
            at
        };
        let i = (from + steps).clamp(0, samples.len() as isize - 1) as usize;
        self.t = samples[i].t;
        self.clamp(run);
    }

    /// Whether the clock is past the run's impact.
    pub fn after_impact(&self, run: Option<&Run>) -> bool {
        run.and_then(Run::impact).is_some_and(|i| self.t > i.t)
    }

    /// Keeps the clock inside the fall; reaching the end pauses.
    pub fn clamp(&mut self, run: Option<&Run>) {
        let end = run.map_or(0.0, end_time);
        if self.t >= end {
            self.t = end;
            self.playing = false;
        }
        self.t = self.t.max(0.0);
    }
}

/// The state at time `t`, interpolated linearly between output points.
pub fn sample_at(samples: &[Sample], t: f64) -> Option<Sample> {
    let i = samples.partition_point(|s| s.t < t);
    let (a, b) = match (i.checked_sub(1).map(|j| samples[j]), samples.get(i)) {
        (Some(a), Some(b)) => (a, *b),
        (None, Some(b)) => return Some(*b),
        (Some(a), None) => return Some(a),
        (None, None) => return None,
    };
    let w = if b.t > a.t {
        (t - a.t) / (b.t - a.t)
    } else {
        0.0
    };
    let mix = |p: f64, q: f64| p + w * (q - p);
    Some(Sample {
        t,
        alpha: mix(a.alpha, b.alpha),
        alpha_rate: mix(a.alpha_rate, b.alpha_rate),
        alpha_acc: mix(a.alpha_acc, b.alpha_acc),
        frame_speed: mix(a.frame_speed, b.frame_speed),
        gamma: mix(a.gamma, b.gamma),
        x: mix(a.x, b.x),
        altitude: mix(a.altitude, b.altitude),
        world_vx: mix(a.world_vx, b.world_vx),
        world_vz: mix(a.world_vz, b.world_vz),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_between_points_and_holds_at_the_ends() {
        let s = |t: f64, x: f64| Sample {
            t,
            x,
            ..Sample::default()
        };
        let samples = [s(0.0, 0.0), s(2.0, 10.0)];
        assert_eq!(sample_at(&samples, 0.5).map(|s| s.x), Some(2.5));
        assert_eq!(sample_at(&samples, -1.0).map(|s| s.x), Some(0.0));
        assert_eq!(sample_at(&samples, 9.0).map(|s| s.x), Some(10.0));
        assert_eq!(sample_at(&[], 1.0), None);
    }

    #[test]
    fn scrubbing_visits_every_sample_and_stops_at_the_ends() {
        let inputs = tumble_core::preset::load("ariane5-om").unwrap();
        let mut inputs = inputs;
        inputs.run.output_step_s = 0.25;
        let run = tumble_core::run(&inputs, &Default::default()).unwrap();
        let mut anim = Anim::default();
        let mut seen = vec![anim.t];
        for _ in 0..run.samples.len() + 3 {
            anim.scrub(1, Some(&run));
            if seen.last() != Some(&anim.t) {
                seen.push(anim.t);
            }
        }
        let all: Vec<f64> = run.samples.iter().map(|s| s.t).collect();
        assert_eq!(seen, all);
        anim.scrub(-10, Some(&run));
        assert_eq!(anim.t, all[all.len() - 11]);
        anim.t = 0.3;
        anim.scrub(-1, Some(&run));
        assert_eq!(anim.t, 0.25);
    }
}
