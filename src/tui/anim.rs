//! Playing the fall: a clock over the run that the charts follow with a marker and cursors.

use std::time::Duration;
use tumble_core::model::formulation::Sample;
use tumble_core::sim::Run;

/// Playback speeds, in simulated seconds per real second.
pub const SPEEDS: [f64; 7] = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0];
const DEFAULT_SPEED: usize = 3;

/// How far `←`/`→` move while paused, in simulated seconds.
pub const SCRUB_STEP_S: f64 = 1.0;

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

/// The fall ends at the impact when there is one (the run may go on below ground).
pub fn end_time(run: &Run) -> f64 {
    run.impact().or(run.samples.last()).map_or(0.0, |s| s.t)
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

    pub fn scrub(&mut self, seconds: f64, run: Option<&Run>) {
        self.playing = false;
        self.t += seconds;
        self.clamp(run);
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
}
